"""Writing a build: CSV/XLSX/JSON bytes, the results.json layout, and the all-or-nothing write of OUT."""

from reportgen.output.data import json_bytes
from reportgen.output.outdir import MANIFEST, OutputFolder, check_replaceable, clean_leftovers
from reportgen.output.results import library_versions, results_document, summary_rows

__all__ = [
    "MANIFEST",
    "OutputFolder",
    "check_replaceable",
    "clean_leftovers",
    "json_bytes",
    "library_versions",
    "results_document",
    "summary_rows",
]
