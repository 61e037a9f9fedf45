"""Bad input to the design API (dsvib.design) raises a clear error naming the parameter.

Each case was found by probing the public functions with out-of-range, non-finite or
wrongly typed values: before the checks, an insert longer than its cell was scored as if
its pipe had a negative length, an insert as long as its cell or an infinite cell divided
by zero, negative speeds in a grid were evaluated, and the optimiser's settings were passed
on to SciPy unchecked (a negative ``maxiter`` or ``popsize`` ran; a string seed failed
inside NumPy).
"""

import math

import pytest

from dsvib.design import Design, evaluate, load_design, optimise, sweep

SPEC = "full-scale-29-33hz"
GOOD = {
    "insert_outer_diameter": 0.2,
    "insert_inner_diameter": 0.095,
    "insert_length": 0.2,
    "cell_length": 3.0,
}


def _design(**change):
    return Design(**{**GOOD, **change})


DESIGNS = [
    ("insert_length", {"insert_length": 4.0}, ValueError, "shorter than cell_length"),
    ("insert_length", {"insert_length": 3.0}, ValueError, "shorter than cell_length"),
    ("insert_length", {"insert_length": 0.0}, ValueError, "> 0"),
    ("insert_length", {"insert_length": -0.2}, ValueError, "> 0"),
    ("cell_length", {"cell_length": math.inf}, ValueError, "finite"),
    ("cell_length", {"cell_length": float("nan")}, ValueError, "finite"),
    ("insert_outer_diameter", {"insert_outer_diameter": 0.0}, ValueError, "> 0"),
    ("insert_outer_diameter", {"insert_outer_diameter": "0.2"}, TypeError, "real number"),
    ("insert_inner_diameter", {"insert_inner_diameter": 0.2}, ValueError, "smaller than"),
    ("insert_inner_diameter", {"insert_inner_diameter": -0.01}, ValueError, ">= 0"),
    ("insert_material", {"insert_material": "unobtainium"}, ValueError, "'tungsten'"),
]


@pytest.mark.parametrize(("name", "change", "error", "says"), DESIGNS)
def test_design_refuses(name, change, error, says):
    with pytest.raises(error, match=name) as info:
        _design(**change)
    assert says in str(info.value)


def test_a_good_design_still_builds():
    d = _design()
    assert d.to_dict()["insert_length"] == 0.2


EVALUATE = [
    ("grid", {"grid": [-10.0]}, ValueError, ">= 0 rev/min"),
    ("grid", {"grid": [float("nan")]}, ValueError, "finite"),
    ("grid", {"grid": []}, ValueError, "one or more"),
    ("grid", {"grid": [[60.0, 120.0]]}, ValueError, "one or more"),
    ("rpm_points", {"rpm_points": 1}, ValueError, ">= 2"),
    ("rpm_points", {"rpm_points": 2.7}, TypeError, ">= 2"),
    ("rpm_points", {"rpm_points": True}, TypeError, ">= 2"),
]


@pytest.mark.parametrize(("name", "kw", "error", "says"), EVALUATE)
def test_evaluate_refuses(name, kw, error, says):
    with pytest.raises(error, match=name) as info:
        evaluate(load_design(SPEC), _design(), **kw)
    assert says in str(info.value)


def test_evaluate_takes_one_speed_as_a_number():
    spec = load_design(SPEC)
    assert (
        evaluate(spec, _design(), grid=120.0).score == evaluate(spec, _design(), grid=[120.0]).score
    )


OPTIMISE = [
    ("seed", {"seed": -1}, ValueError, ">= 0"),
    ("seed", {"seed": "a"}, TypeError, "integer"),
    ("maxiter", {"maxiter": -1}, ValueError, ">= 0"),
    ("popsize", {"popsize": 0}, ValueError, ">= 1"),
    ("polish_iter", {"polish_iter": 1.5}, TypeError, "integer"),
    ("pareto_points", {"pareto_points": 0}, ValueError, ">= 1"),
    ("tol", {"tol": float("nan")}, ValueError, "finite"),
    ("tol", {"tol": -1e-3}, ValueError, ">= 0"),
]


@pytest.mark.parametrize(("name", "kw", "error", "says"), OPTIMISE)
def test_optimise_refuses(name, kw, error, says):
    settings = {"maxiter": 1, "popsize": 2, **kw}
    with pytest.raises(error, match=name) as info:
        optimise(SPEC, **settings)
    assert says in str(info.value)


def test_sweep_refuses_a_zero_chunksize():
    with pytest.raises(ValueError, match="chunksize must be an integer >= 1"):
        sweep(SPEC, [_design()], [60.0], chunksize=0)
