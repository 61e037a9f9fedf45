"""bloch_modes: Bloch modes of a cell at rest with their shapes over the cell."""

from __future__ import annotations

import numpy as np
import pytest

from dsvib import periodic as P
from dsvib.dissertation.chapter3 import lab_cell


@pytest.fixture(scope="module")
def cell():
    return lab_cell()


@pytest.mark.parametrize("kl", [0.0, np.pi / 2, np.pi])
def test_frequencies_are_the_dense_bloch_frequencies(cell, kl):
    modes = P.bloch_modes(cell, kl, "lateral", count=5)
    dense = P.bloch_frequencies_hz(cell, [kl], 0.0, "lateral", None, branches=5, method="eig")[0]
    assert np.allclose(modes.frequencies_hz[1:], dense[1:], rtol=1e-6)
    assert modes.dofs_per_node == 2 and modes.shapes.shape[1] == 5


def test_shapes_obey_the_bloch_condition(cell):
    kl = 1.1
    modes = P.bloch_modes(cell, kl, "lateral", count=3)
    upper, lower = modes.shapes[:2], modes.shapes[-2:]
    assert np.allclose(lower, np.exp(-1j * kl) * upper)


def test_discs_translate_square_at_the_lower_edge_of_zone_1(cell):
    # at 15.63 Hz (kL = pi) the discs move without tilting (Chapter 4 of the book)
    modes = P.bloch_modes(cell, np.pi, "lateral", count=1)
    assert abs(modes.frequencies_hz[0] - 15.63) < 0.005
    disc = np.flatnonzero(cell.nodes >= cell.segments[0].length - 1e-12)
    v, slope = modes.shapes[0::2, 0], modes.shapes[1::2, 0]
    assert np.abs(slope[disc]).max() * 0.0254 / np.abs(v).max() < 1e-3


def test_bad_count(cell):
    with pytest.raises(ValueError, match="count"):
        P.bloch_modes(cell, 0.5, "lateral", count=0)
    with pytest.raises(ValueError, match="count"):
        P.bloch_modes(cell, 0.5, "lateral", count=10_000)
    with pytest.raises(ValueError, match="kl"):
        P.bloch_modes(cell, float("nan"), "lateral", count=2)
