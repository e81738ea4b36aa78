"""Cell and ledger helpers: a formula is written and registered in one call.

Every sheet builder works through a `Sheet`: `Sheet.formula` and `Sheet.array` write a
formula (or, in exercise mode, leave an answer cell empty and marked) and add its
`LedgerEntry` with the value the core expects, so the workbook and its ledger cannot
drift apart; every formula it writes also records that value in `BuildContext.cached`,
which the writer stores as the cell's cached value (`workbook.writing.cached`).  `BuildContext.define` creates workbook-scope defined names.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from copy import copy
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from openpyxl.utils.cell import get_column_letter, range_boundaries
from openpyxl.workbook.defined_name import DefinedName
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet.cell_range import CellRange
from openpyxl.worksheet.formula import ArrayFormula
from openpyxl.worksheet.worksheet import Worksheet

from compass.solve import Results

from . import styles
from .i18n import equation_text, label
from .ledger import Ledger, LedgerEntry
from .quantities import QUANTITIES, quantity_named
from .recording import (
    CellRecord,
    RecordingWorkbook,
    RecordingWorksheet,
    cell_coordinates,
    data_type_of,
)
from .textcells import text_cell, write_text

__all__ = ["MODES", "ROLES", "ANSWER", "GIVEN", "COMPUTED", "BuildContext", "FormulaColumn",
           "Sheet", "absolute", "cell_ref"]

MODES = ("solution", "exercise")

ANSWER, GIVEN, COMPUTED = "answer", "given", "computed"
ROLES = (ANSWER, GIVEN, COMPUTED)
"""What a registered cell is to a student: an answer to fill in, given data (the
measured δ), or computed (a check or cross-reference that keeps its formula)."""


@dataclass(frozen=True)
class FormulaColumn:
    """What the registered cells of one column of `Sheet.formula_rows` share: the
    arguments of `Sheet.formula` but the index."""

    quantity: str
    name: str = ""
    equation: str = ""
    role: str = ANSWER
    kind: str = "general"


@lru_cache(maxsize=4096)  # the builders name the same ranges for every student
def absolute(ref: str) -> str:
    """'B7' → '$B$7', 'B7:B31' → '$B$7:$B$31'."""
    low_col, low_row, high_col, high_row = range_boundaries(ref)
    first = f"${get_column_letter(low_col)}${low_row}"
    if (low_col, low_row) == (high_col, high_row):
        return first
    return f"{first}:${get_column_letter(high_col)}${high_row}"


@lru_cache(maxsize=1024)  # the builders' arrays are at the same places for every student
def _array_cells(ref: str) -> tuple[tuple[tuple[str, tuple[int, int]], ...], ...]:
    """The cells of the range ``ref``, row by row: (address, (row, column)) of each."""
    min_col, min_row, max_col, max_row = range_boundaries(ref)
    return tuple(tuple((cell_ref(col, row), (row, col)) for col in range(min_col, max_col + 1))
                 for row in range(min_row, max_row + 1))


def cell_ref(col: int, row: int) -> str:
    """Column and row numbers (1-based) → 'B7'."""
    return f"{get_column_letter(col)}{row}"


_FLOATS = (float, np.floating)


@lru_cache(maxsize=4096)  # the builders define the same names for every student
def _reference(title: str, ref: str) -> str:
    """``ref`` on the sheet ``title`` as a defined name refers to it: 'X'!$B$7."""
    return "'" + title.replace("'", "''") + "'!" + absolute(ref)


@dataclass
class BuildContext:
    """What every sheet builder needs: the workbook, the ledger, the core's results."""

    workbook: Workbook
    ledger: Ledger
    results: Results
    lang: str = "en"
    mode: str = "solution"
    identity: Mapping[str, str] | None = None
    names: dict[str, str] = field(default_factory=dict)
    """Defined name → its reference ('Swing 24'!$B$5:$B$29), in creation order."""
    sheets: dict[str, Worksheet] = field(default_factory=dict)
    """Sheet key ('swing_24') → worksheet."""
    cached: dict[str, dict[str, object]] = field(default_factory=dict)
    """Sheet title → cell → the core's value of the formula written there."""
    chart_points: dict[tuple, tuple] = field(default_factory=dict, repr=False)
    """A chart series' points made in this build: (sheet title, column, first row, last
    row) → (the values, their point cache) (`workbook.writing.sheets.charts`)."""
    _styles: dict = field(default_factory=dict, repr=False)
    """(named style, number format) → the cell style array, applied by copy (fast)."""

    def style(self, cell, style: str, number_format: str = "General") -> None:
        """Give ``cell`` a named style and a number format, reusing a cached style array."""
        if type(cell) is CellRecord:
            # What a named style does to an openpyxl cell: it resets the quote prefix.
            cell._style = (style, number_format, False, ())  # noqa: SLF001
            return
        key = (style, number_format)
        cached = self._styles.get(key)
        if cached is None:
            cell.style = style
            cell.number_format = number_format
            self._styles[key] = copy(cell._style)  # noqa: SLF001
        else:
            cell._style = copy(cached)  # noqa: SLF001

    @property
    def exercise(self) -> bool:
        return self.mode == "exercise"

    def t(self, key: str, **values: object) -> str:
        """The label ``key`` in the workbook's language, formatted with ``values``."""
        return label(key, self.lang, **values)

    def eq(self, equation: str) -> str:
        """The reference beside a formula ('eq. 6.9', 'rov. 6.9') in the workbook's language."""
        return equation_text(equation, self.lang)

    def new_sheet(self, key: str, title: str) -> Sheet:
        """Create the worksheet ``title`` (the first call reuses the default sheet)."""
        wb = self.workbook
        if not self.sheets and wb.worksheets and wb.worksheets[0].max_row == 1 \
                and wb.worksheets[0]["A1"].value is None:
            ws = wb.worksheets[0]
            ws.title = title
        else:
            ws = wb.create_sheet(title)
        self.sheets[key] = ws
        return Sheet(self, ws)

    def define(self, name: str, ws: Worksheet, ref: str, *, given: bool = False) -> str:
        """Create the workbook-scope defined name ``name`` for ``ref`` on ``ws``; a
        ``given`` one (data of the student's variant) is declared to the ledger."""
        if given:
            self.ledger.declare_given(name)
        if name in self.names:
            raise ValueError(f"defined name {name!r} is defined twice")
        text = _reference(ws.title, ref)
        if isinstance(self.workbook, RecordingWorkbook):
            self.workbook.record_name(name, text)  # no openpyxl object needed: it is logged
        else:
            self.workbook.defined_names[name] = DefinedName(name, attr_text=text)
        self.names[name] = text
        return text


class Sheet:
    """A worksheet of the build: writes labels, inputs and registered formulas."""

    def __init__(self, ctx: BuildContext, ws: Worksheet) -> None:
        self.ctx = ctx
        self.ws = ws
        self._cell = ws.cell  # a builder asks for thousands of cells
        self._records = ws.cells if isinstance(ws, RecordingWorksheet) else None
        self._cached: dict[str, object] | None = None

    @property
    def title(self) -> str:
        return self.ws.title

    def cell(self, ref: str):
        """The cell at ``ref`` ('B7'), by row and column (cheaper than ``ws[ref]``)."""
        return self._cell(*cell_coordinates(ref))

    # -- plain cells -------------------------------------------------------------------
    def _recorded(self, key: tuple[int, int], value: object, data_type: str, style: str,
                  number_format: str, quote: bool = False) -> CellRecord | None:
        """On a recording, the new cell at ``key`` holding ``value``: what the general
        path (a cell, its value, `BuildContext.style`) makes, made at once.  None
        otherwise."""
        records = self._records
        if records is None or key in records:
            return None
        record = records[key] = CellRecord(value, data_type, style, number_format, quote)
        return record

    def text(self, ref: str, text: str, style: str | None = None):
        return self._text(cell_coordinates(ref), text, style)

    def _text(self, key: tuple[int, int], text: str, style: str | None):
        records = self._records
        if style and records is not None and key not in records:  # `_recorded`, inline
            value, quote = text_cell(text)
            record = records[key] = CellRecord(value, "n" if value is None else "s", style,
                                               "General", quote)
            return record
        cell = write_text(self._cell(*key), text)
        if style:
            quote = cell.quotePrefix
            self.ctx.style(cell, style)
            if quote:
                cell.quotePrefix = True
        return cell

    def label(self, ref: str, key: str, style: str | None = styles.LABEL, **values: object):
        return self.text(ref, label(key, self.ctx.lang, **values), style)

    def value(self, ref: str, value: float | int, style: str = styles.INPUT, kind: str = "general"):
        return self._value(cell_coordinates(ref), value, style, styles.FORMATS[kind])

    def values(self, refs: Sequence[str], values: Sequence[float | int], style: str = styles.INPUT,
               kind: str = "general") -> None:
        """`value` at each of ``refs``."""
        number_format, put = styles.FORMATS[kind], self._value
        for ref, value in zip(refs, values, strict=True):
            put(cell_coordinates(ref), value, style, number_format)

    def _value(self, key: tuple[int, int], value: float | int, style: str, number_format: str):
        if type(value) is not float and isinstance(value, _FLOATS):
            value = float(value)
        record = self._recorded(key, value, data_type_of(value), style, number_format)
        if record is not None:
            return record
        cell = self._cell(*key)
        cell.value = value
        self.ctx.style(cell, style, number_format)
        return cell

    def plain_formula(self, ref: str, formula: str, style: str = styles.FORMULA,
                      kind: str = "general", cached: object = None):
        """A formula that is not checked against the core (a cross-reference, a label);
        give ``cached``, the value it shows, so that readers that do not calculate see it."""
        cell = self.cell(ref)
        cell.value = formula
        if cached is not None:
            self.cache(ref, cached)
        self.ctx.style(cell, style, styles.FORMATS[kind])
        return cell

    # -- registered formulas -----------------------------------------------------------
    def formula(self, ref: str, formula: str, expected: float | str, *, quantity: str,
                equation: str = "", name: str = "", index: int = 0, role: str = ANSWER,
                kind: str = "general") -> LedgerEntry:
        """Write ``formula`` at ``ref`` and register its ledger entry.

        ``role`` (`ROLES`) says what the cell is to a student: an ``'answer'`` stays
        empty in an exercise (marked "fill in"); a ``'given'`` cell (the measured data)
        holds its expected value there as a plain number; a ``'computed'`` one (a check,
        a cross-reference) keeps its formula.  ``quantity`` is one of
        `workbook.writing.quantities.QUANTITIES`.
        """
        ctx = self.ctx
        title = self.ws.title
        _check(title, ref, role, quantity)
        if type(expected) is not float:
            expected = _plain(expected)
        entry = LedgerEntry(title, ref, name, index, formula, expected, quantity, equation,
                            role == ANSWER)
        ctx.ledger.add(entry)
        if role == GIVEN and name:
            ctx.ledger.declare_given(name)
        self._registered(cell_coordinates(ref), ref, formula, expected,
                         *_written(ctx.mode, role, kind))
        return entry

    def formula_rows(self, columns: Sequence[FormulaColumn],
                     cells: Sequence[Sequence[tuple[str, str]]], values: Sequence[Sequence],
                     first_index: int = 0) -> None:
        """Row by row, `formula` for every (ref, formula) of ``cells[i]``, under
        ``columns[c]`` with the expected value ``values[c][i]`` and the index
        ``first_index + i``: the same cells and ledger entries, for less work per cell."""
        ctx = self.ctx
        title = self.ws.title
        if not cells:
            return
        plans = []
        for column, (ref, _) in zip(columns, cells[0], strict=True):
            _check(title, ref, column.role, column.quantity)
            if column.role == GIVEN and column.name:
                ctx.ledger.declare_given(column.name)
            plans.append((column.name, column.quantity, column.equation, column.role == ANSWER,
                          _written(ctx.mode, column.role, column.kind)))
        add, records = ctx.ledger.add, self._records
        cached = self._cache_dict() if any(plan[4][0] == _FORMULA for plan in plans) else None
        for index, (row, row_values) in enumerate(
                zip(cells, zip(*values, strict=True), strict=True), start=first_index):
            for (ref, formula), expected, (name, quantity, equation, answer, written) in zip(
                    row, row_values, plans, strict=True):
                if type(expected) is not float:
                    expected = _plain(expected)
                add(LedgerEntry(title, ref, name, index, formula, expected, quantity, equation,
                                answer))
                shown, style, number_format = written
                value = _shown_value(shown, formula, expected)
                if shown == _FORMULA:
                    cached[ref] = expected
                key = cell_coordinates(ref)
                if records is not None and key not in records:  # `_recorded`, inline
                    records[key] = CellRecord(value, data_type_of(value), style, number_format)
                else:
                    self._unrecorded(key, value, shown, style, number_format)

    def _registered(self, key: tuple[int, int], ref: str, formula: str, expected: float | str,
                    shown: int, style: str, number_format: str) -> None:
        """The cell of a registered formula, as `_written` shows it."""
        value = _shown_value(shown, formula, expected)
        if shown == _FORMULA:
            self._cache_dict()[ref] = expected
        records = self._records
        if records is not None and key not in records:  # `_recorded`, inline
            records[key] = CellRecord(value, data_type_of(value), style, number_format)
        else:
            self._unrecorded(key, value, shown, style, number_format)

    def _unrecorded(self, key: tuple[int, int], value: object, shown: int, style: str,
                    number_format: str) -> None:
        """The general path of `_registered`: a cell, its value, `BuildContext.style`."""
        cell = self._cell(*key)
        if shown != _BLANK:
            cell.value = value
        self.ctx.style(cell, style, number_format)

    def cache(self, ref: str, value: object) -> None:
        """Record ``value`` as the cached value of the formula at ``ref``."""
        self._cache_dict()[ref] = value

    def _cache_dict(self) -> dict[str, object]:
        cached = self._cached
        if cached is None:
            cached = self._cached = self.ctx.cached.setdefault(self.ws.title, {})
        return cached

    def array(self, ref: str, formula: str, expected, *, quantity: str, equation: str = "",
              name: str = "", role: str = ANSWER, kind: str = "general",
              first_index: int = 0) -> list[LedgerEntry]:
        """Write a legacy (CSE) array formula over ``ref`` and register every cell of it.

        ``expected`` has the range's shape (rows × columns; a 1-D sequence fills a row or
        a column).  Entries are indexed row by row from ``first_index``, as a defined name
        over ``ref`` (or over a larger range ending with it) reads.  ``role`` is
        ``'answer'`` or ``'computed'`` (`formula`); given data are no array formula.
        """
        if role == GIVEN:
            raise ValueError(f"{self.title}!{ref}: an array formula is an answer or computed, "
                             "not given data")
        ctx, title = self.ctx, self.title
        _check(title, ref, role, quantity)
        cells = _array_cells(ref)
        values = np.asarray(expected, dtype=float).reshape(len(cells), len(cells[0])).tolist()
        written = not (ctx.exercise and role == ANSWER)
        style = styles.FORMULA if written else styles.ANSWER
        number_format = styles.FORMATS[kind]
        entries = []
        add, recorded = ctx.ledger.add, self._recorded
        cached = self._cache_dict() if written else None
        answer = role == ANSWER
        index = first_index
        for row_cells, row_values in zip(cells, values, strict=True):
            for (address, key), value in zip(row_cells, row_values, strict=True):
                entry = LedgerEntry(title, address, name, index, formula, value, quantity,
                                    equation, answer)
                add(entry)
                entries.append(entry)
                index += 1
                if written:
                    cached[address] = value
                if recorded(key, None, "n", style, number_format) is None:
                    ctx.style(self._cell(*key), style, number_format)
        if written:
            self._cell(*cells[0][0][1]).value = ArrayFormula(ref, formula)
        return entries

    def named_rows(self, row: int, rows: Sequence[tuple], columns: str = "ABEF") -> int:
        """One registered scalar formula per row, each under its own defined name.

        ``rows`` holds (label key, defined name, formula, expected, number kind, equation,
        quantity); ``columns`` are the label, value, "eq. …" and name columns.  Returns
        the next free row.
        """
        label_col, value_col, equation_col, name_col = columns
        for key, name, formula, expected, kind, equation, quantity in rows:
            self.label(f"{label_col}{row}", key)
            self.formula(f"{value_col}{row}", formula, expected, quantity=quantity,
                         equation=equation, name=name, kind=kind)
            self.text(f"{equation_col}{row}", self.ctx.eq(equation), styles.EQUATION)
            self.text(f"{name_col}{row}", name, styles.EQUATION)
            self.ctx.define(name, self.ws, f"{value_col}{row}")
            row += 1
        return row

    # -- layout ------------------------------------------------------------------------
    def merge(self, ref: str) -> None:
        """Merge ``ref`` (the cells keep their content; cheaper than ``merge_cells``,
        which restyles every covered cell)."""
        if isinstance(self.ws, RecordingWorksheet):
            self.ws.record_merge(ref)
        else:
            self.ws.merged_cells.add(CellRange(ref))

    def header(self, row: int, first_col: int, labels: Sequence[str]) -> None:
        for col, text in enumerate(labels, start=first_col):
            self._text((row, col), text, styles.HEADER)

    def widths(self, widths: Mapping[str, float]) -> None:
        self._setup(_set_widths, tuple(widths.items()))

    def height(self, row: int, points: float) -> None:
        """The height of row ``row`` [pt]."""
        self._setup(_set_height, row, float(points))

    def page(self, print_area: str, *, landscape: bool = True, freeze: str | None = None,
             fit_height: int = 0) -> None:
        """Print setup: A4, landscape, fit to one page wide; frozen panes."""
        self._setup(_set_page, print_area, landscape, freeze, fit_height)

    def _setup(self, setup, *args) -> None:
        if self._records is not None:
            self.ws.replay(setup, *args)
        else:
            setup(self.ws, *args)


def _set_widths(ws: Worksheet, widths: tuple[tuple[str, float], ...]) -> None:
    for column, width in widths:
        ws.column_dimensions[column].width = width


def _set_height(ws: Worksheet, row: int, points: float) -> None:
    ws.row_dimensions[row].height = points


def _set_page(ws: Worksheet, print_area: str, landscape: bool, freeze: str | None,
              fit_height: int) -> None:
    ws.print_area = print_area
    ws.page_setup.paperSize = ws.PAPERSIZE_A4
    ws.page_setup.orientation = "landscape" if landscape else "portrait"
    ws.page_setup.fitToWidth = 1
    ws.page_setup.fitToHeight = fit_height
    ws.sheet_properties.pageSetUpPr.fitToPage = True
    ws.page_margins.left = ws.page_margins.right = 0.5
    ws.page_margins.top = ws.page_margins.bottom = 0.6
    ws.print_options.horizontalCentered = True
    ws.oddFooter.center.text = "&A — &P / &N"
    if freeze:
        ws.freeze_panes = freeze
        ws.print_title_rows = f"1:{int(''.join(ch for ch in freeze if ch.isdigit())) - 1}"


def _check(title: str, ref: str, role: str, quantity: str) -> None:
    """Refuse a registered cell's unknown role or quantity."""
    if role not in ROLES:
        raise ValueError(f"{title}!{ref}: role {role!r} is none of {', '.join(ROLES)}")
    if quantity not in QUANTITIES:
        quantity_named(quantity)  # raises, naming the closed set


_BLANK, _EXPECTED, _FORMULA = range(3)


@lru_cache(maxsize=len(MODES) * len(ROLES) * len(styles.FORMATS))
def _written(mode: str, role: str, kind: str) -> tuple[int, str, str]:
    """What a registered cell of ``role`` shows in ``mode`` (`Sheet.formula`): nothing
    (an exercise's answer), its expected value (an exercise's given data) or its formula;
    its style and number format."""
    exercise = mode == "exercise"
    if exercise and role == ANSWER:
        return _BLANK, styles.ANSWER, styles.FORMATS[kind]
    if exercise and role == GIVEN:
        return _EXPECTED, styles.GIVEN, styles.FORMATS[kind]
    return _FORMULA, styles.GIVEN if role == GIVEN else styles.FORMULA, styles.FORMATS[kind]


def _shown_value(shown: int, formula: str, expected: float | str) -> object:
    """What a registered cell holds (`_written`)."""
    return formula if shown == _FORMULA else expected if shown == _EXPECTED else None


def _plain(value: float | str | np.floating) -> float | str:
    return value if isinstance(value, str) else float(value)
