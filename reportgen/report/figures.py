"""The report's figures: planned and numbered in report order, each drawn by its analysis kind."""

from __future__ import annotations

from dataclasses import dataclass

from reportgen.analyses import ANALYSES, RunResult
from reportgen.present import figure_bytes
from reportgen.study import AnyCase, LoadedStudy, Run
from reportgen.study.document import Units


@dataclass(frozen=True)
class FigurePlan:
    """One figure of the report.

    Attributes
    ----------
    number : str
        ``<chapter>.<n>``, as cited in the text.
    file : str
        Path inside OUT, e.g. ``figures/fig-2-3.png``.
    case_id : str
    kind : str
        Figure kind of the case's analysis (``displacement``, ``modes``, ``tripartite`` ...).
    caption : str
    run_ids : tuple of str
        The runs drawn.
    """

    number: str
    file: str
    case_id: str
    kind: str
    caption: str
    run_ids: tuple[str, ...]

    @property
    def anchor(self) -> str:
        """HTML id of the figure."""
        return "fig-" + self.number.replace(".", "-")


def plan_figures(loaded: LoadedStudy) -> list[FigurePlan]:
    """Number every figure, chapter by chapter, in case order (from the study alone, before solving)."""
    runs_of: dict[str, list[Run]] = {}
    for run in loaded.runs:
        runs_of.setdefault(run.base.id, []).append(run)
    fmt = loaded.study.output.figures
    plans = []
    for chapter, ch in enumerate(loaded.study.chapters, start=1):
        n = 0
        for case in ch.cases:
            analysis, runs = ANALYSES[case.analysis], runs_of[case.id]
            for kind, run_ids in analysis.figures(case, runs):
                n += 1
                caption = f"{case.caption or case.title}: {analysis.caption(case, kind, len(runs))}"
                if len(run_ids) == 1 and len(runs) > 1:
                    caption += f" ({next(r.label for r in runs if r.id == run_ids[0])})"
                file = f"figures/fig-{chapter}-{n}.{fmt}"
                plans.append(FigurePlan(f"{chapter}.{n}", file, case.id, kind, caption, run_ids))
    return plans


def render_figure(plan: FigurePlan, case: AnyCase, results: list[RunResult], units: Units, fmt: str, dpi: int) -> bytes:
    """Draw one planned figure and return the file's bytes."""
    chosen = [r for r in results if r.run_id in plan.run_ids]
    analysis = ANALYSES[case.analysis]
    return figure_bytes(lambda fig: analysis.draw(plan.kind, fig, case, chosen, units), fmt, dpi)
