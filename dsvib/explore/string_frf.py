"""The explorer's finite-string receptance from the exact segment solution (no mesh).

:func:`exact_string_frf` gives the receptance that :func:`dsvib.frequency_response` computes
on :meth:`Design.string() <dsvib.explore.model.Design.string>` -- clamped at the top, pinned
(v = w = 0) where the last insert begins, force at the lower end, response at a node of the
first shaft -- but from the closed-form dynamic stiffness of the uniform segments
(:func:`dsvib.periodic.exact.receptance.chain_receptance`): the N - 2 identical cells between
the response and the pin are condensed by repeated doubling, so the cost hardly grows with
the number of cells, and the result carries no discretisation error (the finite-element one
converges to it as the mesh is refined; ``tests/test_explore_exact_frf.py``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .. import checks as _checks
from ..analysis import Damping, FRFResult
from ..periodic.exact.receptance import chain_receptance
from ..periodic.exact.segments import SegmentWaves
from .model import Design

__all__ = ["exact_string_frf"]

_DOF_INDEX = {"lateral": "v", "axial": "u", "torsional": "theta_x"}


def exact_string_frf(
    design: Design,
    family: str,
    hz: np.ndarray,
    response_at: float,
    loss_factor: float = 0.0,
) -> FRFResult:
    """Receptance of the design's finite string, force at its lower end, response at
    ``response_at`` m from the top (0 < response_at <= shaft length), both in the family's
    DOF (v, u or theta_x), structural loss factor ``loss_factor``.

    Returns
    -------
    FRFResult
        As :func:`dsvib.frequency_response` returns it (``damping`` structural when
        ``loss_factor`` > 0).
    """
    if not isinstance(design, Design):
        raise TypeError(f"design must be a Design, got {type(design).__name__}")
    dof = _DOF_INDEX[_checks.choice("family", family, tuple(_DOF_INDEX))]
    shaft_length = design.cell_length - design.insert_length
    response_at = _checks.real("response_at", response_at)
    if not 0.0 < response_at <= shaft_length * (1 + 1e-12):
        raise ValueError(
            f"response_at must be in (0, {shaft_length:g}] m (the first shaft), got {response_at:g}"
        )
    segs = design.segments()
    shaft, insert = SegmentWaves.of(segs[0]), SegmentWaves.of(segs[1])
    above = SegmentWaves.of(replace(segs[0], length=response_at))
    rest = shaft_length - response_at
    first: list = []
    if rest > 1e-12 * shaft_length:
        first.append(((SegmentWaves.of(replace(segs[0], length=rest)),), 1))
    first.append(((insert,), 1))
    if design.cells > 2:
        first.append(((shaft, insert), design.cells - 2))
    first.append(((shaft,), 1))
    sections = [[((above,), 1)], first, [((insert,), 1)]]
    lateral = family == "lateral"
    h = chain_receptance(
        sections,
        family,
        hz,
        force_node=3,
        response_node=1,
        fixed={0: (0, 1) if lateral else (0,), 2: (0,) if lateral else ()},
        rpm=design.rpm,
        tension=design.tension if lateral else 0.0,
        loss_factor=loss_factor,
    )
    return FRFResult(
        np.asarray(hz, dtype=float),
        h[:, None],
        (design.length, dof),
        ((float(response_at), dof),),
        design.rpm,
        Damping.structural(loss_factor) if loss_factor > 0 else None,
    )
