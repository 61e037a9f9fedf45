"""Formatting of result tables for the book: fixed decimals, named sources, units.

The chapters print comparison tables (dsvib against the dissertation and its references) as
pandas data frames of text, so that every column shows the same number of decimals and a
missing entry is blank rather than ``NaN``. The helpers here do that formatting once:

* :func:`fixed` -- numbers as text with a fixed number of decimals;
* :func:`comparison_frame` -- a :class:`~dsvib.validation.ComparisonTable`-like object (any
  object with ``to_records()``) as such a frame, with the dissertation's numbered references
  renamed to the book's own names (:data:`SOURCE_NAMES`);
* :func:`rig_comparison_frame` -- a lab-rig comparison table (``records()`` and ``mae()``)
  with its % errors and a mean-absolute-error row;
* :func:`rig_reference_frame` -- the % difference of each lab-rig model to each reference
  column (the dissertation's MATLAB model, ANSYS, the experiment), with an MAE row;
* :func:`quantity` -- a named model parameter with its SI unit, for a table cell.

Only pandas and the objects' own methods are used: the module imports nothing else from
dsvib, so it does not care where the result classes live.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import pandas as pd

__all__ = [
    "PARAMETER_UNITS",
    "SOURCE_NAMES",
    "comparison_frame",
    "fixed",
    "fixed_text",
    "quantity",
    "rename_sources",
    "rig_comparison_frame",
    "rig_reference_frame",
]

#: How :func:`rig_reference_frame` names the reference columns of a lab-rig table.
RIG_REFERENCE_NAMES: dict[str, str] = {
    "dissertation": "MATLAB",
    "ANSYS": "ANSYS",
    "experiment": "experiment",
}

#: The dissertation names two of its sources by the number in its own reference list; the book
#: names them by their authors (see book/references.bib), so that "[11]" in a table is not
#: read as entry 11 of this book's bibliography.
SOURCE_NAMES: dict[str, str] = {
    "[11]": "Khulief & Al-Naser",
    "[27]": "hanging-beam study",
}

#: Model parameters that appear in tables: (label, unit, scale from SI to the unit shown).
PARAMETER_UNITS: dict[str, tuple[str, str, float]] = {
    "rotational_stiffness": ("rotational spring", "N·m/rad", 1.0),
    "stinger_stiffness": ("stinger spring", "kN/m", 1e-3),
    "uniform_tension": ("extra axial force", "N", 1.0),
    "clamp_depth": ("clamp depth", "mm", 1e3),
}


def fixed_text(value, digits: int, trim: bool = False) -> str:
    """``value`` as text with ``digits`` decimals.

    Strings pass through unchanged, ``None``/NaN become ``""`` and a negative zero loses its
    sign ("-0.00" -> "0.00"). With ``trim``, trailing zeros go: 3.175 stays "3.175" and 6.35
    is "6.35" with ``digits=3`` (for a list of quantities of different precision).

    Raises
    ------
    ValueError
        If ``digits`` is not an integer in [0, 12], or ``value`` is infinite.
    """
    if isinstance(digits, bool) or not isinstance(digits, int) or not 0 <= digits <= 12:
        raise ValueError(f"digits must be an integer in [0, 12], got {digits!r}")
    if isinstance(value, str):
        return value
    if value is None or pd.isna(value):
        return ""
    number = float(value)
    if math.isinf(number):
        raise ValueError(f"value must be finite to be printed in a table, got {value!r}")
    out = f"{number:.{digits}f}"
    if trim and "." in out:
        out = out.rstrip("0").rstrip(".")
    return out[1:] if out.startswith("-") and float(out) == 0 else out


def fixed(df: pd.DataFrame, digits: int, trim: bool = False) -> pd.DataFrame:
    """Every cell of ``df`` as text with ``digits`` decimals (see :func:`fixed_text`)."""
    if not isinstance(df, pd.DataFrame):
        raise TypeError(f"df must be a pandas DataFrame, got {type(df).__name__}")
    fixed_text(0.0, digits)  # validates digits once, also for an empty frame
    return df.apply(lambda col: col.map(lambda x: fixed_text(x, digits, trim)))


def rename_sources(name: str, names: Mapping[str, str] | None = None) -> str:
    """A column name with the dissertation's numbered references replaced by their names:
    ``"% vs [27] exact"`` -> ``"% vs hanging-beam study, exact"``."""
    for key, label in (SOURCE_NAMES if names is None else names).items():
        if name == key:
            return label
        if f"{key} " in name:
            name = name.replace(f"{key} ", f"{label}, ")
        name = name.replace(key, label)
    return name


def comparison_frame(
    table,
    columns: Sequence[str],
    digits: int,
    names: Mapping[str, str] | None = None,
    grouped: bool = True,
) -> pd.DataFrame:
    """The rows of a comparison table as a frame of fixed-decimal text.

    Parameters
    ----------
    table
        Anything with ``to_records()`` returning one dict per row (the comparison tables of
        the dissertation's Chapter 2), and optionally a ``unit``.
    columns : sequence of str
        Columns to keep, in order; ``"case"`` and ``"mode"`` (when present) become the index.
    digits : int
        Decimals of every number.
    names : mapping, optional
        Replacements for numbered references in column names (default :data:`SOURCE_NAMES`).
    grouped : bool
        Two-level column headers: each source heads its value and the difference of dsvib to
        it ("dsvib vs (%)"), so that a long source name spans two narrow columns and the table
        fits a text column. With ``False``, one flat header row.

    Raises
    ------
    ValueError
        If a requested column is not in the table.
    """
    df = pd.DataFrame(table.to_records())
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ValueError(f"columns {missing} not in the table; it has {list(df.columns)}")
    df = df[list(columns)]
    index = [c for c in ("case", "mode") if c in columns]
    if index:
        df = df.set_index(index)
    out = fixed(df, digits)
    if not grouped:
        out.columns = [rename_sources(c, names) for c in out.columns]
        return out
    unit = str(getattr(table, "unit", "value"))
    header = []
    for c in out.columns:
        if c.startswith("% vs "):
            header.append((rename_sources(c[len("% vs ") :], names), "dsvib vs (%)"))
        else:
            header.append((rename_sources(c, names), unit))
    out.columns = pd.MultiIndex.from_tuples(header)
    return out


def rig_comparison_frame(
    table,
    columns: Sequence[str],
    digits: int = 2,
    err_digits: int = 2,
    note_column: str = "lab-rig-dissertation",
) -> pd.DataFrame:
    """A lab-rig comparison table: frequencies, % errors against the experiment, an MAE row.

    The columns have two levels, the model and what is shown of it ("f (Hz)" and "error (%)"),
    so that each long model name heads two narrow columns and the table fits a text column.

    Parameters
    ----------
    table
        Anything with ``records()`` (one dict per mode, with the frequency of each column,
        ``"% <column>"`` errors and optionally a ``"note"``) and ``mae(column)``.
    columns : sequence of str
        The frequency columns, ``"experiment"`` first.
    digits, err_digits : int
        Decimals of the frequencies and of the % errors.
    note_column : str
        The model the records' ``"note"`` is about (the reconstruction of the dissertation's
        MATLAB model): its group gets a third column, "vs MATLAB", saying whether the entry
        matches the MATLAB column within 1.2 % or is not reproduced.
    """
    recs = pd.DataFrame(table.records()).set_index("mode")
    parts = {}
    mae = {}
    for c in columns:
        parts[(c, "f (Hz)")] = recs[c].map(lambda x: fixed_text(x, digits))
        mae[(c, "f (Hz)")] = ""
        if c != "experiment":
            parts[(c, "error (%)")] = recs[f"% {c}"].map(lambda x: fixed_text(x, err_digits))
            mae[(c, "error (%)")] = fixed_text(table.mae(c), err_digits)
        if c == note_column and "note" in recs:
            # the entries of the MATLAB column that the reconstruction does not reproduce
            parts[(c, "vs MATLAB")] = recs["note"].map(
                lambda n: "not reproduced" if isinstance(n, str) and n else "within 1.2 %"
            )
            mae[(c, "vs MATLAB")] = ""
    out = pd.DataFrame(parts)
    out.columns = pd.MultiIndex.from_tuples(list(parts))
    out.loc["MAE (%)"] = pd.Series(mae)
    out.index.name = "mode"
    return out


def rig_reference_frame(
    table,
    models: Sequence[str],
    references: Sequence[str],
    digits: int = 2,
) -> pd.DataFrame:
    """How far each lab-rig model is from each reference column, in %, with an MAE row.

    The companion of :func:`rig_comparison_frame`, whose errors are all against the
    experiment: here each model is set against the other columns the dissertation prints (its
    MATLAB model, ANSYS), so that a table says how far it is from every source. Entries the
    reference does not print are blank; the MAE is over the printed ones.

    Parameters
    ----------
    table
        Anything with ``modes``, ``columns``, ``errors(name, against)`` and
        ``mae(name, against)`` (a :class:`dsvib.dissertation.rig.comparison.RigTable`).
    models : sequence of str
        The model columns (e.g. ``"lab-rig-dissertation"``, ``"lab-rig"``).
    references : sequence of str
        The reference columns (``"dissertation"``, ``"ANSYS"``, ``"experiment"``).
    digits : int
        Decimals of the percentages.

    Raises
    ------
    ValueError
        If a model or reference is not a column of the table, or no model or reference is
        given.
    """
    columns = tuple(table.columns)
    for label, names in (("models", models), ("references", references)):
        if not names:
            raise ValueError(f"{label} must name at least one column of the table")
        unknown = [n for n in names if n not in columns]
        if unknown:
            raise ValueError(f"{label} {unknown} are not columns of the table; it has {columns}")
    parts = {}
    mae = {}
    for m in models:
        for ref in references:
            key = (m, f"vs {RIG_REFERENCE_NAMES.get(ref, ref)} (%)")
            parts[key] = [fixed_text(x, digits) for x in table.errors(m, ref)]
            mae[key] = fixed_text(table.mae(m, ref), digits)
    out = pd.DataFrame(parts, index=pd.Index(list(table.modes), name="mode"))
    out.columns = pd.MultiIndex.from_tuples(list(parts))
    out.loc["MAE (%)"] = pd.Series(mae)
    return out


_SUPERSCRIPTS = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def quantity(name: str, value: float, digits: int = 3) -> str:
    """A model parameter as "label value unit", e.g. ``"rotational spring 9.98e+06 N·m/rad"``.

    Raises
    ------
    ValueError
        If ``name`` is not in :data:`PARAMETER_UNITS` or ``value`` is not finite.
    """
    if name not in PARAMETER_UNITS:
        raise ValueError(f"unknown parameter {name!r}; known: {', '.join(PARAMETER_UNITS)}")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be finite, got {value!r}")
    label, unit, scale = PARAMETER_UNITS[name]
    shown = number * scale
    if shown != 0 and not 1e-2 <= abs(shown) < 1e4:
        mantissa, exponent = f"{shown:.{digits - 1}e}".split("e")
        text = f"{mantissa} × 10" + str(int(exponent)).translate(_SUPERSCRIPTS)
    else:
        text = f"{shown:.{digits}g}"
    return f"{label} {text} {unit}"
