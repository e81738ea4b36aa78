"""The ledger: every formula cell of a workbook with the value the core expects there.

One ledger, three uses (docs/architecture.md): the tests recalculate a generated workbook in
LibreOffice and compare every entry; ``verify`` compares a student's saved
workbook with it; the answer key is the ledger printed.  The layout code writes a
formula and registers its entry in the same call, so the two cannot drift apart.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Iterator
from dataclasses import asdict, dataclass

__all__ = ["ENGINE_REL_TOL", "ENGINE_ABS_TOL", "LedgerEntry", "Ledger", "values_agree"]

Cell = tuple[str, str]
"""A cell of the workbook: (sheet, coordinate) such as ('Swing 24', 'E7')."""

ENGINE_REL_TOL = 1e-9
"""Agreement required between a spreadsheet engine and the core."""

ENGINE_ABS_TOL = 1e-12
"""Absolute floor of that agreement, for values near zero."""


@dataclass(frozen=True)
class LedgerEntry:
    """One computed cell.

    sheet, cell : where it is ('Swing 24', 'E7')
    name        : the workbook-scope defined name it belongs to ('dk_24'), or ''
    index       : its 0-based position inside that name's range (0 for single cells)
    formula     : the formula written there ('=C7-D7')
    expected    : the core's value (float), or a text the cell must show
    quantity    : what number it is, a name of `workbook.writing.quantities.QUANTITIES`
                  ('heading', 'residual_sq', 'coefficient', …; `workbook.writing.layout.Sheet`
                  refuses any other); grading takes the tolerance from it
    equation    : the thesis equation it implements ('6.9'), or ''
    answer      : True if a student must fill this cell in an exercise
    """

    sheet: str
    cell: str
    name: str
    index: int
    formula: str
    expected: float | str
    quantity: str
    equation: str = ""
    answer: bool = True

    def __init__(self, sheet: str, cell: str, name: str, index: int, formula: str,
                 expected: float | str, quantity: str, equation: str = "",
                 answer: bool = True) -> None:
        # The generated frozen __init__ sets each field through object.__setattr__; a
        # workbook makes over a thousand entries, so they are stored directly.
        fields = self.__dict__
        fields["sheet"], fields["cell"], fields["name"], fields["index"] = sheet, cell, name, index
        fields["formula"], fields["expected"], fields["quantity"] = formula, expected, quantity
        fields["equation"], fields["answer"] = equation, answer


def values_agree(found: object, expected: float | str,
                 rel_tol: float = ENGINE_REL_TOL, abs_tol: float = ENGINE_ABS_TOL) -> bool:
    """True when ``found`` equals ``expected`` within the tolerances (texts compare exactly)."""
    if isinstance(expected, str):
        return isinstance(found, str) and found.strip() == expected.strip()
    if isinstance(found, bool) or not isinstance(found, int | float):
        return False
    if not math.isfinite(found):
        return False
    return math.isclose(float(found), float(expected), rel_tol=rel_tol, abs_tol=abs_tol)


class Ledger:
    """An ordered collection of `LedgerEntry`, addressable by sheet/cell and by name."""

    def __init__(self, entries: Iterable[LedgerEntry] = ()) -> None:
        self._entries: list[LedgerEntry] = []
        self._by_cell: dict[tuple[str, str], LedgerEntry] = {}
        self._given: list[str] = []
        self._groups: dict[tuple[str, str, str], list[LedgerEntry]] | None = None
        self._by_name: dict[str, list[LedgerEntry]] | None = None
        self._reads: dict[Cell, tuple[LedgerEntry, ...]] = {}
        for entry in entries:
            self.add(entry)

    def add(self, entry: LedgerEntry) -> LedgerEntry:
        key = (entry.sheet, entry.cell)
        if key in self._by_cell:
            raise ValueError(f"ledger already has {entry.sheet}!{entry.cell}")
        self._entries.append(entry)
        self._by_cell[key] = entry
        self._groups = self._by_name = None
        if self._reads:
            self._reads.clear()
        return entry

    def __iter__(self) -> Iterator[LedgerEntry]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)

    def at(self, sheet: str, cell: str) -> LedgerEntry:
        return self._by_cell[(sheet, cell)]

    def named(self, name: str) -> list[LedgerEntry]:
        """The entries of one defined name, in range order."""
        if self._by_name is None:
            self._by_name = {}
            for e in sorted(self._entries, key=lambda e: e.index):
                if e.name:
                    self._by_name.setdefault(e.name, []).append(e)
        return list(self._by_name.get(name, ()))

    def names(self) -> list[str]:
        return sorted({e.name for e in self._entries if e.name})

    def declare_given(self, name: str) -> None:
        """Record that the defined name ``name`` holds given data of a student's exercise
        (the measured δ, the sensor readings, the per-student parameters)."""
        if name not in self._given:
            self._given.append(name)

    @property
    def given_names(self) -> tuple[str, ...]:
        """The defined names of the given data, in the order the builders declared them:
        what copy detection fingerprints (`workbook.reading.submission.fingerprint_of`)."""
        return tuple(self._given)

    def answers(self) -> list[LedgerEntry]:
        return [e for e in self._entries if e.answer]

    # -- dependencies, read from the formulas ----------------------------------------
    def reads(self, entry: LedgerEntry) -> list[LedgerEntry]:
        """The entries ``entry``'s formula reads (through cell and range references and
        defined names), in the formula's order; cells that are no entry (the given data)
        are not listed."""
        cell = (entry.sheet, entry.cell)
        if cell not in self._reads:  # parsed once per entry: follow-through asks often
            found = (self._by_cell.get(read) for read in self._read_cells(entry))
            self._reads[cell] = tuple(dict.fromkeys(e for e in found if e is not None))
        return list(self._reads[cell])

    def dependency_graph(self) -> dict[Cell, tuple[Cell, ...]]:
        """Every entry's cell → the cells of the entries it reads (`reads`)."""
        return {(e.sheet, e.cell): tuple((r.sheet, r.cell) for r in self.reads(e))
                for e in self._entries}

    def array_position(self, entry: LedgerEntry) -> int:
        """The position (row by row) of ``entry`` in its array formula's range: entries
        of one name on one sheet sharing one formula form the array (0 for a single
        cell)."""
        if self._groups is None:
            self._groups = {}
            for e in self._entries:
                self._groups.setdefault((e.sheet, e.name, e.formula), []).append(e)
        group = self._groups[(entry.sheet, entry.name, entry.formula)]
        return sorted(group, key=lambda e: e.index).index(entry) if len(group) > 1 else 0

    def name_cells(self, name: str) -> list[Cell]:
        """The cells of a defined name the ledger knows, in range order."""
        return [(e.sheet, e.cell) for e in self.named(name)]

    def _read_cells(self, entry: LedgerEntry) -> list[Cell]:
        from openpyxl.utils import get_column_letter, range_boundaries

        from .formulas import FormulaError, references

        try:
            refs = references(entry.formula)
        except FormulaError:
            return []
        cells: list[Cell] = []
        for ref in refs:
            if ref.name:
                cells += self.name_cells(ref.name)
                continue
            sheet = ref.sheet or entry.sheet
            if ":" not in ref.ref:
                cells.append((sheet, ref.ref))
                continue
            min_col, min_row, max_col, max_row = range_boundaries(ref.ref)
            cells += [(sheet, f"{get_column_letter(c)}{r}")
                      for r in range(min_row, max_row + 1) for c in range(min_col, max_col + 1)]
        return cells

    def to_json(self) -> str:
        return json.dumps([asdict(e) for e in self._entries], ensure_ascii=False, indent=1)

    @classmethod
    def from_json(cls, text: str) -> Ledger:
        return cls(LedgerEntry(**item) for item in json.loads(text))
