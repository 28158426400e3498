"""Reading a data file's bytes within the limits: regular files only, bounded size."""

from __future__ import annotations

import stat
import zipfile
from io import BytesIO
from pathlib import Path

from reportgen.limits import DEFAULT, Limits


class DataFileError(ValueError):
    """A data file that cannot be used; the message names file, sheet, row and column."""


def read_checked(path: Path, limits: Limits = DEFAULT) -> bytes:
    """The bytes of a regular file no larger than ``limits.file_bytes``.

    A FIFO, a device (``/dev/zero``) or a folder is refused before anything is read from it.
    """
    try:
        info = path.stat()
    except FileNotFoundError:
        raise DataFileError(f"{path}: no such file") from None
    except OSError as exc:
        raise DataFileError(f"{path}: cannot be read ({exc.strerror})") from None
    if not stat.S_ISREG(info.st_mode):
        raise DataFileError(f"{path}: not a regular file (a data file must be a file, not a device, pipe or folder)")
    if info.st_size > limits.file_bytes:
        raise DataFileError(f"{path.name}: " + limits.exceeded("file_bytes", info.st_size, "the file's size"))
    try:
        with open(path, "rb") as fh:
            data = fh.read(limits.file_bytes + 1)
    except OSError as exc:
        raise DataFileError(f"{path}: cannot be read ({exc.strerror})") from None
    if len(data) > limits.file_bytes:
        raise DataFileError(f"{path.name}: " + limits.exceeded("file_bytes", len(data), "the file's size"))
    return data


def check_inflated(data: bytes, name: str, limits: Limits = DEFAULT) -> None:
    """Refuse a zip-based workbook whose members inflate beyond ``limits.inflated_bytes``."""
    try:
        with zipfile.ZipFile(BytesIO(data)) as archive:
            inflated = sum(member.file_size for member in archive.infolist())
    except zipfile.BadZipFile:
        raise DataFileError(f"{name}: cannot be read as a workbook (not a zip archive)") from None
    if inflated > limits.inflated_bytes:
        raise DataFileError(f"{name}: " + limits.exceeded("inflated_bytes", inflated, "the workbook's inflated size"))


def column_letter(n: int) -> str:
    """The spreadsheet name of the 1-based column ``n``: 1 -> A, 27 -> AA."""
    letters = ""
    while n > 0:
        n, rest = divmod(n - 1, 26)
        letters = chr(ord("A") + rest) + letters
    return letters
