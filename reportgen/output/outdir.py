"""The output folder: which folders a build may replace, and the all-or-nothing write.

A build writes a manifest (:data:`MANIFEST`, the files it wrote and their SHA-256) into
OUT. An existing OUT is replaced only when it carries that manifest and holds no file the
manifest does not list, so a user's folder (``-o .``, ``-o ~``, ``-o my-project``) is never
taken for an output. The new report is written into a hidden sibling folder and swapped
in with one atomic ``renameat2(RENAME_EXCHANGE)`` where the kernel offers it (Linux), else
with two renames whose interruption the next build repairs.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import errno
import hashlib
import json
import os
import re
import shutil
from collections.abc import Iterable
from pathlib import Path

from reportgen.errors import Problem, StudyError

MANIFEST = "reportgen-manifest.json"
"""Name of the file that marks a folder as a reportgen output."""


def _refusal(out: Path, message: str) -> StudyError:
    return StudyError([Problem(str(out), None, "-o", message)])


def _contains(folder: Path, path: Path) -> bool:
    return path == folder or folder in path.parents


def _listed_files(out: Path) -> set[str] | None:
    """Relative paths the manifest of ``out`` lists, or None when ``out`` has no readable manifest."""
    try:
        doc = json.loads((out / MANIFEST).read_text(encoding="utf-8"))
        return {str(name) for name in doc["files"]}
    except (OSError, ValueError, KeyError, TypeError):
        return None


_LAYOUT = re.compile(
    r"index\.html|report\.(md|pdf)|results\.(xlsx|json)|figures/fig-\d+-\d+\.(png|svg)|data/[a-z0-9-]+\.csv"
)


def _legacy_output(out: Path, present: set[str]) -> bool:
    """An output of reportgen 0.1 (before manifests): its results.json and nothing outside the layout."""
    try:
        doc = json.loads((out / "results.json").read_text(encoding="utf-8"))
        made_by_us = "reportgen" in doc["versions"]
    except (OSError, ValueError, KeyError, TypeError):
        return False
    return made_by_us and all(_LAYOUT.fullmatch(name) for name in present)


def check_replaceable(out: Path, protected: Iterable[Path]) -> None:
    """Refuse an ``out`` whose replacement could lose something of the user's.

    Parameters
    ----------
    out : Path
        The output folder asked for.
    protected : iterable of Path
        Files and folders that must survive the build (the study file, the data files it reads).

    Raises
    ------
    StudyError
        ``out`` is the current or home folder or holds one of them, holds ``protected``, is a
        file, or is a non-empty folder that is not an earlier reportgen output.
    """
    out = out.resolve()
    guarded = [(Path.cwd().resolve(), "the current folder"), (Path.home().resolve(), "the home folder")]
    guarded += [(Path(p).resolve(), str(p)) for p in protected]
    for path, what in guarded:
        if _contains(out, path):
            role = what if path == out else f"it holds {what}"
            raise _refusal(out, f"refusing to write the report here: {role}; choose a folder of its own")
    if not out.exists() and not out.is_symlink():
        return
    if out.is_symlink() or not out.is_dir():
        raise _refusal(out, "exists and is not a folder; choose another output folder")
    present = {p.relative_to(out).as_posix() for p in out.rglob("*") if not p.is_dir()}
    if not present:
        return
    listed = present if _legacy_output(out, present) else _listed_files(out)
    if listed is None:
        raise _refusal(
            out,
            f"is not a reportgen output (no {MANIFEST}); refusing to replace it. "
            "Choose a new folder, or empty this one yourself",
        )
    foreign = sorted(present - listed - {MANIFEST})
    if foreign:
        shown = ", ".join(foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3 else "")
        raise _refusal(out, f"holds files an earlier build did not write ({shown}); move them, then build again")


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _leftovers(out: Path) -> list[tuple[str, int, Path]]:
    found = []
    for entry in out.parent.glob(f".{out.name}.*-*"):
        kind, _, pid = entry.name[len(out.name) + 2 :].partition("-")
        if kind in ("tmp", "old") and pid.isdigit():
            found.append((kind, int(pid), entry))
    return found


def clean_leftovers(out: Path) -> None:
    """Remove what an interrupted build left beside ``out``; restore ``out`` if it was cut between renames."""
    for kind, pid, entry in _leftovers(out):
        if pid == os.getpid() or _pid_alive(pid):
            continue
        if kind == "old" and not out.exists() and (entry / MANIFEST).exists():
            entry.rename(out)
        else:
            shutil.rmtree(entry, ignore_errors=True)


def _libc_exchange():
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    fn = getattr(ctypes.CDLL(name, use_errno=True), "renameat2", None)
    if fn is None:
        return None
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    return fn


_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def _exchange(a: Path, b: Path) -> bool:
    """Swap ``a`` and ``b`` atomically; False where the system cannot."""
    fn = _libc_exchange()
    if fn is None:
        return False
    if fn(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
        return False
    raise OSError(err, os.strerror(err), str(b))


class OutputFolder:
    """The new OUT, written file by file into a hidden sibling folder, then swapped in whole.

    Use as a context manager: leaving the block normally commits (manifest, then the atomic
    swap); an exception discards everything written, and an earlier OUT stays as it was. Call
    :func:`check_replaceable` first.
    """

    def __init__(self, out: Path, version: str):
        self.out = out.resolve()
        self.version = version
        self.out.parent.mkdir(parents=True, exist_ok=True)
        clean_leftovers(self.out)
        self.tmp = self.out.parent / f".{self.out.name}.tmp-{os.getpid()}"
        shutil.rmtree(self.tmp, ignore_errors=True)
        self.tmp.mkdir()
        self._digests: dict[str, str] = {}

    def write(self, rel: str, data: bytes) -> None:
        """Write the file ``rel`` (a path inside OUT)."""
        target = self.tmp / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)
        self._digests[rel] = hashlib.sha256(data).hexdigest()

    def path(self, rel: str) -> Path:
        """Where to stream the file ``rel``; call :meth:`record` once it is complete."""
        target = self.tmp / rel
        target.parent.mkdir(parents=True, exist_ok=True)
        return target

    def record(self, rel: str) -> None:
        """Enter a file streamed to :meth:`path` into the manifest."""
        digest = hashlib.sha256()
        with open(self.tmp / rel, "rb") as fh:
            for block in iter(lambda: fh.read(1 << 20), b""):
                digest.update(block)
        self._digests[rel] = digest.hexdigest()

    def __enter__(self) -> OutputFolder:
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if kind is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            return
        try:
            self._commit()
        except BaseException:
            shutil.rmtree(self.tmp, ignore_errors=True)
            raise

    def _commit(self) -> None:
        doc = {"generator": f"reportgen {self.version}", "files": dict(sorted(self._digests.items()))}
        (self.tmp / MANIFEST).write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n", encoding="utf-8")
        old = self.out.parent / f".{self.out.name}.old-{os.getpid()}"
        if self.out.exists() and _exchange(self.tmp, self.out):
            shutil.rmtree(self.tmp, ignore_errors=True)
            return
        if self.out.exists():
            self.out.rename(old)
        try:
            self.tmp.rename(self.out)
        except BaseException:
            if old.exists() and not self.out.exists():
                old.rename(self.out)
            raise
        shutil.rmtree(old, ignore_errors=True)
