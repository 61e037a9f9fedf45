"""The cell's dynamic stiffness condensed to its faces, its transfer matrix and its Bloch
multipliers (Section 3.2, Eqs. 3.3-3.13).

At a frequency omega the cell obeys D(omega) q = f with D = K - omega^2 M (plus the whirl
term of :mod:`dsvib.periodic.waves`). Eliminating the interior DOFs leaves the face
dynamic stiffness

    [f_U]   [D_UU  D_UL] [q_U]
    [f_L] = [D_LU  D_LL] [q_L]

(Eq. 3.4 with t = U, b = L). The condensation is done element by element (a Schur complement
per merged node; runs of identical elements are merged by repeated doubling), batched over
all frequencies at once. It never forms a product of element transfer matrices, whose
evanescent waves grow like e^{kappa L} and ruin long cells.

The number of negative pivots met on the way is kept: by Sylvester's law of inertia it is the
number of natural frequencies of the cell's interior (both faces clamped) below omega, the
J_0 of the Wittrick-Williams count used by :mod:`dsvib.periodic.bloch`.

A Bloch wave q_L = lambda q_U, f_L(cell n) = -f_U(cell n+1) satisfies the quadratic, T-palindromic
eigenproblem

    (lambda^2 D_UL + lambda (D_UU + D_LL) + D_LU) q_U = 0,

whose roots come in pairs lambda, 1/lambda, lambda = e^{mu}, mu = alpha + i beta (Eq. 3.12).
It is solved here without inverting D_UL: with t = lambda + 1/lambda it becomes a polynomial
of degree d in t (d = DOFs per face), and each t gives the pair lambda, 1/lambda exactly.
:func:`bloch_multipliers` solves the same problem as a generalised eigenproblem of size 2 d,
for any d.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la

from .. import checks
from ..units import hz_to_rad_s, rad_s_to_hz
from .waves import EXTENDED, ProblemSet, WaveProblem, find_problem

# --------------------------------------------------------------------------- small algebra


def _inv_small(s: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Inverse, determinant and negative-eigenvalue count of a stack (n, d, d) of small
    symmetric matrices (closed form for d <= 2). Call inside ``np.errstate``."""
    d = s.shape[-1]
    if d == 1:
        det = s[:, 0, 0]
        return 1.0 / s, det, (det < 0.0).astype(np.int64)
    if d == 2:
        a, b, c, e = s[:, 0, 0], s[:, 0, 1], s[:, 1, 0], s[:, 1, 1]
        det = a * e - b * c
        r = 1.0 / det
        out = np.empty_like(s)
        out[:, 0, 0] = e * r
        out[:, 0, 1] = -b * r
        out[:, 1, 0] = -c * r
        out[:, 1, 1] = a * r
        neg = (det < 0.0).astype(np.int64) + 2 * ((det > 0.0) & (a + e < 0.0))
        return out, det, neg
    sd = s.astype(float)
    neg = np.sum(np.linalg.eigvalsh(sd) < 0.0, axis=-1).astype(np.int64)
    return np.linalg.inv(sd).astype(s.dtype), np.linalg.det(sd).astype(s.dtype), neg


def negative_count(s: np.ndarray) -> np.ndarray:
    """Number of negative eigenvalues of each symmetric/Hermitian matrix in a stack (n, d, d)."""
    d = s.shape[-1]
    if d == 1:
        return (s[:, 0, 0].real < 0.0).astype(np.int64)
    if d == 2:
        det = (s[:, 0, 0] * s[:, 1, 1] - s[:, 0, 1] * s[:, 1, 0]).real
        tr = (s[:, 0, 0] + s[:, 1, 1]).real
        return (det < 0.0).astype(np.int64) + 2 * ((det > 0.0) & (tr < 0.0))
    return np.sum(np.linalg.eigvalsh(s) < 0.0, axis=-1).astype(np.int64)


def _merge(
    a: np.ndarray,
    na: np.ndarray,
    la_: np.ndarray,
    b: np.ndarray,
    nb: np.ndarray,
    lb: np.ndarray,
    d: int,
):
    """Join two-face stiffnesses A (faces 1, 2) and B (faces 2, 3); eliminate face 2.

    Returns the joined matrix, the negative pivots so far and log|det| of the eliminated
    (interior) block so far.
    """
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        if d == 1:
            a11, a12, a21, a22 = a[:, 0, 0], a[:, 0, 1], a[:, 1, 0], a[:, 1, 1]
            b11, b12, b21, b22 = b[:, 0, 0], b[:, 0, 1], b[:, 1, 0], b[:, 1, 1]
            s = a22 + b11
            r = 1.0 / s
            out = np.empty_like(a)
            out[:, 0, 0] = a11 - a12 * a21 * r
            out[:, 0, 1] = -a12 * b12 * r
            out[:, 1, 0] = -b21 * a21 * r
            out[:, 1, 1] = b22 - b21 * b12 * r
            return out, na + nb + (s < 0.0), la_ + lb + np.log(np.abs(s))
        a12, a21 = a[:, :d, d:], a[:, d:, :d]
        b12, b21 = b[:, :d, d:], b[:, d:, :d]
        sinv, det, neg = _inv_small(a[:, d:, d:] + b[:, :d, :d])
        x = sinv @ a21
        y = sinv @ b12
        out = np.empty_like(a)
        out[:, :d, :d] = a[:, :d, :d] - a12 @ x
        out[:, :d, d:] = -(a12 @ y)
        out[:, d:, :d] = -(b21 @ x)
        out[:, d:, d:] = b[:, d:, d:] - b21 @ y
        return out, na + nb + neg, la_ + lb + np.log(np.abs(det))


def _power(e: np.ndarray, count: int, d: int):
    """Face stiffness of ``count`` identical elements in a row, by repeated doubling."""
    zero = np.zeros(e.shape[0], dtype=np.int64)
    result = None
    p = (e, zero, np.zeros(e.shape[0], dtype=e.dtype))
    while True:
        if count & 1:
            result = p if result is None else _merge(*result, *p, d)
        count >>= 1
        if not count:
            return result
        p = _merge(*p, *p, d)


# --------------------------------------------------------------------------- face stiffness


@dataclass(frozen=True)
class FaceStiffness:
    """The cell's dynamic stiffness condensed to its two faces, at many frequencies.

    Attributes
    ----------
    problem : WaveProblem or ProblemSet
        Family and whirl direction (or the batch of problems it was condensed for).
    omega : ndarray (n,)
        Frequencies in rad/s.
    matrix : ndarray (n, 2d, 2d)
        [[D_UU, D_UL], [D_LU, D_LL]] at each frequency, real symmetric (SI units of the
        family's DOFs: N/m, N/rad, N m/rad), in extended precision (``.astype(float)`` for
        LAPACK).
    interior_below : ndarray of int (n,)
        Natural frequencies of the cell's interior with both faces clamped that lie below
        each omega (negative pivots of the condensation, Sylvester's law of inertia).
    interior_logdet : ndarray (n,)
        log |det D_II| of the interior block; its sign is (-1)^interior_below. Times
        det of the Bloch face matrix it gives the determinant of the whole reduced dynamic
        stiffness, which has no poles.
    """

    problem: WaveProblem = field(repr=False)
    omega: np.ndarray
    matrix: np.ndarray = field(repr=False)
    interior_below: np.ndarray = field(repr=False)
    interior_logdet: np.ndarray = field(repr=False)

    @property
    def d(self) -> int:
        return self.matrix.shape[-1] // 2

    @property
    def hz(self) -> np.ndarray:
        return rad_s_to_hz(self.omega)

    @property
    def uu(self) -> np.ndarray:
        return self.matrix[:, : self.d, : self.d]

    @property
    def ul(self) -> np.ndarray:
        return self.matrix[:, : self.d, self.d :]

    @property
    def lu(self) -> np.ndarray:
        return self.matrix[:, self.d :, : self.d]

    @property
    def ll(self) -> np.ndarray:
        return self.matrix[:, self.d :, self.d :]

    def bloch_matrix(self, kl) -> np.ndarray:
        """The Bloch-reduced face stiffness T^H D T with q_L = e^{-ikL} q_U (Eq. 3.16).

        ``kl`` is a scalar, an array of shape (n,) paired elementwise with the frequencies, or
        of shape (m, 1) for every kL at every frequency; returns (n, d, d) or (m, n, d, d)
        Hermitian matrices D_UU + D_LL + e^{-ikL} D_UL + e^{ikL} D_LU.
        """
        ph = np.exp(-1j * np.asarray(kl, dtype=EXTENDED))[..., None, None]
        return (self.uu + self.ll) + ph * self.ul + np.conj(ph) * self.lu

    def t_coefficients(self) -> np.ndarray:
        """Coefficients (c_d, ..., c_0) of the polynomial in t = lambda + 1/lambda whose roots
        give the Bloch multipliers, shape (n, d + 1). Only d <= 2."""
        a = self.ul
        s = self.uu + self.ll
        if self.d == 1:
            return np.stack([a[:, 0, 0], s[:, 0, 0]], axis=-1)
        if self.d == 2:
            a11, a12, a21, a22 = a[:, 0, 0], a[:, 0, 1], a[:, 1, 0], a[:, 1, 1]
            s11, s12, s22 = s[:, 0, 0], 0.5 * (s[:, 0, 1] + s[:, 1, 0]), s[:, 1, 1]
            c2 = a11 * a22 - a12 * a21
            c1 = a11 * s22 + a22 * s11 - s12 * (a12 + a21)
            c0 = s11 * s22 - s12**2 - (a12 - a21) ** 2
            return np.stack([c2, c1, c0], axis=-1)
        raise ValueError(f"t_coefficients needs d <= 2 DOFs per face, got {self.d}")

    def t_values(self) -> np.ndarray:
        """The d values t = lambda + 1/lambda at each frequency, (n, d) complex, sorted so that
        the first is the least attenuated wave."""
        c = self.t_coefficients()
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            if self.d == 1:
                t = (-c[:, 1] / c[:, 0]).astype(complex)[:, None]
            else:
                c2, c1, c0 = c[:, 0], c[:, 1], c[:, 2]
                disc = c1 * c1 - 4.0 * c2 * c0
                sq = np.sqrt(disc.astype(complex))
                sgn = np.where(c1 >= 0.0, 1.0, -1.0)
                q = -0.5 * (c1 + sgn * sq)
                real_roots = disc >= 0.0
                # real roots: the stable pair q / c2, c0 / q; complex: conjugate pair
                t1 = np.where(real_roots, q / c2, (-c1 + sq) / (2.0 * c2))
                t2 = np.where(real_roots, c0 / q, (-c1 - sq) / (2.0 * c2))
                t = np.stack([t1, t2], axis=-1)
        mu = propagation_constant(t)
        order = np.argsort(mu.real, axis=-1, kind="stable")
        return np.take_along_axis(t, order, axis=-1)


def propagation_constant(t: np.ndarray) -> np.ndarray:
    """mu = alpha + i beta with alpha >= 0 and 0 <= beta <= pi from t = lambda + 1/lambda (the
    member of the pair lambda, 1/lambda with |lambda| <= 1 is e^{-alpha} e^{+-i beta})."""
    t = np.asarray(t, dtype=complex)
    with np.errstate(invalid="ignore", over="ignore"):
        mu = np.arccosh(t / 2.0)
    return np.abs(mu.real) + 1j * np.abs(mu.imag)


def condense(problem, omega, which=None) -> FaceStiffness:
    """Condense a cell to its faces at the frequencies ``omega`` (rad/s).

    ``problem`` is a :class:`WaveProblem`, or a :class:`ProblemSet` with ``which`` giving the
    problem index of every frequency (several problems condensed in one batch).
    """
    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.ndim != 1:
        raise ValueError(f"omega must be 1-dimensional, got shape {omega.shape}")
    pset = problem if isinstance(problem, ProblemSet) else problem.as_set
    if which is None:
        which = np.zeros(omega.size, dtype=np.int64)
    d = pset.dofs_per_node
    parts = [
        _power(pset.element_dynamic_stiffness(r, omega, which), c, d)
        for r, c in enumerate(pset.counts)
    ]
    # join the runs pairwise (a balanced tree) so that many single-element runs stay cheap
    while len(parts) > 1:
        joined = [
            _merge(*parts[i], *parts[i + 1], d)  # type: ignore[call-arg]
            for i in range(0, len(parts) - 1, 2)
        ]
        if len(parts) % 2:
            joined.append(parts[-1])
        parts = joined
    mat, neg, logdet = parts[0]
    return FaceStiffness(problem, omega, mat, neg, logdet)


def face_stiffness(
    cell, hz, rpm: float = 0.0, family: str = "lateral", whirl: str | None = None
) -> FaceStiffness:
    """The condensed face dynamic stiffness of ``cell`` at frequencies ``hz`` (Eq. 3.4).

    ``whirl`` must be None at rest and for axial/torsional waves, and "forward" or
    "backward" for lateral waves of a spinning cell.
    """
    from .cell import as_cell

    cell = as_cell(cell)
    hz = checks.finite_array("hz", np.atleast_1d(hz), ndim=1)
    return condense(find_problem(cell, rpm, family, whirl), hz_to_rad_s(hz))


# --------------------------------------------------------------------------- Eqs. 3.7, 3.11


def transfer_matrices(face: FaceStiffness) -> np.ndarray:
    """The transfer matrix of Eq. (3.7) at each frequency, (n, 2d, 2d).

    It maps the state (q_U, f_U) at the top of one cell to that of the next. Forming it
    inverts D_UL, which is nearly singular when evanescent waves decay strongly across the
    cell; use it for display and for short cells, and :func:`bloch_multipliers` or
    :meth:`FaceStiffness.t_values` for the eigenvalues.
    """
    d = face.d
    m = face.matrix.astype(float)
    uu, ul, lu, ll = m[:, :d, :d], m[:, :d, d:], m[:, d:, :d], m[:, d:, d:]
    ainv = np.linalg.inv(ul)
    t = np.empty_like(m)
    t[:, :d, :d] = -ainv @ uu
    t[:, :d, d:] = ainv
    t[:, d:, :d] = ll @ ainv @ uu - lu
    t[:, d:, d:] = -ll @ ainv
    return t


def bloch_multipliers(face: FaceStiffness) -> np.ndarray:
    """All 2 d Bloch multipliers lambda at each frequency, (n, 2d) complex.

    Solves (lambda^2 D_UL + lambda (D_UU + D_LL) + D_LU) q = 0 as the generalised
    eigenproblem [[0, I], [-D_LU, -S]] x = lambda [[I, 0], [0, D_UL]] x (no inverse of D_UL),
    per frequency, with the DOFs scaled to a common size first. Sorted by |lambda|.
    """
    d = face.d
    out = np.empty((face.matrix.shape[0], 2 * d), dtype=complex)
    eye = np.eye(d)
    zero = np.zeros((d, d))
    for j in range(face.matrix.shape[0]):
        dm = face.matrix[j].astype(float)
        scale = 1.0 / np.sqrt(np.abs(np.diag(dm[:d, :d]) + np.diag(dm[d:, d:])) + 1e-300)
        sc = np.diag(scale)
        a = sc @ dm[:d, d:] @ sc
        s = sc @ (dm[:d, :d] + dm[d:, d:]) @ sc
        b_lu = sc @ dm[d:, :d] @ sc
        lhs = np.block([[zero, eye], [-b_lu, -s]])
        rhs = np.block([[eye, zero], [zero, a]])
        lam = la.eigvals(lhs, rhs)
        out[j] = lam[np.argsort(np.abs(lam))]
    return out


def reciprocity_error(multipliers) -> float:
    """Largest ``|lambda_j lambda_j' - 1|`` over the reciprocal pairs of one frequency.

    The multipliers of a symmetric cell come in pairs ``lambda, 1/lambda``; sorted by
    modulus, the j-th smallest pairs with the j-th largest. In exact arithmetic the result is
    zero, so it measures how many digits a route to the multipliers kept (Chapter 3 of the
    book compares ``eig`` of :func:`transfer_matrices` with :func:`bloch_multipliers`).

    Raises
    ------
    ValueError
        If ``multipliers`` is not a one-dimensional array of an even number (at least two)
        of finite values.
    """
    lam = np.asarray(multipliers, dtype=complex)
    if lam.ndim != 1 or lam.size < 2 or lam.size % 2 or not np.all(np.isfinite(lam)):
        raise ValueError(
            "multipliers must be a 1-D array of an even number (>= 2) of finite values, "
            f"got shape {lam.shape}"
        )
    lam = lam[np.argsort(np.abs(lam))]
    return float(np.abs(lam * lam[::-1] - 1.0).max())
