"""Which floating type the exact kernel computes in: double where it is safe, x87 extended
precision otherwise (see :mod:`.batch` for the estimate and its measured errors)."""

from __future__ import annotations

import math

import numpy as np

from ... import checks
from ..waves import EXTENDED

DOUBLE_RTOL = 1e-5
"""Largest estimated relative edge error (eps_64 x stiffness ratio) accepted in double in a
batch (where double halves the arithmetic) and on the compiled path (:mod:`.fast`, which
has no extended type)."""
SINGLE_DOUBLE_RTOL = 1e-8
"""The same for one cell on the NumPy path (:func:`~dsvib.periodic.exact.all_band_edges_hz`
without numba, or with a Timoshenko segment): a lone NumPy evaluation is bound by per-call
overhead, not arithmetic, and the edge functions' round-off
near the lab cell's lowest edge (estimate 2.4e-6) costs regula-falsi steps and a fall-back
k-section in double (measured 3.6 against 2.5 ms); so only cells that are clean in double
use it there."""
PRECISIONS = ("auto", "double", "extended")


def dtype_of(seg):
    """The floating type of a segment's properties: a :class:`~.segments.SegmentStack` carries
    its own (``dtype``); a single :class:`~.segments.SegmentWaves` is computed in EXTENDED."""
    return getattr(seg, "dtype", EXTENDED)


def stiffness_ratio(arrays) -> np.ndarray:
    """kappa of each design (N,) of a :class:`~.batch.SegmentArrays`: largest over
    smallest static segment stiffness of each family (bending EI / L^3, rods EA / L and
    GJ / L), the largest over the families."""
    ratios = []
    for k, p in (("bending_stiffness", 3), ("axial_stiffness", 1), ("torsional_stiffness", 1)):
        s = getattr(arrays, k) / arrays.length**p
        ratios.append(s.max(axis=1) / s.min(axis=1))
    return np.max(ratios, axis=0)


def waves_precision(segs, precision: str = "auto", rtol: float = SINGLE_DOUBLE_RTOL):
    """The floating type (np.float64 or EXTENDED) for one cell's :class:`SegmentWaves`:
    with "auto", double where eps_64 x stiffness ratio <= ``rtol``."""
    checks.choice("precision", precision, PRECISIONS)
    if precision != "auto":
        return np.float64 if precision == "double" else EXTENDED
    ratio = 1.0
    for k, p in (("bending_stiffness", 3), ("axial_stiffness", 1), ("torsional_stiffness", 1)):
        s = [getattr(w, k) / w.length**p for w in segs]  # a few segments: plain floats
        ratio = max(ratio, max(s) / min(s))
    return np.float64 if _EPS * ratio <= rtol else EXTENDED


_EPS = float(np.finfo(float).eps)
_EPS_EXTENDED = float(np.finfo(EXTENDED).eps)


def batch_low_frequency_limit_hz(arrays, precision: np.ndarray) -> np.ndarray:
    """:func:`low_frequency_limit_hz` of each design (N,) of a :class:`~.batch.SegmentArrays`,
    ``precision`` the "double" / "extended" of each (:func:`precision_of`)."""
    length = arrays.length.sum(axis=1)
    mass = (arrays.lateral_mass * arrays.length).sum(axis=1)
    ei = arrays.bending_stiffness.min(axis=1)
    f_ref = np.pi / (2.0 * length**2) * np.sqrt(ei * length / mass)
    eps = np.where(precision == "double", _EPS, float(np.finfo(EXTENDED).eps))
    return f_ref * np.sqrt(eps * stiffness_ratio(arrays))


def low_frequency_limit_hz(segs, dtype) -> float:
    """The lowest positive frequency (Hz) at which the kernel resolves one cell's waves in
    the floating type ``dtype``: f_ref sqrt(eps kappa), f_ref the pinned-pinned bending
    frequency of one beam of the cell's length, softest EI and total lateral mass, kappa
    the stiffness ratio of :func:`waves_precision`. Below it the Bloch polynomial's
    t - 2 ~ (omega / omega_ref)^2 is lost in the condensation's round-off (eps kappa) and
    the attenuation is noise (measured on the lab cell: up to 0.01 Np per cell below
    1e-4 Hz, where the cell passes every wave; this limit is 7e-4 Hz there in extended
    precision, 0.03 Hz in double)."""
    length = mass = 0.0
    ei = math.inf
    bend, axial, torsion = [], [], []
    for s in segs:  # one pass in plain floats: this runs on every evaluation
        length += s.length
        mass += s.lateral_mass * s.length
        ei = min(ei, s.bending_stiffness)
        bend.append(s.bending_stiffness / s.length**3)
        axial.append(s.axial_stiffness / s.length)
        torsion.append(s.torsional_stiffness / s.length)
    ratio = max(1.0, *(max(k) / min(k) for k in (bend, axial, torsion)))
    f_ref = math.pi / (2.0 * length * length) * math.sqrt(ei * length / mass)
    eps = _EPS if np.dtype(dtype) == np.float64 else _EPS_EXTENDED
    return f_ref * math.sqrt(eps * ratio)


def precision_of(arrays, precision: str = "auto") -> np.ndarray:
    """The floating type of each design of a :class:`~.batch.SegmentArrays`: "double" or
    "extended" (see the notes of :mod:`.batch`)."""
    checks.choice("precision", precision, PRECISIONS)
    if precision != "auto":
        return np.full(arrays.n_designs, precision, dtype=object)
    safe = np.finfo(float).eps * stiffness_ratio(arrays) <= DOUBLE_RTOL
    return np.where(safe, "double", "extended").astype(object)
