"""The explorer's figure: dispersion, attenuation per cell and the finite string's FRF.

Three panels side by side share the frequency axis; the stop bands of the explored family are
shaded (at rest in the book's stop-band colour, forward and backward whirl in their own
tints). Every function takes an :class:`~dsvib.explore.compute.Exploration` and returns plain
plotly objects; nothing here computes.
"""

from __future__ import annotations

import base64

import numpy as np
import plotly.graph_objects as go

from .. import checks as _checks
from ..plotting import STOP_BAND_FILL, stop_band_shapes, whirl_line

__all__ = [
    "BAND_FILLS",
    "FRF_UNIT",
    "band_shapes",
    "exploration_figure",
    "figure_dict",
    "title",
    "trace_dicts",
    "traces",
]

FRF_UNIT = {"lateral": "m/N", "axial": "m/N", "torsional": "rad/(N·m)"}

BAND_FILLS = {
    None: STOP_BAND_FILL,
    "forward": "rgba(31, 78, 153, 0.16)",
    "backward": "rgba(192, 57, 43, 0.16)",
}
"""Shading of stop bands: at rest (or axial/torsional), forward and backward whirl."""

WHIRL_NAMES = {None: "", "forward": "FW", "backward": "BW"}


def band_shapes(result) -> list[dict]:
    """Shaded stop bands of the explored family (frequency on y)."""
    out = []
    fmax = result.design.fmax_hz
    for whirl in (None, "forward", "backward"):
        edges = [
            (b.lower_hz, min(b.upper_hz, 10 * fmax))
            for b in result.family_bands()
            if b.whirl == whirl
        ]
        out += stop_band_shapes(edges, fill=BAND_FILLS[whirl])
    return out


def _float32(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float32)


def _typed_json(values) -> dict:
    """A float32 array in plotly's typed-array JSON form (what plotly.io writes for numpy)."""
    data = np.ascontiguousarray(values, dtype="<f4")
    return {"dtype": "f4", "bdata": base64.b64encode(data.tobytes()).decode("ascii")}


def traces(result, visible: bool = True) -> list:
    """Plotly traces: dispersion on x/y, attenuation on x2/y2, FRF on x3/y3."""
    return [go.Scatter(t) for t in trace_dicts(result, visible, typed=False)]


def trace_dicts(result, visible: bool = True, typed: bool = True) -> list[dict]:
    """The traces of :func:`traces` as plain dicts (no plotly validation: the live explorer
    sends them as they are), arrays as float32 numpy arrays or, with ``typed``, in plotly's
    typed-array JSON form."""
    out = []
    _typed = _typed_json if typed else _float32
    for c in result.dispersion:
        tag = WHIRL_NAMES[c.whirl] or c.family
        for s in range(c.n_branches):
            out.append(
                dict(
                    type="scatter",
                    x=_typed(c.kl),
                    y=_typed(c.frequencies_hz[:, s]),
                    mode="lines",
                    line=whirl_line(c.whirl),
                    name=_legend(c.family, c.whirl),
                    legendgroup=tag,
                    showlegend=(s == 0),
                    visible=visible,
                    hovertemplate=(
                        f"kL %{{x:.3f}} rad<br>%{{y:.2f}} Hz<extra>{tag} branch {s + 1}</extra>"
                    ),
                    xaxis="x",
                    yaxis="y",
                )
            )
    for w in result.attenuation:
        tag = WHIRL_NAMES[w.whirl] or w.family
        out.append(
            dict(
                type="scatter",
                x=_typed(w.attenuation_db),
                y=_typed(w.hz),
                mode="lines",
                line=whirl_line(w.whirl),
                name=_legend(w.family, w.whirl),
                legendgroup=tag,
                showlegend=False,
                visible=visible,
                hovertemplate=(
                    f"%{{y:.2f}} Hz<br>%{{x:.2f}} dB per cell<extra>{tag} attenuation</extra>"
                ),
                xaxis="x2",
                yaxis="y2",
            )
        )
    out.append(
        dict(
            type="scatter",
            x=_typed(result.frf_db),
            y=_typed(result.hz),
            mode="lines",
            line={"color": "#333333", "width": 1.2},
            name=f"FRF, {result.design.cells} cells",
            visible=visible,
            hovertemplate=(
                f"%{{y:.2f}} Hz<br>%{{x:.1f}} dB re 1 {FRF_UNIT[result.family]}"
                "<extra>finite string</extra>"
            ),
            xaxis="x3",
            yaxis="y3",
        )
    )
    return out


def title(result) -> str:
    """One line naming the design: insert OD/ID x length, cell length x cells, speed."""
    d = result.design
    return (
        f"{d.name}: insert {1e3 * d.insert_outer_diameter:.4g}/"
        f"{1e3 * d.insert_inner_diameter:.4g} mm × {1e3 * d.insert_length:.4g} mm, "
        f"cell {1e3 * d.cell_length:.5g} mm × {d.cells}, {d.rpm:.0f} rpm"
    )


def exploration_figure(result, height: int = 480, frf_span_db: float = 160.0) -> go.Figure:
    """Dispersion curves, attenuation per cell and the finite string's FRF side by side,
    frequency on a shared vertical axis, stop bands of the family shaded."""
    return go.Figure(figure_dict(result, height, frf_span_db, typed=False))


def figure_dict(result, height: int = 480, frf_span_db: float = 160.0, typed: bool = True) -> dict:
    """The figure of :func:`exploration_figure` as a plain ``{"data", "layout"}`` dict (JSON
    ready with ``typed``; see :func:`trace_dicts`)."""
    height = _checks.positive_int("height", height)
    frf_span_db = _checks.positive("frf_span_db", frf_span_db)
    layout = figure_layout(result.design.fmax_hz, result.family, height)
    top = float(np.nanmax(result.frf_db))
    att = float(np.nanmax(np.concatenate([w.attenuation_db for w in result.attenuation])))
    layout["shapes"] = band_shapes(result)
    layout["title"] = {"text": title(result), "font": {"size": 14}}
    layout["xaxis2"]["range"] = [0.0, 1.05 * max(att, 1.0)]
    layout["xaxis3"]["range"] = [top - frf_span_db, top + 10.0]
    return {"data": trace_dicts(result, typed=typed), "layout": layout}


def _legend(family: str, whirl: str | None) -> str:
    if whirl is None:
        return family
    return f"{WHIRL_NAMES[whirl]} ({whirl} whirl)"


def figure_layout(fmax_hz: float, family: str, height: int) -> dict:
    """Three panels side by side sharing the frequency axis."""
    axis_y = {"range": [0.0, fmax_hz], "showgrid": True}
    return {
        "height": height,
        "template": "plotly_white",
        "margin": {"l": 60, "r": 20, "t": 60, "b": 50},
        "legend": {"orientation": "h", "y": -0.16},
        "xaxis": {"domain": [0.0, 0.36], "range": [0.0, np.pi], "title": {"text": "kL (rad)"}},
        "xaxis2": {"domain": [0.40, 0.62], "title": {"text": "attenuation (dB per cell)"}},
        "xaxis3": {
            "domain": [0.66, 1.0],
            "title": {"text": f"receptance (dB re 1 {FRF_UNIT[family]})"},
        },
        "yaxis": {**axis_y, "title": {"text": "frequency (Hz)"}},
        "yaxis2": {**axis_y, "anchor": "x2", "matches": "y", "showticklabels": False},
        "yaxis3": {**axis_y, "anchor": "x3", "matches": "y", "showticklabels": False},
    }
