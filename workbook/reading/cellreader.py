"""Read from an untrusted .xlsx only the cells its defined names point to, streaming.

`read_named_cells` makes the package checks of `workbook.reading.untrusted` (signature, zip
limits, DTD scan), then parses ``xl/workbook.xml`` for the sheets and the defined
names, and streams each sheet that a defined name points into, keeping only the cells
those names cover; the shared strings are streamed once for the indices those cells
use.  Nothing a file *declares* (``<dimension>``, the extent of a name) decides what is
allocated: a name larger than `ReadLimits.max_name_cells` is refused when it is asked
for, a sheet with more ``<c>`` elements than `ReadLimits.max_sheet_cells`, more shared
strings or a longer string than the limits refuse the file, with one line
(`InputLimitError`).  A cell's saved value is taken as the file says, never raising: a
numeric cell whose text is not a finite number (``NaN``, ``INF``, ``0x1p3``, 5 000
digits) reads as `NotANumber`, a bad shared-string index or a logical value other than
0/1 likewise; styles are not read, so a number in a date-formatted cell stays a number.

The parser is expat, with document type declarations, entity declarations and external
entities refused (`XmlAttackError`) on top of the DTD scan of `workbook.reading.untrusted`.
"""

from __future__ import annotations

import contextlib
import functools
import html
import math
import posixpath
import re
import zipfile
import zlib
from collections.abc import Callable, Collection, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NoReturn
from xml.parsers import expat

from ..errors import (
    CorruptArchiveError,
    InputLimitError,
    SubmissionError,
    WorkbookParseError,
    XmlAttackError,
)
from .untrusted import ZipLimits, check_untrusted_package, one_line

__all__ = [
    "ReadLimits",
    "NotANumber",
    "NamedCell",
    "SubmissionCells",
    "read_named_cells",
    "custom_properties",
]

MAX_ROW = 1_048_576
MAX_COL = 16_384
_CHUNK = 64 * 1024
_CUSTOM_TYPE = "application/vnd.openxmlformats-officedocument.custom-properties+xml"


@dataclass(frozen=True)
class ReadLimits:
    """What one submission may hold before it is refused (see ``docs/security.md``)."""

    max_defined_names: int = 20_000
    max_name_cells: int = 100_000
    max_wanted_cells: int = 1_000_000
    max_sheet_cells: int = 500_000
    max_shared_strings: int = 200_000
    max_string_chars: int = 32_767
    max_part_bytes: int = 64 * 1024 * 1024


class NotANumber(str):
    """The text of a numeric cell (``t="n"``, ``t="b"``, a shared-string reference) that
    is not a finite number, a logical value or a valid index: graded *missing*."""

    __slots__ = ()


@dataclass(slots=True)
class NamedCell:
    """One saved cell: coordinate, value (the formula text with ``formulas``), openpyxl's
    data type letter (``n s b e str d``) and whether it holds a formula."""

    coordinate: str
    value: Any = None
    data_type: str = "n"
    formula: bool = False


# --------------------------------------------------------------------------- references

_CELL_RE = re.compile(r"\$?([A-Za-z]{1,3})\$?([0-9]{1,7})")
_COL_RE = re.compile(r"\$?([A-Za-z]{1,3})")
_ROW_RE = re.compile(r"\$?([0-9]{1,7})")
_COLUMN_NUMBERS: dict[str, int] = {}


def column_number(letters: str) -> int:
    """``A`` → 1, ``XFD`` → 16 384; 0 when not a column of a sheet."""
    found = _COLUMN_NUMBERS.get(letters)
    if found is None:
        n = 0
        for ch in letters.upper():
            n = n * 26 + ord(ch) - 64
        found = n if 1 <= n <= MAX_COL else 0
        if len(_COLUMN_NUMBERS) < 20_000:
            _COLUMN_NUMBERS[letters] = found
    return found


def column_letters(n: int) -> str:
    letters = ""
    while n:
        n, rest = divmod(n - 1, 26)
        letters = chr(65 + rest) + letters
    return letters


def cell_position(ref: str) -> tuple[int, int] | None:
    """``"B5"`` → (5, 2); None when not a cell of a sheet (``ZZZZ1``, ``x16``, row 0)."""
    m = _CELL_RE.fullmatch(ref)
    if m is None:
        return None
    col, row = column_number(m.group(1)), int(m.group(2))
    return (row, col) if col and 1 <= row <= MAX_ROW else None


def _area(text: str) -> tuple[int, int, int, int] | None:
    """(min_row, min_col, max_row, max_col) of ``A1``, ``A1:B5``, ``A:B`` or ``1:5``."""
    first, sep, last = text.partition(":")
    if not sep:
        pos = cell_position(first)
        return (pos[0], pos[1], pos[0], pos[1]) if pos else None
    a, b = cell_position(first), cell_position(last)
    if a and b:
        return min(a[0], b[0]), min(a[1], b[1]), max(a[0], b[0]), max(a[1], b[1])
    ca, cb = _COL_RE.fullmatch(first), _COL_RE.fullmatch(last)
    if ca and cb:
        c1, c2 = column_number(ca.group(1)), column_number(cb.group(1))
        return (1, min(c1, c2), MAX_ROW, max(c1, c2)) if c1 and c2 else None
    ra, rb = _ROW_RE.fullmatch(first), _ROW_RE.fullmatch(last)
    if ra and rb:
        r1, r2 = int(ra.group(1)), int(rb.group(1))
        if 1 <= r1 <= MAX_ROW and 1 <= r2 <= MAX_ROW:
            return min(r1, r2), 1, max(r1, r2), MAX_COL
    return None


def _split_outside_quotes(text: str, sep: str) -> list[str]:
    parts, current, quoted = [], [], False
    for ch in text:
        if ch == "'":
            quoted = not quoted
        if ch == sep and not quoted:
            parts.append("".join(current))
            current = []
        else:
            current.append(ch)
    parts.append("".join(current))
    return parts


@functools.lru_cache(maxsize=16_384)
def parse_destinations(text: str) -> tuple[tuple[str, tuple[int, int, int, int]], ...] | None:
    """The areas of a defined name's text (``'Swing 24'!$B$5:$B$28,Data!$A$1``); None
    when it is not a plain reference (``#REF!``, a formula, a constant)."""
    areas = []
    for part in _split_outside_quotes(text.strip(), ","):
        sheet, bang, ref = part.strip().rpartition("!")
        if not bang or not sheet:
            return None
        if sheet.startswith("'") and sheet.endswith("'") and len(sheet) >= 2:
            sheet = sheet[1:-1].replace("''", "'")
        area = _area(ref.strip())
        if area is None:
            return None
        areas.append((sheet, area))
    return tuple(areas) or None


def area_size(area: tuple[int, int, int, int]) -> int:
    return (area[2] - area[0] + 1) * (area[3] - area[1] + 1)


# --------------------------------------------------------------------------- parsing


def _forbid(path: Path, part: str) -> Callable[..., NoReturn]:
    def handler(*_args: Any) -> NoReturn:
        _raise(XmlAttackError, path, f"{part} declares a DTD or entities (XML entity expansion / XXE)",
               "refused unread; save the workbook again from Excel or LibreOffice")
    return handler


def _raise(cls: type[SubmissionError], path: Path, fault: str, todo: str) -> NoReturn:
    error = cls(f"{one_line(path)}: {fault}; {todo}")
    error.path = path  # type: ignore[attr-defined]
    raise error


def _too_many_cells(path: Path, sheet: str, limits: ReadLimits) -> NoReturn:
    _raise(InputLimitError, path,
           f"sheet {one_line(sheet)!r} holds more than {limits.max_sheet_cells} cells",
           "an exercise holds far fewer; delete what does not belong and save again")


def _cell_too_long(path: Path, sheet: str, ref: str, limits: ReadLimits) -> NoReturn:
    _raise(InputLimitError, path,
           f"cell {one_line(sheet)}!{ref} holds more than {limits.max_string_chars} characters",
           "a cell of an exercise holds a number; delete the text and save again")


class _Handler:
    """What the expat callbacks of one part call; subclasses keep what they need."""

    def start(self, name: str, attrs: dict[str, str]) -> None: ...
    def end(self, name: str) -> None: ...
    def text(self, data: str) -> None: ...


def _stream(path: Path, archive: zipfile.ZipFile, part: str, handler: _Handler | None,
            limits: ReadLimits, *, keep: bool = False, unusual: _Unusual | None = None) -> bytes:
    """Parse ``part`` with expat, calling ``handler`` (only checking well-formedness
    without one); return its bytes when ``keep``.  ``unusual`` is told of what only the
    callback parser reads right (see `_Unusual`).

    A part of at most `_WHOLE_BYTES` (what its zip entry says; the archive gives no more
    than that) is inflated and parsed in one piece, a larger one in chunks."""
    parser = _parser(path, part, handler, unusual)
    with _part_errors(path, part):
        info = archive.getinfo(part)
        if info.file_size <= _WHOLE_BYTES:
            data = _inflate(path, archive, info, limits)
            parser.Parse(data, True)
            return data if keep else b""
        total = 0
        kept = bytearray()
        with archive.open(info) as member:
            while chunk := member.read(_CHUNK):
                total += len(chunk)
                if keep:
                    kept += chunk
                _refuse_larger(path, part, total, limits)
                parser.Parse(chunk, False)
            parser.Parse(b"", True)
        return bytes(kept)


def _parser(path: Path, part: str, handler: _Handler | None,
            unusual: _Unusual | None) -> Any:
    """An expat parser that refuses DTDs and entities, calling ``handler``."""
    parser = expat.ParserCreate()
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    forbid = _forbid(path, part)
    parser.StartDoctypeDeclHandler = forbid
    parser.EntityDeclHandler = forbid
    parser.ExternalEntityRefHandler = forbid
    if handler is not None:  # without one, no text is passed on, and none is buffered
        parser.buffer_text = True
        parser.buffer_size = _CHUNK
        parser.StartElementHandler = handler.start
        parser.EndElementHandler = handler.end
        parser.CharacterDataHandler = handler.text
    if unusual is not None:
        parser.XmlDeclHandler = unusual.declaration
        parser.CommentHandler = unusual.mark
        parser.StartCdataSectionHandler = unusual.mark
        parser.ProcessingInstructionHandler = unusual.mark
    return parser


def _inflate(path: Path, archive: zipfile.ZipFile, info: zipfile.ZipInfo,
             limits: ReadLimits) -> bytes:
    """The bytes of a part small enough to be held whole (`_WHOLE_BYTES`), within the
    size limit (raises what `_part_errors` turns into one line)."""
    with archive.open(info) as member:  # never more than its entry's size
        data = member.read(limits.max_part_bytes + 1)
    _refuse_larger(path, info.filename, len(data), limits)
    return data


@contextlib.contextmanager
def _part_errors(path: Path, part: str) -> Iterator[None]:
    """A fault met inflating or parsing ``part`` as one line naming the file."""
    try:
        yield
    except expat.ExpatError as exc:
        _raise(WorkbookParseError, path, f"malformed XML in {one_line(part)} ({one_line(exc)})",
               "open it in Excel or LibreOffice and save it again")
    except KeyError:
        _raise(WorkbookParseError, path, f"a part of the workbook is missing ({one_line(part)})",
               "open it in Excel or LibreOffice and save it again")
    except (zipfile.BadZipFile, zlib.error, EOFError, NotImplementedError, RuntimeError) as exc:
        _raise(CorruptArchiveError, path, f"member {one_line(part)!r} is damaged ({one_line(exc)})",
               "save the workbook again and resubmit the complete file")


_REMEMBERED: dict[tuple[str, bytes, ReadLimits], Any] = {}
_REMEMBERED_BYTES = 64 * 1024
"""A part up to this size parsed by `_remembered` is remembered by its bytes (an
exercise's workbook part is about 14 KB): what a process keeps stays a few MB."""
_REMEMBERED_PARTS = 16


def _remembered(path: Path, archive: zipfile.ZipFile, part: str, limits: ReadLimits,
                handler: Callable[[], _Handler], result: Callable[[Any], Any]) -> Any:
    """``result`` (immutable) of the ``handler`` that parsed ``part``.

    The workbook part and its relationships are the same bytes in every file of a class
    (a spreadsheet that saves a file again writes them anew, the same in its files), so
    what their parse gave is remembered by their bytes and limits: a part of the same
    bytes is inflated, its size limit held, and not parsed again.  Parsing is a function
    of the bytes and the limits; a part that is refused is not remembered."""
    with _part_errors(path, part):
        info = archive.getinfo(part)
    if info.file_size > _REMEMBERED_BYTES:
        parsing = handler()
        _stream(path, archive, part, parsing, limits)
        return result(parsing)
    with _part_errors(path, part):
        data = _inflate(path, archive, info, limits)
    key = (part, data, limits)
    found = _REMEMBERED.get(key)
    if found is None:
        parsing = handler()
        with _part_errors(path, part):
            _parser(path, part, parsing, None).Parse(data, True)
        found = result(parsing)
        if len(_REMEMBERED) >= _REMEMBERED_PARTS:
            _REMEMBERED.clear()
        _REMEMBERED[key] = found
    return found


_WHOLE_BYTES = _CHUNK
"""A part no larger than one chunk is inflated and parsed in one call, which costs expat
less than a chunk and the end of the input apart; a larger part is fed chunk by chunk,
so that a fault or a limit met early stops it before the rest is inflated."""


def _refuse_larger(path: Path, part: str, size: int, limits: ReadLimits) -> None:
    if size > limits.max_part_bytes:
        _raise(InputLimitError, path,
               f"{one_line(part)} is larger than {limits.max_part_bytes // (1024 * 1024)} MiB",
               "an exercise is far smaller; resubmit the workbook saved by a spreadsheet")


_UTF8_NAME = re.compile(r"utf-?8", re.I)


class _Unusual:
    """What expat meets in a sheet that only its callbacks read right (`_SheetPart`), not
    the search of the checked bytes: a declared encoding other than UTF-8, a comment,
    CDATA, a processing instruction.  Spreadsheets write none of them in a sheet."""

    def __init__(self) -> None:
        self.found = False

    def declaration(self, _version: str, encoding: str | None, _standalone: int) -> None:
        if encoding is not None and _UTF8_NAME.fullmatch(encoding) is None:
            self.found = True

    def mark(self, *_args: Any) -> None:
        self.found = True


def _local(name: str) -> str:
    return name.rpartition(":")[2]


def _attr(attrs: dict[str, str], local: str) -> str | None:
    """An attribute by its local name, whatever its namespace prefix (``r:id``)."""
    for key, value in attrs.items():
        if key.rpartition(":")[2] == local:
            return value
    return None


class _WorkbookPart(_Handler):
    """``xl/workbook.xml``: sheets (name → relationship id) and defined names."""

    def __init__(self, path: Path, limits: ReadLimits) -> None:
        self.path, self.limits = path, limits
        self.sheets: list[tuple[str, str]] = []
        self.names: list[tuple[str, int | None, str]] = []
        self._name: tuple[str, int | None] | None = None
        self._buf: list[str] = []
        self._chars = 0

    def start(self, name: str, attrs: dict[str, str]) -> None:
        local = name if ":" not in name else _local(name)
        if local == "sheet":
            self.sheets.append((attrs.get("name", ""), _attr(attrs, "id") or ""))
        elif local == "definedName":
            if len(self.names) >= self.limits.max_defined_names:
                _raise(InputLimitError, self.path,
                       f"more than {self.limits.max_defined_names} defined names",
                       "an exercise has far fewer; resubmit the workbook saved by a spreadsheet")
            scope = attrs.get("localSheetId")
            self._name = (attrs.get("name", ""),
                          int(scope) if scope is not None and scope.isdecimal() else None)
            self._buf, self._chars = [], 0

    def text(self, data: str) -> None:
        if self._name is not None:
            self._chars += len(data)
            if self._chars > self.limits.max_string_chars:
                _raise(InputLimitError, self.path,
                       f"defined name {one_line(self._name[0])[:40]!r} is longer than "
                       f"{self.limits.max_string_chars} characters",
                       "resubmit the workbook saved by a spreadsheet")
            self._buf.append(data)

    def end(self, name: str) -> None:
        if self._name is not None and (name if ":" not in name else _local(name)) \
                == "definedName":
            self.names.append((*self._name, "".join(self._buf)))
            self._name = None


class _Relationships(_Handler):
    """A ``.rels`` part: relationship id → target, internal ones only."""

    def __init__(self) -> None:
        self.targets: dict[str, str] = {}

    def start(self, name: str, attrs: dict[str, str]) -> None:
        if _local(name) == "Relationship" and attrs.get("TargetMode") != "External":
            self.targets[attrs.get("Id", "")] = attrs.get("Target", "")


def _number(text: str) -> Any:
    text = text.strip()
    if not text:
        return None
    if len(text) <= 15 and text.lstrip("-").isdigit() and text.isascii():
        return int(text)
    try:
        value = float(text)
    except ValueError:
        return NotANumber(text[:40])
    return value if math.isfinite(value) else NotANumber(text[:40])


class _SheetPart(_Handler):
    """One worksheet: the wanted cells' type, text and formula flag, nothing else.

    ``wanted`` holds coordinates as a spreadsheet writes them (``"C5"``), so a cell that
    is not wanted costs one set lookup; a position is computed only for a cell written
    without its ``r`` attribute (then it follows the cell before it).
    """

    def __init__(self, path: Path, sheet: str, wanted: set[str], limits: ReadLimits) -> None:
        self.path, self.sheet, self.wanted, self.limits = path, sheet, wanted, limits
        self.found = _Found()
        self.count = 0
        self._row = 0
        self._col = 0
        self._last_ref: str | None = None
        self._cell: str | None = None
        self._type = "n"
        self._formula = False
        self._buf: list[str] | None = None
        self._chars = 0
        self._capture = False
        self._phonetic = 0

    def _position_after_last(self) -> str | None:
        if self._last_ref is not None:
            pos = cell_position(self._last_ref)
            if pos is not None:
                self._row, self._col = pos
            self._last_ref = None
        self._col += 1
        if not (1 <= self._row <= MAX_ROW and self._col <= MAX_COL):
            return None
        return f"{column_letters(self._col)}{self._row}"

    def start(self, name: str, attrs: dict[str, str]) -> None:
        local = name if ":" not in name else _local(name)
        if local == "c":
            self.count += 1
            if self.count > self.limits.max_sheet_cells:
                _too_many_cells(self.path, self.sheet, self.limits)
            ref = attrs.get("r")
            if ref is None:
                ref = self._position_after_last()
            else:
                self._last_ref = ref
            if ref in self.wanted:
                self._cell = ref
                self._type = attrs.get("t", "n")
                self._formula = False
                self._buf, self._chars = None, 0
        elif self._cell is not None:
            if local in ("v", "t") and not self._phonetic:
                if self._buf is None:
                    self._buf = []
                self._capture = True
            elif local == "f":
                self._formula = True
            elif local == "rPh":
                self._phonetic += 1
        elif local == "row":
            r = attrs.get("r")
            self._row = int(r) if r is not None and r.isdigit() and len(r) <= 7 else self._row + 1
            self._col = 0
            self._last_ref = None

    def text(self, data: str) -> None:
        if self._capture:
            self._chars += len(data)
            if self._chars > self.limits.max_string_chars:
                _cell_too_long(self.path, self.sheet, self._cell, self.limits)
            self._buf.append(data)  # type: ignore[union-attr]

    def end(self, name: str) -> None:
        if self._cell is None:
            return
        local = name if ":" not in name else _local(name)
        if local in ("v", "t"):
            self._capture = False
        elif local == "rPh":
            self._phonetic -= 1
        elif local == "c":
            text = None if self._buf is None else "".join(self._buf)
            _record(self.found, self._cell, self._type, text, self._formula)
            self._cell = None


_NS = rb"(?:[A-Za-z_][\w.-]*:)?"
_TAG = re.compile(rb"<" + _NS + rb"(row|c)\b([^>]*?)(/?)>")
_ANY_CELL = re.compile(rb"<" + _NS + rb"c[\s/>]")


class _AllCells:
    """The wanted coordinates of a sheet read whole: every cell position."""

    def __contains__(self, ref: object) -> bool:
        return bool(ref)


ALL_CELLS = _AllCells()


_CELL_REF = re.compile(rb'<c r="([A-Z]{1,3}[0-9]{1,7})"')
_PLAIN_CELL = re.compile(rb'<c r="([A-Z]{1,3}[0-9]{1,7})"([^>]*?)(?:(/)>|>(.*?)</c\s*>)', re.S)


def _as_bytes(wanted: frozenset[str]) -> frozenset[bytes]:
    # not remembered: these are the sets of more cells than a pattern takes, up to
    # max_wanted_cells, which a process reading file after file must not keep
    return frozenset(ref.encode("ascii", "replace") for ref in wanted)


def _content(data: bytes, m: re.Match[bytes]) -> bytes:
    """The bytes between a cell's start tag and its end tag."""
    end = _CELL_END.search(data, m.end())
    return data[m.end(): end.start() if end else len(data)]


def _cells_in_order(data: bytes, wanted: set[str]):
    """(match, coordinate) of the wanted cells, following rows and cells in document
    order: a cell written without ``r`` is the one after the cell before it."""
    row, col, last = 0, 0, ""
    for m in _TAG.finditer(data):
        attrs = m.group(2)
        r = _R_ATTR.search(attrs)
        if m.group(1) == b"row":
            number = r.group(1) if r else b""
            row = int(number) if number.isdigit() and len(number) <= 7 else row + 1
            col = 0
            continue
        if r is not None:
            ref = r.group(1).decode("utf-8", "replace")
            last, col = ref, -1  # the column is worked out only if a cell without r follows
        else:
            if col == -1:
                at = cell_position(last)
                row, col = at if at else (row, 0)
            col += 1
            ref = f"{column_letters(col)}{row}" if 1 <= row <= MAX_ROW and col <= MAX_COL else ""
        if ref in wanted:
            yield m, ref
_R_ATTR = re.compile(rb'(?:^|\s)r\s*=\s*["\']([^"\']*)["\']')
_T_ATTR = re.compile(rb'(?:^|\s)t\s*=\s*["\']([^"\']*)["\']')
_CELL_END = re.compile(rb"</" + _NS + rb"c\s*>")
_FORMULA = re.compile(rb"<" + _NS + rb"f[\s/>]")
_VALUE = re.compile(rb"<" + _NS + rb"v(?:\s[^>]*)?>(.*?)</" + _NS + rb"v\s*>", re.S)
_TEXT = re.compile(rb"<" + _NS + rb"t(?:\s[^>]*)?>(.*?)</" + _NS + rb"t\s*>", re.S)
_PHONETIC = re.compile(rb"<" + _NS + rb"rPh\b.*?</" + _NS + rb"rPh\s*>", re.S)

class _Found(dict):
    """The wanted cells of a sheet, coordinate → `NamedCell`; ``shared`` holds the cells
    that refer to a shared string, with the index text, until the strings are read."""

    def __init__(self) -> None:
        super().__init__()
        self.shared: list[tuple[NamedCell, str]] = []


def _record(found: _Found, ref: str, kind: str, text: str | None, formula: bool) -> None:
    """One wanted cell as a `NamedCell` (a shared string's value follows in
    `_Package.read`)."""
    if text is None:
        cell = NamedCell(ref, None, "n", formula)
    elif kind == "n":
        cell = NamedCell(ref, _number(text), "n", formula)
    elif kind == "s":
        cell = NamedCell(ref, None, "s", formula)
        found.shared.append((cell, text))
    else:
        value, data_type = _cell_value(kind, text, {})
        cell = NamedCell(ref, value, data_type, formula)
    found[ref] = cell


# A cell element that does not begin with r="…" (no r, or another attribute first):
# where none is, every cell names itself as spreadsheets write them.
_NOT_SELF_NAMED = re.compile(rb'<c(?: (?!r=")|[\t\n\r>/])')
_PREFIXED = re.compile(rb":c")  # an element with a namespace prefix (<x:c>): rare
_UTF16_START = (b"\xff\xfe", b"\xfe\xff", b"\x00", b"<\x00")
_SEARCH_FIRST_BYTES = 256 * 1024
_MIN_CELL_BYTES = 4
"""The fewest bytes a cell element takes (``<c/>``): a part shorter than this many times
`ReadLimits.max_sheet_cells` cannot hold more cells than the limit."""
_KEEP_PART_BYTES = 2 * 1024 * 1024
"""A checked sheet part up to this size is kept for a second read of its sheet."""
_KEEP_TOTAL_BYTES = 8 * 1024 * 1024


def _scan_sheet(path: Path, archive: zipfile.ZipFile, part: str, sheet: str,
                wanted: set[str], limits: ReadLimits,
                checked: dict[str, tuple[bytes, bool]] | None = None) -> _Found:
    """The wanted cells of one sheet part, by coordinate.

    expat checks the whole part first (well-formed, no DTD), without a callback per
    element; the cells are then found in the checked bytes by their tags, which costs a
    fraction of a callback per element.  A part in another encoding than UTF-8 or with
    CDATA, comments or processing instructions (expat says so, `_Unusual`) goes through
    expat's callbacks (`_SheetPart`) instead.  ``checked`` keeps the checked bytes of small
    parts and whether they are plain (part → (bytes, plain)), so a second read of a sheet
    is not inflated and checked again.
    """
    entry = checked.get(part) if checked is not None else None
    if entry is None:
        unusual = _Unusual()
        data = _stream(path, archive, part, None, limits, keep=True, unusual=unusual)
        entry = data, not unusual.found and not data.startswith(_UTF16_START)
        if checked is not None and len(data) <= _KEEP_PART_BYTES and \
                sum(len(d) for d, _ in checked.values()) + len(data) <= _KEEP_TOTAL_BYTES:
            checked[part] = entry
    data, plain = entry
    if not plain:
        scan = _SheetPart(path, sheet, wanted, limits)
        _stream(path, archive, part, scan, limits)
        return scan.found
    prefixed = _PREFIXED.search(data) is not None
    # A small part's cells that do not name themselves are found by the pattern of the
    # wanted ones (`_self_named_cells`); a large part is searched for them first, so that
    # one written last does not cost that pattern's pass before the general one, and
    # so is a part long enough to hold more cells than the limit, which are counted.
    counted = len(data) >= _MIN_CELL_BYTES * (limits.max_sheet_cells + 1)
    self_named = not prefixed and (len(data) <= _SEARCH_FIRST_BYTES and not counted
                                   or _NOT_SELF_NAMED.search(data) is None)
    if counted:
        if self_named:
            count = data.count(b'<c r="')
        else:
            count = len(_ANY_CELL.findall(data)) if prefixed else \
                data.count(b"<c ") + data.count(b"<c>") + data.count(b"<c/")
            if count <= limits.max_sheet_cells and not prefixed:
                count += data.count(b"<c\t") + data.count(b"<c\n") + data.count(b"<c\r")
        if count > limits.max_sheet_cells:
            _too_many_cells(path, sheet, limits)
    found = _self_named_cells(data, wanted, sheet, path, limits) if self_named else None
    if found is not None:
        return found
    found = _Found()
    for m, ref in _cells_in_order(data, wanted):
        _keep(found, ref, m.group(2), m.group(3), _content(data, m), sheet, path, limits)
    return found


def _self_named_cells(data: bytes, wanted: set[str], sheet: str, path: Path,
                      limits: ReadLimits) -> _Found | None:
    """The wanted cells of a sheet whose every cell names itself first (``<c r="C5"``), as
    every spreadsheet writes; None when a cell does not (then the cells are found in
    document order, `_cells_in_order`).  One pattern of the wanted coordinates finds them,
    so the cells not wanted are passed over by the regular-expression engine, and a plain
    number (``<c r="C5" s="3" t="n"><v>1.5</v></c>``) is taken without more parsing; the
    same pattern stops at a cell that does not name itself.  A cell inside a cell (never
    written by a spreadsheet) sends the sheet to the search cell by cell, which reads
    such a cell as it always did."""
    if isinstance(wanted, _AllCells):
        pattern = _ANY_CELL_PATTERN
    elif len(wanted) <= _PATTERN_MAX_CELLS:
        pattern = _wanted_cells_pattern(frozenset(wanted))
    elif _NOT_SELF_NAMED.search(data) is None:
        return _self_named_cells_by_search(data, wanted, sheet, path, limits)
    else:
        return None
    found = _Found()
    longest = limits.max_string_chars
    isfinite = math.isfinite
    for cell in pattern.finditer(data):
        ref, number, attrs, empty, inner = cell.groups()
        if number is not None and len(number) <= longest:  # no more characters than bytes
            coordinate = ref.decode("ascii")
            value = None
            if b"." in number:  # a decimal, read from its bytes as `_number` reads its text
                try:
                    value = float(number)
                except ValueError:
                    pass
                else:
                    if not isfinite(value):
                        value = None
            # an integer keeps its type; what float() refuses, `_number` reads in its words
            found[coordinate] = NamedCell(coordinate, _number(number.decode("utf-8", "replace"))
                                          if value is None else value)
            continue
        if ref is None:
            return None  # a cell that does not name itself
        if number is not None:  # too long: the general path refuses it in its words
            attrs, inner = b"", b"<v>" + number + b"</v>"
        elif inner is not None and b"<c" in inner:
            if _NOT_SELF_NAMED.search(inner) is not None:
                return None
            if b'<c r="' in inner:
                if _NOT_SELF_NAMED.search(data) is not None:
                    return None
                return _self_named_cells_by_search(data, wanted, sheet, path, limits)
        _keep(found, ref.decode("ascii"), attrs, empty, inner or b"", sheet, path, limits)
    return found


_PATTERN_MAX_CELLS = 4096
"""Up to this many wanted cells of a sheet (an exercise wants a few hundred) are found
by one pattern of their coordinates; more, by a set lookup per cell."""


def _cell_pattern(coordinates: bytes) -> re.Pattern[bytes]:
    """A cell at one of ``coordinates`` (a pattern): (coordinate, the text of a plain
    number's ``<v>``, else attributes, '/' when empty, content); or a cell that does not
    name itself first, every group None."""
    return re.compile(rb'<c(?: r="(' + coordinates + rb')"(?:(?: s="[0-9]+")?(?: t="n")?>'
                      rb'<v>([^<&]*)</v></c>|([^>]*?)(?:(/)>|>(.*?)</c\s*>))'
                      rb'|(?: (?!r=")|[\t\n\r>/]))', re.S)


_ANY_CELL_PATTERN = _cell_pattern(rb"[A-Z]{1,3}[0-9]{1,7}")


@functools.lru_cache(maxsize=64)
def _wanted_cells_pattern(wanted: frozenset[str]) -> re.Pattern[bytes]:
    """`_cell_pattern` of these coordinates (the same sheets recur in every file)."""
    rows: dict[str, list[str]] = {}
    for ref in sorted(wanted):
        m = re.fullmatch(r"([A-Z]{1,3})([0-9]{1,7})", ref)
        if m is not None:
            rows.setdefault(m.group(1), []).append(m.group(2))
    alternatives = "|".join(f"{column}(?:{'|'.join(numbers)})"
                            for column, numbers in rows.items()) or "(?!)"
    return _cell_pattern(alternatives.encode("ascii"))


def _self_named_cells_by_search(data: bytes, wanted: set[str], sheet: str, path: Path,
                                limits: ReadLimits) -> _Found:
    """`_self_named_cells`, each cell matched in the whole part from its start tag."""
    every = isinstance(wanted, _AllCells)
    wanted_bytes = frozenset() if every else _as_bytes(frozenset(wanted))
    found = _Found()
    for start in _CELL_REF.finditer(data):
        if every or start.group(1) in wanted_bytes:
            cell = _PLAIN_CELL.match(data, start.start())
            if cell is not None:
                _keep(found, cell.group(1).decode("ascii"), cell.group(2), cell.group(3),
                      cell.group(4) or b"", sheet, path, limits)
    return found


def _keep(found: _Found, ref: str, attrs: bytes, empty: bytes, inner: bytes, sheet: str,
          path: Path, limits: ReadLimits) -> None:
    """Record one wanted cell: its type, its text (entities resolved), whether it holds
    a formula."""
    kind = _type_attr(attrs) if b"t" in attrs else "n"
    if empty:
        _record(found, ref, kind, None, False)
        return
    formula = b"<f" in inner or (b":f" in inner and _FORMULA.search(inner) is not None)
    raw = _inline_text(inner) if kind == "inlineStr" else _value_text(inner)
    if raw is None:
        _record(found, ref, kind, None, formula)
        return
    text = raw.decode("utf-8", "replace")
    if "&" in text:
        text = html.unescape(text)
    if len(text) > limits.max_string_chars:
        _cell_too_long(path, sheet, ref, limits)
    if kind == "n":  # the common case, without a call more
        found[ref] = NamedCell(ref, _number(text), "n", formula)
    else:
        _record(found, ref, kind, text, formula)


def _type_attr(attrs: bytes) -> str:
    """The ``t`` attribute of a cell's start tag ('n' when absent)."""
    at = attrs.find(b' t="')
    if at != -1:
        end = attrs.find(b'"', at + 4)
        return attrs[at + 4: end].decode("ascii", "replace")
    if b"t" not in attrs:
        return "n"
    t = _T_ATTR.search(attrs)
    return t.group(1).decode("ascii", "replace") if t else "n"


def _value_text(inner: bytes) -> bytes | None:
    """The text of a cell's ``<v>`` element; None when it has none."""
    start = inner.find(b"<v>")
    if start != -1:
        end = inner.find(b"</v>", start)
        if end != -1:
            return inner[start + 3: end]
    v = _VALUE.search(inner)
    return v.group(1) if v else None


def _inline_text(inner: bytes) -> bytes | None:
    """The text of an inline string, its runs joined, phonetic guides left out."""
    parts = _TEXT.findall(_PHONETIC.sub(b"", inner))
    return b"".join(parts) if parts else None


class _SharedStrings(_Handler):
    """``xl/sharedStrings.xml``: the texts of the wanted indices; counts and lengths of all."""

    def __init__(self, path: Path, wanted: set[int], limits: ReadLimits) -> None:
        self.path, self.wanted, self.limits = path, wanted, limits
        self.texts: dict[int, str] = {}
        self.count = 0
        self._index = -1
        self._in_t = False
        self._phonetic = 0
        self._buf: list[str] = []
        self._chars = 0

    def start(self, name: str, attrs: dict[str, str]) -> None:
        local = _local(name)
        if local == "si":
            self._index += 1
            if self._index >= self.limits.max_shared_strings:
                _raise(InputLimitError, self.path,
                       f"more than {self.limits.max_shared_strings} shared strings",
                       "an exercise holds far fewer texts; resubmit the workbook saved by a spreadsheet")
            self._buf, self._chars = [], 0
        elif local == "t" and not self._phonetic:
            self._in_t = True
        elif local == "rPh":
            self._phonetic += 1

    def text(self, data: str) -> None:
        if self._in_t:
            self._chars += len(data)
            if self._chars > self.limits.max_string_chars:
                _raise(InputLimitError, self.path,
                       f"shared string {self._index} holds more than "
                       f"{self.limits.max_string_chars} characters",
                       "a cell of an exercise holds far less; delete the text and save again")
            if self._index in self.wanted:
                self._buf.append(data)

    def end(self, name: str) -> None:
        local = _local(name)
        if local == "t":
            self._in_t = False
        elif local == "rPh":
            self._phonetic -= 1
        elif local == "si" and self._index in self.wanted:
            self.texts[self._index] = "".join(self._buf)


class _CustomProperties(_Handler):
    """``docProps/custom.xml``: name → value (typed as openpyxl types them)."""

    def __init__(self, path: Path, limits: ReadLimits) -> None:
        self.path, self.limits = path, limits
        self.values: dict[str, Any] = {}
        self._name: str | None = None
        self._kind = ""
        self._buf: list[str] = []
        self._chars = 0

    def start(self, name: str, attrs: dict[str, str]) -> None:
        local = _local(name)
        if local == "property":
            self._name, self._kind, self._buf, self._chars = attrs.get("name"), "", [], 0
        elif self._name is not None and not self._kind:
            self._kind = local

    def text(self, data: str) -> None:
        if self._name is not None and self._kind:
            self._chars += len(data)
            if self._chars > self.limits.max_string_chars:
                _raise(InputLimitError, self.path,
                       f"document property {one_line(self._name)[:40]!r} is longer than "
                       f"{self.limits.max_string_chars} characters",
                       "resubmit the workbook saved by a spreadsheet")
            self._buf.append(data)

    def end(self, name: str) -> None:
        if _local(name) == "property" and self._name is not None:
            self.values.setdefault(self._name, _typed(self._kind, "".join(self._buf)))
            self._name = None


def _typed(kind: str, text: str) -> Any:
    try:
        if kind in ("i1", "i2", "i4", "i8", "int", "ui1", "ui2", "ui4", "ui8", "uint"):
            return int(text.strip())
        if kind in ("r4", "r8", "decimal"):
            value = float(text)
            return value if math.isfinite(value) else text
        if kind == "bool":
            return text.strip().lower() in ("1", "true")
    except ValueError:
        return text
    return text


# --------------------------------------------------------------------------- the workbook


@dataclass(frozen=True)
class _Name:
    sheet_scope: int | None
    areas: tuple[tuple[str, tuple[int, int, int, int]], ...] | None
    size: int


class SubmissionCells:
    """The cells a submission's defined names point to, with its sheets and properties.

    Answers what the graders ask (`workbook.reading.submission.named_cells`, ``sheetnames``,
    ``defined_names``, ``custom_doc_props``, ``wb[sheet][coordinate]``).
    """

    def __init__(self, path: Path, sheetnames: list[str], names: dict[str, list[_Name]],
                 cells: dict[str, dict[str, NamedCell]],
                 properties: dict[str, Any], limits: ReadLimits, *,
                 reader: _Package | None = None, loaded: set[str] | None = None,
                 read: dict[str, set[str]] | None = None) -> None:
        self._reader = reader
        self._loaded = loaded if loaded is not None else set(names)
        # sheet → the coordinates read so far (absent from the file means empty); a
        # sheet read whole is not in it
        self._read = read if read is not None else {}
        self._whole: set[str] = set()
        self.path = path
        self.sheetnames = sheetnames
        self._names = names
        self._cells = cells
        self.properties = properties
        self.limits = limits

    @property
    def defined_names(self) -> dict[str, list[_Name]]:
        return self._names

    @property
    def custom_doc_props(self) -> list[Any]:
        return [_Property(k, v) for k, v in self.properties.items()]

    def cell(self, sheet: str, coordinate: str) -> NamedCell:
        """The cell at ``coordinate`` (``"C5"``); an empty one when the file has none.

        A cell not read yet (one a grader follows a formula to) is read with the defined
        name that covers it, when one not read yet does (the given ψ of a swing), else
        with the rest of its sheet, once, within the sheet's cell limit."""
        found = self._cells.get(sheet, {}).get(coordinate)
        if found is None and self._reader is not None and sheet not in self._whole \
                and sheet in self.sheetnames \
                and coordinate not in self._read.get(sheet, ()):
            name = self._unread_name_covering(sheet, coordinate)
            if name is not None:
                self.named_cells(name)
            else:
                self._whole.add(sheet)
                for part_sheet, cells in self._reader.read({sheet: ALL_CELLS}).items():
                    self._cells.setdefault(part_sheet, {}).update(cells)
            found = self._cells.get(sheet, {}).get(coordinate)
        return found if found is not None else NamedCell(coordinate)

    def _unread_name_covering(self, sheet: str, coordinate: str) -> str | None:
        """A defined name not read yet, within the name limit, whose cells include this
        one; None when there is none."""
        position = cell_position(coordinate)
        if position is None:
            return None
        row, col = position
        for name, candidates in self._names.items():
            if name in self._loaded:
                continue
            chosen = _chosen(candidates)
            if chosen.areas is None or chosen.size > self.limits.max_name_cells:
                continue
            for area_sheet, (r1, c1, r2, c2) in chosen.areas:
                if area_sheet == sheet and r1 <= row <= r2 and c1 <= col <= c2:
                    return name
        return None

    def __getitem__(self, sheet: str) -> _SheetView:
        if sheet not in self.sheetnames:
            raise KeyError(sheet)
        return _SheetView(self, sheet)

    def named_cells(self, name: str) -> list[tuple[str, str, NamedCell]] | None:
        """The cells of a defined name, row by row (workbook scope first); None when it is
        absent or points nowhere.

        Raises
        ------
        InputLimitError
            When the name covers more cells than any exercise can need.
        """
        candidates = self._names.get(name)
        if not candidates:
            return None
        chosen = _chosen(candidates)
        if chosen.areas is None:
            return None
        if chosen.size > self.limits.max_name_cells:
            _raise(InputLimitError, self.path,
                   f"the defined name {one_line(name)[:40]} covers {chosen.size:,} cells "
                   f"(an exercise needs at most {self.limits.max_name_cells:,})",
                   "restore the name in Formulas > Name Manager or hand in a fresh copy")
        if name not in self._loaded and self._reader is not None:
            self._loaded.add(name)
            wanted = _wanted_by_sheet({name: [chosen]}, self.limits, self.path)
            for sheet, found in self._reader.read(wanted).items():
                self._cells.setdefault(sheet, {}).update(found)
            for sheet, coordinates in wanted.items():  # a frozenset when read first
                self._read[sheet] = self._read.get(sheet, frozenset()).union(coordinates)
        out = []
        for sheet, area in chosen.areas:
            if sheet not in self.sheetnames:
                return None
            known = self._cells.get(sheet, {})
            for coordinate in area_coordinates(area):
                found = known.get(coordinate)
                if found is None:  # empty, or to be read with its sheet
                    found = self.cell(sheet, coordinate)
                    known = self._cells.get(sheet, {})
                out.append((sheet, coordinate, found))
        return out or None


def _sheets_and_names(book: _WorkbookPart) -> tuple[tuple[tuple[str, str], ...],
                                                   tuple[tuple[str, tuple[_Name, ...]], ...]]:
    """The sheets (name, relationship id) and the defined names, by name in the order
    first met (print areas and titles left out), of a parsed workbook part."""
    names: dict[str, list[_Name]] = {}
    for name, scope, text in book.names:
        if not name.startswith("_xlnm."):
            names.setdefault(name, []).append(_named(scope, text))
    return tuple(book.sheets), tuple((name, tuple(found)) for name, found in names.items())


@functools.lru_cache(maxsize=16_384)
def _named(scope: int | None, text: str) -> _Name:
    """A defined name's scope and areas (the same names recur in every file)."""
    areas = parse_destinations(text)
    return _Name(scope, areas, sum(area_size(a) for _, a in areas) if areas else 0)


def _chosen(candidates: list[_Name]) -> _Name:
    """Of the names of one text, the workbook-scope one, else the first."""
    for candidate in candidates:
        if candidate.sheet_scope is None:
            return candidate
    return candidates[0]


@dataclass(frozen=True)
class _Property:
    name: str
    value: Any


class _SheetView:
    def __init__(self, book: SubmissionCells, sheet: str) -> None:
        self._book, self._sheet = book, sheet

    def __getitem__(self, ref: str) -> NamedCell:
        coordinate = ref.replace("$", "").upper()
        if cell_position(coordinate) is None:
            raise KeyError(ref)
        return self._book.cell(self._sheet, coordinate)


def _part_path(base: str, target: str) -> str:
    if target.startswith("/"):
        return target.lstrip("/")
    return posixpath.normpath(posixpath.join(posixpath.dirname(base), target))


def _rels_of(part: str) -> str:
    folder, name = posixpath.split(part)
    return posixpath.join(folder, "_rels", name + ".rels")


def _wanted_by_sheet(names: dict[str, list[_Name]], limits: ReadLimits,
                     path: Path) -> dict[str, set[str]]:
    wanted: dict[str, set[str]] = {}
    total = 0
    for candidates in names.values():
        for n in candidates:
            if n.areas is None or n.size > limits.max_name_cells:
                continue  # refused when (if) it is asked for
            total += n.size
            if total > limits.max_wanted_cells:
                _raise(InputLimitError, path,
                       f"the defined names cover more than {limits.max_wanted_cells} cells",
                       "an exercise's names cover far fewer; hand in a fresh copy")
            for sheet, area in n.areas:
                wanted.setdefault(sheet, set()).update(area_coordinates(area))
    return wanted


def area_coordinates(area: tuple[int, int, int, int]) -> tuple[str, ...]:
    """The coordinates of an area, row by row; those of a small area are remembered (the
    same areas recur in every file), a large one's are not kept from file to file."""
    if area_size(area) <= _KEPT_AREA_CELLS:
        return _small_area_coordinates(area)
    return _coordinates(area)


_KEPT_AREA_CELLS = 4096


@functools.lru_cache(maxsize=4096)
def _small_area_coordinates(area: tuple[int, int, int, int]) -> tuple[str, ...]:
    return _coordinates(area)


def _coordinates(area: tuple[int, int, int, int]) -> tuple[str, ...]:
    r1, c1, r2, c2 = area
    letters = [column_letters(c) for c in range(c1, c2 + 1)]
    return tuple(f"{col}{r}" for r in range(r1, r2 + 1) for col in letters)


def _cell_value(kind: str, text: str | None, strings: dict[int, str]) -> tuple[Any, str]:
    """(value, openpyxl data type) of a saved cell; never raises."""
    if text is None:
        return None, "n"
    if kind == "n":
        return _number(text), "n"
    if kind == "s":
        index = text.strip()
        if index.isdigit() and len(index) <= 9 and int(index) in strings:
            return strings[int(index)], "s"
        return NotANumber(f"shared string {index[:20]}"), "n"
    if kind in ("str", "inlineStr"):
        return text, "s"
    if kind == "b":
        flag = text.strip()
        if flag in ("0", "1"):
            return flag == "1", "b"
        return NotANumber(flag[:40]), "n"
    if kind == "e":
        return text.strip(), "e"
    return text, "s"  # t="d" (an ISO date as text) and anything unknown: text, not a number


class _Package:
    """A checked submission's archive, its sheets and names: reads cells on request."""

    def __init__(self, path: Path, archive: zipfile.ZipFile, workbook_part: str,
                 limits: ReadLimits, formulas: bool) -> None:
        self.path, self.limits, self.formulas = path, limits, formulas
        self.archive = archive
        self.members = set(self.archive.namelist())
        self.checked: dict[str, tuple[bytes, bool]] = {}
        sheets, names = _remembered(path, self.archive, workbook_part, limits,
                                    lambda: _WorkbookPart(path, limits), _sheets_and_names)
        rels_part = _rels_of(workbook_part)
        targets = dict(_remembered(path, self.archive, rels_part, limits, _Relationships,
                                   lambda rels: tuple(rels.targets.items()))
                       if rels_part in self.members else ())
        self.sheetnames = [name for name, _ in sheets]
        self.sheet_parts: dict[str, str] = {}
        for sheet, rid in sheets:
            target = targets.get(rid)
            part = _part_path(workbook_part, target) if target else None
            if part is not None and part in self.members:
                self.sheet_parts.setdefault(sheet, part)  # a sheet without its part is empty
        self.names: dict[str, list[_Name]] = {name: list(found) for name, found in names}
        self.parsed_names = names  # the same object for every file of these bytes
        self.shared = next((_part_path(workbook_part, t) for t in targets.values()
                            if t.endswith("sharedStrings.xml")), "xl/sharedStrings.xml")

    def read(self, wanted: dict[str, set[str]]) -> dict[str, dict[str, NamedCell]]:
        """The wanted cells (sheet → coordinates), each sheet part parsed once."""
        cells: dict[str, dict[str, NamedCell]] = {
            sheet: _scan_sheet(self.path, self.archive, self.sheet_parts[sheet], sheet,
                               coordinates, self.limits, self.checked)
            for sheet, coordinates in wanted.items() if sheet in self.sheet_parts}
        shared = [item for found in cells.values() for item in found.shared]  # type: ignore[attr-defined]
        if shared:
            indices = {int(t.strip()) for _, t in shared
                       if t.strip().isdigit() and len(t.strip()) <= 9}
            strings: dict[int, str] = {}
            if indices and self.shared in self.members:
                scan = _SharedStrings(self.path, indices, self.limits)
                _stream(self.path, self.archive, self.shared, scan, self.limits)
                strings = scan.texts
            for cell, text in shared:
                cell.value, cell.data_type = _cell_value("s", text, strings)
        if self.formulas:
            for found in cells.values():
                for cell in found.values():
                    if cell.formula:
                        cell.value, cell.data_type = "=", "f"
        return cells


def read_named_cells(path: str | Path, *, names: Collection[str] | None = None,
                     formulas: bool = False,
                     zip_limits: ZipLimits = ZipLimits(),  # noqa: B008 - frozen dataclass
                     limits: ReadLimits = ReadLimits()) -> SubmissionCells:  # noqa: B008
    """Check a submission and read the cells its defined names point to (see the module
    docstring): of ``names`` only, when given (the graded ones; another name asked for
    later is read then), else of every name.  With ``formulas`` a cell holding a
    formula reads as ``"="`` (that there is one), else as its saved value.

    Raises
    ------
    SubmissionError
        One of its subclasses, one line naming the file.
    """
    path = Path(path)
    # Members it never parses are not inflated; those it parses are streamed under
    # max_part_bytes, with their CRC checked and DTDs refused by the parser itself.
    package = check_untrusted_package(path, zip_limits, scan=False)
    reader = _Package(path, package.archive, package.workbook_part, limits, formulas)
    chosen, wanted = _wanted_first(reader, names, limits, path)
    cells = reader.read(wanted)
    properties = _read_custom(path, reader.archive, package.content_types, reader.members,
                              limits)
    return SubmissionCells(path, reader.sheetnames, reader.names, cells, properties, limits,
                           reader=reader, loaded=set(chosen), read=dict(wanted))


_WANTED: dict[tuple[int, tuple[str, ...] | None, ReadLimits], Any] = {}
_WANTED_KEPT = 16
_WANTED_CELLS_KEPT = 20_000
"""The cells of a file asked for first are remembered up to this many (an exercise's
are about 600), so that what a process keeps from file to file stays small."""


def _wanted_first(reader: _Package, names: Collection[str] | None, limits: ReadLimits,
                  path: Path) -> tuple[frozenset[str], dict[str, frozenset[str]]]:
    """The names read first (``names`` that the file holds, else all) and the cells they
    cover, by sheet; remembered for the defined names of a remembered workbook part
    (`_remembered`), whose every file asks for the same."""
    key = (id(reader.parsed_names), None if names is None else tuple(names), limits)
    found = _WANTED.get(key)
    if found is not None and found[0] is reader.parsed_names:
        return found[1], found[2]
    chosen = reader.names if names is None else \
        {n: reader.names[n] for n in names if n in reader.names}
    wanted = {sheet: frozenset(coordinates)
              for sheet, coordinates in _wanted_by_sheet(chosen, limits, path).items()}
    if sum(map(len, wanted.values())) <= _WANTED_CELLS_KEPT:
        if len(_WANTED) >= _WANTED_KEPT:
            _WANTED.clear()
        # the parsed names are kept with their key, so that its id is not another's
        _WANTED[key] = (reader.parsed_names, frozenset(chosen), wanted)
    return frozenset(chosen), wanted


def _read_custom(path: Path, archive: zipfile.ZipFile, types: dict[str, str],
                 members: set[str], limits: ReadLimits) -> dict[str, Any]:
    part = next((p for p, t in types.items() if t == _CUSTOM_TYPE), "docProps/custom.xml")
    if part not in members:
        return {}
    handler = _CustomProperties(path, limits)
    _stream(path, archive, part, handler, limits)
    return handler.values


def custom_properties(path: str | Path,
                      limits: ReadLimits = ReadLimits()) -> dict[str, Any]:  # noqa: B008
    """The custom document properties of an .xlsx, read cheaply; ``{}`` when the file
    cannot be read at all (its own check reports that)."""
    path = Path(path)
    try:
        with zipfile.ZipFile(path) as archive:
            members = set(archive.namelist())
            info = archive.getinfo("docProps/custom.xml") if "docProps/custom.xml" in members \
                else None
            if info is None or info.file_size > 1024 * 1024:
                return {}
            handler = _CustomProperties(path, limits)
            _stream(path, archive, "docProps/custom.xml", handler, limits)
            return handler.values
    except (SubmissionError, zipfile.BadZipFile, OSError, ValueError, EOFError,
            NotImplementedError, RuntimeError):
        return {}
