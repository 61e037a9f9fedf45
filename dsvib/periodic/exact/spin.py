"""The fastest spin the exact kernel accepts.

The finite-element path refuses a spin more than
:data:`~dsvib.analysis.stability.SPIN_RATIO_LIMIT` times the model's lowest natural frequency
(:func:`~dsvib.analysis.stability.check_spin`). The exact kernel applies the same limit to
its cells, with the lowest pinned-pinned bending frequency of the cell taken as one uniform
beam of its length, its softest EI and its total lateral mass,
pi^2 / L^2 sqrt(EI_min L / m_total): beyond it the gyroscopic term swamps the bending
stiffness by more than a million, the edge search grows without bound and the attenuation
loses all its digits (measured on the lab cell: NaN at 1e15 rpm, 46 s for one cell at 1e30).
"""

from __future__ import annotations

import math

import numpy as np

from ...analysis.stability import SPIN_RATIO_LIMIT, ResultError

__all__ = ["check_segments_spin", "check_spin", "spin_limit_rpm"]


def spin_limit_rpm(length, min_bending_stiffness, lateral_mass_total):
    """The largest |rpm| accepted for a cell of total ``length`` (m), softest EI (N m^2) and
    total lateral mass (kg): SPIN_RATIO_LIMIT times its reference frequency, in rpm
    (arrays broadcast)."""
    length = np.asarray(length, dtype=float)
    ref = np.pi**2 / length**2 * np.sqrt(min_bending_stiffness * length / lateral_mass_total)
    return SPIN_RATIO_LIMIT * ref * 30.0 / np.pi


def check_spin(rpm, limit_rpm, name: str = "rpm", what: str = "cell") -> None:
    """ResultError naming ``name`` when the largest |rpm| exceeds the smallest ``limit_rpm``
    (scalars or arrays: a batch of designs at several speeds)."""
    worst = float(np.max(np.abs(np.asarray(rpm, dtype=float))))
    lim = float(np.min(limit_rpm))
    if worst > lim:
        raise ResultError(
            f"{name}: |rpm| must be <= {lim:.4g} for this {what} ({SPIN_RATIO_LIMIT:.0e} times "
            f"its lowest pinned-pinned bending frequency); got {worst:.4g} rpm: beyond that "
            "the exact kernel's bands and attenuation cannot be guaranteed"
        )


def check_segments_spin(segs, rpm, name: str = "rpm") -> None:
    """:func:`check_spin` for one cell given as :class:`~.segments.SegmentWaves` (top down)."""
    if rpm == 0.0:
        return
    length = math.fsum(s.length for s in segs)
    mass = math.fsum(s.lateral_mass * s.length for s in segs)
    ei = min(s.bending_stiffness for s in segs)
    # plain floats first (this runs on every evaluation); the message from check_spin
    limit = SPIN_RATIO_LIMIT * 30.0 / length**2 * math.sqrt(ei * length / mass) * math.pi
    if abs(rpm) > limit:
        check_spin(rpm, spin_limit_rpm(length, ei, mass), name)
