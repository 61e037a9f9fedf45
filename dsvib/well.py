"""The bottom-hole assembly in the well: stabilizers, the bit, weight and the neutral point.

A stabilizer is a short blade sub whose blades nearly touch the wall. In a lateral model it is
either a rigid lateral support (``stiffness=None``: v = w = 0, the ``"pinned"`` support of
Section 2.3) or a lateral spring of the given stiffness on v and w (the wall's contact
stiffness). Its outer diameter must clear the hole; the gap is not modelled (the blade is
assumed in contact). The bit is a support at the bottom: ``"pinned"`` for a bit held laterally
by the rock, or a lateral spring for a softer wellbore.

The weight on bit and the neutral point are those of the effective tension of
:mod:`dsvib.fluid`: the neutral point is where the buoyant weight of the string below equals
the weight on bit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import checks as _checks
from .assembly.model import DrillString, Spring, Support
from .fluid import Fluid


@dataclass(frozen=True)
class Stabilizer:
    """A stabilizer at ``at`` m from the top, blade diameter ``outer_diameter`` m.

    ``stiffness`` (N/m, >= 0) makes it a lateral spring on v and w; None (default) a rigid
    lateral support.
    """

    at: float
    outer_diameter: float
    stiffness: float | None = None
    label: str = "stabilizer"

    def __post_init__(self):
        object.__setattr__(self, "at", _checks.non_negative("at", self.at))
        object.__setattr__(
            self, "outer_diameter", _checks.positive("outer_diameter", self.outer_diameter)
        )
        if self.stiffness is not None:
            object.__setattr__(self, "stiffness", _checks.non_negative("stiffness", self.stiffness))
        if not isinstance(self.label, str):
            raise TypeError(f"label must be a string, got {type(self.label).__name__}")

    def check_hole(self, fluid: Fluid | None) -> None:
        """ValueError when the blades do not fit in the hole of ``fluid`` (if it has one)."""
        if fluid is not None and not isinstance(fluid, Fluid):
            raise TypeError(f"fluid must be a Fluid or None, got {type(fluid).__name__}")
        if fluid is not None and fluid.hole_diameter is not None:
            if self.outer_diameter > fluid.hole_diameter:
                raise ValueError(
                    f"stabilizer outer_diameter {self.outer_diameter:g} m at {self.at:g} m is "
                    f"larger than the hole_diameter {fluid.hole_diameter:g} m"
                )

    def constraint(self) -> Support | Spring:
        """The Support (rigid) or Spring (v, w) it puts on the string."""
        if self.stiffness is None:
            return Support(self.at, "pinned")
        return Spring(self.at, ("v", "w"), self.stiffness)


def stabilizer_constraints(stabilizers, fluid: Fluid | None = None):
    """(supports, springs) of a sequence of :class:`Stabilizer`, each checked against the hole."""
    supports: list[Support] = []
    springs: list[Spring] = []
    for i, s in enumerate(stabilizers):
        if not isinstance(s, Stabilizer):
            raise TypeError(f"stabilizers[{i}] must be a Stabilizer, got {type(s).__name__}")
        s.check_hole(fluid)
        c = s.constraint()
        if isinstance(c, Support):
            supports.append(c)
        else:
            springs.append(c)
    return tuple(supports), tuple(springs)


def effective_tension(model: DrillString) -> np.ndarray:
    """Effective tension (N, tension positive) at every node: Lubinski's, with the fluid."""
    if not isinstance(model, DrillString):
        raise TypeError(f"model must be a DrillString, got {type(model).__name__}")
    f1, f2 = model.axial_force()
    return np.concatenate([f1, f2[-1:]])


def neutral_point(model: DrillString) -> float | None:
    """Depth (m from the top) where the effective tension changes sign, linearly interpolated
    between nodes; None when it does not change sign (no compression, or no gravity)."""
    t = effective_tension(model)
    x = model.nodes
    idx = np.flatnonzero((t[:-1] > 0.0) & (t[1:] <= 0.0))
    if idx.size == 0:
        return None
    i = int(idx[0])
    return float(x[i] + (x[i + 1] - x[i]) * t[i] / (t[i] - t[i + 1]))


def hook_load(model: DrillString) -> float:
    """Effective tension at the top in N (the hook load less the block weight)."""
    return float(effective_tension(model)[0])


__all__ = [
    "Stabilizer",
    "effective_tension",
    "hook_load",
    "neutral_point",
    "stabilizer_constraints",
]
