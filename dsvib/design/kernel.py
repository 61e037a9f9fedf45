"""The one place where the design code meets the band-structure solver.

:func:`bands_and_attenuation` returns, for one cell, speed and family, the stop-band edges
and the attenuation of the least attenuated wave at given frequencies, whirl by whirl. It
uses the exact kernel for cells of uniform segments (``dsvib.periodic.exact``): every
designed cell is one. The finite-element Bloch path (``dsvib.periodic.stop_bands``,
``complex_band_structure``) is the benchmark's baseline (:data:`_exact` set to None).

:func:`batch` is the optimiser's inner loop: many wave problems (cells x speeds x whirl
directions x families) in one call of the exact kernel's batched edge search, with the
bands clipped just above the highest frequency that matters (a band still open there is not
followed to its true upper edge, which no check needs), and the attenuation at each
problem's own frequencies. :func:`batch_supported` is False only while the baseline is
switched on.
"""

from __future__ import annotations

import math
from types import ModuleType
from typing import Any

import numpy as np

from ..periodic import UnitCell, complex_band_structure, stop_bands
from ..periodic import exact as _exact_module
from ..periodic.exact import fast as _fast
from ..periodic.exact import kernel as _exact_kernel
from ..periodic.exact import segments as _exact_segments
from ..periodic.exact.precision import DOUBLE_RTOL, waves_precision

_exact: ModuleType | None = _exact_module
"""The exact kernel (issue 10, item 1). Setting it to None switches
:func:`bands_and_attenuation` and the batches to the finite-element Bloch path: that is how
``bench/bench_design.py`` measures its baseline in the same run."""

KERNEL = "exact"
"""The solver :func:`bands_and_attenuation` uses by default (see :data:`_exact`)."""

ELEMENTS_PER_WAVELENGTH = 10
"""FE mesh of a designed cell: at least this many elements per flexural wavelength at the
highest target frequency (cubic beam elements: edge errors of order 1e-5 relative)."""


def whirls(family: str, rpm: float) -> tuple[str | None, ...]:
    """The whirl labels of one family at one speed (None at rest and for axial/torsional)."""
    return ("forward", "backward") if family == "lateral" and rpm != 0.0 else (None,)


def bands_and_attenuation(
    cell: UnitCell, rpm: float, family: str, fmax_hz: float, hz: np.ndarray
) -> dict:
    """``{whirl: (edges (n, 2) in Hz, attenuation at hz in nepers/cell)}`` of one family."""
    if _exact is not None:
        ws = whirls(family, rpm)
        both = _exact.all_band_edges_hz(cell, rpm, (family,), fmax_hz)  # both whirls at once
        edges = {w: both[(family, w)] for w in ws}
        return {
            w: (edges[w], np.asarray(_exact.attenuation(cell, hz, rpm, family, w), float))
            for w in ws
        }
    sb = stop_bands(cell, rpm=rpm, fmax_hz=fmax_hz, families=(family,), method="bloch")
    cbs = complex_band_structure(cell, hz, rpm=rpm, families=(family,))
    return {
        w: (sb.select(family, w).edges_hz, cbs.select(family, w).attenuation)
        for w in whirls(family, rpm)
    }


def mesh_elements(length: float, section, material, fmax_hz: float) -> int:
    """Elements for a uniform piece so that :data:`ELEMENTS_PER_WAVELENGTH` hold at fmax."""
    omega = 2.0 * math.pi * max(fmax_hz, 1e-9)
    ei = material.youngs_modulus * section.second_moment_y
    k = (omega**2 * material.density * section.area / ei) ** 0.25
    wavelength = 2.0 * math.pi / k
    return max(2, math.ceil(ELEMENTS_PER_WAVELENGTH * length / wavelength))


# --------------------------------------------------------------------------- batches


def batch_supported() -> bool:
    """True unless the finite-element baseline is switched on (:data:`_exact` None).

    (The kernel's public batch, ``batch_band_edges_hz``, returns edges only; the design checks
    also need the attenuation at the targets, so :func:`batch` builds the kernel's problems
    itself and asks the same problems for both.)"""
    return _exact is not None


def segment_waves(length: float, section, material, beam: str = "rayleigh"):
    """The exact kernel's per-segment wave properties of one uniform piece."""
    from ..assembly import Segment

    return _exact_segments.SegmentWaves.of(Segment(length, section, material), beam)


def _dtype_of(segs):
    """The condensation's floating type of one cell: the exact kernel's choice
    (``waves_precision``: double where its stiffness-ratio estimate says it is safe to
    :data:`~dsvib.periodic.exact.precision.DOUBLE_RTOL`, as in the kernel's batches)."""
    return waves_precision(segs, "auto", DOUBLE_RTOL)


def batch(
    problems: list[tuple[tuple, str, float]],
    hz: list[np.ndarray],
    tension: float,
    fmax_hz: float,
    min_width_hz: float,
    clip: bool = True,
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Stop-band edges (Hz) and attenuation (nepers/cell) of many wave problems at once.

    Parameters
    ----------
    problems : list of (segments, family, spin)
        ``segments`` a tuple of the kernel's ``SegmentWaves`` (top down), ``family`` a wave
        family, ``spin`` the signed whirl speed s |Omega| in rad/s (lateral; 0 for rods and at
        rest).
    hz : list of ndarray
        The frequencies at which each problem's attenuation is wanted.
    tension : float
        Axial force, N.
    fmax_hz : float
        Bands starting below it are found; with ``clip`` a band still open just above it is
        returned with ``fmax_hz`` as its upper edge, without ``clip`` with its true one.
    min_width_hz : float
        Narrower bands are dropped.
    clip : bool
        See ``fmax_hz`` (default True: the cheaper search of the optimiser).

    Returns
    -------
    list of (edges (n, 2) Hz, attenuation (m,)), one per problem, in order.
    """
    out: list[Any] = [None] * len(problems)
    groups: dict[tuple[bool, int, Any], list[int]] = {}
    # the compiled path, one cell at a time (its lateral and rod problems in one call)
    compiled: dict[int, list[int]] = {}
    seen: dict[int, tuple[Any, bool]] = {}
    for i, (segs, family, _) in enumerate(problems):
        if id(segs) not in seen:
            dtype = _dtype_of(segs)
            seen[id(segs)] = (dtype, _fast.usable(segs, dtype))
        dtype, fast = seen[id(segs)]
        lateral = family == "lateral"
        if fast:
            compiled.setdefault(id(segs), []).append(i)
        else:
            groups.setdefault((lateral, len(segs), dtype), []).append(i)
    for sub in compiled.values():
        for i, res in _compiled(problems, sub, hz, tension, fmax_hz, min_width_hz, clip):
            out[i] = res
    k = _exact_kernel
    two_pi = 2.0 * math.pi
    for (lateral, _n, dtype), idx in groups.items():
        cells = [problems[i][0] for i in idx]
        if lateral:
            names = _exact_segments.SegmentStack.FIELDS
            arrays = {n: np.array([[getattr(s, n) for s in c] for c in cells]).T for n in names}
        else:
            const = np.array(
                [
                    [_exact_segments.rod_constants(s, problems[i][1]) for s in c]
                    for i, c in zip(idx, cells, strict=True)
                ]
            )
            arrays = {
                "length": np.array([[s.length for s in c] for c in cells]).T,
                "slowness": const[:, :, 0].T,
                "impedance": const[:, :, 1].T,
            }
        spins = [problems[i][2] for i in idx] if lateral else 0.0
        prob = k.Problem(lateral, arrays, spins, tension, dtype)
        owner, e, _open = k.edges_flat(prob, two_pi * fmax_hz, two_pi * min_width_hz, clip=clip)
        e = np.asarray(e, dtype=float) / two_pi
        sizes = [np.size(hz[i]) for i in idx]
        if not sum(sizes):
            for j, i in enumerate(idx):
                out[i] = (e[owner == j].reshape(-1, 2), np.zeros(0))
            continue
        f = np.concatenate([np.asarray(hz[i], dtype=float).ravel() for i in idx])
        which = np.repeat(np.arange(len(idx)), sizes)
        om = two_pi * f
        floor = k.OMEGA_FLOOR
        t = prob.t(np.where(om > 0.0, om, floor), which)
        mu, _ = k.classify_t(t, om)
        alpha = np.split(np.asarray(mu.real[:, 0], dtype=float), np.cumsum(sizes)[:-1])
        for j, i in enumerate(idx):
            out[i] = (e[owner == j].reshape(-1, 2), alpha[j])
    return out


def _compiled(problems, idx, hz, tension, fmax_hz, min_width_hz, clip):
    """:func:`batch` of the problems ``idx`` of one cell on the compiled path of the exact
    kernel (``dsvib.periodic.exact.fast``: the same edge search, float64, no NumPy per-call
    overhead): (index, (edges Hz, attenuation)) of each. The lateral problems share one
    frequency grid, the rods another (as a batch does on the NumPy path), so a design's
    result depends on that design alone."""
    two_pi = 2.0 * math.pi
    lat = [i for i in idx if problems[i][1] == "lateral"]
    rod = [i for i in idx if problems[i][1] != "lateral"]
    lat_res, rod_res = _fast.design_cell(
        problems[idx[0]][0],
        [(problems[i][2], two_pi * hz[i]) for i in lat],
        [(problems[i][1], two_pi * hz[i]) for i in rod],
        tension,
        two_pi * fmax_hz,
        two_pi * min_width_hz,
        clip,
    )
    return [*zip(lat, lat_res, strict=True), *zip(rod, rod_res, strict=True)]
