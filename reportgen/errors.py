"""Errors that end a command with exit status 1 and one clear message (never a traceback)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a study: where it is and what is wrong.

    Attributes
    ----------
    file : str
        The study file (or a data file it names).
    line : int or None
        1-based line in ``file`` where known.
    path : str
        Key path such as ``chapters[1].cases[0].system.zeta`` ('' for the whole file).
    message : str
        What is wrong.
    """

    file: str
    line: int | None
    path: str
    message: str

    def __str__(self) -> str:
        where = self.file if self.line is None else f"{self.file}:{self.line}"
        return f"{where}: {self.path}: {self.message}" if self.path else f"{where}: {self.message}"


class StudyError(Exception):
    """The study is invalid or a case cannot be computed; carries every problem found."""

    def __init__(self, problems: list[Problem]):
        super().__init__("\n".join(str(p) for p in problems))
        self.problems = problems

    def report(self) -> str:
        """The message printed on stderr."""
        if len(self.problems) == 1:
            return f"error: {self.problems[0]}"
        lines = [f"error: {len(self.problems)} problems:"]
        lines += [f"  {p}" for p in self.problems]
        return "\n".join(lines)


class CaseError(ValueError):
    """A case that cannot be computed; ``path`` is the key path inside the case.

    The runner locates it in the study file (``chapters[i].cases[j].<path>``).
    """

    def __init__(self, path: tuple[str | int, ...], message: str):
        super().__init__(message)
        self.path = path
