"""Bloch-reduced matrices of a cell and their dense eigen-solution (Eqs. 3.16-3.28).

With the cell's DOFs split into upper face U, interior I and lower face L, a Bloch wave has
delta_L = e^{-ikL} delta_U (Eq. 3.16), i.e. delta = T delta_bar (Eq. 3.19), and the reduced
matrices are T^H M T, T^H G T, T^H K T (Eq. 3.20, with the conjugate transpose that keeps the
reduced problem Hermitian). :func:`_eig_frequencies` solves them with a dense eigen-solver:
the ``method="eig"`` route of :mod:`dsvib.periodic.bloch`, and the dissertation's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la

from .. import checks
from .cell import as_cell


@dataclass(frozen=True)
class BlochMatrices:
    """Bloch-reduced matrices of one family at one kL (Eq. 3.20).

    Attributes
    ----------
    kl : float
        Dimensionless wavenumber k L.
    family : str
    transformation : ndarray (n, n - d), complex
        T of Eq. (3.19): full DOFs (U, I, L) from the independent ones (U, I).
    mass, gyro, stiffness : ndarray (n - d, n - d), complex Hermitian
        T^H M T, T^H G_r T and T^H K T. For the lateral family ``gyro`` is the circular
        spin coupling G_r (multiply by Omega); zero for axial and torsional waves.
    """

    kl: float
    family: str
    transformation: np.ndarray = field(repr=False)
    mass: np.ndarray = field(repr=False)
    gyro: np.ndarray = field(repr=False)
    stiffness: np.ndarray = field(repr=False)


def at_kl_zero(kl):
    """True where e^{-ikL} = 1 (kL = 0, to 1e-12): there the cell's rigid translation is a
    Bloch mode with a zero frequency, which the solvers treat exactly. Elementwise."""
    return np.abs(np.exp(-1j * np.asarray(kl)) - 1.0) < 1e-12


def bloch_transformation(n_dofs: int, d: int, kl: float) -> np.ndarray:
    """T of Eq. (3.19) for ``n_dofs`` node-ordered DOFs with ``d`` per node."""
    t = np.zeros((n_dofs, n_dofs - d), dtype=complex)
    t[: n_dofs - d, :] = np.eye(n_dofs - d)
    t[n_dofs - d :, :d] = np.exp(-1j * kl) * np.eye(d)
    return t


def bloch_matrices(cell, kl: float, family: str = "lateral") -> BlochMatrices:
    """Reduced M, G_r, K of ``family`` at wavenumber ``kl`` (Eqs. 3.18-3.20)."""
    cell = as_cell(cell)
    kl = checks.real("kl", kl)
    fm = cell.family_matrices(family)
    t = bloch_transformation(fm.n_dofs, fm.dofs_per_node, kl)
    th = t.conj().T
    return BlochMatrices(kl, family, t, th @ fm.mass @ t, th @ fm.gyro @ t, th @ fm.stiffness @ t)


def _eig_frequencies(bm: BlochMatrices, spin: float) -> np.ndarray:
    """Sorted positive Bloch frequencies (rad/s) of one whirl direction by a dense solver.

    ``spin`` is +|Omega| for forward, -|Omega| for backward whirl, 0 at rest.
    """
    k, m, g = bm.stiffness, bm.mass, bm.gyro
    # At kL = 0 the rigid translation phi_0 of the cell is a Bloch mode with K phi_0 = 0 and
    # G_r phi_0 = 0 (G_r acts on slopes only): a root omega = 0 (double when spinning) that
    # decouples exactly from the M-orthogonal complement of phi_0. Remove it, so that the
    # zero is exact and, spinning, diag(K, M) is definite.
    roots0 = np.zeros(0)
    if at_kl_zero(bm.kl):
        d = bm.transformation.shape[0] - bm.transformation.shape[1]
        phi0 = np.zeros(k.shape[0], dtype=complex)
        phi0[::d] = 1.0
        z = la.null_space((m @ phi0)[None, :].conj())
        k = z.conj().T @ k @ z
        m = z.conj().T @ m @ z
        g = z.conj().T @ g @ z
        roots0 = np.zeros(1)
    if spin == 0.0:
        lam = la.eigh(k, m, eigvals_only=True)
        return np.concatenate([roots0, np.sqrt(np.clip(lam, 0.0, None))])
    n = k.shape[0]
    zero = np.zeros((n, n))
    a = np.block([[zero, k], [k, abs(spin) * g]])
    b = np.block([[k, zero], [zero, m]])
    w = la.eigh(a, b, eigvals_only=True)
    w = w[w > 0] if spin > 0 else -w[w < 0]
    return np.sort(np.concatenate([roots0, w]))


@dataclass(frozen=True)
class BlochModes:
    """Bloch modes of a cell at rest at one kL, with their shapes over the whole cell.

    Attributes
    ----------
    kl : float
    family : str
    frequencies_hz : ndarray (count,)
        Ascending.
    shapes : ndarray (n_dofs, count), complex
        Each mode on every DOF of the cell, node by node (``dofs_per_node`` per node; for the
        lateral family the displacement and its slope), the lower face included
        (``delta_L = e^{-ikL} delta_U``).
    dofs_per_node : int
    """

    kl: float
    family: str
    frequencies_hz: np.ndarray
    shapes: np.ndarray = field(repr=False)
    dofs_per_node: int


def bloch_modes(cell, kl: float, family: str = "lateral", count: int = 6) -> BlochModes:
    """The ``count`` lowest Bloch modes of the cell at rest at ``kl`` (dense, Eq. 3.20).

    Raises
    ------
    ValueError
        If ``kl`` is not finite or ``count`` is not a positive integer no larger than the
        number of independent DOFs.
    """
    bm = bloch_matrices(cell, kl, family)
    count = checks.positive_int("count", count)
    n = bm.mass.shape[0]
    if count > n:
        raise ValueError(f"count must be at most the {n} independent DOFs of the cell, got {count}")
    lam, vecs = la.eigh(bm.stiffness, bm.mass, subset_by_index=[0, count - 1])
    d = bm.transformation.shape[0] - bm.transformation.shape[1]
    return BlochModes(
        kl=bm.kl,
        family=family,
        frequencies_hz=np.sqrt(np.clip(lam, 0.0, None)) / (2 * np.pi),
        shapes=bm.transformation @ vecs,
        dofs_per_node=d,
    )
