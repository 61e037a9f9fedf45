"""The TOML model file: loading, writing, round trips and every kind of mistake."""

from __future__ import annotations

import dataclasses
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import dsvib
from dsvib.design import loads as load_design_text
from dsvib.io import (
    Cell,
    ModelFile,
    ModelFileError,
    dump,
    dumps,
    from_dict,
    list_presets,
    load_model,
    loads,
    to_dict,
    toml_dumps,
)
from dsvib.io import preset_files as presets_module

BASE = """
name = "test string"
description = "a pipe over a collar"
dofs = "all"
rpm = 60.0

[material]
youngs_modulus = 210e9
density = 7850.0
shear_modulus = 76.923e9

[materials.collar]
youngs_modulus = 200e9
density = 7800.0
poisson = 0.29

[[segment]]
label = "pipe"
length = 100.0
outer_diameter = 0.127
inner_diameter = 0.095
elements = 10

[[segment]]
label = "collar"
length = 20.0
outer_diameter = 0.2
inner_diameter = 0.07
elements = 4
material = "collar"

[[support]]
at = "top"
fix = "clamped"

[[support]]
at = 110.0
fix = ["v", "w"]

[gravity]
g = 9.81
neutral_point = 115.0
"""


def steel():
    return dsvib.Material(210e9, 7850.0, shear_modulus=76.923e9)


# --------------------------------------------------------------------------- loading
def test_base_file_builds_the_expected_string():
    mf = loads(BASE)
    collar = dsvib.Material(200e9, 7800.0, poisson=0.29, name="collar")
    expected = dsvib.DrillString(
        (
            dsvib.Segment.tube(100.0, 0.127, 0.095, steel(), 10, "pipe"),
            dsvib.Segment.tube(20.0, 0.2, 0.07, collar, 4, "collar"),
        ),
        supports=(dsvib.Support(0.0, "clamped"), dsvib.Support(110.0, "pinned")),
        gravity=dsvib.Gravity(9.81, neutral_point=115.0),
        name="test string",
    )
    assert mf.string == expected
    assert mf.name == "test string"
    assert mf.description == "a pipe over a collar"
    assert mf.rpm == 60.0
    assert mf.cells == ()
    assert not mf.is_periodic
    assert mf.string.metadata["description"] == "a pipe over a collar"
    assert mf.string.segments[1].material.shear_modulus == pytest.approx(200e9 / 2.58)


def test_model_file_is_frozen_and_raw_is_a_copy():
    data = tomllib.loads(BASE)
    mf = from_dict(data)
    with pytest.raises(dataclasses.FrozenInstanceError):
        mf.rpm = 1.0
    data["rpm"] = 5.0
    assert mf.raw["rpm"] == 60.0
    assert "pipe" in repr(loads(BASE).string.segments[0])
    assert "elements=14" in repr(loads(BASE))


def test_defaults_when_optional_keys_are_missing():
    mf = loads(
        "[material]\nyoungs_modulus = 1e9\ndensity = 1000\n"
        "[[segment]]\nlength = 1\nouter_diameter = 0.01\nelements = 2\n"
    )
    s = mf.string
    assert (mf.rpm, mf.name, mf.description) == (0.0, "string", "")
    assert s.dof_set == "all" and s.gravity is None and s.rotary_inertia is True
    assert s.uniform_tension == 0.0 and s.supports == ()
    assert s.segments[0].section.inner_diameter == 0.0  # solid
    assert s.segments[0].material.poisson == 0.3


def test_top_level_options_springs_masses_and_rectangle():
    text = """
dofs = "planar"
uniform_tension = 1500.0
rotary_inertia = false
[material]
youngs_modulus = 175.6e9
density = 8000
poisson = 0.3
[[segment]]
length = 2.0
width = 0.1
thickness = 0.001
elements = 4
[[spring]]
at = "bottom"
dofs = ["w"]
stiffness = 50.0
[[mass]]
at = 1.0
mass = 0.2
diametral_inertia = 1e-4
polar_inertia = 2e-4
[gravity]
weight_on_bit = 3.0
"""
    s = loads(text).string
    assert s.dof_set == "planar" and s.uniform_tension == 1500.0 and not s.rotary_inertia
    assert s.segments[0].section == dsvib.Section.rectangle(0.1, 0.001)
    assert s.springs == (dsvib.Spring(2.0, ("w",), 50.0),)
    assert s.masses == (dsvib.PointMass(1.0, 0.2, 1e-4, 2e-4),)
    assert s.gravity == dsvib.Gravity(9.81, weight_on_bit=3.0)


CELL_FILE = """
[material]
youngs_modulus = 193e9
density = 8000
shear_modulus = 77.2e9

[[segment]]
order = 3
label = "tail"
length = 0.1
outer_diameter = 0.003
elements = 3

[[cell]]
order = 2
repeat = 3
label = "periodic"
  [[cell.segment]]
  label = "shaft"
  length = 0.3
  outer_diameter = 0.003
  elements = 6
  [[cell.segment]]
  label = "insert"
  length = 0.01
  outer_diameter = 0.05
  elements = 2

[[segment]]
order = 1
label = "head"
length = 0.2
outer_diameter = 0.004
elements = 2

[[support]]
at = 0.2
fix = "pinned"
"""


def test_cells_and_segments_are_placed_by_order():
    mf = loads(CELL_FILE)
    labels = [s.label for s in mf.string.segments]
    assert labels == ["head"] + ["shaft", "insert"] * 3 + ["tail"]
    assert len(mf.cells) == 1
    cell = mf.cells[0]
    assert isinstance(cell, Cell)
    assert cell.repeat == 3 and cell.label == "periodic"
    assert [s.label for s in cell.segments] == ["shaft", "insert"]
    assert cell.start == pytest.approx(0.2)
    assert cell.length == pytest.approx(0.31)
    assert cell.elements == 8
    assert cell.end == pytest.approx(0.2 + 0.93)
    assert mf.unit_cell == cell.segments
    assert mf.is_periodic
    assert [type(p).__name__ for p in mf.parts] == ["Segment", "Cell", "Segment"]
    assert mf.string.n_elements == 2 + 3 * 8 + 3
    assert mf.string.length == pytest.approx(0.2 + 0.93 + 0.1)


def test_order_not_needed_with_cells_only():
    text = """
[material]
youngs_modulus = 193e9
density = 8000
[[cell]]
repeat = 2
  [[cell.segment]]
  length = 0.3
  outer_diameter = 0.003
  elements = 6
[[cell]]
repeat = 3
  [[cell.segment]]
  length = 0.1
  outer_diameter = 0.05
  elements = 1
"""
    mf = loads(text)
    assert [c.repeat for c in mf.cells] == [2, 3]
    assert [c.start for c in mf.cells] == [0.0, pytest.approx(0.6)]
    assert mf.string.n_elements == 15


def test_unit_cell_of_plain_string_is_an_error():
    with pytest.raises(ModelFileError, match="no \\[\\[cell\\]\\]"):
        _ = loads(BASE).unit_cell


# --------------------------------------------------------------------------- files
def test_load_model_from_path_and_str(tmp_path):
    path = tmp_path / "my-string.toml"
    path.write_text(BASE.replace('name = "test string"\n', ""))
    for arg in (path, str(path)):
        mf = load_model(arg)
        assert mf.name == "my-string"  # the file stem when the file has no name
        assert mf.source == str(path)
    assert load_model(mf) is mf


def test_load_model_missing_file_and_unknown_preset(tmp_path):
    with pytest.raises(ModelFileError, match="no such file"):
        load_model(tmp_path / "absent.toml")
    with pytest.raises(ModelFileError, match="did you mean 'spinning-shaft-2.17'"):
        load_model("spinning-shaft-2.71")
    with pytest.raises(ModelFileError, match="neither a file nor a preset.*presets: "):
        load_model("zzzz")
    with pytest.raises(TypeError, match="path_or_name"):
        load_model(3.5)


def test_preset_names_with_toml_suffix_and_errors_name_the_preset():
    assert load_model("spinning-shaft-2.17.toml").name == "spinning-shaft-2.17"
    assert load_model("spinning-shaft-2.17").source == "preset:spinning-shaft-2.17"


def test_presets_are_discovered_by_file_stem(tmp_path, monkeypatch):
    (tmp_path / "lab-rig-extra.toml").write_text(
        "[material]\nyoungs_modulus = 1e9\ndensity = 1000\n"
        "[[segment]]\nlength = 1\nouter_diameter = 0.01\nelements = 2\n"
    )
    (tmp_path / "notes.txt").write_text("not a preset")
    monkeypatch.setattr(presets_module, "_directory", lambda: tmp_path)
    assert list_presets() == ("lab-rig-extra",)
    assert load_model("lab-rig-extra").name == "lab-rig-extra"


def test_toml_syntax_error_is_a_model_file_error(tmp_path):
    path = tmp_path / "broken.toml"
    path.write_text("[material\nyoungs_modulus = 1")
    with pytest.raises(ModelFileError, match="broken.toml: not valid TOML") as info:
        load_model(path)
    assert isinstance(info.value, ValueError)
    assert info.value.source == str(path)


def test_undecodable_file(tmp_path):
    path = tmp_path / "binary.toml"
    path.write_bytes(b"\xff\xfe\x00name")
    with pytest.raises(ModelFileError, match="cannot read"):
        load_model(path)


# --------------------------------------------------------------------------- mistakes
def _replace(old: str, new: str) -> str:
    assert old in BASE, old
    return BASE.replace(old, new, 1)


MISTAKES = [
    # (text, key, fragments of the message)
    (
        _replace("length = 100.0", 'length = "100"'),
        "segment[0].length",
        ["a number > 0 in m", "string"],
    ),
    (_replace("length = 100.0", "length = -1.0"), "segment[0].length", ["a number > 0"]),
    (_replace("length = 100.0", "length = true"), "segment[0].length", ["boolean"]),
    (_replace("length = 100.0", "length = inf"), "segment[0].length", ["a number > 0"]),
    (_replace("elements = 10", "elements = 0"), "segment[0].elements", ["an integer >= 1"]),
    (_replace("elements = 10", "elements = 2.5"), "segment[0].elements", ["an integer >= 1"]),
    (_replace("elements = 10\n", ""), "segment[0].elements", ["missing", "an integer >= 1"]),
    (
        _replace("outer_diameter = 0.127", "outer_diamter = 0.127"),
        "segment[0].outer_diamter",
        ["unknown key", "did you mean 'outer_diameter'", "allowed keys in [[segment]]"],
    ),
    (
        _replace("outer_diameter = 0.127\n", ""),
        "segment[0].outer_diameter",
        ["missing", "width and thickness"],
    ),
    (
        _replace("inner_diameter = 0.095", "inner_diameter = 0.127"),
        "segment[0].inner_diameter",
        ["smaller than outer_diameter", "[0, 0.127)"],
    ),
    (
        _replace("inner_diameter = 0.095", "inner_diameter = 0.2"),
        "segment[0].inner_diameter",
        ["smaller than outer_diameter"],
    ),
    (
        _replace("inner_diameter = 0.095", "width = 0.1"),
        "segment[0]",
        ["mixes outer_diameter with width"],
    ),
    (
        _replace("outer_diameter = 0.127\ninner_diameter = 0.095", "width = 0.1"),
        "segment[0].thickness",
        ["missing", "rectangular"],
    ),
    (
        _replace('material = "collar"', 'material = "colar"'),
        "segment[1].material",
        ["unknown material 'colar'", "did you mean 'collar'", "allowed: 'collar'"],
    ),
    (_replace("youngs_modulus = 210e9\n", ""), "material.youngs_modulus", ["missing", "in Pa"]),
    (_replace("youngs_modulus = 210e9", "youngs_modulus = 0"), "material.youngs_modulus", ["> 0"]),
    (
        _replace("shear_modulus = 76.923e9", "shear_modulus = 76.923e9\npoisson = 0.3"),
        "material",
        ["shear_modulus or poisson, not both"],
    ),
    (_replace("poisson = 0.29", "poisson = 0.6"), "materials.collar.poisson", ["(-1, 0.5)"]),
    (
        _replace("density = 7800.0", "densty = 7800.0"),
        "materials.collar.densty",
        ["did you mean 'density'"],
    ),
    (
        _replace("[materials.collar]", "[materials]\ncollar = 3\n[materials.other]"),
        "materials.collar",
        ["must be a table"],
    ),
    (
        _replace('fix = "clamped"', 'fix = "clamp"'),
        "support[0].fix",
        ["unknown support 'clamp'", "'clamped', 'pinned', 'free'"],
    ),
    (
        _replace('fix = ["v", "w"]', 'fix = ["v", "q"]'),
        "support[1].fix",
        ["unknown DOF name 'q'", "u, v, w, theta_x, theta_y, theta_z"],
    ),
    (_replace('fix = ["v", "w"]', "fix = 3"), "support[1].fix", ["a support or DOF name"]),
    (_replace('fix = ["v", "w"]', "fix = []"), "support[1].fix", ["a support or DOF name"]),
    (_replace("at = 110.0", "at = 130.0"), "support[1].at", ["must be in [0, 120] m"]),
    (
        _replace("at = 110.0", "at = 104.0"),
        "support[1].at",
        ["not at a node", "nearest nodes are at 100 m and 105 m"],
    ),
    (_replace("at = 110.0", "at = -1.0"), "support[1].at", ["a number >= 0"]),
    (_replace('at = "top"', 'at = "middle"'), "support[0].at", ['"top" or "bottom"']),
    (_replace("at = 110.0\n", ""), "support[1].at", ["missing"]),
    (
        _replace('dofs = "all"', 'dofs = "lateal"'),
        "dofs",
        ["one of 'all', 'lateral', 'planar'", "did you mean 'lateral'"],
    ),
    (_replace("rpm = 60.0", 'rpm = "fast"'), "rpm", ["a finite number in rev/min"]),
    (_replace('name = "test string"', "name = 3"), "name", ["a string"]),
    (
        _replace('dofs = "all"', 'dofs = "all"\nrotary_inertia = "yes"'),
        "rotary_inertia",
        ["true or false"],
    ),
    (
        _replace('dofs = "all"', 'dofs = "all"\nsegments = 3'),
        "segments",
        ["unknown key", "did you mean 'segment'"],
    ),
    (
        _replace("neutral_point = 115.0", "neutral_point = 115.0\nweight_on_bit = 1e4"),
        "gravity",
        ["at most one of neutral_point and weight_on_bit, not both"],
    ),
    (
        _replace("neutral_point = 115.0", 'weight_on_bit = 1e4\ncompression = "dissertation"'),
        "gravity.weight_on_bit",
        ["give neutral_point instead"],
    ),
    (
        _replace("neutral_point = 115.0", "neutral_point = 130.0"),
        "gravity.neutral_point",
        ["[0, 120] m"],
    ),
    (
        _replace("neutral_point = 115.0", 'compression = "soft"'),
        "gravity.compression",
        ["one of 'physical', 'dissertation'"],
    ),
    (
        _replace("g = 9.81", "gee = 9.81"),
        "gravity.gee",
        ["unknown key", "allowed keys in [gravity]"],
    ),
    (
        _replace('dofs = "all"', 'dofs = "all"\ngravity = 9.81').split("[gravity]")[0],
        "gravity",
        ["must be a table"],
    ),
    # a key written after [[support]] belongs to that support, as TOML says
    (
        _replace("[gravity]\ng = 9.81\nneutral_point = 115.0\n", "gravity = 9.81\n"),
        "support[1].gravity",
        ["unknown key", "allowed keys in [[support]]: at, fix, label"],
    ),
]


@pytest.mark.parametrize(("text", "key", "fragments"), MISTAKES, ids=[m[1] for m in MISTAKES])
def test_every_mistake_names_its_key_and_the_allowed_values(text, key, fragments):
    with pytest.raises(ModelFileError) as info:
        loads(text, source="bad.toml")
    err = info.value
    assert isinstance(err, ValueError)
    assert err.key == key
    assert err.source == "bad.toml"
    assert str(err).startswith(f"bad.toml: {key}: ")
    for fragment in fragments:
        assert fragment in str(err)


MINIMAL = "[material]\nyoungs_modulus = 1e9\ndensity = 1000\n"
SEG = "[[segment]]\nlength = 1\nouter_diameter = 0.01\nelements = 2\n"
CELL = "[[cell]]\nrepeat = 2\n[[cell.segment]]\nlength = 1\nouter_diameter = 0.01\nelements = 2\n"


@pytest.mark.parametrize(
    ("text", "key", "fragment"),
    [
        (MINIMAL, "segment", "at least one [[segment]] or [[cell]]"),
        (SEG, "segment[0].material", "no default [material]"),
        (MINIMAL + SEG + CELL, "order", "give every [[segment]] and [[cell]] an integer `order`"),
        (
            MINIMAL + SEG.replace("elements", "order = 1\nelements") + CELL,
            "cell[0].order",
            "all of them need one",
        ),
        (
            MINIMAL
            + SEG.replace("elements", "order = 1\nelements")
            + CELL.replace("repeat = 2", "repeat = 2\norder = 1"),
            "cell[0].order",
            "also the order of segment[0]",
        ),
        (MINIMAL + CELL.replace("repeat = 2", "repeat = 0"), "cell[0].repeat", "an integer >= 1"),
        (MINIMAL + "[[cell]]\nrepeat = 2\n", "cell[0].segment", "missing"),
        (MINIMAL + "[[cell]]\nrepeat = 2\nsegment = []\n", "cell[0].segment", "at least one"),
        (
            MINIMAL + CELL.replace("elements = 2", "elements = 2\norder = 4"),
            "cell[0].segment[0].order",
            "unknown key",
        ),
        ("segment = 3\n" + MINIMAL, "segment", "an array of tables"),
        (
            MINIMAL + SEG + "[[spring]]\nat = 0.5\ndofs = 'v'\nstiffness = -1.0\n",
            "spring[0].stiffness",
            "a number >= 0",
        ),
        (
            MINIMAL + SEG + "[[spring]]\nat = 0.25\ndofs = 'v'\nstiffness = 1.0\n",
            "spring[0].at",
            "not at a node",
        ),
        (
            MINIMAL + SEG + "[[spring]]\nat = 0.5\ndofs = ['v', 'x']\nstiffness = 1.0\n",
            "spring[0].dofs",
            "unknown DOF name 'x'",
        ),
        (MINIMAL + SEG + "[[mass]]\nat = 1.5\nmass = 1.0\n", "mass[0].at", "must be in [0, 1] m"),
        (
            MINIMAL + SEG + "[[mass]]\nat = 0.5\nmass = 1.0\nspin = 2\n",
            "mass[0].spin",
            "unknown key",
        ),
    ],
)
def test_structural_mistakes(text, key, fragment):
    with pytest.raises(ModelFileError) as info:
        loads(text)
    assert info.value.key == key
    assert fragment in str(info.value)


def test_loads_refuses_non_text():
    with pytest.raises(TypeError, match="text must be a str"):
        loads(b"[material]")


# --------------------------------------------------------------------------- writing
def _same_model(a: ModelFile, b: ModelFile) -> None:
    assert a.string == b.string
    assert a.cells == b.cells
    assert a.rpm == b.rpm and a.name == b.name and a.description == b.description
    assert [type(p) for p in a.parts] == [type(p) for p in b.parts]


@pytest.mark.parametrize("name", list_presets())
def test_every_preset_round_trips_through_the_writer(name):
    mf = load_model(name)
    again = loads(dumps(mf))
    _same_model(mf, again)


@pytest.mark.parametrize("text", [BASE, CELL_FILE])
def test_text_round_trip_and_idempotent_writer(text):
    mf = loads(text)
    out = dumps(mf)
    again = loads(out)
    _same_model(mf, again)
    assert dumps(again) == out  # the canonical form is a fixed point


def test_mixed_files_are_written_with_order():
    out = dumps(loads(CELL_FILE))
    doc = tomllib.loads(out)
    assert [s["order"] for s in doc["segment"]] == [1, 3]
    assert doc["cell"][0]["order"] == 2
    assert "order" not in doc["cell"][0]["segment"][0]


def test_drill_string_round_trip_with_every_feature(tmp_path):
    collar = dsvib.Material(200e9, 7800.0, shear_modulus=80e9, name="collar steel")
    strip = dsvib.Material(175.6e9, 8000.0, poisson=0.3, name="collar steel")  # same name
    s = dsvib.DrillString(
        (
            dsvib.Segment.tube(10.0, 0.127, 0.095, steel(), 5, 'pipe "A"'),
            dsvib.Segment.tube(4.0, 0.2, 0.0, collar, 2, "collar"),
            dsvib.Segment(1.0, dsvib.Section.rectangle(0.1, 0.002), strip, 2, "strip"),
        ),
        supports=(dsvib.Support(0.0, "clamped"), dsvib.Support(14.0, ["v", "theta_x"])),
        gravity=dsvib.Gravity(9.8, weight_on_bit=100.0),
        dof_set="all",
        uniform_tension=-50.0,
        springs=(dsvib.Spring(12.0, ("v", "w"), 1e5),),
        masses=(dsvib.PointMass(15.0, 3.0, 0.1, 0.2),),
        rotary_inertia=False,
        name="every feature",
    )
    path = dump(s, tmp_path / "s.toml", rpm=120.0, description="line one\nline two")
    mf = load_model(path)
    assert mf.rpm == 120.0 and mf.description == "line one\nline two"
    got = mf.string
    assert got.segments[:2] == s.segments[:2]
    rect = got.segments[2].section
    for attr in ("area", "second_moment_y", "second_moment_z", "torsion_constant"):
        assert getattr(rect, attr) == pytest.approx(getattr(s.segments[2].section, attr), rel=1e-12)
    assert got.segments[2].material == strip
    assert got.with_(segments=s.segments) == s
    doc = tomllib.loads(path.read_text())
    assert set(doc["materials"]) == {"collar_steel", "collar_steel_2"}
    assert doc["support"][0]["fix"] == "clamped"
    assert doc["support"][1]["fix"] == ["v", "theta_x"]


def test_writer_refuses_sections_it_cannot_describe():
    odd = dsvib.Section(1e-3, 2e-7, 3e-7, 1e-7)
    s = dsvib.DrillString((dsvib.Segment(1.0, odd, steel(), 1),))
    with pytest.raises(ValueError, match="only round"):
        dumps(s)
    with pytest.raises(TypeError, match="ModelFile or a DrillString"):
        to_dict("not a model")
    with pytest.raises(TypeError, match="overrides"):
        dumps({"a": 1}, rpm=3)


def test_model_frequencies_survive_a_round_trip():
    mf = load_model("spinning-shaft-2.17")
    again = loads(dumps(mf))
    f1 = dsvib.modal_analysis(mf.string, rpm=mf.rpm, count=4).frequencies_hz
    f2 = dsvib.modal_analysis(again.string, rpm=again.rpm, count=4).frequencies_hz
    np.testing.assert_array_equal(f1, f2)


# --------------------------------------------------------------------------- the TOML writer
_keys = st.text(
    alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",)), min_size=1, max_size=8
)
_scalars = (
    st.booleans()
    | st.integers(min_value=-(2**63), max_value=2**63 - 1)
    | st.floats(allow_nan=False, allow_infinity=False)
    | st.text(alphabet=st.characters(codec="utf-8", exclude_categories=("Cs",)), max_size=20)
)
_values = st.recursive(
    _scalars | st.lists(_scalars, max_size=4),
    lambda inner: (
        st.dictionaries(_keys, inner, max_size=4)
        | st.lists(st.dictionaries(_keys, inner, min_size=1, max_size=3), min_size=1, max_size=3)
    ),
    max_leaves=12,
)


@settings(max_examples=200, deadline=None)
@given(st.dictionaries(_keys, _values, max_size=5))
def test_toml_writer_round_trips_arbitrary_documents(doc):
    assert tomllib.loads(toml_dumps(doc)) == doc


def test_toml_writer_escapes_and_refuses():
    # a key ending in a newline must be quoted ("$" in a regex would accept it as bare)
    assert tomllib.loads(toml_dumps({"k\n": {"x\n": [{"y": 1}]}})) == {"k\n": {"x\n": [{"y": 1}]}}
    doc = {"a b": 'quote " backslash \\ tab \t del \x7f nul \x00 é', "x": [1.5, -0.0, 1e300]}
    assert tomllib.loads(toml_dumps(doc)) == doc
    with pytest.raises(ValueError, match="non-finite"):
        toml_dumps({"x": float("nan")})
    with pytest.raises(TypeError, match="cannot write"):
        toml_dumps({"x": object()})
    with pytest.raises(TypeError, match="must be a dict"):
        toml_dumps([1])
    assert toml_dumps({"x": np.float64(2.5), "n": np.int64(3)}) == "x = 2.5\nn = 3\n"


def test_book_example_files_load():
    """The examples of book/model-file.md are valid model files."""
    page = Path(__file__).resolve().parents[1] / "book" / "model-file.md"
    if not page.exists():
        pytest.skip("book/model-file.md not written yet")
    text = page.read_text()
    blocks = [b.split("```", 1)[0] for b in text.split("```toml\n")[1:]]
    assert len(blocks) >= 3
    for block in blocks:
        if "# not a complete file" in block:
            continue
        if re.search(r"^\[design\]", block, flags=re.M):
            # the page's "Design files" section: read by the design loader, not as a string model
            load_design_text(block, source="book/model-file.md")
        else:
            loads(block, source="book/model-file.md")


def test_book_first_example_prints_the_frequencies_the_page_quotes():
    """book/model-file.md: "dsvib modes on this file prints 1.96, 12.28, 34.39, ... Hz"."""
    page = Path(__file__).resolve().parents[1] / "book" / "model-file.md"
    first = page.read_text().split("```toml\n")[1].split("```", 1)[0]
    quoted = re.search(r"prints the natural frequencies ([\d., ]+)\.\.\. Hz", page.read_text())
    assert quoted, "the page no longer quotes the frequencies of its first file"
    expected = [s.strip() for s in quoted.group(1).split(",") if s.strip()]
    string = loads(first, source="book/model-file.md").string
    modes = dsvib.modal_analysis(string, count=len(expected))
    assert [f"{f:.2f}" for f in modes.frequencies_hz] == expected
    # "its third entry, printed as 34.39 Hz, is the one entry ... dsvib misses by more than the
    # printed rounding, by less than a thousandth of a hertz"
    from dsvib.dissertation.chapter2 import table_2_12

    missed = [r for r in table_2_12() if r.case != "exact" and not r.agrees(0.0)]
    assert [(r.case, r.mode, r.dissertation) for r in missed] == [("n = 14", "3", 34.39)]
    assert 0.0 < abs(missed[0].dsvib - missed[0].dissertation) - missed[0].rounding < 0.001
