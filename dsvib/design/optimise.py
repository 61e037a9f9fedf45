"""Least added mass per metre such that every target lies in a stop band with margin.

The search is :func:`scipy.optimize.differential_evolution` over the free variables
(normalised to [0, 1], on a log scale when the lower bound is > 0), seeded, with the constraint
folded into a lexicographic penalty: a
feasible design scores its added mass, an infeasible one more than the heaviest design in the
bounds plus its violation (the attenuation it lacks, dB/cell, or the fraction of a target left
in a pass band). Feasible designs therefore always beat infeasible ones, and among the
infeasible the closest wins. The best feasible design is then polished by COBYLA (mass
subject to worst-case attenuation >= the minimum). Every evaluation goes through ``executor``
(serial by default); the results do not depend on it, so a seed gives the same design
whatever runs it. A list of insert materials is searched one material at a time.
"""

from __future__ import annotations

import itertools
import numbers
from dataclasses import replace

import numpy as np
from scipy.optimize import differential_evolution, minimize

from .. import checks
from .candidate import Design
from .evaluate import added_mass_per_m, evaluate, evaluate_many
from .pareto import pareto_front
from .result import DesignResult
from .scores import Evaluation
from .spec import VARIABLES, DesignSpec, load_design


def _mapper(executor):
    if executor is None:
        return map
    if hasattr(executor, "get_executor"):  # a dask.distributed Client
        executor = executor.get_executor()
    return executor.map


BATCH = 16
"""Designs per batched kernel call (and per task of an executor). The groups are cut from
each generation in order, the same whatever runs them, so a seed gives the same bits
serially, on local processes or on a Dask cluster."""


def _eval_task(args) -> list[Evaluation]:
    spec, designs, rpm_points = args
    return evaluate_many(spec, designs, rpm_points)


class _Problem:
    def __init__(self, spec: DesignSpec, material: str, rpm_points: int | None, mapper):
        self.spec, self.material, self.rpm_points, self.map = spec, material, rpm_points, mapper
        self.lo = np.array([spec.bounds[v][0] for v in spec.free])
        self.hi = np.array([spec.bounds[v][1] for v in spec.free])
        corners = [
            Design(**dict(zip(VARIABLES, combo, strict=True)), insert_material=material)
            for combo in itertools.product(*(spec.bounds[v] for v in VARIABLES))
        ]
        self.heaviest = max(abs(added_mass_per_m(spec, d)) for d in corners) + 1.0
        self.history: list[Evaluation] = []
        # variables with lo > 0 are searched on a log scale (lengths and diameters span
        # decades: a 1-100 mm insert is as likely 2 mm as 50 mm)
        self.log = self.lo > 0.0

    def x(self, u) -> np.ndarray:
        """Design variables from normalised coordinates u in [0, 1]."""
        u = np.clip(np.asarray(u, dtype=float), 0.0, 1.0)
        lin = self.lo + u * (self.hi - self.lo)
        ratio = np.where(self.log, self.hi / np.where(self.log, self.lo, 1.0), 1.0)
        return np.where(self.log, self.lo * ratio**u, lin)

    def u(self, x) -> np.ndarray:
        """Normalised coordinates of design variables (the inverse of :meth:`x`)."""
        x = np.asarray(x, dtype=float)
        safe_lo = np.where(self.log, self.lo, 1.0)
        geo = np.log(np.where(self.log, x, 1.0) / safe_lo) / np.log(
            np.where(self.log, self.hi / safe_lo, np.exp(1.0))
        )
        return np.where(self.log, geo, (x - self.lo) / (self.hi - self.lo))

    def design(self, u) -> Design:
        return Design.from_vector(self.spec, self.x(u), self.material)

    def penalty(self, ev: Evaluation) -> float:
        if ev.feasible:
            return ev.added_mass_kg_per_m
        return self.heaviest * (1.0 + self.spec.min_attenuation_db_per_cell - ev.score)

    def evaluate_many(self, us) -> list[Evaluation]:
        designs = [self.design(u) for u in us]
        tasks = [
            (self.spec, designs[i : i + BATCH], self.rpm_points)
            for i in range(0, len(designs), BATCH)
        ]
        evs = [e for chunk in self.map(_eval_task, tasks) for e in chunk]
        self.history += evs
        return evs

    def vectorised(self, x: np.ndarray) -> np.ndarray:  # x: (n_free, S)
        return np.array([self.penalty(e) for e in self.evaluate_many(np.atleast_2d(x).T)])


def _polish(prob: _Problem, best: Evaluation, maxiter: int) -> Evaluation:
    """COBYLA from a feasible DE optimum: less mass, keeping the attenuation constraint."""
    spec = prob.spec
    if not spec.free or maxiter <= 0:
        return best
    u0 = prob.u([getattr(best.design, v) for v in spec.free])
    cache: dict[bytes, Evaluation] = {}

    def ev(u):
        key = np.round(np.clip(u, 0, 1), 12).tobytes()
        if key not in cache:
            cache[key] = prob.evaluate_many([u])[0]
        return cache[key]

    res = minimize(
        lambda u: ev(u).added_mass_kg_per_m,
        u0,
        method="COBYLA",
        constraints=[
            {"type": "ineq", "fun": lambda u: ev(u).score - spec.min_attenuation_db_per_cell}
        ],
        bounds=[(0.0, 1.0)] * len(u0),
        options={"maxiter": maxiter, "rhobeg": 0.05, "tol": 1e-6},
    )
    final = ev(res.x)
    if final.feasible and final.added_mass_kg_per_m < best.added_mass_kg_per_m:
        return final
    return best


def _settings(seed, maxiter, popsize, polish_iter, pareto_points) -> tuple[int, ...]:
    """The optimiser's integer settings, checked: seed and maxiter and polish_iter >= 0,
    popsize and pareto_points >= 1."""
    out = []
    for name, value, least in (
        ("seed", seed, 0),
        ("maxiter", maxiter, 0),
        ("popsize", popsize, 1),
        ("polish_iter", polish_iter, 0),
        ("pareto_points", pareto_points, 1),
    ):
        if isinstance(value, bool) or not isinstance(value, numbers.Integral):
            raise TypeError(
                f"{name} must be an integer >= {least}, got {type(value).__name__} {value!r}"
            )
        if value < least:
            raise ValueError(f"{name} must be an integer >= {least}, got {value!r}")
        out.append(int(value))
    return tuple(out)


def _reason(spec: DesignSpec, history: list[Evaluation], best: Evaluation) -> str:
    need = spec.min_attenuation_db_per_cell
    parts = []
    for j, t in enumerate(spec.targets):
        top = max(e.target_scores[j] for e in history)
        if top <= -1.0:
            parts.append(
                f"target {j} ({t.label}) cannot be covered within the bounds: no stop "
                "band even overlaps all of it; at best the nearest band is "
                f"{100 * (-1.0 - top):.0f} % of the frequency away"
            )
        elif top < 0.0:
            parts.append(
                f"target {j} ({t.label}) cannot be covered by one stop band within "
                f"the bounds: at best {min(100 * -top, 100):.1f} % of it stays in a pass band"
            )
        elif top < need:
            parts.append(
                f"target {j} ({t.label}) is covered at best with {top:.3g} dB/cell "
                f"(< {need:g} required)"
            )
    c = best.limiting
    where = f"{c.family}{' ' + c.whirl if c.whirl else ''} at {c.rpm:g} rpm"
    if not parts:
        parts.append("no design met every target at once")
    return "; ".join(parts) + (
        f"; the closest design is limited by target {c.target} "
        f"({spec.targets[c.target].label}), {where}"
    )


def optimise(
    spec,
    seed: int = 0,
    *,
    executor=None,
    maxiter: int = 30,
    popsize: int = 10,
    tol: float = 1e-3,
    polish_iter: int = 40,
    rpm_points: int | None = None,
    pareto_points: int = 25,
) -> DesignResult:
    """The lightest design of ``spec`` (a DesignSpec, a design file or a design preset).

    Parameters
    ----------
    spec : DesignSpec or str or path
    seed : int
        Seeds differential evolution; the same seed gives the same result.
    executor : concurrent.futures.Executor or dask.distributed.Client, optional
        Where the evaluations run (each generation is mapped over it). Default: serially.
    maxiter, popsize, tol : differential-evolution settings (popsize is per free variable).
    polish_iter : int
        COBYLA iterations of the local polish (0: none).
    rpm_points : int, optional
        Speeds of the grid over the window (default 9 with an orders target, 3 when every
        target is a band; see :mod:`dsvib.design.evaluate`).
    pareto_points : int
        At most this many points of the Pareto front are kept.

    Returns
    -------
    DesignResult
    """
    spec = load_design(spec)
    seed, maxiter, popsize, polish_iter, pareto_points = _settings(
        seed, maxiter, popsize, polish_iter, pareto_points
    )
    tol = checks.non_negative("tol", tol)
    mapper = _mapper(executor)
    history: list[Evaluation] = []
    bests = []
    for material in spec.insert_materials:
        prob = _Problem(spec, material, rpm_points, mapper)
        if spec.free:
            rng = np.random.default_rng(seed)
            res = differential_evolution(
                prob.vectorised,
                [(0.0, 1.0)] * len(spec.free),
                seed=rng,
                maxiter=maxiter,
                popsize=popsize,
                tol=tol,
                polish=False,
                vectorized=True,
                updating="deferred",
                init="sobol" if len(spec.free) > 1 else "latinhypercube",
            )
            best = min(prob.history, key=lambda e: (prob.penalty(e), e.added_mass_kg_per_m))
            del res
        else:
            best = prob.evaluate_many([np.zeros(0)])[0]
        if best.feasible:
            best = _polish(prob, best, polish_iter)
        history += prob.history
        bests.append(
            (
                prob.penalty(best) if not best.feasible else best.added_mass_kg_per_m,
                not best.feasible,
                best,
            )
        )
    feasible = [b for b in bests if not b[1]]
    if feasible:
        best = min(feasible, key=lambda b: b[0])[2]
    else:
        best = max((b[2] for b in bests), key=lambda e: e.score)
    reason = None if best.feasible else _reason(spec, history, best)
    # the optimiser's evaluations clip bands just above the targets: list the best design's
    # bands with their true edges (its scores are kept, bit for bit)
    best = replace(best, stop_bands=evaluate(spec, best.design, rpm_points).stop_bands)
    return DesignResult(
        spec=spec,
        feasible=best.feasible,
        reason=reason,
        evaluation=best,
        pareto=pareto_front(history, pareto_points),
        evaluations=len(history),
        seed=seed,
    )
