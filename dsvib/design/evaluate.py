"""One design -> its worst-case attenuation over targets x speeds x families x whirls.

The speed window is continuous; it is checked on a grid of :data:`RPM_POINTS` speeds when a
target is given as orders, :data:`BAND_RPM_POINTS` when every target is a fixed band. A band
target must lie inside one stop band at every grid speed. An order target k is checked on
every interval between neighbouring grid speeds r_a < r_b: the whole interval
[k r_a / 60, k r_b / 60] must lie inside one stop band at both r_a and r_b. When the band
edges vary monotonically with speed between neighbouring grid points (they do for the
designs of this package: the lateral edges move with the gyroscopic coupling, forward up and
backward down, smoothly and monotonically, which ``tests/test_design.py`` verifies on a grid
of 33 speeds), this proves that the order is blocked at every speed in between, not only at
the grid points. A band target is checked on the same grid; with monotonic edges its worst
case sits at the window's ends, which the grid contains.

The attenuation of a covered interval is the smallest attenuation of the least attenuated
wave at :data:`INTERVAL_SAMPLES` frequencies spread over it, ends included: inside one stop
band the attenuation rises from zero at each edge to one peak, so over a sub-interval it is
smallest at one of its ends.
"""

from __future__ import annotations

import numbers
from dataclasses import replace

import numpy as np

from .. import checks
from ..periodic import UnitCell
from ..periodic.results import MIN_WIDTH_HZ
from ..sections import Section
from ..units import rpm_to_rad_s
from . import kernel
from .candidate import Design
from .kernel import bands_and_attenuation, mesh_elements, whirls
from .materials import design_material
from .scores import INTERVAL_SAMPLES, Evaluation, _intervals, _summarise
from .spec import DesignSpec

RPM_POINTS = 9
"""Speeds of the grid over the window (both ends included) when a target is given as orders."""

BAND_RPM_POINTS = 3
"""Speeds of the grid when every target is a fixed band: both ends of the window, where the
worst case of a band target sits when the edges are monotonic in speed, and the middle."""


def default_rpm_points(spec: DesignSpec) -> int:
    """:data:`RPM_POINTS` if any target is an orders target, else :data:`BAND_RPM_POINTS`."""
    return RPM_POINTS if any(not t.is_band for t in spec.targets) else BAND_RPM_POINTS


EDGE_CUT = 1.05
"""The batched exact path looks for bands starting below ``EDGE_CUT`` times the highest
target frequency and does not follow a band still open there (every checked interval ends
at or below the highest target, so its coverage does not depend on what lies above)."""


def pipe_section(spec: DesignSpec) -> Section:
    return Section.hollow_circle(spec.pipe.outer_diameter, spec.pipe.inner_diameter)


def insert_section(design: Design) -> Section:
    return Section.hollow_circle(design.insert_outer_diameter, design.insert_inner_diameter)


def added_mass_per_m(spec: DesignSpec, design: Design, section: Section | None = None) -> float:
    """Mass the inserts add to the string per metre (kg/m): (rho_i A_i - rho_p A_p) L_i / L.
    ``section``: the design's insert section when the caller has it already."""
    rho_p = design_material(spec.pipe.material).density
    rho_i = design_material(design.insert_material).density
    ins = insert_section(design) if section is None else section
    extra = rho_i * ins.area - rho_p * _pipe_area(spec.pipe)
    return float(extra * design.insert_length / design.cell_length)


_PIPE_AREA: dict = {}


def _pipe_area(pipe) -> float:
    if pipe not in _PIPE_AREA:
        _PIPE_AREA[pipe] = Section.hollow_circle(pipe.outer_diameter, pipe.inner_diameter).area
    return _PIPE_AREA[pipe]


def build_cell(
    spec: DesignSpec,
    design: Design,
    fmax_hz: float | None = None,
    elements: tuple[int, int] | None = None,
) -> UnitCell:
    """The unit cell of a design (pipe, then insert), meshed for ``fmax_hz``."""
    fmax_hz = spec.fmax_hz() if fmax_hz is None else fmax_hz
    pmat = design_material(spec.pipe.material)
    imat = design_material(design.insert_material)
    ps, ins = pipe_section(spec), insert_section(design)
    pipe_len = design.cell_length - design.insert_length
    if elements is None:
        elements = (
            mesh_elements(pipe_len, ps, pmat, fmax_hz),
            mesh_elements(design.insert_length, ins, imat, fmax_hz) // 2 + 1,
        )
    return UnitCell.with_insert(
        design.cell_length,
        ps,
        design.insert_length,
        ins,
        pmat,
        shaft_elements=elements[0],
        insert_elements=elements[1],
        insert_position="end",
        insert_material=imat,
        tension=spec.tension,
        name=spec.name,
    )


def rpm_grid(spec: DesignSpec, points: int | None = None) -> np.ndarray:
    """The speeds checked (rev/min): ``points`` (default :func:`default_rpm_points`) spread
    evenly over the window, both ends included."""
    if points is None:
        points = default_rpm_points(spec)
    elif isinstance(points, bool) or not isinstance(points, numbers.Integral):
        raise TypeError(
            f"rpm_points must be an integer >= 2, got {type(points).__name__} {points!r}"
        )
    if points < 2:
        raise ValueError(f"rpm_points must be an integer >= 2, got {points}")
    points = int(points)
    lo, hi = spec.rpm
    return np.array([lo]) if lo == hi else np.linspace(lo, hi, points)


def _grid(spec: DesignSpec, rpm_points, grid) -> np.ndarray:
    """:func:`rpm_grid`, or the caller's ``grid``: one or more finite speeds >= 0 rev/min."""
    if grid is None:
        return rpm_grid(spec, rpm_points)
    out = np.atleast_1d(checks.finite_array("grid", grid))
    if out.ndim != 1 or out.size == 0 or (out < 0.0).any():
        raise ValueError(f"grid must hold one or more speeds >= 0 rev/min; got {grid!r}")
    return out


def evaluate(
    spec: DesignSpec, design: Design, rpm_points: int | None = None, grid: np.ndarray | None = None
) -> Evaluation:
    """Check one design against every target over the speed window (see the module notes).

    The scores are those of :func:`evaluate_many` for this one design; ``stop_bands`` lists
    every band starting below the highest target frequency with its true upper edge.
    """
    ev = evaluate_many(spec, [design], rpm_points, grid)[0]
    if not kernel.batch_supported():
        return ev
    grid = _grid(spec, rpm_points, grid)
    probs, labels = [], []
    segs = design_segments(spec, design)
    for family in spec.families:
        for rpm in grid:
            for whirl in whirls(family, float(rpm)) if family == "lateral" else (None,):
                probs.append((segs, family, _spin(family, whirl, float(rpm))))
                labels.append((family, whirl, float(rpm)))
    res = kernel.batch(
        probs, [np.zeros(0)] * len(probs), spec.tension, spec.fmax_hz(), MIN_WIDTH_HZ, False
    )
    bands = tuple(
        {"family": f, "whirl": w, "rpm": r, "lower_hz": float(a), "upper_hz": float(b)}
        for (f, w, r), (edges, _) in zip(labels, res, strict=True)
        for a, b in edges
    )
    return replace(ev, stop_bands=bands)


def design_segments(spec: DesignSpec, design: Design, section: Section | None = None) -> tuple:
    """The exact kernel's (pipe, insert) segments of a design's cell (the order of
    :func:`build_cell`); ``section``: the insert's, when the caller has it already."""
    imat = design_material(design.insert_material)
    ins = insert_section(design) if section is None else section
    return (
        _pipe_waves(spec.pipe).with_length(design.cell_length - design.insert_length),
        kernel.segment_waves(design.insert_length, ins, imat),
    )


_PIPE_WAVES: dict = {}


def _pipe_waves(pipe):
    """The pipe's wave properties per unit length (1 m; only the length changes between
    designs), computed once per pipe."""
    if pipe not in _PIPE_WAVES:
        section = Section.hollow_circle(pipe.outer_diameter, pipe.inner_diameter)
        _PIPE_WAVES[pipe] = kernel.segment_waves(1.0, section, design_material(pipe.material))
    return _PIPE_WAVES[pipe]


def _spin(family: str, whirl: str | None, rpm: float) -> float:
    """s |Omega| (rad/s): + forward, - backward, 0 at rest and for rods."""
    if family != "lateral" or whirl is None:
        return 0.0
    spin = abs(rpm_to_rad_s(rpm))
    return spin if whirl == "forward" else -spin


def evaluate_many(
    spec: DesignSpec,
    designs,
    rpm_points: int | None = None,
    grid: np.ndarray | None = None,
) -> list[Evaluation]:
    """:func:`evaluate` of several designs; with the exact kernel, all their wave problems
    (speeds x whirls x families) go through one batched call.

    The lateral family is solved at every grid speed and whirl direction, axial and
    torsional waves (which do not feel the spin) once per design. Bands are clipped at
    :data:`EDGE_CUT` times the highest target frequency, so ``stop_bands`` of these
    evaluations may end there (:func:`evaluate` lists true edges). On the compiled path
    (numba, a double-safe cell) a design's result depends on that design alone; on the
    NumPy path the designs of one call share a frequency grid, so it depends on its
    companions in the last bits, and callers that need reproducible bits pass fixed groups
    (the optimiser does).
    """
    grid = _grid(spec, rpm_points, grid)
    designs = list(designs)
    if not kernel.batch_supported():
        return [_evaluate_fe(spec, d, grid) for d in designs]
    ivs, template, rod_parts = _plan(spec, grid)
    probs, hz, masses = [], [], []
    for d in designs:
        ins = insert_section(d)
        masses.append(added_mass_per_m(spec, d, ins))
        segs = design_segments(spec, d, ins)
        for family, spin, f, _i, _whirl in template:
            probs.append((segs, family, spin))
            hz.append(f)
    cut = EDGE_CUT * max(spec.fmax_hz(), 1e-6)
    res = iter(kernel.batch(probs, hz, spec.tension, cut, MIN_WIDTH_HZ))
    out = []
    for d, mass in zip(designs, masses, strict=True):
        per: list[tuple[str, int, str | None, np.ndarray, np.ndarray]] = []
        for family, _, _, i, whirl in template:
            edges, att = next(res)
            if i >= 0:
                per.append((family, i, whirl, edges, att))
            else:  # a rod family: solved once, checked at every grid speed
                per += [(family, k, None, edges, att[a:b]) for k, (a, b) in enumerate(rod_parts)]
        out.append(_summarise(spec, d, grid, ivs, per, mass))
    return out


_PLANS: dict = {}


def _plan(spec: DesignSpec, grid: np.ndarray):
    """What every design of ``spec`` on ``grid`` is checked at, computed once per (targets,
    families, grid): the intervals of each grid speed, the wave problems of one design as
    (family, spin rad/s, attenuation frequencies Hz, grid index or -1 for a rod family,
    whirl), and each grid speed's slice of a rod family's frequencies."""
    key = (spec.targets, spec.families, grid.tobytes())
    if key not in _PLANS:
        s = np.linspace(0.0, 1.0, INTERVAL_SAMPLES)
        ivs = [_intervals(spec, grid, i) for i in range(grid.size)]
        hz_at = [np.concatenate([lo + (hi - lo) * s for _, lo, hi in iv]) for iv in ivs]
        rods_hz = np.concatenate(hz_at)
        ends = np.cumsum([f.size for f in hz_at]).tolist()
        rod_parts = list(zip([0, *ends[:-1]], ends, strict=True))
        template: list[tuple[str, float, np.ndarray, int, str | None]] = []
        for family in spec.families:
            if family != "lateral":
                template.append((family, 0.0, rods_hz, -1, None))
                continue
            for i, rpm in enumerate(grid):
                for whirl in whirls(family, float(rpm)):
                    template.append((family, _spin(family, whirl, float(rpm)), hz_at[i], i, whirl))
        for f in [rods_hz, *hz_at]:
            f.flags.writeable = False
        if len(_PLANS) > 64:
            _PLANS.clear()
        _PLANS[key] = (ivs, template, rod_parts)
    return _PLANS[key]


def _evaluate_fe(spec: DesignSpec, design: Design, grid: np.ndarray) -> Evaluation:
    """The finite-element path (no exact kernel): one family and speed at a time."""
    fmax = spec.fmax_hz()
    cell = build_cell(spec, design, fmax)
    s = np.linspace(0.0, 1.0, INTERVAL_SAMPLES)
    ivs = [_intervals(spec, grid, i) for i in range(grid.size)]
    per = []
    for family in spec.families:
        for i, rpm in enumerate(grid):
            hz = np.concatenate([lo + (hi - lo) * s for _, lo, hi in ivs[i]])
            # axial and torsional waves do not feel the spin: solved at rest, labelled by rpm
            spin = float(rpm) if family == "lateral" else 0.0
            for whirl, (edges, att) in bands_and_attenuation(cell, spin, family, fmax, hz).items():
                per.append((family, i, whirl, edges, att))
    return _summarise(spec, design, grid, ivs, per, added_mass_per_m(spec, design))
