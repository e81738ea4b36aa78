"""Cached values written into formula cells: each type as Excel writes it (ECMA-376
Part 1, §18.3.1.4 ``c``, ``t`` = n / str / b / e), plain cells left alone."""

from __future__ import annotations

import io

import openpyxl
from openpyxl.worksheet.formula import ArrayFormula

from workbook.writing import styles
from workbook.writing.cached import fill_cached_values
from workbook.writing.layout import BuildContext, Sheet
from workbook.writing.ledger import Ledger
from workbook.writing.reproducible import workbook_bytes


def test_each_type_is_cached_as_its_cell_type():
    xml = ('<sheetData><row r="1"><c r="A1" s="2"><f>1/3</f><v/></c>'
           '<c r="B1"><f>"a"&amp;"&lt;b"</f><v></v></c><c r="C1"><f>1=1</f><v/></c>'
           '<c r="D1"><f>1/0</f></c><c r="E1" t="n"><v>7</v></c><c r="F1" s="3"/></row></sheetData>')
    out = fill_cached_values(xml, {"A1": 1 / 3, "B1": "a<b", "C1": True, "D1": "#DIV/0!",
                                   "E1": 99.0, "F1": 2.5})
    assert '<c r="A1" s="2"><f>1/3</f><v>0.3333333333333333</v></c>' in out
    assert '<c r="B1" t="str"><f>"a"&amp;"&lt;b"</f><v>a&lt;b</v></c>' in out
    assert '<c r="C1" t="b"><f>1=1</f><v>1</v></c>' in out
    assert '<c r="D1" t="e"><f>1/0</f><v>#DIV/0!</v></c>' in out
    assert '<c r="E1" t="n"><v>7</v></c>' in out  # a plain value is never overwritten
    assert '<c r="F1" s="3"><v>2.5</v></c>' in out  # a member of an array formula


def test_a_sheet_written_through_layout_gets_its_cached_values_in_the_file():
    # Any builder that writes through layout.Sheet gets the cache, plain formulas included.
    wb = openpyxl.Workbook()
    styles.register_styles(wb)
    ctx = BuildContext(wb, Ledger(), results=None)
    sheet = Sheet(ctx, wb.active)
    sheet.value("A1", 4.0)
    sheet.formula("A2", "=A1*2", 8.0, quantity="count", role="computed")
    sheet.plain_formula("A3", '="x"&A1', cached="x4")
    sheet.array("B1:B2", "=TRANSPOSE({1,2})", [1.0, 2.0], quantity="count", role="computed")
    assert isinstance(wb.active["B1"].value, ArrayFormula)
    values = openpyxl.load_workbook(io.BytesIO(workbook_bytes(wb, cached=ctx.cached)),
                                    data_only=True).active
    assert [values[r].value for r in ("A1", "A2", "A3", "B1", "B2")] == [4, 8, "x4", 1, 2]
