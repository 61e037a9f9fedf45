"""Where a finite periodic string blocks a wave: ranges read off forced responses.

A stop band of the unit cell predicts where the *finite* string stops a wave; the forced
response shows where it actually does. The helpers here read that off:

* :func:`blocked_range` -- the run of frequencies around the deepest point where the periodic
  string's response lies more than a threshold below the conventional string's;
* :func:`circular_receptance_db` -- the forward and backward whirl parts of a lateral response
  to a force in one plane, :math:`H_v \\pm i H_w`;
* :func:`compare_ranges` -- frequency ranges set against a reference range, in percent;
* :func:`band_levels` -- the largest response of each string in the middle of each stop band,
  and how far the periodic string lies below the conventional one there;
* :func:`peak_between` -- the largest response in a frequency range, and where it is.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from . import checks as _checks
from .analysis import frequency_response

__all__ = [
    "band_levels",
    "blocked_range",
    "circular_receptance_db",
    "compare_ranges",
    "peak_between",
]


def blocked_range(hz, drop_db, threshold_db: float = 40.0) -> tuple[float, float]:
    """The frequencies around the deepest point of ``drop_db`` where it is below ``-threshold_db``.

    Parameters
    ----------
    hz : array (n,)
        Increasing frequencies (Hz).
    drop_db : array (n,)
        Periodic minus conventional response (dB) at those frequencies.
    threshold_db : float
        How far below the conventional string the periodic one must be to count as blocked.

    Returns
    -------
    (float, float)
        First and last frequency of the blocked run (Hz).

    Raises
    ------
    ValueError
        If the arrays differ in length, are not finite, ``hz`` is not increasing, the threshold
        is not positive, or no frequency is blocked.
    """
    hz = _checks.finite_array("hz", hz, ndim=1)
    drop = _checks.finite_array("drop_db", drop_db, ndim=1)
    threshold = _checks.positive("threshold_db", threshold_db)
    if hz.size != drop.size or hz.size == 0:
        raise ValueError(
            f"hz and drop_db must have the same non-zero length, got {hz.size} and {drop.size}"
        )
    if np.any(np.diff(hz) <= 0):
        raise ValueError("hz must be strictly increasing")
    ok = drop < -threshold
    lo = hi = int(np.argmin(drop))
    if not ok[lo]:
        raise ValueError(
            f"no frequency is blocked: the deepest drop is {drop[lo]:.1f} dB, "
            f"not below -{threshold:g} dB"
        )
    while lo > 0 and ok[lo - 1]:
        lo -= 1
    while hi < hz.size - 1 and ok[hi + 1]:
        hi += 1
    return float(hz[lo]), float(hz[hi])


def circular_receptance_db(
    string, hz, *, force_at: float, response_at: float, rpm: float = 0.0, damping=None
) -> dict[str, np.ndarray]:
    """Forward and backward whirl responses to a lateral force in the v direction.

    A force in one plane excites both whirl directions; the complex combinations
    :math:`H_v + i H_w` (forward) and :math:`H_v - i H_w` (backward) of the two lateral
    receptances at the response point separate them.

    Parameters
    ----------
    string : DrillString
    hz : array
        Frequencies (Hz).
    force_at, response_at : float
        Positions along the string (m) of the force and of the response.
    rpm : float
        Spin speed.
    damping : Damping, optional

    Returns
    -------
    dict
        ``{"forward": dB array, "backward": dB array}`` (dB re 1 m/N).
    """
    r = frequency_response(
        string,
        hz,
        force=(force_at, "v"),
        response=[(response_at, "v"), (response_at, "w")],
        rpm=rpm,
        damping=damping,
    )
    hv, hw = r.receptance[:, 0], r.receptance[:, 1]
    return {
        "forward": 20.0 * np.log10(np.abs(hv + 1j * hw)),
        "backward": 20.0 * np.log10(np.abs(hv - 1j * hw)),
    }


def compare_ranges(
    ranges: Sequence[tuple],
    reference_hz: tuple[float, float],
    index: Sequence[str] = ("model", "axial force"),
) -> pd.DataFrame:
    """Frequency ranges against a reference range, with the differences in percent.

    Parameters
    ----------
    ranges : sequence of tuples
        ``(*labels, lower_hz, upper_hz)``, one per range, with one label per ``index`` name.
    reference_hz : (float, float)
        The reference range, e.g. the dissertation's (25, 35) Hz.
    index : sequence of str
        Names of the label columns.

    Returns
    -------
    pandas.DataFrame
        Lower and upper edges, their % differences to the reference and the larger of the two.
    """
    ref_lo, ref_hi = (_checks.positive("reference_hz", v) for v in reference_hz)
    width = len(index) + 2
    for r in ranges:
        if len(r) != width:
            raise ValueError(
                f"each range must have {width} entries ({', '.join(index)}, "
                f"lower, upper), got {r!r}"
            )
    df = pd.DataFrame([tuple(r) for r in ranges], columns=[*index, "lower (Hz)", "upper (Hz)"])
    lo_name, hi_name = f"lower vs {ref_lo:g} Hz (%)", f"upper vs {ref_hi:g} Hz (%)"
    df[lo_name] = 100.0 * (df["lower (Hz)"].astype(float) / ref_lo - 1.0)
    df[hi_name] = 100.0 * (df["upper (Hz)"].astype(float) / ref_hi - 1.0)
    df["largest |difference| (%)"] = df[[lo_name, hi_name]].abs().max(axis=1)
    return df.set_index(list(index))


def _levels_on_grid(hz, level_db, name: str) -> tuple[np.ndarray, np.ndarray]:
    hz = _checks.finite_array("hz", hz, ndim=1)
    level = _checks.finite_array(name, level_db, ndim=1)
    if level.shape != hz.shape:
        raise ValueError(
            f"{name} must have one value per frequency of hz ({hz.size}), got {level.size}"
        )
    return hz, level


def band_levels(hz, conventional_db, periodic_db, bands, middle: float = 0.5) -> pd.DataFrame:
    """The largest response of both strings in the middle of each stop band, in dB.

    Parameters
    ----------
    hz : array_like
        The frequency grid (Hz) of both responses.
    conventional_db, periodic_db : array_like
        The responses (dB) of the conventional and the periodic string on ``hz``.
    bands : iterable of StopBand
        The stop bands of the cell; a band that does not close inside the grid is left out.
    middle : float
        The share of each band's width that is searched, centred in the band (0.5: the middle
        half, away from the edges, where the finite string's resonances sit).

    Returns
    -------
    pandas.DataFrame
        One row per band, indexed by its edges ("lower–upper", Hz): the largest level of
        each string there and "periodic − conventional (dB)".

    Raises
    ------
    ValueError
        If the responses do not match the grid, are not finite, or ``middle`` is not in
        (0, 1], or the middle of a band holds no grid point.
    """
    hz, conv = _levels_on_grid(hz, conventional_db, "conventional_db")
    _, per = _levels_on_grid(hz, periodic_db, "periodic_db")
    middle = _checks.positive("middle", middle)
    if middle > 1.0:
        raise ValueError(f"middle must be in (0, 1], got {middle!r}")
    rows = []
    for b in bands:
        if b.upper_hz > hz[-1]:
            continue
        margin = 0.5 * (1.0 - middle) * b.width_hz
        inside = (hz > b.lower_hz + margin) & (hz < b.upper_hz - margin)
        if not inside.any():
            raise ValueError(
                f"the grid has no frequency in the middle of the band "
                f"{b.lower_hz:.2f}–{b.upper_hz:.2f} Hz; refine hz"
            )
        rows.append(
            {
                "band (Hz)": f"{b.lower_hz:.2f}–{b.upper_hz:.2f}",
                "conventional (dB)": float(conv[inside].max()),
                "periodic (dB)": float(per[inside].max()),
            }
        )
    out = pd.DataFrame(rows, columns=["band (Hz)", "conventional (dB)", "periodic (dB)"])
    out = out.set_index("band (Hz)")
    out["periodic − conventional (dB)"] = out["periodic (dB)"] - out["conventional (dB)"]
    return out


def peak_between(hz, level_db, lower_hz: float, upper_hz: float) -> tuple[float, float]:
    """``(frequency, level)`` of the largest ``level_db`` strictly between the two frequencies.

    Raises
    ------
    ValueError
        If the range is empty, inverted, or holds no frequency of the grid.
    """
    hz, level = _levels_on_grid(hz, level_db, "level_db")
    lo, hi = _checks.real("lower_hz", lower_hz), _checks.real("upper_hz", upper_hz)
    if not lo < hi:
        raise ValueError(f"lower_hz must be below upper_hz, got {lo!r} and {hi!r}")
    inside = (hz > lo) & (hz < hi)
    if not inside.any():
        raise ValueError(f"no frequency of hz lies between {lo:g} and {hi:g} Hz")
    i = int(np.argmax(np.where(inside, level, -np.inf)))
    return float(hz[i]), float(level[i])
