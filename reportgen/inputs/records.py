"""PEER NGA ``.AT2`` accelerogram files.

Layout (PEER NGA database): four header lines (database name; event, date, station and
component; quantity and units; the sample count and step), then the samples in any
number of columns. Two styles of the fourth line exist: ``NPTS=  4096, DT= 0.0100 SEC``
(NGA-West2) and ``4096    0.0100    NPTS, DT`` (the older NGA files).
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from reportgen.inputs.files import DataFileError, read_checked
from reportgen.limits import DEFAULT, Limits

_NEW_STYLE = re.compile(r"NPTS\s*=\s*(\d+)\s*,\s*DT\s*=\s*([-+0-9.Ee]+)", re.IGNORECASE)
_OLD_STYLE = re.compile(r"^\s*(\d+)\s+([-+0-9.Ee]+)\s+NPTS\s*,\s*DT", re.IGNORECASE)


@dataclass(frozen=True)
class GroundRecord:
    """An accelerogram as read from its file.

    Attributes
    ----------
    accel : ndarray (npts,) [record units]
        The samples, unscaled.
    dt : float [s]
    units : str
        Units named in the header (e.g. ``G``), as printed.
    header : tuple of str
        The four header lines.
    file : str
        File name.
    sha256 : str
        Digest of the file.
    """

    accel: np.ndarray
    dt: float
    units: str
    header: tuple[str, ...]
    file: str
    sha256: str

    @property
    def npts(self) -> int:
        """Number of samples."""
        return int(self.accel.size)


def read_at2(path: Path, limits: Limits = DEFAULT) -> GroundRecord:
    """Read a PEER NGA ``.AT2`` file; raise :class:`DataFileError` naming what is wrong."""
    raw = read_checked(path, limits)
    return parse_at2(path, raw, hashlib.sha256(raw).hexdigest(), limits)


def parse_at2(path: Path, raw: bytes, digest: str, limits: Limits = DEFAULT) -> GroundRecord:
    """The record in ``raw``, the bytes of ``path`` (SHA-256 ``digest``)."""
    lines = raw.decode("latin-1").splitlines()
    if len(lines) < 5:
        raise DataFileError(f"{path.name}: too short for a PEER .AT2 file (4 header lines, then data)")
    header = tuple(line.rstrip() for line in lines[:4])
    match = _NEW_STYLE.search(header[3]) or _OLD_STYLE.search(header[3])
    if match is None:
        raise DataFileError(
            f"{path.name}, line 4: expected 'NPTS= n, DT= dt SEC' or 'n dt NPTS, DT', got {header[3].strip()!r}"
        )
    npts, dt = int(match.group(1)), float(match.group(2))
    if not dt > 0 or not np.isfinite(dt):
        raise DataFileError(f"{path.name}, line 4: DT must be a positive number, got {dt}")
    if npts > limits.rows:
        raise DataFileError(f"{path.name}, line 4: " + limits.exceeded("rows", npts, "NPTS"))
    values: list[float] = []
    for number, line in enumerate(lines[4:], start=5):
        for token in line.split():
            try:
                value = float(token)
            except ValueError:
                raise DataFileError(f"{path.name}, line {number}: {token!r} is not a number") from None
            if not np.isfinite(value):
                raise DataFileError(f"{path.name}, line {number}: sample {len(values) + 1} is {token!r}, not finite")
            values.append(value)
        if len(values) > npts:
            break
    if len(values) != npts:
        held = f"{len(values)}" if len(values) < npts else "more"
        raise DataFileError(f"{path.name}: the header gives NPTS = {npts} but the file holds {held} samples")
    units_match = re.search(r"UNITS\s+OF\s+(\S+)", header[2], re.IGNORECASE)
    units = units_match.group(1) if units_match else "?"
    return GroundRecord(np.array(values), dt, units, header, path.name, digest)
