"""Readers of the data files a study names: tables (xlsx, csv), ground records (PEER NGA .AT2), formulas."""

from reportgen.inputs.expression import ExpressionError, parse_expression
from reportgen.inputs.files import DataFileError
from reportgen.inputs.records import GroundRecord, read_at2
from reportgen.inputs.sources import DataSource
from reportgen.inputs.store import DataFiles
from reportgen.inputs.tables import Table, read_table

__all__ = [
    "DataFileError",
    "DataFiles",
    "DataSource",
    "ExpressionError",
    "GroundRecord",
    "Table",
    "parse_expression",
    "read_at2",
    "read_table",
]
