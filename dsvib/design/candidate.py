"""One candidate of the design search: the insert and the cell it sits in."""

from __future__ import annotations

from dataclasses import dataclass

from .spec import VARIABLES, DesignSpec


@dataclass(frozen=True)
class Design:
    """One candidate: the insert's section and length, the cell length (m), the material."""

    insert_outer_diameter: float
    insert_inner_diameter: float
    insert_length: float
    cell_length: float
    insert_material: str = "steel"

    def to_dict(self) -> dict:
        """The design's fields (metres as floats, the material's name)."""
        d = {v: float(getattr(self, v)) for v in VARIABLES}
        d["insert_material"] = self.insert_material
        return d

    @classmethod
    def from_vector(cls, spec: DesignSpec, x, material: str) -> Design:
        """From the optimiser's vector of the free variables (the fixed ones from spec)."""
        values = {v: spec.bounds[v][0] for v in VARIABLES}
        for v, xi in zip(spec.free, x, strict=True):
            values[v] = float(xi)
        return cls(**values, insert_material=material)
