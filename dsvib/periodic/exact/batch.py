"""Many designs and speeds in one NumPy pass: the exact kernel for optimisers and sweeps.

A design evaluation of one cell costs a fixed number of NumPy calls (grid, count refinement,
one k-section pass, a few regula-falsi steps, each a few hundred array operations) whatever
the number of frequencies in them, so a single cell is bound by per-call overhead. Here the
segments of N designs are arrays of shape (N, n_segments) (:class:`SegmentArrays`) and every
design x speed x family x whirl direction is one problem of the same batched search
(:func:`~.kernel.edges_flat`): the overhead is paid once per batch. Designs of a batch must
have the same number of segments (a pipe with one insert always has two: the bands of a cell
do not depend on where in it the insert sits).

Precision
    The condensation is done in double precision where :func:`precision_of` estimates that
    it is safe and in extended precision otherwise. The estimate: the relative error of an
    edge is of order eps * kappa, kappa the ratio of the largest to the smallest static
    stiffness of the segments (bending EI / L^3, rod EA / L and GJ / L), which measures how
    much the Schur complement cancels. Double is used where eps_64 * kappa <=
    :data:`DOUBLE_RTOL`; the lab cell (6.35 mm x 50.8 mm discs on a 3.175 mm rod, kappa =
    1.1e10, estimate 2.4e-6) is then computed in double, measured 3.6e-7 from the
    extended-precision edges (110 random pipe-and-insert cells: 5e-11).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import checks
from ...materials import Material
from ...units import hz_to_rad_s, rpm_to_rad_s
from ..cell import FAMILIES, WHIRLS, UnitCell, as_cell
from ..results import MIN_WIDTH_HZ
from ..waves import DEFAULT_FMAX_HZ, EXTENDED, normalise_families
from . import fast
from .batch_edges import BatchEdges, broadcast_named
from .cells import cell_tension, cell_waves
from .kernel import Problem, edges_flat
from .precision import (
    batch_low_frequency_limit_hz,
    precision_of,
)
from .segments import SegmentStack
from .spin import check_spin, spin_limit_rpm

CHUNK_PROBLEMS = 500
"""Problems (design x speed x whirl) searched together: larger batches spill out of the CPU
caches (measured on 1000 designs: 10-20 % slower in one piece than in chunks of 100-250
designs)."""

_FIELDS = (
    "length",
    "axial_stiffness",
    "axial_inertia",
    "torsional_stiffness",
    "torsional_inertia",
    "bending_stiffness",
    "lateral_mass",
    "rotary_inertia",
    "polar_inertia",
    "shear_stiffness",
)
_POSITIVE = {"length", "axial_stiffness", "axial_inertia", "torsional_stiffness"}
_POSITIVE |= {"torsional_inertia", "bending_stiffness", "lateral_mass"}


@dataclass(frozen=True)
class SegmentArrays:
    """The wave properties of the segments of N designs, each an array (N, n_segments), SI
    per unit length (as :class:`~.segments.SegmentWaves`), plus the axial force of each
    design (``tension``, (N,), N, >= 0), and ``shear_stiffness`` kappa G A (N; 0, the
    default, for beams rigid in shear, > 0 for Timoshenko segments). Segments run from the
    cell's upper face down."""

    length: np.ndarray
    axial_stiffness: np.ndarray
    axial_inertia: np.ndarray
    torsional_stiffness: np.ndarray
    torsional_inertia: np.ndarray
    bending_stiffness: np.ndarray
    lateral_mass: np.ndarray
    rotary_inertia: np.ndarray
    polar_inertia: np.ndarray
    tension: np.ndarray
    shear_stiffness: np.ndarray | float = 0.0

    def __post_init__(self):
        shape = np.shape(self.length)
        if len(shape) != 2 or shape[0] < 1 or shape[1] < 1:
            raise ValueError(f"length must be an (N, n_segments) array, got shape {shape}")
        for name in _FIELDS:
            a = checks.finite_array(name, getattr(self, name))
            a = broadcast_named(name, a, shape) if a.shape != shape else a
            if (a <= 0.0).any() if name in _POSITIVE else (a < 0.0).any():
                sign = "> 0" if name in _POSITIVE else ">= 0"
                raise ValueError(f"{name} must be {sign} everywhere, got a minimum of {a.min():g}")
            object.__setattr__(self, name, a)
        k = self.shear_stiffness
        if (k > 0.0).any() and not (k > 0.0).all():
            raise ValueError("shear_stiffness must be 0 everywhere or > 0 everywhere")
        t = broadcast_named("tension", checks.finite_array("tension", self.tension), shape[:1])
        if (t < 0.0).any():
            raise ValueError(f"tension must be >= 0 N (tension positive); got {t.min():g} N")
        object.__setattr__(self, "tension", t)

    @property
    def n_designs(self) -> int:
        return self.length.shape[0]

    def spin_limit_rpm(self) -> np.ndarray:
        """(N,) the largest |rpm| the kernel accepts for each design (:mod:`.spin`)."""
        return spin_limit_rpm(self.length, self.bending_stiffness, self.lateral_mass).min(axis=1)

    @classmethod
    def of(
        cls, cells, *, beam=None, lateral_added_mass_per_length=0.0, tension=None
    ) -> SegmentArrays:
        """The arrays of a sequence of cells with the same number of segments (keywords as
        :func:`dsvib.periodic.exact.all_band_edges_hz`, the same for every cell)."""
        cells = [as_cell(c) for c in cells]
        if not cells:
            raise ValueError("cells must hold at least one cell")
        waves = [cell_waves(c, beam, lateral_added_mass_per_length) for c in cells]
        n = {len(w) for w in waves}
        if len(n) != 1:
            raise ValueError(
                f"cells of one batch must have the same number of segments, got {sorted(n)}"
            )
        cols = {f: np.array([[getattr(s, f) for s in w] for w in waves]) for f in _FIELDS}
        return cls(**cols, tension=np.array([cell_tension(c, tension) for c in cells]))

    @classmethod
    def pipe_with_insert(
        cls,
        cell_length,
        pipe_outer_diameter,
        pipe_inner_diameter,
        pipe_material,
        insert_length,
        insert_outer_diameter,
        insert_inner_diameter,
        insert_material,
        *,
        rotary_inertia: bool = True,
        tension=0.0,
        lateral_added_mass_per_length=0.0,
    ) -> SegmentArrays:
        """N pipe-with-one-insert cells from broadcastable arrays (m; materials are
        :class:`~dsvib.materials.Material`, one for all designs). The added mass (kg/m) is
        one value (or (N,) array) for both segments, or an (N, 2) array (insert, pipe)."""
        named = {
            "cell_length": cell_length,
            "insert_length": insert_length,
            "pipe_outer_diameter": pipe_outer_diameter,
            "pipe_inner_diameter": pipe_inner_diameter,
            "insert_outer_diameter": insert_outer_diameter,
            "insert_inner_diameter": insert_inner_diameter,
        }
        arrays = {n: checks.finite_array(n, v) for n, v in named.items()}
        try:
            lc, li, do_p, di_p, do_i, di_i = np.broadcast_arrays(*arrays.values())
        except ValueError:
            shapes = ", ".join(f"{n} {a.shape}" for n, a in arrays.items())
            raise ValueError(
                f"the design arrays must broadcast to one shape; got {shapes}"
            ) from None
        for name, mat in (("pipe_material", pipe_material), ("insert_material", insert_material)):
            if not isinstance(mat, Material):
                raise TypeError(f"{name} must be a Material, got {type(mat).__name__}")
        lc, li = np.atleast_1d(lc), np.atleast_1d(li)
        for name, a in (("cell_length", lc), ("pipe_outer_diameter", do_p)):
            if (np.atleast_1d(a) <= 0.0).any():
                raise ValueError(f"{name} must be > 0 m for every design; got {a.min():g} m")
        if (li <= 0.0).any() or (li >= lc).any():
            raise ValueError("insert_length must be > 0 and < cell_length for every design")
        for name, do, di in (("pipe", do_p, di_p), ("insert", do_i, di_i)):
            if (np.atleast_1d(di) < 0.0).any() or (np.atleast_1d(di) >= np.atleast_1d(do)).any():
                raise ValueError(f"{name}_inner_diameter must be >= 0 and < {name}_outer_diameter")
        added = checks.finite_array("lateral_added_mass_per_length", lateral_added_mass_per_length)
        if (added < 0.0).any():
            raise ValueError(
                f"lateral_added_mass_per_length must be >= 0 kg/m; got {added.min():g} kg/m"
            )
        do = np.stack([np.atleast_1d(do_i), np.atleast_1d(do_p)], axis=1)
        di = np.stack([np.atleast_1d(di_i), np.atleast_1d(di_p)], axis=1)
        length = np.stack([li, lc - li], axis=1)
        area = np.pi / 4.0 * (do**2 - di**2)
        inertia = np.pi / 64.0 * (do**4 - di**4)
        e = np.array([insert_material.youngs_modulus, pipe_material.youngs_modulus])
        g = np.array([insert_material.shear_modulus, pipe_material.shear_modulus])
        rho = np.array([insert_material.density, pipe_material.density])
        added = broadcast_named("lateral_added_mass_per_length", added.T, area.T.shape).T
        return cls(
            length=length,
            axial_stiffness=e * area,
            axial_inertia=rho * area,
            torsional_stiffness=g * 2.0 * inertia,
            torsional_inertia=rho * 2.0 * inertia,
            bending_stiffness=e * inertia,
            lateral_mass=rho * area + added,
            rotary_inertia=rho * inertia * (1.0 if rotary_inertia else 0.0),
            polar_inertia=rho * 2.0 * inertia,
            tension=np.broadcast_to(np.asarray(tension, dtype=float), lc.shape),
        )


def batch_band_edges_hz(
    designs,
    rpm=0.0,
    families=FAMILIES,
    fmax_hz: float = DEFAULT_FMAX_HZ,
    *,
    min_width_hz: float = MIN_WIDTH_HZ,
    clip: bool = False,
    precision: str = "auto",
    **cell_kwargs,
) -> BatchEdges:
    """Stop-band edges of N designs at R speeds in one batched search.

    Parameters
    ----------
    designs : SegmentArrays or sequence of UnitCell
        Cells are converted with :meth:`SegmentArrays.of` (``cell_kwargs``: ``beam``,
        ``lateral_added_mass_per_length``, ``tension``).
    rpm : float or sequence of float
        The speeds (every design at every speed).
    families, fmax_hz, min_width_hz
        As :func:`~dsvib.periodic.exact.all_band_edges_hz`.
    clip : bool
        False (default): every band starting below ``fmax_hz`` gets its true upper edge.
        True: a band still open just above ``fmax_hz`` is not followed further
        (``above_fmax`` True, see :class:`BatchEdges`): what an optimiser needs to know
        whether a target below ``fmax_hz`` is inside, at less cost.
    precision : {"auto", "double", "extended"}
        Floating type of the condensation; "auto" per design, see :func:`precision_of`.
    """
    if not isinstance(designs, SegmentArrays):
        if isinstance(designs, str | UnitCell) or not hasattr(designs, "__iter__"):
            raise TypeError(
                "designs must be a SegmentArrays or a sequence of UnitCell, got "
                f"{type(designs).__name__}"
            )
        designs = SegmentArrays.of(designs, **cell_kwargs)
    elif cell_kwargs:
        raise TypeError(f"unexpected keyword(s) with SegmentArrays: {', '.join(cell_kwargs)}")
    fmax_hz = checks.positive("fmax_hz", fmax_hz)
    min_w = hz_to_rad_s(checks.non_negative("min_width_hz", min_width_hz))
    rpms = checks.finite_array("rpm", np.atleast_1d(checks.finite_array("rpm", rpm)), ndim=1)
    if not rpms.size:
        raise ValueError("rpm must hold at least one speed")
    if not isinstance(clip, bool | np.bool_):
        raise TypeError(f"clip must be True or False, got {clip!r}")
    check_spin(rpms, designs.spin_limit_rpm())
    fams = normalise_families(families)
    prec = precision_of(designs, precision)
    low = float(np.max(batch_low_frequency_limit_hz(designs, prec)))
    if fmax_hz < low:
        raise ValueError(
            f"fmax_hz must be >= {low:.3g} Hz for these designs (the lowest frequency the "
            f"exact kernel resolves in its precision); got {fmax_hz:.3g} Hz"
        )
    om_max = hz_to_rad_s(fmax_hz)
    spins = np.abs(rpm_to_rad_s(rpms))
    rows = []  # (design, rpm_index, family, whirl, lo, hi, open) chunks
    compiled = np.zeros(prec.size, dtype=bool)
    if fast.AVAILABLE:  # double designs rigid in shear: compiled, one design at a time
        compiled = (prec == "double") & np.all(designs.shear_stiffness == 0.0, axis=1)
        rows += fast.batch_rows(
            designs, np.flatnonzero(compiled), rpms, spins, fams, om_max, min_w, clip
        )
    for kind in ("double", "extended"):
        ids = np.flatnonzero((prec == kind) & ~compiled)
        if not ids.size:
            continue
        dt = np.float64 if kind == "double" else EXTENDED
        per_design = sum(2 if s > 0.0 else 1 for s in spins)
        step = max(1, CHUNK_PROBLEMS // per_design)
        for part in (ids[i : i + step] for i in range(0, ids.size, step)):
            if "lateral" in fams:
                rows.append(_lateral(designs, part, rpms, spins, dt, om_max, min_w, clip))
        rods = [f for f in fams if f != "lateral"]
        step = max(1, CHUNK_PROBLEMS // len(rods)) if rods else 1
        for part in (ids[i : i + step] for i in range(0, ids.size, step)):
            if rods:
                rows.append(_rods(designs, part, rods, rpms.size, dt, om_max, min_w, clip))
    cat = [np.concatenate([r[i] for r in rows]) for i in range(7)]
    f_code = sum(i * (cat[2] == f) for i, f in enumerate(fams))
    w_code = sum(i * (cat[3] == w) for i, w in enumerate(WHIRLS, start=1))
    order = np.lexsort((cat[4], w_code, f_code, cat[1], cat[0]))
    d, ri, fam, wh, lo, hi, op = (c[order] for c in cat)
    return BatchEdges(
        d, ri, fam, wh, lo / (2 * np.pi), hi / (2 * np.pi), op, rpms, fmax_hz, fams, prec
    )


def _lateral(a: SegmentArrays, ids, rpms, spins, dt, om_max, min_w, clip):
    # problems: design x speed x whirl (one problem at rest)
    d_l, r_l, s_l, w_l = [], [], [], []
    for j, sp in enumerate(spins):
        dirs = ((WHIRLS[0], sp), (WHIRLS[1], -sp)) if sp > 0.0 else ((None, 0.0),)
        for w, s in dirs:
            d_l.append(ids)
            r_l.append(np.full(ids.size, j))
            s_l.append(np.full(ids.size, s))
            w_l.append(np.full(ids.size, w, dtype=object))
    d, r, sp, wh = (np.concatenate(x) for x in (d_l, r_l, s_l, w_l))
    arrays = {f: getattr(a, f)[d].T for f in SegmentStack.FIELDS}
    prob = Problem(True, arrays, sp, a.tension[d], dt)
    own, e, op = edges_flat(prob, om_max, min_w, clip)
    fam = np.full(own.size, "lateral", dtype=object)
    return d[own], r[own], fam, wh[own], e[:, 0], e[:, 1], op


def _rods(a: SegmentArrays, ids, rods, n_rpm, dt, om_max, min_w, clip):
    d = np.repeat(ids, len(rods))
    fam = np.tile(np.array(rods, dtype=object), ids.size)
    axial = fam == "axial"
    k = np.where(axial[None], a.axial_stiffness[d].T, a.torsional_stiffness[d].T)
    m = np.where(axial[None], a.axial_inertia[d].T, a.torsional_inertia[d].T)
    arrays = {"length": a.length[d].T, "slowness": np.sqrt(m / k), "impedance": np.sqrt(k * m)}
    prob = Problem(False, arrays, 0.0, 0.0, dt)
    own, e, op = edges_flat(prob, om_max, min_w, clip)
    # the rods do not depend on the speed: the same bands at every speed
    n = own.size
    rep = lambda x: np.tile(x, n_rpm)  # noqa: E731
    return (
        rep(d[own]),
        np.repeat(np.arange(n_rpm), n),
        rep(fam[own]),
        np.full(n * n_rpm, None, dtype=object),
        rep(e[:, 0]),
        rep(e[:, 1]),
        rep(op),
    )
