"""Stop bands of a periodic cell against mud weight (issue 11, the book's *In the well*).

The cell is given dry; for each specific gravity the mud's lateral added mass is put on it
(:class:`dsvib.fluid.Fluid`, inside and outside, optionally confined by a hole) and, with
``buoyant_tension=True``, its axial force is scaled by the buoyancy factor 1 - rho_f / rho_s.
That scaling is exact when the cell's tension is the self-weight of open-ended steel pipe
hanging below it (all of one steel), which is how the Table 3.3 cell's tensions are defined.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import checks as _checks
from .fluid import WATER_DENSITY, Fluid, buoyancy_factor
from .periodic import UnitCell, stop_bands


@dataclass(frozen=True)
class MudBandRow:
    """The lateral stop bands at one mud weight (``specific_gravity`` None: dry)."""

    specific_gravity: float | None
    bands: tuple[tuple[float, float], ...]

    @property
    def label(self) -> str:
        return "dry" if self.specific_gravity is None else f"{self.specific_gravity:.2g} SG"


@dataclass(frozen=True)
class MudBands:
    """Lateral stop bands of one cell, dry and at several mud weights.

    Attributes
    ----------
    rows : tuple of MudBandRow
        Dry first, then the mud weights in the order given.
    hole_diameter : float or None
        m; None for unconfined mud.
    rpm, fmax_hz : float
    """

    rows: tuple[MudBandRow, ...]
    hole_diameter: float | None
    rpm: float
    fmax_hz: float

    def first_band(self) -> np.ndarray:
        """(n_rows, 2) edges in Hz of the lowest band of every row (NaN where there is none)."""
        return np.array([r.bands[0] if r.bands else (np.nan, np.nan) for r in self.rows])

    def shift_percent(self) -> np.ndarray:
        """(n_rows, 2): the lowest band's edges relative to dry, in %."""
        edges = self.first_band()
        return 100.0 * (edges / edges[0] - 1.0)

    def to_records(self) -> list[dict]:
        shift = self.shift_percent()
        return [
            {
                "mud": r.label,
                "specific_gravity": r.specific_gravity,
                "bands_hz": [list(b) for b in r.bands],
                "lower_shift_percent": float(shift[i, 0]) if r.bands else None,
                "upper_shift_percent": float(shift[i, 1]) if r.bands else None,
            }
            for i, r in enumerate(self.rows)
        ]

    def table(self) -> str:
        hole = "unconfined" if self.hole_diameter is None else f"hole {self.hole_diameter:g} m"
        lines = [
            f"lateral stop bands at {self.rpm:g} rpm below {self.fmax_hz:g} Hz ({hole})",
            f"{'mud':<8} {'lower (Hz)':>11} {'upper (Hz)':>11} {'width':>8} "
            f"{'lower %':>8} {'upper %':>8}",
        ]
        shift = self.shift_percent()
        for i, r in enumerate(self.rows):
            if not r.bands:
                lines.append(f"{r.label:<8} {'(no band)':>11}")
                continue
            lo, hi = r.bands[0]
            lines.append(
                f"{r.label:<8} {lo:11.3f} {hi:11.3f} {hi - lo:8.3f} "
                f"{shift[i, 0]:+8.1f} {shift[i, 1]:+8.1f}"
            )
        return "\n".join(lines)

    def plot(self):
        """Edges of the lowest band against mud weight (plotly figure; dry at SG 0)."""
        import plotly.graph_objects as go

        sg = [0.0 if r.specific_gravity is None else r.specific_gravity for r in self.rows]
        edges = self.first_band()
        fig = go.Figure()
        fig.add_trace(go.Scatter(x=sg, y=edges[:, 1], name="upper edge", mode="lines+markers"))
        fig.add_trace(
            go.Scatter(x=sg, y=edges[:, 0], name="lower edge", mode="lines+markers", fill="tonexty")
        )
        fig.update_layout(
            xaxis_title="mud specific gravity (0 = dry)",
            yaxis_title="frequency (Hz)",
            height=380,
        )
        return fig

    def slider(self):
        """A precomputed plotly slider over the rows: the stop bands shaded on a frequency
        axis, with the dry bands outlined for comparison."""
        import plotly.graph_objects as go

        from .plotting import SliderStep, slider_figure, stop_band_shapes

        dry = self.rows[0].bands
        steps = []
        for r in self.rows:
            outline = go.Scatter(
                x=[v for lo, hi in dry for v in (lo, lo, None, hi, hi, None)],
                y=[v for _ in dry for v in (0, 1, None, 0, 1, None)],
                mode="lines",
                line={"dash": "dot", "color": "black"},
                name="dry band edges",
            )
            shapes = stop_band_shapes(r.bands, axis="x") if r.bands else []
            steps.append(SliderStep(r.label, [outline], {"shapes": shapes}))
        layout = {
            "xaxis": {"title": "frequency (Hz)", "range": [0, self.fmax_hz]},
            "yaxis": {"visible": False, "range": [0, 1]},
            "height": 300,
        }
        return slider_figure(steps, prefix="mud: ", layout=layout)


def bands_against_mud(
    cell,
    specific_gravities,
    hole_diameter: float | None = None,
    rpm: float = 0.0,
    fmax_hz: float = 60.0,
    buoyant_tension: bool = True,
) -> MudBands:
    """Lateral stop bands of a dry ``cell`` (a :class:`~dsvib.periodic.UnitCell` without a fluid)
    and of the same cell in mud of each specific gravity (see the module notes)."""
    if not isinstance(cell, UnitCell):
        raise TypeError(f"cell must be a UnitCell, got {type(cell).__name__}")
    if cell.fluid is not None:
        raise ValueError("cell must be dry (fluid=None); the mud is put on by this function")
    if isinstance(specific_gravities, str) or not hasattr(specific_gravities, "__iter__"):
        raise TypeError(
            "specific_gravities must be a sequence of numbers (> 0), got "
            f"{type(specific_gravities).__name__}"
        )
    sgs = [_checks.positive("specific_gravities", s) for s in specific_gravities]
    if not isinstance(buoyant_tension, bool):
        raise TypeError(f"buoyant_tension must be True or False, got {buoyant_tension!r}")
    rpm = _checks.real("rpm", rpm)
    fmax_hz = _checks.positive("fmax_hz", fmax_hz)
    densities = {s.material.density for s in cell.segments}
    if buoyant_tension and len(densities) > 1 and (cell.tension or cell.tension_end):
        raise ValueError(
            "buoyant_tension needs a cell of one material (the tension is scaled by one "
            "buoyancy factor); give the wet tension yourself and buoyant_tension=False"
        )

    def lateral(c) -> tuple[tuple[float, float], ...]:
        sb = stop_bands(c, rpm, fmax_hz, families="lateral")
        return tuple((b.lower_hz, b.upper_hz) for b in sb)

    if buoyant_tension and (cell.tension or cell.tension_end):
        rho_s = cell.segments[0].material.density
        heavy = [s for s in sgs if s * WATER_DENSITY > rho_s]
        if heavy:
            raise ValueError(
                f"specific_gravities must be below the cell's material ({rho_s / WATER_DENSITY:g} "
                f"SG) with buoyant_tension: in {heavy[0]:g} SG mud the pipe floats and its "
                "scaled tension turns into compression; got "
                f"{', '.join(f'{s:g}' for s in heavy)}"
            )
    rows = [MudBandRow(None, lateral(cell))]
    for sg in sgs:
        fluid = Fluid.mud(sg, hole_diameter=hole_diameter)
        wet = cell.with_(fluid=fluid)
        if buoyant_tension:
            bf = buoyancy_factor(cell.segments[0].material, fluid)
            end = None if cell.tension_end is None else cell.tension_end * bf
            wet = wet.with_(tension=cell.tension * bf, tension_end=end)
        rows.append(MudBandRow(sg, lateral(wet)))
    return MudBands(tuple(rows), hole_diameter, rpm, fmax_hz)


__all__ = ["MudBandRow", "MudBands", "bands_against_mud"]
