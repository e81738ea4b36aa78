"""A sheet is read by a search of its checked bytes when it is plain, and by expat's
callbacks (`_SheetPart`) when expat meets what only they read right; a cell that does
not name itself first sends the search to document order.  Whatever the path, the
cells read are those the callback parser reads from the same bytes, the independent
reading here, and a part read in one piece reads as one read in chunks."""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.workbook.defined_name import DefinedName

from tests.workbook import hostile
from workbook.errors import InputLimitError, WorkbookParseError
from workbook.reading import cellreader
from workbook.reading.cellreader import ReadLimits, read_named_cells
from workbook.reading.submission import named_cells

SHEET = "xl/worksheets/sheet1.xml"
DECLARATION = '<?xml version="1.0" encoding="UTF-8"?>'
ROWS = ('<row r="1"><c r="A1" s="2"><v>1.5</v></c><c r="B1" t="inlineStr"><is><r><t>a&amp;'
        '</t></r><r><t>é ψ</t></r><rPh><t>x</t></rPh></is></c><c r="C1" t="b"><v>1</v></c>'
        '</row><row r="2"><c r="A2" t="e"><v>#DIV/0!</v></c><c r="B2"><f>A1*2</f><v>3</v></c>'
        '<c r="C2" t="str"><f>"x"</f><v>x</v></c></row>'
        '<row r="3"><c r="A3"><v>-0.25</v></c><c r="C3" s="1"/></row>')
# The cells as the sheet above holds them, row by row (the ground truth of every form).
EXPECTED = [1.5, "a&é ψ", True, "#DIV/0!", 3, "x", -0.25, None, None]


def _sheet(rows: str = ROWS, declaration: str = DECLARATION) -> str:
    return (declaration + '<worksheet xmlns="http://schemas.openxmlformats.org/spreadsheetml/'
            '2006/main"><dimension ref="A1:C3"/><sheetData>' + rows + "</sheetData></worksheet>")


FORMS = {
    "plain": lambda: _sheet().encode(),
    "comment": lambda: _sheet().replace(
        "<sheetData>", '<sheetData><!-- <c r="A1"><v>9</v></c> -->').encode(),
    "comment_after_root": lambda: (_sheet() + "<!-- saved -->").encode(),
    "cdata": lambda: _sheet(ROWS.replace("<t>a&amp;</t>", "<t><![CDATA[a&]]></t>")).encode(),
    "instruction": lambda: _sheet().replace(
        "<sheetData>", '<sheetData><?mso-application progid="Excel.Sheet"?>').encode(),
    "latin1": lambda: _sheet(ROWS.replace(" ψ", ""), '<?xml version="1.0" encoding="ISO-8859-1"?>'
                             ).encode("latin-1"),
    "utf16_declared": lambda: _sheet(declaration='<?xml version="1.0" encoding="UTF-16"?>'
                                     ).encode("utf-16"),
    "utf16_no_bom": lambda: _sheet(declaration='<?xml version="1.0" encoding="UTF-16"?>'
                                   ).encode("utf-16-le"),
    "utf8_lowercase": lambda: _sheet(declaration='<?xml version="1.0" encoding="utf-8"?>'
                                     ).encode(),
    "no_declaration": lambda: _sheet(declaration="").encode(),
    "newline_before_r": lambda: _sheet().replace('<c r="B1"', '<c\n r="B1"').encode(),
    "tab_before_r": lambda: _sheet().replace('<c r="C2"', '<c\tr="C2"').encode(),
    "return_before_r": lambda: _sheet().replace('<c r="A3"', '<c\r\n r="A3"').encode(),
    "other_attribute_first": lambda: _sheet().replace('<c r="C1" t="b"', '<c t="b" r="C1"').encode(),
    "no_r": lambda: re.sub(r'<c r="[BC]\d"', "<c", _sheet()).encode(),
    "empty_cell_without_r": lambda: _sheet().replace('<c r="C3" s="1"/>', "<c/>").encode(),
    "cell_without_attributes": lambda: _sheet().replace('<c r="A3">', "<c>").encode(),
    "prefixed": lambda: re.sub(r"<(/?)(worksheet|sheetData|row|c|v|f|is|r|t|rPh|dimension)\b",
                               r"<\1x:\2", _sheet().replace("<worksheet xmlns=",
                                                            "<worksheet xmlns:x=")).encode(),
    "bom": lambda: b"\xef\xbb\xbf" + _sheet().encode(),
}
_OTHER_TEXT = {"latin1": "a&é"}  # B1 without the ψ Latin-1 cannot write


@pytest.fixture(scope="module")
def base(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("paths")
    good = hostile.make_good_xlsx(folder, "base.xlsx")
    wb = openpyxl.load_workbook(good)
    wb.defined_names["block"] = DefinedName("block", attr_text="Data!$A$1:$C$3")
    wb.save(good)
    return good


def _case(base: Path, folder: Path, xml: bytes) -> Path:
    return hostile.rewrite_member(base, folder / "case.xlsx", SHEET, lambda _old: xml)


def _by_callbacks(path: Path) -> dict[str, tuple[object, str, bool]]:
    """The wanted cells as expat's callback parser reads the same part."""
    wanted = set(cellreader.area_coordinates((1, 1, 3, 3)))
    scan = cellreader._SheetPart(path, "Data", wanted, ReadLimits())
    with zipfile.ZipFile(path) as archive:
        cellreader._stream(path, archive, SHEET, scan, ReadLimits())
    assert not scan.found.shared  # the sheets here hold no shared string
    return {ref: (c.value, c.data_type, c.formula) for ref, c in scan.found.items()}


@pytest.mark.parametrize("form", sorted(FORMS))
@pytest.mark.parametrize("formulas", [False, True])
@pytest.mark.parametrize("search_first", [False, True])  # as a large part is read
def test_every_form_reads_as_the_callback_parser_reads_it(base, tmp_path, form, formulas,
                                                          search_first, monkeypatch):
    if search_first:
        monkeypatch.setattr(cellreader, "_SEARCH_FIRST_BYTES", 0)
    path = _case(base, tmp_path, FORMS[form]())
    book = read_named_cells(path, formulas=formulas)
    cells = {coordinate: cell for _, coordinate, cell in named_cells(book, "block")}
    expected = _by_callbacks(path)
    for coordinate, cell in cells.items():
        value, kind, formula = expected.get(coordinate, (None, "n", False))
        if formulas and formula:
            value, kind = "=", "f"
        assert (cell.value, cell.data_type, cell.formula) == (value, kind, formula), coordinate
    assert set(expected) <= set(cells)


@pytest.mark.parametrize("form", sorted(FORMS))
def test_every_form_holds_the_cells_written(base, tmp_path, form):
    path = _case(base, tmp_path, FORMS[form]())
    values = [c.value for _, _, c in named_cells(read_named_cells(path), "block")]
    expected = [_OTHER_TEXT.get(form, v) if i == 1 else v for i, v in enumerate(EXPECTED)]
    assert values == expected


@pytest.mark.parametrize("form", ["plain", "comment", "newline_before_r", "no_r"])
def test_a_part_read_in_chunks_reads_as_one_read_whole(base, tmp_path, form, monkeypatch):
    path = _case(base, tmp_path, FORMS[form]())
    whole = [c.value for _, _, c in named_cells(read_named_cells(path), "block")]
    monkeypatch.setattr(cellreader, "_WHOLE_BYTES", 16)
    monkeypatch.setattr(cellreader, "_CHUNK", 7)
    assert [c.value for _, _, c in named_cells(read_named_cells(path), "block")] == whole


@pytest.mark.parametrize("whole_bytes", [cellreader._WHOLE_BYTES, 16])
def test_a_truncated_or_malformed_part_is_refused_whole_or_in_chunks(base, tmp_path, whole_bytes,
                                                                     monkeypatch):
    monkeypatch.setattr(cellreader, "_WHOLE_BYTES", whole_bytes)
    xml = _sheet().encode()
    for bad in (xml[: xml.index(b"</sheetData>")], xml.replace(b"</v></c>", b"</c></v>", 1),
                xml + b"<!-- unclosed"):
        with pytest.raises(WorkbookParseError):
            read_named_cells(_case(base, tmp_path, bad))


@pytest.mark.parametrize("whole_bytes", [cellreader._WHOLE_BYTES, 16])
def test_a_part_larger_than_the_limit_is_refused_whole_or_in_chunks(base, tmp_path, whole_bytes,
                                                                    monkeypatch):
    monkeypatch.setattr(cellreader, "_WHOLE_BYTES", whole_bytes)
    with zipfile.ZipFile(base) as archive:  # the sheet the largest part
        size = 1000 + max(info.file_size for info in archive.infolist())
    xml = FORMS["plain"]()
    path = _case(base, tmp_path, xml + b" " * (size - len(xml)))
    with pytest.raises(InputLimitError, match="is larger than"):
        read_named_cells(path, limits=ReadLimits(max_part_bytes=size - 1))
    assert read_named_cells(path, limits=ReadLimits(max_part_bytes=size))


@pytest.mark.parametrize("form", ["plain", "comment", "newline_before_r", "tab_before_r", "no_r",
                                  "empty_cell_without_r", "prefixed"])
def test_the_cell_limit_counts_every_cell_on_every_path(base, tmp_path, form):
    path = _case(base, tmp_path, FORMS[form]())  # 8 cells
    with pytest.raises(InputLimitError, match="more than 7 cells"):
        read_named_cells(path, limits=ReadLimits(max_sheet_cells=7))
    assert read_named_cells(path, limits=ReadLimits(max_sheet_cells=8))


def test_a_part_too_short_to_pass_the_cell_limit_is_not_counted():
    """The shortest cell a part can hold, ``<c/>``, takes `_MIN_CELL_BYTES`."""
    assert len(b"<c/>") == cellreader._MIN_CELL_BYTES
    assert all(len(cell) >= cellreader._MIN_CELL_BYTES
               for cell in (b"<c/>", b"<c></c>", b'<c r="A1"/>', b"<c\n/>", b"<x:c/>"))
