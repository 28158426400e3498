"""Every data file of a build read once: bytes by path and file state, parsed sheets by content hash."""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from pathlib import Path

from reportgen.inputs.files import read_checked
from reportgen.inputs.records import GroundRecord, parse_at2
from reportgen.inputs.tables import Table, parse_table
from reportgen.limits import DEFAULT, Limits


@dataclass
class DataFiles:
    """The data files of one build (or one ``validate``), each read and parsed at most once.

    A file is identified by its path and on-disk state (size, modification time, inode); its parsed
    content by the SHA-256 of its bytes, so two paths to the same bytes share one parse.

    Attributes
    ----------
    limits : Limits
        Bounds on each file.
    reads : int
        Files read from disk (for tests and benchmarks).
    parses : int
        Sheets, tables and records parsed.
    """

    limits: Limits = DEFAULT
    reads: int = 0
    parses: int = 0
    _bytes: dict[tuple, tuple[bytes, str]] = field(default_factory=dict, repr=False)
    _parsed: dict[tuple, object] = field(default_factory=dict, repr=False)
    _sheets: dict[tuple, object] = field(default_factory=dict, repr=False)

    def content(self, path: Path) -> tuple[bytes, str]:
        """The file's bytes and their SHA-256, read on first use."""
        try:
            info = path.stat()
            key: tuple = (str(path.resolve()), info.st_size, info.st_mtime_ns, info.st_ino)
        except OSError:
            key = (str(path),)
        if key not in self._bytes:
            data = read_checked(path, self.limits)
            self.reads += 1
            self._bytes[key] = (data, hashlib.sha256(data).hexdigest())
        return self._bytes[key]

    def table(self, path: Path, sheet: str | None = None, columns: list[str | int] | None = None) -> Table:
        """Columns of a table (see :func:`reportgen.inputs.tables.read_table`)."""
        data, digest = self.content(path)
        key = ("table", digest, path.name, path.suffix.lower(), sheet, tuple(columns) if columns else None)
        if key not in self._parsed:
            self.parses += 1
            self._parsed[key] = parse_table(path, data, digest, sheet, columns, self.limits, self._sheets)
        return self._parsed[key]  # type: ignore[return-value]

    def record(self, path: Path) -> GroundRecord:
        """A PEER NGA ``.AT2`` record."""
        data, digest = self.content(path)
        key = ("record", digest, path.name)
        if key not in self._parsed:
            self.parses += 1
            self._parsed[key] = parse_at2(path, data, digest, self.limits)
        return self._parsed[key]  # type: ignore[return-value]
