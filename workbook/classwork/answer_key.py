"""The class's answer key, ``answer-key.xlsx``, written row by row as the students arrive.

Header rows (defined name[index], sheet!cell, quantity), then one row per student (id,
name, file, variant id, expected answers), the panes frozen at E4.

openpyxl renders what every key shares, once: the styles, the workbook and relationship
parts, the theme, and the sheet part around its rows (a small probe workbook, saved by
`workbook.writing.reproducible`).  The rows themselves are serialised here, exactly as openpyxl's
write-only writer serialises them (a test compares the bytes of the whole file), and
deflated into the archive as they come: given its destination, into an unnamed file
in the destination's folder (`workbook.atomic.AtomicFile`), which gets its name when the
key is saved; else in memory (a student's row about 9 kB of compressed bytes).  Either
way nothing of the key can be found on the disk (nor in the system's temporary folder)
before it is saved whole.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from itertools import chain
from pathlib import Path

from ..writing.textcells import FORMULA_TRIGGERS, clean_text

__all__ = ["SHEET_TITLE", "FROZEN_AT", "COLUMN_WIDTHS", "AnswerKey"]

SHEET_TITLE = "Answer key"
FROZEN_AT = "E4"
COLUMN_WIDTHS = {"A": 10, "B": 26, "C": 30, "D": 18}
"""Widths of the identity columns (id, name, file, variant_id), in characters: a name and a
file name are read whole; the answers keep the default width."""
"""The top-left cell that scrolls: the student columns and header rows stay in view."""
_SHEET_PART = "xl/worksheets/sheet1.xml"
_ROWS_START, _ROWS_END = b"<sheetData>", b"</sheetData>"
_Style = tuple[bool, bool]  # (bold, quote prefix)
_PLAIN: _Style = (False, False)


def _escape(text: str) -> str:
    """Text as ElementTree writes an element's text (what openpyxl's writer uses)."""
    if "&" in text:
        text = text.replace("&", "&amp;")
    if "<" in text:
        text = text.replace("<", "&lt;")
    if ">" in text:
        text = text.replace(">", "&gt;")
    return text


def _probe_parts(styles: Sequence[_Style]) -> dict[str, bytes]:
    """Every part of a one-row key whose cells use ``styles`` in that order, as openpyxl
    writes it (archive order): the cell styles get the ids 1, 2, … in order of first use."""
    from openpyxl import Workbook
    from openpyxl.cell import WriteOnlyCell
    from openpyxl.styles import Font

    from ..writing.reproducible import in_memory_rows, workbook_bytes

    wb = Workbook(write_only=True)
    ws = wb.create_sheet(SHEET_TITLE)
    ws.freeze_panes = FROZEN_AT  # before the sheet's head is written
    for column, width in COLUMN_WIDTHS.items():
        ws.column_dimensions[column].width = width
    in_memory_rows(ws)
    cells = []
    for bold, quote in styles or [_PLAIN]:
        cell = WriteOnlyCell(ws, "x")
        if bold:
            cell.font = Font(bold=True)
        if quote:
            cell.quotePrefix = True
        cells.append(cell)
    ws.append(cells)
    raw: dict[str, bytes] = {}
    workbook_bytes(wb, raw=raw)
    return raw


class AnswerKey:
    """``answer-key.xlsx`` being written: `add` a row per student, then `save` (or
    `discard`).  Roster text goes in as text, never as a formula (`workbook.writing.textcells`)."""

    def __init__(self, schema: Sequence[dict], destination: Path | None = None, *,
                 force: bool = False) -> None:
        from openpyxl.utils.cell import get_column_letter

        from ..atomic import AtomicFile
        from ..writing.reproducible import reproducible_archive, stream_part

        self.schema = schema
        names, cells, kinds = [], [], []
        for item in schema:
            single = item["indices"] == [0] and len(item["cells"]) == 1
            for i, address in zip(item["indices"], item["cells"], strict=True):
                names.append(item["name"] if single else f"{item['name']}[{i}]")
                cells.append(f"{item['sheet']}!{address}")
                kinds.append(item["quantity"])
        self._columns = [get_column_letter(n) for n in range(1, 5 + len(names))]
        self._styles: dict[_Style, int] = {_PLAIN: 0}
        self._rows = 0
        self._out = None if destination is None else AtomicFile(destination, force=force)
        self._buffer = io.BytesIO() if self._out is None else self._out.file
        self._archive = reproducible_archive(self._buffer)
        parts = _probe_parts([])
        sheet = parts[_SHEET_PART]
        self._tail = sheet[sheet.index(_ROWS_END):]
        for name, data in parts.items():
            if name == _SHEET_PART:
                break
            self._archive.add_finished(name, data)
        self._stream = stream_part(self._archive, _SHEET_PART)
        self._stream.write(sheet[:sheet.index(_ROWS_START) + len(_ROWS_START)])
        self._text_row([("id", True), ("name", True), ("file", True), ("variant_id", True),
                        *((n, True) for n in names)])
        for label, row in (("cell", cells), ("quantity", kinds)):
            self._text_row([("", False)] * 3 + [(label, False)] + [(v, False) for v in row])

    def _style(self, style: _Style) -> int:
        return self._styles.setdefault(style, len(self._styles))

    def _text_cell(self, ref: str, text: str, bold: bool = False) -> str:
        """One text cell as openpyxl writes `workbook.writing.textcells.write_text`'s cell."""
        value = clean_text(text)
        quote = bool(value) and value.lstrip().startswith(FORMULA_TRIGGERS)
        style = self._style((bold, quote))
        s = f' s="{style}"' if style else ""
        if not value:
            return f'<c r="{ref}"{s} t="n" />' if style else ""
        stripped = value.strip()
        space = ' xml:space="preserve"' if stripped and stripped != value else ""
        return f'<c r="{ref}"{s} t="inlineStr"><is><t{space}>{_escape(value)}</t></is></c>'

    def _text_row(self, texts: Sequence[tuple[str, bool]]) -> None:
        self._rows += 1
        r = self._rows
        cells = "".join(self._text_cell(f"{col}{r}", text, bold)
                        for col, (text, bold) in zip(self._columns, texts, strict=False))
        self._stream.write(f'<row r="{r}">{cells}</row>'.encode())

    def add(self, member, expected: dict) -> None:
        """The row of ``member`` (a `workbook.classwork.classroom.ClassMember`) with its ``expected``
        answers (defined name → values at the schema's indices)."""
        self._rows += 1
        r = self._rows
        identity = (member.student.id, member.student.name, member.path.name,
                    member.variant.variant_id)
        parts = [self._text_cell(f"{column}{r}", text)
                 for column, text in zip(self._columns[:4], identity, strict=True)]
        values = chain.from_iterable(expected[item["name"]] for item in self.schema)
        for column, value in zip(self._columns[4:], values, strict=True):
            if type(value) is float and math.isfinite(value):  # most answers
                parts.append(f'<c r="{column}{r}" t="n"><v>{value:.16g}</v></c>')
            elif isinstance(value, str):
                parts.append(self._text_cell(f"{column}{r}", value))
            elif math.isfinite(value):
                parts.append(f'<c r="{column}{r}" t="n"><v>{value:.16g}</v></c>')
            else:  # openpyxl writes no number for NaN or infinity
                parts.append(f'<c r="{column}{r}" t="n"><v /></c>')
        self._stream.write(f'<row r="{r}">{"".join(parts)}</row>'.encode())

    def save(self, path: Path | None = None, *, force: bool = False) -> Path:
        """Finish the key and write it atomically: to its destination, or to ``path``
        (replacing a file there only with ``force``); return where it went."""
        from ..atomic import atomic_write_bytes, check_output_free

        if self._out is None:
            check_output_free(path, force=force)
        self._stream.write(self._tail)
        self._stream.close()
        styles = sorted(self._styles, key=self._styles.__getitem__)[1:]
        past = False
        for name, data in _probe_parts(styles).items():
            if past:
                self._archive.add_finished(name, data)
            past = past or name == _SHEET_PART
        self._archive.close()
        if self._out is not None:
            return self._out.publish()
        data = self._buffer.getbuffer()
        try:
            return atomic_write_bytes(path, data, force=force)
        finally:
            data.release()
            self._buffer = io.BytesIO()

    def discard(self) -> None:
        """Abandon a key whose class run failed (nothing of it is on disk)."""
        self._stream.close()
        self._archive.close()
        if self._out is not None:
            self._out.discard()
        self._buffer = io.BytesIO()
