"""The study-file model (pydantic) and its loader. Knows nothing of numerics."""

from reportgen.study.cases import (
    AnyCase,
    FrequencyResponseCase,
    ModalCase,
    ResponseSpectrumCase,
    ShockSpectrumCase,
    TimeHistoryCase,
)
from reportgen.study.document import Study, TimeGrid
from reportgen.study.loader import LoadedStudy, format_path, load_study
from reportgen.study.run import Run

__all__ = [
    "AnyCase",
    "FrequencyResponseCase",
    "LoadedStudy",
    "ModalCase",
    "ResponseSpectrumCase",
    "Run",
    "ShockSpectrumCase",
    "Study",
    "TimeGrid",
    "TimeHistoryCase",
    "format_path",
    "load_study",
]
