"""Analyses of a finite string: modes, Campbell diagrams, frequency responses."""

from .campbell import CampbellResult, campbell
from .frf import Damping, FRFResult, frequency_response
from .modal import BucklingError, modal_analysis, natural_frequencies_hz, whirl_ratio
from .results import ModalResult, Mode
from .state_space import StateSpaceModes, state_space_modes

__all__ = [
    "BucklingError",
    "CampbellResult",
    "Damping",
    "FRFResult",
    "ModalResult",
    "Mode",
    "StateSpaceModes",
    "campbell",
    "frequency_response",
    "modal_analysis",
    "natural_frequencies_hz",
    "state_space_modes",
    "whirl_ratio",
]
