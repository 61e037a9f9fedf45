"""Closed-form estimates of dsvib.periodic.estimates against exact limits and the solver."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dsvib import periodic as P
from dsvib.dissertation.chapter3 import full_scale_cell
from dsvib.periodic.estimates import long_wave_speed, pinned_span_hz


@pytest.fixture(scope="module")
def cell():
    return full_scale_cell()


def test_uniform_cell_has_the_speeds_of_the_pipe(cell):
    pipe = cell.segments[0]
    plain = P.UnitCell((pipe,))
    mat = pipe.material
    assert long_wave_speed(plain, "axial") == pytest.approx(
        math.sqrt(mat.youngs_modulus / mat.density), rel=1e-12
    )
    assert long_wave_speed(plain, "torsional") == pytest.approx(
        math.sqrt(mat.shear_modulus / mat.density), rel=1e-12
    )


@pytest.mark.parametrize("family", ["axial", "torsional"])
def test_long_wave_speed_is_the_bloch_phase_speed(cell, family):
    kl = 0.05
    f = P.dispersion(cell, 0.0, kl=np.array([kl]), fmax_hz=1.0, families=family)
    c_bloch = 2 * np.pi * f.curves[0].frequencies_hz[0, 0] * cell.length / kl
    assert long_wave_speed(cell, family) == pytest.approx(c_bloch, rel=2e-3)


def test_pinned_span_follows_the_upper_band_edge(cell):
    upper = P.stop_bands(cell, 0.0, 100.0, families="lateral")[0].upper_hz
    assert 0.0 < pinned_span_hz(cell) / upper - 1 < 0.005
    tensioned = full_scale_cell(tension=2e5)
    upper_t = P.stop_bands(tensioned, 0.0, 100.0, families="lateral")[0].upper_hz
    assert 0.0 < pinned_span_hz(cell, 2e5) / upper_t - 1 < 0.005


def test_tension_adds_t_k2_over_rho_a(cell):
    pipe = cell.segments[0]
    k = math.pi / cell.length
    rho_a = pipe.material.density * pipe.section.area
    added = (2 * math.pi) ** 2 * (pinned_span_hz(cell, 3e5) ** 2 - pinned_span_hz(cell) ** 2)
    assert added == pytest.approx(3e5 * k**2 / rho_a, rel=1e-12)


def test_bad_input_names_the_parameter(cell):
    with pytest.raises(ValueError, match="tension"):
        pinned_span_hz(cell, -1e9)
    with pytest.raises(ValueError, match="tension"):
        pinned_span_hz(cell, float("nan"))
    with pytest.raises(ValueError, match="family"):
        long_wave_speed(cell, "lateral")
    with pytest.raises(TypeError, match="cell"):
        long_wave_speed("cell", "axial")
