"""Read a class roster (CSV) the way people really export it.

Accepted: comma, semicolon (what Czech Excel writes) or tab separated; UTF-8 with or
without a byte-order mark, Windows-1250 (what Czech Excel writes with "CSV") or UTF-16
(Excel's "Unicode text"); a
header row with English or Czech column names (``id``/``číslo``/``login``…,
``name``/``jméno``…, or separate ``first name``/``jméno`` and ``surname``/``příjmení``)
or no header at all (first column the id, second the name); blank lines ignored.
Refused with `RosterError` naming the line: duplicate ids (compared after NFC
normalisation, so ``Jiří`` typed precomposed and decomposed is one id), a row without an id or
name, a row with more fields than the header (an unquoted delimiter inside a name;
a headerless roster may carry extra columns), an empty roster.  Names are kept exactly (diacritics included); the roster's
text is only ever written into workbooks as text (`workbook.writing.textcells`).
"""

from __future__ import annotations

import csv
import io
import re
import unicodedata
from dataclasses import dataclass
from pathlib import Path

from compass._checks import read_file_bytes

from ..errors import RosterError

__all__ = ["Student", "ROSTER_ENCODINGS", "read_roster", "parse_roster"]

ROSTER_ENCODINGS = ("utf-8-sig", "cp1250")
"""Tried in this order; UTF-8 fails loudly on Windows-1250 bytes, so the order is safe."""

_MAX_ROSTER_BYTES = 10 * 1024 * 1024


def _key(text: str) -> str:
    """A header cell compared without case, accents, spaces, dots, underscores."""
    text = unicodedata.normalize("NFKD", text).encode("ascii", "ignore").decode().casefold()
    return "".join(ch for ch in text if ch.isalnum())


_ID_HEADERS = {_key(h) for h in (
    "id", "student id", "student_id", "studentid", "number", "no", "login", "username",
    "user", "uco", "učo", "číslo", "cislo", "osobní číslo", "osobni cislo", "id studenta",
    "identifikátor", "identifikator", "kód", "kod", "code", "matriculation", "xlogin",
)}
_NAME_HEADERS = {_key(h) for h in (
    "name", "full name", "fullname", "student", "student name", "jméno", "jmeno",
    "celé jméno", "cele jmeno", "jméno a příjmení", "příjmení a jméno", "student jméno",
)}
_FIRST_HEADERS = {_key(h) for h in ("first name", "firstname", "given name", "křestní jméno",
                                     "krestni jmeno", "first")}
_LAST_HEADERS = {_key(h) for h in ("surname", "last name", "lastname", "family name",
                                    "příjmení", "prijmeni", "last")}


@dataclass(frozen=True)
class Student:
    """One roster row: ``id`` and ``name`` as text (stripped), ``line`` its 1-based line."""

    id: str
    name: str
    line: int


def _decode(raw: bytes, source: str) -> str:
    for encoding in ROSTER_ENCODINGS:
        try:
            return raw.decode(encoding)
        except UnicodeDecodeError:
            continue
    raise RosterError(f"{source}: not UTF-8 nor Windows-1250 text; save the roster as CSV UTF-8")


def _delimiter(text: str) -> str:
    # Lines end at \n only: str.splitlines would also break a name at a form feed.
    lines = [ln for ln in text.split("\n") if ln.strip()][:20]
    # The first line (the header, or the first student) decides when only one delimiter
    # stands there outside quotes: the sniffer can be fooled by a tab inside a quoted name.
    if lines:
        first = re.sub(r'"[^"]*"', "", lines[0])
        found = [d for d in ";,\t" if d in first]
        if len(found) == 1:
            return found[0]
    sample = "\n".join(lines)
    try:
        return csv.Sniffer().sniff(sample, delimiters=";,\t").delimiter
    except csv.Error:
        counts = {d: sum(ln.count(d) for ln in lines) for d in ";,\t"}
        best = max(counts, key=lambda d: counts[d])
        return best if counts[best] else ","


def _columns(header: list[str]) -> tuple[int, int | None, int | None, int | None] | None:
    """(id, name, first, last) column indices if ``header`` is a header row, else None."""
    keys = [_key(cell) for cell in header]

    def find(names: set[str]) -> int | None:
        return next((i for i, k in enumerate(keys) if k in names), None)

    id_col, name_col = find(_ID_HEADERS), find(_NAME_HEADERS)
    first_col, last_col = find(_FIRST_HEADERS), find(_LAST_HEADERS)
    if last_col is not None and name_col is not None and first_col is None:
        first_col, name_col = name_col, None  # "Příjmení; Jméno": here jméno is the first name
    has_name = name_col is not None or first_col is not None or last_col is not None
    if id_col is None and not has_name:
        return None
    if id_col is None:
        id_col = next(i for i in range(len(keys)) if i not in (name_col, first_col, last_col))
    if not has_name:
        name_col = next((i for i in range(len(keys)) if i != id_col), None)
    return id_col, name_col, first_col, last_col


def _check_widths(rows: list[tuple[int, list[str]]], width: int, delimiter: str,
                  source: str) -> None:
    """Refuse a row with more fields than the header: an unquoted delimiter inside a
    name would shift the columns and silently drop part of the row.  Empty trailing
    fields (``1;Eva;``) lose nothing and are allowed."""
    shown = "a tab" if delimiter == "\t" else f"'{delimiter}'"
    for number, cells in rows:
        used = max((i + 1 for i, c in enumerate(cells) if c), default=0)
        if used > width:
            raise RosterError(
                f"{source}: line {number}: {used} fields where the header has {width}; "
                f"put a name that contains {shown} in double quotes")


def parse_roster(text: str, source: str = "roster") -> list[Student]:
    """Students from the text of a roster CSV (see the module docstring).

    Raises
    ------
    RosterError
        One line naming ``source``, the line number and the problem.
    """
    text = text.lstrip("\ufeff")
    delimiter = _delimiter(text)
    rows = []
    for number, row in enumerate(csv.reader(io.StringIO(text, newline=""), delimiter=delimiter), 1):
        cells = [cell.strip() for cell in row]
        if any(cells):
            rows.append((number, cells))
    if not rows:
        raise RosterError(f"{source}: the roster is empty; give one student per line (id, name)")
    columns = _columns(rows[0][1])
    if columns is None:
        columns = (0, 1, None, None)  # a headerless roster may carry more columns (e-mail…)
    else:
        width = len(rows[0][1])
        rows = rows[1:]
        if not rows:
            raise RosterError(f"{source}: the roster has a header but no students")
        _check_widths(rows, width, delimiter, source)
    id_col, name_col, first_col, last_col = columns

    def cell(cells: list[str], index: int | None) -> str:
        return cells[index] if index is not None and index < len(cells) else ""

    students: list[Student] = []
    seen: dict[str, tuple[int, str]] = {}
    for number, cells in rows:
        # csv counts physical lines only for quoted newlines; good enough for a message.
        student_id = cell(cells, id_col)
        if name_col is not None:
            name = cell(cells, name_col)
        else:
            name = " ".join(p for p in (cell(cells, first_col), cell(cells, last_col)) if p)
        name = " ".join(name.split())
        if not student_id:
            raise RosterError(f"{source}: line {number}: no student id")
        if not name:
            raise RosterError(f"{source}: line {number}: no name for student {student_id!r}")
        key = unicodedata.normalize("NFC", student_id).casefold()
        if key in seen:
            first, raw = seen[key]
            how = "" if raw == student_id else f" as {raw!r}, the same id after Unicode " \
                "normalisation (NFC) and without case"
            raise RosterError(
                f"{source}: line {number}: duplicate id {student_id!r} (first on line {first}{how})"
            )
        seen[key] = (number, student_id)
        students.append(Student(student_id, name, number))
    return students


def read_roster(path: str | Path) -> list[Student]:
    """Read a roster CSV file (comma/semicolon/tab; UTF-8, UTF-8 with BOM or Windows-1250).

    Raises
    ------
    RosterError
        If the file is missing, too large, not text, empty, or has a duplicate id.
    """
    path = Path(path)
    raw = read_file_bytes(path, "the roster CSV file", RosterError, _MAX_ROSTER_BYTES)
    return parse_roster(_decode_file(raw, str(path)), source=str(path))


def _utf16(raw: bytes) -> str | None:
    """The name of the UTF-16 form of ``raw`` ('utf-16' with a byte-order mark, else
    'utf-16-le' or 'utf-16-be' when every other byte is NUL), None if it is not UTF-16."""
    if raw.startswith((b"\xff\xfe", b"\xfe\xff")):
        return "utf-16"
    sample = raw[:4096]
    if len(sample) >= 2:
        odd, even = sample[1::2], sample[0::2]
        if odd.count(0) > 0.9 * len(odd) and 0 not in even:
            return "utf-16-le"
        if even.count(0) > 0.9 * len(even) and 0 not in odd:
            return "utf-16-be"
    return None


def _decode_file(raw: bytes, source: str) -> str:
    """A roster file's text: UTF-16 (what Excel's "Unicode text" writes) is accepted too."""
    encoding = _utf16(raw)
    if encoding is not None:
        try:
            return raw.decode(encoding).lstrip("\ufeff")
        except UnicodeDecodeError:
            raise RosterError(f"{source}: UTF-16 text, but damaged; save the roster as "
                              "CSV UTF-8") from None
    if b"\0" in raw:
        raise RosterError(f"{source}: not a text file (it holds NUL bytes); export the "
                          "roster as CSV UTF-8")
    return _decode(raw, source)
