"""The roster reader: the CSV files people really export, and hostile names."""

from __future__ import annotations

import unicodedata
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from workbook.classwork.roster import parse_roster, read_roster
from workbook.classwork.safe_paths import student_file_name, unique_paths
from workbook.errors import RosterError

CZECH_NAMES = ["Jiří Nováček", "Eva Dvořáková", "Šárka Žďárská", "Ondřej Čermák"]


def _write(tmp_path: Path, text: str, encoding: str, name: str = "roster.csv") -> Path:
    path = tmp_path / name
    path.write_bytes(text.encode(encoding))
    return path


@pytest.mark.parametrize("encoding", ["utf-8", "utf-8-sig", "cp1250"])
@pytest.mark.parametrize("delimiter", [",", ";", "\t"])
def test_encodings_and_delimiters_keep_diacritics(tmp_path, encoding, delimiter):
    lines = [f"id{delimiter}name"] + [f"{i}{delimiter}{n}" for i, n in enumerate(CZECH_NAMES, 1)]
    path = _write(tmp_path, "\r\n".join(lines) + "\r\n", encoding)
    students = read_roster(path)
    assert [s.name for s in students] == CZECH_NAMES
    assert [s.id for s in students] == ["1", "2", "3", "4"]


def test_czech_excel_export_with_separate_surname_and_first_name(tmp_path):
    # What Czech Excel's "CSV (oddělený středníkem)" writes: ';' and Windows-1250.
    text = "Osobní číslo;Příjmení;Jméno\r\n\r\n101;Nováček;Jiří\r\n102;Dvořáková;Eva\r\n;;\r\n"
    students = read_roster(_write(tmp_path, text, "cp1250"))
    assert [(s.id, s.name, s.line) for s in students] == [
        ("101", "Jiří Nováček", 3), ("102", "Eva Dvořáková", 4)]


def test_headerless_roster_takes_id_then_name():
    students = parse_roster("7,Jan Novák\n8,\"Novák, Petr\"\n")
    assert [(s.id, s.name) for s in students] == [("7", "Jan Novák"), ("8", "Novák, Petr")]


def test_login_and_jmeno_headers_in_any_order():
    students = parse_roster("Jméno;Login\nJan Novák;xnovak00\n")
    assert [(s.id, s.name) for s in students] == [("xnovak00", "Jan Novák")]


def test_duplicate_id_is_refused_with_its_line_number():
    with pytest.raises(RosterError, match=r"line 4: duplicate id '2' \(first on line 2\)"):
        parse_roster("id;name\n2;Eva\n\n2;Jan\n")


@pytest.mark.parametrize("text", ["", "\n\n  \n", "id;name\n"])
def test_empty_roster_is_refused(text):
    with pytest.raises(RosterError, match="empty|no students"):
        parse_roster(text)


def test_row_without_name_is_refused_with_line():
    with pytest.raises(RosterError, match="line 3: no name"):
        parse_roster("id,name\n1,Eva\n2,\n")


def test_binary_missing_and_oversized_files_are_refused(tmp_path, monkeypatch):
    missing = tmp_path / "nope.csv"
    with pytest.raises(RosterError) as refused:
        read_roster(missing)
    assert str(refused.value) == f"{missing}: no such file; give the path of the roster CSV file"
    with pytest.raises(RosterError, match="is a folder; give the path of the roster CSV file"):
        read_roster(tmp_path)
    (tmp_path / "big.csv").write_text("id,name\n1,Eva\n", encoding="utf-8")
    monkeypatch.setattr("workbook.classwork.roster._MAX_ROSTER_BYTES", 10)
    with pytest.raises(RosterError, match="14 bytes is too large for the roster CSV file"):
        read_roster(tmp_path / "big.csv")
    (tmp_path / "bin.csv").write_bytes(b"PK\x03\x04\x00\x00")
    with pytest.raises(RosterError, match="not a text file"):
        read_roster(tmp_path / "bin.csv")


def test_formula_text_in_names_is_kept_verbatim():
    students = parse_roster('id,name\n1,"=HYPERLINK(""http://x"",""y"")"\n2,@SUM(A1)\n')
    assert students[0].name == '=HYPERLINK("http://x","y")'
    assert students[1].name == "@SUM(A1)"


_name_text = st.text(
    st.characters(blacklist_categories=("Cs",), blacklist_characters="\r\n\x00"),
    min_size=1, max_size=40,
).filter(lambda s: s.strip() and '"' not in s)


def test_a_tab_inside_a_quoted_name_does_not_change_the_delimiter():
    # Found by the property below: the sniffer took the tab of "'\t" for the delimiter
    # and splitlines() broke a line at the form feed of "\x0c'".
    students = parse_roster('id;name\n1;"\x0c\'"\n2;"\'\t"\n')
    assert [(s.id, s.name) for s in students] == [("1", "'"), ("2", "'")]


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(names=st.lists(_name_text, min_size=1, max_size=6))
def test_any_name_round_trips_and_file_names_stay_inside(tmp_path, names):
    # Property (untrusted roster text): whatever the roster's text, the reader returns it (whitespace
    # runs collapsed) and the file names derived from it stay inside the output folder.
    text = "id;name\n" + "".join(f'{i};"{n}"\n' for i, n in enumerate(names, 1))
    students = parse_roster(text)
    assert [s.name for s in students] == [" ".join(n.split()) for n in names]
    paths = unique_paths(tmp_path, [student_file_name(s.id, s.name, suffix="") for s in students])
    root = tmp_path.resolve()
    for path in paths:
        assert path.resolve().parent == root
    assert len({p.name.casefold() for p in paths}) == len(paths)


def test_a_row_with_more_fields_than_the_header_is_refused_with_its_line():
    # The acceptance run's roster: an unquoted ';' inside the name shifted the fields,
    # and the name became the wrong pieces while "Ondřej" was dropped.  Python's csv
    # module splits that line into 4 fields: 104 | =HYPERLINK("http://x" | a) | Ondřej.
    text = 'id;name\n101;Jiří\n102;Eva\n\n104;=HYPERLINK("http://x";"a");Ondřej\n'
    with pytest.raises(RosterError, match=r"^roster: line 5: 4 fields where the header has 2; "
                                          r"put a name that contains ';' in double quotes$"):
        parse_roster(text)
    quoted = 'id;name\n104;"=HYPERLINK(""http://x"";""a"");Ondřej"\n'
    assert parse_roster(quoted)[0].name == '=HYPERLINK("http://x";"a");Ondřej'


def test_extra_fields_are_allowed_without_a_header_and_empty_trailing_ones_always():
    # No header: the columns after id and name (an e-mail) are the roster's own.
    students = parse_roster("7;Jan Novák;jan@example.cz\n8;Eva;eva@example.cz\n")
    assert [(s.id, s.name) for s in students] == [("7", "Jan Novák"), ("8", "Eva")]
    assert [s.name for s in parse_roster("id,name\n1,Eva,\n2,Jan,,\n")] == ["Eva", "Jan"]
    with pytest.raises(RosterError, match="line 2: 3 fields where the header has 2; "
                                          "put a name that contains a tab in double quotes"):
        parse_roster("id\tname\n1\tEva\tx\n")


def test_ids_equal_after_nfc_are_one_student_refused_with_both_lines():
    composed, decomposed = "Jiří", unicodedata.normalize("NFD", "Jiří")
    assert composed != decomposed
    text = f"id;name\n{composed};Eva\nx;Jan\n{decomposed};Petr\n"
    with pytest.raises(RosterError, match=r"line 4: duplicate id .* \(first on line 2 as 'Jiří', "
                                          r"the same id after Unicode normalisation \(NFC\)"):
        parse_roster(text)


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-le", "utf-16-be"])
def test_a_utf16_roster_is_read(tmp_path, encoding):
    # Excel's "Unicode text" export is UTF-16 with a byte-order mark; without one, the
    # NUL bytes of ASCII characters tell the byte order.
    path = tmp_path / "roster.csv"
    path.write_bytes("id\tname\n1\tJiří Nováček\n2\tEva\n".encode(encoding))
    assert [(s.id, s.name) for s in read_roster(path)] == [("1", "Jiří Nováček"), ("2", "Eva")]


def test_binary_with_nul_bytes_is_still_not_a_text_file(tmp_path):
    path = tmp_path / "roster.csv"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\x01")
    with pytest.raises(RosterError, match="not a text file"):
        read_roster(path)
