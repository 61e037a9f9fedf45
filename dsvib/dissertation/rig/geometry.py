"""The laboratory rig of Chapter 4: dimensions, insert layouts and the rod builder.

Positions in this module are *rig positions*: metres from the upper end of the rod, which
hangs from the chuck of an inverted lathe. A finite-element model starts at its upper
support, so its own coordinate is the rig position minus :attr:`RigModel.origin`.

Sources (Alsaffar 2018): Table 3.1 (rod, inserts, material); Section 4.2 (sleeve bearing at
L - L_in, stinger at about L - 3 in, laser sensors 3.5 in below the upper end); Table 4.1
(shaker moving mass).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ... import checks
from ...assembly import DrillString, Segment
from ...materials import Material
from ...sections import Section
from ...units import INCH
from ..data import (
    LAB_INSERT_LENGTH,
    LAB_INSERT_OUTER_DIAMETER,
    LAB_INSERTS,
    LAB_MATERIAL,
    LAB_SHAFT_DIAMETER,
    LAB_TOTAL_LENGTH,
)

ROD_LENGTH = LAB_TOTAL_LENGTH
"""L of Table 3.1 in m (69.75 in)."""
ROD_DIAMETER = LAB_SHAFT_DIAMETER
"""D_sh of Table 3.1 in m (1/8 in)."""
INSERT_LENGTH = LAB_INSERT_LENGTH
"""L_in of Table 3.1 in m (1/4 in)."""
INSERT_DIAMETER = LAB_INSERT_OUTER_DIAMETER
"""Outer diameter of an insert in m (2 in)."""
N_INSERTS = LAB_INSERTS
"""Number of inserts (Table 3.1, Section 4.4)."""
SENSOR_DEPTH = 3.5 * INCH
"""The laser sensors are 3.5 in below the upper end (Section 4.2), m."""
STINGER_DEPTH = ROD_LENGTH - 3.0 * INCH
"""The shaker's stinger acts at about L - 3 in (Section 4.2), m."""
BEARING_LENGTH = 1.0 * INCH
"""The sleeve bearing is one inch long (Section 4.2), m."""
BEARING_LOWER_END = ROD_LENGTH - INSERT_LENGTH
"""The text puts the simple support at L - L_in (Sections 3.2.3 and 4.2), m."""
SHAKER_MOVING_MASS = 0.2
"""Moving-element mass of the V408 shaker, Table 4.1, kg."""

LAYOUTS = ("insert-shaft", "shaft-insert", "centred")
"""How the five equally spaced inserts can sit in their cells of pitch L/5.

``"insert-shaft"``: each cell is an insert followed by shaft, counted from the upper end,
so the first insert sits at the very top of the rod (inside the chuck's grip).
``"shaft-insert"``: each cell is shaft followed by an insert (T = T_in T_sh of Section
3.2.3 read from the top), so the fifth insert occupies [L - L_in, L], below the bearing.
``"centred"``: each insert in the middle of its cell (all five free to move).
"""


INSERT_SECTIONS = ("solid", "annular")
"""The two readings of an insert-carrying piece of rod (see :class:`RigGeometry`)."""


@dataclass(frozen=True)
class RigGeometry:
    """Dimensions and material of the laboratory string (Table 3.1).

    All lengths in m. ``insert`` says what section a piece of rod carrying an insert has:
    ``"solid"`` (the default), the insert plus the rod through its bore, a solid disc of
    ``insert_diameter``; ``"annular"``, the printed ring (``insert_diameter`` /
    ``rod_diameter``) alone, as :func:`dsvib.dissertation.chapter3.lab_cell` reads it too.
    """

    rod_length: float = ROD_LENGTH
    rod_diameter: float = ROD_DIAMETER
    insert_length: float = INSERT_LENGTH
    insert_diameter: float = INSERT_DIAMETER
    n_inserts: int = N_INSERTS
    material: Material = field(default=LAB_MATERIAL)
    insert: str = "solid"

    def __post_init__(self):
        checks.choice("insert", self.insert, INSERT_SECTIONS)
        for name in ("rod_length", "rod_diameter", "insert_length", "insert_diameter"):
            object.__setattr__(self, name, checks.positive(name, getattr(self, name)))
        object.__setattr__(self, "n_inserts", checks.positive_int("n_inserts", self.n_inserts))
        if not isinstance(self.material, Material):
            raise TypeError(f"material must be a Material, got {type(self.material).__name__}")
        if self.insert_diameter <= self.rod_diameter:
            raise ValueError(
                f"insert_diameter must exceed rod_diameter ({self.rod_diameter!r} m), "
                f"got {self.insert_diameter!r} m"
            )
        if self.insert_length * self.n_inserts >= self.rod_length:
            raise ValueError("the inserts (n_inserts * insert_length) must be shorter than the rod")

    @property
    def pitch(self) -> float:
        """Cell length L / n_inserts in m (354.33 mm)."""
        return self.rod_length / self.n_inserts

    @property
    def shaft_section(self) -> Section:
        return Section.solid_circle(self.rod_diameter)

    @property
    def insert_section(self) -> Section:
        """The rod with an insert on it: a solid disc (insert plus the rod in its bore), or
        the ring alone with ``insert="annular"``."""
        if self.insert == "annular":
            return Section.hollow_circle(self.insert_diameter, self.rod_diameter)
        return Section.solid_circle(self.insert_diameter)

    @property
    def insert_mass(self) -> float:
        """Mass of one insert (the ring, without the rod in its bore), kg (about 0.103 kg)."""
        ring = Section.hollow_circle(self.insert_diameter, self.rod_diameter).area
        return self.material.density * ring * self.insert_length

    @property
    def rod_mass(self) -> float:
        """Mass of the bare rod, kg (about 0.112 kg)."""
        return self.material.density * self.shaft_section.area * self.rod_length

    def insert_tops(self, layout: str = "insert-shaft") -> tuple[float, ...]:
        """Rig positions (m from the upper end) of the upper faces of the inserts."""
        checks.choice("layout", layout, LAYOUTS)
        p, li, n = self.pitch, self.insert_length, self.n_inserts
        if layout == "insert-shaft":
            tops = [k * p for k in range(n)]
        elif layout == "shaft-insert":
            tops = [(k + 1) * p - li for k in range(n)]
        else:
            tops = [(k + 0.5) * p - 0.5 * li for k in range(n)]
        return tuple(float(t) for t in tops)


LAB = RigGeometry()
"""The rig of Table 3.1."""


def _count(length: float, size: float) -> int:
    return max(1, math.ceil(length / size - 1e-9))


def rod_segments(
    top: float,
    bottom: float,
    inserts=(),
    nodes=(),
    geometry: RigGeometry = LAB,
    element_size: float = 0.015,
) -> tuple[Segment, ...]:
    """Segments of the rod between two rig positions, with inserts and nodes where needed.

    Parameters
    ----------
    top, bottom : float
        Rig positions of the first and last node (m from the upper end), top < bottom.
    inserts : iterable of float
        Rig positions of the upper faces of inserts; only inserts lying wholly inside
        [top, bottom] are kept (an insert above ``top`` is held by the upper support, one below
        ``bottom`` is not part of the model).
    nodes : iterable of float
        Further rig positions that must be nodes (supports, sensor, stinger).
    element_size : float
        Largest shaft element, m. Each insert is a single element: it is about 65 000 times
        stiffer in bending than the rod, and splitting it into shorter elements only makes the
        stiffness matrix ill-conditioned (the lowest frequencies then lose digits).
    """
    top = checks.non_negative("top", top)
    bottom = checks.positive("bottom", bottom)
    size = checks.positive("element_size", element_size)
    if not top < bottom <= geometry.rod_length * (1 + 1e-12):
        raise ValueError(
            f"need 0 <= top < bottom <= {geometry.rod_length:g} m, "
            f"got top={top:g}, bottom={bottom:g}"
        )
    li = geometry.insert_length
    kept = [float(s) for s in inserts if s >= top - 1e-12 and s + li <= bottom + 1e-12]
    points = {top, bottom}
    for s in kept:
        points |= {s, s + li}
    for x in nodes:
        x = float(x)
        if not top - 1e-12 <= x <= bottom + 1e-12:
            raise ValueError(f"node position {x:g} m is outside [{top:g}, {bottom:g}] m")
        points.add(x)
    merged: list[float] = []
    for x in sorted(points):
        if not merged or x - merged[-1] > 1e-9:
            merged.append(x)
    merged[-1] = bottom
    segments = []
    for a, b in zip(merged[:-1], merged[1:], strict=True):
        length = round(b - a, 12)  # drop the float noise of the subtraction (< 1e-12 m)
        if any(abs(a - s) < 1e-9 for s in kept) and abs(length - li) < 1e-9:
            segments.append(
                Segment(length, geometry.insert_section, geometry.material, 1, "insert")
            )
        else:
            n = _count(length, size)
            segments.append(Segment(length, geometry.shaft_section, geometry.material, n, "shaft"))
    return tuple(segments)


@dataclass(frozen=True)
class RigModel:
    """A finite-element model of the rig and where it sits on the rod.

    Attributes
    ----------
    name : str
        The preset name (``"lab-rig"``, ``"lab-rig-dissertation-conventional"``, ...).
    string : DrillString
        The model; its x = 0 is its upper support.
    origin : float
        Rig position of the model's x = 0 (m from the rod's upper end).
    inserts : tuple of float
        Rig positions of the upper faces of the inserts inside the model.
    state : {"rest", "spinning"}
        Which support condition the model has (see :mod:`dsvib.dissertation.rig.models`).
    description : str
    insert_length : float
        Length of an insert, m.
    """

    name: str
    string: DrillString
    origin: float
    inserts: tuple[float, ...]
    state: str = "rest"
    description: str = ""
    insert_length: float = INSERT_LENGTH

    @property
    def periodic(self) -> bool:
        return bool(self.inserts)

    @property
    def end(self) -> float:
        """Rig position of the model's last node."""
        return self.origin + self.string.length

    def position(self, rig_position: float) -> float:
        """Model coordinate of a rig position; ValueError when it is not on the model."""
        x = checks.real("rig_position", rig_position) - self.origin
        if x < -1e-9 or x > self.string.length + 1e-9:
            raise ValueError(
                f"rig position {rig_position:g} m is outside the model, which spans "
                f"[{self.origin:g}, {self.end:g}] m of the rod"
            )
        return float(min(max(x, 0.0), self.string.length))

    def rig_positions(self) -> np.ndarray:
        """Rig positions of the model's nodes."""
        return self.origin + self.string.nodes

    @property
    def sensor_at(self) -> float:
        """Model coordinate of the laser sensors (3.5 in below the rod's upper end)."""
        return self.position(SENSOR_DEPTH)

    @property
    def stinger_at(self) -> float:
        """Model coordinate of the stinger (L - 3 in)."""
        return self.position(STINGER_DEPTH)
