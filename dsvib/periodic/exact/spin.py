"""The fastest spin the exact kernel accepts.

The finite-element path refuses a spin more than
:data:`~dsvib.analysis.stability.SPIN_RATIO_LIMIT` times the model's lowest natural frequency
(:func:`~dsvib.analysis.stability.check_spin`). The exact kernel works segment by segment
(its wavenumbers are those of one uniform segment), so it applies the same ratio to the
lowest pinned-pinned bending frequency of any of its segments, pi^2 / L^2 sqrt(EI / m):
beyond it the gyroscopic term swamps the segment's bending stiffness by more than a million,
the edge search grows without bound and the attenuation loses all its digits (measured on
the lab cell: NaN at 1e15 rpm, 46 s for one cell at 1e30 rpm; the limit there is 1.3e9 rpm,
for the full-scale pipe of Table 3.3 2e9 rpm).
"""

from __future__ import annotations

import math

import numpy as np

from ...analysis.stability import SPIN_RATIO_LIMIT, ResultError

__all__ = ["check_segments_spin", "check_spin", "spin_limit_rpm"]


def spin_limit_rpm(length, bending_stiffness, lateral_mass):
    """The largest |rpm| accepted for a uniform segment of ``length`` (m), EI (N m^2) and
    lateral mass per length (kg/m): SPIN_RATIO_LIMIT times its pinned-pinned bending
    frequency, in rpm (arrays broadcast; a cell's limit is the smallest of its segments')."""
    length = np.asarray(length, dtype=float)
    ref = np.pi**2 / length**2 * np.sqrt(np.asarray(bending_stiffness) / lateral_mass)
    return SPIN_RATIO_LIMIT * ref * 30.0 / np.pi


def check_spin(rpm, limit_rpm, name: str = "rpm", what: str = "cell") -> None:
    """ResultError naming ``name`` when the largest |rpm| exceeds the smallest ``limit_rpm``
    (scalars or arrays: a batch of designs at several speeds)."""
    worst = float(np.max(np.abs(np.asarray(rpm, dtype=float))))
    lim = float(np.min(limit_rpm))
    if worst > lim:
        raise ResultError(
            f"{name}: |rpm| must be <= {lim:.4g} for this {what} ({SPIN_RATIO_LIMIT:.0e} times "
            f"the lowest pinned-pinned bending frequency of its segments); got {worst:.4g} "
            "rpm: beyond that the exact kernel's bands and attenuation cannot be guaranteed"
        )


def check_segments_spin(segs, rpm, name: str = "rpm", what: str = "cell") -> None:
    """:func:`check_spin` for :class:`~.segments.SegmentWaves` (plain floats first: this runs
    on every evaluation)."""
    if rpm == 0.0:
        return
    scale = SPIN_RATIO_LIMIT * 30.0 * math.pi
    limit = min(scale / s.length**2 * math.sqrt(s.bending_stiffness / s.lateral_mass) for s in segs)
    if abs(rpm) > limit:
        check_spin(rpm, limit, name, what)
