"""Write untrusted text (roster names, template labels, submission text) as text cells.

openpyxl infers a cell's type from the value: a string starting with ``=`` becomes
a formula and a string equal to an error code (``#N/A``, ``#DIV/0!``) an error value.
A student called ``=HYPERLINK("http://evil", "click")`` must appear as that text, so
:func:`write_text` sets the value and then forces the string type. Cells whose
text a spreadsheet would read as a formula when re-entered (leading ``= + - @``)
also get Excel's *quote prefix* style, so editing the cell (F2, Enter) keeps it text.
"""

from __future__ import annotations

import re
from functools import lru_cache

from openpyxl.cell.cell import Cell

__all__ = ["MAX_CELL_CHARS", "FORMULA_TRIGGERS", "clean_text", "text_cell", "write_text",
           "is_text_cell"]

MAX_CELL_CHARS = 32_767  # Excel's limit on the characters in one cell
FORMULA_TRIGGERS = ("=", "+", "-", "@")
# Characters XML 1.0 cannot carry (C0 controls but tab/LF/CR, U+FFFE/U+FFFF) and lone
# surrogates (not encodable in UTF-8): openpyxl refuses or writes a corrupt file.
_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff\ud800-\udfff]")
_REPLACEMENT = "\ufffd"


def clean_text(text: str) -> str:
    """The text as a cell can hold it: characters XML cannot carry become U+FFFD,
    ``\\r\\n`` and ``\\r`` become ``\\n`` (XML parsers do that anyway), and the result
    is cut to :data:`MAX_CELL_CHARS`.

    This is exactly what :func:`write_text` stores and what reading the file back gives.
    """
    if not isinstance(text, str):
        raise TypeError(f"write_text expects str, got {type(text).__name__}")
    text = _NOT_XML.sub(_REPLACEMENT, text).replace("\r\n", "\n").replace("\r", "\n")
    return text[:MAX_CELL_CHARS]


def text_cell(text: str) -> tuple[str | None, bool]:
    """What :func:`write_text` stores for ``text``: the cell's string (None for empty
    text) and whether the cell gets the quote prefix."""
    if type(text) is str and len(text) <= _REMEMBERED_CHARS:
        return _remembered(text)
    return _text_cell(text)


_REMEMBERED_CHARS = 1000
"""Texts up to this length are remembered (a workbook's labels: the same for every
student of a class); a longer one, an untrusted text perhaps, is cleaned each time."""


def _text_cell(text: str) -> tuple[str | None, bool]:
    value = clean_text(text)
    if not value:
        return None, False
    return value, value.lstrip().startswith(FORMULA_TRIGGERS)


_remembered = lru_cache(maxsize=2048)(_text_cell)


def write_text(cell: Cell, text: str) -> Cell:
    """Store ``text`` in ``cell`` as a string, never as a formula or an error value.

    Parameters
    ----------
    cell : openpyxl.cell.Cell
        A cell of a normal (not write-only) worksheet.
    text : str
        Untrusted text; see :func:`clean_text` for what is altered. Empty text
        leaves the cell empty (``None``).

    Returns
    -------
    Cell
        The same cell, for chaining.
    """
    value, quote = text_cell(text)
    if value is None:
        cell.value = None  # openpyxl writes an empty string as an empty cell anyway
        return cell
    cell.value = value
    cell.data_type = "s"
    if quote:
        cell.quotePrefix = True
    return cell


def is_text_cell(cell: Cell) -> bool:
    """Whether a cell (as written, or as read back) holds a string, not a formula."""
    return cell.data_type == "s" and isinstance(cell.value, str)
