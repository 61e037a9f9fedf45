"""Exact-kernel benchmarks of issue 10: dsvib.periodic.exact (cells of uniform segments, no
mesh) against the finite-element Bloch path on the same cells, measured in the same run.

Run ``python bench/bench_exact.py``. Every timing is the best of several repetitions (median
printed too: the machine may be shared), once with OpenBLAS free and once pinned to one thread
(threadpoolctl); the faster is used for the ratio.

One *design evaluation* is what an insert optimiser calls in its inner loop: every stop-band
edge below 200 Hz of the lateral family (both whirl directions), the axial and the torsional
family at one speed (``exact.all_band_edges_hz``; a band that starts below 200 Hz is followed
to its true upper edge). The baseline is ``stop_bands(cell, rpm, 200)`` (method "bloch") on
the cell's own mesh (the dissertation's 50 + 2 elements for the lab cell, 5 + 1 for the
full-scale cell), and again on a mesh refined until its edges agree with the exact ones to
1e-6 (what the FE path needs to be as accurate).

Three ways of running the exact kernel are timed against that baseline:

* single, true edges: ``exact.all_band_edges_hz(cell, rpm, fmax_hz=200)`` (precision "auto";
  every band starting below 200 Hz followed to its true upper edge);
* single, clipped: ``exact.batch_band_edges_hz([cell], [rpm], fmax_hz=200, clip=True)`` (a
  band still open at 200 Hz is flagged ``above_fmax``, not followed: what an optimiser needs);
* batched, amortised: ``exact.batch_band_edges_hz(designs, rpms, clip=True)`` over N random
  designs of the same kind (insert OD and length drawn in the bounds below) x R speeds, the
  wall time divided by N x R. The FE baseline of that ratio is still one design evaluation
  of the preset cell (the FE path has no batch over designs).

Targets (issue 10, as stated in bench/README.md): one design evaluation >= 100x faster than
the FE Bloch path and under 2 ms (single rows); the same >= 100x per design evaluation when
amortised over a batch; 10^4 design evaluations (in batches) under 30 s. The exit status is
1 when any is missed.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from timing import seconds, timed_threads  # bench/ is on sys.path

FMAX_HZ = 200.0
TARGET_S = 0.002
TARGET_RATIO = 100.0


def fmt(t: dict) -> str:
    one, free = t["1"], t["default"]
    return (
        f"{seconds(t['best'])} [1 thread: {seconds(one['best'])} (med {seconds(one['median'])}); "
        f"BLAS threads: {seconds(free['best'])} (med {seconds(free['median'])})]"
    )


def refined(cell, factor: int):
    return cell.with_(
        segments=tuple(replace(s, elements=s.elements * factor) for s in cell.segments)
    )


def max_rel(a: dict, sb) -> float:
    """Largest relative difference of the edges below 2 FMAX_HZ (inf if the bands differ)."""
    worst = 0.0
    for (fam, whirl), e in a.items():
        f = sb.select(fam, whirl).edges_hz
        if e.shape != f.shape:
            return float("inf")
        below = e < 2 * FMAX_HZ
        if below.any():
            worst = max(worst, float((np.abs(e - f)[below] / f[below]).max()))
    return worst


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=20)
    parser.add_argument("--baseline-repeat", type=int, default=5)
    parser.add_argument("--json", type=Path, default=os.environ.get("DSVIB_BENCH_JSON"))
    parser.add_argument(
        "--quick", action="store_true", default=os.environ.get("DSVIB_BENCH_QUICK") == "1"
    )
    args = parser.parse_args(argv)
    if args.quick:
        args.repeat, args.baseline_repeat = 5, 2

    from dsvib.dissertation.chapter3 import full_scale_cell, lab_cell
    from dsvib.materials import STEEL
    from dsvib.periodic import UnitCell, complex_band_structure, exact, stop_bands
    from dsvib.sections import Section

    rng = np.random.default_rng(2026)
    n_designs, n_rpm = (200, 4) if args.quick else (1000, 1)

    # random designs: (insert length, insert OD) drawn in the bounds; cell length, pipe and
    # the insert bore fixed. Returns the SegmentArrays and a function making design i's
    # UnitCell on the preset's mesh (for the FE baseline of the batched rows).
    def design_maker(lc, pipe, bore, li_rng, od_rng, tension, elements):
        def make(n):
            li, od = rng.uniform(*li_rng, n), rng.uniform(*od_rng, n)
            arr = exact.SegmentArrays.pipe_with_insert(
                lc, *pipe, STEEL, li, od, bore, STEEL, tension=tension
            )

            def cell_of(i):
                return UnitCell.with_insert(
                    lc, Section.hollow_circle(*pipe), li[i], Section.hollow_circle(od[i], bore),
                    STEEL, *elements, tension=tension,
                )  # fmt: skip

            return arr, cell_of

        return make

    # lab: solid steel discs on the Table 3.1 rod; full scale: 5" pipe, 9.14 m, <= 8.5" OD
    lab_designs = design_maker(
        0.35433, (0.003175, 0.0), 0.0, (0.003, 0.012), (0.0254, 0.0508), 0.0, (50, 2)
    )
    full_designs = design_maker(
        9.14, (0.127, 0.0953), 0.0953, (0.3, 1.5), (0.14, 0.2159), 2e5, (5, 1)
    )
    cases = [
        ("lab cell, 1920 rpm", lab_cell(), 1920.0, lab_designs, (0.0, 1920.0)),
        ("full-scale cell, 120 rpm, 200 kN", full_scale_cell(tension=2e5), 120.0, full_designs,
         (60.0, 180.0)),
    ]  # fmt: skip
    rows = []

    def row(name, ours, base, note, target_s=TARGET_S, ratio_target=TARGET_RATIO):
        ratio = base["best"] / ours["best"]
        ok = (target_s is None or ours["best"] < target_s) and ratio >= ratio_target
        rows.append(
            {
                "name": name,
                "baseline_name": "FE Bloch stop_bands",
                "ours": ours["best"],
                "baseline": base["best"],
                "ratio": ratio,
                "target": target_s,
                "ok": bool(ok),
                "ours_threads": ours.get("faster"),
                "baseline_threads": base.get("faster"),
                "note": note,
            }
        )
        limit = "" if target_s is None else f" and < {seconds(target_s)}"
        verdict = (
            "(informational)"
            if target_s is None and not ratio_target
            else f"(target >= {ratio_target:g}x{limit}: {'met' if ok else 'MISSED'})"
        )
        print(f"  speed-up {ratio:7.1f}x {note}   {verdict}")

    for label, cell, rpm, designs, window in cases:

        def ours(cell=cell, rpm=rpm):
            return exact.all_band_edges_hz(cell, rpm, fmax_hz=FMAX_HZ)

        def ours_clip(cell=cell, rpm=rpm):
            return exact.batch_band_edges_hz([cell], [rpm], fmax_hz=FMAX_HZ, clip=True)

        edges = ours()
        from dsvib.periodic.exact import fast as compiled_path
        from dsvib.periodic.exact.precision import DOUBLE_RTOL, waves_precision

        segs = exact.cell_waves(cell)
        if compiled_path.usable(segs, waves_precision(segs, "auto", DOUBLE_RTOL)):
            prec = "double, compiled"
        else:
            prec = "double" if waves_precision(segs) is np.float64 else "extended"
        ext = exact.all_band_edges_hz(cell, rpm, fmax_hz=FMAX_HZ, precision="extended")
        dbl = exact.all_band_edges_hz(cell, rpm, fmax_hz=FMAX_HZ, precision="double")
        err_prec = max(
            [float((np.abs(dbl[k] - ext[k]) / ext[k]).max()) for k in ext if ext[k].size]
        )
        fast = timed_threads(ours, args.repeat, number=100)  # sub-ms: loops of calls
        fast_ext = timed_threads(
            lambda cell=cell, rpm=rpm: exact.all_band_edges_hz(
                cell, rpm, fmax_hz=FMAX_HZ, precision="extended"
            ),
            args.repeat,
        )
        fast_clip = timed_threads(ours_clip, args.repeat, number=100)
        base = timed_threads(
            lambda cell=cell, rpm=rpm: stop_bands(cell, rpm, FMAX_HZ), args.baseline_repeat
        )
        err_base = max_rel(edges, stop_bands(cell, rpm, FMAX_HZ))
        # the FE mesh that matches the exact edges to 1e-6
        factor, fine = 1, cell
        while max_rel(edges, stop_bands(fine, rpm, FMAX_HZ)) > 1e-6 and factor < 64:
            factor *= 2
            fine = refined(cell, factor)
        err_fine = max_rel(edges, stop_bands(fine, rpm, FMAX_HZ))
        base_fine = timed_threads(
            lambda fine=fine, rpm=rpm: stop_bands(fine, rpm, FMAX_HZ), args.baseline_repeat
        )
        # batched: N random designs x R speeds of the window, one call
        arr, cell_of = designs(n_designs)
        rpms = np.linspace(*window, n_rpm) if n_rpm > 1 else np.array([rpm])
        # FE baseline of the batch: the median over 5 of its designs, one speed each
        fe_t = []
        for i in range(5):
            c_i = cell_of(i)
            fe_t.append(
                timed_threads(lambda c_i=c_i, r=rpm: stop_bands(c_i, r, FMAX_HZ), 1)["best"]
            )
        base_designs = {"best": float(np.median(fe_t)), "faster": "-"}
        per = n_designs * rpms.size
        batch = timed_threads(
            lambda arr=arr, rpms=rpms: exact.batch_band_edges_hz(
                arr, rpms, fmax_hz=FMAX_HZ, clip=True
            ),
            max(2, args.repeat // 10),
        )
        res = exact.batch_band_edges_hz(arr, rpms, fmax_hz=FMAX_HZ, clip=True)
        n_double = int((res.precision == "double").sum())
        amort = {k: batch[k] for k in ("faster",)} | {"best": batch["best"] / per}
        n_bands = sum(len(e) for e in edges.values())
        print(
            f"\ndesign evaluation, {label} ({n_bands} bands below {FMAX_HZ:g} Hz, "
            "lateral fw + bw, axial, torsional)"
        )
        print(
            f"  exact, true edges (auto: {prec}) {fmt(fast)}\n"
            f"  exact, true edges (extended)   {fmt(fast_ext)}   [double differs by "
            f"<= {err_prec:.1e}]\n"
            f"  exact, clipped at fmax         {fmt(fast_clip)}\n"
            f"  exact, batch of {n_designs} designs x {rpms.size} speeds, clipped: "
            f"{seconds(batch['best'])} per call = {amort['best'] * 1e6:.1f} us per design "
            f"evaluation ({res.design.size} bands; {n_double} designs in double)"
        )
        print(
            f"  FE, cell mesh    {fmt(base)}  ({cell.n_elements} elements; edges differ "
            f"from exact by <= {err_base:.1e})"
        )
        print(
            f"  FE, mesh x{factor:<3d}   {fmt(base_fine)}  ({fine.n_elements} elements; "
            f"<= {err_fine:.1e})"
        )
        row(f"single design evaluation, {label}", fast, base, "true edges vs FE cell mesh")
        row(
            f"single design evaluation, {label}, FE at 1e-6",
            fast,
            base_fine,
            f"true edges vs FE on a {factor}x mesh",
        )
        # the batch API on a batch of one: informational (for one cell the single-cell API
        # above is the one to use; this row carries the batch's fixed per-call cost of
        # building SegmentArrays and sorting the flat result, about 0.2 ms)
        row(
            f"batch of one (batch_band_edges_hz), {label}, clipped",
            fast_clip,
            base,
            "vs FE cell mesh (batch API on one cell)",
            target_s=None,
            ratio_target=0.0,
        )
        print(
            f"  FE on 5 of the batch's designs (their preset-like mesh): median "
            f"{seconds(base_designs['best'])}"
        )
        row(
            f"batched design evaluation, {label}",
            amort,
            base_designs,
            f"amortised over {n_designs} x {rpms.size} vs FE on the batch's designs",
        )
        # informational: the batch's random designs are not the preset cell (the full-scale
        # ones have 12-15 bands below 200 Hz where the preset has 4, and the exact search
        # costs per edge while the FE cost hardly depends on the bands); the row against the
        # batch's own designs above is the like-for-like one
        row(
            f"batched design evaluation, {label}, vs preset",
            amort,
            base,
            f"amortised over {n_designs} x {rpms.size} vs FE on the preset cell (other cells)",
            target_s=None,
            ratio_target=0.0,
        )
        # 10^4 design evaluations in batches of n_designs x R (the optimiser's budget)
        n_calls = int(np.ceil(1e4 / per))
        t0 = time.perf_counter()
        for _ in range(n_calls):
            exact.batch_band_edges_hz(designs(n_designs)[0], rpms, fmax_hz=FMAX_HZ, clip=True)
        t_1e4 = (time.perf_counter() - t0) * 1e4 / (n_calls * per)
        ok = t_1e4 < 30.0
        rows.append(
            {
                "name": f"10^4 design evaluations, {label}",
                "baseline_name": "FE Bloch stop_bands x 10^4 (extrapolated)",
                "ours": t_1e4,
                "baseline": base["best"] * 1e4,
                "ratio": base["best"] * 1e4 / t_1e4,
                "target": 30.0,
                "ok": ok,
                "note": f"{n_calls} batches of {per}",
            }
        )
        print(
            f"  10^4 design evaluations in batches of {per}: {t_1e4:.2f} s "
            f"(FE: {base['best'] * 1e4:.0f} s extrapolated; target < 30 s: "
            f"{'met' if ok else 'MISSED'})"
        )

    # complex band structure, 400 frequencies, lab cell ------------------------------------
    cell = lab_cell()
    hz = np.linspace(1.0, 1000.0, 400)
    fast = timed_threads(
        lambda: complex_band_structure(cell, hz, 1920.0, method="exact"), args.repeat
    )
    base = timed_threads(lambda: complex_band_structure(cell, hz, 1920.0), args.repeat)
    ratio = base["best"] / fast["best"]
    rows.append(
        {
            "name": "complex band structure (400 f), lab cell",
            "baseline_name": "FE complex_band_structure",
            "ours": fast["best"],
            "baseline": base["best"],
            "ratio": ratio,
            "target": 0.05,
            "ok": fast["best"] < 0.05,
            "ours_threads": fast["faster"],
            "baseline_threads": base["faster"],
            "note": "vs FE on the cell mesh",
        }
    )
    print("\ncomplex band structure, lab cell, 400 frequencies, 1920 rpm, all families")
    print(f"  exact  {fmt(fast)}\n  FE     {fmt(base)}\n  speed-up {ratio:.1f}x")

    missed = [r["name"] for r in rows if not r["ok"]]
    print("\nall targets met" if not missed else f"\ntargets missed: {', '.join(missed)}")
    if args.json:
        title = "issue 10: exact kernel (cells of uniform segments) vs the FE Bloch path"
        args.json.write_text(json.dumps({"title": title, "rows": rows}, indent=2))
    return 0 if not missed else 1


if __name__ == "__main__":
    sys.exit(main())
