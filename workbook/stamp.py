"""Write a class's exercise once, then stamp each student's values into its bytes.

Every exercise of a class has the same sheets, styles, formulas, charts and defined
names; only cell values and the identity differ.  `ExerciseStamp` takes one exercise
as openpyxl wrote it (its bytes) together with the recording of the same build
(`workbook.recording`).  For another student, the builders run once more against a
recording workbook (no openpyxl cells, no serialisation), and `ExerciseStamp.stamp`
splices that student's values into the first exercise's sheet XML as openpyxl wrote it,
writes the charts and the document properties with openpyxl's own code, makes every
part what the archive holds with `workbook.reproducible.finished_part` (the student's
cached values in the formula cells, the chart repairs) and zips the parts as
`workbook.reproducible` does: the same bytes the direct path would write
(``tests/workbook/test_stamp.py`` compares them for several students).

A student whose workbook would differ in anything but cell values (another layout, a
cell in another style, a value of another type) gets ``None`` and is built the direct
way; so does every student when the first exercise's own cells cannot be reproduced
by splicing (``ExerciseStamp.usable`` is False, with the reason).
"""

from __future__ import annotations

import io
import re
import zipfile
from dataclasses import dataclass

from openpyxl.compat import safe_string
from openpyxl.utils.cell import get_column_letter
from openpyxl.xml.functions import tostring

from .cached import CachedValues, cached_cell, cached_form
from .recording import RecordingWorkbook, same_value
from .reproducible import (  # the zip writer and the part finishing of the direct path
    Deflated,
    _FixedTimeZip,
    clean_properties,
    deflated,
    finished_part,
    sheet_values,
    stamp_properties,
    workbook_bytes,
)

__all__ = ["ExerciseStamp"]

_CELL = re.compile(rb'<c r="([A-Z]+[0-9]+)"[^>]*?(?:/>|>(.*?)</c>)', re.DOTALL)
_NUMBER = re.compile(rb"<v>([^<]*)</v>")
_TEXT = re.compile(rb"<t(?: [^>]*)?>(.*?)</t>|<t(?: [^>]*)?/>", re.DOTALL)
_VALUE_END = b"</v></c>"
_CUSTOM = "docProps/custom.xml"
_CORE = "docProps/core.xml"


def _escape(text: str) -> bytes:
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").encode()


def _text_element(text: str) -> bytes:
    # openpyxl.xml.functions.whitespace: keep leading/trailing spaces of a non-blank text.
    stripped = text.strip()
    preserve = b' xml:space="preserve"' if stripped and stripped != text else b""
    return b"<t" + preserve + b">" + _escape(text) + b"</t>"


def _splice(element: bytes, data_type: str, value: object) -> bytes | None:
    """``element`` (one ``<c>`` as openpyxl wrote it) holding ``value`` instead."""
    if data_type == "n":
        found = _NUMBER.search(element)
        if found is None:
            return None
        return element[:found.start(1)] + safe_string(value).encode() + element[found.end(1):]
    if data_type == "s":
        found = _TEXT.search(element)
        if found is None:
            return None
        return element[:found.start()] + _text_element(str(value)) + element[found.end():]
    return None


@dataclass
class _Sheet:
    """One sheet of the first exercise: its title, its part as the archive holds it, and
    its cells."""

    title: str
    part: str
    finished: bytes
    """The part as the archive holds it (`finished_part`, the cached values in it)."""
    deflated: Deflated
    cells: dict[tuple[int, int], tuple[object, str, tuple, object]]
    """(row, column) → (value, data type, signature, cached value) as the builders wrote it."""
    addresses: dict[tuple[int, int], str]
    raw: dict[tuple[int, int], bytes]
    """(row, column) → that cell's ``<c>`` element as openpyxl wrote it."""
    spans: dict[tuple[int, int], tuple[int, int]]
    """(row, column) → the byte span of that cell's ``<c>`` element in ``finished``."""
    formulas: dict[tuple[int, int], tuple[str, bytes]]
    """(row, column) of a formula cell with a cached value → (the value's type attribute,
    its finished element up to the value's text): another value of that type is written
    by appending its text and ``</v></c>`` (`workbook.cached`)."""


def _address(key: tuple[int, int]) -> str:
    return f"{get_column_letter(key[1])}{key[0]}"


def _elements(xml: bytes) -> dict[str, tuple[int, int]]:
    return {m.group(1).decode(): m.span() for m in _CELL.finditer(xml)}


def _finished_cell(element: bytes, cached: object) -> bytes | None:
    """A cell's element as `finished_part` makes it: its cached value filled in."""
    if cached is None:
        return element
    finished = cached_cell(element.decode("utf-8"), cached)
    return None if finished is None else finished.encode("utf-8")


def _document_parts(recording: RecordingWorkbook) -> dict[str, bytes]:
    """The parts written from the recording's own openpyxl objects, as ExcelWriter
    writes them: the charts, the core and the custom document properties."""
    charts = [xml for ws in recording.worksheets for xml in ws.charts]
    parts = {f"xl/charts/chart{k}.xml": xml for k, xml in enumerate(charts, start=1)}
    stamp_properties(recording.properties)
    clean_properties(recording)
    parts[_CORE] = tostring(recording.properties.to_tree())
    if len(recording.custom_doc_props) >= 1:
        parts[_CUSTOM] = tostring(recording.custom_doc_props.to_tree())
    return parts


class ExerciseStamp:
    """One exercise's parts and recording, ready to be stamped with other students' values.

    ``workbook`` is the first exercise built into an openpyxl workbook, ``cached`` its
    cached values (`workbook.build.BuiltWorkbook.cached`), ``recording`` the same build
    into a `RecordingWorkbook`.  Holds plain data only (it is sent to worker processes).
    """

    def __init__(self, workbook, cached: CachedValues | None,
                 recording: RecordingWorkbook) -> None:
        self.usable = True
        self.reason = ""
        raw: dict[str, bytes] = {}
        data = workbook_bytes(workbook, cached=cached, raw=raw)
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            self._date_time = archive.infolist()[0].date_time
        self._names = list(raw)
        self._parts = raw  # as openpyxl wrote them, before `finished_part`
        # Every part as the first exercise's archive holds it, compressed once: a student's
        # part that is the same bytes goes in as it is.
        values = sheet_values(recording.worksheets, cached)
        finished = {name: finished_part(name, xml, values) for name, xml in raw.items()}
        self._deflated = {name: (xml, deflated(xml)) for name, xml in finished.items()}
        self._log = list(recording.log)
        self._sheets: list[_Sheet] = []
        for number, ws in enumerate(recording.worksheets, start=1):
            part = f"xl/worksheets/sheet{number}.xml"
            if part not in raw:
                self._refuse(f"no part {part} for sheet {ws.title!r}")
                return
            sheet = self._sheet(ws, part, raw[part], finished[part],
                                (cached or {}).get(ws.title, {}))
            if sheet is None:
                return
            self._sheets.append(sheet)
        for name, xml in _document_parts(recording).items():
            if self.usable and xml != self._parts.get(name):
                self._refuse(f"its part {name} is not reproduced")
        self._documents = {name for name in self._parts
                           if name.startswith("xl/charts/chart") or name in (_CORE, _CUSTOM)}

    def _refuse(self, reason: str) -> None:
        self.usable, self.reason = False, reason

    def _sheet(self, ws, part: str, raw: bytes, finished: bytes, cached) -> _Sheet | None:
        """The sheet ``ws`` of the first exercise; None (and refused) unless splicing its
        own values back into its cells gives its own bytes."""
        addresses = {key: _address(key) for key in ws.cells}
        in_raw, in_finished = _elements(raw), _elements(finished)
        if set(addresses.values()) != in_raw.keys() or in_raw.keys() != in_finished.keys():
            self._refuse(f"the cells of {part} are not the cells of {ws.title!r}")
            return None
        cells, elements, spans, formulas = {}, {}, {}, {}
        for key, cell in ws.cells.items():
            address = addresses[key]
            start, end = in_raw[address]
            element = raw[start:end]
            spans[key] = span = in_finished[address]
            value, data_type = cell.value, cell.data_type
            if value is not None and data_type in ("n", "s") \
                    and _splice(element, data_type, value) != element:
                self._refuse(f"{ws.title}!{address} is not reproduced by splicing")
                return None
            if _finished_cell(element, cached.get(address)) != finished[span[0]:span[1]]:
                self._refuse(f"{ws.title}!{address} is not reproduced with its cached value")
                return None
            cells[key] = (value, data_type, cell.signature(), cached.get(address))
            elements[key] = element
            form = cached_form(cached[address]) if cached.get(address) is not None else None
            done = finished[span[0]:span[1]]
            if form is not None and done != element and done.endswith(_VALUE_END):
                formulas[key] = (form[0], done[:done.rindex(b"<v>") + 3])
        return _Sheet(ws.title, part, finished, deflated(finished), cells, addresses, elements,
                      spans, formulas)

    def stamp(self, recording: RecordingWorkbook, cached: CachedValues | None) -> bytes | None:
        """The bytes of the workbook ``recording`` describes with the cached values
        ``cached``, or None when it differs from the first exercise in more than cell
        values, chart data and document properties."""
        if not self.usable or recording.log != self._log \
                or len(recording.worksheets) != len(self._sheets):
            return None
        parts: dict[str, bytes] = {}
        for ws, sheet in zip(recording.worksheets, self._sheets, strict=True):
            if ws.title != sheet.title or ws.cells.keys() != sheet.cells.keys():
                return None
            values = (cached or {}).get(ws.title, {})
            edits = []
            for key, cell in ws.cells.items():
                before, _, signature, before_cached = sheet.cells[key]
                if cell.signature() != signature:
                    return None
                now_cached = values.get(sheet.addresses[key])
                value = cell.value
                same = value is before or same_value(value, before)
                if same and (now_cached is before_cached or same_value(now_cached, before_cached)):
                    continue
                formula = sheet.formulas.get(key) if same else None
                form = None if formula is None or now_cached is None else cached_form(now_cached)
                if form is not None and form[0] == formula[0]:  # only the cached text changes
                    edits.append((sheet.spans[key], formula[1] + form[1].encode() + _VALUE_END))
                    continue
                element = sheet.raw[key]
                if not same:
                    element = _splice(element, cell.data_type, value)
                    if element is None:
                        return None
                element = _finished_cell(element, now_cached)
                if element is None:
                    return None
                edits.append((sheet.spans[key], element))
            if edits:
                parts[sheet.part] = _apply(sheet.finished, edits)
        documents = _document_parts(recording)
        if documents.keys() != self._documents:
            return None
        for name, xml in documents.items():
            if xml != self._parts[name]:
                parts[name] = finished_part(name, xml, {})
        out = io.BytesIO()
        with _FixedTimeZip(out, self._date_time) as archive:
            for name in self._names:
                if name in parts:
                    archive.add_finished(name, parts[name])
                else:
                    archive.add_deflated(name, self._deflated[name][1])
        return out.getvalue()


def _apply(xml: bytes, edits: list[tuple[tuple[int, int], bytes]]) -> bytes:
    pieces, at = [], 0
    for (start, end), element in sorted(edits):
        pieces += [xml[at:start], element]
        at = end
    pieces.append(xml[at:])
    return b"".join(pieces)
