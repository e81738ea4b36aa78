"""A `CellResult` is a named tuple, and a report crosses from a worker process unchanged.

Verification makes one result per answer cell (160 000 for a class of 300); a worker
sends a report's cells as plain tuples (`workbook.classwork.verify._packed`) and the main
process makes them results again (`_unpacked`): the reports, the gradebook and the
annotated copies must not tell a report that travelled from one made where it is read.
"""

from __future__ import annotations

import pickle

import pytest

from workbook.classwork.report import CellResult, SubmissionReport
from workbook.classwork.rubric import BlockScore
from workbook.classwork.verify import _packed, _unpacked

ARGS = ("K_24", 3, "heading", "Swing 24", "C8", 12.5, 12.75, "wrong", "off by +0.25", "6.2",
        ("coef_24",))


def test_fields_by_name_and_defaults():
    made = CellResult(*ARGS[:8])
    assert (made.name, made.index, made.sheet, made.cell) == ("K_24", 3, "Swing 24", "C8")
    assert (made.expected, made.found, made.status) == (12.5, 12.75, "wrong")
    assert (made.reason, made.equation, made.upstream) == ("", "", ())
    assert made._replace(status="consistent").status == "consistent"
    assert made.status == "wrong"


def test_a_result_cannot_be_changed():
    made = CellResult(*ARGS)
    with pytest.raises(AttributeError):
        made.status = "right"  # type: ignore[misc]


def test_a_report_crosses_processes_equal_field_by_field():
    cells = [CellResult(*ARGS), CellResult("y_24", 0, "deviation", "Swing 24", "E5", 0.5, None,
                                           "missing", "empty")]
    report = SubmissionReport("a.xlsx", "flagged", "101", "Jiří", "v1", cells,
                              ["data of student 102 (Eva)"], against="key of student 102",
                              lang="cs", data_owner="102",
                              scores=[BlockScore("swing_24", ("K_24", "y_24"), 2.0, 2,
                                                 {"wrong": 1, "missing": 1})])
    travelled = _unpacked(pickle.loads(pickle.dumps(_packed(report))))
    assert travelled == report
    assert all(type(c) is CellResult for c in travelled.cells)
    assert [c.upstream for c in travelled.cells] == [("coef_24",), ()]
    assert travelled.points == report.points and travelled.max_points == report.max_points
