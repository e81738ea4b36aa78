"""Write a class's exercise once, then stamp each student's values into its bytes.

Every exercise of a class has the same sheets, styles, formulas, charts and defined
names; only cell values and the identity differ.  `ExerciseStamp` takes one exercise
as openpyxl wrote it (its bytes) together with the recording of the same build
(`workbook.writing.recording`).  For another student, the builders run once more against a
recording workbook (no openpyxl cells, no serialisation), and `ExerciseStamp.stamp`
splices each cell whose value or cached value differs from the first exercise's into
the first exercise's sheet parts as the archive holds them: the cell's element as
openpyxl wrote it, with the student's value, made what
`workbook.writing.reproducible.finished_part` makes it (`workbook.writing.cached.cached_cell`; a cached
value of the same type only changes its text).  The charts come from the recording
(`workbook.writing.recording`), the document properties are written with openpyxl's own code and
finished the same way, and the parts are zipped as `workbook.writing.reproducible` does, a part
no student changes with the first exercise's compressed bytes: the same bytes the direct
path would write (``tests/workbook/test_stamp.py`` compares them for several students).

A student whose workbook would differ in anything but cell values (another layout, a
cell in another style, a value of another type) gets ``None`` and is built the direct
way; so does every student when the first exercise's own cells cannot be reproduced
by splicing (``ExerciseStamp.usable`` is False, with the reason).
"""

from __future__ import annotations

import io
import re
import zipfile
from copy import copy
from dataclasses import dataclass
from itertools import compress, count
from math import isfinite
from operator import attrgetter, is_not
from typing import NamedTuple

from openpyxl.compat import safe_string
from openpyxl.packaging.custom import CustomPropertyList, StringProperty
from openpyxl.utils.cell import get_column_letter
from openpyxl.xml.functions import tostring

from .cached import CachedValues, cached_cell, cached_float_texts, cached_form
from .recording import RecordingWorkbook, fingerprint, same_value
from .reproducible import (  # the zip writer and the part finishing of the direct path
    _FixedTimeZip,
    clean_properties,
    deflated,
    finished_part,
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


def _opened(text: str) -> bytes:
    """The end of the start tag of an element holding ``text``, and ``text``: openpyxl's
    ``whitespace`` keeps the leading and trailing spaces of a non-blank text."""
    stripped = text.strip()
    return (b' xml:space="preserve">' if stripped and stripped != text else b">") + _escape(text)


def _text_element(text: str) -> bytes:
    return b"<t" + _opened(text) + b"</t>"


def _value_span(element: bytes, data_type: str) -> tuple[int, int] | None:
    """Where ``element`` (one ``<c>`` as openpyxl wrote it) holds its plain value's text."""
    if data_type == "n":
        found = _NUMBER.search(element)
        return None if found is None else found.span(1)
    if data_type == "s":
        found = _TEXT.search(element)
        return None if found is None else found.span()
    return None


def _value_text(data_type: str, value: object) -> bytes:
    """What `_value_span` of an element holding ``value`` holds."""
    return safe_string(value).encode() if data_type == "n" else _text_element(str(value))


def _splice(element: bytes, data_type: str, value: object) -> bytes | None:
    """``element`` (one ``<c>`` as openpyxl wrote it) holding ``value`` instead."""
    span = _value_span(element, data_type)
    if span is None:
        return None
    return element[:span[0]] + _value_text(data_type, value) + element[span[1]:]


class _Cell(NamedTuple):
    """One cell of the first exercise, as the builders wrote it and as its part holds it."""

    value: object
    cached: object
    """Its formula's cached value, or None."""
    address: str
    raw: bytes
    """Its ``<c>`` element as openpyxl wrote it."""
    first: int
    """The position of its element's first piece in `_Sheet.pieces`."""
    size: int
    """How many pieces its element is cut into."""
    slot: int | None
    """The piece that holds its value's text (a number's ``<v>`` text, a text's ``<t>``
    element) or, for a formula cell, its cached value's ``<v>`` text; None when the
    element is one piece."""
    cached_type: str | None
    """For a formula cell whose slot holds its cached value, that value's type attribute
    (`workbook.writing.cached.cached_form`): a value of that type only changes the slot."""


@dataclass
class _Sheet:
    """One sheet of the first exercise: its title, its part as the archive holds it, and
    its cells, in the order the builders made them."""

    title: str
    part: str
    pieces: list[bytes]
    """The part as the archive holds it (`finished_part`, the cached values in it), cut
    at its cells' elements and slots (`_Cell`): its bytes are the pieces joined."""
    keys: list[tuple[int, int]]
    cells: list[_Cell]
    looks: list[tuple]
    """`_LOOK` of each cell: its signature but for the other attributes set on it (only
    that there are some)."""
    extras: dict[int, tuple]
    """Position → `CellRecord.signature` of each cell with another attribute set (an
    alignment)."""
    values: list
    cached: dict[str, object]
    """Address → its formula's cached value."""
    index: dict[str, int]
    """Address → the cell's position in `cells`."""


_LOOK = attrgetter("_look")
_VALUE = attrgetter("_value")
def _written_alike(a: object, b: object) -> bool:
    """Whether two cell values are equal and written alike (1 and 1.0, 0.0 and -0.0 are
    not; `same_value`)."""
    return a == b and type(a) is type(b) and (type(a) is str or same_value(a, b))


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


def _slot(element: bytes, done: bytes, at: int, value: object, data_type: str,
          cached: object) -> tuple[tuple[int, int] | None, str | None]:
    """The span, in a finished part where the cell's finished element ``done`` starts at
    ``at``, of the text another value of the cell changes alone, and the type attribute
    of the cached value there (None for a plain value); (None, None) when there is none."""
    if cached is not None:
        form = cached_form(cached)
        if form is None or done == element or not done.endswith(_VALUE_END):
            return None, None
        return (at + done.rindex(b"<v>") + 3, at + len(done) - len(_VALUE_END)), form[0]
    span = None if value is None else _value_span(done, data_type)
    return (None if span is None else (at + span[0], at + span[1])), None


def _cut(xml: bytes, elements: list[tuple[int, int]], slots: list[tuple[int, int] | None]):
    """``xml`` cut into pieces: between the ``elements``, each element alone, or in three
    around its slot; with (first piece, number of pieces, slot piece) of each element."""
    pieces: list[bytes] = []
    cut: list[tuple[int, int, int | None]] = [(0, 0, None)] * len(elements)
    at = 0
    for i in sorted(range(len(elements)), key=elements.__getitem__):
        (start, end), slot = elements[i], slots[i]
        pieces.append(xml[at:start])
        first = len(pieces)
        if slot is None:
            pieces.append(xml[start:end])
        else:
            pieces += [xml[start:slot[0]], xml[slot[0]:slot[1]], xml[slot[1]:end]]
        cut[i] = (first, len(pieces) - first, None if slot is None else first + 1)
        at = end
    pieces.append(xml[at:])
    return pieces, cut


def _property_items(recording: RecordingWorkbook, name: str) -> list:
    """The objects the part ``name`` (core or custom properties) is written from."""
    return [recording.properties] if name == _CORE else list(recording.custom_doc_props.props)


def _written_property_part(name: str, items: list) -> bytes:
    if name == _CORE:
        return tostring(items[0].to_tree())
    properties = CustomPropertyList()
    properties.props = items
    return tostring(properties.to_tree())


def _is_text(name: str, item: object, field: str) -> bool:
    """Whether the part ``name`` writes ``item.field`` as an element's text: every field of
    the core properties, the value of a custom text property (its name is an attribute)."""
    return name == _CORE or field == "value" and type(item) is StringProperty


def _texts(name: str, items: list) -> tuple[tuple, list[str]]:
    """The shape of ``items`` (their types and fields, the texts left out) and their texts."""
    shape, texts = [], []
    for item in items:
        fields = []
        for field, value in vars(item).items():
            if type(value) is str and value and _is_text(name, item, field):
                texts.append(value)
                fields.append(field)
            else:
                fields.append((field, fingerprint(value)))
        shape.append((type(item), tuple(fields)))
    return tuple(shape), texts


_MARK = "\ue000%d\ue001"
_MARKS = re.compile(_MARK.replace("%d", "([0-9]+)").encode())


class _PropertyPart:
    """A document properties part as the first exercise's bytes with a slot for each of
    its texts: the part of another student's properties that differ in their texts alone
    is those bytes with these texts, written as openpyxl and the XML writer write an
    element's text (`_opened`; `clean_properties` has made them characters XML can carry)."""

    def __init__(self, name: str, items: list) -> None:
        self.name = name
        self.shape, texts = _texts(name, items)
        marked = [copy(item) for item in items]
        count = 0
        for item in marked:
            for field, value in vars(item).items():
                if type(value) is str and value and _is_text(name, item, field):
                    setattr(item, field, _MARK % count)
                    count += 1
        pieces = _MARKS.split(_written_property_part(name, marked))
        # Each text follows its element's start tag, whose ">" goes with it (`_opened`).
        self.fixed = [piece[:-1] for piece in pieces[:-1:2]] + pieces[-1:]
        self.order = [int(k) for k in pieces[1::2]]
        self.usable = all(piece.endswith(b">") for piece in pieces[:-1:2]) \
            and sorted(self.order) == list(range(count)) \
            and self.written(items) == _written_property_part(name, items)

    def written(self, items: list) -> bytes | None:
        """The part of ``items``; None when they differ from the first's in more than texts."""
        shape, texts = _texts(self.name, items)
        if shape != self.shape:
            return None
        pieces = [self.fixed[0]]
        for k, fixed in zip(self.order, self.fixed[1:], strict=True):
            pieces += [_opened(texts[k]), fixed]
        return b"".join(pieces)


def _document_parts(recording: RecordingWorkbook,
                    templates: dict[str, _PropertyPart] | None = None) -> dict[str, bytes]:
    """The parts written from the recording's own openpyxl objects, as ExcelWriter
    writes them: the charts, the core and the custom document properties (from the
    ``templates`` when their properties differ in texts alone)."""
    charts = [xml for ws in recording.worksheets for xml in ws.charts]
    parts = {f"xl/charts/chart{k}.xml": xml for k, xml in enumerate(charts, start=1)}
    stamp_properties(recording.properties)
    clean_properties(recording)
    names = [_CORE, _CUSTOM] if len(recording.custom_doc_props) >= 1 else [_CORE]
    for name in names:
        items = _property_items(recording, name)
        template = (templates or {}).get(name)
        written = None if template is None else template.written(items)
        parts[name] = _written_property_part(name, items) if written is None else written
    return parts


class ExerciseStamp:
    """One exercise's parts and recording, ready to be stamped with other students' values.

    ``workbook`` is the first exercise built into an openpyxl workbook, ``cached`` its
    cached values (`workbook.writing.build.BuiltWorkbook.cached`), ``recording`` the same build
    into a `RecordingWorkbook`.  Holds plain data only (it is sent to worker processes).
    """

    def __init__(self, workbook, cached: CachedValues | None,
                 recording: RecordingWorkbook) -> None:
        self.usable = True
        self.reason = ""
        raw: dict[str, bytes] = {}
        finished: dict[str, bytes] = {}
        data = workbook_bytes(workbook, cached=cached, raw=raw, finished=finished)
        with zipfile.ZipFile(io.BytesIO(data)) as archive:
            self._date_time = archive.infolist()[0].date_time
        self._names = list(raw)
        self._parts = raw  # as openpyxl wrote them, before `finished_part`
        # Every part as the first exercise's archive holds it, compressed once: a student's
        # part that is the same bytes goes in as it is.
        self._deflated = {name: deflated(xml) for name, xml in finished.items()}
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
        templates = (_PropertyPart(name, _property_items(recording, name))
                     for name in (_CORE, _CUSTOM) if name in self._parts)
        self._templates = {template.name: template for template in templates if template.usable}
        self._documents = {name for name in self._parts
                           if name.startswith("xl/charts/chart") or name in (_CORE, _CUSTOM)}

    def _refuse(self, reason: str) -> None:
        self.usable, self.reason = False, reason

    def _sheet(self, ws, part: str, raw: bytes, finished: bytes, cached) -> _Sheet | None:
        """The sheet ``ws`` of the first exercise; None (and refused) unless splicing its
        own values back into its cells gives its own bytes."""
        addresses = [_address(key) for key in ws.cells]
        in_raw, in_finished = _elements(raw), _elements(finished)
        if set(addresses) != in_raw.keys() or in_raw.keys() != in_finished.keys():
            self._refuse(f"the cells of {part} are not the cells of {ws.title!r}")
            return None
        records = list(ws.cells.values())
        slots = []  # each cell's slot, as a span in the finished part, and its cached type
        for address, cell in zip(addresses, records, strict=True):
            start, end = in_raw[address]
            element = raw[start:end]
            span = in_finished[address]
            done = finished[span[0]:span[1]]
            value, data_type, own_cached = cell.value, cell.data_type, cached.get(address)
            if value is not None and data_type in ("n", "s") \
                    and _splice(element, data_type, value) != element:
                self._refuse(f"{ws.title}!{address} is not reproduced by splicing")
                return None
            if _finished_cell(element, own_cached) != done:
                self._refuse(f"{ws.title}!{address} is not reproduced with its cached value")
                return None
            slots.append(_slot(element, done, span[0], value, data_type, own_cached))
        pieces, cut = _cut(finished, [in_finished[address] for address in addresses],
                           [slot for slot, _ in slots])
        cells = [_Cell(cell.value, cached.get(address), address, raw[slice(*in_raw[address])],
                       first, size, slot, cached_type)
                 for address, cell, (first, size, slot), (_, cached_type)
                 in zip(addresses, records, cut, slots, strict=True)]
        return _Sheet(ws.title, part, pieces, list(ws.cells), cells, list(map(_LOOK, records)),
                      {i: record.signature() for i, record in enumerate(records)
                       if record._extras is not None},  # noqa: SLF001
                      list(map(_VALUE, records)),
                      {cell.address: cell.cached for cell in cells if cell.cached is not None},
                      {cell.address: i for i, cell in enumerate(cells)})

    def stamp(self, recording: RecordingWorkbook, cached: CachedValues | None) -> bytes | None:
        """The bytes of the workbook ``recording`` describes with the cached values
        ``cached``, or None when it differs from the first exercise in more than cell
        values, chart data and document properties."""
        if not self.usable or recording.log != self._log \
                or len(recording.worksheets) != len(self._sheets):
            return None
        parts: dict[str, bytes] = {}
        for ws, sheet in zip(recording.worksheets, self._sheets, strict=True):
            records = ws.cells.values()
            if ws.title != sheet.title or list(ws.cells) != sheet.keys:
                return None
            # The cells' signatures compared at C speed, but for their data type when empty
            # (then a cell's value turning empty or filled is refused below) and for the few
            # cells with another attribute set (their looks say so), compared exactly.
            if list(map(_LOOK, records)) != sheet.looks:
                return None
            if sheet.extras:
                cell_records = list(records)
                if any(cell_records[i].signature() != signature
                       for i, signature in sheet.extras.items()):
                    return None
            values = (cached or {}).get(ws.title) or {}
            before_cached = sheet.cached
            now_values = list(map(_VALUE, records))
            # The cells whose value may differ: not the same object and not equal, or equal
            # but perhaps not written alike (1 and 1.0, 0.0 and -0.0; `same_value`).
            before_values = sheet.values
            changed = {i for i in compress(count(), map(is_not, now_values, before_values))
                       if not _written_alike(now_values[i], before_values[i])}
            index, cells = sheet.index, sheet.cells
            pieces = sheet.pieces.copy()
            # A formula cell whose cached value alone changed, to one of the same type, gets
            # its new text in its slot (most are floats, written together); any other change
            # rewrites the cell's element.
            edited = False
            float_slots, floats = [], []
            for now, before, i in zip(values.values(), map(before_cached.get, values),
                                      map(index.get, values), strict=True):
                if now is before or i is None or i in changed \
                        or now == before and same_value(now, before):
                    continue
                cell = cells[i]
                if type(now) is float and cell.cached_type == "" and isfinite(now):
                    float_slots.append(cell.slot)
                    floats.append(now)
                    continue
                form = None if cell.cached_type is None or now is None else cached_form(now)
                if form is not None and form[0] == cell.cached_type:
                    pieces[cell.slot] = form[1].encode()
                    edited = True
                else:
                    changed.add(i)
            for slot, text in zip(float_slots, cached_float_texts(floats), strict=True):
                pieces[slot] = text
            for address in before_cached.keys() - values.keys():
                if address in index:
                    changed.add(index[address])
            for i in changed:
                before, before_cached_value, address, raw, first, size, slot, _ = cells[i]
                now_cached = values.get(address)
                value = now_values[i]
                same = value is before or same_value(value, before)
                if same and (now_cached is before_cached_value
                             or same_value(now_cached, before_cached_value)):
                    continue
                if (value is None) != (before is None):
                    return None  # the signature's data type, which an empty cell has not
                edited = True
                data_type = sheet.looks[i][0]
                if slot is not None and before_cached_value is None and now_cached is None:
                    pieces[slot] = _value_text(data_type, value)  # a plain value's slot
                    continue
                element = raw if same else _splice(raw, data_type, value)
                element = None if element is None else _finished_cell(element, now_cached)
                if element is None:
                    return None
                pieces[first:first + size] = [element] + [b""] * (size - 1)
            if edited or floats:
                parts[sheet.part] = b"".join(pieces)
        documents = _document_parts(recording, self._templates)
        if documents.keys() != self._documents:
            return None
        for name, xml in documents.items():
            if xml != self._parts[name]:
                parts[name] = finished_part(name, xml, {})
        out = io.BytesIO()
        with _FixedTimeZip(out, self._date_time) as archive:
            for name in self._names:
                part = parts.get(name)
                archive.add_deflated(name, self._deflated[name] if part is None else deflated(part))
        return out.getvalue()
