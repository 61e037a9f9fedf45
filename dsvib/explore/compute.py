"""The explorer's computation: from a :class:`~dsvib.explore.model.Design` to everything it shows.

:func:`explore` returns an :class:`Exploration`:

* the dispersion curves omega_s(kL) of the unit cell (:func:`dsvib.periodic.dispersion`),
* the attenuation per cell of the least attenuated wave
  (:func:`dsvib.periodic.complex_band_structure`),
* the stop bands of every wave family (:func:`dsvib.periodic.stop_bands`), and
* the receptance of the finite periodic string (exact: :func:`.string_frf.exact_string_frf`;
  finite-element: :func:`dsvib.frequency_response`): a force at the lower end, the response
  a quarter of a cell below the top (non-collocated).

The finite string is built like the lab string of Table 3.1: the cells hang from a clamp at
the top, shaft first, and a pin (v = w = 0) holds the string where its last insert begins.
Its receptance includes a structural loss factor (default 1 %), which sets the height of the
resonance peaks but not where the stop bands are.

Speed. Results are cached (:data:`CACHE_SIZE` designs), so a slider moved back to a value it
had costs nothing; ``bench/bench_explore.py`` times a fresh design.
:data:`WAVE_METHOD` selects the solver: ``"exact"`` (default), the closed-form solution of a
chain of uniform segments (:mod:`dsvib.periodic.exact`), which every explorer design is, for
the bands, the attenuation and the finite string's receptance
(:func:`dsvib.explore.string_frf.exact_string_frf`: no mesh, the N identical cells condensed
by repeated doubling, so the full-scale string of 300 cells costs about as much as the lab
one); ``None`` is the finite-element route throughout (:mod:`dsvib.periodic` cell,
:func:`dsvib.frequency_response` on :meth:`Design.string`, one banded solve per frequency),
which converges to the exact receptance as the mesh is refined. The dispersion curves are
finite-element results either way.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .. import checks as _checks
from ..analysis import Damping, FRFResult, frequency_response
from ..periodic import (
    FAMILIES,
    ComplexBandStructure,
    DispersionResult,
    StopBands,
    complex_band_structure,
    dispersion,
    stop_bands,
)
from ..periodic.exact.spin import check_spin, spin_limit_rpm
from . import figures
from .model import Design
from .string_frf import exact_string_frf

__all__ = [
    "AUTO_HZ_POINTS",
    "CACHE_SIZE",
    "FRF_DOF",
    "WAVE_METHOD",
    "Exploration",
    "default_hz_points",
    "explore",
    "live_mesh",
]

WAVE_METHOD: str | None = "exact"
"""``method`` passed to :func:`~dsvib.periodic.stop_bands` and
:func:`~dsvib.periodic.complex_band_structure` ("exact": the segment solution; None: their
default, the FE cell)."""

CACHE_SIZE = 64
"""Explorations kept in memory (a few hundred kB each)."""

FRF_DOF = {"lateral": "v", "axial": "u", "torsional": "theta_x"}
"""The DOF forced and measured in the FRF of each wave family."""


@dataclass(frozen=True)
class Exploration:
    """Everything the explorer shows for one design.

    Attributes
    ----------
    design : Design
    family : {"lateral", "axial", "torsional"}
        The family of the dispersion curves, the attenuation and the FRF.
    dispersion : DispersionResult
    attenuation : ComplexBandStructure
        On the FRF's frequency grid.
    bands : StopBands
        Every family (the table lists them all).
    frf : FRFResult
        Receptance of the finite string, force at ``force``, response at ``response``.
    force, response : (position in m, DOF)
    """

    design: Design
    family: str
    dispersion: DispersionResult = field(repr=False)
    attenuation: ComplexBandStructure = field(repr=False)
    bands: StopBands = field(repr=False)
    frf: FRFResult = field(repr=False)
    force: tuple
    response: tuple

    @property
    def hz(self) -> np.ndarray:
        return self.frf.hz

    @property
    def frf_db(self) -> np.ndarray:
        """Receptance magnitude in dB re 1 SI unit (m/N or rad/(N m))."""
        return self.frf.magnitude_db()[:, 0]

    def family_bands(self) -> StopBands:
        """The stop bands of the explored family."""
        return self.bands.select(self.family)

    def band_rows(self) -> list[dict]:
        """One dict per stop band: family, whirl, edges, width, attenuation per cell and
        across the string (max dB per cell times the number of cells)."""
        n = self.design.cells
        return [
            {
                "family": b.family,
                "whirl": b.whirl,
                "lower_hz": b.lower_hz,
                "upper_hz": b.upper_hz,
                "width_hz": b.width_hz,
                "max_db_per_cell": b.max_attenuation_db,
                "max_db_string": n * b.max_attenuation_db,
            }
            for b in self.bands
        ]

    def band_table_html(self) -> str:
        """The stop-band table as a small HTML table."""
        head = (
            "<tr><th>family</th><th>whirl</th><th>lower (Hz)</th><th>upper (Hz)</th>"
            "<th>width (Hz)</th><th>max dB/cell</th>"
            f"<th>max dB over {self.design.cells} cells</th></tr>"
        )
        rows = "".join(
            f"<tr><td>{r['family']}</td><td>{r['whirl'] or '–'}</td>"
            f"<td>{r['lower_hz']:.2f}</td><td>{r['upper_hz']:.2f}</td>"
            f"<td>{r['width_hz']:.2f}</td><td>{r['max_db_per_cell']:.2f}</td>"
            f"<td>{r['max_db_string']:.0f}</td></tr>"
            for r in self.band_rows()
        )
        if not rows:
            rows = (
                "<tr><td colspan='7'>no stop band starts below "
                f"{self.design.fmax_hz:g} Hz</td></tr>"
            )
        return (
            "<table class='dsvib-bands' style='border-collapse:collapse;font-size:90%'>"
            f"{head}{rows}</table>"
        )

    def shapes(self) -> list[dict]:
        """Shaded stop bands of the explored family (frequency on y)."""
        return figures.band_shapes(self)

    def traces(self, visible: bool = True) -> list:
        """The plotly traces of :meth:`figure` (dispersion on x/y, attenuation on x2/y2,
        FRF on x3/y3)."""
        return figures.traces(self, visible)

    def title(self) -> str:
        return figures.title(self)

    def figure(self, height: int = 480, frf_span_db: float = 160.0):
        """Dispersion curves, attenuation per cell and the finite string's FRF side by side
        (:func:`dsvib.explore.figures.exploration_figure`)."""
        return figures.exploration_figure(self, height, frf_span_db)


LIVE_ELEMENTS_PER_WAVELENGTH = 10
"""Shaft elements per bending wavelength at ``fmax_hz`` in :func:`live_mesh`. On the lab string
(20 instead of 50 elements per shaft) every stop-band edge up to 700 Hz moves by less than
0.1 % (``tests/test_explore.py`` checks it)."""


def bending_wavelength(design: Design, hz: float) -> float:
    """Bending wavelength of the shaft in m at ``hz``: 2 pi (EI / (rho A omega^2))^(1/4)."""
    sec, mat = design.shaft_section, design.material
    omega = 2 * np.pi * _checks.positive("hz", hz)
    ei, rho_a = mat.youngs_modulus * sec.second_moment_y, mat.density * sec.area
    return float(2 * np.pi * (ei / (rho_a * omega**2)) ** 0.25)


def live_mesh(design: Design, per_wavelength: int = LIVE_ELEMENTS_PER_WAVELENGTH) -> Design:
    """The design with its shaft meshed no finer than ``per_wavelength`` elements per bending
    wavelength at ``fmax_hz`` (never finer than it was, at least 4 elements): what the live
    explorer computes, a few times faster than the dissertation's 50 elements per lab shaft."""
    span = design.cell_length - design.insert_length
    n = int(np.ceil(per_wavelength * span / bending_wavelength(design, design.fmax_hz)))
    n = max(4, n)
    return design if n >= design.shaft_elements else design.with_(shaft_elements=n)


def spin_limit(design: Design) -> float:
    """The largest |rpm| the explorer computes for ``design`` (the exact kernel's limit,
    :mod:`dsvib.periodic.exact.spin`): beyond it the bands cannot be guaranteed."""
    mat, li = design.material, design.insert_length
    return min(
        float(
            spin_limit_rpm(length, mat.youngs_modulus * sec.second_moment_y, mat.density * sec.area)
        )
        for length, sec in (
            (design.cell_length - li, design.shaft_section),
            (li, design.insert_section),
        )
    )


def _frf_points(design: Design) -> tuple[float, float]:
    """Force at the lower end; response at the shaft node nearest a quarter cell below the
    top (positions in m)."""
    h = (design.cell_length - design.insert_length) / design.shaft_elements
    k = min(design.shaft_elements, max(1, int(round(0.25 * design.cell_length / h))))
    return design.length, k * h


AUTO_HZ_POINTS = ((1000, 300), (None, 200))
"""Default frequency count of :func:`explore` by the finite string's element count: up to
1000 elements 300 frequencies, beyond that 200 (on the FE route each costs a banded solve of
the string; the exact route hardly depends on the count)."""


def default_hz_points(design: Design) -> int:
    """The frequency count :func:`explore` uses when none is given."""
    n = design.cells * (design.shaft_elements + design.insert_elements)
    for limit, points in AUTO_HZ_POINTS:
        if limit is None or n <= limit:
            return points
    raise AssertionError("unreachable")  # pragma: no cover


def explore(
    design: Design,
    family: str = "lateral",
    kl_points: int = 41,
    hz_points: int | None = None,
    loss_factor: float = 0.01,
) -> Exploration:
    """Bands, dispersion, attenuation and FRF of a design.

    Parameters
    ----------
    design : Design
    family : {"lateral", "axial", "torsional"}
        Family of the dispersion curves, attenuation and FRF (the band table has all).
    kl_points : int
        kL samples of the dispersion curves in [0, pi] (>= 2).
    hz_points : int, optional
        Frequencies of the attenuation and the FRF, equally spaced up to ``fmax_hz``
        (default :func:`default_hz_points`: 300, or 200 for strings of over 1000 elements).
    loss_factor : float
        Structural loss factor of the finite string (>= 0).

    Returns
    -------
    Exploration
    """
    if not isinstance(design, Design):
        raise TypeError(f"design must be a Design, got {type(design).__name__}")
    _checks.choice("family", family, FAMILIES)
    kl_points = _checks.positive_int("kl_points", kl_points)
    if hz_points is None:
        hz_points = default_hz_points(design)
    hz_points = _checks.positive_int("hz_points", hz_points)
    if kl_points < 2 or hz_points < 2:
        raise ValueError("kl_points and hz_points must be integers >= 2")
    eta = _checks.non_negative("loss_factor", loss_factor)
    check_spin(design.rpm, spin_limit(design))
    return _explore(design, family, kl_points, hz_points, eta, WAVE_METHOD)


@functools.lru_cache(maxsize=CACHE_SIZE)
def _explore(
    design: Design, family: str, kl_points: int, hz_points: int, eta: float, method: str | None
) -> Exploration:
    waves: dict[str, Any] = {} if method is None else {"method": method}
    cell = design.cell()
    fmax = design.fmax_hz
    disp = dispersion(cell, rpm=design.rpm, kl=kl_points, fmax_hz=fmax, families=(family,))
    bands = stop_bands(cell, rpm=design.rpm, fmax_hz=fmax, **waves)
    hz = np.linspace(fmax / hz_points, fmax, hz_points)
    cbs = complex_band_structure(cell, hz, rpm=design.rpm, families=(family,), **waves)
    f_at, r_at = _frf_points(design)
    dof = FRF_DOF[family]
    if method == "exact":
        try:
            frf = exact_string_frf(design, family, hz, r_at, eta)
        except np.linalg.LinAlgError:  # undamped, exactly at a natural frequency
            frf = None
        if frf is not None and np.all(np.isfinite(frf.receptance)):
            return Exploration(design, family, disp, cbs, bands, frf, frf.force, frf.responses[0])
        # otherwise the FE route below: it names the singular frequency
    string = design.string()
    force = (float(string.nodes[string.node_at(f_at)]), dof)
    response = (float(string.nodes[string.node_at(r_at)]), dof)
    frf = frequency_response(
        string,
        hz,
        force=force,
        response=[response],
        rpm=design.rpm,
        damping=Damping.structural(eta) if eta > 0 else None,
    )
    return Exploration(design, family, disp, cbs, bands, frf, force, response)
