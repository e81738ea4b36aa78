"""The 3-D calibration sheet in a solution and in an exercise (values: the LibreOffice
cross-check, tests/workbook/test_libreoffice_crosscheck.py)."""

from __future__ import annotations

import openpyxl
import pytest
from openpyxl.worksheet.formula import ArrayFormula

from compass.calibration import solve_calibration
from compass.scenario import load_scenario
from tests.conftest import THESIS_TEMPLATE
from workbook.writing.build import build_workbook, write_workbook

EXERCISE_ANSWERS = 9 + 9 + 3 + 1 + 3 + 3 + 9 + 40 + 2  # LINEST, M, p, q, V, k/det/B, A, |c|, ε/fitness


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(THESIS_TEMPLATE)


def _cells(wb, name):
    sheet, ref = wb.defined_names[name].attr_text.split("!")
    cells = wb[sheet.strip("'")][ref.replace("$", "")]
    return [c for row in cells for c in row] if isinstance(cells, tuple) else [cells]


@pytest.mark.parametrize("lang, title", [("en", "3-D calibration"), ("cs", "3D kalibrace")])
def test_the_solution_sheet_has_the_fit_charts_and_comparison(scenario, lang, title, tmp_path):
    built = build_workbook(scenario, lang=lang)
    wb = openpyxl.load_workbook(write_workbook(built, tmp_path / "s.xlsx"))
    ws = wb[title]
    assert len(ws._charts) == 2
    linest = ws[wb.defined_names["cal_linest"].attr_text.split("!")[1].split(":")[0].replace("$", "")]
    assert isinstance(linest.value, ArrayFormula) and "LINEST(" in linest.value.text
    study = solve_calibration(scenario)
    assert [c.value for c in _cells(wb, "cal_x")] == list(study.run.samples[:, 0])
    assert "cal_3d_rms" in wb.defined_names and "cal_swing_rms" in wb.defined_names


def test_the_exercise_leaves_the_fit_to_the_student(scenario, tmp_path):
    built = build_workbook(scenario, mode="exercise")
    answers = [e for e in built.ledger if e.sheet == "3-D calibration" and e.answer]
    assert len(answers) == EXERCISE_ANSWERS
    wb = openpyxl.load_workbook(write_workbook(built, tmp_path / "e.xlsx"))
    ws = wb["3-D calibration"]
    assert all(ws[e.cell].value is None for e in answers)
    assert "cal_3d_rms" not in wb.defined_names and "cal_hard" not in wb.defined_names
    # The samples are given and the design columns worked, for the student's LINEST.
    assert all(isinstance(c.value, float) for c in _cells(wb, "cal_z"))
    assert all(str(c.value).startswith("=") for c in _cells(wb, "cal_u1"))
