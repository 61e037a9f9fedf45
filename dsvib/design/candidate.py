"""One candidate of the design search: the insert and the cell it sits in."""

from __future__ import annotations

from dataclasses import dataclass

from .. import checks
from .materials import DESIGN_MATERIALS
from .spec import VARIABLES, DesignSpec


@dataclass(frozen=True)
class Design:
    """One candidate: the insert's section and length, the cell length (m), the material.

    The cell is pipe, then insert: 0 <= ``insert_inner_diameter`` < ``insert_outer_diameter``,
    0 < ``insert_length`` < ``cell_length`` (all finite, metres), and ``insert_material`` one
    of :data:`~dsvib.design.materials.DESIGN_MATERIALS`. Anything else raises at
    construction, naming the field and its allowed range.
    """

    insert_outer_diameter: float
    insert_inner_diameter: float
    insert_length: float
    cell_length: float
    insert_material: str = "steel"

    def __post_init__(self):
        od = checks.positive("insert_outer_diameter", self.insert_outer_diameter)
        di = checks.non_negative("insert_inner_diameter", self.insert_inner_diameter)
        if di >= od:
            raise ValueError(
                f"insert_inner_diameter must be smaller than insert_outer_diameter ({od!r} m), "
                f"in [0, {od!r}) m; got {di!r} m"
            )
        length = checks.positive("insert_length", self.insert_length)
        cell = checks.positive("cell_length", self.cell_length)
        if length >= cell:
            raise ValueError(
                f"insert_length must be shorter than cell_length ({cell!r} m), in (0, {cell!r}) "
                f"m: the cell is pipe, then insert; got {length!r} m"
            )
        checks.choice("insert_material", self.insert_material, DESIGN_MATERIALS)

    def to_dict(self) -> dict:
        """The design's fields (metres as floats, the material's name)."""
        d: dict[str, object] = {v: float(getattr(self, v)) for v in VARIABLES}
        d["insert_material"] = self.insert_material
        return d

    @classmethod
    def from_vector(cls, spec: DesignSpec, x, material: str) -> Design:
        """From the optimiser's vector of the free variables (the fixed ones from spec)."""
        values = {v: spec.bounds[v][0] for v in VARIABLES}
        for v, xi in zip(spec.free, x, strict=True):
            values[v] = float(xi)
        return cls(**values, insert_material=material)
