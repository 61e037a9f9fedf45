"""Many designs x speeds through any executor, into a pandas DataFrame.

:func:`sweep` makes one task per chunk of designs; each task checks its designs at every
speed (with the exact kernel: all of them in one batched call). Tasks go to
``executor.submit`` (a ``concurrent.futures`` executor, e.g. ``ProcessPoolExecutor``, or a
``dask.distributed.Client``, whose ``get_executor()`` is used) and their results are put
back in submission order; the chunks depend only on the number of designs, so the table is
the same, bit for bit, whatever ran it. Serial (no executor) is the default.
"""

from __future__ import annotations

import math
from concurrent.futures import as_completed

import numpy as np

from .. import checks
from ..periodic.results import MIN_WIDTH_HZ
from . import kernel
from .candidate import Design
from .evaluate import _spin, added_mass_per_m, build_cell, design_segments, insert_section
from .kernel import bands_and_attenuation, whirls
from .scores import INTERVAL_SAMPLES, _score
from .spec import VARIABLES, DesignSpec, load_design

COLUMNS = (
    "design",
    *VARIABLES,
    "insert_material",
    "added_mass_kg_per_m",
    "rpm",
    "family",
    "whirl",
    "covered",
    "worst_attenuation_db_per_cell",
    "n_stop_bands",
)

PROGRESS_AFTER = 8
"""Show a progress bar (tqdm) from this many tasks on, unless told otherwise."""


def _intervals_at(spec: DesignSpec, rpm: float) -> list[tuple[float, float]]:
    """(lower, upper) Hz of every target at one speed (an order is one frequency)."""
    out: list[tuple[float, float]] = []
    for t in spec.targets:
        if t.is_band:
            out.append((t.lower_hz, t.upper_hz))
        else:
            out += [(k * rpm / 60.0, k * rpm / 60.0) for k in t.orders]
    return out


def _row(spec, index, design, mass, rpm, family, whirl, edges, att, ivs) -> dict:
    """One row; ``design`` a :class:`Design` or its :meth:`Design.to_dict`."""
    edges = np.asarray(edges, dtype=float).reshape(-1, 2)
    att = np.asarray(att, dtype=float).reshape(len(ivs), INTERVAL_SAMPLES)
    scores = [_score(edges, lo, hi, a) for (lo, hi), a in zip(ivs, att, strict=True)]
    worst = min(sc for _, sc in scores)
    return {
        "design": index,
        **(design if isinstance(design, dict) else design.to_dict()),
        "added_mass_kg_per_m": mass,
        "rpm": float(rpm),
        "family": family,
        "whirl": whirl if whirl is not None else "",
        "covered": all(c for c, _ in scores),
        "worst_attenuation_db_per_cell": max(worst, 0.0),
        "n_stop_bands": int(edges.shape[0]),
    }


def _rows_one(spec: DesignSpec, index: int, design: Design, rpms) -> list[dict]:
    """Rows (one per speed, family and whirl) of one design at the given speeds, one
    family and speed at a time (the path without the exact kernel's batches)."""
    fmax = spec.fmax_hz()
    cell = build_cell(spec, design, fmax)
    mass = added_mass_per_m(spec, design)
    s = np.linspace(0.0, 1.0, INTERVAL_SAMPLES)
    rows = []
    for rpm in rpms:
        ivs = _intervals_at(spec, rpm)
        hz = np.concatenate([lo + (hi - lo) * s for lo, hi in ivs])
        for family in spec.families:
            spin = float(rpm) if family == "lateral" else 0.0
            for whirl, (edges, att) in bands_and_attenuation(cell, spin, family, fmax, hz).items():
                rows.append(_row(spec, index, design, mass, rpm, family, whirl, edges, att, ivs))
    return rows


def _rows_batched(spec: DesignSpec, start: int, designs, rpms) -> list[dict]:
    """The rows of a chunk of designs from one batched call of the exact kernel (same
    checks and true band edges below the highest target as :func:`_rows_one`)."""
    s = np.linspace(0.0, 1.0, INTERVAL_SAMPLES)
    ivs = [_intervals_at(spec, rpm) for rpm in rpms]
    hz_at = [np.concatenate([lo + (hi - lo) * s for lo, hi in iv]) for iv in ivs]
    probs, hz, keys = [], [], []
    masses, fields = [], []
    for i, d in enumerate(designs):
        ins = insert_section(d)
        masses.append(added_mass_per_m(spec, d, ins))
        fields.append(d.to_dict())
        segs = design_segments(spec, d, ins)
        for r, rpm in enumerate(rpms):
            for family in spec.families:
                spin = float(rpm) if family == "lateral" else 0.0
                for whirl in whirls(family, spin):
                    probs.append((segs, family, _spin(family, whirl, spin)))
                    hz.append(hz_at[r])
                    keys.append((i, r, family, whirl))
    res = kernel.batch(probs, hz, spec.tension, spec.fmax_hz(), MIN_WIDTH_HZ, clip=False)
    return [
        _row(spec, start + i, fields[i], masses[i], rpms[r], f, w, edges, att, ivs[r])
        for (i, r, f, w), (edges, att) in zip(keys, res, strict=True)
    ]


def _task(args) -> list[dict]:
    spec, start, designs, rpms = args
    if kernel.batch_supported():
        return _rows_batched(spec, start, designs, rpms)
    out = []
    for i, d in enumerate(designs):
        out += _rows_one(spec, start + i, d, rpms)
    return out


def sweep(
    spec,
    designs,
    rpm=None,
    *,
    executor=None,
    chunksize: int | None = None,
    progress: bool | None = None,
    output=None,
):
    """Evaluate ``designs`` at speeds ``rpm``: a DataFrame, one row per design, speed,
    family and whirl.

    Parameters
    ----------
    spec : DesignSpec, design file or design preset
        The pipe, families, targets and tension; its bounds are not used.
    designs : sequence of Design
    rpm : sequence of float, optional
        Speeds (rev/min); default: 9 speeds spread over the design's window.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Default: serial, in this process.
    chunksize : int, optional
        Designs per task (default: about four tasks per design-worker, at most 32 designs).
    progress : bool, optional
        A tqdm bar; default: when there are at least :data:`PROGRESS_AFTER` tasks.
    output : path, optional
        Also write the table to this Parquet file.

    Returns
    -------
    pandas.DataFrame
        Columns :data:`COLUMNS`; ``whirl`` is ``""`` at rest and for axial/torsional rows.
        ``covered`` says whether every target frequency at that speed lies in a stop band;
        ``worst_attenuation_db_per_cell`` is the least attenuation over them (0 if not).
    """
    import pandas as pd

    spec = load_design(spec)
    designs = list(designs)
    for i, d in enumerate(designs):
        if not isinstance(d, Design):
            raise TypeError(f"designs[{i}] must be a Design, got {type(d).__name__}")
    if rpm is None:
        lo, hi = spec.rpm
        rpm = [lo] if lo == hi else np.linspace(lo, hi, 9)
    rpms = [float(r) for r in np.atleast_1d(np.asarray(rpm, dtype=float))]
    if not rpms or not all(math.isfinite(r) and r >= 0 for r in rpms):
        raise ValueError(f"rpm must be finite speeds >= 0 rev/min; got {rpm!r}")
    if chunksize is None:
        chunksize = max(1, min(32, math.ceil(len(designs) / 8)))
    chunksize = checks.positive_int("chunksize", chunksize)
    tasks = [(spec, s, designs[s : s + chunksize], rpms) for s in range(0, len(designs), chunksize)]
    if progress is None:
        progress = len(tasks) >= PROGRESS_AFTER
    if executor is None:
        if progress:
            from tqdm.auto import tqdm

            results = [_task(t) for t in tqdm(tasks, desc="sweep", unit="task")]
        else:
            results = [_task(t) for t in tasks]
    else:
        if hasattr(executor, "get_executor"):  # dask.distributed.Client
            executor = executor.get_executor()
        futures = [executor.submit(_task, t) for t in tasks]
        done = as_completed(futures)
        if progress:
            from tqdm.auto import tqdm

            done = tqdm(done, total=len(futures), desc="sweep", unit="task")
        for _ in done:
            pass
        results = [f.result() for f in futures]
    frame = pd.DataFrame([r for rows in results for r in rows], columns=list(COLUMNS))
    if output is not None:
        frame.to_parquet(output, index=False)
    return frame


def design_grid(spec, points: int = 5) -> list[Design]:
    """A full-factorial grid of designs over the spec's bounds (``points`` per free variable,
    every listed insert material)."""
    import itertools

    spec = load_design(spec)
    axes = [
        np.linspace(spec.bounds[v][0], spec.bounds[v][1], points).tolist()
        if v in spec.free
        else [spec.bounds[v][0]]
        for v in VARIABLES
    ]
    return [
        Design(**{v: float(x) for v, x in zip(VARIABLES, combo, strict=True)}, insert_material=m)
        for m in spec.insert_materials
        for combo in itertools.product(*axes)
    ]
