"""The live explorer: ipywidgets sliders for a design, its figure, band table and messages.

This is the only module of :mod:`dsvib.explore` that imports ipywidgets (on first use of
:class:`ExplorerUI`). Every slider's grid passes exactly through the base design's value (the
lab string's 50.8 mm, 6.35 mm and 354.33 mm are slider positions, and the first arrow press
moves one step from them); the insert-OD slider starts above the shaft diameter; an invalid
combination is reported in the widget, naming the sliders to move.
"""

from __future__ import annotations

import html
import os
import re
import time

import numpy as np

from .. import checks as _checks
from ..drawing import draw_cell
from ..periodic import FAMILIES
from .compute import Exploration, explore, live_mesh
from .figures import figure_dict
from .model import FIELD_LABELS, Design
from .plotview import plot_view

__all__ = ["CONTROL_LABELS", "MM_FIELDS", "ExplorerUI", "slider_grid"]

CONTROL_LABELS = {
    "insert_outer_diameter": "insert OD (mm)",
    "insert_inner_diameter": "insert ID (mm)",
    "insert_length": "insert length (mm)",
    "cell_length": "cell length (mm)",
    "cells": "cells",
    "rpm": "speed (rpm)",
}
"""The design fields the explorer's sliders set (lengths in mm on the sliders)."""

MM_FIELDS = ("insert_outer_diameter", "insert_inner_diameter", "insert_length", "cell_length")

DESCRIPTION_WIDTH = "130px"
"""Room for the longest slider label ("insert length (mm)") at the widget font size."""


def slider_grid(
    value: float, low: float, high: float, step: float, above: float | None = None
) -> tuple[float, float, float]:
    """(min, max, step) of a slider whose grid ``min + k * step`` passes through ``value``.

    ``min`` is the lowest grid point >= ``low`` (and > ``above`` when given), ``max`` the
    lowest grid point >= ``high``; both are rounded to 1e-9 of a slider unit.
    """
    k_low = np.floor((value - low) / step + 1e-9)
    lo = value - k_low * step
    if above is not None and lo <= above + 1e-9:
        lo = value - (np.ceil((value - above) / step - 1e-9) - 1) * step
    hi = value + np.ceil((high - value) / step - 1e-9) * step
    return round(float(lo), 9), round(float(hi), 9), step


def _ranges(base: Design) -> dict:
    """Slider (min, max, step) around a base design, in slider units (mm, rpm), wide enough
    to reach invalid combinations (a bore wider than the insert, an insert longer than its
    cell) and on grids through the base values."""
    od, di, li, lc = (
        1e3 * base.insert_outer_diameter,
        1e3 * base.insert_inner_diameter,
        1e3 * base.insert_length,
        1e3 * base.cell_length,
    )
    small = base.cells <= 20
    shaft = 1e3 * base.shaft_outer_diameter
    step_od = _nice(od / 100)
    return {
        "insert_outer_diameter": slider_grid(od, shaft, 1.6 * od, step_od, above=shaft),
        "insert_inner_diameter": slider_grid(di, 0.0, 1.2 * od, step_od),
        "insert_length": slider_grid(li, 0.1 * li, 0.6 * lc, _nice(li / 20)),
        "cell_length": slider_grid(lc, 0.25 * lc, 2.0 * lc, _nice(lc / 100)),
        "cells": (2, max(12, 2 * base.cells), 1) if small else (10, 2 * base.cells, 10),
        "rpm": (0.0, 4000.0 if small else 2400.0, 60.0),
    }


LIVE_ENVIRONMENT = ("VOILA_SERVER_URL", "DSVIB_PLOT_VIEW")
"""Variables that say the figure is drawn by a live front end that loads anywidget: Voila puts
``VOILA_SERVER_URL`` into the environment of its kernels; ``DSVIB_PLOT_VIEW=1`` asks for the
plot view elsewhere (JupyterLab). A notebook executor (nbclient: the book build, nbval) sets
neither. (``JPY_SESSION_NAME`` cannot tell them apart: jupyter_client sets it for every kernel
it starts, nbclient's included.)"""


def live_front_end() -> bool:
    """Whether the kernel serves a front end that draws the plot view (Voila, or asked for)."""
    return any(os.environ.get(name) for name in LIVE_ENVIRONMENT)


def _decimals(value: float, most: int = 4) -> int:
    """The fewest decimals (up to ``most``) that write ``value`` exactly (to 1e-9)."""
    for d in range(most + 1):
        if abs(round(value, d) - value) < 1e-9:
            return d
    return most


def _nice(step: float) -> float:
    """A round slider step no larger than ``step``."""
    exp = np.floor(np.log10(step))
    for m in (5.0, 2.0, 1.0):
        if m * 10**exp <= step:
            return float(m * 10**exp)
    return float(10**exp)


_FIELD_NAMES = re.compile("|".join(sorted(FIELD_LABELS, key=len, reverse=True)))


def reader_message(exc: Exception) -> str:
    """The error in the words of the sliders: ``insert ID (insert_inner_diameter)`` becomes
    ``insert ID``, a bare field name becomes its label."""
    text = str(exc)
    for name in FIELD_LABELS:
        text = text.replace(f" ({name})", "").replace(f"({name} = ", "(")
    return _FIELD_NAMES.sub(lambda m: FIELD_LABELS[m.group(0)], text)


class ExplorerUI:
    """Live explorer: ipywidgets sliders for a :class:`Design`, the figure of
    :meth:`Exploration.figure`, the stop-band table and a message line.

    Parameters
    ----------
    base : Design, optional
        The starting design (default :meth:`Design.lab`); slider ranges are set around it.
    family : {"lateral", "axial", "torsional"}
        Initial wave family (a dropdown changes it).
    kl_points, hz_points : int
        Resolution of each update (see :func:`explore`; ``hz_points=None`` lets it choose).
    coarse : bool
        Compute on :func:`dsvib.explore.compute.live_mesh` of the design (default True): no
        more shaft elements than 10 per bending wavelength at ``fmax_hz`` (19 instead of 50 on
        the lab string; band edges within 0.1 %), for a faster update.
    drawing : bool
        Also show the unit cell drawn to scale (:func:`dsvib.drawing.draw_cell`), redrawn
        with every valid design (plot-view renderer only).
    renderer : {"auto", "plotview", "output"}
        ``"plotview"`` redraws one plot in place (:func:`dsvib.explore.plotview.plot_view`,
        an anywidget); ``"output"`` puts each new figure's MIME bundle into an
        ``ipywidgets.Output`` (slower, and blank-prone in Voila; the baseline of
        ``bench/bench_voila.py``). ``"auto"`` (default) takes ``"plotview"`` in a Voila kernel
        (:func:`live_front_end`) and ``"output"`` elsewhere: a notebook executed for the
        static book embeds its widgets in the page, where the anywidget front end is not
        available but the Output widget's figure is.

    Attributes
    ----------
    controls : dict
        Design field -> slider (lengths in mm, speed in rpm); plus ``"family"``.
    message : ipywidgets.HTML
        Empty after a good update; the error (naming the parameter) after a bad one.
    table : ipywidgets.HTML
        The stop-band table.
    view : PlotView
        The figure (:func:`dsvib.explore.plotview.plot_view`), redrawn in place.
    widget : ipywidgets.VBox
        Everything, ready to ``display``.
    result : Exploration or None
        The last successful exploration (None after an invalid design).
    error : Exception or None
        The last error, None after a good update.
    seconds : float
        Wall time of the last update (shown in the status line).

    Notes
    -----
    Every update is :meth:`update`; it never raises for a bad design or a failed
    analysis, it reports the problem in :attr:`message` instead.
    """

    def __init__(
        self,
        base: Design | None = None,
        family: str = "lateral",
        kl_points: int = 41,
        hz_points: int | None = None,
        coarse: bool = True,
        renderer: str = "auto",
        drawing: bool = False,
    ):
        import ipywidgets as w

        self.base = Design.lab() if base is None else base
        if not isinstance(self.base, Design):
            raise TypeError(f"base must be a Design, got {type(self.base).__name__}")
        _checks.choice("family", family, FAMILIES)
        self.kl_points = _checks.positive_int("kl_points", kl_points)
        self.hz_points = None if hz_points is None else _checks.positive_int("hz_points", hz_points)
        self.result: Exploration | None = None
        self.error: Exception | None = None
        self.figure: dict | None = None  # the last figure, as a plotly figure dict
        self.seconds = 0.0
        ranges = _ranges(self.base)
        style = {"description_width": DESCRIPTION_WIDTH}
        layout = w.Layout(width="340px")
        self.controls = {}
        for name, label in CONTROL_LABELS.items():
            lo, hi, step = ranges[name]
            value = getattr(self.base, name)
            if name == "cells":
                ctrl = w.IntSlider(
                    value=int(value),
                    min=int(lo),
                    max=int(hi),
                    step=int(step),
                    description=label,
                    continuous_update=False,
                    style=style,
                    layout=layout,
                )
            else:
                shown = 1e3 * value if name in MM_FIELDS else value
                ctrl = w.FloatSlider(
                    value=round(shown, 9),
                    min=lo,
                    max=hi,
                    step=step,
                    description=label,
                    continuous_update=False,
                    style=style,
                    layout=layout,
                    readout_format=f".{max(_decimals(step), _decimals(shown))}f",
                )
            self.controls[name] = ctrl
        self.controls["family"] = w.Dropdown(
            options=list(FAMILIES),
            value=family,
            description="wave family",
            style=style,
            layout=layout,
        )
        self.message = w.HTML(value="")
        self.status = w.HTML(value="")
        self.table = w.HTML(value="")
        if not isinstance(coarse, bool):
            raise TypeError(f"coarse must be True or False, got {coarse!r}")
        self.coarse = coarse
        renderer = _checks.choice("renderer", renderer, ("auto", "plotview", "output"))
        if renderer == "auto":
            renderer = "plotview" if live_front_end() else "output"
        self.renderer = renderer
        self.view = plot_view() if renderer == "plotview" else w.Output()
        if not isinstance(drawing, bool):
            raise TypeError(f"drawing must be True or False, got {drawing!r}")
        self._drawn: tuple | None = None  # the segments of the cell drawn last
        self.drawing = (  # shown with self.view, which brings plotly.js
            plot_view(carry_plotly=False) if drawing and renderer == "plotview" else None
        )
        left = w.VBox(
            [
                self.controls[k]
                for k in ("insert_outer_diameter", "insert_inner_diameter", "insert_length")
            ]
        )
        right = w.VBox([self.controls[k] for k in ("cell_length", "cells", "rpm", "family")])
        self.widget = w.VBox(
            [
                w.HTML(f"<b>{html.escape(self.base.name)}</b>"),
                w.HBox([left, right], layout=w.Layout(flex_flow="row wrap")),
                self.message,
                self.view,
                *([self.drawing] if self.drawing is not None else []),
                self.table,
                self.status,
            ]
        )
        for ctrl in self.controls.values():
            ctrl.observe(self._changed, names="value")
        self.update()

    # ------------------------------------------------------------------ state
    def design(self) -> Design:
        """The design the sliders describe (raises ValueError/TypeError if invalid)."""
        values = {}
        for name in CONTROL_LABELS:
            v = self.controls[name].value
            values[name] = 1e-3 * v if name in MM_FIELDS else v
        values["cells"] = int(values["cells"])
        return self.base.with_(**values)

    def set(self, **values) -> Exploration | None:
        """Set design fields (SI units: m, rpm; or ``family``) and update once.

        Values outside a slider's range are refused with a ValueError (a slider cannot show
        them); in-range but inconsistent values are reported in :attr:`message`.
        """
        unknown = set(values) - set(self.controls)
        if unknown:
            raise ValueError(
                f"unknown control(s) {sorted(unknown)}; allowed: {', '.join(self.controls)}"
            )
        for name, v in values.items():
            ctrl = self.controls[name]
            if name == "family":
                _checks.choice("family", v, FAMILIES)
                continue
            if name == "cells":
                _checks.positive_int(name, v)
            else:
                _checks.real(name, v)
            shown = 1e3 * v if name in MM_FIELDS else v
            slack = 1e-9 * max(1.0, abs(ctrl.max), abs(ctrl.min))  # mm <-> m round-off
            if not (ctrl.min - slack <= shown <= ctrl.max + slack):
                unit = " mm" if name in MM_FIELDS else ""
                given = f"{v!r} m ({shown:g} mm)" if name in MM_FIELDS else f"{v!r}"
                raise ValueError(
                    f"{name} = {given} is outside the slider range "
                    f"[{ctrl.min:g}, {ctrl.max:g}]{unit} ({ctrl.description})"
                )
        for ctrl in self.controls.values():
            ctrl.unobserve(self._changed, names="value")
        try:
            for name, v in values.items():
                self.controls[name].value = 1e3 * v if name in MM_FIELDS else v
        finally:
            for ctrl in self.controls.values():
                ctrl.observe(self._changed, names="value")
        return self.update()

    def _changed(self, change=None) -> None:
        self.update()

    def update(self) -> Exploration | None:
        """Recompute from the sliders; show the figure and table, or the error message.

        Returns the :class:`Exploration`, or None when the design is invalid or the
        analysis fails (the reason is in :attr:`message` and :attr:`error`).
        """
        start = time.perf_counter()
        try:
            design = self.design()
            result = explore(
                live_mesh(design) if self.coarse else design,
                self.controls["family"].value,
                self.kl_points,
                self.hz_points,
            )
            fig = figure_dict(result)
        except (ValueError, TypeError, ArithmeticError, np.linalg.LinAlgError) as exc:
            self.result, self.figure, self.error = None, None, exc
            self.seconds = time.perf_counter() - start
            self.message.value = (
                "<div style='color:#a94442;background:#f2dede;padding:6px;"
                "border-radius:4px'><b>This design cannot be computed:</b> "
                f"{html.escape(reader_message(exc))}<br><small>(sliders show lengths in mm; "
                "move them back to a valid combination)</small></div>"
            )
            self.table.value = ""
            self.status.value = ""
            self._show(None)
            return None
        self.result, self.figure, self.error = result, fig, None
        self.seconds = time.perf_counter() - start
        self.message.value = ""
        self.table.value = result.band_table_html()
        self.status.value = (
            f"<small>computed in {1e3 * self.seconds:.0f} ms "
            f"({self.kl_points} kL points, {result.hz.size} frequencies, "
            f"{result.design.shaft_elements} + {result.design.insert_elements} elements "
            "per cell)"
            "</small>"
        )
        self._show(fig)
        cell = design.cell()
        if self.drawing is not None and cell.segments != self._drawn:  # the geometry changed
            self._drawn = cell.segments
            self.drawing.show(
                draw_cell(cell, title="one cell of the design, to scale (mm)", height=230)
            )
        return result

    def _show(self, fig: dict | None) -> None:
        """Hand the figure dict to the plot view (None hides it)."""
        if self.renderer == "output":
            from ..plotting import figure_bundle

            bundle = {"output_type": "display_data", "metadata": {}}
            self.view.outputs = () if fig is None else ({**bundle, "data": figure_bundle(fig)},)
        elif fig is None:
            self.view.show(None)
        else:
            self.view.show_json(fig)

    def _ipython_display_(self):  # pragma: no cover - notebook display
        from IPython.display import display

        display(self.widget)
