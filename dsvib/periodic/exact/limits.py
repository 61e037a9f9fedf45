"""What the exact kernel can resolve, checked at its public entries: frequencies above its
round-off floor (:func:`~.precision.low_frequency_limit_hz`), phases across the cell below
:data:`PHASE_LIMIT`, and never a NaN attenuation returned."""

from __future__ import annotations

import math

import numpy as np

from ...analysis.stability import ResultError
from ...units import hz_to_rad_s, rpm_to_rad_s
from .precision import low_frequency_limit_hz

__all__ = ["PHASE_LIMIT", "check_fmax", "check_low_hz", "check_phase", "check_result"]


def check_low_hz(hz: np.ndarray, segs, dtype) -> None:
    """ResultError naming hz for frequencies between 0 and the kernel's low-frequency limit
    (:func:`~.precision.low_frequency_limit_hz`)."""
    if not hz.size:
        return
    low = low_frequency_limit_hz(segs, dtype)
    bad = hz[(hz > 0.0) & (hz < low)]
    if bad.size:
        raise ResultError(
            f"hz must be 0 or >= {low:.3g} Hz for this cell: below that its waves are lost "
            f"in round-off ({'double' if np.dtype(dtype) == np.float64 else 'extended'} "
            f"precision); got {bad.min():.3g} Hz"
        )


PHASE_LIMIT = 1e8
"""Largest propagating phase across the cell (rad) the kernel evaluates: sines and cosines of
larger arguments keep fewer than 8 digits in double precision (and beyond ~1e18 the
clamped-clamped counts overflow their integers)."""


def check_phase(segs, rpm: float, tension: float, hz_max: float, name: str) -> None:
    """ValueError naming ``name`` when the propagating phase across the cell at ``hz_max``
    (the larger of the rod phases and the Rayleigh bending phase of the backward whirl, the
    shorter wave; plain floats, a few microseconds) exceeds :data:`PHASE_LIMIT`."""
    w = hz_to_rad_s(hz_max)
    spin = abs(rpm_to_rad_s(rpm))
    bend = axial = torsion = 0.0
    for s in segs:
        q = tension - w * w * s.rotary_inertia - spin * w * s.polar_inertia
        r = math.sqrt(q * q + 4.0 * s.bending_stiffness * s.lateral_mass * w * w)
        mw2 = s.lateral_mass * w * w
        b2 = 2.0 * mw2 / (r + q) if q > 0.0 else (r - q) / (2.0 * s.bending_stiffness)
        bend += math.sqrt(b2) * s.length
        axial += math.sqrt(s.axial_inertia / s.axial_stiffness) * s.length
        torsion += math.sqrt(s.torsional_inertia / s.torsional_stiffness) * s.length
    phase = max(bend, w * axial, w * torsion)
    if not phase <= PHASE_LIMIT:
        f_lim = PHASE_LIMIT / (2.0 * math.pi * max(axial, torsion))
        if f_lim > hz_max:  # the rods are fine: the bending waves are too short
            raise ValueError(
                f"{name} = {hz_max:.3g} Hz is too high for this cell's bending waves: they "
                f"take {phase:.3g} rad to cross it (more than {PHASE_LIMIT:.0e} rad: sines "
                "and cosines of larger phases lose their digits); its lateral mass per "
                "length is extreme for its bending stiffness"
            )
        raise ValueError(
            f"{name} must be below about {f_lim:.3g} Hz for this cell (where a wave takes "
            f"{PHASE_LIMIT:.0e} rad to cross it: sines and cosines of larger phases lose "
            f"their digits); got {hz_max:.3g} Hz"
        )


def check_fmax(fmax_hz: float, segs, dtype) -> None:
    low = low_frequency_limit_hz(segs, dtype)
    if fmax_hz < low:
        raise ValueError(
            f"fmax_hz must be >= {low:.3g} Hz for this cell (the lowest frequency the exact "
            f"kernel resolves in its precision); got {fmax_hz:.3g} Hz"
        )


def check_result(mu: np.ndarray, hz: np.ndarray) -> None:
    """ResultError naming hz where the least attenuated wave's mu came out NaN or inf (never
    returned). (A more attenuated wave's may overflow where cosh(a L) does: that wave
    carries nothing across the cell, and the least attenuated one is what is reported.)"""
    bad = ~np.isfinite(mu[:, 0])
    if np.any(bad):
        raise ResultError(
            f"hz: the exact kernel's attenuation is not a finite number at "
            f"{', '.join(f'{h:.6g}' for h in hz[bad][:5])} Hz (the cell's data or these "
            "frequencies are too extreme for its precision); no result is returned"
        )
