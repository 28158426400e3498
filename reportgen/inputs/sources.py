"""Provenance of a data file used by a run, as the report and results.json state it."""

from __future__ import annotations

from dataclasses import asdict, dataclass


@dataclass(frozen=True)
class DataSource:
    """One data file a run read.

    Attributes
    ----------
    file : str
        ``file`` or ``file [sheet]``.
    sha256 : str
        Digest of the file's bytes.
    rows : int
        Samples read.
    use : str
        What the run used it for ('' for the loading itself).
    header : tuple of str
        A record's header lines.
    dt : float or None [s]
        A record's sample interval.
    units : str or None
        Units of the record's values in the file.
    scale : float or None
        Factor applied to the file's values.
    read_as : tuple of str
        How the file was read where it could have been read otherwise (encoding, separator).
    """

    file: str
    sha256: str
    rows: int
    use: str = ""
    header: tuple[str, ...] = ()
    dt: float | None = None
    units: str | None = None
    scale: float | None = None
    read_as: tuple[str, ...] = ()

    def notes(self) -> list[str]:
        """Sentences for the report saying how the file was read."""
        return [f"{self.file} was {how}." for how in self.read_as]

    def to_json(self) -> dict[str, object]:
        """The entry of results.json: the fields that apply."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items() if v not in (None, "", ())}
