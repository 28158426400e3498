"""What every analysis kind provides, and the result record every run yields.

An analysis kind is one subclass of :class:`Analysis` in its own module of this package:
how a run is prepared (system, loads, data files: what ``reportgen validate`` checks) and
solved, the typed detail its figures and tables read, the figures it draws, the tables it
shows and the theory topics it needs.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, Generic, TypeVar

import numpy as np

from reportgen.inputs import DataFiles, DataSource
from reportgen.model import SystemModel
from reportgen.present import ReportTable
from reportgen.study import AnyCase, Run, Study
from reportgen.study.document import Units

if TYPE_CHECKING:
    from matplotlib.figure import Figure

D = TypeVar("D")


@dataclass(frozen=True)
class Peak:
    """Largest absolute value of a series and when it occurs.

    Attributes
    ----------
    value : float
        ``max |x|``.
    at : float
        Abscissa (time [s], period [s], ratio [-]) of the peak.
    """

    value: float
    at: float


def peak_of(x: np.ndarray, at: np.ndarray) -> Peak:
    """Peak of ``|x|`` and its abscissa (the first one where several are equal)."""
    k = int(np.argmax(np.abs(x)))
    return Peak(float(np.abs(x[k])), float(at[k]))


@dataclass(frozen=True)
class ModalSummary:
    """The natural modes of a run's system, as results.json states them.

    Attributes
    ----------
    omega : list of float [rad/s]
    frequency_hz : list of float [Hz]
    period : list of float or None [s]
        None for a rigid-body mode.
    shapes : list of list of float
        Mass-normalised shapes, one column per mode.
    """

    omega: list[float]
    frequency_hz: list[float]
    period: list[float | None]
    shapes: list[list[float]]

    @classmethod
    def of(cls, system: SystemModel) -> ModalSummary:
        """The modes of ``system``."""
        modes = system.modes
        period = [float(p) if np.isfinite(p) else None for p in modes.period]
        return cls(modes.omega.tolist(), modes.frequency_hz.tolist(), period, modes.shapes.tolist())


def system_data(system: SystemModel) -> dict[str, float]:
    """Derived properties of a one-DoF system for results.json: ωn [rad/s], fn [Hz], Tn [s], ζ, ωD [rad/s].

    Empty for many DoF (their per-mode data is in :class:`ModalSummary`) and for a rigid mass.
    """
    wn = float(system.modes.omega[0])
    if system.n != 1 or wn <= 0:
        return {}
    zeta = float(system.modal_zeta[0])
    wd = wn * float(np.sqrt(1 - zeta**2)) if zeta < 1 else 0.0
    return {"wn": wn, "fn": wn / (2 * np.pi), "Tn": 2 * np.pi / wn, "zeta": zeta, "wD": wd}


@dataclass(frozen=True)
class CheckRow:
    """One computed value compared with an expected (published) one.

    Attributes
    ----------
    quantity : str
    at : float
    computed, expected, difference, tolerance : float
    passed : bool
    source : str
    """

    quantity: str
    at: float
    computed: float
    expected: float
    difference: float
    tolerance: float
    passed: bool
    source: str


@dataclass
class RunResult(Generic[D]):
    """Everything computed for one run.

    Attributes
    ----------
    run_id, case_id : str
    chapter : int
        1-based chapter number.
    analysis : str
    params : dict
        The run's swept values, by dotted key path.
    label : str
        Legend label.
    columns : dict of str -> ndarray
        The run's data, in CSV column order.
    detail : D
        The analysis kind's own typed result, read by its figures and tables.
    peaks : dict of str -> Peak
    modal : ModalSummary or None
        The system's modes, for every run whose system has natural frequencies.
    system_data : dict of str -> float
        Derived properties of the system (ζ, ωn, Tn ... of an SDoF) for results.json.
    method : str
        How the run was solved, for the report.
    notes : list of str
    sources : list of DataSource
    checks : list of CheckRow
    """

    run_id: str
    case_id: str
    chapter: int
    analysis: str
    params: dict[str, Any]
    label: str
    columns: dict[str, np.ndarray]
    detail: D
    peaks: dict[str, Peak] = field(default_factory=dict)
    modal: ModalSummary | None = None
    system_data: dict[str, float] = field(default_factory=dict)
    method: str = ""
    notes: list[str] = field(default_factory=list)
    sources: list[DataSource] = field(default_factory=list)
    checks: list[CheckRow] = field(default_factory=list)

    @classmethod
    def of_run(cls, run: Run, columns: dict[str, np.ndarray], detail: D, **fields: Any) -> RunResult[D]:
        """A result for ``run`` with its identity filled in."""
        return cls(
            run.id, run.base.id, run.chapter, run.case.analysis, run.params, run.label, columns, detail, **fields
        )


Drawer = Callable[["Figure", Any, list[RunResult[Any]], Units], None]
FigureKind = tuple[str, tuple[str, ...]]


class Analysis:
    """One analysis kind: subclass it in a module of this package and register it in ``__init__``.

    Attributes
    ----------
    kind : str
        The study's ``analysis`` value.
    drawers : dict of str -> Drawer
        The figure kinds this analysis draws.
    captions : dict of str -> str
        Caption text of each figure kind.
    """

    kind: ClassVar[str]
    drawers: ClassVar[dict[str, Drawer]] = {}
    captions: ClassVar[dict[str, str]] = {}
    infinite_allowed: ClassVar[bool] = False
    """Whether an infinite value is a result (undamped resonance, a rigid mode's period), not an overflow."""

    def prepare(self, run: Run, study: Study, files: DataFiles) -> Any:
        """Everything a run needs before solving: system model, loads, data files read.

        ``reportgen validate`` calls this for every run, so every problem found here is found
        without computing a response. Raise :class:`reportgen.errors.CaseError`.
        """
        raise NotImplementedError

    def solve(self, run: Run, prepared: Any) -> RunResult[Any]:
        """The run's result from what :meth:`prepare` returned."""
        raise NotImplementedError

    def column_names(self, run: Run, prepared: Any) -> list[str]:
        """The names of the run's data columns (its CSV header), known before solving."""
        raise NotImplementedError

    def non_finite(self, result: RunResult[Any]) -> str | None:
        """What is not a number in a result (NaN, or an infinity where none belongs), or None."""
        axis_name, axis = next(iter(result.columns.items()))
        for name, values in result.columns.items():
            bad = np.isnan(values) if self.infinite_allowed else ~np.isfinite(values)
            if np.any(bad):
                k = int(np.argmax(bad))
                return (
                    f"the result is not a number: {name} = {values[k]} at {axis_name} = {axis[k]:g} (row {k + 1}); "
                    "the computation overflows double precision: check the magnitudes of the system and the load"
                )
        return None

    table_count: ClassVar[int] = 0
    """Result tables :meth:`tables` makes for every case (so that they can be numbered before solving)."""

    def compact(self, result: RunResult[Any], runs_in_case: int = 1) -> RunResult[Any]:
        """The result as the report keeps it once its data are written: no columns, detail for drawing.

        ``runs_in_case`` lets a case with many runs keep less of each.

        Memory then does not grow with the length of the runs' histories: a build holds the
        compact results of all runs, not their data.
        """
        return dataclasses.replace(result, columns={})

    def figures(self, case: AnyCase, runs: list[Run]) -> list[FigureKind]:
        """The case's figures in order: ``(kind, run ids drawn)``; by default one per listed plot.

        Decided from the study alone (not from results), so that validate can number them.
        """
        ids = tuple(r.id for r in runs)
        return [(plot, ids) for plot in case.figure_plots]

    def caption(self, case: AnyCase, kind: str, runs: int = 1) -> str:
        """What a figure of ``kind`` of a case of ``runs`` runs shows (after the case title)."""
        return self.captions.get(kind, kind)

    def draw(self, kind: str, fig: Figure, case: AnyCase, results: list[RunResult[Any]], units: Units) -> None:
        """Draw the figure ``kind`` of ``results`` into ``fig``."""
        self.drawers[kind](fig, case, results, units)

    def tables(self, case: AnyCase, results: list[RunResult[Any]], units: Units) -> list[ReportTable]:
        """The case's :attr:`table_count` result tables (the checks table is added by the report)."""
        return []

    def theory_topics(self, case: AnyCase) -> list[str]:
        """Theory topics (``templates/theory/<topic>.md``) the case needs, in reading order."""
        return []
