"""The compiled path of the exact kernel (numba, float64), with the NumPy path as
fall-back and reference.

:func:`usable` says whether a cell may take it: numba importable (:data:`AVAILABLE`), the
cell double-safe by :func:`.precision.waves_precision` at
:data:`~.precision.DOUBLE_RTOL` (eps x stiffness ratio <= 1e-5; the lab cell of Table 3.1,
estimate 2.4e-6, is, and its compiled double edges lie within 2.8e-7 of the extended
ones; numba has no long double, so a cell past that runs on the NumPy path in extended
precision) and no Timoshenko segment. :func:`design_cell` and :func:`batch_rows` then
return the same edges as :func:`.kernel.edges` / :func:`.kernel.edges_flat` (the same
algorithm, :mod:`.jit_edges`).
"""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np

from . import kernel as _kernel

try:  # numba is a dependency; should it fail to import, everything runs on the NumPy path
    from . import jit_edges as _jit
except ImportError as exc:  # pragma: no cover - exercised by monkeypatching AVAILABLE
    _jit = None  # type: ignore[assignment]
    warnings.warn(
        f"numba could not be imported ({exc}); dsvib's exact kernel runs on its NumPy path "
        "alone: about 10x slower per cell, and a short optimisation may end on a slightly "
        "different design (the edges differ by about 1e-10). Reinstall numba to fix this.",
        RuntimeWarning,
        stacklevel=2,
    )

AVAILABLE = _jit is not None
"""True when numba imports (tests set it False to check the fall-back)."""


def usable(segs, dtype) -> bool:
    """True when the cell's :class:`~.segments.SegmentWaves` ``segs`` may use the compiled
    path at the floating type ``dtype`` chosen for it."""
    return (
        AVAILABLE and np.dtype(dtype) == np.float64 and all(s.shear_stiffness == 0.0 for s in segs)
    )


def lateral_props(segs) -> np.ndarray:
    """(n_segments, 5): L, EI, rho I, rho I_p, m of each segment."""
    return np.array(
        [
            [s.length, s.bending_stiffness, s.rotary_inertia, s.polar_inertia, s.lateral_mass]
            for s in segs
        ],
        dtype=float,
    )


def rod_props(segs, family: str) -> np.ndarray:
    """(n_segments, 5): L, sqrt(rho / E), sqrt(EA rho A), 0, 0 of each segment."""
    rows = []
    for s in segs:
        k, m = (
            (s.axial_stiffness, s.axial_inertia)
            if family == "axial"
            else (s.torsional_stiffness, s.torsional_inertia)
        )
        rows.append([s.length, math.sqrt(m / k), math.sqrt(k * m), 0.0, 0.0])
    return np.array(rows, dtype=float)


def _rods_props(segs, families) -> np.ndarray:
    """(n_families, n_segments, 5): :func:`rod_props` of each family, in one array."""
    rows = []
    for f in families:
        axial = f == "axial"
        fam = []
        for s in segs:
            k = s.axial_stiffness if axial else s.torsional_stiffness
            m = s.axial_inertia if axial else s.torsional_inertia
            fam.append((s.length, math.sqrt(m / k), math.sqrt(k * m), 0.0, 0.0))
        rows.append(fam)
    return np.array(rows, dtype=float)


def _props(segs, keys):
    if _jit is None:
        raise RuntimeError("the compiled exact kernel needs numba (pip install numba)")
    lateral = keys[0][0] == "lateral"
    if any((f == "lateral") != lateral for f, _ in keys):
        raise ValueError("keys must be all lateral or all rods (axial, torsional) in one call")
    if lateral:
        one = lateral_props(segs)
        return True, np.repeat(one[None], len(keys), axis=0)
    return False, np.stack([rod_props(segs, f) for f, _ in keys])


def attenuation(segs, keys, spins, tension: float, which, omega) -> np.ndarray:
    """Attenuation (nepers per cell) of the least attenuated wave of problem ``which[j]``
    (an index into ``keys``) at ``omega[j]`` rad/s: the batch
    attenuation of :func:`dsvib.design.kernel.batch` (0 at omega = 0)."""
    lateral, props = _props(segs, keys)
    assert _jit is not None
    return _jit.attenuation(
        lateral,
        props,
        np.asarray(spins, dtype=float),
        float(tension),
        np.asarray(which, dtype=np.int64),
        np.asarray(omega, dtype=float),
        float(_kernel.OMEGA_FLOOR),
    )


def _settings(tension, om_max, min_width, clip) -> tuple:
    """The search settings every compiled entry takes after the cell and the spins."""
    return (
        float(tension),
        float(om_max),
        float(min_width),
        bool(clip),
        float(_kernel.POINTS_PER_PI),
        int(_kernel.MIN_POINTS),
    )


def design_cell(segs, lateral, rods, tension, om_max, min_width, clip):
    """One cell's lateral and rod problems with their attenuations in one compiled call
    (:func:`.jit_edges.cell_design`): ``lateral`` a list of (spin s |Omega|, omega (rad/s)
    array) per lateral problem, ``rods`` a list of (family, omega array) per rod problem.
    Returns (lateral [(edges Hz, alpha)], rods [(edges Hz, alpha)]), the problems in order;
    the lateral problems share one grid, the rods another."""
    assert _jit is not None
    n_seg = len(segs)
    lat = lateral_props(segs)
    rod = _rods_props(segs, [f for f, _ in rods]) if rods else np.zeros((0, n_seg, 5))
    lat_om = [np.asarray(om, dtype=float) for _, om in lateral]
    rod_om = [np.asarray(om, dtype=float) for _, om in rods]
    run: Any = _jit.cell_design  # a numba dispatcher: its signature is not typed
    le, la, re, ra, status = run(
        lat,
        rod,
        np.array([sp for sp, _ in lateral], dtype=float),
        *_settings(tension, om_max, min_width, clip),
        np.array([o.size for o in lat_om], dtype=np.int64),
        np.concatenate(lat_om) if lat_om else np.zeros(0),
        np.array([o.size for o in rod_om], dtype=np.int64),
        np.concatenate(rod_om) if rod_om else np.zeros(0),
        float(_kernel.OMEGA_FLOOR),
    )
    if status:
        _too_far(om_max)
    return list(zip(le, la, strict=True)), list(zip(re, ra, strict=True))


def _too_far(om_max):
    raise ValueError(
        "a stop band that starts below fmax_hz does not close below "
        f"{100.0 * om_max / (2 * np.pi):.4g} Hz"
    )


def batch_rows(arrays, ids, rpms, spins, families, om_max, min_width, clip) -> list[tuple]:
    """The compiled path of :func:`.batch.batch_band_edges_hz` for the designs ``ids`` of the
    :class:`~.batch.SegmentArrays` ``arrays`` (double-safe, no shear flexibility): one
    compiled search per design and kind (lateral: every speed x whirl; rods), so a design's
    bands do not depend on its batch. Returns row chunks as ``batch._lateral`` /
    ``batch._rods`` do: (design, rpm_index, family, whirl, lower, upper (rad/s), open)."""
    assert _jit is not None
    lat = np.stack(
        [
            arrays.length,
            arrays.bending_stiffness,
            arrays.rotary_inertia,
            arrays.polar_inertia,
            arrays.lateral_mass,
        ],
        axis=-1,
    )
    rods = [f for f in families if f != "lateral"]
    rod_props = {}
    for f in rods:
        k, m = (
            (arrays.axial_stiffness, arrays.axial_inertia)
            if f == "axial"
            else (arrays.torsional_stiffness, arrays.torsional_inertia)
        )
        zero = np.zeros_like(k)
        rod_props[f] = np.stack([arrays.length, np.sqrt(m / k), np.sqrt(k * m), zero, zero], -1)
    keys, signed = [], []
    for j, sp in enumerate(spins):
        dirs = (("forward", sp), ("backward", -sp)) if sp > 0.0 else ((None, 0.0),)
        for w, s in dirs:
            keys.append((j, w))
            signed.append(s)
    signed_arr = np.asarray(signed, dtype=float)
    ids = np.asarray(ids, dtype=np.int64)
    if not ids.size:
        return []
    nr = len(rods)
    rod_all = (
        np.stack([rod_props[f][ids] for f in rods], axis=1)
        if rods
        else np.zeros((ids.size, 0, lat.shape[1], 5))
    )
    run: Any = _jit.batch_cells  # a numba dispatcher: its signature is not typed
    cell, prob, lo, hi, op, status = run(
        np.ascontiguousarray(lat[ids]),
        np.ascontiguousarray(rod_all),
        signed_arr,
        np.ascontiguousarray(arrays.tension[ids], dtype=float),
        *_settings(0.0, om_max, min_width, clip)[1:],
        "lateral" in families,
    )
    if status:
        _too_far(om_max)
    nk = len(keys) if "lateral" in families else 0
    # problem labels: the lateral ones (speed, whirl), then the rods (family), whose bands
    # hold at every speed
    lat_rpm = np.array([j for j, _ in keys], dtype=int)
    lat_whirl = np.array([w for _, w in keys], dtype=object)
    is_lat = prob < nk
    design = ids[cell]
    parts = [
        (
            design[is_lat],
            lat_rpm[prob[is_lat]],
            np.full(int(is_lat.sum()), "lateral", dtype=object),
            lat_whirl[prob[is_lat]],
            lo[is_lat],
            hi[is_lat],
            op[is_lat],
        )
    ]
    rod_sel = ~is_lat
    rod_family = np.array(rods, dtype=object)[prob[rod_sel] - nk] if nr else np.zeros(0, object)
    for j in range(len(rpms)):  # the rods do not feel the speed
        n = int(rod_sel.sum())
        parts.append(
            (
                design[rod_sel],
                np.full(n, j, dtype=int),
                rod_family,
                np.full(n, None, dtype=object),
                lo[rod_sel],
                hi[rod_sel],
                op[rod_sel],
            )
        )
    return [tuple(np.concatenate(col) for col in zip(*parts, strict=True))]


def warm_up() -> float:
    """Compile (or load from numba's cache) every compiled entry point on a small cell, so
    that the first real call does not pay for it; returns the seconds it took (about 20 s
    the first time on a checkout, well under 1 s once cached). A no-op without numba."""
    import time

    from ...assembly import Segment
    from ...materials import STEEL
    from ...sections import Section
    from .segments import SegmentWaves

    start = time.perf_counter()
    if _jit is None:
        return 0.0
    segs = tuple(
        SegmentWaves.of(Segment(length, Section.hollow_circle(od, 0.095), STEEL))
        for length, od in ((2.8, 0.127), (0.3, 0.2))
    )
    om = 2.0 * np.pi * np.array([5.0, 20.0])
    for fams, spins in (
        (("lateral", "lateral"), [1.0, -1.0]),
        (("axial", "torsional"), [0.0, 0.0]),
    ):
        keys = [(f, None) for f in fams]
        attenuation(segs, keys, spins, 0.0, np.array([0, 1]), om)
    design_cell(
        segs, [(1.0, om), (-1.0, om)], [("axial", om), ("torsional", om)], 0.0, 2e2, 0.01, True
    )
    rods = np.stack([rod_props(segs, f) for f in ("axial", "torsional")])[None]
    run: Any = _jit.batch_cells  # a numba dispatcher: its signature is not typed
    run(
        lateral_props(segs)[None],
        rods,
        np.array([1.0, -1.0]),
        np.zeros(1),
        *_settings(0.0, 2e2, 0.01, True)[1:],
        True,
    )
    return time.perf_counter() - start
