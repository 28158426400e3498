"""Numerical core of reportgen: plain numpy arrays and small dataclasses, no files or plots.

>>> from reportgen.dynamics import response_spectrum, modal_analysis, linear_response
"""

from reportgen.dynamics.closed_form import ClosedFormResponse, closed_form_response
from reportgen.dynamics.excitation import PULSE_SHAPES, AnalyticLoad, Harmonic, Piece, Pulse, Ramp, Step
from reportgen.dynamics.modal import (
    ModalResult,
    commutator_defect,
    modal_analysis,
    modal_damping,
    modal_damping_matrix,
    rayleigh_coefficients,
    rayleigh_zeta,
    rigid_body_modes,
)
from reportgen.dynamics.oscillator import Oscillator, free_response, unit_velocity_response
from reportgen.dynamics.response import (
    METHODS,
    LinearSystem,
    MethodError,
    Response,
    closed_form_modal_response,
    linear_response,
)
from reportgen.dynamics.spectrum import (
    FrequencyResponse,
    ResponseSpectrum,
    ShockSpectrum,
    frequency_response,
    response_spectrum,
    shock_spectrum,
)

__all__ = [
    "METHODS",
    "PULSE_SHAPES",
    "AnalyticLoad",
    "ClosedFormResponse",
    "FrequencyResponse",
    "Harmonic",
    "LinearSystem",
    "MethodError",
    "ModalResult",
    "Oscillator",
    "Piece",
    "Pulse",
    "Ramp",
    "Response",
    "ResponseSpectrum",
    "ShockSpectrum",
    "Step",
    "closed_form_modal_response",
    "closed_form_response",
    "commutator_defect",
    "free_response",
    "frequency_response",
    "linear_response",
    "modal_analysis",
    "modal_damping",
    "modal_damping_matrix",
    "rayleigh_coefficients",
    "rayleigh_zeta",
    "response_spectrum",
    "rigid_body_modes",
    "shock_spectrum",
    "unit_velocity_response",
]
