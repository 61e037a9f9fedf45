"""reciprocity_error: how far computed Bloch multipliers are from reciprocal pairs."""

from __future__ import annotations

import numpy as np
import pytest

from dsvib import periodic as P
from dsvib.dissertation.chapter3 import lab_cell


def test_exact_pairs_give_zero_and_a_broken_pair_its_error():
    lam = np.array([0.5, 2.0, np.exp(0.3j), np.exp(-0.3j)])
    assert P.reciprocity_error(lam) == pytest.approx(0.0, abs=1e-15)
    assert P.reciprocity_error([0.5, 2.2]) == pytest.approx(0.1)


def test_palindromic_route_keeps_the_pairs_that_eig_of_t_loses():
    # 600 Hz in the lab cell: cond(T) ~ 1e20 (Chapter 3 of the book)
    face = P.face_stiffness(lab_cell(), np.array([600.0]), family="lateral")
    from_t = P.reciprocity_error(np.linalg.eigvals(P.transfer_matrices(face)[0]))
    from_face = P.reciprocity_error(P.bloch_multipliers(face)[0])
    assert from_face < 1e-8 and from_t > 1e-6


@pytest.mark.parametrize("bad", [[1.0], [1.0, 2.0, 3.0], [[1.0, 1.0]], [1.0, np.nan]])
def test_bad_multipliers(bad):
    with pytest.raises(ValueError, match="multipliers"):
        P.reciprocity_error(bad)
