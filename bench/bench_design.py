"""Insert-design benchmarks of issue 10: one design evaluation, an optimisation of about 1e4
evaluations, and sweep throughput serial / 2 processes / a 2-worker Dask LocalCluster.

Run ``python bench/bench_design.py`` (``--quick``: fewer evaluations, extrapolated). The
design is the ``full-scale-29-33hz`` preset (3 free variables, a band target, so 3 speeds by
default; lateral, both whirls). The evaluation kernel is the exact kernel for uniform segments when
``dsvib.periodic.exact`` is present, else the FE Bloch path; the baseline of the per-design
evaluation is always the FE Bloch path, measured in the same run (ratio 1 until the exact
kernel is merged). Times are wall time, best of several repetitions (sub-millisecond
calls timed as loops of many calls, divided), BLAS pinned to one thread (threadpoolctl), as
the optimiser runs one design per core.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from timing import seconds, timed, timed_per_call  # bench/ is on sys.path

ISSUE_CASE = """
[pipe]
outer_diameter = 0.127
inner_diameter = 0.095

[design]
families = ["lateral", "axial", "torsional"]
rpm = [120.0, 120.0]

[[design.target]]
lower_hz = 29.0
upper_hz = 190.0

[design.bounds]
insert_outer_diameter = [0.13, 0.2159]
insert_inner_diameter = [0.095, 0.095]
insert_length = [0.1, 0.6]
cell_length = [2.5, 4.0]
"""
"""The issue's one-evaluation case: three families, one speed, edges up to 200 Hz (the
target's 190 Hz times the 1.05 cut of :data:`dsvib.design.evaluate.EDGE_CUT`)."""

TARGET_OPT_S = 30.0
TARGET_EVAL_S = 0.002


def _units(n: int, d: int) -> np.ndarray:
    """A fixed population in the unit cube (the optimiser's coordinates)."""
    return np.random.default_rng(12345).random((n, d))


def _sweep_rate(fn, n_designs: int) -> tuple[float, float]:
    t0 = time.perf_counter()
    frame = fn()
    dt = time.perf_counter() - t0
    return n_designs / dt, frame


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--evaluations",
        type=int,
        default=10_000,
        help="evaluations of the optimisation (default 1e4)",
    )
    parser.add_argument("--designs", type=int, default=4096, help="designs in the sweep (4096)")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--json", type=Path, default=os.environ.get("DSVIB_BENCH_JSON"))
    parser.add_argument(
        "--quick",
        action="store_true",
        default=os.environ.get("DSVIB_BENCH_QUICK") == "1",
        help="300 evaluations (time extrapolated to 1e4), 16 designs",
    )
    args = parser.parse_args(argv)
    if args.quick:
        args.evaluations, args.designs, args.repeat = 300, 16, 3

    import pandas as pd
    from threadpoolctl import threadpool_limits

    from dsvib.design import Design, evaluate, kernel, load_design, loads, optimise, rpm_grid, sweep
    from dsvib.design.evaluate import _evaluate_fe, evaluate_many
    from dsvib.design.optimise import _Problem
    from dsvib.design.sweep import design_grid

    spec = load_design("full-scale-29-33hz")
    design = Design(0.2123, 0.095, 0.2435, 3.104, "steel")
    rows = []
    print(f"kernel: {kernel.KERNEL}; batched: {kernel.batch_supported()}")
    with threadpool_limits(limits=1, user_api="blas"):
        # the issue's case: lateral (both whirls) + axial + torsional, edges below 200 Hz,
        # one speed; one design alone and per design in a batch of a DE generation's size
        one = loads(ISSUE_CASE)
        grid = np.array([120.0])
        population = [_Problem(one, "steel", None, map).design(u) for u in _units(30, 3)]
        single = timed_per_call(lambda: evaluate_many(one, [design], grid=grid), args.repeat, 200)
        # the compiled edge search alone (numba, float64: the cell is double-safe), and the
        # one-design evaluation with numba switched off (the NumPy exact path)
        from dsvib.design.evaluate import build_cell
        from dsvib.periodic import exact
        from dsvib.periodic.exact import fast

        cell = build_cell(one, design)
        edges_only = timed_per_call(
            lambda: exact.all_band_edges_hz(cell, 120.0, fmax_hz=200.0), args.repeat, 200
        )
        compiled = fast.AVAILABLE
        fast.AVAILABLE = False
        try:
            single_np = timed_per_call(
                lambda: evaluate_many(one, [design], grid=grid), args.repeat, 10
            )
            edges_np = timed(
                lambda: exact.all_band_edges_hz(cell, 120.0, fmax_hz=200.0), args.repeat
            )
        finally:
            fast.AVAILABLE = compiled
        batch = timed_per_call(lambda: evaluate_many(one, population, grid=grid), args.repeat, 10)
        per_cell = timed(lambda: _evaluate_fe(one, design, grid), args.repeat)
        saved = kernel._exact
        kernel._exact = None
        try:
            base = timed(lambda: _evaluate_fe(one, design, grid), max(1, args.repeat // 2))
        finally:
            kernel._exact = saved
        per_design = batch["best"] / len(population)
        print(
            "one design evaluation (lateral both whirls + axial + torsional, 1 speed, "
            "edges below 200 Hz):"
        )
        for label, t in (
            ("batched, per design of 30", per_design),
            (f"one design alone{' (compiled)' if compiled else ''}", single["best"]),
            ("one design alone, NumPy only", single_np["best"]),
            (f"edges only{' (compiled)' if compiled else ''}", edges_only["best"]),
            ("edges only, NumPy only", edges_np["best"]),
            ("exact kernel cell by cell", per_cell["best"]),
            ("FE Bloch path (baseline)", base["best"]),
        ):
            print(f"  {label:<28} {seconds(t):>10}   {base['best'] / t:8.1f}x")
        rows.append(
            {
                "name": "design evaluation, one speed, 3 families (batched)",
                "ours": per_design,
                "baseline": base["best"],
                "ratio": base["best"] / per_design,
                "target": TARGET_EVAL_S,
                "ok": per_design < TARGET_EVAL_S and base["best"] / per_design >= 100.0,
                "note": "baseline: FE Bloch path, same cell",
            }
        )
        rows.append(
            {
                "name": "design evaluation, one speed, 3 families (alone)",
                "ours": single["best"],
                "baseline": base["best"],
                "ratio": base["best"] / single["best"],
                "target": TARGET_EVAL_S,
                "ok": single["best"] < TARGET_EVAL_S and base["best"] / single["best"] >= 100.0,
                "note": "baseline: FE Bloch path, same cell",
            }
        )
        rows.append(
            {
                "name": "all_band_edges_hz of the cell, 3 families, 1 speed"
                + (" (compiled)" if compiled else " (numba missing)"),
                "ours": edges_only["best"],
                "baseline": base["best"],
                "ratio": base["best"] / edges_only["best"],
                "target": TARGET_EVAL_S,
                "ok": True,
                "note": "edges only (no attenuation); baseline: FE Bloch design evaluation",
            }
        )
        # the optimiser's own question: full-scale-29-33hz, lateral, 3 speeds
        n_speeds = len(rpm_grid(spec))
        pop = [_Problem(spec, "steel", None, map).design(u) for u in _units(30, 3)]
        ours = timed(lambda: evaluate_many(spec, pop), args.repeat)
        saved = kernel._exact
        kernel._exact = None
        try:
            base3 = timed(lambda: evaluate(spec, design), max(1, args.repeat // 2))
        finally:
            kernel._exact = saved
        per3 = ours["best"] / len(pop)
        print(
            f"full-scale-29-33hz evaluation ({n_speeds} speeds, lateral, both whirls): "
            f"{seconds(per3)} per design (batch of 30); FE Bloch path {seconds(base3['best'])}; "
            f"ratio {base3['best'] / per3:.1f}x"
        )
        rows.append(
            {
                "name": f"design evaluation, {n_speeds} speeds lateral (batched)",
                "ours": per3,
                "baseline": base3["best"],
                "ratio": base3["best"] / per3,
                "target": None,
                "ok": True,
                "note": "baseline: FE Bloch path, same design",
            }
        )

        # optimisation of about args.evaluations evaluations: popsize x 3 per generation
        popsize = 10
        maxiter = max(1, args.evaluations // (popsize * len(spec.free)) - 1)
        import scipy.stats  # noqa: F401  (DE's Sobol init imports it: a one-off ~1 s, not timed)

        t0 = time.perf_counter()
        res = optimise(spec, seed=0, maxiter=maxiter, popsize=popsize, tol=0.0, polish_iter=0)
        dt = time.perf_counter() - t0
        per_1e4 = dt * 1e4 / res.evaluations
        fe_1e4 = 1e4 * base3["best"]
        print(
            f"optimisation: {res.evaluations} evaluations in {seconds(dt)} -> "
            f"{seconds(per_1e4)} per 1e4 evaluations (target < {TARGET_OPT_S:g} s); "
            f"FE path 1e4 x {seconds(base3['best'])} = {seconds(fe_1e4)} "
            f"({fe_1e4 / per_1e4:.0f}x); "
            f"{'feasible' if res.feasible else 'infeasible'}, "
            f"{res.added_mass_kg_per_m:.3f} kg/m"
        )
        rows.append(
            {
                "name": "optimisation, 1e4 evaluations",
                "ours": per_1e4,
                "baseline": fe_1e4,
                "ratio": fe_1e4 / per_1e4,
                "target": TARGET_OPT_S,
                "ok": per_1e4 < TARGET_OPT_S,
                "note": f"{res.evaluations} evaluations measured; baseline: 1e4 x one FE "
                "evaluation (extrapolated)",
            }
        )

    # sweep throughput ------------------------------------------------------------------
    points = max(2, math.ceil(args.designs ** (1.0 / len(spec.free)) - 1e-9))
    designs = design_grid(spec, points)[: args.designs]
    rpm = [60.0, 120.0, 180.0]
    serial_rate, serial = _sweep_rate(
        lambda: sweep(spec, designs, rpm, progress=False), len(designs)
    )
    with ProcessPoolExecutor(max_workers=2) as pool:
        # start the workers and load the compiled kernel in each (several one-design tasks)
        sweep(spec, designs[:8], rpm, executor=pool, chunksize=1, progress=False)
        pool_rate, pooled = _sweep_rate(
            lambda: sweep(spec, designs, rpm, executor=pool, progress=False), len(designs)
        )
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        dask_rate, dasked = None, serial
    else:
        with (
            LocalCluster(
                n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
            ) as cluster,
            Client(cluster) as client,
        ):
            sweep(spec, designs[:8], rpm, executor=client, chunksize=1, progress=False)
            dask_rate, dasked = _sweep_rate(
                lambda: sweep(spec, designs, rpm, executor=client, progress=False), len(designs)
            )
    pd.testing.assert_frame_equal(pooled, serial, check_exact=True)
    pd.testing.assert_frame_equal(dasked, serial, check_exact=True)
    print(f"\nsweep of {len(designs)} designs x {len(rpm)} speeds (designs/s; identical tables):")
    print(f"  {'serial':<26} {serial_rate:8.2f}   1.00x")
    print(f"  {'2 processes':<26} {pool_rate:8.2f}   {pool_rate / serial_rate:.2f}x")
    if dask_rate is not None:
        print(f"  {'2-worker LocalCluster':<26} {dask_rate:8.2f}   {dask_rate / serial_rate:.2f}x")
    for name, rate in (("sweep, 2 processes", pool_rate), ("sweep, LocalCluster(2)", dask_rate)):
        if rate is not None:
            rows.append(
                {
                    "name": name,
                    "ours": len(designs) / rate,
                    "baseline": len(designs) / serial_rate,
                    "ratio": rate / serial_rate,
                    "target": None,
                    "ok": True,
                    "note": "baseline: serial",
                }
            )
    if args.json:
        title = "issue 10: insert design (full-scale-29-33hz)"
        args.json.write_text(json.dumps({"title": title, "rows": rows}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
