"""A content-addressed cache of solved runs and drawn figures, shared by builds (and CI runs).

An entry's key is the SHA-256 of everything that determines it: the run's resolved settings, the
content hashes of the data files it reads, the reportgen version and the versions of the
libraries that shape numbers and pixels (a figure's key adds its plan and the keys of the runs it
draws). Entries are written to a temporary file and renamed into place, so concurrent builds
sharing a cache never see a half-written entry; each entry carries the SHA-256 of its payload,
and one that does not match (truncated, corrupt) is removed and recomputed, never trusted.

Entries are deflated Python pickles: keep the cache folder private, as the install itself (it is created
readable by its owner only).
"""

from __future__ import annotations

import hashlib
import os
import pickle
import shutil
import tempfile
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

_MAGIC = b"reportgen-cache-2\n"
KINDS = ("runs", "figures", "reports")
"""What the cache holds: solved runs, drawn figures, rendered report pages."""


def default_cache_dir() -> Path:
    """``$REPORTGEN_CACHE``, else ``$XDG_CACHE_HOME/reportgen``, else ``~/.cache/reportgen``."""
    if os.environ.get("REPORTGEN_CACHE"):
        return Path(os.environ["REPORTGEN_CACHE"])
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "reportgen"


def digest(*parts: Any) -> str:
    """The SHA-256 of the ``repr`` of ``parts`` (built from strings, numbers, tuples and dicts only)."""
    return hashlib.sha256(repr(parts).encode("utf-8")).hexdigest()


@dataclass(frozen=True)
class CacheInfo:
    """What a cache folder holds.

    Attributes
    ----------
    folder : Path
    runs, figures, reports : int
        Entries of each kind.
    size : int [bytes]
    """

    folder: Path
    runs: int
    figures: int
    reports: int
    size: int


class Cache:
    """Entries by kind (``runs``, ``figures``) and key in a folder.

    Attributes
    ----------
    folder : Path
    hits, misses : int
        Lookups of this build that found an entry, and that did not.
    """

    def __init__(self, folder: Path):
        self.folder = Path(folder)
        self.hits = 0
        self.misses = 0

    def _path(self, kind: str, key: str) -> Path:
        return self.folder / kind / key[:2] / f"{key}.pickle"

    def contains(self, kind: str, key: str) -> bool:
        """Whether an entry exists (it may still prove damaged when read)."""
        return self._path(kind, key).is_file()

    def get(self, kind: str, key: str) -> Any | None:
        """The entry, or None when there is none or it is damaged (then it is removed)."""
        path = self._path(kind, key)
        try:
            data = path.read_bytes()
        except OSError:
            self.misses += 1
            return None
        head, check, payload = data[: len(_MAGIC)], data[len(_MAGIC) : len(_MAGIC) + 32], data[len(_MAGIC) + 32 :]
        if head != _MAGIC or hashlib.sha256(payload).digest() != check:
            path.unlink(missing_ok=True)
            self.misses += 1
            return None
        try:
            value = pickle.loads(zlib.decompress(payload))
        except Exception:  # an entry from an incompatible version: recompute it
            path.unlink(missing_ok=True)
            self.misses += 1
            return None
        self.hits += 1
        return value

    def put(self, kind: str, key: str, value: Any) -> None:
        """Store an entry (write, then rename into place); a folder that cannot be written is left alone."""
        payload = zlib.compress(pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL), 1)
        path = self._path(kind, key)
        try:
            path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
            fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
            with os.fdopen(fd, "wb") as fh:
                fh.write(_MAGIC + hashlib.sha256(payload).digest() + payload)
            os.replace(tmp, path)
        except OSError:
            return

    def info(self) -> CacheInfo:
        """Counts and size of the entries."""
        counts = {kind: sum(1 for _ in (self.folder / kind).rglob("*.pickle")) for kind in KINDS}
        size = sum(p.stat().st_size for p in self.folder.rglob("*.pickle")) if self.folder.exists() else 0
        return CacheInfo(self.folder, counts["runs"], counts["figures"], counts["reports"], size)

    def clear(self) -> None:
        """Remove every entry (and nothing else: only the cache's own folders)."""
        for kind in KINDS:
            shutil.rmtree(self.folder / kind, ignore_errors=True)


class NoCache(Cache):
    """``--no-cache``: every lookup misses, nothing is stored."""

    def __init__(self) -> None:
        super().__init__(Path(os.devnull))

    def contains(self, kind: str, key: str) -> bool:
        return False

    def get(self, kind: str, key: str) -> Any | None:
        self.misses += 1
        return None

    def put(self, kind: str, key: str, value: Any) -> None:
        return
