"""The unit cell of a periodic string and its finite-element matrices, family by family.

A :class:`UnitCell` is a sequence of :class:`~dsvib.Segment` (shaft, insert, any number of
layers), meshed with the element code of the finite string (:func:`dsvib.elements.beam_element`
and :func:`dsvib.elements.geometric_stiffness`). Its first node is the *upper face* U and its
last node the *lower face* L of Section 3.3; everything in between is interior.

For a straight cell of circular sections the three wave families do not couple, so every
analysis in :mod:`dsvib.periodic` works on one family at a time, with ``d`` DOFs per node:

* ``axial``: u (d = 1);
* ``torsional``: theta_x (d = 1);
* ``lateral``: one bending plane (v, dv/dx) (d = 2). Spinning, the circular whirl coordinate
  r = v + i w (w-plane in the basis (w, dw/dx)) turns M q'' + Omega G q' + K q = 0 into
  M r'' - i Omega G_r r' + K r = 0 with a *real symmetric* G_r, so that a harmonic whirl
  r = phi e^{i omega t} obeys (K - omega^2 M + Omega omega G_r) phi = 0. With omega > 0 the
  orbit turns with the spin (forward whirl); the backward whirl at frequency omega > 0 obeys
  the same equation with the sign of the G_r term flipped. Each whirl direction is therefore a
  real symmetric problem of the size of one bending plane.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from .. import checks
from ..assembly import Segment
from ..assembly.model import node_positions
from ..elements.shape import V_PLANE, W_PLANE, W_SIGNS
from ..elements.theory import check_options, element_of, geometric_of
from ..fluid import Fluid
from ..materials import Material
from ..sections import Section
from .families import (  # re-exported: the family split is part of the cell's interface
    DOFS_PER_NODE,
    FAMILIES,
    FAMILY_DOFS,
    WHIRLS,
    ElementRun,
    FamilyMatrices,
)

__all__ = [
    "DOFS_PER_NODE",
    "FAMILIES",
    "FAMILY_DOFS",
    "INSERT_POSITIONS",
    "WHIRLS",
    "ElementRun",
    "FamilyMatrices",
    "UnitCell",
    "as_cell",
]

INSERT_POSITIONS = ("start", "middle", "end")


@dataclass(frozen=True)
class UnitCell:
    """One cell of a periodic string: segments from the upper face U to the lower face L.

    Parameters
    ----------
    segments : sequence of Segment
        From the top of the cell down. Every section must be circular (axisymmetric): the
        whirl decoupling and the family split rely on it.
    tension : float
        Axial force at the upper face in N, tension positive, >= 0 (default 0).
    tension_end : float, optional
        Axial force at the lower face in N (>= 0); the force varies linearly in between.
        None (default) means uniform, equal to ``tension``.
    rotary_inertia : bool
        Include the rotary-inertia mass (default True). Without it the lab cell's
        278-324 Hz stop band disappears.
    name : str
    fluid, beam : drilling fluid and bending theory, as in :class:`~dsvib.DrillString`

    Notes
    -----
    A free periodic beam under compression buckles at long wavelengths (kL -> 0), so the
    Bloch analysis accepts tension only. A linearly varying force makes the cell a local
    model of one cell of a string hanging under its own weight; strictly, such a string is
    not periodic, and the cell's bands are those of an infinite string with that cell's force
    repeated.

    Examples
    --------
    >>> from dsvib import Section, STAINLESS
    >>> cell = UnitCell.with_insert(
    ...     cell_length=0.35433, shaft_section=Section.solid_circle(0.003175),
    ...     insert_length=0.00635, insert_section=Section.solid_circle(0.0508),
    ...     material=STAINLESS, shaft_elements=50, insert_elements=2)
    >>> cell.n_elements, round(cell.length, 5)
    (52, 0.35433)
    """

    segments: tuple[Segment, ...]
    tension: float = 0.0
    tension_end: float | None = None
    rotary_inertia: bool = True
    name: str = "cell"
    fluid: Fluid | None = None
    beam: str = "rayleigh"

    def __post_init__(self):
        segs = tuple(self.segments) if not isinstance(self.segments, Segment) else (self.segments,)
        if not segs:
            raise ValueError("segments must contain at least one Segment")
        for i, s in enumerate(segs):
            if not isinstance(s, Segment):
                raise TypeError(f"segments[{i}] must be a Segment, got {type(s).__name__}")
            if not s.section.is_axisymmetric:
                raise ValueError(
                    f"segments[{i}] ({s.label or 'unlabelled'}) has a non-circular section "
                    "(I_y != I_z); periodic analyses need axisymmetric cells"
                )
        object.__setattr__(self, "segments", segs)
        object.__setattr__(self, "tension", self._force("tension", self.tension))
        if self.tension_end is not None:
            object.__setattr__(self, "tension_end", self._force("tension_end", self.tension_end))
        if not isinstance(self.rotary_inertia, bool):
            raise TypeError(
                f"rotary_inertia must be True or False, got {type(self.rotary_inertia).__name__}"
            )
        if not isinstance(self.name, str):
            raise TypeError(f"name must be a string, got {type(self.name).__name__}")
        check_options(self)  # beam and fluid (issue 11)

    @staticmethod
    def _force(name: str, value) -> float:
        value = checks.real(name, value)
        if value < 0.0:
            raise ValueError(
                f"{name} must be >= 0 N (tension positive); got {value:g} N. A compressed free "
                "periodic beam buckles at long wavelengths, so its Bloch waves are unstable."
            )
        return value

    # ------------------------------------------------------------------ constructors
    @classmethod
    def with_insert(
        cls,
        cell_length: float,
        shaft_section: Section,
        insert_length: float,
        insert_section: Section,
        material: Material,
        shaft_elements: int = 50,
        insert_elements: int = 2,
        insert_position: str = "start",
        insert_material: Material | None = None,
        tension: float = 0.0,
        tension_end: float | None = None,
        rotary_inertia: bool = True,
        name: str = "cell",
    ) -> UnitCell:
        """A shaft of ``cell_length - insert_length`` with one insert.

        Parameters
        ----------
        cell_length, insert_length : float
            m; 0 < insert_length < cell_length.
        shaft_section, insert_section : Section
        material : Material
            Of the shaft (and of the insert unless ``insert_material`` is given).
        shaft_elements, insert_elements : int
            Elements in the shaft (all of equal length) and in the insert.
        insert_position : {"start", "middle", "end"}
            Where the cell is cut relative to the insert. ``"middle"`` splits the shaft into
            two pieces of ``shaft_elements // 2`` and the rest, keeping every shaft element
            the same length, so the three cuts describe the same infinite periodic string.
        """
        lc = checks.positive("cell_length", cell_length)
        li = checks.positive("insert_length", insert_length)
        if li >= lc:
            raise ValueError(
                f"insert_length must be shorter than cell_length ({lc:g} m); got {li:g} m"
            )
        n_sh = checks.positive_int("shaft_elements", shaft_elements)
        n_in = checks.positive_int("insert_elements", insert_elements)
        checks.choice("insert_position", insert_position, INSERT_POSITIONS)
        for pname, sec in (("shaft_section", shaft_section), ("insert_section", insert_section)):
            if not isinstance(sec, Section):
                raise TypeError(f"{pname} must be a Section, got {type(sec).__name__}")
        if not isinstance(material, Material):
            raise TypeError(f"material must be a Material, got {type(material).__name__}")
        mat_in = material if insert_material is None else insert_material
        ls = lc - li
        insert = Segment(li, insert_section, mat_in, n_in, "insert")
        if insert_position == "start":
            segs: tuple[Segment, ...] = (
                insert,
                Segment(ls, shaft_section, material, n_sh, "shaft"),
            )
        elif insert_position == "end":
            segs = (Segment(ls, shaft_section, material, n_sh, "shaft"), insert)
        else:
            if n_sh < 2:
                raise ValueError(
                    "shaft_elements must be >= 2 for insert_position='middle' (the shaft is "
                    f"split in two); got {n_sh}"
                )
            n1 = n_sh // 2
            n2 = n_sh - n1
            segs = (
                Segment(ls * n1 / n_sh, shaft_section, material, n1, "shaft"),
                insert,
                Segment(ls * n2 / n_sh, shaft_section, material, n2, "shaft"),
            )
        return cls(segs, tension, tension_end, rotary_inertia, name)

    def with_(self, **changes) -> UnitCell:
        """A copy with some fields replaced."""
        return replace(self, **changes)

    def repeated(self, cells: int, head=(), tail=(), supports=(), **string_kwargs):
        """A finite periodic string: ``head`` segments, ``cells`` copies of this cell, then
        ``tail`` segments, as a :class:`~dsvib.DrillString` (top down).

        The cell's rotary-inertia setting is kept, and a uniform cell tension becomes the
        string's ``uniform_tension`` (a linearly varying one cannot be repeated: ValueError).
        Other keyword arguments (``gravity``, ``dof_set``, ``springs``, ``masses``, ``name``)
        go to :class:`~dsvib.DrillString`.
        """
        from ..assembly import DrillString

        cells = checks.positive_int("cells", cells)
        if not self.is_uniform_force:
            raise ValueError(
                "a cell with a linearly varying tension cannot be repeated into a "
                "string; give the string a gravity or uniform_tension instead"
            )
        string_kwargs.setdefault("uniform_tension", self.tension)
        for key in ("rotary_inertia", "fluid", "beam"):
            string_kwargs.setdefault(key, getattr(self, key))
        string_kwargs.setdefault("name", f"{cells} x {self.name}")
        segs = tuple(head) + self.segments * cells + tuple(tail)
        return DrillString(segs, supports=tuple(supports), **string_kwargs)

    # ------------------------------------------------------------------ geometry
    @cached_property
    def length(self) -> float:
        """Cell length L in m."""
        return float(sum(s.length for s in self.segments))

    @cached_property
    def element_lengths(self) -> np.ndarray:
        segs = self.segments
        return np.repeat([s.element_length for s in segs], [s.elements for s in segs])

    @property
    def n_elements(self) -> int:
        return int(sum(s.elements for s in self.segments))

    @property
    def n_nodes(self) -> int:
        return self.n_elements + 1

    @cached_property
    def nodes(self) -> np.ndarray:
        """Node positions in m from the upper face."""
        return node_positions(self.element_lengths, self.length)

    @property
    def is_uniform_force(self) -> bool:
        return self.tension_end is None or self.tension_end == self.tension

    def axial_force(self) -> tuple[np.ndarray, np.ndarray]:
        """Axial force (N, tension positive) at the start and end of every element."""
        x = self.nodes
        end = self.tension if self.tension_end is None else self.tension_end
        f = self.tension + (end - self.tension) * x / self.length
        return f[:-1], f[1:]

    @property
    def mass(self) -> float:
        """Cell mass in kg."""
        return float(sum(s.weight_per_length * s.length for s in self.segments))

    # ------------------------------------------------------------------ matrices
    def element_matrices(self):
        """The 12 x 12 :class:`~dsvib.elements.ElementMatrices` of every element, with the
        geometric stiffness of the cell's axial force included in ``stiffness``."""
        f1, f2 = self.axial_force()
        out = []
        k = 0
        for seg in self.segments:
            base = element_of(self, seg)
            for _ in range(seg.elements):
                stiff = base.stiffness
                if f1[k] != 0.0 or f2[k] != 0.0:
                    stiff = stiff + geometric_of(self, seg, f1[k], f2[k])
                out.append((base.mass, base.gyroscopic, stiff))
                k += 1
        return out

    def family_runs(self, family: str) -> tuple[ElementRun, ...]:
        """The cell as runs of identical elements, restricted to one family."""
        checks.choice("family", family, FAMILIES)
        idx = FAMILY_DOFS[family]
        f1, f2 = self.axial_force()
        runs: list[ElementRun] = []
        k = 0
        for seg in self.segments:
            e = element_of(self, seg)
            m = e.mass[np.ix_(idx, idx)]
            kk = e.stiffness[np.ix_(idx, idx)]
            if family == "lateral":
                # G_r = G[v-plane, w-plane] in the (w, dw/dx) basis of the w-plane.
                g = e.gyroscopic[np.ix_(V_PLANE, W_PLANE)] * W_SIGNS[None, :]
            else:
                g = np.zeros_like(m)
            n = seg.elements
            if family == "lateral" and (np.any(f1[k : k + n]) or np.any(f2[k : k + n])):
                if self.is_uniform_force:
                    kg = geometric_of(self, seg, self.tension)[np.ix_(idx, idx)]
                    runs.append(ElementRun(n, m, kk + kg, g))
                else:
                    for j in range(k, k + n):
                        kg = geometric_of(self, seg, f1[j], f2[j])[np.ix_(idx, idx)]
                        runs.append(ElementRun(1, m, kk + kg, g))
            else:
                runs.append(ElementRun(n, m, kk, g))
            k += n
        return tuple(runs)

    def family_matrices(self, family: str) -> FamilyMatrices:
        """Assembled M, G_r, K of one family in node order (d DOFs per node)."""
        runs = self.family_runs(family)
        d = DOFS_PER_NODE[family]
        n = self.n_nodes * d
        mats = [np.zeros((n, n)) for _ in range(3)]
        e = 0
        for run in runs:
            for _ in range(run.count):
                sl = slice(e * d, e * d + 2 * d)
                mats[0][sl, sl] += run.mass
                mats[1][sl, sl] += run.gyro
                mats[2][sl, sl] += run.stiffness
                e += 1
        return FamilyMatrices(family, d, mats[0], mats[1], mats[2], runs)

    def full_matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Dense M, G, K of all 6 DOFs per node (u, v, w, theta_x, theta_y, theta_z), node
        order, as the finite string assembles them (G real skew-symmetric)."""
        n = self.n_nodes * 6
        mats = [np.zeros((n, n)) for _ in range(3)]
        for e, (m, g, k) in enumerate(self.element_matrices()):
            sl = slice(6 * e, 6 * e + 12)
            mats[0][sl, sl] += m
            mats[1][sl, sl] += g
            mats[2][sl, sl] += k
        return mats[0], mats[1], mats[2]


def as_cell(cell) -> UnitCell:
    """Accept a UnitCell or a sequence of Segment."""
    if isinstance(cell, UnitCell):
        return cell
    if isinstance(cell, Segment):
        return UnitCell((cell,))
    if isinstance(cell, str | bytes):
        raise TypeError(f"cell must be a UnitCell or a sequence of Segment, got {cell!r}")
    try:
        segs = tuple(cell)
    except TypeError:
        raise TypeError(
            f"cell must be a UnitCell or a sequence of Segment, got {type(cell).__name__}"
        ) from None
    return UnitCell(segs)
