"""A student's expectations, made from the class's answer cells, and their grading.

`Expectation.with_value` makes a class key's expectations for every submission without
the frozen dataclass's per-field ``object.__setattr__``; it must give what
``dataclasses.replace`` gives.  `grade_value` grades a saved float against a float
without classifying it first; the verdicts are checked here against the tolerance rule
of `workbook.classwork.grading.Tolerance` (``|found − expected| <= max(rel·|expected|, abs)``),
computed in the test.
"""

from __future__ import annotations

import math
from dataclasses import FrozenInstanceError, replace

import pytest

from workbook.classwork.grading import Expectation, grade_value, tolerance_for

CELL = Expectation("dk_24", 3, "residual", 0.0, "Swing 24", "H8", "6.12", "=F8-A8")


def test_with_value_equals_replace():
    made = CELL.with_value(0.125)
    assert made == replace(CELL, value=0.125) and hash(made) == hash(replace(CELL, value=0.125))
    assert vars(made) == vars(replace(CELL, value=0.125))
    assert CELL.value == 0.0  # the class's cell is left as it was
    with pytest.raises(FrozenInstanceError):
        made.value = 1.0


@pytest.mark.parametrize("found", [0.125, 0.1254, 0.1256, 0.126, -0.125, 1e300,
                                   math.nan, math.inf, -math.inf, 0.125000001])
def test_a_float_is_graded_by_the_tolerance_rule(found):
    e = CELL.with_value(0.125)
    tol = tolerance_for(e.name, e.index, e.quantity)
    status, reason = grade_value(e, found)
    if not math.isfinite(found):
        assert (status, reason) == ("missing", "not a number")
    elif abs(found - 0.125) <= max(tol.rel * 0.125, tol.abs):
        assert (status, reason) == ("right", "")
    else:
        assert (status, reason) == ("wrong", f"off by {found - 0.125:+.3g}")


def test_other_values_take_the_general_path():
    e = CELL.with_value(5.0)
    assert grade_value(e, 5) == ("right", "")  # an integer cell
    assert grade_value(e, True)[0] == "missing"  # a logical value is no number
    assert grade_value(e, None) == ("missing", "empty")
    assert grade_value(CELL.with_value("yes"), " yes ") == ("right", "")
