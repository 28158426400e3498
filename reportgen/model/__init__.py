"""From the study model to the numerical core: systems, loads and the data files they read.

The one path that ``reportgen build`` and ``reportgen validate`` share.
"""

from reportgen.model.loading import (
    STANDARD_GRAVITY,
    GroundMotion,
    LoadSamples,
    OverlaySeries,
    analytic_load,
    read_case_table,
    read_ground_record,
    read_overlays,
    sample_loading,
)
from reportgen.model.system import StudySystem, SystemModel, case_system, system_model

__all__ = [
    "STANDARD_GRAVITY",
    "GroundMotion",
    "LoadSamples",
    "OverlaySeries",
    "StudySystem",
    "SystemModel",
    "analytic_load",
    "case_system",
    "read_case_table",
    "read_ground_record",
    "read_overlays",
    "sample_loading",
    "system_model",
]
