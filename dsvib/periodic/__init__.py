"""Periodic drill strings: unit cells, transfer matrices, Bloch waves and stop bands (Chapter 3).

The solver only: it serves any cell. The dissertation's own cells (Tables 3.1 and 3.3) and
the comparison with Table 3.2 live in :mod:`dsvib.dissertation.chapter3`.

Building a cell
    :class:`UnitCell` (``UnitCell.with_insert(...)``).
Section 3.2, transfer matrices
    :func:`face_stiffness` (the cell's dynamic stiffness condensed to its faces),
    :func:`transfer_matrices` (Eq. 3.7), :func:`bloch_multipliers` (lambda = e^mu).
Section 3.3, Bloch waves with gyroscopic coupling
    :func:`bloch_matrices` (Eqs. 3.18-3.20), :func:`dispersion` (the kL sweep, Figs. 3.9-3.10).
Beyond the dissertation, the complex band structure
    :func:`complex_band_structure`: alpha(omega), beta(omega) per family and, spinning, per
    whirl direction; alpha in nepers and dB per cell.
Stop bands
    :func:`stop_bands` -> :class:`StopBands` of :class:`StopBand` (edges bracketed to under
    1e-4 Hz); :func:`stop_bands_from_dispersion`.
No mesh: cells of uniform segments
    :mod:`dsvib.periodic.exact` (``method="exact"`` of :func:`stop_bands` and
    :func:`complex_band_structure`; ``exact.band_edges_hz``, ``exact.all_band_edges_hz`` and
    ``exact.attenuation`` for optimisers): closed-form segment matrices, edges to ~1e-10.
Estimates that explain the bands
    :mod:`dsvib.periodic.estimates`: the pinned span of a tensioned pipe one cell long
    (the Bragg frequency of bending waves) and the long-wave speed of axial and torsional
    waves.

The modules are layered cell -> waves -> transfer -> bloch -> bands (complex_bands beside
bands), with the result objects in :mod:`~dsvib.periodic.results`, which imports no solver;
nothing imports back up the chain. :mod:`~dsvib.periodic.reference_dense` is a dense
reference implementation for tests and benchmarks. :mod:`~dsvib.periodic.exact` sits beside
bands (it uses cell, waves, transfer and results; bands and complex_bands import it lazily).

Every analysis treats the axial, torsional and lateral families separately (an axisymmetric
cell does not couple them), and the lateral family of a spinning cell as two real problems,
forward and backward whirl, in circular whirl coordinates r = v + i w.
"""

from .bands import stop_band_edges_hz, stop_bands, stop_bands_from_dispersion
from .bloch import bloch_frequencies_hz, dispersion, kl_grid
from .cell import FAMILIES, WHIRLS, FamilyMatrices, UnitCell
from .complex_bands import ComplexBandStructure, WaveAttenuation, complex_band_structure
from .reduced import BlochMatrices, BlochModes, bloch_matrices, bloch_modes
from .results import (
    DB_PER_NEPER,
    MIN_WIDTH_HZ,
    DispersionCurves,
    DispersionResult,
    StopBand,
    StopBands,
)
from .transfer import (
    FaceStiffness,
    bloch_multipliers,
    face_stiffness,
    reciprocity_error,
    transfer_matrices,
)
from .waves import WaveProblem, wave_problems

__all__ = [
    "DB_PER_NEPER",
    "FAMILIES",
    "MIN_WIDTH_HZ",
    "WHIRLS",
    "BlochMatrices",
    "BlochModes",
    "ComplexBandStructure",
    "DispersionCurves",
    "DispersionResult",
    "FaceStiffness",
    "FamilyMatrices",
    "StopBand",
    "StopBands",
    "UnitCell",
    "WaveAttenuation",
    "WaveProblem",
    "bloch_frequencies_hz",
    "bloch_matrices",
    "bloch_modes",
    "bloch_multipliers",
    "complex_band_structure",
    "dispersion",
    "face_stiffness",
    "kl_grid",
    "reciprocity_error",
    "stop_band_edges_hz",
    "stop_bands",
    "stop_bands_from_dispersion",
    "transfer_matrices",
    "wave_problems",
]
