"""Grading one answer: the tolerance by kind of quantity, and right / wrong / missing.

A found value is *right* when it lies within the tolerance of its kind of quantity
(`TOLERANCES`, justified in ``docs/teaching-guide.md``; the kind is the one its ledger
quantity has in `workbook.writing.quantities.QUANTITIES`), *wrong* otherwise, and
*missing* when it is no number at all: empty, text, a logical value, or an error value
such as ``#DIV/0!`` (the reason says which).
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

from openpyxl.cell.cell import Cell

from ..writing.quantities import Quantity, is_quantity, quantity_named

__all__ = [
    "Tolerance",
    "TOLERANCES",
    "ERROR_VALUES",
    "Expectation",
    "quantity_of",
    "quantity_kind",
    "tolerance_for",
    "grade_value",
    "grade_found",
]


@dataclass(frozen=True)
class Tolerance:
    """``found`` is right when ``|found − expected| <= max(rel·|expected|, abs)``."""

    rel: float
    abs: float
    why: str

    def admits(self, found: float, expected: float) -> bool:
        """Whether ``found`` is right for ``expected`` under this tolerance."""
        return abs(found - expected) <= max(self.rel * abs(expected), self.abs)


TOLERANCES: dict[str, Tolerance] = {
    "angle": Tolerance(0.0, 5e-4,
                       "ψ, δ, K, y, L, δk in degrees: a value typed to 3 decimals is right"),
    "angle_squared": Tolerance(1e-3, 1e-3,
                               "δk² in degrees²: a δk within 5e-4° (|δk| ≤ 1°) squared"),
    "coefficient": Tolerance(5e-6, 0.0,
                             "trendline coefficients: 6 significant digits, what the chart's "
                             "trendline equation shows; engines' LINEST agree to 1e-9; plus a "
                             "floor per basis function (see tolerance_for)"),
    "metric": Tolerance(1e-3, 1e-9,
                        "δc, variance, σ, η: 1e-3 relative; N = 24 instead of 25 is 4 % off"),
    "unit": Tolerance(0.0, 5e-6,
                      "rotation-matrix elements (|x| ≤ 1): a value typed to 5 decimals is right"),
    "physical": Tolerance(1e-4, 1e-6,
                          "field in A/m, voltages in mV, sensitivities: 4 significant digits"),
    "other": Tolerance(1e-6, 1e-9, "anything else"),
}
"""The grading tolerances by kind of quantity (docs/teaching-guide.md justifies them)."""

# A coefficient is also right when its contribution c·f(ψ) is within this many degrees
# wherever ψ lies on the swing (covers the unused powers, whose expected value is 0).
_COEFFICIENT_FLOOR_DEG = 1e-6

ERROR_VALUES = ("#NULL!", "#DIV/0!", "#VALUE!", "#REF!", "#NAME?", "#NUM!", "#N/A",
                "#GETTING_DATA", "#SPILL!", "#CALC!", "#FIELD!", "#BLOCKED!", "#UNKNOWN!")
"""The error values a spreadsheet saves in a cell (a cell holding one is *missing*)."""


@dataclass(frozen=True)
class Expectation:
    """One answer cell: its defined name and index in it, its quantity (a name of
    `workbook.writing.quantities.QUANTITIES`, or what a key of an older version wrote) and the
    expected value."""

    name: str
    index: int
    quantity: str
    value: float | str
    sheet: str = ""
    cell: str = ""
    equation: str = ""
    formula: str = ""
    """The key's formula of the cell ('' when unknown): what follow-through evaluates."""

    def with_value(self, value: float | str) -> Expectation:
        """This answer cell expecting ``value`` (a student's), equal to
        ``dataclasses.replace(self, value=value)``, made without the frozen dataclass's
        one ``object.__setattr__`` a field: a class key makes one per answer cell of
        every submission."""
        made = object.__new__(Expectation)
        fields = vars(made)
        fields.update(vars(self))
        fields["value"] = value
        return made


def quantity_of(name: str, quantity: str) -> Quantity | None:
    """The `Quantity` of an answer: the one its ledger entry names.  A key of an older
    version may carry a quantity no longer in `QUANTITIES` (or none): then the quantity
    the swing sheet's spec gives its defined name (``dk2_24`` → the δk² column), else
    None."""
    if is_quantity(quantity):
        return quantity_named(quantity)
    from ..writing.sheets.swing import quantity_of_name

    spec = quantity_of_name(name)
    return quantity_named(spec) if spec else None


def quantity_kind(name: str, quantity: str) -> str:
    """The kind of quantity (a key of `TOLERANCES`) of an answer (`quantity_of`)."""
    found = quantity_of(name, quantity)
    return found.kind if found else "other"


@functools.lru_cache(maxsize=8192)  # a pure function, asked once per graded cell of every file
def tolerance_for(name: str, index: int = 0, quantity: str = "") -> Tolerance:
    """The tolerance of one answer, by the kind of its quantity (`quantity_of`).  A
    coefficient at ``index`` gets an absolute floor of 1e-6° over the largest value its
    basis function reaches on a swing (`Quantity.basis_max`): 1e-6° / 360^k for the
    trendline's ψ^k, 1e-6° for a harmonic or Chebyshev term."""
    found = quantity_of(name, quantity)
    tol = TOLERANCES[found.kind if found else "other"]
    if found is not None and found.kind == "coefficient":
        return Tolerance(tol.rel, _COEFFICIENT_FLOOR_DEG / found.basis_max(index), tol.why)
    return tol


def _classify(value: Any, cell: Cell | None) -> tuple[str, str]:
    """('number', '') or ('missing', why) for a saved cell value."""
    if value is None or (isinstance(value, str) and not value.strip()):
        return "missing", "empty"
    if isinstance(value, bool):
        return "missing", f"a logical value ({value}), not a number"
    if isinstance(value, int | float):
        if not math.isfinite(value):
            return "missing", "not a number"
        return "number", ""
    if isinstance(value, str) and getattr(cell, "data_type", "") == "n":
        return "missing", "not a number"  # a numeric cell whose saved text is no number
    if isinstance(value, str):
        text = value.strip()
        if (cell is not None and cell.data_type == "e") or text.upper() in ERROR_VALUES \
                or text.startswith(("#", "Err:")):
            return "missing", f"error value {text}"
        return "missing", f"text {text[:40]!r}, not a number"
    return "missing", f"not a number ({type(value).__name__})"


def grade_value(expectation: Expectation, value: Any, cell: Cell | None = None) -> tuple[str, str]:
    """('right' | 'wrong' | 'missing', reason) for one found value."""
    return grade_found(tolerance_for(expectation.name, expectation.index, expectation.quantity),
                       expectation.value, value, cell)


def grade_found(tolerance: Tolerance, expected: float | str, value: Any,
                cell: Cell | None = None) -> tuple[str, str]:
    """`grade_value` with the answer's tolerance (`tolerance_for`) and expected value
    given: a class's graders look each cell's tolerance up once, not once a file."""
    if type(value) is float and type(expected) is float and math.isfinite(value):
        # the common case, a saved number against a number, graded as below without
        # classifying it
        if tolerance.admits(value, expected):
            return _RIGHT
        return "wrong", f"off by {value - expected:+.3g}"
    if isinstance(expected, str):
        ok = isinstance(value, str) and value.strip() == expected.strip()
        return _RIGHT if ok else (("missing", "empty") if value is None else ("wrong", ""))
    kind, why = _classify(value, cell)
    if kind == "missing":
        return "missing", why
    expected = float(expected)
    if tolerance.admits(float(value), expected):
        return _RIGHT
    return "wrong", f"off by {float(value) - expected:+.3g}"


_RIGHT = ("right", "")
