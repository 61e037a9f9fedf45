"""API drill pipe with its tool joints: plain drill pipe is already a periodic string.

A joint of range-2 drill pipe is about 30 ft (9.14 m) long with a tool joint (pin plus box,
made up) at one end: made up into a string it is a periodic structure whose "inserts" are
the tool joints. :data:`DRILL_PIPES` holds three common sizes; :func:`joint_cell` makes the
unit cell (one joint), optionally with a designed insert at mid-joint, so the stop bands of a
conventional string and what added inserts do to them can be computed like any other cell.

Sources and what is nominal
---------------------------
Pipe body OD and wall (hence ID) and the nominal weights are the API drill-pipe sizes of
API Spec 5DP {cite}`api5dp` (also tabulated in API RP 7G {cite}`api7g`). The tool-joint OD
and ID are those of the standard connection for each size and grade listed in API RP 7G's
tool-joint tables and in producers' performance sheets (e.g. the 5 in 19.50 lb/ft S-135 NC50
sheet of {cite}`workstrings2011`: 6.625 in x 3.25 in, pin tong 9 in, box tong 12 in). The
tool-joint *lengths* (pin tong + box tong) are producers' nominal values, not API minimums,
and vary by maker; the joint length 9.144 m is the nominal 30 ft of range 2 (API allows
27-30 ft, and made-up joints are often a little longer). The model ignores the pipe-body upsets
(a few per cent of the joint's mass) and treats pipe, tool joint and any insert as uniform
steel tubes; the 5 in joint's modelled weight is 6 % below the sheet's adjusted weight.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import checks as _checks
from ..assembly import Segment
from ..materials import STEEL
from ..periodic import UnitCell
from ..sections import Section
from .candidate import Design
from .kernel import mesh_elements
from .materials import design_material

INCH = 0.0254
RANGE_2_JOINT_LENGTH = 30.0 * 12.0 * INCH
"""Nominal range-2 joint length, 30 ft = 9.144 m."""


@dataclass(frozen=True)
class DrillPipe:
    """One drill-pipe size with its tool joint (lengths and diameters in m)."""

    name: str
    outer_diameter: float
    inner_diameter: float
    tool_joint_outer_diameter: float
    tool_joint_inner_diameter: float
    tool_joint_length: float
    nominal_weight_lb_per_ft: float
    grade: str
    connection: str
    joint_length: float = RANGE_2_JOINT_LENGTH

    def __post_init__(self):
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")
        for f in ("outer_diameter", "tool_joint_outer_diameter", "tool_joint_length"):
            object.__setattr__(self, f, _checks.positive(f, getattr(self, f)))
        for f in ("joint_length", "nominal_weight_lb_per_ft"):
            object.__setattr__(self, f, _checks.positive(f, getattr(self, f)))
        for f in ("inner_diameter", "tool_joint_inner_diameter"):
            object.__setattr__(self, f, _checks.non_negative(f, getattr(self, f)))
        for small, big, rel in (
            ("inner_diameter", "outer_diameter", "smaller than"),
            ("tool_joint_inner_diameter", "tool_joint_outer_diameter", "smaller than"),
            ("outer_diameter", "tool_joint_outer_diameter", "no larger than"),
            ("tool_joint_length", "joint_length", "shorter than"),
        ):
            a, b = getattr(self, small), getattr(self, big)
            if a > b or (a == b and rel != "no larger than"):
                raise ValueError(f"{small} must be {rel} {big} ({b:g} m); got {a:g} m")

    @property
    def pipe_section(self) -> Section:
        return Section.hollow_circle(self.outer_diameter, self.inner_diameter)

    @property
    def tool_joint_section(self) -> Section:
        return Section.hollow_circle(self.tool_joint_outer_diameter, self.tool_joint_inner_diameter)

    @property
    def mass_per_m(self) -> float:
        """Modelled mass per metre of made-up string (kg/m), tool joints included."""
        tj, body = self.tool_joint_length, self.joint_length - self.tool_joint_length
        area = self.pipe_section.area * body + self.tool_joint_section.area * tj
        return STEEL.density * area / self.joint_length


_IN = INCH
DRILL_PIPES: dict[str, DrillPipe] = {
    "5in-19.5-S": DrillPipe(
        "5in-19.5-S",
        5.0 * _IN,
        4.276 * _IN,
        6.625 * _IN,
        3.25 * _IN,
        21.0 * _IN,
        19.5,
        "S-135",
        "NC50",
    ),
    "5.5in-21.9-S": DrillPipe(
        "5.5in-21.9-S",
        5.5 * _IN,
        4.778 * _IN,
        7.25 * _IN,
        3.5 * _IN,
        23.0 * _IN,
        21.9,
        "S-135",
        "5-1/2 FH",
    ),
    "3.5in-13.3-S": DrillPipe(
        "3.5in-13.3-S",
        3.5 * _IN,
        2.764 * _IN,
        5.0 * _IN,
        2.125 * _IN,
        23.0 * _IN,
        13.3,
        "S-135",
        "NC38",
    ),
}
"""Common API sizes, by name: OD-nominal weight-grade."""


def drill_pipe(name: str) -> DrillPipe:
    """A :data:`DRILL_PIPES` entry by name (ValueError listing the names otherwise)."""
    _checks.choice("name", name, DRILL_PIPES)
    return DRILL_PIPES[name]


def check_insert(insert, pipe_outer_diameter: float, name: str = "design") -> None:
    """TypeError/ValueError naming ``name`` unless ``insert`` is a
    :class:`~dsvib.design.Design` (which checks its own sizes and material) whose insert fits
    on a pipe of this outer diameter (m): outer diameter >= the pipe's, as a design file's
    bounds require."""
    if not isinstance(insert, Design):
        raise TypeError(f"{name} must be a dsvib.design.Design, got {type(insert).__name__}")
    od = insert.insert_outer_diameter
    if od < pipe_outer_diameter:
        raise ValueError(
            f"{name}.insert_outer_diameter must be >= the pipe's outer diameter "
            f"({pipe_outer_diameter:g} m); got {od:g} m"
        )


def joint_cell(
    pipe: DrillPipe | str, *, insert=None, tension: float = 0.0, fmax_hz: float = 100.0
) -> UnitCell:
    """One joint of drill pipe as a unit cell: pipe body, then its tool joint.

    Parameters
    ----------
    pipe : DrillPipe or str
    insert : dsvib.design.Design, optional
        A designed insert placed at mid-joint (its ``cell_length`` is ignored: the joint is
        the cell), making the cell pipe / insert / pipe / tool joint.
    tension : float
        Uniform axial force in N (>= 0).
    fmax_hz : float
        The mesh resolves this frequency (finite-element path).
    """
    pipe = drill_pipe(pipe) if isinstance(pipe, str) else pipe
    if not isinstance(pipe, DrillPipe):
        raise TypeError(f"pipe must be a DrillPipe or one of its names, got {type(pipe).__name__}")
    fmax_hz = _checks.positive("fmax_hz", fmax_hz)
    ps, ts = pipe.pipe_section, pipe.tool_joint_section
    body = pipe.joint_length - pipe.tool_joint_length

    def seg(length, section, material, label):
        n = mesh_elements(length, section, material, fmax_hz)
        return Segment(length, section, material, n, label)

    tj = seg(pipe.tool_joint_length, ts, STEEL, "tool joint")
    segs: tuple[Segment, ...]
    if insert is None:
        segs = (seg(body, ps, STEEL, "pipe"), tj)
    else:
        check_insert(insert, pipe.outer_diameter, "insert")
        li = insert.insert_length
        if li >= body:
            raise ValueError(
                f"insert.insert_length must be shorter than the pipe body "
                f"({body:g} m); got {li:g} m"
            )
        isec = Section.hollow_circle(insert.insert_outer_diameter, insert.insert_inner_diameter)
        half = 0.5 * (body - li)
        segs = (
            seg(half, ps, STEEL, "pipe"),
            seg(li, isec, design_material(insert.insert_material), "insert"),
            seg(half, ps, STEEL, "pipe"),
            tj,
        )
    return UnitCell(segs, tension=tension, name=f"{pipe.name} joint")
