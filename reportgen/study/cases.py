"""Cases (one per ``analysis``) of the study file."""

from __future__ import annotations

import itertools
from typing import Annotated, Any, ClassVar, Literal

from pydantic import Discriminator, Field, Tag, model_validator

from reportgen.study.base import DataFile, NonNegativeFloat, PositiveFloat, Range, Slug, Span, StudyModel
from reportgen.study.loadings import FreeLoading, GroundLoading, Loading, PerDofLoading, PulseLoading
from reportgen.study.systems import SdofSystem, System

Plot = Literal[
    "displacement",
    "velocity",
    "acceleration",
    "load",
    "phase_portrait",
    "energy",
    "decomposition",
    "modes",
    "spectrum",
    "tripartite",
    "amplification",
]
TIME_HISTORY_PLOTS = ("displacement", "velocity", "acceleration", "load", "phase_portrait", "energy", "decomposition")
Method = Literal["auto", "closed_form", "exact", "newmark", "central_difference"]


class TimeSpec(StudyModel):
    """A time grid from ``start`` to ``end`` inclusive in steps of ``dt``; a case may give part of it."""

    start: float | None = None
    """First time [s] (default 0)."""
    end: float | None = None
    """Last time [s]."""
    dt: PositiveFloat | None = None
    """Time step [s]."""


class Initial(StudyModel):
    """Initial conditions at the first time of the grid."""

    u0: float | list[float] = 0.0
    """Initial displacement (a list for many DoF)."""
    v0: float | list[float] = 0.0
    """Initial velocity (a list for many DoF)."""


class NewmarkParams(StudyModel):
    """Newmark-beta parameters."""

    gamma: Annotated[float, Field(ge=0)]
    """gamma (1/2 for no numerical damping)."""
    beta: PositiveFloat
    """beta (1/4 average, 1/6 linear acceleration)."""


class Check(StudyModel):
    """A computed value compared with an expected (published) one in the report."""

    quantity: str
    """A column of the run's data: ``u``, ``v``, ``a``, ``u1``, ``omega``, ``peak_ratio``, ``Sa_0.05`` ..."""
    at: Annotated[list[float], Field(min_length=1)]
    """Where to read it, in the run's first column (times, mode numbers, periods, ratios)."""
    expected: Annotated[list[float], Field(min_length=1)]
    """Expected values, one per entry of ``at``."""
    tolerance: PositiveFloat
    """Largest accepted difference."""
    relative: bool = False
    """``tolerance`` is relative to the expected value (default absolute)."""
    source: str
    """Where the expected values come from (cited in the report)."""
    run: Annotated[int, Field(ge=1)] | None = None
    """The sweep run (1-based) it applies to (default: every run)."""

    @model_validator(mode="after")
    def _lengths(self) -> Check:
        if len(self.at) != len(self.expected):
            raise ValueError(f"at has {len(self.at)} values but expected has {len(self.expected)}")
        return self


class CaseRows(StudyModel):
    """A case table: one run per row of a sheet whose header row names the swept key paths."""

    file: DataFile
    """The table (.xlsx, .xlsm, .xls, .ods or .csv), relative to the study file."""
    sheet: str | None = None
    """Worksheet name (workbooks; default the first sheet)."""


SweepValues = Annotated[list[Any], Field(min_length=1)]


class CaseBase(StudyModel):
    """Keys shared by every case."""

    allowed_plots: ClassVar[tuple[str, ...]] = ()
    default_plots: ClassVar[tuple[str, ...]] = ()

    id: Slug
    """Unique slug ``[a-z0-9-]+``; names the run ids, CSV files and anchors."""
    title: str
    """Section title in the report."""
    description: str | None = None
    """Markdown shown above the case's results."""
    caption: str | None = None
    """Caption of the case's figures (default: generated from the title)."""
    plots: Annotated[list[Plot], Field(min_length=1)] | None = None
    """Figures to draw."""
    layout: Literal["overlay", "stack"] = "overlay"
    """``overlay``: all runs on one axes; ``stack``: one axes per run."""
    xlim: Annotated[tuple[float, float], Field(strict=False)] | None = None
    """Optional zoom of the horizontal axis."""
    sweep: dict[str, SweepValues | CaseRows] | None = None
    """Dotted key paths inside the case mapped to lists of values, and ``rows: {file, sheet}`` for a case
    table of one run per row; each value set is one run."""
    sweep_mode: Literal["zip", "product"] = "zip"
    """``zip``: lists of equal length taken together; ``product``: every combination."""
    labels: list[str] | None = None
    """Legend label of each run, in sweep order (default: the swept values)."""
    checks: list[Check] = []
    """Comparisons with expected values, tabulated with a pass mark."""

    @model_validator(mode="after")
    def _check_common(self) -> CaseBase:
        if self.xlim is not None and self.xlim[1] <= self.xlim[0]:
            raise ValueError(f"xlim must be increasing, got {list(self.xlim)}")
        if self.plots is not None:
            bad = [p for p in self.plots if p not in self.allowed_plots]
            if bad:
                raise ValueError(
                    f"plot {bad[0]!r} does not apply to analysis {self.analysis!r}; "  # type: ignore[attr-defined]
                    f"choose from {', '.join(self.allowed_plots)}"
                )
        for key, values in (self.sweep or {}).items():
            if (key == "rows") != isinstance(values, CaseRows):
                raise ValueError(
                    "sweep.rows is a case table {file, sheet}" if key == "rows" else f"sweep.{key} must be a list"
                )
        if self.sweep is not None and self.sweep_mode == "zip":
            lengths = {k: len(v) for k, v in self.swept_lists.items()}
            if len(set(lengths.values())) > 1:
                raise ValueError(
                    "sweep lists must have equal length to be zipped (or set sweep_mode: product); got "
                    + ", ".join(f"{k}: {n}" for k, n in lengths.items())
                )
        if self.case_rows is None and self.labels is not None and len(self.labels) != self.run_count:
            raise ValueError(f"labels has {len(self.labels)} entries for {self.run_count} runs")
        for check in self.checks if self.case_rows is None else []:
            if check.run is not None and check.run > self.run_count:
                raise ValueError(f"a check names run {check.run} but the case has {self.run_count} run(s)")
        return self

    @property
    def case_rows(self) -> CaseRows | None:
        """The case table of the sweep, if any."""
        rows = (self.sweep or {}).get("rows")
        return rows if isinstance(rows, CaseRows) else None

    @property
    def swept_lists(self) -> dict[str, list[Any]]:
        """The sweep's key paths given as lists (without the case table)."""
        return {k: v for k, v in (self.sweep or {}).items() if isinstance(v, list)}

    @property
    def run_count(self) -> int:
        """Number of runs the sweep's lists make (1 without a sweep; a case table's rows are counted when read)."""
        lists = self.swept_lists
        if not lists:
            return 1
        if self.sweep_mode == "zip":
            return len(next(iter(lists.values())))
        count = 1
        for values in lists.values():
            count *= len(values)
        return count

    def sweep_values(self, rows: list[dict[str, Any]] | None = None) -> list[dict[str, Any]]:
        """The parameter set of each run, in sweep order; ``rows`` are the case table's, one dict per row."""
        columns: dict[str, list[Any]] = dict(self.swept_lists)
        if rows is not None:
            columns = {"rows": rows, **columns}  # type: ignore[dict-item]
        if not columns:
            return [{}]
        keys = list(columns)
        if self.sweep_mode == "zip":
            combos = zip(*(columns[k] for k in keys), strict=True)
        else:
            combos = itertools.product(*(columns[k] for k in keys))
        out = []
        for combo in combos:
            params: dict[str, Any] = {}
            for key, value in zip(keys, combo, strict=True):
                params.update(value if key == "rows" else {key: value})
            out.append(params)
        return out

    @property
    def figure_plots(self) -> tuple[str, ...]:
        """The plots to draw (the analysis' default when none are listed)."""
        return tuple(self.plots) if self.plots else self.default_plots


class Overlay(StudyModel):
    """A series read from a table and drawn over a case's figures for comparison (measurements,
    another program's results)."""

    file: DataFile
    """Path to an ``.xlsx`` or ``.csv`` table, relative to the study file."""
    sheet: str | None = None
    """Worksheet name (xlsx; default the first)."""
    columns: Annotated[list[Annotated[str, Field(min_length=1)] | Annotated[int, Field(ge=1)]], Field(min_length=2)]
    """Time column, then one column per DoF (by header name or 1-based index)."""
    label: str
    """Legend label."""
    plot: Literal["displacement", "velocity", "acceleration"] = "displacement"
    """The figure it is drawn on."""


class TimeHistoryCase(CaseBase):
    """Responses u, v, a (and the load) over time."""

    allowed_plots: ClassVar[tuple[str, ...]] = TIME_HISTORY_PLOTS + ("modes",)
    default_plots: ClassVar[tuple[str, ...]] = ("displacement",)

    analysis: Literal["time_history"] = "time_history"
    """``time_history`` (the default)."""
    system: System
    """The structure."""
    initial: Initial = Initial()
    """Initial displacement and velocity."""
    loading: Loading = FreeLoading(type="free")
    """What excites the system (default free vibration)."""
    time: TimeSpec | None = None
    """Time grid (overrides the study's ``time`` key by key)."""
    method: Method = "auto"
    """``auto`` (closed form where one exists, else exact), ``closed_form``, ``exact``, ``newmark``,
    ``central_difference``."""
    newmark: Literal["average", "linear"] | NewmarkParams | None = None
    """Newmark variant for ``method: newmark`` (default average acceleration)."""
    overlays: list[Overlay] = []
    """Series from tables drawn over the response figures."""

    @model_validator(mode="after")
    def _check_time_history(self) -> TimeHistoryCase:
        if self.newmark is not None and self.method != "newmark":
            raise ValueError(f"newmark parameters are given but method is {self.method!r}")
        sdof = self.system.type == "sdof"
        if sdof and isinstance(self.loading, PerDofLoading):
            raise ValueError("loading.loads is for many-DoF systems; give the force directly for sdof")
        if sdof and "modes" in self.figure_plots:
            raise ValueError("plot 'modes' needs a many-DoF system")
        return self

    @property
    def newmark_parameters(self) -> tuple[float, float]:
        """(gamma, beta) of the chosen Newmark variant."""
        if isinstance(self.newmark, NewmarkParams):
            return self.newmark.gamma, self.newmark.beta
        return (0.5, 1.0 / 6.0) if self.newmark == "linear" else (0.5, 0.25)


class ModalCase(CaseBase):
    """Natural frequencies, mode shapes, participation factors and effective masses."""

    allowed_plots: ClassVar[tuple[str, ...]] = ("modes",)
    default_plots: ClassVar[tuple[str, ...]] = ("modes",)

    analysis: Literal["modal"]
    """``modal``."""
    system: System
    """The structure."""


class FrequencyResponseCase(CaseBase):
    """Dynamic amplification and phase against frequency ratio."""

    allowed_plots: ClassVar[tuple[str, ...]] = ("amplification",)
    default_plots: ClassVar[tuple[str, ...]] = ("amplification",)

    analysis: Literal["frequency_response"]
    """``frequency_response``."""
    system: SdofSystem
    """The oscillator (its damping is the default ``zeta``)."""
    ratios: Range
    """Frequency ratios omega/omega_n."""
    zeta: Annotated[list[NonNegativeFloat], Field(min_length=1)] | None = None
    """Damping ratios to draw (default: the system's own)."""


class PeriodRange(Span):
    """Periods from ``start`` to ``stop`` inclusive."""

    start: PositiveFloat
    """Shortest period [s]."""
    stop: PositiveFloat
    """Longest period [s]."""
    count: Annotated[int, Field(ge=2, le=10_000)]
    """Number of periods."""
    spacing: Literal["log", "linear"] = "log"
    """Logarithmic or linear spacing."""


class ResponseSpectrumCase(CaseBase):
    """Elastic response spectra Sd, Sv, Sa, PSv, PSa of a ground record."""

    allowed_plots: ClassVar[tuple[str, ...]] = ("spectrum", "tripartite", "acceleration")
    default_plots: ClassVar[tuple[str, ...]] = ("spectrum", "tripartite")

    analysis: Literal["response_spectrum"]
    """``response_spectrum``."""
    loading: GroundLoading
    """The ground record."""
    periods: PeriodRange | Annotated[list[PositiveFloat], Field(min_length=1)] = PeriodRange(
        start=0.02, stop=10.0, count=200
    )
    """Oscillator periods [s]: a range or a list."""
    zeta: Annotated[list[NonNegativeFloat], Field(min_length=1)] = [0.05]
    """Damping ratios."""
    report_periods: list[PositiveFloat] = [0.1, 0.2, 0.5, 1.0, 2.0]
    """Periods [s] at which the spectral ordinates are tabulated."""


class ShockSpectrumCase(CaseBase):
    """Peak response ratio u_max/u_st of an SDoF to a pulse against t_d/T_n."""

    allowed_plots: ClassVar[tuple[str, ...]] = ("spectrum",)
    default_plots: ClassVar[tuple[str, ...]] = ("spectrum",)

    analysis: Literal["shock_spectrum"]
    """``shock_spectrum``."""
    system: SdofSystem
    """The oscillator; only its damping ratio matters."""
    loading: PulseLoading
    """The pulse (its amplitude and duration are scaled away)."""
    duration_ratios: Range
    """Pulse duration over natural period t_d/T_n."""


def _case_tag(value: Any) -> str | None:
    if isinstance(value, dict):
        return value.get("analysis", "time_history")
    return getattr(value, "analysis", None)


Case = Annotated[
    Annotated[TimeHistoryCase, Tag("time_history")]
    | Annotated[ModalCase, Tag("modal")]
    | Annotated[FrequencyResponseCase, Tag("frequency_response")]
    | Annotated[ResponseSpectrumCase, Tag("response_spectrum")]
    | Annotated[ShockSpectrumCase, Tag("shock_spectrum")],
    Discriminator(
        _case_tag,
        custom_error_type="analysis",
        custom_error_message="analysis must be time_history, modal, frequency_response, response_spectrum "
        "or shock_spectrum",
    ),
]

AnyCase = TimeHistoryCase | ModalCase | FrequencyResponseCase | ResponseSpectrumCase | ShockSpectrumCase
