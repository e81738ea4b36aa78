"""Reading a submission: its saved values, its cells by defined name, its identity and data.

`open_submission_values` reads, without trusting the file, the values the spreadsheet
saved in the cells its defined names point to (`workbook.reading.cellreader`).
`named_cells` finds an answer by its defined name (``K_24`` …), so a student who
inserted rows or moved a block is still found.  `read_identity` reads the identity a
class exercise carries, and `data_fingerprint` digests its given data.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Collection, Sequence
from pathlib import Path
from typing import Any

from openpyxl.cell.cell import Cell
from openpyxl.workbook.workbook import Workbook

from .cellreader import SubmissionCells, read_named_cells

__all__ = [
    "IDENTITY_NAMES",
    "open_submission_values",
    "named_cells",
    "named_value",
    "read_identity",
    "data_fingerprint",
    "fingerprint_of",
]

IDENTITY_NAMES = ("student_id", "student_name", "variant_id", "class_seed")
"""Defined names (single cells) and custom document properties of a class exercise."""


def open_submission_values(path: Path, *, formulas: bool = False,
                           names: Collection[str] | None = None) -> SubmissionCells:
    """The saved values of the cells a submission's defined names point to.

    Checked untrusted, streamed (`workbook.reading.cellreader`): only the sheets a defined name
    points into are parsed, and of them only the cells the names cover.  The result
    answers what `named_cells`, `read_identity` and the graders ask (``sheetnames``,
    ``defined_names``, ``custom_doc_props``, ``wb[sheet][ref]``).  With ``formulas`` a
    formula cell reads as ``"="`` instead of its saved value.  With ``names`` only those
    names' cells are read at first (another name is read when it is asked for).

    Raises
    ------
    SubmissionError
        If the file is not a readable, safe .xlsx (see `workbook.reading.untrusted`), or holds
        more than an exercise can need (`workbook.errors.InputLimitError`).
    """
    return read_named_cells(path, formulas=formulas, names=names)


def named_cells(wb: Workbook, name: str) -> list[tuple[str, str, Cell]] | None:
    """The cells of a defined name, row by row: ``[(sheet, coordinate, cell), …]``.

    Workbook-scope names first, then sheet-scope ones; None if the name is absent or
    points nowhere (``#REF!``, a deleted sheet).
    """
    if isinstance(wb, SubmissionCells):
        return wb.named_cells(name)
    defined = wb.defined_names.get(name)
    if defined is None:
        for ws in wb.worksheets:
            if name in getattr(ws, "defined_names", {}):
                defined = ws.defined_names[name]
                break
    if defined is None:
        return None
    cells: list[tuple[str, str, Cell]] = []
    try:
        destinations = list(defined.destinations)
    except Exception:  # noqa: BLE001 - a malformed reference in a student's file
        return None
    for sheet, ref in destinations:
        if sheet not in wb.sheetnames:
            return None
        ws = wb[sheet]
        try:
            block = ws[ref.replace("$", "")]
        except (ValueError, KeyError, IndexError):
            return None
        if not isinstance(block, tuple):
            block = ((block,),)
        elif block and not isinstance(block[0], tuple):
            block = (block,)
        for row in block:
            for c in row:
                if hasattr(c, "coordinate"):
                    cells.append((sheet, c.coordinate, c))
    return cells or None


def named_value(wb: Workbook, name: str) -> Any:
    """The value of the first cell of a defined name; None if the name is absent."""
    cells = named_cells(wb, name)
    return cells[0][2].value if cells else None


def read_identity(wb: Workbook) -> dict[str, str]:
    """The identity a class exercise carries: named cells, else custom document properties.

    Returns only the keys found, as stripped text.  When a named cell and the document
    property disagree the cell wins and ``'property_mismatch'`` names the key.
    """
    props: dict[str, str] = {}
    for prop in getattr(wb, "custom_doc_props", None) or []:
        if getattr(prop, "name", None) in IDENTITY_NAMES and prop.value is not None:
            props[prop.name] = _as_text(prop.value)
    identity: dict[str, str] = {}
    for key in IDENTITY_NAMES:
        value = named_value(wb, key)
        text = _as_text(value) if value is not None else ""
        if text:
            identity[key] = text
            if key in props and props[key] != text:
                identity.setdefault("property_mismatch", key)
        elif key in props and props[key]:
            identity[key] = props[key]
    return identity


def _as_text(value: Any) -> str:
    if isinstance(value, float) and value.is_integer():
        value = int(value)
    return str(value).strip()


def data_fingerprint(columns: Sequence[Sequence[Any]]) -> str:
    """A digest of the given data (δ columns, sensor readings, parameters), rounded to 6 decimals; '' if unreadable."""
    rows = []
    for column in columns:
        values = []
        for value in column:
            if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
                return ""
            values.append(round(float(value), 6) + 0.0)
        rows.append(values)
    if not rows:
        return ""
    return hashlib.sha256(json.dumps(rows).encode()).hexdigest()[:16]


def fingerprint_of(wb: Workbook, names: Sequence[str]) -> str:
    """`data_fingerprint` of the columns the defined ``names`` hold; '' if one is absent."""
    columns = []
    for name in names:
        cells = named_cells(wb, name)
        if cells is None:
            return ""
        columns.append([c.value for _, _, c in cells])
    return data_fingerprint(columns)
