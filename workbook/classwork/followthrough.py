"""Follow-through: a wrong answer computed correctly from the student's own answers.

An error carried forward costs once.  A cell that disagrees with the key is
*consistent* when its ledger formula, evaluated (`workbook.writing.formulas`) on the student's
own values of the cells it reads, gives what the student saved there: y from their
coefficients, L from their K and y, δk from their L, the metrics from their columns,
the matrices from their angles, h from their C and b, the heading from their h.

What a cell reads is the dependency graph of the ledger (`Ledger.reads`), so the cells
a student filled are their inputs whatever formula they typed: a trendline fitted with
the wrong order is wrong (its formula reads only the given data), and everything after
it computed from those coefficients is consistent.  Empty input cells count as 0, as in
a spreadsheet; a text or error value makes the result NaN, so nothing built on it is
consistent.  The wrong cells of a run of rows filled down from one formula (a swing's
y, L, δk columns) are evaluated at once, as one column, to within a unit in the last
place of each row alone (`workbook.writing.formulas.column_form`).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from functools import lru_cache
from typing import Any

import numpy as np
from openpyxl.utils import get_column_letter, range_boundaries
from openpyxl.utils.cell import coordinate_to_tuple

from ..reading.cellreader import SubmissionCells, cell_position
from ..writing.formulas import (
    FormulaError,
    cell_value,
    column_form,
    compile_formula,
    filled_down,
)
from ..writing.ledger import Cell, Ledger, LedgerEntry, values_agree
from .grading import tolerance_for
from .messages import consistent_reason

__all__ = ["KeyPlan", "StudentValues", "consistent_cells", "consistent_reason",
           "follow_through"]

ReadCell = Callable[[str, str], Any]
"""(sheet, coordinate) → the value the submission saved there."""
ReadName = Callable[[str], list[Any] | None]
"""defined name → the submission's values of that name, row by row, with its shape as
(rows, columns) in ``.shape`` when known; None when absent."""


def _number(value: Any) -> float:
    if value is None or (isinstance(value, str) and not value.strip()):
        return 0.0  # an empty cell reads as 0 in a spreadsheet
    if isinstance(value, bool) or not isinstance(value, int | float):
        return math.nan
    return float(value)


@lru_cache(maxsize=4096)
def _area(ref: str) -> tuple[int, int, tuple[str, ...]]:
    """(rows, columns, the coordinates row by row) of ``A5`` or ``A5:B28``."""
    if ":" not in ref:
        return 1, 1, (ref,)
    min_col, min_row, max_col, max_row = range_boundaries(ref)
    return (max_row - min_row + 1, max_col - min_col + 1,
            tuple(f"{get_column_letter(c)}{r}" for r in range(min_row, max_row + 1)
                  for c in range(min_col, max_col + 1)))


class KeyPlan:
    """What follow-through needs of a key's expectations that no submission changes: the
    ledger of the key's formulas, and per cell its array position, tolerance and inputs.
    One plan serves every submission of a class (`plan_of`)."""

    def __init__(self, expectations: Sequence[Any]) -> None:
        self.ledger = Ledger()
        known: set[Cell] = set()
        self.cells: list[Cell | None] = []
        """Per expectation, its key cell in the ledger; None without a formula or key cell,
        or when an earlier expectation has that cell."""
        for e in expectations:
            cell = (e.sheet, e.cell)
            if not (e.formula and e.cell) or cell in known:
                self.cells.append(None)
                continue
            expected = e.value if isinstance(e.value, str) else 0.0  # no student's value
            self.ledger.add(LedgerEntry(e.sheet, e.cell, e.name, e.index, e.formula,
                                        expected, e.quantity, e.equation))
            known.add(cell)
            self.cells.append(cell)
        self._positions: dict[Cell, int] = {}
        self._inputs: dict[Cell, tuple[tuple[str, Cell], ...]] = {}
        self._name_ranges: dict[str, tuple[str, str] | None] = {}
        self._columns: dict[tuple[Cell, ...], str | None] = {}

    def entry(self, cell: Cell) -> LedgerEntry | None:
        try:
            return self.ledger.at(*cell)
        except KeyError:
            return None

    def position(self, entry: LedgerEntry) -> int:
        cell = (entry.sheet, entry.cell)
        if cell not in self._positions:
            self._positions[cell] = self.ledger.array_position(entry)
        return self._positions[cell]

    def inputs(self, entry: LedgerEntry) -> tuple[tuple[str, Cell], ...]:
        """(label, cell) of every entry the cell's formula reads: its defined name, or
        ``Sheet!A1`` for a cell no name covers."""
        cell = (entry.sheet, entry.cell)
        if cell not in self._inputs:
            self._inputs[cell] = tuple((read.name or f"{read.sheet}!{read.cell}",
                                        (read.sheet, read.cell))
                                       for read in self.ledger.reads(entry))
        return self._inputs[cell]

    def column(self, cells: tuple[Cell, ...]) -> str | None:
        """The formula computing these cells of consecutive rows at once
        (`workbook.writing.formulas.column_form`), when each one's formula is the first
        one filled down; else None."""
        if cells not in self._columns:
            entries = [self.ledger.at(*cell) for cell in cells]
            first = entries[0]
            start = _row(first.cell)
            copies = all(filled_down(first.formula, _row(e.cell) - start)
                         == filled_down(e.formula, 0) for e in entries[1:])
            self._columns[cells] = column_form(first.formula, len(entries)) \
                if copies else None
        return self._columns[cells]

    def name_range(self, name: str) -> tuple[str, str] | None:
        """(sheet, bounding range) of a defined name the ledger holds on one sheet, else
        None (given data, or a name across sheets: read from the submission)."""
        if name not in self._name_ranges:
            entries = self.ledger.named(name)
            self._name_ranges[name] = (entries[0].sheet, _bounding_range(entries)) \
                if entries and len({e.sheet for e in entries}) == 1 else None
        return self._name_ranges[name]


_PLANS: dict[tuple, KeyPlan] = {}
_PLANS_OF_SHARED: dict[int, tuple[Sequence[Any], KeyPlan]] = {}


def plan_of(expectations: Sequence[Any]) -> KeyPlan:
    """The `KeyPlan` of these expectations, made once for every student of a class (their
    values differ, their cells and formulas do not): found by the identity of the answer
    cells a class key shares, else by what the plan is made of."""
    shared = _PLANS_OF_SHARED.get(id(expectations))
    if shared is not None and shared[0] is expectations:
        return shared[1]
    signature = tuple((e.sheet, e.cell, e.name, e.index, e.formula, e.quantity, e.equation,
                       isinstance(e.value, str)) for e in expectations)
    plan = _PLANS.get(signature)
    if plan is None:
        if len(_PLANS) >= 8:
            _PLANS.clear()
        plan = _PLANS[signature] = KeyPlan(expectations)
    if len(_PLANS_OF_SHARED) >= 8:
        _PLANS_OF_SHARED.clear()
    _PLANS_OF_SHARED[id(expectations)] = (expectations, plan)  # held: its id stays its own
    return plan


class StudentValues:
    """A `workbook.writing.formulas.Resolver` over a submission: the student's found answers at
    the key's cells, the submission's own cells for everything else (the given data).
    A range read by several formulas is read once."""

    def __init__(self, plan: KeyPlan, found: Mapping[Cell, Any], read_cell: ReadCell,
                 read_name: Callable[[str], np.ndarray | None]) -> None:
        self.plan, self.found = plan, found
        self.read_cell, self.read_name = read_cell, read_name
        self._names: dict[str, np.ndarray] = {}
        self._ranges: dict[tuple[str, str], np.ndarray] = {}

    def _value(self, sheet: str, coordinate: str) -> float:
        key = (sheet, coordinate)
        if key in self.found:
            return _number(self.found[key])
        return _number(self.read_cell(sheet, coordinate))

    def cells(self, sheet: str, ref: str) -> np.ndarray:
        block = self._ranges.get((sheet, ref))
        if block is None:
            if ":" in ref:
                rows, columns, coordinates = _area(ref)
                block = np.array([self._value(sheet, c) for c in coordinates],
                                 dtype=float).reshape(rows, columns)
            else:
                block = np.array([[self._value(sheet, ref)]], dtype=float)
            block.setflags(write=False)  # shared by the formulas that read it
            self._ranges[(sheet, ref)] = block
        return block

    def name(self, name: str) -> np.ndarray:
        if name not in self._names:
            where = self.plan.name_range(name)
            if where is not None:
                self._names[name] = self.cells(*where)
            else:
                values = self.read_name(name)
                if values is None:
                    raise FormulaError(f"defined name {name} not found")
                self._names[name] = values
        return self._names[name]


def _bounding_range(entries: list[LedgerEntry]) -> str:
    bounds = [range_boundaries(e.cell) for e in entries]
    min_col = min(b[0] for b in bounds)
    min_row = min(b[1] for b in bounds)
    max_col = max(b[2] for b in bounds)
    max_row = max(b[3] for b in bounds)
    return f"{get_column_letter(min_col)}{min_row}:{get_column_letter(max_col)}{max_row}"


def _implied_by_columns(plan: KeyPlan, wrong: Mapping[Cell, float],
                        values: StudentValues) -> dict[Cell, float]:
    """What the wrong cells that lie in runs of rows filled down from one formula (a
    swing's y, L and δk columns) imply, each run evaluated at once as one column
    (`workbook.writing.formulas.column_form`) instead of once a cell; the other cells are
    left to their own formulas."""
    runs: dict[tuple[str, str, int], list[tuple[int, Cell, LedgerEntry]]] = {}
    for cell in wrong:
        entry = plan.entry(cell)
        at = cell_position(cell[1])
        if entry is not None and at is not None and plan.position(entry) == 0:
            row, column = at
            runs.setdefault((entry.sheet, entry.name, column), []).append((row, cell, entry))
    out: dict[Cell, float] = {}
    for (sheet, _, _), members in runs.items():
        members.sort(key=lambda member: member[0])
        start = 0
        for end in range(1, len(members) + 1):
            if end == len(members) or members[end][0] != members[end - 1][0] + 1:
                if end - start > 1:
                    out.update(_column_run(plan, members[start:end], sheet, values))
                start = end
    return out


def _column_run(plan: KeyPlan, run: list[tuple[int, Cell, LedgerEntry]], sheet: str,
                values: StudentValues) -> dict[Cell, float]:
    """The implied values of a run of consecutive rows, when their formulas are the first
    one filled down and it works element by element (`KeyPlan.column`); else none."""
    form = plan.column(tuple(cell for _, cell, _ in run))
    if form is None:
        return {}
    try:
        result = compile_formula(form, sheet)(values)
    except (FormulaError, ValueError, IndexError):
        return {}
    if result.shape != (len(run), 1):
        return {}
    return {cell: float(value) for (_, cell, _), value in zip(run, result[:, 0], strict=True)}


def _row(coordinate: str) -> int:
    return cell_position(coordinate)[0]  # a ledger's own cell: always one of the sheet


def consistent_cells(plan: KeyPlan, wrong: Mapping[Cell, float], values: StudentValues,
                     differs: set[Cell]) -> dict[Cell, tuple[str, ...]]:
    """The wrong cells that are consistent with the student's own inputs.

    ``wrong`` maps each wrong answer's key cell to the number the student saved; a cell
    is consistent when its formula, evaluated on ``values``, gives that number within
    the cell's grading tolerance.  ``differs`` holds the cells whose found value is not
    the key's (wrong, missing, or right but rounded), so the result names, per
    consistent cell, the defined names of the inputs that differ (what the error was
    carried forward from; empty when none).
    """
    out: dict[Cell, tuple[str, ...]] = {}
    results: dict[tuple[str, str], np.ndarray | None] = {}
    by_columns = _implied_by_columns(plan, wrong, values)
    for cell, found in wrong.items():
        entry = plan.entry(cell)
        if entry is None:
            continue
        implied = by_columns.get(cell)
        if implied is None:
            key = (entry.sheet, entry.formula)
            if key not in results:
                try:
                    results[key] = compile_formula(entry.formula, entry.sheet)(values)
                except (FormulaError, ValueError, IndexError, np.linalg.LinAlgError):
                    results[key] = None
            result = results[key]
            if result is None:
                continue
            implied = cell_value(result, plan.position(entry))
        if not math.isfinite(implied):
            continue
        if tolerance_for(entry.name, entry.index, entry.quantity).admits(found, implied):
            upstream: list[str] = []
            for label, read in plan.inputs(entry):
                if read in differs and label not in upstream:
                    upstream.append(label)
            out[cell] = tuple(upstream)
    return out


def _name_reader(wb: Any) -> Callable[[str], np.ndarray | None]:
    from ..reading.submission import named_cells

    def read(name: str) -> np.ndarray | None:
        cells = named_cells(wb, name)
        if cells is None:
            return None
        rows = {(cell_position(coord) or (0, 0))[0] for _, coord, _ in cells}
        values = np.array([_number(c.value) for _, _, c in cells], dtype=float)
        return values.reshape(len(rows), -1) if values.size % len(rows) == 0 else \
            values.reshape(1, -1)
    return read


def _cell_reader(wb: Any, offsets: Callable[[], Mapping[str, tuple[int, int]]]) -> ReadCell:
    """Reads a key coordinate in the submission, moved by its sheet's offset (a student
    who inserted rows above a block moved the given data with it); ``offsets`` is called
    once, on the first read."""
    known: list[Mapping[str, tuple[int, int]]] = []
    sheets = set(wb.sheetnames)
    # the streamed reader answers a coordinate directly; an openpyxl workbook by its sheet
    cell_at = wb.cell if isinstance(wb, SubmissionCells) else \
        (lambda sheet, coordinate: wb[sheet][coordinate])

    def read(sheet: str, coordinate: str) -> Any:
        if sheet not in sheets:
            return None
        if not known:
            known.append(offsets())
        d_row, d_col = known[0].get(sheet, (0, 0))
        if d_row or d_col:
            col, row = coordinate_to_tuple(coordinate)[::-1]
            if row + d_row < 1 or col + d_col < 1:
                return None
            coordinate = f"{get_column_letter(col + d_col)}{row + d_row}"
        return cell_at(sheet, coordinate).value
    return read


def _offsets(expectations: Sequence[Any], results: Sequence[Any]) -> dict[str, tuple[int, int]]:
    """Per sheet, the most common move (rows, columns) from the key's cells to where the
    answers were found."""
    moves: dict[str, Counter] = {}
    for e, r in zip(expectations, results, strict=True):
        if e.cell and r.cell and e.sheet == r.sheet:
            if e.cell == r.cell:
                move = (0, 0)
            else:
                (r0, c0), (r1, c1) = coordinate_to_tuple(e.cell), coordinate_to_tuple(r.cell)
                move = (r1 - r0, c1 - c0)
            counter = moves.get(e.sheet)
            if counter is None:
                counter = moves[e.sheet] = Counter()
            counter[move] += 1
    return {sheet: counter.most_common(1)[0][0] for sheet, counter in moves.items()}


def follow_through(wb: Any, expectations: Sequence[Any], results: Sequence[Any],
                   lang: str = "en") -> list[Any]:
    """``results`` (`workbook.classwork.report.CellResult`, one per expectation of
    `workbook.classwork.grading.Expectation`) with every wrong cell that is consistent with the
    student's own inputs turned 'consistent', its reason saying with what.  The
    expectations say where each answer lies and its key formula; the expected values are
    the results' own.  Expectations without a formula or key cell (a key of an older
    version) are left as they are."""
    wrong_cells = [i for i, r in enumerate(results) if r.status == "wrong"
                   and not isinstance(r.found, bool) and isinstance(r.found, int | float)
                   and expectations[i].formula and expectations[i].cell]
    if not wrong_cells:
        return list(results)
    plan = plan_of(expectations)
    found: dict[Cell, Any] = {}
    differs: set[Cell] = set()
    for r, cell in zip(results, plan.cells, strict=True):
        if cell is None:
            continue
        found[cell] = r.found
        if r.status != "right" or (r.found != r.expected
                                   and not values_agree(r.found, r.expected)):
            differs.add(cell)
    wrong = {(expectations[i].sheet, expectations[i].cell): float(results[i].found)
             for i in wrong_cells}
    values = StudentValues(plan, found,
                           _cell_reader(wb, lambda: _offsets(expectations, results)),
                           _name_reader(wb))
    consistent = consistent_cells(plan, wrong, values, differs)
    out = list(results)
    reasons: dict[tuple[str, ...], str] = {}  # a column's cells share their upstream
    for i in wrong_cells:
        upstream = consistent.get((expectations[i].sheet, expectations[i].cell))
        if upstream is not None:
            reason = reasons.get(upstream)
            if reason is None:
                reason = reasons[upstream] = consistent_reason(upstream, lang)
            r = out[i]
            out[i] = type(r)(r.name, r.index, r.quantity, r.sheet, r.cell, r.expected, r.found,
                             "consistent", reason, r.equation, upstream)
    return out
