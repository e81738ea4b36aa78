"""The streaming reader against openpyxl, the independent reading of the same files,
and on the forms of sheet XML that spreadsheets other than openpyxl write."""

from __future__ import annotations

import datetime as dt
import math
import re
from pathlib import Path

import openpyxl
import pytest
from openpyxl.workbook.defined_name import DefinedName

from tests.conftest import ROOT
from tests.workbook import hostile
from workbook.classwork.classroom import make_class
from workbook.errors import XmlAttackError
from workbook.reading.cellreader import NotANumber, read_named_cells
from workbook.reading.submission import named_cells


def _openpyxl_values(path: Path) -> dict[tuple[str, str], object]:
    wb = openpyxl.load_workbook(path, data_only=True)
    out = {}
    for name, defined in wb.defined_names.items():
        if name.startswith("_xlnm"):
            continue
        for sheet, ref in defined.destinations:
            block = wb[sheet][ref.replace("$", "")]
            rows = block if isinstance(block, tuple) else ((block,),)
            for row in rows:
                for c in row if isinstance(row, tuple) else (row,):
                    out[(sheet, c.coordinate)] = c.value
    return out


def test_every_named_cell_of_a_class_exercise_reads_as_openpyxl_reads_it(tmp_path):
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n1;Eva =Dvořáková & <Co>\n", encoding="utf-8")
    result = make_class(roster, ROOT / "templates" / "class-exercise.toml", tmp_path / "c",
                        seed=5, quiet=True, workers=1)
    path = result.members[0].path
    expected = _openpyxl_values(path)
    book = read_named_cells(path)
    assert len(expected) > 300
    for (sheet, coordinate), value in expected.items():
        found = book[sheet][coordinate].value
        if isinstance(value, dt.datetime | dt.date | dt.time):
            continue  # openpyxl turns date-formatted numbers into dates; the reader never
        assert found == value, (sheet, coordinate)


def _sheet_xml(rows: str, declaration: str = '<?xml version="1.0" encoding="UTF-8"?>') -> str:
    return (declaration + '<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/'
            '2006/main"><dimension ref="A1"/><sheetData>' + rows + "</sheetData></worksheet>")


def _with_sheet(tmp_path: Path, xml: bytes, ref: str = "Data!$A$1:$C$3") -> Path:
    good = hostile.make_good_xlsx(tmp_path, "base.xlsx")
    wb = openpyxl.load_workbook(good)
    wb.defined_names["block"] = DefinedName("block", attr_text=ref)
    wb.save(good)
    return hostile.rewrite_member(good, tmp_path / "case.xlsx", "xl/worksheets/sheet1.xml",
                                  lambda _old: xml)


def _block(path: Path) -> list[object]:
    return [c.value for _, _, c in named_cells(read_named_cells(path), "block")]


@pytest.mark.parametrize("form", ["plain", "no_r", "prefixed", "comment", "utf16", "single_quotes"])
def test_sheet_xml_in_the_forms_spreadsheets_write(tmp_path, form):
    rows = ('<row r="1"><c r="A1"><v>1.5</v></c><c r="B1" t="inlineStr"><is><r><t>a&amp;</t>'
            '</r><r><t>b</t></r><rPh><t>x</t></rPh></is></c><c r="C1" t="b"><v>1</v></c></row>'
            '<row r="2"><c r="A2" t="e"><v>#DIV/0!</v></c><c r="B2"><f>A1*2</f><v>3</v></c>'
            '<c r="C2" t="str"><f>"x"</f><v>x</v></c></row>'
            '<row r="3"><c r="C3" s="1"/></row>')
    xml = _sheet_xml(rows)
    if form == "no_r":  # cells after the first of a row named by their order only
        xml = re.sub(r'<c r="[BC]\d"', "<c", xml)
    elif form == "prefixed":
        xml = xml.replace("<worksheet xmlns=", "<x:worksheet xmlns:x=").replace(
            "</worksheet>", "</x:worksheet>")
        xml = re.sub(r"<(/?)(sheetData|row|c|v|f|is|r|t|rPh|dimension)\b", r"<\1x:\2", xml)
    elif form == "comment":
        xml = xml.replace("<sheetData>", "<sheetData><!-- <c r=\"A1\"><v>9</v></c> -->")
    elif form == "single_quotes":
        xml = xml.replace('r="A1"', "r='A1'")
    data = xml.encode()
    if form == "utf16":
        data = xml.replace('encoding="UTF-8"', 'encoding="UTF-16"').encode("utf-16")
    values = _block(_with_sheet(tmp_path, data))
    assert values == [1.5, "a&b", True, "#DIV/0!", 3, "x", None, None, None]


def test_hostile_numbers_never_raise(tmp_path):
    rows = "".join(f'<row r="{i}"><c r="A{i}"><v>{v}</v></c></row>' for i, v in
                   enumerate(["NaN", "-Infinity", "1e999", "7" * 5000], start=1))
    values = _block(_with_sheet(tmp_path, _sheet_xml(rows).encode(), "Data!$A$1:$A$4"))
    assert all(isinstance(v, NotANumber) for v in values)
    assert not any(isinstance(v, float) and not math.isfinite(v) for v in values)


def test_a_dtd_in_a_sheet_is_refused_by_the_reader_itself(tmp_path):
    xml = ('<?xml version="1.0"?><!DOCTYPE w [<!ENTITY a "aaaa">]>'
           + _sheet_xml('<row r="1"><c r="A1"><v>1</v></c></row>', ""))
    path = _with_sheet(tmp_path, xml.encode())
    with pytest.raises(XmlAttackError):
        read_named_cells(path)


def test_a_quoted_sheet_name_with_an_apostrophe(tmp_path):
    good = hostile.make_good_xlsx(tmp_path, "q.xlsx", value=4.25)
    wb = openpyxl.load_workbook(good)
    wb["Data"].title = "Eva's data"
    wb.defined_names["answer"] = DefinedName("answer", attr_text="'Eva''s data'!$A$1")
    wb.save(good)
    assert named_cells(read_named_cells(good), "answer")[0][2].value == 4.25


@pytest.mark.parametrize("form", ["plain", "no_r"])
def test_a_cell_no_name_covers_is_read_with_its_sheet_once(tmp_path, form, monkeypatch):
    # Follow-through reads the cells the key's formulas refer to, named or not.
    from workbook.reading import cellreader

    rows = ('<row r="1"><c r="A1"><v>1</v></c><c r="B1"><v>2</v></c></row>'
            '<row r="5"><c r="D5"><v>7.25</v></c></row>')
    xml = _sheet_xml(rows)
    if form == "no_r":
        xml = xml.replace('<c r="B1"', "<c")
    book = read_named_cells(_with_sheet(tmp_path, xml.encode(), "Data!$A$1"))
    wanted = []
    real_scan = cellreader._scan_sheet
    monkeypatch.setattr(cellreader, "_scan_sheet",
                        lambda *a: wanted.append(a[4]) or real_scan(*a))
    assert book["Data"]["A1"].value == 1 and wanted == []  # read with the name
    assert book["Data"]["D5"].value == 7.25 and book["Data"]["B1"].value == 2
    assert book["Data"]["Z9"].value is None
    assert wanted == [cellreader.ALL_CELLS]  # one more pass over the sheet, not one a cell


@pytest.mark.parametrize("scope", ["²", "x", "-1", ""])
def test_a_sheet_scope_that_is_not_a_number_is_no_scope(tmp_path, scope):
    # str.isdigit() holds for "²", which int() refuses: the scope is read as absent
    good = hostile.make_good_xlsx(tmp_path, "scope.xlsx", value=4.25)
    case = hostile.rewrite_member(
        good, tmp_path / "case.xlsx", "xl/workbook.xml",
        lambda xml: xml.replace(b'<definedName name="answer">',
                                f'<definedName name="answer" localSheetId="{scope}">'.encode()))
    book = read_named_cells(case)
    assert [n.sheet_scope for n in book.defined_names["answer"]] == [None]
    assert named_cells(book, "answer")[0][2].value == 4.25
