"""Which floating type the exact kernel computes in: double where it is safe, x87 extended
precision otherwise (see :mod:`.batch` for the estimate and its measured errors)."""

from __future__ import annotations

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


def precision_of(arrays, precision: str = "auto") -> np.ndarray:
    """The floating type of each design of a :class:`~.batch.SegmentArrays`: "double" or
    "extended" (see the notes of :mod:`.batch`)."""
    checks.choice("precision", precision, PRECISIONS)
    if precision != "auto":
        return np.full(arrays.n_designs, precision, dtype=object)
    safe = np.finfo(float).eps * stiffness_ratio(arrays) <= DOUBLE_RTOL
    return np.where(safe, "double", "extended").astype(object)
