"""Closed-form wave matrices of one uniform segment, family by family.

A uniform segment (pipe, insert, tool joint) needs no mesh: its waves are exponentials.

Rods (axial: EA, rho A; torsional: GJ, rho I_p)
    u'' + k^2 u = 0 with k = omega sqrt(rho A / EA). The transfer matrix of the state
    (u, N) over a length L is [[cos kL, sin kL / Z], [-Z sin kL, cos kL]], Z = EA k: only
    circular functions, so it never overflows, and a chain of segments is a product of them.
Lateral (one bending plane, whirl coordinates; see :mod:`dsvib.periodic.waves`)
    With r = phi e^{i omega t} and whirl sign s (+1 forward, -1 backward) the element
    dynamic stiffness K - omega^2 M + s |Omega| omega G_r of :mod:`dsvib.periodic.cell` is the
    discretisation of the energy

        int EI phi''^2 + Q phi'^2 - m omega^2 phi^2 dx,
        Q = P - omega^2 rho I + s |Omega| omega rho I_p,

    (P the axial force, tension positive; rho I the rotary inertia, zero for an
    Euler-Bernoulli beam; m = rho A plus any lateral added mass, e.g. a fluid's, which enters
    neither rho I nor the gyroscopic term). Its Euler-Lagrange equation
    EI phi'''' - Q phi'' - m omega^2 phi = 0 has, for omega > 0, exactly one evanescent pair
    e^{+-a x} and one propagating pair e^{+-i b x},

        a^2 = (Q + R) / 2 EI,  b^2 = (R - Q) / 2 EI,  R = sqrt(Q^2 + 4 EI m omega^2),

    whatever the sign of Q. The dynamic stiffness is built from the symmetric and
    antisymmetric halves about the segment's centre, whose hyperbolic functions enter only as
    tanh(a L / 2): nothing overflows however large a L is, so no segment is ever split.

The nodal forces are those of the weak form (F = -EI phi''' + Q phi', M = EI phi'' at the
lower end), so the matrices are the limits of the finite-element ones as the mesh is
refined, including the rotary-inertia and gyroscopic shear terms.

Everything is computed in :data:`~dsvib.periodic.waves.EXTENDED` precision: a short stiff
insert next to a slender shaft makes the condensation cancel many digits (see there).
"""

from __future__ import annotations

import math
import operator
from dataclasses import dataclass, fields

import numpy as np

from ... import checks
from ...assembly import Segment
from ...elements.timoshenko import cowper_shear_coefficient
from ..waves import EXTENDED
from .precision import dtype_of
from .timoshenko import timoshenko_halves

BEAM_THEORIES = ("rayleigh", "euler-bernoulli", "timoshenko")
"""Lateral beam theories of the exact kernel (Timoshenko: :mod:`.timoshenko`, below the shear
cut-off)."""


@dataclass(frozen=True)
class SegmentWaves:
    """What the exact kernel needs of one uniform segment (SI, per unit length).

    Attributes
    ----------
    length : float
        m.
    axial_stiffness, axial_inertia : float
        EA (N) and rho A (kg/m).
    torsional_stiffness, torsional_inertia : float
        GJ (N m^2) and rho I_p (kg m).
    bending_stiffness : float
        EI of one bending plane (N m^2).
    lateral_mass : float
        Translational mass per length of the lateral family, rho A plus any added mass
        (kg/m).
    rotary_inertia : float
        rho I (kg m), zero for an Euler-Bernoulli beam.
    polar_inertia : float
        rho I_p (kg m) of the gyroscopic moment.
    shear_stiffness : float
        kappa G A (N) of a Timoshenko segment; 0 (default) for a beam rigid in shear.
    """

    length: float
    axial_stiffness: float
    axial_inertia: float
    torsional_stiffness: float
    torsional_inertia: float
    bending_stiffness: float
    lateral_mass: float
    rotary_inertia: float
    polar_inertia: float
    shear_stiffness: float = 0.0

    def __post_init__(self):
        v = _WAVE_VALUES(self)
        try:  # the fast path (a few microseconds: one is built per segment per evaluation)
            if min(v[:7]) > 0.0 and min(v[7:]) >= 0.0 and all(map(math.isfinite, v)):
                return
        except TypeError:
            pass
        self._refuse()

    def _refuse(self):
        """Raise for the first field that is not a finite number in its range."""
        for i, name in enumerate(_WAVE_FIELDS):
            v = getattr(self, name)
            if not (isinstance(v, float | int | np.floating | np.integer) and math.isfinite(v)):
                checks.real(name, v)  # raises, naming the field
            if v < 0.0 or (v == 0.0 and i < _POSITIVE_FIELDS):
                sign = "> 0" if i < _POSITIVE_FIELDS else ">= 0"
                raise ValueError(f"{name} must be {sign}, got {v!r}")

    def with_length(self, length: float) -> SegmentWaves:
        """The same section and material over another ``length`` (m, > 0, checked)."""
        out = object.__new__(type(self))
        out.__dict__.update(self.__dict__)
        object.__setattr__(out, "length", checks.positive("length", length))
        return out

    @classmethod
    def of(
        cls, segment: Segment, beam: str = "rayleigh", lateral_added_mass_per_length: float = 0.0
    ) -> SegmentWaves:
        """The wave properties of a :class:`~dsvib.Segment`.

        Parameters
        ----------
        segment : Segment
            Its ``elements`` are ignored (no mesh).
        beam : {"rayleigh", "euler-bernoulli", "timoshenko"}
            With or without rotary inertia (the gyroscopic moment is kept in both, as in the
            finite-element matrices of :func:`dsvib.elements.beam_element`); Timoshenko adds
            shear deformation with Cowper's coefficient
            (:func:`dsvib.elements.timoshenko.cowper_shear_coefficient`, the material's
            ``poisson``).
        lateral_added_mass_per_length : float
            Extra translational mass of the lateral family in kg/m (>= 0), e.g. the internal
            and the added external fluid; not in rotary inertia or the gyroscopic term.
        """
        if not isinstance(segment, Segment):
            raise TypeError(f"segment must be a Segment, got {type(segment).__name__}")
        checks.choice("beam", beam, BEAM_THEORIES)
        added = checks.non_negative("lateral_added_mass_per_length", lateral_added_mass_per_length)
        return cls._checked(segment, beam, added)

    @classmethod
    def _checked(cls, segment: Segment, beam: str, added: float) -> SegmentWaves:
        """:meth:`of`, ``beam`` and ``added`` checked by the caller (:func:`~.cells.cell_waves`)."""
        sec, mat = segment.section, segment.material
        if not sec.is_axisymmetric:
            raise ValueError(
                f"segment {segment.label or 'unlabelled'} has a non-circular "
                "section; the exact kernel needs axisymmetric segments"
            )
        rho = mat.density
        g = mat.shear_modulus
        assert g is not None  # Material sets it from Poisson's ratio when not given
        return cls(
            length=segment.length,
            axial_stiffness=mat.youngs_modulus * sec.area,
            axial_inertia=rho * sec.area,
            torsional_stiffness=g * sec.torsion_constant,
            torsional_inertia=rho * sec.polar_second_moment,
            bending_stiffness=mat.youngs_modulus * sec.second_moment_y,
            lateral_mass=rho * sec.area + added,
            rotary_inertia=rho * sec.second_moment_y if beam != "euler-bernoulli" else 0.0,
            polar_inertia=rho * sec.polar_second_moment,
            shear_stiffness=(
                cowper_shear_coefficient(sec, mat) * g * sec.area if beam == "timoshenko" else 0.0
            ),
        )


_WAVE_FIELDS = tuple(f.name for f in fields(SegmentWaves))
_WAVE_VALUES = operator.attrgetter(*_WAVE_FIELDS)
_POSITIVE_FIELDS = 7
"""The first seven fields must be > 0, the others >= 0 (all finite)."""


# --------------------------------------------------------------------------- rods


def rod_constants(seg: SegmentWaves, family: str) -> tuple[float, float]:
    """(slowness sqrt(rho/E) in s/m, impedance per rad/s sqrt(EA rho A)) of a rod family."""
    if family == "axial":
        k, m = seg.axial_stiffness, seg.axial_inertia
    else:
        k, m = seg.torsional_stiffness, seg.torsional_inertia
    return float(np.sqrt(m / k)), float(np.sqrt(k * m))


def rod_transfer(segs, family: str, omega: np.ndarray) -> np.ndarray:
    """The cell transfer matrix of the rod state (u, N), upper face to lower face.

    ``segs`` is a sequence of :class:`SegmentWaves`; returns (n, 2, 2) in double precision
    (circular functions only: bounded, no cancellation beyond the impedance ratios).
    """
    w = np.asarray(omega, dtype=float)
    t11 = np.ones_like(w)
    t12 = np.zeros_like(w)
    t21 = np.zeros_like(w)
    t22 = np.ones_like(w)
    for seg in segs:
        slow, imp = rod_constants(seg, family)
        x = w * (slow * seg.length)
        c, s = np.cos(x), np.sin(x)
        z = imp * w
        with np.errstate(divide="ignore", invalid="ignore"):
            s_over_z = np.where(
                w > 0.0, s / np.where(w > 0.0, z, 1.0), seg.length / seg_stiffness(seg, family)
            )
        # [c, s/z; -z s, c] @ T
        n11 = c * t11 + s_over_z * t21
        n12 = c * t12 + s_over_z * t22
        n21 = -z * s * t11 + c * t21
        n22 = -z * s * t12 + c * t22
        t11, t12, t21, t22 = n11, n12, n21, n22
    return np.stack([np.stack([t11, t12], -1), np.stack([t21, t22], -1)], -2)


def seg_stiffness(seg: SegmentWaves, family: str) -> float:
    return seg.axial_stiffness if family == "axial" else seg.torsional_stiffness


def rod_interior_count(segs, family: str, omega: np.ndarray) -> np.ndarray:
    """Clamped-clamped natural frequencies of every segment below omega, summed (the J_0 of
    the Wittrick-Williams count, closed form: floor(k L / pi) per segment)."""
    out = np.zeros(np.shape(omega), dtype=np.int64)
    for seg in segs:
        slow, _ = rod_constants(seg, family)
        out += np.floor(np.asarray(omega) * slow * seg.length / np.pi).astype(np.int64)
    return out


# --------------------------------------------------------------------------- lateral


def beam_wavenumbers(
    seg: SegmentWaves | SegmentStack, omega: np.ndarray, spin: np.ndarray, tension
) -> tuple[np.ndarray, np.ndarray]:
    """(a, b): evanescent and propagating wavenumbers (1/m), omega > 0, in EXTENDED precision
    for a :class:`SegmentWaves`, in the stack's own precision for a :class:`SegmentStack`.

    ``spin`` is s |Omega| (rad/s) and ``tension`` P (N) for each omega (whirl sign included).
    """
    dt = dtype_of(seg)
    w = np.asarray(omega, dtype=dt)
    ei = np.asarray(seg.bending_stiffness, dtype=dt)
    q = (
        np.asarray(tension, dtype=dt)
        - w * w * np.asarray(seg.rotary_inertia, dtype=dt)
        + (np.asarray(spin, dtype=dt) * w * np.asarray(seg.polar_inertia, dtype=dt))
    )
    mw2 = np.asarray(seg.lateral_mass, dtype=dt) * w * w
    r = np.sqrt(q * q + 4.0 * ei * mw2)
    pos = q >= 0.0
    # the root that would cancel is taken from the product a^2 b^2 = m omega^2 / EI
    a2 = np.where(pos, (q + r) / (2.0 * ei), 2.0 * mw2 / np.where(pos, 1.0, r - q))
    b2 = np.where(pos, 2.0 * mw2 / np.where(pos, q + r, 1.0), (r - q) / (2.0 * ei))
    return np.sqrt(a2), np.sqrt(b2)


def beam_dynamic_stiffness(
    seg: SegmentWaves | SegmentStack,
    omega: np.ndarray,
    spin: np.ndarray,
    tension,
    count: bool = False,
):
    """Exact dynamic stiffness of a uniform lateral segment, (n, 4, 4) EXTENDED.

    DOFs (v_1, v_1', v_2, v_2') with node 1 the upper end; forces positive along the DOFs.
    Built as D = [[P S P, P A], [A P, S]] from the symmetric (e) and antisymmetric (o) halves,
    S = (D_e + D_o) / 2, A = (D_e - D_o) / 2, P = diag(1, -1), each half a 2 x 2 matrix in
    tanh(a L/2), sin(b L/2), cos(b L/2). Requires omega > 0.

    With ``count`` True, returns (D, J_0) where J_0 (n,) is the number of negative eigenvalues
    of the segment's clamped-clamped operator at omega: at fixed omega the operator
    EI phi'''' - Q phi'' - m omega^2 phi has as many as the clamped-clamped problem
    EI phi'''' - Q phi'' = lambda m phi has roots below lambda = omega^2 at fixed Q. Along that
    path a and b both grow, and each branch n >= 1 of tan(b L/2) holds exactly one symmetric
    root (b tan(b L/2) + a tanh(a L/2) = 0) and one antisymmetric root
    (tan(b L/2) = (b/a) tanh(a L/2)), none in branch 0; so each half counts
    n - [its function < 0], n = round(b L / 2 pi) (a Wittrick-Williams J_0 in closed form).
    """
    s11, s12, s22, a11, a12, a22, j0 = beam_halves(seg, omega, spin, tension)
    out = np.empty((*s11.shape, 4, 4), dtype=s11.dtype)
    # upper-left P S P, upper-right P A, lower-left A P, lower-right S
    out[..., 0, 0] = out[..., 2, 2] = s11
    out[..., 1, 1] = out[..., 3, 3] = s22
    out[..., 0, 1] = out[..., 1, 0] = -s12
    out[..., 2, 3] = out[..., 3, 2] = s12
    out[..., 0, 2] = out[..., 2, 0] = a11
    out[..., 0, 3] = out[..., 3, 0] = a12
    out[..., 1, 2] = out[..., 2, 1] = -a12
    out[..., 1, 3] = out[..., 3, 1] = -a22
    if not count:
        return out
    return out, j0


def beam_halves(seg: SegmentWaves | SegmentStack, omega, spin, tension):
    """(S_11, S_12, S_22, A_11, A_12, A_22, J_0) of :func:`beam_dynamic_stiffness`: the
    entries of the symmetric 2 x 2 blocks S = (D_e + D_o) / 2 and A = (D_e - D_o) / 2 and the
    clamped-clamped count, each an array of the broadcast shape of the inputs (a Timoshenko
    segment, ``shear_stiffness`` > 0, goes to :func:`.timoshenko.timoshenko_halves`)."""
    if np.any(np.asarray(seg.shear_stiffness) > 0.0):
        return timoshenko_halves(seg, omega, spin, tension)
    a, b = beam_wavenumbers(seg, omega, spin, tension)
    dt = dtype_of(seg)
    h = np.asarray(seg.length, dtype=dt) / 2
    ei = np.asarray(seg.bending_stiffness, dtype=dt)
    tt = np.tanh(a * h)
    x = b * h
    s, c = np.sin(x), np.cos(x)
    ab = a * b
    sq = a * a + b * b
    atc = a * tt * c
    bs = b * s
    fe = bs + atc  # the symmetric half's clamped-clamped function (times cos)
    fo = tt * b * c - a * s  # the antisymmetric half's
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # symmetric half: basis cosh(a x)/cosh(a h), cos(b x) about the centre
        re = -0.5 * ei / fe
        rab = re * ab
        e11 = rab * tt * s * sq
        e12 = rab * (b * tt * c - a * s)
        e22 = -re * c * sq
        # antisymmetric half: sinh(a x)/cosh(a h), sin(b x)
        ro = 0.5 * ei / fo
        rob = ro * ab
        o11 = -rob * c * sq
        o12 = rob * fe
        o22 = -ro * tt * s * sq
    n = np.rint(x / np.pi).astype(np.int64)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        # b tan + a tanh < 0 <=> (b s + a tanh c) c < 0; tan - (b/a) tanh likewise
        neg_e = fe * c < 0.0
        neg_o = (s - b / a * tt * c) * c < 0.0
    j0 = np.where(n >= 1, 2 * n - neg_e - neg_o, 0)
    return e11 + o11, e12 + o12, e22 + o22, e11 - o11, e12 - o12, e22 - o22, j0


@dataclass(frozen=True)
class SegmentStack:
    """The lateral properties of several segments of many problems as (n_segments,
    n_problems) arrays of one floating type, so that :func:`beam_dynamic_stiffness` evaluates
    all of them in one call (shape (n_segments, n, 4, 4) after :meth:`take`)."""

    length: np.ndarray
    bending_stiffness: np.ndarray
    rotary_inertia: np.ndarray
    polar_inertia: np.ndarray
    lateral_mass: np.ndarray
    shear_stiffness: np.ndarray

    FIELDS = (
        "length",
        "bending_stiffness",
        "rotary_inertia",
        "polar_inertia",
        "lateral_mass",
        "shear_stiffness",
    )

    @classmethod
    def of(cls, segs, dtype=EXTENDED) -> SegmentStack:
        """One problem's stack from a sequence of :class:`SegmentWaves`, shape (n_segments, 1)."""
        return cls(
            *(np.array([getattr(s, n) for s in segs]).astype(dtype)[:, None] for n in cls.FIELDS)
        )

    @property
    def dtype(self):
        return self.length.dtype

    def take(self, which: np.ndarray) -> SegmentStack:
        """The columns of the problems ``which`` (one per frequency)."""
        return SegmentStack(*(getattr(self, n)[:, which] for n in self.FIELDS))


def beam_interior_count(
    seg: SegmentWaves, omega: np.ndarray, spin: np.ndarray, tension: float
) -> np.ndarray:
    """The segment's clamped-clamped J_0 at omega (see :func:`beam_dynamic_stiffness`)."""
    return beam_dynamic_stiffness(seg, omega, spin, tension, count=True)[1]


def rod_dynamic_stiffness(seg: SegmentWaves, family: str, omega: np.ndarray) -> np.ndarray:
    """Exact dynamic stiffness of a uniform rod segment, (n, 2, 2) EXTENDED:
    Z / sin(kL) [[cos kL, -1], [-1, cos kL]] with Z = omega sqrt(EA rho A) (omega > 0)."""
    slow, imp = rod_constants(seg, family)
    w = np.asarray(omega, dtype=EXTENDED)
    x = w * EXTENDED(slow * seg.length)
    z = w * EXTENDED(imp)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = z / np.sin(x)
    out = np.empty((w.size, 2, 2), dtype=EXTENDED)
    out[:, 0, 0] = out[:, 1, 1] = r * np.cos(x)
    out[:, 0, 1] = out[:, 1, 0] = -r
    return out
