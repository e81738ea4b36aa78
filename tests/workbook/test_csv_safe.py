"""CSV injection: text fields that a spreadsheet would evaluate get a leading apostrophe."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import openpyxl
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from workbook.classwork.csv_safe import CSV_TRIGGERS, neutralise_csv_field, write_csv
from workbook.errors import OutputExistsError
from workbook.recalc import convert

# The OWASP CSV-injection rule: text starting with = + - @ tab CR gets a leading '.
EXAMPLES = [
    ("=1+1", "'=1+1"),
    ("+420 123", "'+420 123"),
    ("-3.5", "'-3.5"),  # text, not a number: neutralised
    ("@SUM(A1)", "'@SUM(A1)"),
    ("\t=1", "'\t=1"),
    ("\r=1", "'\r=1"),
    ("  =1+1", "'  =1+1"),
    ("\uff1d1+1", "'\uff1d1+1"),  # FULLWIDTH EQUALS SIGN
    ("Nováček", "Nováček"),
    ("a=b", "a=b"),
    ("", ""),
    (None, ""),
    (True, "TRUE"),
    (-3.5, -3.5),  # a genuine negative number stays a number
    (-7, -7),
    (0.0, 0.0),
    (float("-inf"), "'-inf"),
]


@pytest.mark.parametrize(("value", "expected"), EXAMPLES)
def test_neutralise_examples(value: object, expected: object) -> None:
    result = neutralise_csv_field(value)
    assert result == expected and type(result) is type(expected)


def test_nan_is_text() -> None:
    assert neutralise_csv_field(math.nan) == "nan"


def read_back(path: Path) -> list[list[str]]:
    with open(path, newline="", encoding="utf-8-sig") as handle:
        return list(csv.reader(handle))


def test_write_csv_is_utf8_with_bom_and_crlf(tmp_path: Path) -> None:
    path = write_csv(tmp_path / "grades.csv", ["id", "name", "points"],
                     [["7", "Růžena Šťastná", 12.5], ["8", "=1+1", -3]])
    raw = path.read_bytes()
    assert raw.startswith(b"\xef\xbb\xbf")
    assert raw.count(b"\r\n") == 3
    assert read_back(path) == [["id", "name", "points"], ["7", "Růžena Šťastná", "12.5"],
                               ["8", "'=1+1", "-3"]]


def test_write_csv_does_not_overwrite(tmp_path: Path) -> None:
    path = tmp_path / "grades.csv"
    path.write_text("keep")
    with pytest.raises(OutputExistsError):
        write_csv(path, ["a"], [])
    assert path.read_text() == "keep"
    write_csv(path, ["a"], [[1]], force=True, delimiter=";")
    assert read_back(path) == [["a"], ["1"]]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.one_of(st.text(), st.floats(allow_nan=False, allow_infinity=False), st.integers()), max_size=6))
def test_no_field_read_back_starts_with_a_trigger(tmp_path_factory: pytest.TempPathFactory,
                                                  row: list[object]) -> None:
    path = tmp_path_factory.mktemp("csv") / "g.csv"
    write_csv(path, ["h"] * len(row), [row])
    for written, original in zip(read_back(path)[1], row, strict=True):
        if isinstance(original, str):
            original = "".join("\ufffd" if ord(ch) < 32 and ch not in "\t\n\r"
                               or 0x7f <= ord(ch) <= 0x9f else ch for ch in original)
            # Either the field starts with the apostrophe added to the original, or it
            # is the original, which then cannot start with a trigger.
            if written == "'" + original:
                assert original.lstrip(" ").startswith(CSV_TRIGGERS) or original[:1] in "\t\r"
            else:
                assert written == original
                assert not written.lstrip(" ").startswith(CSV_TRIGGERS)
                assert not written.startswith(("\t", "\r"))
        elif isinstance(original, int):
            assert int(written) == original
        else:
            assert float(written) == original


@pytest.mark.libreoffice
def test_libreoffice_imports_neutralised_fields_as_text(tmp_path: Path, libreoffice: None) -> None:
    rows = [["=1+1", "@SUM(1,1)", "+2+2", -3.5]]
    safe = write_csv(tmp_path / "safe.csv", ["a", "b", "c", "d"], rows)
    unsafe = tmp_path / "unsafe.csv"
    unsafe.write_text("a\r\n=1+1\r\n", encoding="utf-8")
    # Control: LibreOffice's CSV import does evaluate a raw leading '='.
    control = openpyxl.load_workbook(convert(unsafe, "xlsx", tmp_path / "lo"))
    assert control.active["A2"].data_type == "f"
    imported = openpyxl.load_workbook(convert(safe, "xlsx", tmp_path / "lo")).active
    assert [imported.cell(2, c).data_type for c in range(1, 4)] == ["s", "s", "s"]
    assert imported["D2"].value == -3.5 and imported["D2"].data_type == "n"


def test_control_characters_never_reach_the_csv() -> None:
    # ESC would start a terminal escape sequence when the gradebook is shown with cat.
    assert neutralise_csv_field("Eva\x1b[2J\x00\x9b") == "Eva\ufffd[2J\ufffd\ufffd"
    assert neutralise_csv_field("a\tb\nc") == "a\tb\nc"
