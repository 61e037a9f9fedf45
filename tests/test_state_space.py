"""The dense state-space route of Eqs. (2.44)-(2.48) against modal_analysis."""

from __future__ import annotations

import numpy as np
import pytest

import dsvib as d
from dsvib.analysis.state_space import (
    first_order_matrices,
    state_space_modes,
    symmetric_form_hz,
)
from dsvib.io import load_model
from dsvib.units import rad_s_to_rpm

SPIN = 30000.0  # rad/s, Table 2.18


@pytest.fixture(scope="module")
def shaft():
    return load_model("spinning-shaft-2.17").string


@pytest.fixture(scope="module")
def spinning(shaft):
    return state_space_modes(shaft, rpm=rad_s_to_rpm(SPIN), count=8)


def test_frequencies_and_whirl_match_modal_analysis(shaft, spinning):
    modes = d.modal_analysis(shaft, rpm=rad_s_to_rpm(SPIN), count=8).select(family="lateral")
    assert np.allclose(spinning.frequencies_hz, modes.frequencies_hz[:8], rtol=1e-8)
    assert spinning.whirl() == [m.whirl for m in modes.modes[:8]]
    # the sorted list does not alternate: BW of mode 4 lies below FW of mode 3 (Table 2.18)
    assert spinning.whirl()[5:7] == ["backward", "forward"]


def test_matrices_have_the_symmetry_of_eq_2_46(spinning):
    m, g = spinning.m_star, spinning.g_star
    assert np.allclose(m, m.T) and np.allclose(g, -g.T)
    assert spinning.largest_real_part < 1e-6


def test_symmetric_form_gives_each_frequency_twice(spinning):
    f = symmetric_form_hz(spinning.m_star, spinning.g_star)
    assert np.allclose(f[0:16:2], spinning.frequencies_hz, rtol=1e-7)
    assert np.allclose(f[1:16:2], spinning.frequencies_hz, rtol=1e-7)


def test_at_rest_every_lateral_frequency_is_a_pair(shaft):
    rest = state_space_modes(shaft, rpm=0.0, count=8).frequencies_hz
    assert np.allclose(rest[0::2], rest[1::2], rtol=1e-10)


def test_table_lists_every_mode(spinning):
    text = spinning.table()
    assert "forward" in text and len(text.splitlines()) == 2 + 8


def test_bad_input_names_the_parameter(shaft):
    with pytest.raises(ValueError, match="count"):
        state_space_modes(shaft, rpm=0.0, count=0)
    with pytest.raises(ValueError, match="count"):
        state_space_modes(shaft, rpm=0.0, count=10_000)
    with pytest.raises(ValueError, match="rpm"):
        state_space_modes(shaft, rpm=float("nan"), count=2)
    with pytest.raises(TypeError, match="string"):
        state_space_modes("shaft", rpm=0.0, count=2)
    with pytest.raises(ValueError, match="spin"):
        first_order_matrices(np.eye(2), np.zeros((2, 2)), np.eye(2), float("inf"))
    with pytest.raises(ValueError, match="gyroscopic"):
        first_order_matrices(np.eye(2), np.zeros((3, 3)), np.eye(2), 1.0)
