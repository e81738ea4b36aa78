"""The defined names exist with the sizes docs/workbook-names.md gives, and the doc
documents every name the workbook has (a new name without a line there fails here)."""

from __future__ import annotations

import re

import openpyxl
import pytest
from openpyxl.utils.cell import range_boundaries

from compass.scenario import load_scenario
from tests.conftest import ROOT, THESIS_TEMPLATE
from workbook.writing.build import build_workbook, write_workbook

DOC = ROOT / "docs" / "workbook-names.md"
SWING_COLUMNS = ("psi", "delta", "K", "y", "L", "dk", "dk2")
SWING_SCALARS = ("total_error", "variance", "std_dev", "efficiency", "residual_rms",
                 "residual_max", "deviation_std", "reduction")
IDENTITY = {"student_id": "1", "student_name": "Jana Nováková", "variant_id": "v1",
            "class_seed": "7"}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    scenario = load_scenario(THESIS_TEMPLATE)
    result = build_workbook(scenario, mode="exercise", identity=IDENTITY)
    path = write_workbook(result, tmp_path_factory.mktemp("names") / "names.xlsx")
    return result, openpyxl.load_workbook(path)


def _size(wb, name: str) -> tuple[int, int]:
    ref = wb.defined_names[name].attr_text.split("!")[1]
    min_col, min_row, max_col, max_row = range_boundaries(ref.replace("$", ""))
    return max_row - min_row + 1, max_col - min_col + 1


def _documented(headings) -> set[str]:
    text = DOC.read_text(encoding="utf-8")
    names = set()
    for line in text.splitlines():
        if not line.startswith("| `"):
            continue
        first_cell = line.split("|")[1]
        for token in re.findall(r"`([A-Za-z_][A-Za-z0-9_]*)`", first_cell):
            if token.endswith("_N"):
                names.update(f"{token[:-2]}_{n}" for n in headings)
            else:
                names.add(token)
    return names


def test_swing_names_have_the_documented_sizes(built):
    result, wb = built
    for n in result.results.scenario.swing.headings:
        rows = n + 1  # 0° … 360° inclusive, 25 rows for 24 headings (appendix 2)
        for stem in SWING_COLUMNS:
            assert _size(wb, f"{stem}_{n}") == (rows, 1), f"{stem}_{n}"
        assert _size(wb, f"coef_{n}") == (7, 1)
        for stem in SWING_SCALARS:
            assert _size(wb, f"{stem}_{n}") == (1, 1), f"{stem}_{n}"
    assert _size(wb, "psi_24") == (25, 1)


def test_matrix_and_vector_names(built):
    _, wb = built
    for name in ("A_pitch", "A_roll", "A_matrix", "C_matrix", "CA_check"):
        assert _size(wb, name) == (3, 3)
    for name in ("field_body", "field_level", "scu_bridge", "scu_equalised"):
        assert _size(wb, name) == (1, 3)


def test_every_defined_name_is_documented(built):
    _, wb = built
    headings = built[0].results.scenario.swing.headings
    missing = sorted(set(wb.defined_names) - _documented(headings))
    assert not missing, f"add these to docs/workbook-names.md: {missing}"


@pytest.fixture(scope="module")
def solution_names() -> set[str]:
    return set(build_workbook(load_scenario(THESIS_TEMPLATE)).names)


def test_every_documented_core_name_exists(built, solution_names):
    # The doc must not promise names the workbooks lack (efficiency_printed_4 is
    # documented as absent for the interpolating swing). The Methods names exist in the
    # solution only (workbook.writing.build.SOLUTION_ONLY), the identity names in the exercise.
    _, wb = built
    headings = built[0].results.scenario.swing.headings
    made = set(wb.defined_names) | solution_names
    absent = sorted(_documented(headings) - made - {"efficiency_printed_4"})
    assert not absent, f"documented but not in the workbooks: {absent}"


def test_an_exercise_has_the_solution_names_but_the_methods_sheet(built, solution_names):
    result, wb = built
    assert "Methods" not in wb.sheetnames
    exercise = set(wb.defined_names) - set(IDENTITY)
    assert exercise <= solution_names
    left_out = solution_names - exercise
    # The Methods sheet's names, the calibration sheet's simulated truth, and the noise seed
    # (a setting of the tool, not a datum the student computes with); and the geomagnetic
    # model's field beside the printed one, whose inclination an exercise hides.
    calibration_truth = ("cal_3d_", "cal_swing_", "cal_hard", "cal_soft", "cal_harm",
                         "cal_horizontal", "cal_vertical")
    model_check = {"inclination_model", "declination_model", "field_total_model",
                   "inclination_error"}
    assert left_out and all(n.startswith(("harm_", "cheb_", "grid_", "fitted_rms_",
                                          *calibration_truth))
                            for n in left_out - {"noise_seed"} - model_check)
    assert "noise_seed" in left_out


def test_names_are_workbook_scope(built):
    _, wb = built
    for ws in wb.worksheets:
        assert not ws.defined_names, f"sheet-scope names on {ws.title}"
