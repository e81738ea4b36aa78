"""The workbook part and its relationships, the same bytes in every file of a class, are
parsed once and remembered by their bytes and limits: a second file of the same parts
reads what a fresh parse reads (the independent reading here, with the memory emptied),
and a part that is refused, malformed or read under other limits is refused every time."""

from __future__ import annotations

import openpyxl
import pytest
from openpyxl.workbook.defined_name import DefinedName

from tests.workbook import hostile
from workbook.errors import InputLimitError, WorkbookParseError
from workbook.reading import cellreader
from workbook.reading.cellreader import ReadLimits, read_named_cells
from workbook.reading.submission import named_cells


@pytest.fixture
def parses(monkeypatch):
    """The parts parsed by expat's callbacks, in order, with the memory emptied first."""
    monkeypatch.setattr(cellreader, "_REMEMBERED", {})
    monkeypatch.setattr(cellreader, "_WANTED", {})
    seen: list[str] = []
    real = cellreader._parser

    def counting(path, part, handler, unusual):
        if handler is not None:
            seen.append(part)
        return real(path, part, handler, unusual)

    monkeypatch.setattr(cellreader, "_parser", counting)
    return seen


def _pair(tmp_path):
    """Two files of the same workbook part and relationships, another value in A1."""
    first = hostile.make_good_xlsx(tmp_path, "first.xlsx", value=1.25)
    second = hostile.make_good_xlsx(tmp_path, "second.xlsx", value=-7.5)
    return first, second


def _answer(path, **kwargs):
    book = read_named_cells(path, **kwargs)
    return book, named_cells(book, "answer")[0][2].value


def test_a_second_file_of_the_same_parts_is_not_parsed_again(tmp_path, parses):
    first, second = _pair(tmp_path)
    book1, value1 = _answer(first)
    assert parses == ["xl/workbook.xml", "xl/_rels/workbook.xml.rels"]
    book2, value2 = _answer(second)
    assert parses == ["xl/workbook.xml", "xl/_rels/workbook.xml.rels"]  # nothing more
    assert (value1, value2) == (1.25, -7.5)
    cellreader._REMEMBERED.clear()
    fresh, value = _answer(second)
    assert value == -7.5 and len(parses) == 4
    assert (book2.sheetnames, book2.defined_names) == (fresh.sheetnames, fresh.defined_names)
    assert book2.defined_names is not book1.defined_names  # each file its own


def test_a_remembered_part_read_under_other_limits_is_parsed_under_them(tmp_path, parses):
    first, second = _pair(tmp_path)
    _answer(first)
    with pytest.raises(InputLimitError, match="more than 0 defined names"):
        read_named_cells(second, limits=ReadLimits(max_defined_names=0))
    with pytest.raises(InputLimitError, match="more than 0 defined names"):
        read_named_cells(second, limits=ReadLimits(max_defined_names=0))  # not remembered
    assert _answer(second)[1] == -7.5


def test_a_part_of_other_bytes_is_parsed(tmp_path, parses):
    first, _ = _pair(tmp_path)
    other = tmp_path / "other.xlsx"
    wb = openpyxl.load_workbook(first)
    wb.defined_names["answer"] = DefinedName("answer", attr_text="Data!$A$2")
    wb["Data"]["A2"] = 3.5
    wb.save(other)
    assert _answer(first)[1] == 1.25
    assert _answer(other)[1] == 3.5
    assert parses.count("xl/workbook.xml") == 2


@pytest.mark.parametrize("bad", [lambda xml: xml[:-20],
                                 lambda xml: xml.replace(b"</definedNames>", b"</definedName>")])
def test_a_malformed_part_is_refused_every_time(tmp_path, parses, bad):
    first, _ = _pair(tmp_path)
    case = hostile.rewrite_member(first, tmp_path / "case.xlsx", "xl/workbook.xml", bad)
    for _ in range(2):
        with pytest.raises(WorkbookParseError, match="malformed XML in xl/workbook.xml"):
            read_named_cells(case)
    assert "xl/workbook.xml" not in {part for part, _, _ in cellreader._REMEMBERED}


def test_a_part_larger_than_what_is_remembered_is_streamed(tmp_path, parses, monkeypatch):
    first, second = _pair(tmp_path)
    monkeypatch.setattr(cellreader, "_REMEMBERED_BYTES", 100)
    assert (_answer(first)[1], _answer(second)[1]) == (1.25, -7.5)
    assert parses.count("xl/workbook.xml") == 2 and not cellreader._REMEMBERED


def test_the_memory_is_bounded(tmp_path, parses, monkeypatch):
    monkeypatch.setattr(cellreader, "_REMEMBERED_PARTS", 3)
    for i in range(5):
        path = tmp_path / f"f{i}.xlsx"
        wb = openpyxl.load_workbook(hostile.make_good_xlsx(tmp_path, f"g{i}.xlsx", value=i))
        wb.defined_names[f"extra{i}"] = DefinedName(f"extra{i}", attr_text="Data!$A$1")
        wb.save(path)
        assert _answer(path)[1] == i
        assert len(cellreader._REMEMBERED) <= 3


def test_names_read_later_in_one_file_are_not_read_in_another(tmp_path, parses):
    def make(name, a1, a2):
        path = tmp_path / name
        wb = openpyxl.load_workbook(hostile.make_good_xlsx(tmp_path, f"_{name}", value=a1))
        wb["Data"]["A2"] = a2
        wb.defined_names["other"] = DefinedName("other", attr_text="Data!$A$2")
        wb.save(path)
        return path

    first, second = make("first.xlsx", 1.0, 2.0), make("second.xlsx", 3.0, 4.0)
    book1 = read_named_cells(first, names=["answer"])
    book2 = read_named_cells(second, names=["answer"])
    assert len(parses) == 2 and len(cellreader._WANTED) == 1  # the second remembered all
    assert named_cells(book1, "other")[0][2].value == 2.0
    assert "A2" in book1._read["Data"] and "A2" not in book2._read["Data"]
    assert "other" in book1._loaded and "other" not in book2._loaded
    assert [named_cells(b, n)[0][2].value for b in (book2, book1) for n in ("answer", "other")] \
        == [3.0, 4.0, 1.0, 2.0]
    third = read_named_cells(first, names=["answer"])
    assert "A2" not in third._read["Data"] and third["Data"]["A2"].value == 2.0


def test_what_a_file_asks_for_is_kept_only_when_small(tmp_path, parses):
    """A name over 50 000 cells (within the limits) is read, and nothing of its size is
    kept for the next file: a process reading file after file stays small."""
    path = tmp_path / "large.xlsx"
    wb = openpyxl.load_workbook(hostile.make_good_xlsx(tmp_path, "_large.xlsx", value=2.5))
    wb.defined_names["large"] = DefinedName("large", attr_text="Data!$A$1:$E$10000")
    wb.save(path)
    cellreader._small_area_coordinates.cache_clear()
    book = read_named_cells(path)
    cells = named_cells(book, "large")
    assert len(cells) == 50_000 and cells[0][2].value == 2.5 and cells[-1][2].value is None
    assert cellreader._WANTED == {}
    kept = cellreader._small_area_coordinates.cache_info().currsize
    assert kept == 1  # the one cell of "answer", not the 50 000 of "large"
    assert cellreader.area_coordinates((1, 1, 10000, 5)) == tuple(
        f"{col}{row}" for row in range(1, 10001) for col in "ABCDE")
