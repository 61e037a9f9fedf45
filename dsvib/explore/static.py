"""Precomputed explorations for the static book: one plotly slider step per design.

:func:`sweep_figure` runs :func:`~dsvib.explore.compute.explore` for each design when the
book is built and puts the results on a plotly slider, so a reader without a kernel can still
move through the designs.
"""

from __future__ import annotations

import numpy as np
import plotly.graph_objects as go

from .. import checks as _checks
from ..plotting import SliderStep, slider_figure
from .compute import explore
from .figures import figure_layout
from .model import Design

__all__ = ["sweep_figure"]


def sweep_figure(
    designs,
    labels=None,
    prefix: str = "",
    family: str = "lateral",
    kl_points: int = 31,
    hz_points: int | None = 240,
    active: int = 0,
    height: int = 500,
    frf_span_db: float = 160.0,
    title: str | None = None,
) -> go.Figure:
    """A plotly figure with one precomputed slider step per design (for the static book).

    Parameters
    ----------
    designs : sequence of Design
        Every design must share ``fmax_hz`` (the frequency axis is fixed).
    labels : sequence of str, optional
        Slider tick labels (default: the design titles).
    prefix : str
        Caption before the current label, e.g. ``"insert OD: "``.
    family, kl_points, hz_points
        As :func:`explore` (coarser defaults keep the figure small).
    active : int
        Step shown first.
    title : str, optional
        Figure title; each step appends its label.

    Returns
    -------
    plotly.graph_objects.Figure
    """
    designs = list(designs)
    if not designs:
        raise ValueError("designs must contain at least one Design")
    for i, d in enumerate(designs):
        if not isinstance(d, Design):
            raise TypeError(f"designs[{i}] must be a Design, got {type(d).__name__}")
    frf_span_db = _checks.positive("frf_span_db", frf_span_db)
    height = _checks.positive_int("height", height)
    fmax = {d.fmax_hz for d in designs}
    if len(fmax) != 1:
        raise ValueError(f"all designs must share fmax_hz; got {sorted(fmax)}")
    labels = [str(x) for x in labels] if labels is not None else None
    if labels is not None and len(labels) != len(designs):
        raise ValueError(
            f"labels must have one entry per design ({len(designs)}), got {len(labels)}"
        )
    results = [explore(d, family, kl_points, hz_points) for d in designs]
    labels = labels or [r.title() for r in results]
    top = max(float(np.nanmax(r.frf_db)) for r in results)
    att = max(
        float(np.nanmax(np.concatenate([w.attenuation_db for w in r.attenuation]))) for r in results
    )
    steps = []
    for r, label in zip(results, labels, strict=True):
        text = f"{title}: {label}" if title else r.title()
        steps.append(SliderStep(label, r.traces(), {"shapes": r.shapes(), "title.text": text}))
    layout = figure_layout(fmax.pop(), family, height)
    layout["xaxis2"]["range"] = [0.0, 1.05 * max(att, 1.0)]
    layout["xaxis3"]["range"] = [top - frf_span_db, top + 10.0]
    layout["margin"]["t"] = 90
    layout["legend"] = {
        "orientation": "h",
        "x": 1.0,
        "xanchor": "right",
        "y": 1.0,
        "yanchor": "bottom",
    }
    return slider_figure(steps, prefix=prefix, active=active, layout=layout)
