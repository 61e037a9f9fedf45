"""The helpers the chapters call for tables, figures, blocked ranges and live controls."""

from __future__ import annotations

import numpy as np
import pandas as pd
import plotly.io as pio
import pytest

from dsvib import book, figures, tables
from dsvib.blocking import band_levels, blocked_range, compare_ranges, peak_between

# --------------------------------------------------------------------------- dsvib.tables


def test_fixed_text_decimals_blanks_and_negative_zero():
    assert tables.fixed_text(3.14159, 2) == "3.14"
    assert tables.fixed_text(-0.0001, 2) == "0.00"
    assert tables.fixed_text(float("nan"), 2) == ""
    assert tables.fixed_text(None, 2) == ""
    assert tables.fixed_text("text", 2) == "text"
    assert tables.fixed_text(3.175, 3, trim=True) == "3.175"
    assert tables.fixed_text(6.35, 3, trim=True) == "6.35"
    assert tables.fixed_text(1771.65, 3, trim=True) == "1771.65"
    assert tables.fixed_text(20.0, 3, trim=True) == "20"


@pytest.mark.parametrize("digits", [-1, 13, 2.5, True])
def test_fixed_text_refuses_bad_digits(digits):
    with pytest.raises(ValueError, match="digits"):
        tables.fixed_text(1.0, digits)


def test_fixed_text_refuses_inf():
    with pytest.raises(ValueError, match="finite"):
        tables.fixed_text(float("inf"), 2)


def test_fixed_formats_every_cell():
    df = pd.DataFrame({"a": [1.0, np.nan], "b": ["x", 2.345]})
    out = tables.fixed(df, 1)
    assert out.to_dict("list") == {"a": ["1.0", ""], "b": ["x", "2.3"]}
    with pytest.raises(TypeError, match="DataFrame"):
        tables.fixed([1.0], 1)


def test_numbered_sources_get_names():
    assert tables.rename_sources("[11]") == "Khulief & Al-Naser"
    assert tables.rename_sources("% vs [11]") == "% vs Khulief & Al-Naser"
    assert tables.rename_sources("[27] exact") == "hanging-beam study, exact"
    assert tables.rename_sources("% vs [27] FEM") == "% vs hanging-beam study, FEM"
    assert tables.rename_sources("dsvib") == "dsvib"


class _Table:
    def __init__(self, records):
        self._records = records

    def to_records(self):
        return self._records


def test_comparison_frame_indexes_renames_and_formats():
    t = _Table([{"case": "c", "mode": "1", "dsvib": 1.23456, "[11]": 1.2, "% vs [11]": 2.88}])
    cols = ["case", "mode", "dsvib", "[11]", "% vs [11]"]
    flat = tables.comparison_frame(t, cols, 3, grouped=False)
    assert list(flat.columns) == ["dsvib", "Khulief & Al-Naser", "% vs Khulief & Al-Naser"]
    assert flat.loc[("c", "1"), "dsvib"] == "1.235"
    t.unit = "rad/s"
    grouped = tables.comparison_frame(t, cols, 3)
    assert list(grouped.columns) == [
        ("dsvib", "rad/s"),
        ("Khulief & Al-Naser", "rad/s"),
        ("Khulief & Al-Naser", "dsvib vs (%)"),
    ]
    with pytest.raises(ValueError, match="not in the table"):
        tables.comparison_frame(t, ["case", "ANSYS"], 3)


class _RigTable:
    def records(self):
        return [
            {"mode": "1", "experiment": 4.97, "lab-rig": 4.81, "% lab-rig": -3.14, "note": ""},
            {"mode": "2", "experiment": 13.08, "lab-rig": 13.14, "% lab-rig": 0.45, "note": "BW"},
        ]

    def mae(self, column):
        return 1.796


def test_rig_comparison_frame_groups_each_model():
    out = tables.rig_comparison_frame(_RigTable(), ["experiment", "lab-rig"], note_column="lab-rig")
    assert list(out.columns) == [
        ("experiment", "f (Hz)"),
        ("lab-rig", "f (Hz)"),
        ("lab-rig", "error (%)"),
        ("lab-rig", "vs MATLAB"),
    ]
    assert out.loc["MAE (%)", ("lab-rig", "error (%)")] == "1.80"
    assert list(out[("lab-rig", "vs MATLAB")])[:2] == ["within 1.2 %", "not reproduced"]


def test_quantity_gives_units():
    assert (
        tables.quantity("rotational_stiffness", 9.979e6) == "rotational spring 9.98 × 10⁶ N·m/rad"
    )
    assert tables.quantity("stinger_stiffness", 2.642e4) == "stinger spring 26.4 kN/m"
    assert tables.quantity("uniform_tension", 1.165) == "extra axial force 1.17 N"
    with pytest.raises(ValueError, match="unknown parameter"):
        tables.quantity("spring", 1.0)
    with pytest.raises(ValueError, match="finite"):
        tables.quantity("uniform_tension", float("nan"))


# --------------------------------------------------------------------------- dsvib.figures


class _Band:
    def __init__(self, lo, hi, whirl):
        self.lower_hz, self.upper_hz, self.whirl = lo, hi, whirl


def test_band_shapes_have_one_legend_key_per_direction():
    bands = [_Band(1, 2, "forward"), _Band(3, 4, "forward"), _Band(1.5, 2.5, "backward")]
    shapes = figures.whirl_band_shapes(bands, axis="x", top=3.5)
    keyed = [s["name"] for s in shapes if s["showlegend"]]
    assert keyed == [figures.BAND_NAMES["forward"], figures.BAND_NAMES["backward"]]
    assert max(s["x1"] for s in shapes) == 3.5  # open band cut at top
    panel = figures.whirl_band_shapes(bands, axis="y", ref="x2")
    assert all(s["xref"] == "x2 domain" for s in panel)


def test_db_floor_and_clip():
    curve = np.array([-100.0, -250.0, -700.0])
    floor = figures.db_floor(curve)
    assert floor == -260.0  # 160 dB below the largest value, on a 10 dB grid
    assert figures.clip_db(curve, floor).min() == floor
    with pytest.raises(ValueError, match="span_db"):
        figures.db_floor(curve, span_db=0.0)
    with pytest.raises(ValueError, match="finite"):
        figures.db_floor(np.array([np.nan]))


def test_response_figure_clips_and_says_so():
    hz = np.linspace(1, 10, 10)
    deep = np.linspace(-100, -700, 10)
    fig = figures.response_figure(
        hz, {"a": (deep, {"color": "#000000"})}, title="t", bands=[_Band(2, 3, None)]
    )
    assert fig.layout.yaxis.range[0] == -260.0
    assert min(fig.data[0].y) == -260.0
    assert "clipped" in fig.layout.annotations[0].text
    assert fig.layout.template == pio.templates[figures.TEMPLATE]


def test_response_slider_puts_the_legend_above_the_plot():
    hz = np.linspace(1, 10, 10)
    steps = [
        {
            "label": f"{r} rpm",
            "title": f"{r}",
            "curves": {"x": (-50 - hz, {})},
            "bands": [_Band(2, 3, "forward")],
        }
        for r in (0, 100)
    ]
    fig = figures.response_slider(hz, steps, prefix="speed: ", db_range=(-100, -40))
    assert fig.layout.legend.y > 1 and fig.layout.legend.yanchor == "bottom"
    assert len(fig.layout.sliders[0].steps) == 2
    with pytest.raises(ValueError, match="db_range"):
        figures.response_slider(hz, steps, prefix="", db_range=(-40, -100))


# --------------------------------------------------------------------------- dsvib.blocking


def test_blocked_range_reads_the_run_around_the_minimum():
    hz = np.arange(10.0)
    drop = np.array([0, -10, -50, -60, -80, -45, -20, -70, 0, 0], dtype=float)
    assert blocked_range(hz, drop) == (2.0, 5.0)  # the -70 dB point at 7 Hz is another run
    with pytest.raises(ValueError, match="no frequency is blocked"):
        blocked_range(hz, np.zeros(10))
    with pytest.raises(ValueError, match="same non-zero length"):
        blocked_range(hz, drop[:5])
    with pytest.raises(ValueError, match="increasing"):
        blocked_range(hz[::-1], drop)


def test_compare_ranges_percentages():
    df = compare_ranges([("cell", "none", 20.0, 35.0)], (25.0, 35.0))
    row = df.loc[("cell", "none")]
    assert row["lower vs 25 Hz (%)"] == pytest.approx(-20.0)
    assert row["upper vs 35 Hz (%)"] == pytest.approx(0.0)
    assert row["largest |difference| (%)"] == pytest.approx(20.0)
    with pytest.raises(ValueError, match="4 entries"):
        compare_ranges([("cell", 20.0, 35.0)], (25.0, 35.0))


# --------------------------------------------------------------------------- dsvib.book


def test_live_controls_follow_the_environment(monkeypatch):
    made = []
    monkeypatch.delenv(book.STATIC_ENV, raising=False)
    assert (
        book.live_controls(lambda: made.append(1) or "widget", what="x", notebook="nb") == "widget"
    )
    monkeypatch.setenv(book.STATIC_ENV, "1")

    def impossible():
        raise ValueError("insert_inner_diameter must be smaller than insert_outer_diameter")

    panel = book.live_controls(
        lambda: made.append(2),
        what="the speed",
        notebook="nb.ipynb",
        invalid=impossible,
        invalid_description="a bore too wide",
    )
    assert made == [1]  # the live controls are not built in the static book
    html = panel._repr_html_()
    assert "dsvib-static-panel" in html and "voila" in html and "nb.ipynb" in html
    assert "insert_inner_diameter must be smaller" in html and "a bore too wide" in html
    with pytest.raises(ValueError, match="must build an impossible design"):
        book.live_controls(lambda: None, what="x", notebook="nb", invalid=lambda: None)
    monkeypatch.setenv(book.STATIC_ENV, "yes")
    with pytest.raises(ValueError, match=book.STATIC_ENV):
        book.static_build()


class _RefTable:
    columns = ("experiment", "dissertation", "ANSYS", "lab-rig")
    modes = ("1", "2")
    _values = {
        "experiment": [5.0, 10.0],
        "dissertation": [4.0, 11.0],
        "ANSYS": [float("nan"), 10.0],
        "lab-rig": [4.4, 11.0],
    }

    def errors(self, name, against):
        a, b = np.array(self._values[name]), np.array(self._values[against])
        return 100 * (a - b) / b

    def mae(self, name, against):
        e = self.errors(name, against)
        return float(np.mean(np.abs(e[np.isfinite(e)])))


def test_rig_reference_frame_sets_each_model_against_each_reference():
    out = tables.rig_reference_frame(_RefTable(), ["lab-rig"], ["dissertation", "ANSYS"])
    assert list(out.columns) == [("lab-rig", "vs MATLAB (%)"), ("lab-rig", "vs ANSYS (%)")]
    assert list(out[("lab-rig", "vs MATLAB (%)")]) == ["10.00", "0.00", "5.00"]
    # ANSYS does not print mode 1: blank, and the MAE is over the printed entry only
    assert list(out[("lab-rig", "vs ANSYS (%)")]) == ["", "10.00", "10.00"]
    assert list(out.index) == ["1", "2", "MAE (%)"]
    with pytest.raises(ValueError, match="references"):
        tables.rig_reference_frame(_RefTable(), ["lab-rig"], ["MATLAB"])
    with pytest.raises(ValueError, match="models"):
        tables.rig_reference_frame(_RefTable(), [], ["ANSYS"])


class _PlainBand:
    def __init__(self, lower_hz, upper_hz):
        self.lower_hz, self.upper_hz = lower_hz, upper_hz
        self.width_hz = upper_hz - lower_hz


def test_band_levels_reads_the_middle_of_each_band():
    hz = np.linspace(0.0, 100.0, 1001)
    conv = np.full_like(hz, -50.0)
    per = np.where((hz > 20) & (hz < 40), -120.0, -50.0)
    per[(hz > 20) & (hz < 24)] = -60.0  # near the edge: outside the middle half, ignored
    out = band_levels(hz, conv, per, [_PlainBand(20.0, 40.0), _PlainBand(90.0, 130.0)])
    assert list(out.index) == ["20.00–40.00"]  # the second band does not close in the grid
    row = out.loc["20.00–40.00"]
    assert row["periodic (dB)"] == -120.0 and row["periodic − conventional (dB)"] == -70.0
    assert band_levels(hz, conv, per, [_PlainBand(20.0, 40.0)], middle=1.0).iloc[0, 1] == -60.0
    with pytest.raises(ValueError, match="middle"):
        band_levels(hz, conv, per, [_PlainBand(20.0, 40.0)], middle=1.5)
    with pytest.raises(ValueError, match="periodic_db"):
        band_levels(hz, conv, per[:-1], [_PlainBand(20.0, 40.0)])
    with pytest.raises(ValueError, match="refine hz"):
        band_levels(hz, conv, per, [_PlainBand(20.0, 20.05)])


def test_peak_between_finds_the_largest_level_in_the_open_range():
    hz = np.linspace(0.0, 10.0, 101)
    level = -np.abs(hz - 7.0)
    assert peak_between(hz, level, 2.0, 6.0) == pytest.approx((5.9, -1.1))
    assert peak_between(hz, level, 2.0, 9.0) == pytest.approx((7.0, 0.0))
    with pytest.raises(ValueError, match="lower_hz"):
        peak_between(hz, level, 6.0, 2.0)
    with pytest.raises(ValueError, match="no frequency"):
        peak_between(hz, level, 2.01, 2.05)
    with pytest.raises(ValueError, match="level_db"):
        peak_between(hz, level[:5], 2.0, 6.0)
