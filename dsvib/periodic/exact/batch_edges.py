"""The result of :func:`~.batch.batch_band_edges_hz`: the stop bands of N designs at R
speeds as flat arrays, one row per band."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ... import checks
from ..cell import WHIRLS


@dataclass(frozen=True)
class BatchEdges:
    """Stop bands of N designs at R speeds, one row per band (flat arrays, length m).

    Attributes
    ----------
    design, rpm_index : ndarray of int (m,)
        Which design (row of the :class:`SegmentArrays`) and which speed of ``rpm``.
    family, whirl : ndarray of object (m,)
        Wave family and whirl direction (None at rest and for axial and torsional waves).
    lower_hz, upper_hz : ndarray (m,)
        Band edges in Hz. Where ``above_fmax`` is True the band was not followed beyond
        ``fmax_hz`` (``clip=True``): ``upper_hz`` is then ``fmax_hz``, and the true upper
        edge lies above it; it is not an edge.
    above_fmax : ndarray of bool (m,)
    rpm : ndarray (R,)
    fmax_hz : float
    precision : ndarray of object (N,)
        "double" or "extended", per design.
    """

    design: np.ndarray
    rpm_index: np.ndarray
    family: np.ndarray
    whirl: np.ndarray
    lower_hz: np.ndarray
    upper_hz: np.ndarray
    above_fmax: np.ndarray
    rpm: np.ndarray
    fmax_hz: float
    families: tuple[str, ...]
    precision: np.ndarray

    def __len__(self) -> int:
        return self.design.size

    def edges(self, design: int, rpm_index: int, family: str, whirl: str | None = None):
        """(k, 2) edges in Hz of one design, speed, family and whirl direction."""
        sel = self._select(design, rpm_index, family, whirl)
        return np.stack([self.lower_hz[sel], self.upper_hz[sel]], axis=-1)

    def _select(self, design, rpm_index, family, whirl):
        return (
            (self.design == design)
            & (self.rpm_index == rpm_index)
            & (self.family == family)
            & (self.whirl == whirl)
        )

    def covers(self, lower_hz, upper_hz) -> np.ndarray:
        """(N, R) bool: at each speed, [lower_hz, upper_hz] (scalars or (R,) arrays, one
        target per speed) lies inside one stop band of every family and whirl direction of
        the batch (an open band counts up to ``fmax_hz``; a target above it is an error)."""
        r = self.rpm.size
        lo = np.broadcast_to(checks.finite_array("lower_hz", np.asarray(lower_hz, float)), (r,))
        hi = np.broadcast_to(checks.finite_array("upper_hz", np.asarray(upper_hz, float)), (r,))
        if (hi > self.fmax_hz).any() or (lo > hi).any() or (lo < 0.0).any():
            raise ValueError(
                f"targets must satisfy 0 <= lower_hz <= upper_hz <= fmax_hz ({self.fmax_hz:g})"
            )
        keys = [
            (f, w) for f in self.families for w in ((None, *WHIRLS) if f == "lateral" else (None,))
        ]
        hit = np.zeros((self.precision.size, r, len(keys)), dtype=bool)
        inside = (self.lower_hz <= lo[self.rpm_index]) & (self.upper_hz >= hi[self.rpm_index])
        for k, (f, w) in enumerate(keys):
            sel = inside & (self.family == f) & (self.whirl == w)
            hit[self.design[sel], self.rpm_index[sel], k] = True
        spinning = self.rpm != 0.0
        need = np.array(
            [[f != "lateral" or ((w is None) != s) for (f, w) in keys] for s in spinning]
        )
        return np.all(hit | ~need[None], axis=-1)

    def to_frame(self):
        """A pandas DataFrame, one row per band."""
        import pandas as pd

        return pd.DataFrame(
            {
                "design": self.design,
                "rpm": self.rpm[self.rpm_index],
                "family": self.family,
                "whirl": self.whirl,
                "lower_hz": self.lower_hz,
                "upper_hz": self.upper_hz,
                "above_fmax": self.above_fmax,
            }
        )

    def table(self) -> str:
        """One line per band; an upper edge above ``fmax_hz`` (not followed) shows as
        "> fmax"."""
        df = self.to_frame()
        df["whirl"] = [w or "-" for w in self.whirl]
        df["upper_hz"] = [
            f"> {self.fmax_hz:g}" if o else f"{u:.4f}"
            for u, o in zip(self.upper_hz, self.above_fmax, strict=True)
        ]
        df["lower_hz"] = [f"{x:.4f}" for x in self.lower_hz]
        return df.to_string(index=False)
