"""Drilling fluid: the lateral added mass and the buoyant (effective) weight of a pipe.

A string in a well is full of mud and surrounded by it. Two effects are modelled here and
nothing else (the book's section *In the well* states the same assumptions):

* **Added mass, lateral only.** The mud in the bore moves sideways with the pipe, adding
  rho_f A_bore per metre. The mud outside is pushed aside as the pipe moves; for a cylinder in
  a concentric annulus of diameter D_h that adds C_a rho_f pi D_o^2 / 4 per metre with

      C_a = (D_h^2 + D_o^2) / (D_h^2 - D_o^2)     (C_a -> 1 in an unbounded fluid)

  (potential flow, Chen, Wambsganss & Jendrzejczyk 1976). The fluid is assumed inviscid and at
  rest: no viscous damping, no mud flow (so no Coriolis or centrifugal flow terms), and no fluid
  in the axial, torsional, rotary or gyroscopic inertia.
* **Buoyancy.** The axial force that stiffens (tension) or softens (compression) the string in
  bending is the *effective* tension of Lubinski (1950): the true wall force plus the pressure
  terms p_o A_o - p_i A_i. For a vertical string it is simply the weight, in the fluid, of
  everything below a point, with the effective weight per metre

      w_e = g (rho_s A_s + rho_i A_bore - rho_o A_o),

  rho_i = rho_f when the bore is full (``inside``), rho_o = rho_f when the pipe stands in the
  fluid (``outside``), 0 otherwise. For a pipe full of and surrounded by one fluid this is the
  familiar buoyant weight (rho_s - rho_f) g A_s. The weight on bit is the effective compression
  at the bit, and the neutral point is where the effective tension is zero.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from . import checks as _checks
from .materials import Material
from .sections import Section

WATER_DENSITY = 1000.0
"""kg/m^3: the reference of specific gravity (SG), so 1.2 SG mud is 1200 kg/m^3."""


@dataclass(frozen=True)
class Fluid:
    """Drilling fluid in and around the string.

    Parameters
    ----------
    density : float
        rho_f in kg/m^3, > 0 (1.2 SG mud: 1200).
    inside : bool
        The bore is full of the fluid (default True).
    outside : bool
        The string stands in the fluid (default True).
    hole_diameter : float, optional
        D_h in m for the confinement of the annulus; None (default) means unconfined
        (C_a = 1). It must exceed the outer diameter of every pipe it is used with.
    added_mass_coefficient : float, optional
        C_a >= 0 overriding the confinement formula.
    """

    density: float
    inside: bool = True
    outside: bool = True
    hole_diameter: float | None = None
    added_mass_coefficient: float | None = None

    def __post_init__(self):
        object.__setattr__(self, "density", _checks.positive("density", self.density))
        for name in ("inside", "outside"):
            if not isinstance(getattr(self, name), bool):
                raise TypeError(
                    f"{name} must be True or False, got {type(getattr(self, name)).__name__}"
                )
        if self.hole_diameter is not None:
            object.__setattr__(
                self, "hole_diameter", _checks.positive("hole_diameter", self.hole_diameter)
            )
        if self.added_mass_coefficient is not None:
            object.__setattr__(
                self,
                "added_mass_coefficient",
                _checks.non_negative("added_mass_coefficient", self.added_mass_coefficient),
            )

    @classmethod
    def mud(cls, specific_gravity: float, **kwargs) -> Fluid:
        """A fluid of the given specific gravity (1.2 -> 1200 kg/m^3)."""
        sg = _checks.positive("specific_gravity", specific_gravity)
        return cls(sg * WATER_DENSITY, **kwargs)

    @property
    def specific_gravity(self) -> float:
        return self.density / WATER_DENSITY

    def check_pipe(self, outer_diameter: float, what: str = "pipe") -> None:
        """ValueError when the hole does not clear a pipe (or stabilizer) of this OD (m)."""
        if self.hole_diameter is not None and self.hole_diameter <= outer_diameter:
            raise ValueError(
                f"hole_diameter must be larger than the {what} outer diameter "
                f"{outer_diameter:g} m; got {self.hole_diameter:g} m"
            )


def _fluid(fluid) -> Fluid | None:
    if fluid is not None and not isinstance(fluid, Fluid):
        raise TypeError(f"fluid must be a Fluid or None, got {type(fluid).__name__}")
    return fluid


def _material(material) -> Material:
    if not isinstance(material, Material):
        raise TypeError(f"material must be a Material, got {type(material).__name__}")
    return material


def _section(section) -> Section:
    if not isinstance(section, Section):
        raise TypeError(f"section must be a Section, got {type(section).__name__}")
    return section


def _outer_diameter(section: Section) -> float:
    section = _section(section)
    if section.outer_diameter is None:
        raise ValueError(
            "the fluid model needs a circular section (outer_diameter); this section has none"
        )
    return float(section.outer_diameter)


def bore_area(section: Section) -> float:
    """pi D_i^2 / 4 in m^2 (0 for a solid section)."""
    _outer_diameter(section)
    di = section.inner_diameter or 0.0
    return math.pi / 4.0 * di**2


def outer_area(section: Section) -> float:
    """pi D_o^2 / 4 in m^2: the area the outside fluid acts on."""
    return math.pi / 4.0 * _outer_diameter(section) ** 2


def added_mass_coefficient(section: Section, fluid: Fluid) -> float:
    """C_a of the outside fluid: the override, else (D_h^2 + D_o^2) / (D_h^2 - D_o^2), else 1."""
    if not isinstance(fluid, Fluid):
        raise TypeError(f"fluid must be a Fluid, got {type(fluid).__name__}")
    _section(section)
    if fluid.added_mass_coefficient is not None:
        return fluid.added_mass_coefficient
    if fluid.hole_diameter is None:
        return 1.0
    do = _outer_diameter(section)
    fluid.check_pipe(do)
    dh = fluid.hole_diameter
    return (dh**2 + do**2) / (dh**2 - do**2)


def lateral_added_mass_per_length(section: Section, fluid: Fluid | None) -> float:
    """Fluid mass per metre (kg/m) moving sideways with the pipe.

    rho_f A_bore when ``fluid.inside`` plus C_a rho_f pi D_o^2 / 4 when ``fluid.outside``;
    0 for ``fluid=None``.
    """
    _section(section)
    fluid = _fluid(fluid)
    if fluid is None:
        return 0.0
    m = 0.0
    if fluid.inside:
        m += fluid.density * bore_area(section)
    if fluid.outside:
        m += added_mass_coefficient(section, fluid) * fluid.density * outer_area(section)
    return m


def effective_mass_per_length(section: Section, material: Material, fluid: Fluid | None) -> float:
    """rho_s A_s + rho_i A_bore - rho_o A_o in kg/m: the effective weight per metre over g.

    Equals rho_s A_s without fluid, and (rho_s - rho_f) A_s for a pipe full of and surrounded
    by the fluid. It may be negative (a light, sealed pipe floats).
    """
    m = _material(material).density * _section(section).area
    fluid = _fluid(fluid)
    if fluid is None:
        return m
    if fluid.inside:
        m += fluid.density * bore_area(section)
    if fluid.outside:
        m -= fluid.density * outer_area(section)
    return m


def buoyant_weight_per_length(
    section: Section, material: Material, fluid: Fluid | None, g: float = 9.81
) -> float:
    """Effective (buoyant) weight per metre in N/m, Lubinski's w_e (see the module notes)."""
    g = _checks.non_negative("g", g)
    return g * effective_mass_per_length(section, material, fluid)


def check_fluid_on(fluid: Fluid | None, segments) -> None:
    """TypeError/ValueError when ``fluid`` is not a Fluid or does not fit the segments (a
    non-circular section, or a hole no larger than a pipe)."""
    if fluid is None:
        return
    if not isinstance(fluid, Fluid):
        raise TypeError(f"fluid must be a Fluid or None, got {type(fluid).__name__}")
    for i, s in enumerate(segments):
        if s.section.outer_diameter is None:
            raise ValueError(f"fluid needs circular sections; segments[{i}] has no outer_diameter")
        try:
            fluid.check_pipe(s.section.outer_diameter, f"segments[{i}]")
        except ValueError as exc:
            raise ValueError(f"fluid.{exc}") from None


def buoyancy_factor(material: Material, fluid: Fluid | None) -> float:
    """1 - rho_f / rho_s: buoyant over dry weight of a pipe full of and in the fluid."""
    _material(material)
    fluid = _fluid(fluid)
    if fluid is None:
        return 1.0
    return 1.0 - fluid.density / material.density


__all__ = [
    "Fluid",
    "WATER_DENSITY",
    "added_mass_coefficient",
    "bore_area",
    "buoyancy_factor",
    "buoyant_weight_per_length",
    "check_fluid_on",
    "effective_mass_per_length",
    "lateral_added_mass_per_length",
    "outer_area",
]
