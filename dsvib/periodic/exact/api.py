"""Public functions of the exact kernel (cells of uniform segments, no mesh).

The low-level functions :func:`band_edges_hz`, :func:`all_band_edges_hz` and
:func:`attenuation` return plain arrays for a design optimiser's inner loop;
:func:`stop_bands` and :func:`complex_band_structure` return the same result types as the
finite-element paths (they are what ``method="exact"`` of
:func:`dsvib.periodic.stop_bands` and :func:`dsvib.periodic.complex_band_structure` call).

Every function takes, besides the cell:

beam : {"rayleigh", "euler-bernoulli", "timoshenko"} or None
    None (default) follows ``cell.beam`` and ``cell.rotary_inertia`` like the
    finite-element path. Timoshenko segments (:mod:`.timoshenko`) work below their shear
    cut-off frequency only (ValueError above it).
lateral_added_mass_per_length : float or sequence of float
    kg/m added to the translational lateral inertia of every segment (or of each segment,
    one value per segment), on top of the cell's ``fluid`` if it has one; it enters neither
    rotary inertia nor the gyroscopic moment, nor the axial and torsional families.
    Default 0.
tension : float or None
    Uniform axial force in N (tension positive, >= 0), e.g. an effective tension; None
    (default) takes the cell's (which must then be uniform).
"""

from __future__ import annotations

import numpy as np

from ... import checks
from ...assembly import Segment
from ...units import hz_to_rad_s, rpm_to_rad_s
from ..cell import FAMILIES, WHIRLS, UnitCell, as_cell
from ..complex_bands import ComplexBandStructure, WaveAttenuation
from ..results import MIN_WIDTH_HZ, StopBand, StopBands
from ..waves import DEFAULT_FMAX_HZ, normalise_families
from . import fast
from .cells import cell_tension, cell_waves
from .kernel import OMEGA_FLOOR, Problem, classify_t, edges
from .limits import check_fmax, check_low_hz, check_phase, check_result
from .precision import DOUBLE_RTOL, SINGLE_DOUBLE_RTOL, waves_precision
from .spin import check_segments_spin


def _problems(cell, rpm, families, beam, added, tension, whirl=WHIRLS, precision="extended"):
    """(cell, [(Problem, [(family, whirl), ...]), ...]); ``whirl`` (one name) limits a
    spinning lateral family to that direction; ``precision`` as :func:`all_band_edges_hz`."""
    cell = as_cell(cell)
    rpm = checks.real("rpm", rpm)
    segs = cell_waves(cell, beam, added)
    check_segments_spin(segs, rpm)
    dt = waves_precision(segs, precision)
    force = cell_tension(cell, tension)
    spin = abs(rpm_to_rad_s(rpm))
    out = []
    fams = normalise_families(families)
    if "lateral" in fams:
        if spin > 0.0:
            chosen = (whirl,) if isinstance(whirl, str) else tuple(whirl)
            dirs = [w for w in WHIRLS if w in chosen]
            signs = {WHIRLS[0]: spin, WHIRLS[1]: -spin}
            out.append(
                (
                    Problem.of(segs, ("lateral",) * len(dirs), [signs[w] for w in dirs], force, dt),
                    [("lateral", w) for w in dirs],
                )
            )
        else:
            out.append((Problem.of(segs, ("lateral",), [0.0], force, dt), [("lateral", None)]))
    rods = tuple(f for f in fams if f != "lateral")
    if rods:  # axial and torsional share one batch
        prob = Problem.of(segs, rods, [0.0] * len(rods), force, dt)
        out.append((prob, [(f, None) for f in rods]))
    return cell, rpm, out, segs


def _check_whirl(family: str, whirl, rpm: float):
    checks.choice("family", family, FAMILIES)
    allowed = WHIRLS if (family == "lateral" and rpm != 0.0) else (None,)
    if whirl not in allowed:
        raise ValueError(
            f"whirl must be one of {', '.join(map(repr, allowed))} for {family} "
            f"waves at {rpm:g} rpm; got {whirl!r}"
        )


def all_band_edges_hz(
    cell,
    rpm: float = 0.0,
    families=FAMILIES,
    fmax_hz: float = DEFAULT_FMAX_HZ,
    *,
    beam: str | None = None,
    lateral_added_mass_per_length=0.0,
    tension=None,
    min_width_hz: float = MIN_WIDTH_HZ,
    precision: str = "auto",
    _whirl=WHIRLS,
) -> dict:
    """Stop-band edges of every family and whirl at once: ``{(family, whirl): (n, 2) Hz}``.

    Both whirl directions are evaluated in one batch. Every band starting below ``fmax_hz``
    is included with its true upper edge. ``precision`` ("auto", "double" or "extended") is
    the floating type of the condensation; "auto" takes double where the cell's stiffness
    ratio says it is clean: to 1e-5 on the compiled path (:mod:`.fast`, numba, as a batch,
    :data:`~.precision.DOUBLE_RTOL`; the lab cell of Table 3.1 then runs in double, 2.8e-7
    from extended), to 1e-8 on the NumPy path (:data:`~.precision.SINGLE_DOUBLE_RTOL`,
    where double would cost more regula-falsi steps than it saves). For many designs or speeds at
    once, and to stop following bands at ``fmax_hz``, see :func:`~.batch.batch_band_edges_hz`.
    """
    fmax_hz = checks.positive("fmax_hz", fmax_hz)
    min_w = hz_to_rad_s(checks.non_negative("min_width_hz", min_width_hz))
    fast_out = _compiled_edges_hz(
        cell, rpm, families, fmax_hz, beam, lateral_added_mass_per_length, tension, min_w,
        precision, _whirl,
    )  # fmt: skip
    if fast_out is not None:
        return fast_out
    _, _, probs, segs = _problems(
        cell, rpm, families, beam, lateral_added_mass_per_length, tension, _whirl, precision
    )
    check_fmax(fmax_hz, segs, probs[0][0].dtype)
    check_phase(segs, rpm, float(probs[0][0].tensions[0]), fmax_hz, "fmax_hz")
    out = {}
    for prob, keys in probs:
        for key, e in zip(keys, edges(prob, hz_to_rad_s(fmax_hz), min_w), strict=True):
            out[key] = e / (2.0 * np.pi)
    return out


def _compiled_edges_hz(
    cell, rpm, families, fmax_hz, beam, added, tension, min_w, precision, whirl, rtol=DOUBLE_RTOL
):
    """:func:`all_band_edges_hz` on the compiled path (:mod:`.fast`), or None where the cell
    may not take it (numba missing, extended precision needed at ``rtol``, Timoshenko
    segments)."""
    if not fast.AVAILABLE:
        return None
    cell = as_cell(cell)
    rpm = checks.real("rpm", rpm)
    segs = cell_waves(cell, beam, added)
    check_segments_spin(segs, rpm)
    # compiled, double costs no more than extended would (the extra regula-falsi steps near
    # a round-off-limited edge are cheap), so the batch threshold applies, not the NumPy
    # single-cell one
    if not fast.usable(segs, waves_precision(segs, precision, rtol)):
        return None
    check_fmax(fmax_hz, segs, np.float64)
    force = cell_tension(cell, tension)
    check_phase(segs, rpm, force, fmax_hz, "fmax_hz")
    spin = abs(rpm_to_rad_s(rpm))
    fams = normalise_families(families)
    lat_keys: list = []
    signs: list = []
    if "lateral" in fams:
        if spin > 0.0:
            chosen = (whirl,) if isinstance(whirl, str) else tuple(whirl)
            lat_keys = [("lateral", w) for w in WHIRLS if w in chosen]
            signs = [spin if w == WHIRLS[0] else -spin for _, w in lat_keys]
        else:
            lat_keys, signs = [("lateral", None)], [0.0]
    rods = [f for f in fams if f != "lateral"]
    none = np.zeros(0)
    # one compiled call for both kinds (the lateral problems share a grid, the rods another,
    # as two separate compiled searches would: the same edges); no attenuation asked
    lat_res, rod_res = fast.design_cell(
        segs,
        [(s, none) for s in signs],
        [(f, none) for f in rods],
        force,
        hz_to_rad_s(fmax_hz),
        min_w,
        False,
    )
    out = {key: e for key, (e, _) in zip(lat_keys, lat_res, strict=True)}
    out.update({(f, None): e for f, (e, _) in zip(rods, rod_res, strict=True)})
    return out


def band_edges_hz(
    cell,
    rpm: float = 0.0,
    family: str = "lateral",
    whirl: str | None = None,
    fmax_hz: float = DEFAULT_FMAX_HZ,
    **kwargs,
) -> np.ndarray:
    """(n, 2) stop-band edges in Hz of one family and whirl direction (see
    :func:`all_band_edges_hz` for the keywords). ``whirl`` is None at rest and for axial and
    torsional waves, "forward" or "backward" for lateral waves of a spinning cell."""
    rpm = checks.real("rpm", rpm)
    _check_whirl(family, whirl, rpm)
    return all_band_edges_hz(cell, rpm, (family,), fmax_hz, _whirl=whirl or WHIRLS, **kwargs)[
        (family, whirl)
    ]


def _mu(prob: Problem, p: int, hz: np.ndarray):
    omega = hz_to_rad_s(hz)
    om = np.where(omega > 0.0, omega, OMEGA_FLOOR)
    t = prob.t(om, np.full(om.size, p))
    return classify_t(t, omega)


def _check_hz(hz) -> np.ndarray:
    hz = checks.finite_array("hz", np.atleast_1d(hz), ndim=1)
    if hz.size and hz.min() < 0.0:
        raise ValueError(f"hz must be >= 0, got a minimum of {hz.min():g}")
    return hz.astype(float)


def attenuation(
    cell, hz, rpm: float = 0.0, family: str = "lateral", whirl: str | None = None, **kwargs
) -> np.ndarray:
    """Attenuation of the least attenuated wave in nepers per cell at ``hz`` (0 in pass
    bands), shape (n,). Keywords as :func:`all_band_edges_hz` (beam, added mass, tension)."""
    hz = _check_hz(hz)
    rpm = checks.real("rpm", rpm)
    _check_whirl(family, whirl, rpm)
    _, _, probs, segs = _problems(cell, rpm, (family,), **_kw(kwargs), whirl=whirl or WHIRLS)
    prob, keys = probs[0]
    check_low_hz(hz, segs, prob.dtype)
    if hz.size:
        check_phase(segs, rpm, float(probs[0][0].tensions[0]), float(hz.max()), "hz")
    mu, _ = _mu(prob, keys.index((family, whirl)), hz)
    check_result(mu, hz)
    return mu.real[:, 0]


def _kw(kwargs) -> dict:
    allowed = {"beam", "lateral_added_mass_per_length", "tension"}
    bad = set(kwargs) - allowed
    if bad:
        raise TypeError(
            f"unexpected keyword(s) {', '.join(sorted(bad))}; allowed: {', '.join(sorted(allowed))}"
        )
    return {
        "beam": kwargs.get("beam"),
        "added": kwargs.get("lateral_added_mass_per_length", 0.0),
        "tension": kwargs.get("tension"),
    }


def complex_band_structure(
    cell, hz, rpm: float = 0.0, families=FAMILIES, **kwargs
) -> ComplexBandStructure:
    """alpha(omega), beta(omega) of every family (and whirl) from the exact kernel, as
    :func:`dsvib.periodic.complex_band_structure`."""
    hz = _check_hz(hz)
    cell, rpm, probs, segs = _problems(cell, rpm, families, **_kw(kwargs))
    waves = []
    if hz.size:
        check_phase(segs, rpm, float(probs[0][0].tensions[0]), float(hz.max()), "hz")
    for prob, keys in probs:
        check_low_hz(hz, segs, prob.dtype)
        for p, (fam, whirl) in enumerate(keys):
            mu, prop = _mu(prob, p, hz)
            check_result(mu, hz)
            waves.append(WaveAttenuation(fam, whirl, hz, mu, prop))
    return ComplexBandStructure(cell, rpm, hz, tuple(waves))


def _edge_kls(prob: Problem, p: int, edge: np.ndarray) -> np.ndarray:
    """kL of the Bloch wave at each edge (rad/s): 0 or pi where (t - 2) or (t + 2) vanishes,
    arccos(t / 2) of the coalescing pair where the discriminant does (the edge function
    that falls most from 1e-6 outside the edge to the edge itself)."""
    which = np.full(edge.size, p)
    _, g_at = prob.state(edge, which)
    _, g_near = prob.state(edge * (1.0 + 1e-6), which)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.abs(g_at.astype(float)) / np.abs(g_near.astype(float))
    kind = np.argmin(np.where(np.isfinite(ratio), ratio, np.inf), axis=1)
    t = prob.t(edge, which)[:, 0]
    inner = np.arccos(np.clip(t.real / 2.0, -1.0, 1.0))
    return np.where(kind == 0, 0.0, np.where(kind == 1, np.pi, inner))


def stop_bands(
    cell,
    rpm: float = 0.0,
    fmax_hz: float = DEFAULT_FMAX_HZ,
    families=FAMILIES,
    min_width_hz: float = MIN_WIDTH_HZ,
    **kwargs,
) -> StopBands:
    """Stop bands from the exact kernel, as :func:`dsvib.periodic.stop_bands` (method
    ``"exact"``), with the kL at each edge and the largest attenuation inside (41 samples)."""
    fmax_hz = checks.positive("fmax_hz", fmax_hz)
    min_w = hz_to_rad_s(checks.non_negative("min_width_hz", min_width_hz))
    kw = _kw(kwargs)
    cell, rpm, probs, segs = _problems(cell, rpm, families, **kw)
    check_fmax(fmax_hz, segs, probs[0][0].dtype)
    check_phase(segs, rpm, float(probs[0][0].tensions[0]), fmax_hz, "fmax_hz")
    # the edges on the compiled path where the cell is clean in double even for the NumPy
    # single-cell test (the kL at each edge is read from the edge functions just at and 1e-6
    # beyond the edge, which needs the edge closer than double gives the lab cell: 5e-7
    # there); the kL and the attenuation inside stay on the NumPy path, one pass each
    fast_edges = _compiled_edges_hz(
        cell, rpm, families, fmax_hz, kw["beam"], kw["added"], kw["tension"], min_w, "auto",
        WHIRLS, SINGLE_DOUBLE_RTOL,
    )  # fmt: skip
    bands = []
    frac = np.linspace(0.02, 0.98, 41)
    for prob, keys in probs:
        found = (
            edges(prob, hz_to_rad_s(fmax_hz), min_w)
            if fast_edges is None
            else [hz_to_rad_s(fast_edges[k]) for k in keys]
        )
        for p, (key, e) in enumerate(zip(keys, found, strict=True)):
            if not e.size:
                continue
            kls = _edge_kls(prob, p, e.ravel()).reshape(-1, 2)
            inside = (e[:, :1] + (e[:, 1:] - e[:, :1]) * frac[None, :]).ravel()
            mu, _ = classify_t(prob.t(inside, np.full(inside.size, p)), inside)
            alpha = mu.real[:, 0].reshape(len(e), frac.size)
            for j, (lo, hi) in enumerate(e):
                kl = kls[j]
                k = int(np.argmax(alpha[j]))
                bands.append(
                    StopBand(
                        key[0],
                        key[1],
                        lo / (2 * np.pi),
                        hi / (2 * np.pi),
                        kl[0],
                        kl[1],
                        float(alpha[j, k]),
                        float(inside.reshape(len(e), -1)[j, k] / (2 * np.pi)),
                    )
                )
    order = {k: i for i, k in enumerate(k for _, keys in probs for k in keys)}
    bands.sort(key=lambda b: (order[(b.family, b.whirl)], b.lower_hz))
    return StopBands(tuple(bands), rpm, fmax_hz, "exact", cell)


def segments_cell(
    segments, tension: float = 0.0, rotary_inertia: bool = True, name: str = "cell"
) -> UnitCell:
    """A :class:`UnitCell` from segments for the exact kernel (no mesh is ever built; the
    segments' ``elements`` only matter if the cell is also given to the FE path)."""
    segs = tuple(segments)
    for i, s in enumerate(segs):
        if not isinstance(s, Segment):
            raise TypeError(f"segments[{i}] must be a Segment, got {type(s).__name__}")
    return UnitCell(segs, tension=tension, rotary_inertia=rotary_inertia, name=name)
