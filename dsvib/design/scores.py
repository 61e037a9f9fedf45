"""The verdict on one design: each target interval at each speed, family and whirl
(:class:`Check`), and the worst case over all of them (:class:`Evaluation`).

See :mod:`dsvib.design.evaluate` for what is checked where; this module turns the edges
and attenuations of the exact kernel (or of the FE path) into scores.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..periodic import DB_PER_NEPER
from .candidate import Design
from .spec import DesignSpec

INTERVAL_SAMPLES = 5
"""Frequencies at which the attenuation over a target interval is sampled."""


@dataclass(frozen=True)
class Check:
    """One target interval at one speed, family and whirl."""

    target: int
    family: str
    whirl: str | None
    rpm: float
    lower_hz: float
    upper_hz: float
    covered: bool
    score: float
    """dB per cell (>= 0) when covered; otherwise minus the uncovered fraction of the interval
    (-1 when no band overlaps it, down to -2 with the distance to the nearest band)."""


@dataclass(frozen=True)
class Evaluation:
    """A design's worst case over the grid.

    Attributes
    ----------
    design : Design
    added_mass_kg_per_m : float
    score : float
        The smallest :attr:`Check.score`: the worst-case attenuation in dB/cell when every
        target is covered, else minus the largest uncovered fraction of a target interval.
    target_scores : tuple of float
        The same per target.
    limiting : Check
        Where the worst case occurs.
    feasible : bool
        Every target covered with at least the minimum attenuation.
    stop_bands : tuple of dict
        {"family", "whirl", "rpm", "lower_hz", "upper_hz"} of every band below fmax at every
        grid speed.
    """

    design: Design
    added_mass_kg_per_m: float
    score: float
    target_scores: tuple[float, ...]
    limiting: Check
    feasible: bool
    stop_bands: tuple[dict, ...] = field(repr=False)

    @property
    def worst_attenuation_db_per_cell(self) -> float:
        """The worst-case attenuation in dB per cell (0 when some target propagates)."""
        return max(self.score, 0.0)


def _intervals(spec: DesignSpec, grid: np.ndarray, i: int) -> list[tuple[int, float, float]]:
    """(target index, lower, upper) of every target interval to check at grid speed i."""
    r_a = grid[max(i - 1, 0)]
    r_b = grid[min(i + 1, grid.size - 1)]
    out = []
    for j, t in enumerate(spec.targets):
        if t.is_band:
            out.append((j, t.lower_hz, t.upper_hz))
        else:
            out += [(j, k * r_a / 60.0, k * r_b / 60.0) for k in t.orders]
    return out


def _score(edges, lo: float, hi: float, att) -> tuple[bool, float]:
    """(covered, score) of one interval [lo, hi] Hz against the bands ``edges`` ((n, 2), Hz)
    with the attenuation ``att`` (nepers/cell) sampled over it (see :class:`Check`).

    Plain Python over the few bands of one problem (a NumPy call per step costs more than
    the arithmetic); the same float operations, so the same bits, as array code."""
    pairs = edges.tolist() if isinstance(edges, np.ndarray) else edges
    if any(a < lo and b > hi for a, b in pairs):
        values = att.tolist() if isinstance(att, np.ndarray) else att
        return True, float(DB_PER_NEPER * min(values))
    width = hi - lo
    if pairs and width > 0.0:
        overlap = max(max(min(b, hi) - max(a, lo), 0.0) for a, b in pairs)
        if overlap > 0.0:
            return False, -(1.0 - overlap / width)
    # no overlap at all: -1 minus the relative distance to the nearest band (down to -2), so
    # that the optimiser still sees which way to go
    if not pairs:
        return False, -2.0
    gap = min(max(a - hi, lo - b, 0.0) for a, b in pairs)
    return False, -1.0 - min(gap / hi, 1.0)


def _summarise(spec, design, grid, ivs, per, mass: float) -> Evaluation:
    """An :class:`Evaluation` from (family, grid index, whirl, edges, attenuation) tuples in
    the order family, speed, whirl; ``mass`` the design's added mass (kg/m)."""
    bands: list[dict] = []
    n_targets = len(spec.targets)
    per_target = [np.inf] * n_targets
    limiting: Check | None = None
    for family, i, whirl, edges, att in per:
        rpm = float(grid[i])
        pairs = np.asarray(edges, dtype=float).reshape(-1, 2).tolist()
        bands += [
            {"family": family, "whirl": whirl, "rpm": rpm, "lower_hz": a, "upper_hz": b}
            for a, b in pairs
        ]
        samples = np.asarray(att, dtype=float).tolist()
        for k, (j, lo, hi) in enumerate(ivs[i]):
            a = samples[k * INTERVAL_SAMPLES : (k + 1) * INTERVAL_SAMPLES]
            covered, sc = _score(pairs, lo, hi, a)
            per_target[j] = min(per_target[j], sc)
            if limiting is None or sc < limiting.score:
                limiting = Check(j, family, whirl, rpm, lo, hi, covered, sc)
    assert limiting is not None
    return Evaluation(
        design,
        mass,
        limiting.score,
        tuple(per_target),
        limiting,
        limiting.score >= spec.min_attenuation_db_per_cell,
        tuple(bands),
    )
