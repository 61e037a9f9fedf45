"""Insert design: the lightest inserts whose stop bands block given frequencies (issue 10).

Design files
    :func:`load_design` (a path or a design preset), :func:`loads`, :class:`DesignSpec`;
    the named materials :data:`DESIGN_MATERIALS`.
One design
    :class:`Design`, :func:`evaluate` -> :class:`Evaluation` (worst case over targets x
    speeds x families x whirls), :func:`added_mass_per_m`, :func:`build_cell`.
Optimising
    :func:`optimise` -> :class:`DesignResult` (``.table()``, ``.plot()``, ``.to_toml()``,
    ``.to_dict()``), with a Pareto front of added mass against worst-case attenuation.
Sweeps
    :func:`sweep`: many designs x speeds through any ``concurrent.futures.Executor`` (or a
    ``dask.distributed.Client``) into a pandas DataFrame.
Plain drill pipe
    :mod:`dsvib.design.drillpipe`: API drill-pipe sizes with their tool joints as cells.
"""

from .candidate import Design
from .evaluate import added_mass_per_m, build_cell, evaluate, rpm_grid
from .kernel import KERNEL
from .materials import DESIGN_MATERIALS, TUNGSTEN_HEAVY_ALLOY
from .optimise import optimise
from .result import DesignResult
from .scores import Evaluation
from .spec import DesignSpec, Pipe, Target, list_design_presets, load_design, loads
from .sweep import sweep

__all__ = [
    "DESIGN_MATERIALS",
    "KERNEL",
    "TUNGSTEN_HEAVY_ALLOY",
    "Design",
    "DesignResult",
    "DesignSpec",
    "Evaluation",
    "Pipe",
    "Target",
    "added_mass_per_m",
    "build_cell",
    "evaluate",
    "list_design_presets",
    "load_design",
    "loads",
    "optimise",
    "rpm_grid",
    "sweep",
]
