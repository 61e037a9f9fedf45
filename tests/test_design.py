"""Insert design (issue 10, items 2-4): design files, evaluation, the optimiser's answers.

The questions of the issue's "What it must show": the lab string's 15-46 Hz target against
the dissertation's inserts, the full-scale orders question, and a feasible full-scale design
re-checked through a model file and the finite-element Bloch path.
"""

from __future__ import annotations

import numpy as np
import plotly.io as pio
import pytest

from dsvib.cli_periodic import cell_from_model
from dsvib.design import Design, evaluate, kernel, load_design, loads, optimise
from dsvib.design.evaluate import (
    _evaluate_fe,
    added_mass_per_m,
    build_cell,
    evaluate_many,
    rpm_grid,
)
from dsvib.design.spec import VARIABLES
from dsvib.figures import TEMPLATE
from dsvib.io import ModelFileError
from dsvib.io import loads as load_model_text
from dsvib.periodic import stop_bands

LAB_INSERT = Design(0.0508, 0.0, 0.00635, 0.35433, "stainless")  # Table 3.1, solid reading
FULL_SCALE = Design(0.2123, 0.095, 0.2435, 3.104, "steel")  # feasible for 29-33 Hz

GOOD = """
[pipe]
outer_diameter = 0.127
inner_diameter = 0.095

[design]
rpm = [60.0, 180.0]

[[design.target]]
lower_hz = 29.0
upper_hz = 33.0

[design.bounds]
insert_outer_diameter = [0.13, 0.2159]
insert_length = [0.1, 1.0]
cell_length = [2.0, 6.0]
"""


# --------------------------------------------------------------------------- design files
def test_defaults_and_fixed_variables():
    spec = loads(GOOD)
    assert spec.families == ("lateral",)
    assert spec.min_attenuation_db_per_cell == 1.0 and spec.tension == 0.0
    assert spec.bounds["insert_inner_diameter"] == (0.095, 0.095)  # the pipe's bore, fixed
    assert spec.free == ("insert_outer_diameter", "insert_length", "cell_length")
    assert spec.insert_materials == ("steel",)
    again = loads(GOOD.replace("[design]", "[design]\ntension = 1e5"))
    assert again.tension == 1e5


@pytest.mark.parametrize(
    ("old", "new", "key"),
    [
        ("outer_diameter = 0.127", "outer_diamter = 0.127", "pipe.outer_diamter"),
        ("inner_diameter = 0.095", "inner_diameter = 0.2", "pipe.inner_diameter"),
        ("rpm = [60.0, 180.0]", "rpm = [180.0, 60.0]", "design.rpm"),
        ("rpm = [60.0, 180.0]", "rpm = [-1.0, 60.0]", "design.rpm[0]"),
        ("upper_hz = 33.0", "upper_hz = 20.0", "design.target[0].upper_hz"),
        ("upper_hz = 33.0", "upper_hz = nan", "design.target[0].upper_hz"),
        ("lower_hz = 29.0", "lower_hz = 29.0\norders = [1]", "design.target[0]"),
        ("cell_length = [2.0, 6.0]", "cell_length = [0.5, 6.0]", "design.bounds.insert_length"),
        ("cell_length = [2.0, 6.0]", "cell_length = 2.0", "design.bounds.cell_length"),
        (
            "insert_outer_diameter = [0.13, 0.2159]",
            "insert_outer_diameter = [0.1, 0.2]",
            "design.bounds.insert_outer_diameter",
        ),
        (
            "[design.bounds]",
            '[design.bounds]\ninsert_material = "unobtainium"',
            "design.bounds.insert_material[0]",
        ),
        (
            "rpm = [60.0, 180.0]",
            'rpm = [60.0, 180.0]\nfamilies = ["bending"]',
            "design.families[0]",
        ),
        (
            "rpm = [60.0, 180.0]",
            "rpm = [60.0, 180.0]\nmin_attenuation_db_per_cell = 0",
            "design.min_attenuation_db_per_cell",
        ),
    ],
)
def test_bad_design_files_name_the_key(old, new, key):
    assert old in GOOD
    with pytest.raises(ModelFileError) as info:
        loads(GOOD.replace(old, new, 1))
    assert info.value.key == key


def test_orders_need_a_spinning_window():
    text = GOOD.replace("lower_hz = 29.0\nupper_hz = 33.0", "orders = [1, 2]")
    assert loads(text).targets[0].orders == (1.0, 2.0)
    with pytest.raises(ModelFileError, match="above 0 rpm") as info:
        loads(text.replace("rpm = [60.0, 180.0]", "rpm = [0.0, 180.0]"))
    assert info.value.key == "design.rpm"


def test_unknown_top_level_key_and_missing_table():
    with pytest.raises(ModelFileError) as info:
        loads(GOOD + "\n[pipes]\nx = 1\n")
    assert info.value.key == "pipes"
    with pytest.raises(ModelFileError) as info:
        loads("[pipe]\nouter_diameter = 0.1\n")
    assert info.value.key == "design"


# --------------------------------------------------------------------------- the lab string
def test_lab_dissertation_inserts_do_not_block_15_46_hz():
    """Table 3.1's inserts (solid 50.8 mm x 6.35 mm every L/5) add 0.289 kg/m; their band
    starts above 15 Hz and the backward-whirl band closes below 46 Hz at 1920 rpm."""
    spec = load_design("lab-15-46hz")
    m = added_mass_per_m(spec, LAB_INSERT)
    area = np.pi / 4 * (0.0508**2 - 0.003175**2)
    assert m == pytest.approx(8000 * area * 0.00635 / 0.35433, rel=1e-12)
    assert m == pytest.approx(0.2894, abs=5e-4)
    ev = evaluate(spec, LAB_INSERT, rpm_points=3)
    assert not ev.feasible and ev.score < 0
    assert (ev.limiting.whirl, ev.limiting.rpm) == ("backward", 1920.0)
    at_rest = [b for b in ev.stop_bands if b["rpm"] == 0.0]
    assert at_rest[0]["lower_hz"] > 15.0  # 15.63 Hz: the target's bottom propagates


def test_lab_15_46_hz_is_infeasible_with_evidence():
    """No solid insert of OD <= 50.8 mm and any length on cells of L/5 covers 15-46 Hz for
    both whirls at 0-1920 rpm: a grid over the bounds and the optimiser agree; the closest
    designs leave a few per cent of the band in a pass band."""
    spec = load_design("lab-15-46hz")
    scores = [
        evaluate(spec, Design(od, 0.0, li, 0.35433, "stainless"), rpm_points=3).score
        for od in np.linspace(0.01, 0.0508, 6)
        for li in np.geomspace(0.001, 0.1, 7)
    ]
    assert max(scores) < 0.0
    result = optimise(spec, seed=3, maxiter=6, popsize=6, rpm_points=3, polish_iter=0)
    assert result.feasible is False
    assert "target 0 (15-46 Hz) cannot be covered" in result.reason
    assert -0.1 < result.evaluation.score < 0.0  # within 10 % of covering, never covering
    doc = result.to_dict()
    assert doc["feasible"] is False and doc["worst_attenuation_db_per_cell"] == 0.0


# --------------------------------------------------------------------------- full scale
def test_full_scale_orders_cannot_be_blocked_in_an_8_5_in_hole():
    """1x-3x of 60-180 rpm is 1-9 Hz: one stop band would have to span a factor of 9. Inserts
    that fit an 8.5 in hole (steel or tungsten alloy, any spacing 3-40 m) leave the orders in
    pass bands."""
    result = optimise(
        "full-scale-orders", seed=0, maxiter=3, popsize=3, rpm_points=3, polish_iter=0
    )
    assert not result.feasible
    assert "target 0 (orders 1x, 2x, 3x) cannot be covered" in result.reason
    assert result.evaluation.score < 0.0


def test_feasible_full_scale_design_checked_through_its_model_file():
    """The 29-33 Hz design (the default search, as `dsvib design` and Chapter 7 run it) is
    feasible, and its to_toml() string, read back as a model file and run through the FE
    Bloch path on a finer speed grid, has the target inside a stop band of both whirls at
    every speed."""
    spec = load_design("full-scale-29-33hz")
    result = optimise(spec)
    assert result.feasible, result.reason
    assert result.worst_attenuation_db_per_cell >= spec.min_attenuation_db_per_cell
    assert 0.0 < result.added_mass_kg_per_m < 40.0
    model = load_model_text(result.to_toml(cells=5))
    cell = cell_from_model(model)
    assert cell.length == pytest.approx(result.design.cell_length, rel=1e-12)
    for rpm in np.linspace(60.0, 180.0, 9):
        sb = stop_bands(cell, rpm=rpm, fmax_hz=40.0, families="lateral", method="bloch")
        for whirl in ("forward", "backward"):
            assert any(
                b.lower_hz < 29.0 and b.upper_hz > 33.0 for b in sb.select("lateral", whirl)
            ), (rpm, whirl)


def test_band_edges_vary_monotonically_with_speed():
    """The grid argument of dsvib.design.evaluate: over the window the edges move
    monotonically with speed (forward up, backward down or flat), so a coarse grid decides
    like a dense one."""
    spec = load_design("full-scale-29-33hz")
    d = Design(0.2123, 0.095, 0.2435, 3.104, "steel")
    cell = build_cell(spec, d)
    rpms = np.linspace(60.0, 180.0, 33)
    for whirl in ("forward", "backward"):
        edges = np.array(
            [
                stop_bands(cell, rpm=r, fmax_hz=40.0, families="lateral")
                .select("lateral", whirl)
                .edges_hz[0]
                for r in rpms
            ]
        )
        for k in range(2):
            steps = np.diff(edges[:, k])
            assert np.all(steps >= -1e-6) or np.all(steps <= 1e-6), (whirl, k)
    coarse = evaluate(spec, d, rpm_points=5)
    dense = evaluate(spec, d, grid=rpm_grid(spec, 33))
    default = evaluate(spec, d)  # 3 speeds: a band target
    assert default.feasible == dense.feasible
    assert dense.score == pytest.approx(default.score, abs=0.01)
    assert coarse.feasible == dense.feasible
    assert dense.score == pytest.approx(coarse.score, abs=0.01)


def test_optimiser_is_deterministic_for_a_seed():
    a = optimise("lab-15-46hz", seed=7, maxiter=3, popsize=4, rpm_points=2, polish_iter=0)
    b = optimise("lab-15-46hz", seed=7, maxiter=3, popsize=4, rpm_points=2, polish_iter=0)
    assert a.to_dict() == b.to_dict()
    c = optimise("lab-15-46hz", seed=8, maxiter=3, popsize=4, rpm_points=2, polish_iter=0)
    assert c.design != a.design


def test_result_outputs():
    spec = load_design("full-scale-29-33hz")
    result = optimise(spec, seed=1, maxiter=2, popsize=4, rpm_points=2, polish_iter=0)
    doc = result.to_dict()
    assert list(doc) == [
        "feasible",
        "reason",
        "design",
        "added_mass_kg_per_m",
        "worst_attenuation_db_per_cell",
        "stop_bands",
        "pareto",
    ]
    assert list(doc["design"]) == [
        "insert_outer_diameter",
        "insert_inner_diameter",
        "insert_length",
        "cell_length",
        "insert_material",
    ]
    assert set(doc["stop_bands"][0]) == {"family", "whirl", "rpm", "lower_hz", "upper_hz"}
    for p in doc["pareto"]:
        assert list(p) == ["added_mass_kg_per_m", "worst_attenuation_db_per_cell", "design"]
    masses = [p["added_mass_kg_per_m"] for p in doc["pareto"]]
    atts = [p["worst_attenuation_db_per_cell"] for p in doc["pareto"]]
    assert masses == sorted(masses) and atts == sorted(atts)  # a front: more mass, more dB
    fig = result.plot()
    assert "insert" in fig.data[0].text[0] if fig.data[0].text else True
    assert fig.layout.template == pio.templates[TEMPLATE]  # the book's template
    assert "Pareto front" in result.table()


def test_what_blocking_the_full_scale_orders_would_take():
    """Outside any real hole: with huge tungsten inserts (3 m OD, 2.9 m long, every 7 m:
    about 53 t per metre of string) one stop band spans 2-9 Hz and blocks the 2x and 3x
    orders over 60-180 rpm; the 1x order (1-3 Hz) is not blocked even by 5 m inserts (146 t
    per metre), whose band still starts near 1.5 Hz."""
    text = (
        open_preset("full-scale-orders")
        .replace("insert_outer_diameter = [0.13, 0.2159]", "insert_outer_diameter = [0.13, 5.0]")
        .replace("insert_length = [0.1, 2.0]", "insert_length = [0.1, 2.9]")
    )
    huge = Design(3.0, 0.095, 2.9, 7.0, "tungsten")
    two_three = loads(text.replace("orders = [1, 2, 3]", "orders = [2, 3]"))
    ev = evaluate(two_three, huge, rpm_points=5)
    assert ev.score > 0.0  # covered at every speed
    assert ev.added_mass_kg_per_m == pytest.approx(52640, rel=1e-3)
    first = loads(text.replace("orders = [1, 2, 3]", "orders = [1]"))
    for d in (huge, Design(5.0, 0.095, 2.9, 7.0, "tungsten")):
        assert evaluate(first, d, rpm_points=5).score < 0.0


def open_preset(name: str) -> str:
    from importlib import resources

    return resources.files("dsvib.design").joinpath("presets", f"{name}.toml").read_text()


@pytest.mark.skipif(not kernel.batch_supported(), reason="needs the exact kernel's batches")
@pytest.mark.parametrize("name", ["lab-15-46hz", "full-scale-29-33hz"])
def test_batched_evaluation_agrees_with_cell_by_cell(name):
    """The optimiser's batched, clipped evaluation decides like the cell-by-cell path (one
    cell, family and speed at a time, true upper edges), and a design alone like the same
    design inside a batch."""
    spec = load_design(name)
    rng = np.random.default_rng(4)
    lo = np.array([spec.bounds[v][0] for v in VARIABLES])
    hi = np.array([spec.bounds[v][1] for v in VARIABLES])
    designs = [Design(*(lo + u * (hi - lo)), spec.insert_materials[0]) for u in rng.random((6, 4))]
    designs.append(LAB_INSERT if name.startswith("lab") else FULL_SCALE)
    grid = rpm_grid(spec)
    batched = evaluate_many(spec, designs)
    for d, b in zip(designs, batched, strict=True):
        ref = _evaluate_fe(spec, d, grid)
        assert b.feasible == ref.feasible
        assert b.score == pytest.approx(ref.score, rel=1e-6, abs=1e-6)
        assert b.target_scores == pytest.approx(ref.target_scores, rel=1e-6, abs=1e-6)
        alone = evaluate(spec, d)
        assert alone.score == pytest.approx(b.score, rel=1e-8, abs=1e-8)
        # evaluate() lists the bands starting below the top target with their true edges
        fmax = spec.fmax_hz()
        true = [(s["lower_hz"], s["upper_hz"]) for s in alone.stop_bands]
        assert all(lo_ < fmax for lo_, _ in true)
        listed = [(s["lower_hz"], s["upper_hz"]) for s in ref.stop_bands]
        assert np.allclose(sorted(true), sorted(listed), rtol=1e-6)
