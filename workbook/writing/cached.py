"""Cached values in formula cells: the value a reader sees before any recalculation.

openpyxl writes a formula cell as ``<c r="B7"><f>…</f><v/></c>``: no value.  A
spreadsheet that recalculates on open fills it in, but Excel's Protected View (the
default for a file from e-mail or the web) does not recalculate, and readers that never
calculate (pandas, openpyxl ``data_only=True``, previews, search indexes) see nothing.
`fill_cached_values` puts the value the core expects into the ``<v>`` of each such
cell of one worksheet part, with the cell type that value has (number, text ``str``,
boolean ``b``, error ``e``); the cells of an array formula other than its anchor get
their value the same way.  Cells that hold a plain value are never touched.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from itertools import compress, count
from xml.sax.saxutils import escape

__all__ = ["CachedValues", "ERROR_VALUES", "cached_cell", "cached_form", "cached_float_texts",
           "fill_cached_values", "saved_values"]

CachedValues = Mapping[str, Mapping[str, object]]
"""Sheet title → cell reference ('B7') → the value its formula gives."""

ERROR_VALUES = frozenset(("#DIV/0!", "#N/A", "#NAME?", "#NULL!", "#NUM!", "#REF!", "#VALUE!"))

_CELL = re.compile(r'<c r="([A-Z]{1,3}[0-9]+)"([^>]*?)(?:/>|>(.*?)</c>)', re.S)
_TYPE = re.compile(r'\st="[^"]*"')
_VALUE = re.compile(r"<v\s*/>$|<v>[^<]*</v>$")


def cached_form(value: object) -> tuple[str, str] | None:
    """(type attribute, ``<v>`` text) of ``value`` cached in a formula cell, or None when
    it cannot be cached."""
    if type(value) is float and math.isfinite(value) and not value.is_integer():
        return "", repr(value)  # most cached values: as the last line below makes them
    if isinstance(value, bool):
        return ' t="b"', "1" if value else "0"
    if isinstance(value, str):
        if value in ERROR_VALUES:
            return ' t="e"', value
        return ' t="str"', escape(value)
    if isinstance(value, int):
        return "", str(value)
    number = float(value)  # numpy scalars included
    if not math.isfinite(number):
        return None
    if number.is_integer() and abs(number) < 1e15:
        return "", str(int(number))  # as Excel writes a whole number: "25", not "25.0"
    return "", repr(number)  # the shortest text that reads back as the same double


def cached_float_texts(values: list[float]) -> list[bytes]:
    """The ``<v>`` text `cached_form` gives each of ``values`` (finite floats), encoded:
    their ``repr`` made at C speed, but for the whole numbers."""
    texts = list(map(repr, values))
    for k in compress(count(), map(float.is_integer, values)):
        texts[k] = cached_form(values[k])[1]
    return list(map(str.encode, texts))


def _cached(match: re.Match, value: object) -> str:
    """The ``<c>`` element ``match`` holding ``value`` cached, when it is a formula cell."""
    if value is None:
        return match.group(0)
    typed = cached_form(value)
    if typed is None:
        return match.group(0)
    kind, text = typed
    content = match.group(3)
    if content is None or not content.strip():
        formula = ""  # a member of an array formula, written as a styled empty cell
    elif "<f" in content:
        formula = _VALUE.sub("", content)
    else:
        return match.group(0)  # a plain value: not ours to change
    attributes = _TYPE.sub("", match.group(2)) + kind
    return f'<c r="{match.group(1)}"{attributes}>{formula}<v>{text}</v></c>'


def fill_cached_values(xml: str, values: Mapping[str, object]) -> str:
    """The worksheet part ``xml`` with ``values`` cached in its formula cells."""
    if not values:
        return xml
    return _CELL.sub(lambda match: _cached(match, values.get(match.group(1))), xml)


def cached_cell(element: str, value: object) -> str | None:
    """One ``<c>`` element of a worksheet part as `fill_cached_values` writes it with
    ``value`` cached (None: no cached value); None when ``element`` is not one cell."""
    match = _CELL.fullmatch(element)
    return None if match is None else _cached(match, value)


def saved_values(formulas, values) -> dict[str, dict[str, object]]:
    """The values a spreadsheet saved for the formula cells of a workbook read twice by
    openpyxl (``formulas`` as written, ``values`` with ``data_only=True``), to keep them
    cached when openpyxl writes the workbook again; cells saved without a value are left out.
    """
    from openpyxl.utils.cell import get_column_letter, range_boundaries
    from openpyxl.worksheet.formula import ArrayFormula

    cached: dict[str, dict[str, object]] = {}
    for ws in formulas.worksheets:
        if ws.title not in values.sheetnames:
            continue
        saved = values[ws.title]
        refs: list[str] = []
        for row in ws.iter_rows():
            for cell in row:
                if isinstance(cell.value, ArrayFormula):
                    low_col, low_row, high_col, high_row = range_boundaries(cell.value.ref)
                    refs.extend(f"{get_column_letter(c)}{r}" for r in range(low_row, high_row + 1)
                                for c in range(low_col, high_col + 1))
                elif cell.data_type == "f":
                    refs.append(cell.coordinate)
        found = {ref: saved[ref].value for ref in refs if saved[ref].value is not None}
        if found:
            cached[ws.title] = found
    return cached
