"""The Pareto front of added mass against worst-case attenuation.

Every design the optimiser evaluates is a point (added mass, worst-case attenuation); the
front keeps those that no other point beats on both counts (lighter *and* more attenuating).
Designs that leave a target in a pass band have no attenuation to trade and are left out.
"""

from __future__ import annotations

import numpy as np

from .scores import Evaluation


def pareto_front(evaluations, max_points: int = 25) -> tuple[Evaluation, ...]:
    """Non-dominated evaluations (min added mass, max worst-case attenuation), by mass.

    A heavier point is kept only if it attenuates more by at least 0.5 % (and 0.001 dB/cell)
    than every lighter one, so near-duplicates of a converged population are dropped.

    At most ``max_points`` are kept, spread evenly along the front (its two ends included).
    """
    pts = [e for e in evaluations if e.score > 0.0]
    pts.sort(key=lambda e: (e.added_mass_kg_per_m, -e.score))
    front: list[Evaluation] = []
    best = -np.inf
    for e in pts:
        # a point must add a visible amount of attenuation to be worth its extra mass
        if e.score > best + max(1e-3, 5e-3 * abs(best) if np.isfinite(best) else 0.0):
            front.append(e)
            best = e.score
    if len(front) > max_points > 1:
        idx = np.unique(np.round(np.linspace(0, len(front) - 1, max_points)).astype(int))
        front = [front[i] for i in idx]
    return tuple(front)
