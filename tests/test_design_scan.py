"""dsvib.design.scan: an insert-length scan reads the attenuation it draws."""

import numpy as np
import pytest

from dsvib.design import Design, load_design
from dsvib.design.evaluate import build_cell
from dsvib.design.scan import insert_length_scan
from dsvib.periodic import complex_band_structure

SPEC = "full-scale-29-33hz"
BASE = Design(0.2123, 0.095, 0.2435, 3.104, "steel")
HZ = np.linspace(20.0, 40.0, 81)


def test_scan_reads_its_own_curves():
    scan = insert_length_scan(SPEC, BASE, [0.1, 0.4], 180.0, HZ, (29.0, 33.0))
    assert scan.lengths == (0.1, 0.2435, 0.4)  # the design's own length is added, sorted
    table = scan.table()
    # the row of the design itself, recomputed directly
    cbs = complex_band_structure(
        build_cell(load_design(SPEC), BASE, fmax_hz=40.0), HZ, rpm=180.0, families="lateral"
    )
    inside = (HZ >= 29.0) & (HZ <= 33.0)
    least = min(w.attenuation_db[inside].min() for w in cbs)
    assert table.loc[0.2435, "least dB/cell over 29-33 Hz"] == pytest.approx(least, rel=1e-12)
    assert table.loc[0.2435, "at 29 Hz"] >= least and table.loc[0.2435, "at 33 Hz"] >= least
    assert table["added mass (kg/m)"].is_monotonic_increasing
    fig = scan.plot()
    assert len(fig.layout.sliders[0].steps) == 3
    assert fig.layout.sliders[0].active == 1
    assert "180 rpm" in fig.layout.title.text


@pytest.mark.parametrize(
    ("kw", "error", "says"),
    [
        ({"target_hz": (29.0, 33.1)}, ValueError, "both among hz"),
        ({"target_hz": (33.0, 29.0)}, ValueError, "lower < upper"),
        ({"lengths": [0.1, -0.2]}, ValueError, "lengths must be > 0"),
        ({"lengths": [3.5]}, ValueError, "insert_length must be shorter than cell_length"),
        ({"rpm": -1.0}, ValueError, "rpm must be >= 0"),
        ({"hz": [30.0]}, ValueError, "two or more"),
    ],
)
def test_scan_refuses(kw, error, says):
    args = {"lengths": [0.1], "rpm": 180.0, "hz": HZ, "target_hz": (29.0, 33.0)} | kw
    with pytest.raises(error, match=says):
        insert_length_scan(SPEC, BASE, **args)
