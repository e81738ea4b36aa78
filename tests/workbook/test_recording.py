"""A recorded cell is what openpyxl makes of the same call (workbook.writing.recording).

The independent source is openpyxl: the same `Sheet` calls are made on an openpyxl
worksheet and on a recording, and every cell's value, data type, named style, number
format and quote prefix must agree, however often a look repeats.
"""

from __future__ import annotations

import json

import openpyxl
import pytest

from tests.workbook.test_textcells import HOSTILE
from workbook.writing import recording, styles
from workbook.writing.layout import BuildContext, FormulaColumn
from workbook.writing.ledger import Ledger
from workbook.writing.recording import RecordingWorkbook, fingerprint


def _write(sheet) -> None:
    """Texts, values, formulas and array formulas of every role, each look used more
    than once."""
    sheet.text("J1", "=quoted", styles.EQUATION)  # the first cell of its look quoted,
    sheet.text("J2", "plain", styles.EQUATION)  # the next not
    row = 1
    for text in ["Title", "", *HOSTILE, "Title", "x" * 1500, "a\r\nb\x00"]:
        sheet.text(f"A{row}", text, styles.LABEL)
        sheet.text(f"B{row}", text, styles.NOTE)
        sheet.text(f"C{row}", text)
        row += 1
    for value in (1.5, 2, -0.0, True):
        sheet.value(f"D{row}", value, styles.GIVEN, "deg")
        sheet.value(f"E{row}", value)
        row += 1
    for role in ("answer", "given", "computed", "answer", "given", "computed"):
        sheet.formula(f"F{row}", f"=D{row}*2", 3.0, quantity="heading", role=role, kind="deg")
        sheet.formula(f"G{row}", f"=E{row}", 2.0, quantity="count", role=role, name=f"n{row}")
        sheet.formula(f"H{row}", '="text"', "text", quantity="count", role=role)
        row += 1
    for role in ("answer", "computed", "answer"):
        sheet.array(f"B{row}:D{row + 1}", "=MMULT(D1:E2,D1:F2)", [[1, 2, 3], [4, 5, -0.0]],
                    quantity="matrix", name=f"m{row}", role=role, kind="matrix")
        row += 2
    sheet.label(f"A{row}", "sheet.swing", n=24)
    sheet.label(f"B{row}", "sheet.swing", n=24)
    row += 1
    sheet.values([f"A{row}", f"A{row + 1}", f"A{row + 2}"], [1, -0.0, 2.5], styles.GIVEN, "deg")
    sheet.formula_rows(*_rows(row))


def _rows(row: int) -> tuple:
    """`Sheet.formula_rows` arguments: two rows of one column of each role, from ``row``."""
    columns = [FormulaColumn("heading", "psi", role="given", kind="deg"),
               FormulaColumn("count", "n", role="answer"),
               FormulaColumn("deviation", "", "5.4", role="computed", kind="deg")]
    cells = [[(f"B{r}", f"=A{r}*2"), (f"C{r}", f"=B{r}"), (f"D{r}", '="x"')]
             for r in (row, row + 1)]
    return columns, cells, [[1.0, -0.0], [2, 3.5], ["x", "y"]], 4


def test_formula_rows_make_what_one_formula_per_cell_makes():
    """The same cells and ledger entries, in the same order, as `Sheet.formula` row by row."""
    for mode in ("solution", "exercise"):
        made = []
        for batch in (True, False):
            wb = openpyxl.Workbook()
            styles.register_styles(wb)
            ctx = BuildContext(wb, Ledger(), None, mode=mode)
            sheet = ctx.new_sheet("x", "X")
            columns, cells, values, first = _rows(3)
            if batch:
                sheet.formula_rows(columns, cells, values, first)
            else:
                for i, row in enumerate(cells):
                    for c, (column, (ref, formula)) in enumerate(zip(columns, row, strict=True)):
                        sheet.formula(ref, formula, values[c][i], quantity=column.quantity,
                                      name=column.name, equation=column.equation,
                                      index=first + i, role=column.role, kind=column.kind)
            made.append((_looks(wb.worksheets[0]._cells.items()), ctx.ledger.to_json(),  # noqa: SLF001
                         ctx.ledger.given_names, ctx.cached))
        assert made[0] == made[1]
        assert [e["index"] for e in json.loads(made[0][1])] == [4, 4, 4, 5, 5, 5]


def _looks(cells) -> dict:
    return {key: (fingerprint(cell.value), cell.data_type, cell.style, cell.number_format,
                  bool(cell.quotePrefix)) for key, cell in cells}


@pytest.mark.parametrize("mode", ["solution", "exercise"])
def test_recorded_cells_are_the_cells_openpyxl_makes(mode):
    wb = openpyxl.Workbook()
    styles.register_styles(wb)
    direct = BuildContext(wb, Ledger(), None, mode=mode)
    _write(direct.new_sheet("x", "X"))
    recorded = BuildContext(RecordingWorkbook(), Ledger(), None, mode=mode)
    _write(recorded.new_sheet("x", "X"))
    ws = wb.worksheets[0]
    found = _looks(recorded.workbook.worksheets[0].cells.items())
    assert found == _looks(ws._cells.items())  # noqa: SLF001
    assert recorded.ledger.to_json() == direct.ledger.to_json()
    assert recorded.cached == direct.cached


def _page_log(print_area: str) -> list:
    recorded = BuildContext(RecordingWorkbook(), Ledger(), None)
    sheet = recorded.new_sheet("x", "X")
    sheet.widths({"A": 30, "B": 14.5})
    sheet.page(print_area, freeze="A6", fit_height=2)
    sheet.height(4, 58)
    return recorded.workbook.log


def test_print_setup_repeated_from_memory_is_logged_as_made(monkeypatch):
    monkeypatch.setattr(recording, "_REPLAYS", {})
    first = _page_log("A1:H40")  # made by the setup's own calls
    assert len(recording._REPLAYS) == 3  # noqa: SLF001
    assert first[-1] == ("sheet0.row_dimensions[4].height=", "58.0")
    assert first == _page_log("A1:H40")  # the second time from memory
    assert ("sheet0.column_dimensions[\'B\'].width=", "14.5") in first
    assert ("sheet0.print_title_rows=", "'1:5'") in first
    assert ("sheet0.print_area=", "'A1:H41'") in _page_log("A1:H41")


def test_pending_points_are_written_by_value_bits():
    from openpyxl.compat import safe_string

    from workbook.writing.recording import PendingPoints

    for values in ([0.0, 1.5], [-0.0, 1.5], [0.0, 1.5], [2, 1.5], [1e-300, 1 / 3, 1e16]):
        expected = "".join(f'<pt idx="{i}"><v>{safe_string(v)}</v></pt>'
                           for i, v in enumerate(values))
        assert PendingPoints(values).points == expected.encode()


def test_a_row_height_is_set_on_an_openpyxl_sheet():
    wb = openpyxl.Workbook()
    BuildContext(wb, Ledger(), None).new_sheet("x", "X").height(4, 58)
    assert wb.worksheets[0].row_dimensions[4].height == 58
