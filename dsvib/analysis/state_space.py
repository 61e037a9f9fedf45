"""The first-order (state-space) form of a spinning string, Eqs. (2.44)-(2.48).

The reduced equation of motion ``M q'' + Omega G q' + K q = Q`` (Eq. 2.43) is written for the
state ``X = [q; q']`` as ``M* X' + G* X = F`` with (Eq. 2.46)

    M* = [[K, 0], [0, M]],    G* = [[0, -K], [K, Omega G]].

``M*`` is symmetric and ``G*`` skew-symmetric, so a free vibration ``X = psi e^(lambda t)``
has purely imaginary eigenvalues ``lambda = +- i omega``. This module solves that problem
densely, as the dissertation does, and reads the whirl direction of each mode from the orbit
of its eigenvector. It is the reference route the book's first chapter compares with
:func:`dsvib.analysis.modal_analysis`, which works in whirl coordinates instead; it doubles
the size of the problem and is meant for small models.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as la

from .. import checks
from ..assembly import DrillString, assemble
from ..assembly.dofs import DOFS_PER_NODE
from ..units import rpm_to_rad_s

__all__ = ["StateSpaceModes", "first_order_matrices", "state_space_modes", "symmetric_form_hz"]

#: Largest number of free DOFs :func:`state_space_modes` accepts (a dense 2n x 2n problem).
MAX_DENSE_DOFS = 2000

_V, _W = 1, 2  # positions of v and w among the six DOFs of a node


def first_order_matrices(
    mass: np.ndarray, gyroscopic: np.ndarray, stiffness: np.ndarray, spin: float
) -> tuple[np.ndarray, np.ndarray]:
    """``(M*, G*)`` of Eq. (2.46) from the reduced ``M``, ``G``, ``K`` and the spin (rad/s).

    Raises
    ------
    ValueError
        If the matrices are not square of one size or ``spin`` is not finite.
    """
    spin = checks.real("spin", spin)
    m, g, k = (np.asarray(a, dtype=float) for a in (mass, gyroscopic, stiffness))
    n = m.shape[0]
    for name, a in (("mass", m), ("gyroscopic", g), ("stiffness", k)):
        if a.shape != (n, n):
            raise ValueError(f"{name} must be a square matrix of size {n}, got shape {a.shape}")
    z = np.zeros((n, n))
    return np.block([[k, z], [z, m]]), np.block([[z, -k], [k, spin * g]])


def symmetric_form_hz(m_star: np.ndarray, g_star: np.ndarray) -> np.ndarray:
    """Frequencies (Hz, ascending) of the dissertation's symmetric form, Eqs. (2.47)-(2.48):
    the eigenvalues omega^2 of ``M*^-1 K*`` with ``K* = G*^T M*^-1 G*``.

    Every frequency of the first-order problem appears twice (``+- i omega`` give the same
    omega^2).
    """
    k_star = g_star.T @ la.solve(m_star, g_star)
    omega2 = np.sort(la.eigvals(la.solve(m_star, k_star)).real)
    return np.sqrt(np.clip(omega2, 0.0, None)) / (2 * np.pi)


@dataclass(frozen=True)
class StateSpaceModes:
    """Modes of the first-order problem, the positive frequencies in ascending order.

    Attributes
    ----------
    rpm : float
    frequencies_hz : ndarray
        ``Im(lambda) / 2 pi`` of the eigenvalues with positive imaginary part.
    eigenvalues : ndarray of complex
        The same eigenvalues ``lambda``.
    displacements : ndarray of complex, shape (n_free, n_modes)
        The displacement half ``q`` of each eigenvector ``psi = [q; lambda q]``.
    free : ndarray of int
        Global DOF index (node * 6 + dof) of each row of ``displacements``.
    n_nodes : int
    m_star, g_star : ndarray
        The matrices of Eq. (2.46).
    """

    rpm: float
    frequencies_hz: np.ndarray
    eigenvalues: np.ndarray
    displacements: np.ndarray
    free: np.ndarray
    n_nodes: int
    m_star: np.ndarray
    g_star: np.ndarray

    @property
    def largest_real_part(self) -> float:
        """max |Re(lambda)| / max |Im(lambda)|: zero for an undamped string, up to rounding."""
        return float(np.abs(self.eigenvalues.real).max() / np.abs(self.eigenvalues.imag).max())

    def whirl(self) -> list[str]:
        """Whirl of each mode read from its eigenvector, at the node where the lateral motion
        is largest: the real motion ``Re(q e^(i omega t))`` orbits from +y towards +z, with a
        positive spin, exactly when ``Im(conj(V) W) < 0``; that is forward whirl."""
        out = []
        for j in range(self.displacements.shape[1]):
            v = np.zeros(self.n_nodes, dtype=complex)
            w = np.zeros(self.n_nodes, dtype=complex)
            for row, dof in enumerate(self.free):
                node, local = divmod(int(dof), DOFS_PER_NODE)
                if local == _V:
                    v[node] = self.displacements[row, j]
                elif local == _W:
                    w[node] = self.displacements[row, j]
            k = int(np.argmax(np.abs(v) ** 2 + np.abs(w) ** 2))
            out.append("forward" if np.imag(np.conj(v[k]) * w[k]) < 0 else "backward")
        return out

    def table(self) -> str:
        whirl = self.whirl()
        lines = [f"state-space modes at {self.rpm:g} rpm", f"{'mode':>4}  {'f (Hz)':>12}  whirl"]
        for j, f in enumerate(self.frequencies_hz):
            lines.append(f"{j + 1:>4}  {f:12.4f}  {whirl[j]}")
        return "\n".join(lines)


def state_space_modes(string: DrillString, rpm: float, count: int) -> StateSpaceModes:
    """The lowest ``count`` modes of ``string`` spinning at ``rpm`` from Eq. (2.46), densely.

    Raises
    ------
    TypeError
        If ``string`` is not a DrillString.
    ValueError
        If ``rpm`` is not finite, ``count`` is not a positive integer or exceeds the number
        of free DOFs, or the string has more than :data:`MAX_DENSE_DOFS` free DOFs.
    """
    if not isinstance(string, DrillString):
        raise TypeError(f"string must be a DrillString, got {type(string).__name__}")
    rpm = checks.real("rpm", rpm)
    count = checks.positive_int("count", count)
    asm = assemble(string)
    n = asm.free.size
    if n > MAX_DENSE_DOFS:
        raise ValueError(
            f"string has {n} free DOFs; the dense state-space route accepts at most "
            f"{MAX_DENSE_DOFS} (use dsvib.modal_analysis)"
        )
    if count > n:
        raise ValueError(f"count must be at most the {n} free DOFs of the string, got {count}")
    m, g, k = (a.toarray() for a in asm.reduced())
    m_star, g_star = first_order_matrices(m, g, k, rpm_to_rad_s(rpm))
    lam, psi = la.eig(-g_star, m_star)  # lambda M* psi = -G* psi
    up = np.flatnonzero(lam.imag > 0)
    up = up[np.argsort(lam.imag[up])][:count]
    return StateSpaceModes(
        rpm=rpm,
        frequencies_hz=lam.imag[up] / (2 * np.pi),
        eigenvalues=lam[up],
        displacements=psi[:n, up],
        free=asm.free.copy(),
        n_nodes=string.n_nodes,
        m_star=m_star,
        g_star=g_star,
    )
