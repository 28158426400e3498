"""Writing a build: CSV/XLSX/JSON bytes, the results.json layout, and the all-or-nothing write of OUT."""

from reportgen.output.data import csv_bytes, json_bytes, xlsx_bytes
from reportgen.output.outdir import MANIFEST, check_replaceable, clean_leftovers, write_atomically
from reportgen.output.results import library_versions, results_document, summary_rows

__all__ = [
    "MANIFEST",
    "check_replaceable",
    "clean_leftovers",
    "csv_bytes",
    "json_bytes",
    "library_versions",
    "results_document",
    "summary_rows",
    "write_atomically",
    "xlsx_bytes",
]
