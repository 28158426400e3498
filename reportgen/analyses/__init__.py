"""The analysis kinds, one module each, registered by the study's ``analysis`` value.

Adding a kind: its study model in ``reportgen/study/cases.py``, one module here with a
subclass of :class:`Analysis`, one line in :data:`ANALYSES`, and its theory texts.
"""

from reportgen.analyses.base import Analysis, CheckRow, ModalSummary, Peak, RunResult, peak_of
from reportgen.analyses.checks import check_quantities, check_table, evaluate_checks
from reportgen.analyses.frequency_response import FrequencyResponseAnalysis
from reportgen.analyses.modal import ModalAnalysis
from reportgen.analyses.response_spectrum import ResponseSpectrumAnalysis
from reportgen.analyses.shock_spectrum import ShockSpectrumAnalysis
from reportgen.analyses.time_history import TimeHistoryAnalysis

ANALYSES: dict[str, Analysis] = {
    a.kind: a
    for a in (
        TimeHistoryAnalysis(),
        ModalAnalysis(),
        FrequencyResponseAnalysis(),
        ResponseSpectrumAnalysis(),
        ShockSpectrumAnalysis(),
    )
}
"""Every analysis kind by its ``analysis`` value."""

__all__ = [
    "ANALYSES",
    "Analysis",
    "CheckRow",
    "ModalSummary",
    "Peak",
    "RunResult",
    "check_quantities",
    "check_table",
    "evaluate_checks",
    "peak_of",
]
