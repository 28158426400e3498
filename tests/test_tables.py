"""Reading tabulated loads (.xlsx, .csv) and PEER NGA .AT2 records."""

import shutil
import zipfile
from pathlib import Path

import numpy as np
import pytest
from openpyxl import Workbook

from reportgen.inputs import DataFileError, read_at2, read_table

DATA = Path(__file__).parent / "data"


def _xlsx(path, rows, sheet="Sheet1", extra_sheet=None):
    book = Workbook()
    ws = book.active
    ws.title = sheet
    for row in rows:
        ws.append(row)
    if extra_sheet:
        book.create_sheet(extra_sheet).append(["x"])
    book.save(path)
    return path


def test_xlsx_by_header_names(tmp_path):
    path = _xlsx(tmp_path / "load.xlsx", [["time", "F1", "F2"], [0, 0, 1], [0.5, 10, 2], [1.0, 5, 3]])
    table = read_table(path, "Sheet1", ["time", "F2"])
    assert table.time.tolist() == [0, 0.5, 1.0]
    assert table.values[:, 0].tolist() == [1, 2, 3]
    assert table.names == ("F2",)


def test_xlsx_default_columns_first_sheet_and_indices(tmp_path):
    path = _xlsx(tmp_path / "load.xlsx", [[0, 0, 7], [1, 10, 8]], extra_sheet="other")
    assert read_table(path).values[:, 0].tolist() == [0, 10]
    assert read_table(path, None, [1, 3]).values[:, 0].tolist() == [7, 8]


@pytest.mark.parametrize(
    ("rows", "kwargs", "message"),
    [
        ([["t", "F"], [0, 0], [1, "ten"]], {}, r"Sheet1\], cell B3: 'ten' is not a number"),
        ([["t", "F"], [0, 0], [1, None], [2, 1]], {}, r"cell B3: empty cell"),
        ([["t", "F"], [0, 0], [0, 1]], {}, r"cell A3: time must increase strictly"),
        ([["t", "F"], [0, 0]], {}, r"at least two rows"),
        ([["t", "F"], [0, 0], [1, 1]], {"columns": ["t", "G"]}, r"no column named 'G'"),
        ([["t", "F"], [0, 0], [1, 1]], {"sheet": "Loads"}, r"no sheet 'Loads' \(sheets: Sheet1\)"),
        ([["t", "F"], [0, 0], [1, 1]], {"columns": [1, 5]}, r"column 5 is past the last column"),
    ],
)
def test_xlsx_errors_name_file_sheet_row_and_column(tmp_path, rows, kwargs, message):
    path = _xlsx(tmp_path / "bad.xlsx", rows)
    with pytest.raises(DataFileError, match=message):
        read_table(path, kwargs.get("sheet"), kwargs.get("columns"))


def _with_cached_formulas(path, cached):
    """Write formulas with cached values the way Excel and LibreOffice save them (<f> and <v>)."""
    book = Workbook()
    ws = book.active
    ws.title = "Sheet1"
    ws.append(["t", "F"])
    for i in range(3):
        ws.append([i * 0.5, f"=A{i + 2}*20"])
    book.save(path)
    tmp = path.with_suffix(".tmp")
    with zipfile.ZipFile(path) as src, zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            data = src.read(info.filename)
            if info.filename == "xl/worksheets/sheet1.xml" and cached:
                for i in range(3):
                    data = data.replace(
                        f"<f>A{i + 2}*20</f><v />".encode(), f"<f>A{i + 2}*20</f><v>{i * 10}</v>".encode()
                    )
            dst.writestr(info, data)
    shutil.move(tmp, path)
    return path


def test_formula_cells_are_read_through_their_cached_values(tmp_path):
    table = read_table(_with_cached_formulas(tmp_path / "f.xlsx", cached=True))
    assert table.values[:, 0].tolist() == [0.0, 10.0, 20.0]


def test_formula_without_cached_value_is_an_error(tmp_path):
    with pytest.raises(DataFileError, match=r"cell B2: formula =A2\*20 has no cached value"):
        read_table(_with_cached_formulas(tmp_path / "f.xlsx", cached=False))


def test_shipped_spreadsheet_fixture_with_formulas():
    # tests/data/formulas_libreoffice.xlsx: column B holds formulas =A*100 with values cached by the saver
    table = read_table(DATA / "formulas_libreoffice.xlsx", None, ["time", "force"])
    assert np.allclose(table.values[:, 0], 100 * table.time)


def test_csv_with_header_semicolons_and_errors(tmp_path):
    path = tmp_path / "load.csv"
    path.write_text("time;force\n0;0\n0.5;1.5\n1;-2\n")
    table = read_table(path, None, ["time", "force"])
    assert table.values[:, 0].tolist() == [0, 1.5, -2]
    path.write_text("t,F\n0,0\n1,x\n")
    with pytest.raises(DataFileError, match=r"load.csv, line 3, column 2: 'x' is not a number"):
        read_table(path)
    with pytest.raises(DataFileError, match="no sheets"):
        read_table(path, "Sheet1")


def test_missing_file_and_unknown_format(tmp_path):
    with pytest.raises(DataFileError, match="no such file"):
        read_table(tmp_path / "none.xlsx")
    (tmp_path / "x.txt").write_text("")
    with pytest.raises(DataFileError, match="unsupported table format"):
        read_table(tmp_path / "x.txt")
    (tmp_path / "x.ods").write_text("")
    with pytest.raises(DataFileError, match=r"x\.ods: cannot be read as a workbook"):
        read_table(tmp_path / "x.ods")


def test_at2_old_style_header():
    rec = read_at2(DATA / "NIS090.AT2")
    assert rec.npts == 4096 and rec.dt == 0.01 and rec.units == "G"
    assert rec.accel[0] == pytest.approx(0.233833e-06)
    assert rec.accel[-1] == pytest.approx(0.496963e-04)
    assert "NISHI-AKASHI" in rec.header[1]


def test_at2_new_style_header(tmp_path):
    old = (DATA / "NIS090.AT2").read_text().splitlines()
    values = " ".join(old[4:12]).split()[:40]
    lines = [
        "PEER NGA STRONG MOTION DATABASE RECORD",
        "Kobe 1995, Nishi-Akashi, 090",
        "ACCELERATION TIME SERIES IN UNITS OF G",
        "NPTS=   40, DT=   .0100 SEC",
    ]
    lines += ["  ".join(values[i : i + 8]) for i in range(0, 40, 8)]  # 8 per line, unlike the 5 of the old file
    path = tmp_path / "newstyle.AT2"
    path.write_text("\n".join(lines) + "\n")
    rec = read_at2(path)
    assert rec.npts == 40 and rec.dt == 0.01
    assert np.allclose(rec.accel, read_at2(DATA / "NIS090.AT2").accel[:40])


def test_at2_count_mismatch_and_bad_header(tmp_path):
    path = tmp_path / "bad.AT2"
    path.write_text("a\nb\nc\nNPTS=  3, DT= 0.01 SEC\n1 2\n")
    with pytest.raises(DataFileError, match="NPTS = 3 but the file holds 2"):
        read_at2(path)
    path.write_text("a\nb\nc\nsomething else\n1 2\n")
    with pytest.raises(DataFileError, match="line 4"):
        read_at2(path)
