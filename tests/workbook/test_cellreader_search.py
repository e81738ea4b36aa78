"""The reader finds a sheet's wanted cells by one pattern of their coordinates up to a
few thousand cells and by a lookup per cell beyond; both read what openpyxl reads, and
a cell inside a cell (which no spreadsheet writes) falls back to the lookup."""

from __future__ import annotations

from pathlib import Path

import openpyxl
import pytest
from openpyxl.workbook.defined_name import DefinedName

from tests.workbook import hostile
from workbook.reading.cellreader import read_named_cells
from workbook.reading.submission import named_cells


@pytest.mark.parametrize("rows", [40, 3000])  # 120 wanted cells, and 9000 (past the pattern)
def test_wanted_cells_read_as_openpyxl_reads_them(tmp_path, rows):
    path = tmp_path / "many.xlsx"
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Data"
    for r in range(1, rows + 1):
        ws.cell(r, 1, r * 0.25)
        ws.cell(r, 2, f"text {r}" if r % 7 == 0 else -r)
        ws.cell(r, 3, f"=A{r}*2")
        ws.cell(r, 4, 99)  # not wanted
    wb.defined_names["block"] = DefinedName("block", attr_text=f"Data!$A$1:$C${rows}")
    wb.save(path)
    expected = openpyxl.load_workbook(path, data_only=True)  # no cached values: None
    values = [c.value for _, _, c in named_cells(read_named_cells(path), "block")]
    assert values == [c.value for row in expected["Data"][f"A1:C{rows}"] for c in row]


def test_a_cell_inside_a_cell_is_read_by_the_lookup(tmp_path):
    xml = (b'<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/2006/main">'
           b'<sheetData><row r="1"><c r="A1"><c r="B1"><v>2</v></c><v>1</v></c>'
           b'<c r="C1"><v>3</v></c></row></sheetData></worksheet>')
    good = hostile.make_good_xlsx(tmp_path, "base.xlsx")
    wb = openpyxl.load_workbook(good)
    wb.defined_names["block"] = DefinedName("block", attr_text="Data!$A$1:$C$1")
    wb.save(good)
    case = hostile.rewrite_member(good, tmp_path / "case.xlsx", "xl/worksheets/sheet1.xml",
                                  lambda _old: xml)
    values = [c.value for _, _, c in named_cells(read_named_cells(case), "block")]
    # B1 and C1 are found whatever A1 holds; A1 reads the first <v> after its start tag
    assert values == [2, 2, 3]


@pytest.mark.parametrize("text", [b"1.5", b" 1.5 ", b"-0.25", b"-0.0", b"1.", b".5", b"1.5e3",
                                  b"1.5E-3", b"1_0.5", b"+1.5", b"1.5\t", b"12345678901234.5",
                                  b"1.5e999", b"-1.5e999", b"nan", b"1.2.3", b"12", b"-7",
                                  b"123456789012345678", b"\xd9\xa1.5", b"\xa01.5", b"", b"."])
def test_a_plain_number_read_from_its_bytes_is_what_its_text_reads(text):
    """A plain number's cell (``<c r="A1"><v>…</v></c>``), read from its bytes, holds what
    `_number` reads from its text: a float, an int for an integer, `NotANumber` else."""
    from workbook.reading.cellreader import ALL_CELLS, ReadLimits, _number, _self_named_cells

    data = b'<sheetData><row r="1"><c r="A1" s="3"><v>' + text + b"</v></c></row></sheetData>"
    cell = _self_named_cells(data, ALL_CELLS, "Data", Path("x.xlsx"), ReadLimits())["A1"]
    expected = _number(text.decode("utf-8", "replace"))
    assert (type(cell.value), repr(cell.value)) == (type(expected), repr(expected))
    assert (cell.data_type, cell.formula) == ("n", False)
