"""Bad input to the exact kernel, the explorer, drill pipe, the depth map, fluid, well and mud.

The companion of ``tests/test_catalogue.py`` for the newer public functions: one case per
finding of the bad-input audit. Each case asserts the exception type and that the message
names the parameter (and, where there is one, the allowed range). Every call fails in its
argument checks, before any search, so the whole file runs in a few seconds.
"""

from __future__ import annotations

import numpy as np
import pytest

from dsvib.analysis.stability import ResultError
from dsvib.design import Design as Candidate
from dsvib.design import load_design
from dsvib.design.depthmap import depth_map, string_at_depth
from dsvib.design.drillpipe import DrillPipe, joint_cell
from dsvib.dissertation.chapter3 import lab_cell
from dsvib.dissertation.chapter3_full_scale import full_scale_cell
from dsvib.explore import Design, explore, sweep_figure
from dsvib.explore.figures import figure_dict
from dsvib.explore.string_frf import exact_string_frf
from dsvib.fluid import (
    Fluid,
    added_mass_coefficient,
    buoyancy_factor,
    buoyant_weight_per_length,
    lateral_added_mass_per_length,
)
from dsvib.materials import STEEL
from dsvib.mud import bands_against_mud
from dsvib.periodic import stop_bands as any_stop_bands
from dsvib.periodic.exact import (
    SegmentArrays,
    SegmentWaves,
    all_band_edges_hz,
    attenuation,
    batch_band_edges_hz,
    complex_band_structure,
    stop_bands,
)
from dsvib.periodic.exact.receptance import chain_receptance, segment_dynamic_stiffness
from dsvib.sections import Section
from dsvib.well import Stabilizer, neutral_point, stabilizer_constraints

NAN = float("nan")
SEC = Section.hollow_circle(0.127, 0.095)


def _cell():
    return lab_cell()


def _arrays():
    return SegmentArrays.of([lab_cell()])


def _fields(**changes):
    a = _arrays()
    kw = {f: getattr(a, f) for f in a.__dataclass_fields__}
    kw.update(changes)
    return kw


def _pipe_insert(**changes):
    kw = dict(
        cell_length=3.0,
        pipe_outer_diameter=0.127,
        pipe_inner_diameter=0.095,
        pipe_material=STEEL,
        insert_length=0.25,
        insert_outer_diameter=0.2,
        insert_inner_diameter=0.095,
        insert_material=STEEL,
    )
    kw.update(changes)
    return SegmentArrays.pipe_with_insert(**kw)


def _waves(timoshenko=False):
    return SegmentWaves.of(lab_cell().segments[0], "timoshenko" if timoshenko else "rayleigh")


def _chain(**changes):
    seg, ins = _waves(), SegmentWaves.of(lab_cell().segments[1])
    kw = dict(
        sections=[[((seg,), 1)], [((seg, ins), 3)], [((seg,), 1)]],
        family="lateral",
        hz=[10.0, 20.0],
        force_node=3,
        response_node=1,
        fixed={0: (0, 1), 2: (0,)},
    )
    kw.update(changes)
    return chain_receptance(**kw)


def _pipe(**changes):
    kw = dict(
        name="x",
        outer_diameter=0.127,
        inner_diameter=0.108,
        tool_joint_outer_diameter=0.168,
        tool_joint_inner_diameter=0.083,
        tool_joint_length=0.53,
        nominal_weight_lb_per_ft=19.5,
        grade="S-135",
        connection="NC50",
    )
    kw.update(changes)
    return DrillPipe(**kw)


SPEC = "full-scale-29-33hz"


def _depth_map(design=None, **kw):
    spec = load_design(SPEC)
    design = Candidate(0.2, 0.095, 0.25, 3.333) if design is None else design
    return depth_map(spec, design, **{"depths": [400.0], **kw})


def _ui_set(**values):
    from dsvib.explore import ExplorerUI

    ui = ExplorerUI(Design.lab(), kl_points=5, hz_points=20)
    return ui.set(**values)


# (id, call, exception type, fragments the message must hold)
CASES = [
    # ---- exact kernel: speeds beyond what the kernel can resolve (ResultError names rpm)
    ("edges rpm huge", lambda: all_band_edges_hz(_cell(), 1e30, fmax_hz=100), ResultError,
     ["rpm", "must be <="]),
    ("stop_bands rpm huge", lambda: any_stop_bands(_cell(), 1e30, 100, method="exact"),
     ResultError, ["rpm", "must be <="]),
    ("cbs rpm huge", lambda: complex_band_structure(_cell(), [10.0], 1e30), ResultError,
     ["rpm", "must be <="]),
    ("batch rpm huge", lambda: batch_band_edges_hz(_arrays(), [0.0, 1e30], fmax_hz=100),
     ResultError, ["rpm", "must be <="]),
    ("chain rpm huge", lambda: _chain(rpm=1e30), ResultError, ["rpm", "must be <="]),
    ("explore rpm huge", lambda: explore(Design.lab(rpm=1e30)), ResultError,
     ["rpm", "must be <="]),
    # ---- exact kernel: Timoshenko above the shear cut-off names fmax_hz / hz and the limit
    ("timoshenko fmax", lambda: stop_bands(_cell(), fmax_hz=2e6, beam="timoshenko"),
     ValueError, ["fmax_hz", "cut-off (", "Hz"]),
    ("timoshenko hz", lambda: attenuation(_cell(), [2e6], beam="timoshenko"), ValueError,
     ["hz", "cut-off ("]),
    # ---- frequencies below what the kernel resolves, results that would be NaN
    ("attenuation hz tiny", lambda: attenuation(_cell(), [1e-5]), ResultError,
     ["hz must be 0 or >=", "Hz"]),
    ("cbs hz tiny", lambda: complex_band_structure(_cell(), [0.0, 1e-5]), ResultError,
     ["hz must be 0 or >=", "Hz"]),
    ("attenuation hz huge", lambda: attenuation(full_scale_cell(), [1e50]), ValueError,
     ["hz must be below about", "Hz"]),
    ("cbs hz huge", lambda: complex_band_structure(_cell(), [1e30]), ValueError,
     ["hz must be below about", "Hz"]),
    ("stop_bands fmax huge", lambda: stop_bands(_cell(), fmax_hz=1e40), ValueError,
     ["fmax_hz must be below about", "Hz"]),
    ("compiled edges fmax huge", lambda: all_band_edges_hz(full_scale_cell(), fmax_hz=1e40),
     ValueError, ["fmax_hz must be below about", "Hz"]),
    ("edges fmax tiny", lambda: all_band_edges_hz(_cell(), fmax_hz=1e-300), ValueError,
     ["fmax_hz must be >=", "Hz"]),
    ("compiled edges fmax tiny", lambda: all_band_edges_hz(full_scale_cell(), fmax_hz=1e-300),
     ValueError, ["fmax_hz must be >=", "Hz"]),
    ("stop_bands fmax tiny", lambda: stop_bands(_cell(), fmax_hz=1e-300), ValueError,
     ["fmax_hz must be >=", "Hz"]),
    ("batch fmax tiny", lambda: batch_band_edges_hz(_arrays(), fmax_hz=1e-300), ValueError,
     ["fmax_hz must be >=", "Hz"]),
    ("added mass huge", lambda: stop_bands(_cell(), fmax_hz=100,
                                           lateral_added_mass_per_length=1e30),
     ValueError, ["fmax_hz = 100 Hz is too high", "lateral mass"]),
    ("cell as text", lambda: all_band_edges_hz("abc"), TypeError, ["cell must be a UnitCell"]),
    # ---- SegmentArrays and the batch
    ("arrays shape", lambda: SegmentArrays(**_fields(lateral_mass=np.ones((3, 5)))),
     ValueError, ["lateral_mass", "broadcast to shape"]),
    ("arrays tension shape", lambda: SegmentArrays(**_fields(tension=np.ones(3))), ValueError,
     ["tension", "broadcast to shape"]),
    ("pipe_with_insert material", lambda: _pipe_insert(pipe_material="steel"), TypeError,
     ["pipe_material", "Material"]),
    ("pipe_with_insert added mass", lambda: _pipe_insert(lateral_added_mass_per_length=-1.0),
     ValueError, ["lateral_added_mass_per_length", ">= 0"]),
    ("pipe_with_insert added nan", lambda: _pipe_insert(lateral_added_mass_per_length=NAN),
     ValueError, ["lateral_added_mass_per_length", "finite"]),
    ("pipe_with_insert shapes",
     lambda: _pipe_insert(cell_length=[3.0, 3.0], insert_length=[0.1, 0.2, 0.3]), ValueError,
     ["cell_length (2,)", "insert_length (3,)"]),
    ("pipe_with_insert pipe od", lambda: _pipe_insert(pipe_outer_diameter=-0.1,
                                                      pipe_inner_diameter=-0.2),
     ValueError, ["pipe_outer_diameter", "> 0"]),
    ("batch rpm empty", lambda: batch_band_edges_hz(_arrays(), [], fmax_hz=100), ValueError,
     ["rpm", "at least one"]),
    ("batch rpm text", lambda: batch_band_edges_hz(_arrays(), "a", fmax_hz=100), TypeError,
     ["rpm"]),
    ("batch designs", lambda: batch_band_edges_hz(5), TypeError,
     ["designs", "SegmentArrays"]),
    ("batch clip", lambda: batch_band_edges_hz(_arrays(), fmax_hz=100, clip="yes"), TypeError,
     ["clip"]),
    ("covers shape",
     lambda: batch_band_edges_hz(_arrays(), [0.0, 60.0], fmax_hz=100).covers([1, 2, 3], 20),
     ValueError, ["lower_hz", "broadcast"]),
    ("edges family", lambda: batch_band_edges_hz(_arrays(), fmax_hz=100).edges(0, 0, "x"),
     ValueError, ["family", "'lateral'"]),
    ("edges design", lambda: batch_band_edges_hz(_arrays(), fmax_hz=100).edges(5, 0, "axial"),
     ValueError, ["design", "0..0"]),
    ("edges whirl", lambda: batch_band_edges_hz(_arrays(), fmax_hz=100).edges(0, 0, "axial",
                                                                             "forward"),
     ValueError, ["whirl"]),
    # ---- segment waves and the finite-chain receptance
    ("SegmentWaves length", lambda: SegmentWaves(-1.0, 1, 1, 1, 1, 1, 1, 0, 0), ValueError,
     ["length", "> 0"]),
    ("SegmentWaves nan", lambda: SegmentWaves(1.0, 1, 1, 1, 1, NAN, 1, 0, 0), ValueError,
     ["bending_stiffness", "finite"]),
    ("SegmentWaves type", lambda: SegmentWaves(1.0, 1, 1, 1, 1, 1, "a", 0, 0), TypeError,
     ["lateral_mass"]),
    ("segment stiffness family", lambda: segment_dynamic_stiffness(_waves(), "x", [1.0]),
     ValueError, ["family", "'axial'"]),
    ("segment stiffness omega", lambda: segment_dynamic_stiffness(_waves(), "axial", [0.0]),
     ValueError, ["omega", "> 0"]),
    ("segment stiffness nan", lambda: segment_dynamic_stiffness(_waves(), "axial", [NAN]),
     ValueError, ["omega", "finite"]),
    ("chain node fraction", lambda: _chain(force_node=1.5), TypeError, ["force_node", "integer"]),
    ("chain node text", lambda: _chain(response_node="a"), TypeError, ["response_node"]),
    ("chain fixed node", lambda: _chain(fixed={9: (0,)}), ValueError, ["fixed node", "0..3"]),
    ("chain fixed dof", lambda: _chain(fixed={0: (5,)}), ValueError, ["fixed[0]", "0..1"]),
    ("chain sections empty", lambda: _chain(sections=[]), ValueError, ["sections"]),
    ("chain section empty", lambda: _chain(sections=[[], [((_waves(),), 1)]]), ValueError,
     ["sections[0]"]),
    ("chain count fraction",
     lambda: _chain(sections=[[((_waves(),), 1.5)], [((_waves(),), 1)], [((_waves(),), 1)]]),
     TypeError, ["sections[0][0]", "count >= 1"]),
    ("chain segment type",
     lambda: _chain(sections=[[((1.0,), 1)], [((_waves(),), 1)], [((_waves(),), 1)]]),
     TypeError, ["sections[0][0]", "SegmentWaves"]),
    ("chain timoshenko",
     lambda: _chain(sections=[[((_waves(True),), 1)], [((_waves(),), 1)], [((_waves(),), 1)]]),
     ValueError, ["shear_stiffness"]),
    # ---- explorer
    ("string frf family", lambda: exact_string_frf(Design.lab(), "x", np.array([10.0]), 0.05),
     ValueError, ["family", "'lateral'"]),
    ("string frf design", lambda: exact_string_frf(5, "lateral", np.array([10.0]), 0.05),
     TypeError, ["design"]),
    ("sweep design type", lambda: sweep_figure([5]), TypeError, ["designs[0]", "Design"]),
    ("sweep span nan", lambda: sweep_figure([Design.lab()], frf_span_db=NAN), ValueError,
     ["frf_span_db", "finite"]),
    ("figure span", lambda: figure_dict(explore(Design.lab(), hz_points=20, kl_points=3),
                                        frf_span_db=-1.0),
     ValueError, ["frf_span_db", "> 0"]),
    ("ui family", lambda: _ui_set(family="x"), ValueError, ["family", "'lateral'"]),
    ("ui text value", lambda: _ui_set(insert_length="a"), TypeError, ["insert_length"]),
    ("ui cells fraction", lambda: _ui_set(cells=2.5), TypeError, ["cells", "integer"]),
    # ---- drill pipe
    ("DrillPipe ID >= OD", lambda: _pipe(inner_diameter=0.2), ValueError,
     ["inner_diameter", "smaller than outer_diameter"]),
    ("DrillPipe OD", lambda: _pipe(outer_diameter=0.0), ValueError, ["outer_diameter", "> 0"]),
    ("DrillPipe TJ ID >= OD", lambda: _pipe(tool_joint_inner_diameter=0.2), ValueError,
     ["tool_joint_inner_diameter", "tool_joint_outer_diameter"]),
    ("DrillPipe TJ length", lambda: _pipe(tool_joint_length=20.0), ValueError,
     ["tool_joint_length", "shorter than joint_length"]),
    ("DrillPipe TJ nan", lambda: _pipe(tool_joint_length=NAN), ValueError,
     ["tool_joint_length", "finite"]),
    ("DrillPipe joint length", lambda: _pipe(joint_length=0.0), ValueError,
     ["joint_length", "> 0"]),
    ("DrillPipe weight", lambda: _pipe(nominal_weight_lb_per_ft=-1.0), ValueError,
     ["nominal_weight_lb_per_ft"]),
    ("DrillPipe TJ OD", lambda: _pipe(tool_joint_outer_diameter=0.1), ValueError,
     ["outer_diameter must be no larger than tool_joint_outer_diameter"]),
    ("joint_cell pipe", lambda: joint_cell(5), TypeError, ["pipe", "DrillPipe"]),
    ("joint_cell insert type", lambda: joint_cell("5in-19.5-S", insert="x"), TypeError,
     ["insert", "Design"]),
    ("joint_cell insert OD",
     lambda: joint_cell("5in-19.5-S", insert=Candidate(0.1, 0.05, 1.0, 9.0)), ValueError,
     ["insert.insert_outer_diameter", "pipe's outer diameter"]),
    ("depths unsorted", lambda: _depth_map(depths=[2000.0, 1000.0]), ValueError,
     ["depths", "strictly increasing"]),
    ("depths repeated", lambda: _depth_map(depths=[1000.0, 1000.0]), ValueError,
     ["depths", "strictly increasing"]),
    ("depths empty", lambda: _depth_map(depths=[]), ValueError, ["depths", "at least one"]),
    ("depth map count", lambda: _depth_map(count=100000), ValueError, ["count must be <="]),
    ("orders empty", lambda: _depth_map(orders=()), ValueError, ["orders", "at least one"]),
    ("orders negative", lambda: _depth_map(orders=(-1,)), ValueError, ["orders", "> 0"]),
    ("orders nan", lambda: _depth_map(orders=(NAN,)), ValueError, ["orders", "finite"]),
    ("orders scalar", lambda: _depth_map(orders=2), TypeError, ["orders"]),
    ("bha ID >= OD", lambda: _depth_map(bha=(0.1, 0.2, 150.0)), ValueError,
     ["bha inner diameter", "smaller than"]),
    ("bha length", lambda: _depth_map(bha=(0.2, 0.1, -150.0)), ValueError,
     ["bha length", "> 0"]),
    ("bha tuple", lambda: _depth_map(bha=(0.2, 0.1)), TypeError, ["bha must be"]),
    ("depth map spec", lambda: depth_map(5, Candidate(0.2, 0.095, 0.25, 3.333)), TypeError,
     ["spec", "DesignSpec"]),
    ("depth map design", lambda: depth_map(load_design(SPEC), 5), TypeError, ["design"]),
    ("depth map insert OD", lambda: _depth_map(Candidate(0.1, 0.05, 0.25, 3.333)), ValueError,
     ["design.insert_outer_diameter", "pipe's outer diameter"]),
    ("string_at_depth fmax",
     lambda: string_at_depth(load_design(SPEC), Candidate(0.2, 0.095, 0.25, 3.333), 400.0,
                             fmax_hz=0.0),
     ValueError, ["fmax_hz", "> 0"]),
    # ---- fluid, well, mud
    ("added mass section", lambda: lateral_added_mass_per_length(5, Fluid(1200.0)), TypeError,
     ["section", "Section"]),
    ("added mass coefficient fluid", lambda: added_mass_coefficient(SEC, "x"), TypeError,
     ["fluid", "Fluid"]),
    ("buoyant weight material", lambda: buoyant_weight_per_length(SEC, "steel", None),
     TypeError, ["material", "Material"]),
    ("buoyancy factor fluid", lambda: buoyancy_factor(STEEL, 5), TypeError, ["fluid"]),
    ("buoyancy factor material", lambda: buoyancy_factor("steel", Fluid(1200.0)), TypeError,
     ["material"]),
    ("Stabilizer label", lambda: Stabilizer(1.0, 0.2, label=5), TypeError, ["label"]),
    ("stabilizers fluid", lambda: stabilizer_constraints([Stabilizer(1.0, 0.2)], "mud"),
     TypeError, ["fluid", "Fluid"]),
    ("neutral point model", lambda: neutral_point(5), TypeError, ["model", "DrillString"]),
    ("mud cell", lambda: bands_against_mud(5, [1.2]), TypeError, ["cell", "UnitCell"]),
    ("mud scalar", lambda: bands_against_mud(_cell(), 1.2), TypeError, ["specific_gravities"]),
    ("mud buoyant flag", lambda: bands_against_mud(_cell(), [1.2], buoyant_tension="no"),
     TypeError, ["buoyant_tension"]),
    ("mud floats", lambda: bands_against_mud(full_scale_cell().with_(tension=5e5), [9.0]),
     ValueError, ["specific_gravities", "SG", "floats"]),
]  # fmt: skip


@pytest.mark.parametrize(
    ("call", "kind", "fragments"), [c[1:] for c in CASES], ids=[c[0] for c in CASES]
)
def test_kernel_level_mistakes(call, kind, fragments):
    with pytest.raises(kind) as info:
        call()
    for fragment in fragments:
        assert fragment in str(info.value), (fragment, str(info.value))


def test_widget_shows_a_bad_combination_instead_of_raising():
    """An insert longer than its cell, a bore wider than the insert: the live explorer puts
    the message (naming the slider) in place of the figure and keeps working."""
    from dsvib.explore import ExplorerUI

    ui = ExplorerUI(Design.lab(), kl_points=5, hz_points=20)
    assert ui.set(insert_length=0.2, cell_length=0.1) is None
    assert isinstance(ui.error, ValueError)
    assert "insert length" in ui.message.value and "cell length" in ui.message.value
    # the ID slider goes up to 1.2 OD: 55 mm > 50.8 mm is refused in the message
    assert ui.set(insert_inner_diameter=0.055, insert_length=0.00635, cell_length=0.35433) is None
    assert ui.result is None and "insert ID" in ui.message.value
    good = ui.set(insert_inner_diameter=0.0)
    assert good is not None and ui.error is None and ui.message.value == ""


def test_a_nan_attenuation_is_never_returned(monkeypatch):
    """The last guard: should the kernel's least attenuated wave come out NaN at some
    frequency, attenuation() and complex_band_structure() raise naming hz."""
    from dsvib.periodic.exact import api

    real_mu = api._mu

    def poisoned(prob, p, hz):
        mu, prop = real_mu(prob, p, hz)
        mu = mu.copy()
        mu[-1, 0] = complex("nan")
        return mu, prop

    monkeypatch.setattr(api, "_mu", poisoned)
    for call in (
        lambda: attenuation(_cell(), [10.0, 30.0]),
        lambda: complex_band_structure(_cell(), [10.0, 30.0]),
    ):
        with pytest.raises(ResultError, match="hz: .* not a finite number at 30 Hz"):
            call()


def test_spin_limit_is_far_above_drilling_speeds():
    """The exact kernel's spin limit is per segment, so a long string of long cells keeps it
    (a limit from the whole string's length would refuse a few hundred rpm): the full-scale
    string of 300 cells at 2400 rpm and a long-cell design are computed."""
    from dsvib.explore.compute import spin_limit

    for design in (
        Design.lab(),
        Design.full_scale(),
        Design.full_scale(cell_length=6.5, insert_outer_diameter=0.3715),
    ):
        assert spin_limit(design) > 1e8
    frf = exact_string_frf(Design.full_scale(rpm=2400.0), "lateral", np.array([10.0]), 0.5)
    assert np.all(np.isfinite(frf.receptance))
    cell = Design.full_scale(cell_length=6.5, insert_outer_diameter=0.3715).cell()
    assert all_band_edges_hz(cell, 2400.0, "lateral", 20.0)
