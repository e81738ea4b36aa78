"""Untrusted text is written as text: never a formula, never an error value."""

from __future__ import annotations

import io
from pathlib import Path

import openpyxl
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from workbook.recalc import convert
from workbook.writing.textcells import MAX_CELL_CHARS, clean_text, is_text_cell, write_text

HOSTILE = [
    "=1+1",
    '=HYPERLINK("http://example.invalid/?leak="&A2,"Click")',
    "=cmd|' /C calc'!A0",
    "+1+1",
    "-1+1",
    "@SUM(1,1)",
    "#DIV/0!",
    "#NAME?",
    "  =1+1",
    "Nováček",
]


def round_trip(texts: list[str]) -> openpyxl.Workbook:
    wb = openpyxl.Workbook()
    for row, text in enumerate(texts, start=1):
        write_text(wb.active.cell(row, 1), text)
    buffer = io.BytesIO()
    wb.save(buffer)
    return openpyxl.load_workbook(io.BytesIO(buffer.getvalue()))


def test_the_hazard_is_real() -> None:
    # Plain openpyxl assignment turns such text into a formula and an error value.
    wb = openpyxl.Workbook()
    wb.active["A1"] = "=1+1"
    wb.active["A2"] = "#DIV/0!"
    assert wb.active["A1"].data_type == "f"
    assert wb.active["A2"].data_type == "e"


def test_hostile_text_stays_text_after_save_and_load() -> None:
    sheet = round_trip(HOSTILE).active
    for row, text in enumerate(HOSTILE, start=1):
        cell = sheet.cell(row, 1)
        assert is_text_cell(cell) and cell.value == text
        assert cell.quotePrefix is text.lstrip().startswith(("=", "+", "-", "@"))


def test_clean_text() -> None:
    assert clean_text("a\x00b\x1fc") == "a\ufffdb\ufffdc"
    assert clean_text("a\r\nb\rc") == "a\nb\nc"
    assert clean_text("\ud800") == "\ufffd"
    assert len(clean_text("x" * (MAX_CELL_CHARS + 5))) == MAX_CELL_CHARS
    with pytest.raises(TypeError):
        clean_text(3)  # type: ignore[arg-type]


def test_empty_text_leaves_the_cell_empty() -> None:
    wb = openpyxl.Workbook()
    assert write_text(wb.active["A1"], "").value is None


# Any code point, surrogates and controls included.
ANY_TEXT = st.text(alphabet=st.characters(codec=None, exclude_categories=()), max_size=60)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.one_of(ANY_TEXT, st.text().map(lambda t: "=" + t)), min_size=1, max_size=5))
def test_arbitrary_text_never_yields_a_formula(texts: list[str]) -> None:
    sheet = round_trip(texts).active
    for row, text in enumerate(texts, start=1):
        cell = sheet.cell(row, 1)
        expected = clean_text(text)
        if expected:
            assert is_text_cell(cell) and cell.value == expected
        else:
            assert cell.value is None


@pytest.mark.libreoffice
def test_text_stays_text_after_libreoffice_recalculation(tmp_path: Path, libreoffice: None) -> None:
    wb = openpyxl.Workbook()
    for row, text in enumerate(HOSTILE, start=1):
        write_text(wb.active.cell(row, 1), text)
    wb.active["B1"] = "=1+1"  # a genuine formula, as a control: LibreOffice computes it
    path = tmp_path / "texts.xlsx"
    wb.save(path)
    recalculated = openpyxl.load_workbook(convert(path, "xlsx", tmp_path / "lo"))
    values = openpyxl.load_workbook(tmp_path / "lo" / "texts.xlsx", data_only=True)
    assert recalculated.active["B1"].data_type == "f"
    assert values.active["B1"].value == 2
    for row, text in enumerate(HOSTILE, start=1):
        cell = recalculated.active.cell(row, 1)
        assert is_text_cell(cell) and cell.value == text
        assert values.active.cell(row, 1).value == text
