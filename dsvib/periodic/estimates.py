"""Closed-form estimates that explain where a cell's stop bands lie.

Two simple models the book sets against the computed bands (Chapter 5 of the book, the cell of
the dissertation's Table 3.3):

* :func:`pinned_span_hz` -- the Bragg frequency of a bending wave in a tensioned pipe: a span
  of the cell's pipe (its first segment), one cell long and pinned at both ends,
  ``f = (1/2 pi) (pi/L)^2 sqrt(EI / rho A) sqrt(1 + T L^2 / (pi^2 EI))``;
* :func:`long_wave_speed` -- the speed of an axial or torsional wave many cells long, for
  which the cell is a chain of springs in series (its segments) carrying the cell's mass or
  polar inertia, ``c = L / sqrt((sum l_i / k_i) (sum m_i l_i))``.
"""

from __future__ import annotations

import math
from typing import cast

from .. import checks
from .cell import UnitCell

__all__ = ["long_wave_speed", "pinned_span_hz"]


def _check_cell(cell) -> UnitCell:
    if not isinstance(cell, UnitCell):
        raise TypeError(f"cell must be a UnitCell, got {type(cell).__name__}")
    return cell


def pinned_span_hz(cell: UnitCell, tension: float = 0.0) -> float:
    """First frequency (Hz) of the cell's first segment as a pinned-pinned beam one cell long
    under the axial ``tension`` (N, tension positive).

    Raises
    ------
    TypeError
        If ``cell`` is not a UnitCell.
    ValueError
        If ``tension`` is not finite or so compressive that the span buckles.
    """
    cell = _check_cell(cell)
    tension = checks.real("tension", tension)
    pipe = cell.segments[0]
    ei = pipe.material.youngs_modulus * pipe.section.second_moment_y
    rho_a = pipe.material.density * pipe.section.area
    k = math.pi / cell.length
    omega2 = (ei * k**4 + tension * k**2) / rho_a
    if omega2 <= 0.0:
        raise ValueError(
            f"tension must be above the buckling load {-ei * k**2:.6g} N of the span, "
            f"got {tension:.6g} N"
        )
    return math.sqrt(omega2) / (2 * math.pi)


def long_wave_speed(cell: UnitCell, family: str) -> float:
    """Speed (m/s) of an axial or torsional wave much longer than the cell.

    Parameters
    ----------
    cell : UnitCell
    family : {"axial", "torsional"}
        Axial: stiffness ``EA``, inertia ``rho A`` per metre; torsional: ``GJ`` and
        ``rho J_p``.

    Raises
    ------
    TypeError
        If ``cell`` is not a UnitCell.
    ValueError
        If ``family`` is not "axial" or "torsional".
    """
    cell = _check_cell(cell)
    family = checks.choice("family", family, ("axial", "torsional"))
    compliance = 0.0
    inertia = 0.0
    for seg in cell.segments:
        mat, sec = seg.material, seg.section
        if family == "axial":
            stiff, per_m = mat.youngs_modulus * sec.area, mat.density * sec.area
        else:
            stiff = cast(float, mat.shear_modulus) * sec.torsion_constant  # set by Material
            per_m = mat.density * sec.polar_second_moment
        compliance += seg.length / stiff
        inertia += per_m * seg.length
    return cell.length / math.sqrt(compliance * inertia)
