"""The depth map: the whole string's lowest lateral natural frequencies against depth, over a
design's stop bands and the speed window's excitation orders (the dissertation's Fig. 1.3,
made quantitative).

As the hole deepens the string grows: the designed pipe (whole cells) above a simple
bottom-hole assembly (a uniform drill collar). The string hangs under its own weight from a
clamped top, pinned laterally at the bit, with no weight on bit (so it is in tension
throughout, :class:`dsvib.Gravity` with the physical sign), and its lowest lateral natural
frequencies come from the sparse finite-element model (:func:`dsvib.modal_analysis`, one
bending plane, at rest). Where a natural frequency sits inside a stop band, the periodic
pipe cannot carry that mode's vibration up the string; where it crosses an excitation order,
the string resonates at that depth.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import checks as _checks
from ..analysis import modal_analysis
from ..assembly import Gravity, Segment, Support
from ..materials import STEEL
from ..periodic import stop_bands
from ..sections import Section
from .candidate import Design
from .drillpipe import check_insert
from .evaluate import build_cell
from .spec import DesignSpec

BHA_COLLAR = (0.2286, 0.0762, 150.0)
"""The default bottom-hole assembly: 9 in x 3 in steel drill collar, 150 m (the collar
section of Table 2.15's dissertation reading)."""


@dataclass(frozen=True)
class DepthMap:
    """Lowest lateral natural frequencies of the whole string at each depth.

    Attributes
    ----------
    depths : ndarray (n,)
        Hole depth (string length) in m.
    frequencies_hz : ndarray (n, count)
        The lowest ``count`` lateral natural frequencies at each depth (one bending plane,
        at rest), ascending.
    stop_bands_hz : ndarray (m, 2)
        The designed cell's lateral stop bands at rest.
    orders : tuple of (k, low_hz, high_hz)
        Excitation order k of the speed window: from k rpm_min / 60 to k rpm_max / 60.
    design : Design
    """

    depths: np.ndarray
    frequencies_hz: np.ndarray
    stop_bands_hz: np.ndarray
    orders: tuple[tuple[float, float, float], ...]
    design: Design = field(repr=False)

    def blocked(self) -> np.ndarray:
        """(n, count) bool: which natural frequencies lie inside a stop band."""
        f = self.frequencies_hz[..., None]
        b = self.stop_bands_hz
        return np.asarray(((f > b[:, 0]) & (f < b[:, 1])).any(axis=-1), dtype=bool)

    def table(self) -> str:
        head = f"{'depth (m)':>10}  lowest lateral natural frequencies (Hz; * inside a stop band)"
        lines = [head]
        for d, row, blk in zip(self.depths, self.frequencies_hz, self.blocked(), strict=True):
            cells = " ".join(f"{f:7.3f}{'*' if b else ' '}" for f, b in zip(row, blk, strict=True))
            lines.append(f"{d:10.0f}  {cells}")
        return "\n".join(lines)

    def plot(self, fig=None):
        """Natural frequencies against depth over shaded stop bands and order ranges."""
        import plotly.graph_objects as go

        from ..figures import TEMPLATE
        from ..plotting import stop_band_shapes

        fig = go.Figure() if fig is None else fig
        for j in range(self.frequencies_hz.shape[1]):
            fig.add_trace(
                go.Scatter(
                    x=self.depths,
                    y=self.frequencies_hz[:, j],
                    mode="lines+markers",
                    name=f"mode {j + 1}",
                    hovertemplate="%{x:.0f} m: %{y:.3f} Hz<extra></extra>",
                )
            )
        shapes = stop_band_shapes(self.stop_bands_hz.tolist(), axis="y")
        for k, lo, hi in self.orders:
            shapes.append(
                {
                    "type": "rect",
                    "xref": "paper",
                    "x0": 0,
                    "x1": 1,
                    "yref": "y",
                    "y0": lo,
                    "y1": hi,
                    "line": {"width": 1, "dash": "dot"},
                    "fillcolor": "rgba(214,39,40,0.08)",
                    "layer": "below",
                }
            )
            fig.add_annotation(
                x=1.0, xref="paper", y=hi, text=f"{k:g}x", showarrow=False, xanchor="left"
            )
        top = max(float(self.frequencies_hz.max()), max((o[2] for o in self.orders), default=0))
        fig.update_layout(
            shapes=shapes,
            xaxis_title="depth (m)",
            yaxis_title="lateral natural frequency (Hz)",
            yaxis_range=[0, 1.1 * top],
            title="depth map: natural frequencies, stop bands (grey), orders",
            template=TEMPLATE,
        )
        return fig


def _check_spec_design(spec, design) -> None:
    if not isinstance(spec, DesignSpec):
        raise TypeError(f"spec must be a DesignSpec, got {type(spec).__name__}")
    check_insert(design, spec.pipe.outer_diameter, "design")


def _check_bha(bha) -> tuple[float, float, float]:
    """(outer diameter, inner diameter, length) of the BHA collar, checked (m)."""
    try:
        od, idia, length = bha
    except (TypeError, ValueError):
        raise TypeError(
            f"bha must be (outer diameter, inner diameter, length) in m, got {bha!r}"
        ) from None
    od = _checks.positive("bha outer diameter", od)
    idia = _checks.non_negative("bha inner diameter", idia)
    length = _checks.positive("bha length", length)
    if idia >= od:
        raise ValueError(
            f"bha inner diameter must be smaller than its outer diameter ({od:g} m); got {idia:g} m"
        )
    return od, idia, length


def string_at_depth(
    spec: DesignSpec, design: Design, depth: float, bha=BHA_COLLAR, fmax_hz: float = 20.0
):
    """The whole string at one depth: whole designed cells above the collar (top down)."""
    od, idia, length = _check_bha(bha)
    _check_spec_design(spec, design)
    fmax_hz = _checks.positive("fmax_hz", fmax_hz)
    depth = _checks.positive("depth", depth)
    if depth <= length + design.cell_length:
        raise ValueError(
            f"depth must exceed the BHA length plus one cell "
            f"({length + design.cell_length:g} m); got {depth:g} m"
        )
    cell = build_cell(spec, design, fmax_hz)
    cells = max(1, int(round((depth - length) / design.cell_length)))
    collar_len = depth - cells * design.cell_length
    collar = Segment(
        collar_len,
        Section.hollow_circle(od, idia),
        STEEL,
        max(2, int(np.ceil(collar_len / 10.0))),
        "BHA",
    )
    return cell.repeated(
        cells,
        tail=(collar,),
        supports=(Support(0.0, "clamped"), Support(depth, "pinned")),
        gravity=Gravity(),
        dof_set="planar",
    )


def depth_map(
    spec: DesignSpec, design: Design, depths=None, count: int = 6, orders=(1, 2, 3), bha=BHA_COLLAR
) -> DepthMap:
    """A :class:`DepthMap` of ``design`` (pipe and inserts of ``spec``) over ``depths``.

    Parameters
    ----------
    spec : DesignSpec
        The pipe and the speed window.
    design : Design
    depths : array, optional
        m; default 10 depths from 200 to 5000 m.
    count : int
        Natural frequencies per depth.
    orders : sequence of float
        Excitation orders of the window to draw.
    bha : (outer diameter, inner diameter, length) in m
        The bottom-hole assembly (default :data:`BHA_COLLAR`).
    """
    _check_spec_design(spec, design)
    bha = _check_bha(bha)
    depths = np.linspace(200.0, 5000.0, 10) if depths is None else depths
    depths = _checks.finite_array("depths", depths, ndim=1)
    if not depths.size:
        raise ValueError("depths must hold at least one depth (m)")
    if depths.size > 1 and not np.all(np.diff(depths) > 0.0):
        raise ValueError("depths must be strictly increasing (m, no repeats)")
    count = _checks.positive_int("count", count)
    if isinstance(orders, str) or not hasattr(orders, "__iter__"):
        raise TypeError(f"orders must be a sequence of numbers, got {type(orders).__name__}")
    orders = tuple(_checks.positive("orders", k) for k in orders)
    if not orders:
        raise ValueError("orders must hold at least one excitation order (> 0)")
    freqs = np.empty((depths.size, count))
    for i, d in enumerate(depths):
        m = modal_analysis(
            string_at_depth(spec, design, float(d), bha), count=count, families=("lateral",)
        )
        f = np.sort(m.frequencies_hz)[:count]
        if f.size < count:
            raise ValueError(
                f"count must be <= {f.size}: the string at {d:g} m has only {f.size} lateral "
                f"natural frequencies in its model; got {count}"
            )
        freqs[i] = f
    fmax = 1.2 * max(float(np.max(freqs)), max(orders) * spec.rpm[1] / 60.0, spec.fmax_hz())
    sb = stop_bands(build_cell(spec, design, fmax), rpm=0.0, fmax_hz=fmax, families="lateral")
    lo, hi = spec.rpm
    return DepthMap(
        depths,
        freqs,
        sb.edges_hz,
        tuple((float(k), k * lo / 60.0, k * hi / 60.0) for k in orders),
        design,
    )
