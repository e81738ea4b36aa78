"""A stand-in for an openpyxl workbook that records what the sheet builders write.

`build_workbook(..., record=True)` runs the very same builders against a
`RecordingWorkbook`: cells become `CellRecord` objects (value, type, style), charts are
kept as the XML of their parts (their series' points as `PendingPoints`, written as
text; a chart `workbook.writing.sheets.charts` has already made from a skeleton arrives as a
`RecordedChart`), the document properties are real openpyxl objects, and
every other call or assignment on the workbook or a sheet (row heights, merges, defined
names, print setup, …) goes to a log of ``(path, fingerprint)`` pairs.  Nothing else is
serialised, which is what makes it cheap.

Two recordings with the same log and the same cells (in the same styles) describe two
workbooks that differ only in cell values, chart parts and document properties;
`workbook.writing.stamp` writes the second from the first one's bytes.  A fingerprint is exact
for plain values and for openpyxl objects (their ``repr`` lists every attribute);
anything else is fingerprinted by its ``repr`` unless that holds a memory address, then
by its type.
"""

from __future__ import annotations

import math
import re
from array import array
from collections.abc import Iterator
from functools import lru_cache

from openpyxl.chart.data_source import NumData
from openpyxl.compat import safe_string
from openpyxl.compat.numbers import NUMERIC_TYPES
from openpyxl.packaging.core import DocumentProperties
from openpyxl.packaging.custom import CustomPropertyList
from openpyxl.utils.cell import coordinate_to_tuple
from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.xml.functions import tostring

__all__ = ["CellRecord", "PendingPoints", "RecordedChart", "RecordingWorkbook", "RecordingWorksheet",
           "chart_skeleton", "data_type_of", "fingerprint", "same_value"]

_PLAIN = (bool, str, type(None), *NUMERIC_TYPES)
cell_coordinates = lru_cache(maxsize=1 << 16)(coordinate_to_tuple)
"""'B7' → (7, 2), remembered: the builders address the same cells for every student
(the layout and the recording share it)."""


def fingerprint(value: object) -> str:
    """A text that is equal for two values exactly when they write the same XML."""
    if isinstance(value, _PLAIN):
        return repr(value)
    if isinstance(value, list | tuple):
        return "[" + ",".join(fingerprint(v) for v in value) + "]"
    if isinstance(value, _Probe):
        return object.__getattribute__(value, "_path")
    if isinstance(value, ArrayFormula):
        return f"ArrayFormula({value.ref!r},{value.text!r})"
    text = repr(value)
    return type(value).__name__ if " at 0x" in text else text


def same_value(a: object, b: object) -> bool:
    """Whether two cell values write the same XML."""
    if type(a) is not type(b):
        return False
    if isinstance(a, float):  # 0.0 == -0.0, but openpyxl writes "0" and "-0"
        return a == b and (a != 0.0 or math.copysign(1.0, a) == math.copysign(1.0, b))
    if isinstance(a, _PLAIN):
        return a == b
    return fingerprint(a) == fingerprint(b)


class _Probe:
    """Absorbs any attribute read, item access, call or assignment, and logs the writes."""

    def __init__(self, log: list, path: str) -> None:
        object.__setattr__(self, "_log", log)
        object.__setattr__(self, "_path", path)

    def _child(self, suffix: str) -> _Probe:
        return _Probe(object.__getattribute__(self, "_log"),
                      object.__getattribute__(self, "_path") + suffix)

    def __getattr__(self, name: str) -> _Probe:
        return self._child("." + name)

    def __setattr__(self, name: str, value: object) -> None:
        path = object.__getattribute__(self, "_path")
        object.__getattribute__(self, "_log").append((f"{path}.{name}=", fingerprint(value)))

    def __getitem__(self, key: object) -> _Probe:
        return self._child(f"[{fingerprint(key)}]")

    def __setitem__(self, key: object, value: object) -> None:
        path = object.__getattribute__(self, "_path")
        object.__getattribute__(self, "_log").append(
            (f"{path}[{fingerprint(key)}]=", fingerprint(value)))

    def __call__(self, *args: object, **kwargs: object) -> _Probe:
        path = object.__getattribute__(self, "_path")
        call = fingerprint([*args, *sorted(kwargs.items())])
        object.__getattribute__(self, "_log").append((f"{path}()", call))
        return self._child("()")

    def __iter__(self) -> Iterator:
        return iter(())

    def __len__(self) -> int:
        return 0

    def __bool__(self) -> bool:
        return True


def data_type_of(value: object) -> str:
    """The data type openpyxl gives a cell for ``value`` (``Cell._bind_value``)."""
    kind = type(value)  # the common types first
    if kind is float or kind is int or value is None:
        return "n"
    if kind is str:
        return "f" if value.startswith("=") and len(value) > 1 else "s"
    return _data_type(value)


def _data_type(value: object) -> str:
    if value is None or isinstance(value, NUMERIC_TYPES) and not isinstance(value, bool):
        return "n"
    if isinstance(value, bool):
        return "b"
    if isinstance(value, ArrayFormula):
        return "f"
    if isinstance(value, str):
        return "f" if value.startswith("=") and len(value) > 1 else "s"
    return "?"


def _look_field(position: int, name: str) -> property:
    """One field of a record's look (`CellRecord`), read and set in that tuple."""

    def get(record: CellRecord) -> object:
        return record._look[position]  # noqa: SLF001

    def put(record: CellRecord, value: object) -> None:
        look = record._look  # noqa: SLF001
        record._look = (*look[:position], value, *look[position + 1:])  # noqa: SLF001

    return property(get, put, doc=f"The cell's {name}, kept in its look.")


def _other_attribute(name: str) -> property:
    """A cell attribute a record keeps in its ``_extras`` once set; until then it reads
    as a real cell in the record's named style and number format reads it."""

    def get(record: CellRecord) -> object:
        extras = record._extras  # noqa: SLF001
        if extras is not None and name in extras:
            return extras[name]
        return getattr(RecordingWorkbook.style_probe(record.style, record.number_format), name)

    def put(record: CellRecord, value: object) -> None:
        if record._extras is None:  # noqa: SLF001
            record._extras = {}  # noqa: SLF001
            record._look += _WITH_EXTRAS  # noqa: SLF001
        record._extras[name] = value  # noqa: SLF001

    return property(get, put)


class CellRecord:
    """One cell as the builders wrote it: value, data type, style, number format, and any
    other attribute set on it (an alignment)."""

    # A record refers to no workbook or sheet: a recording holds no reference cycle, so it
    # is freed as soon as it is no longer used, without the cyclic garbage collector.
    # Its data type, style, number format and quote prefix are one tuple, its look: two
    # recordings' cells are compared look by look (`workbook.writing.stamp`).  The other
    # attributes a cell has (`_OTHER`) go to ``_extras``, None while none is set; once one
    # is, the look ends with `_WITH_EXTRAS`.  A record has no ``__dict__``: an attribute a
    # cell has not is neither set nor read by mistake.
    __slots__ = ("_value", "_look", "_extras")

    def __init__(self, value: object = None, data_type: str = "n", style: str = "Normal",
                 number_format: str = "General", quote_prefix: bool = False) -> None:
        self._value = value
        self._look = (data_type, style, number_format, quote_prefix)
        self._extras = None

    @property
    def value(self) -> object:
        return self._value

    @value.setter
    def value(self, value: object) -> None:
        self._value = value
        self._look = (data_type_of(value), *self._look[1:])

    data_type = _look_field(0, "data_type")
    style = _look_field(1, "style")
    number_format = _look_field(2, "number_format")
    quotePrefix = _look_field(3, "quotePrefix")

    @property
    def _style(self) -> tuple:
        return (*self._look[1:4], self._extra())

    @_style.setter
    def _style(self, style: tuple) -> None:
        name, number_format, quote, extra = style
        look = self._look
        self._look = (look[0], name, number_format, quote, *look[4:])
        for attribute, value in extra:
            setattr(self, attribute, value)

    def _extra(self) -> tuple:
        return () if self._extras is None else tuple(sorted(self._extras.items()))

    def signature(self) -> tuple:
        """What the cell looks like apart from its value."""
        data_type, style, number_format, quote = self._look[:4]
        kind = data_type if self._value is not None else ""
        return (kind, style, number_format, quote,
                tuple((k, fingerprint(v)) for k, v in self._extra()))


_WITH_EXTRAS = ("other attributes",)
"""What ends the look of a record with another attribute set (`CellRecord`)."""
_OTHER = ("alignment", "border", "comment", "fill", "font", "hyperlink", "pivotButton",
          "protection")
"""The attributes of an openpyxl cell besides its value, data type, named style, number
format and quote prefix."""
for _name in _OTHER:
    setattr(CellRecord, _name, _other_attribute(_name))


_REPLAYS: dict[tuple, tuple] = {}
"""(sheet path, setup, arguments) → what `RecordingWorksheet.replay` logged for them."""
_MAX_REPLAYS = 1024


class RecordingWorksheet(_Probe):
    """A worksheet whose cells are `CellRecord` objects and whose other calls are logged."""

    def __init__(self, book: RecordingWorkbook, title: str) -> None:
        super().__init__(book.log, f"sheet{len(book.worksheets)}")
        object.__setattr__(self, "title", title)  # a plain attribute: read for every cell
        object.__setattr__(self, "cells", {})
        object.__setattr__(self, "charts", [])

    def __setattr__(self, name: str, value: object) -> None:
        if name == "title":
            object.__setattr__(self, "title", value)
        else:
            super().__setattr__(name, value)

    @property
    def max_row(self) -> int:
        return max((row for row, _ in self.cells), default=1)

    def cell(self, row: int, column: int) -> CellRecord:
        record = self.cells.get((row, column))
        if record is None:
            record = self.cells[(row, column)] = CellRecord()
        return record

    def __getitem__(self, ref: str) -> CellRecord:
        return self.cell(*cell_coordinates(ref))

    def __setitem__(self, ref: str, value: object) -> None:
        self[ref].value = value

    def replay(self, setup, *args) -> None:
        """``setup(self, *args)``, for a ``setup`` that only sets the sheet's attributes
        (print setup, column widths), so that what it logs follows from the sheet's
        place and ``args`` alone: logged once, then repeated from memory."""
        log = object.__getattribute__(self, "_log")
        key = (object.__getattribute__(self, "_path"), setup, args)
        entries = _REPLAYS.get(key)
        if entries is not None:
            log.extend(entries)
            return
        start = len(log)
        setup(self, *args)
        if len(_REPLAYS) >= _MAX_REPLAYS:
            _REPLAYS.clear()
        _REPLAYS[key] = tuple(log[start:])

    def record_merge(self, ref: str) -> None:
        """``ws.merged_cells.add(CellRange(ref))``, logged."""
        path = object.__getattribute__(self, "_path")
        object.__getattribute__(self, "_log").append((f"{path}.merge", ref))

    def add_chart(self, chart, anchor: str) -> None:
        """Keep the chart as its part's XML, written as openpyxl's ExcelWriter writes it
        (``chart`` an openpyxl chart or a `RecordedChart`)."""
        path = object.__getattribute__(self, "_path")
        object.__getattribute__(self, "_log").append((f"{path}.add_chart()", fingerprint(anchor)))
        xml = chart.xml() if isinstance(chart, RecordedChart) else _chart_xml(chart)
        if xml is None:
            raise ValueError("a recorded chart's caches are not its skeleton's")
        self.charts.append(xml)


class PendingPoints(NumData):
    """A chart series' point cache in a recording: an empty ``numCache`` whose points
    `RecordingWorksheet.add_chart` writes as text into the chart's XML, as openpyxl would
    write them (``<pt idx="0"><v>1.5</v></pt>``, the value as ``safe_string``), instead
    of one openpyxl object per point.  Finite values only."""

    # openpyxl's metaclass derives these from the class's own descriptors: a subclass has none.
    __attrs__ = NumData.__attrs__
    __nested__ = NumData.__nested__
    __elements__ = NumData.__elements__

    def __init__(self, values: list[float]) -> None:
        # What NumData's __init__ stores for these, without its descriptors' checks.
        vars(self).update(formatCode="General", ptCount=len(values), pt=[])
        self.values = values
        if set(map(type, values)) <= {float} and all(map(math.isfinite, values)):
            # Keyed on the bits, not on equality, which makes -0.0 ("-0") of 0.0 ("0").
            self.points = _float_points(array("d", values).tobytes())
        else:
            self.points = "".join(f'<pt idx="{i}"><v>{safe_string(v)}</v></pt>'
                                  for i, v in enumerate(values)).encode()


_FLOAT_POINT = '<pt idx="%d"><v>%.16g</v></pt>'.__mod__
"""A point of (index, finite float), its value as ``safe_string`` writes it."""


@lru_cache(maxsize=256)  # the series of headings ψ are the same for many students
def _float_points(packed: bytes) -> bytes:
    return "".join(map(_FLOAT_POINT, enumerate(array("d", packed)))).encode()


_END_OF_CACHE = re.compile(rb"</(?:[A-Za-z0-9_]+:)?numCache>")
_CACHED_DATA = ("cat", "val", "xVal", "yVal", "bubbleSize")
"""A series' data that can hold a point cache, in the order openpyxl writes them."""


def _caches(chart) -> list[NumData]:
    """The point caches of the chart's series, in the order its XML holds them."""
    caches = []
    for series in chart.series:
        for data in _CACHED_DATA:
            cache = getattr(getattr(getattr(series, data, None), "numRef", None), "numCache", None)
            if cache is not None:
                caches.append(cache)
    return caches


def _with_points(xml: bytes, pending: list[PendingPoints]) -> bytes | None:
    """``xml``, a chart part with empty point caches, holding ``pending``'s points; None
    when its caches are not these."""
    ends = list(_END_OF_CACHE.finditer(xml))
    if len(ends) != len(pending):
        return None
    pieces, at = [], 0
    for cache, end in zip(pending, ends, strict=True):
        pieces += [xml[at:end.start()], cache.points]
        at = end.start()
    pieces.append(xml[at:])
    return b"".join(pieces)


def _chart_xml(chart) -> bytes:
    """The chart's part as openpyxl's ExcelWriter writes it, its pending caches' points
    written as text (as openpyxl's own objects when the chart holds other caches too)."""
    caches = _caches(chart)
    pending = [cache for cache in caches if isinstance(cache, PendingPoints)]
    if pending and len(pending) == len(caches):
        filled = _with_points(tostring(chart._write()), pending)  # noqa: SLF001
        if filled is not None:
            return filled
    for series in chart.series:
        for data in _CACHED_DATA:
            ref = getattr(getattr(series, data, None), "numRef", None)
            if isinstance(getattr(ref, "numCache", None), PendingPoints):
                ref.numCache = number_points(ref.numCache.values)
    return tostring(chart._write())  # noqa: SLF001


class RecordedChart:
    """A chart of a recording already as its part: ``skeleton``, the chart's XML with empty
    point caches (the same for every student whose chart has the same inputs), and the
    student's ``caches``, in the order of the XML."""

    def __init__(self, skeleton: bytes, caches: list[PendingPoints]) -> None:
        self.skeleton = skeleton
        self.caches = caches

    def xml(self) -> bytes | None:
        return _with_points(self.skeleton, self.caches)


def chart_skeleton(chart, caches: list[PendingPoints]) -> RecordedChart | None:
    """``chart`` as a `RecordedChart` whose caches are ``caches`` (every cache of the chart,
    in the order of its series), or None when they are not."""
    own = _caches(chart)
    if not caches or len(own) != len(caches) \
            or any(a is not b for a, b in zip(own, caches, strict=True)) \
            or not all(isinstance(cache, PendingPoints) for cache in caches):
        return None
    recorded = RecordedChart(tostring(chart._write()), caches)  # noqa: SLF001
    return recorded if recorded.xml() is not None else None


def number_points(values) -> NumData:
    """A chart series' point cache of ``values`` as openpyxl objects (each point's text
    its ``repr``, as `PendingPoints` writes it)."""
    from openpyxl.chart.data_source import NumVal

    return NumData(formatCode="General", ptCount=len(values),
                   pt=[NumVal(idx=i, v=repr(v)) for i, v in enumerate(values)])


class RecordingWorkbook(_Probe):
    """The workbook `build_workbook(record=True)` builds: sheets of records and a log."""

    def __init__(self) -> None:
        super().__init__([], "wb")
        object.__setattr__(self, "worksheets", [])
        object.__setattr__(self, "properties", DocumentProperties())
        object.__setattr__(self, "custom_doc_props", CustomPropertyList())
        self.worksheets.append(RecordingWorksheet(self, "Sheet"))

    @property
    def log(self) -> list:
        return object.__getattribute__(self, "_log")

    def __getitem__(self, title: str) -> RecordingWorksheet:
        for sheet in self.worksheets:
            if sheet.title == title:
                return sheet
        raise KeyError(title)

    def record_name(self, name: str, attr_text: str) -> None:
        """``defined_names[name] = DefinedName(name, attr_text=attr_text)``, logged."""
        self.log.append(("wb.defined_names", f"{name}={attr_text}"))

    def create_sheet(self, title: str) -> RecordingWorksheet:
        sheet = RecordingWorksheet(self, title)
        self.worksheets.append(sheet)
        return sheet

    @staticmethod
    def style_probe(style: str, number_format: str):
        """A real openpyxl cell in ``style`` and ``number_format`` (one per pair, shared by
        every recording of the process; only read)."""
        key = (style, number_format)
        if key not in _STYLE_PROBES:
            from openpyxl import Workbook

            from . import styles

            if not _STYLE_PROBES:
                _STYLE_PROBES["workbook"] = Workbook()
                styles.register_styles(_STYLE_PROBES["workbook"])
            cell = _STYLE_PROBES["workbook"].active.cell(row=len(_STYLE_PROBES), column=1)
            cell.style = style
            cell.number_format = number_format
            _STYLE_PROBES[key] = cell
        return _STYLE_PROBES[key]


_STYLE_PROBES: dict = {}
