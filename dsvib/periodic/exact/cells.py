"""From a :class:`~dsvib.periodic.UnitCell` to the exact kernel's segment properties: the
closed-form constants of each uniform segment (beam theory, the cell's drilling fluid as
lateral added mass) and the cell's uniform axial force."""

from __future__ import annotations

import numpy as np

from ... import checks
from ...elements.theory import resolve_beam
from ...fluid import lateral_added_mass_per_length as fluid_added_mass
from ..cell import UnitCell, as_cell
from .segments import BEAM_THEORIES, SegmentWaves


def cell_waves(
    cell, beam: str | None = None, lateral_added_mass_per_length=0.0
) -> tuple[SegmentWaves, ...]:
    """The :class:`~.segments.SegmentWaves` of every segment of ``cell`` (top down).

    ``beam`` None follows the cell's ``beam`` and ``rotary_inertia``; the cell's ``fluid``
    adds its lateral added mass (:func:`dsvib.fluid.lateral_added_mass_per_length`) to the
    ``lateral_added_mass_per_length`` given here."""
    cell = as_cell(cell)
    if beam is None:
        beam = resolve_beam(getattr(cell, "beam", "rayleigh"), cell.rotary_inertia)
    checks.choice("beam", beam, BEAM_THEORIES)
    n = len(cell.segments)
    if np.ndim(lateral_added_mass_per_length) == 0:
        added = [lateral_added_mass_per_length] * n
    else:
        added = list(lateral_added_mass_per_length)
        if len(added) != n:
            raise ValueError(
                f"lateral_added_mass_per_length must be one number or one per "
                f"segment ({n}); got {len(added)} values"
            )
    added = [checks.non_negative("lateral_added_mass_per_length", a) for a in added]
    fluid = getattr(cell, "fluid", None)
    if fluid is not None:  # the cell's drilling fluid (issue 11): lateral added mass only
        added = [
            a + fluid_added_mass(s.section, fluid)
            for s, a in zip(cell.segments, added, strict=True)
        ]
    return tuple(
        SegmentWaves._checked(s, beam, a) for s, a in zip(cell.segments, added, strict=True)
    )


def cell_tension(cell: UnitCell, tension) -> float:
    if tension is None:
        if not cell.is_uniform_force:
            raise ValueError(
                "the exact kernel needs a uniform axial force: the cell's "
                "tension_end differs from its tension; pass tension= (N)"
            )
        return cell.tension
    t = checks.real("tension", tension)
    if t < 0.0:
        raise ValueError(f"tension must be >= 0 N (tension positive); got {t:g} N")
    return t
