"""One design variable stepped through values, the rest kept: the attenuation over a target.

:func:`insert_length_scan` keeps a design's diameters, spacing and material and steps its
insert length; at each length it computes the complex band structure of the lateral family
at one speed (both whirls; the finite-element path, as a reader's own cell would be), and
reads the least attenuation over the target interval and at its two ends. The result draws
itself as a figure with a slider over the precomputed lengths (it works in the static book,
no kernel), and gives a table.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import checks
from ..periodic import complex_band_structure
from .candidate import Design
from .evaluate import added_mass_per_m, build_cell
from .spec import DesignSpec, load_design


@dataclass(frozen=True)
class LengthScan:
    """The lateral attenuation of a design at several insert lengths.

    Attributes
    ----------
    design : Design
        The design whose length is stepped (its own length is among ``lengths``).
    lengths : tuple of float
        Insert lengths (m), ascending.
    rpm : float
    hz : ndarray
        Frequencies of the curves (Hz).
    target_hz : (float, float)
        The interval read (Hz); both ends are in ``hz``.
    added_mass_kg_per_m : tuple of float
        Per length.
    attenuation_db : tuple of dict
        Per length, ``{whirl: attenuation (dB per cell) at hz}``.
    """

    design: Design
    lengths: tuple[float, ...]
    rpm: float
    hz: np.ndarray = field(repr=False)
    target_hz: tuple[float, float]
    added_mass_kg_per_m: tuple[float, ...]
    attenuation_db: tuple[dict, ...] = field(repr=False)

    def _least(self, mask) -> list[float]:
        return [min(float(a[mask].min()) for a in att.values()) for att in self.attenuation_db]

    def table(self):
        """A pandas DataFrame indexed by insert length (m): the added mass, the least
        attenuation over the target (either whirl) and the least at each of its ends."""
        import pandas as pd

        lo, hi = self.target_hz
        inside = (self.hz >= lo) & (self.hz <= hi)
        return pd.DataFrame(
            {
                "insert length (m)": self.lengths,
                "added mass (kg/m)": self.added_mass_kg_per_m,
                f"least dB/cell over {lo:g}-{hi:g} Hz": self._least(inside),
                f"at {lo:g} Hz": self._least(self.hz == lo),
                f"at {hi:g} Hz": self._least(self.hz == hi),
            }
        ).set_index("insert length (m)")

    def plot(self):
        """A plotly figure with a slider over the lengths, the target shaded, opening at the
        design's own length."""
        from ..figures import TEMPLATE
        from ..plotting import SliderStep, slider_figure, stop_band_shapes

        steps = [
            SliderStep(
                f"{1e3 * li:.0f} mm ({m:.1f} kg/m)",
                [
                    {"type": "scatter", "x": self.hz, "y": a, "mode": "lines", "name": _name(w)}
                    for w, a in att.items()
                ],
            )
            for li, m, att in zip(
                self.lengths, self.added_mass_kg_per_m, self.attenuation_db, strict=True
            )
        ]
        lo, hi = self.target_hz
        return slider_figure(
            steps,
            prefix="insert length: ",
            active=self.lengths.index(self.design.insert_length),
            layout={
                "template": TEMPLATE,
                "title": f"Least attenuated lateral wave at {self.rpm:g} rpm",
                "xaxis_title": "frequency (Hz)",
                "yaxis_title": "attenuation (dB per cell)",
                "shapes": stop_band_shapes([[lo, hi]], axis="x"),
            },
        )


def insert_length_scan(
    spec: DesignSpec | str,
    design: Design,
    lengths,
    rpm: float,
    hz,
    target_hz: tuple[float, float],
    fmax_hz: float | None = None,
) -> LengthScan:
    """Step ``design``'s insert length through ``lengths`` (m; the design's own length is
    added), at ``rpm``, and read the lateral attenuation over ``target_hz`` (both ends must
    be among ``hz``). ``fmax_hz`` sizes the FE mesh (default: the highest of ``hz``)."""
    spec = load_design(spec)
    if not isinstance(design, Design):
        raise TypeError(f"design must be a Design, got {type(design).__name__}")
    rpm = checks.non_negative("rpm", rpm)
    hz = checks.finite_array("hz", hz, ndim=1)
    if hz.size < 2 or (hz < 0.0).any():
        raise ValueError("hz must hold two or more frequencies >= 0 Hz")
    if len(target_hz) != 2:
        raise ValueError(f"target_hz must be (lower, upper) in Hz; got {target_hz!r}")
    lo = checks.non_negative("target_hz[0]", target_hz[0])
    hi = checks.non_negative("target_hz[1]", target_hz[1])
    if not lo < hi or not np.isin([lo, hi], hz).all():
        raise ValueError(
            f"target_hz must be (lower, upper) with lower < upper, both among hz; got {target_hz!r}"
        )
    values = sorted({*(checks.positive("lengths", li) for li in lengths), design.insert_length})
    fmax = float(hz.max()) if fmax_hz is None else checks.positive("fmax_hz", fmax_hz)
    masses, curves = [], []
    for li in values:
        d = Design(
            design.insert_outer_diameter,
            design.insert_inner_diameter,
            li,
            design.cell_length,
            design.insert_material,
        )
        cbs = complex_band_structure(
            build_cell(spec, d, fmax_hz=fmax), hz, rpm=rpm, families="lateral"
        )
        masses.append(added_mass_per_m(spec, d))
        curves.append({w.whirl: np.asarray(w.attenuation_db) for w in cbs})
    return LengthScan(design, tuple(values), rpm, hz, (lo, hi), tuple(masses), tuple(curves))


def _name(whirl: str | None) -> str:
    return f"{whirl} whirl" if whirl else "lateral"
