"""Bounds on every input, checked before the work they would start.

A study file, a data file or a sweep larger than a bound is refused with a message that
names the bound; ``reportgen build|validate --limit NAME=VALUE`` raises it (see
``docs/study-format.md``, "Limits"). The defaults fit a 2-core, several-GB machine with room to
spare and are far above any study of the shipped examples.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, fields

MiB = 1024 * 1024


@dataclass(frozen=True)
class Limits:
    """The bounds in force for one command."""

    study_bytes: int = 16 * MiB
    """Size of the study file [bytes]."""
    yaml_values: int = 250_000
    """Values in the study once YAML aliases are expanded (an alias bomb expands past it)."""
    yaml_depth: int = 64
    """Nesting depth of the study's mappings and lists."""
    file_bytes: int = 512 * MiB
    """Size of one data file on disk [bytes]."""
    inflated_bytes: int = 1024 * MiB
    """Uncompressed size of a workbook (.xlsx, .xlsm, .ods are zip archives) [bytes]."""
    rows: int = 2_000_000
    """Rows of one table or record."""
    runs: int = 10_000
    """Runs of the whole study (a sweep's product counts every combination)."""
    dof: int = 2_000
    """Degrees of freedom of one system."""
    samples: int = 2_000_000
    """Samples of one run's time grid."""
    run_values: int = 20_000_000
    """Samples x DoF of one run (one quantity of its history)."""
    study_values: int = 100_000_000
    """Samples x DoF summed over every time-history run of the study."""

    @classmethod
    def names(cls) -> list[str]:
        """Names accepted by ``--limit``."""
        return [f.name for f in fields(cls)]

    def with_settings(self, settings: list[str]) -> Limits:
        """These limits with ``NAME=VALUE`` settings applied; ``ValueError`` names a bad one."""
        changes: dict[str, int] = {}
        for setting in settings:
            name, sep, value = setting.partition("=")
            name = name.strip().replace("-", "_")
            if not sep or name not in self.names():
                raise ValueError(f"--limit {setting!r}: expected NAME=VALUE with NAME one of {', '.join(self.names())}")
            try:
                number = int(value.replace("_", ""))
            except ValueError:
                raise ValueError(f"--limit {setting!r}: {value!r} is not a whole number") from None
            if number < 1:
                raise ValueError(f"--limit {setting!r}: the value must be at least 1")
            changes[name] = number
        return dataclasses.replace(self, **changes)

    def exceeded(self, name: str, value: int, what: str) -> str:
        """The message for ``value`` of ``what`` beyond the limit ``name``."""
        bound = getattr(self, name)
        return f"{what} is {value:,}, beyond the limit {name} = {bound:,} (raise it with --limit {name}=N)"


DEFAULT = Limits()
"""The limits when none are set."""
