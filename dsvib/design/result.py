"""The result of a design optimisation: the design, why (or why not), and its stop bands."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..io import loads as load_model_text
from ..io import toml_dumps
from .candidate import Design
from .evaluate import build_cell, insert_section, pipe_section
from .kernel import mesh_elements
from .materials import design_material
from .scores import Evaluation
from .spec import DesignSpec


def _design_text(d: Design) -> str:
    return (
        f"insert {1e3 * d.insert_outer_diameter:.2f} / {1e3 * d.insert_inner_diameter:.2f} "
        f"mm x {1e3 * d.insert_length:.2f} mm, {d.insert_material}; cell "
        f"{d.cell_length:.4g} m"
    )


def _material_table(m) -> dict:
    return {
        "name": m.name,
        "youngs_modulus": float(m.youngs_modulus),
        "density": float(m.density),
        "shear_modulus": float(m.shear_modulus),
    }


@dataclass(frozen=True)
class DesignResult:
    """What :func:`dsvib.design.optimise` found.

    Attributes
    ----------
    spec : DesignSpec
    feasible : bool
        Every target inside a stop band of every family and whirl at every speed of the
        grid, with at least the minimum attenuation.
    reason : str or None
        When infeasible: which target cannot be covered, the best attenuation reached and
        what limits the closest design.
    evaluation : Evaluation
        Of the returned design (the lightest feasible one, or the closest infeasible one).
    pareto : tuple of Evaluation
        The front of added mass against worst-case attenuation over everything evaluated.
    evaluations : int
        How many designs were evaluated.
    seed : int
    """

    spec: DesignSpec = field(repr=False)
    feasible: bool
    reason: str | None
    evaluation: Evaluation = field(repr=False)
    pareto: tuple[Evaluation, ...] = field(repr=False)
    evaluations: int
    seed: int

    @property
    def design(self) -> Design:
        return self.evaluation.design

    @property
    def added_mass_kg_per_m(self) -> float:
        return self.evaluation.added_mass_kg_per_m

    @property
    def worst_attenuation_db_per_cell(self) -> float:
        return self.evaluation.worst_attenuation_db_per_cell

    def to_dict(self) -> dict:
        """The ``dsvib design --json`` document (issue 10, item 7)."""
        return {
            "feasible": bool(self.feasible),
            "reason": self.reason,
            "design": self.design.to_dict(),
            "added_mass_kg_per_m": float(self.added_mass_kg_per_m),
            "worst_attenuation_db_per_cell": float(self.worst_attenuation_db_per_cell),
            "stop_bands": [dict(b) for b in self.evaluation.stop_bands],
            "pareto": [
                {
                    "added_mass_kg_per_m": float(e.added_mass_kg_per_m),
                    "worst_attenuation_db_per_cell": float(e.worst_attenuation_db_per_cell),
                    "design": e.design.to_dict(),
                }
                for e in self.pareto
            ],
        }

    def table(self) -> str:
        """A plain-text summary."""
        s = self.spec
        lines = [
            f"design {s.name}: {'FEASIBLE' if self.feasible else 'INFEASIBLE'} "
            f"({self.evaluations} evaluations, seed {self.seed})",
            f"  targets: {'; '.join(t.label for t in s.targets)} over "
            f"{s.rpm[0]:g}-{s.rpm[1]:g} rpm, {', '.join(s.families)}, >= "
            f"{s.min_attenuation_db_per_cell:g} dB/cell",
            f"  {'closest ' if not self.feasible else ''}design: {_design_text(self.design)}",
            f"  added mass {self.added_mass_kg_per_m:.4g} kg/m, worst-case attenuation "
            f"{self.worst_attenuation_db_per_cell:.3f} dB/cell",
        ]
        if self.reason:
            lines.append(f"  why: {self.reason}")
        lines.append(f"  Pareto front ({len(self.pareto)} points):")
        lines.append(f"    {'kg/m':>10} {'dB/cell':>9}  design")
        for e in self.pareto:
            lines.append(
                f"    {e.added_mass_kg_per_m:10.4g} {e.worst_attenuation_db_per_cell:9.3f}"
                f"  {_design_text(e.design)}"
            )
        return "\n".join(lines)

    def plot(self, fig=None):
        """The Pareto front (plotly); hovering a point shows its design."""
        import plotly.graph_objects as go

        from ..figures import TEMPLATE

        fig = go.Figure() if fig is None else fig
        pts = self.pareto
        fig.add_trace(
            go.Scatter(
                x=[e.added_mass_kg_per_m for e in pts],
                y=[e.worst_attenuation_db_per_cell for e in pts],
                mode="lines+markers",
                name="Pareto front",
                text=[_design_text(e.design) for e in pts],
                hovertemplate="%{x:.4g} kg/m, %{y:.3f} dB/cell<br>%{text}<extra></extra>",
            )
        )
        fig.add_trace(
            go.Scatter(
                x=[self.added_mass_kg_per_m],
                y=[self.worst_attenuation_db_per_cell],
                mode="markers",
                marker={"size": 12, "symbol": "star"},
                name="feasible optimum" if self.feasible else "closest design",
                text=[_design_text(self.design)],
                hovertemplate="%{x:.4g} kg/m, %{y:.3f} dB/cell<br>%{text}<extra></extra>",
            )
        )
        fig.add_hline(
            y=self.spec.min_attenuation_db_per_cell, line_dash="dot", annotation_text="required"
        )
        fig.update_layout(
            xaxis_title="added mass (kg per m of string)",
            yaxis_title="worst-case attenuation (dB per cell)",
            title=f"{self.spec.name}: lightest inserts against attenuation",
            template=TEMPLATE,
        )
        return fig

    def cell(self, fmax_hz: float | None = None):
        """The designed unit cell (FE mesh for ``fmax_hz``, default twice the targets')."""
        fmax = 2.0 * self.spec.fmax_hz() if fmax_hz is None else fmax_hz
        return build_cell(self.spec, self.design, fmax)

    def to_toml(self, cells: int = 10, fmax_hz: float | None = None) -> str:
        """A model file of the designed string: ``cells`` cells (pipe, then insert) clamped
        at the top, spinning at the window's top speed; ``dsvib bands/modes/frf`` read it.

        The mesh resolves twice the highest target frequency (or ``fmax_hz``) with at least
        10 elements per flexural wavelength.
        """
        s, d = self.spec, self.design
        fmax = 2.0 * s.fmax_hz() if fmax_hz is None else fmax_hz
        pmat, imat = design_material(s.pipe.material), design_material(d.insert_material)
        ps = pipe_section(s)
        pipe_len = d.cell_length - d.insert_length
        status = "feasible" if self.feasible else "INFEASIBLE, closest"
        doc = {
            "name": f"{s.name}-designed",
            "description": f"designed by dsvib design ({status}): {_design_text(d)}; {cells} cells",
            "dofs": "all",
            "rpm": float(s.rpm[1]),
        }
        if s.tension:
            doc["uniform_tension"] = float(s.tension)
        doc["material"] = _material_table(pmat)
        if imat != pmat:
            doc["materials"] = {"insert": _material_table(imat)}
        insert = {
            "label": "insert",
            "length": float(d.insert_length),
            "outer_diameter": float(d.insert_outer_diameter),
            "inner_diameter": float(d.insert_inner_diameter),
            "elements": max(2, mesh_elements(d.insert_length, insert_section(d), imat, fmax)),
        }
        if imat != pmat:
            insert["material"] = "insert"
        doc["cell"] = [
            {
                "label": "designed cell",
                "repeat": int(cells),
                "segment": [
                    {
                        "label": "pipe",
                        "length": float(pipe_len),
                        "outer_diameter": float(s.pipe.outer_diameter),
                        "inner_diameter": float(s.pipe.inner_diameter),
                        "elements": mesh_elements(pipe_len, ps, pmat, fmax),
                    },
                    insert,
                ],
            }
        ]
        doc["support"] = [{"at": "top", "fix": "clamped"}]
        text = toml_dumps(doc)
        load_model_text(text, source="<designed string>")  # it must read back
        return text
