"""The Turn error sheet: written as registered formulas, and an exercise that hides them."""

from __future__ import annotations

import openpyxl
import pytest

from compass.scenario import load_scenario
from compass.turn import turn_reading
from tests.conftest import THESIS_TEMPLATE
from workbook.writing.build import build_workbook, write_workbook
from workbook.writing.styles import ANSWER


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(THESIS_TEMPLATE)


@pytest.fixture(scope="module", params=["solution", "exercise"])
def built(request, scenario, tmp_path_factory):
    result = build_workbook(scenario, mode=request.param)
    path = write_workbook(result, tmp_path_factory.mktemp(request.param) / "w.xlsx")
    return result, openpyxl.load_workbook(path)


def _turn_entries(ledger):
    return [e for e in ledger if e.sheet == "Turn error"]


def test_every_turn_answer_is_a_formula_or_an_empty_answer_cell(built):
    result, wb = built
    entries = _turn_entries(result.ledger)
    assert len(entries) == 13 + 25 * 2 and all(e.answer for e in entries)
    for e in entries:
        cell = wb[e.sheet][e.cell]
        if result.mode == "exercise":
            assert cell.value is None and cell.style == ANSWER
        else:
            assert cell.value == e.formula and cell.value.startswith("=")


def test_the_ledger_holds_the_cores_values(built, scenario):
    result, _ = built
    by_name = {(e.name, e.index): e.expected for e in result.ledger}
    incl = scenario.field.inclination_deg
    for i, psi in enumerate(range(0, 361, 15)):
        assert by_name[("turn_table_reading", i)] == turn_reading(30.0, psi, incl).reading_deg
    assert by_name[("turn_error", 0)] == turn_reading(30.0, 0.0, incl).error_deg


def test_the_exercise_prints_no_answer(scenario, tmp_path):
    result = build_workbook(scenario, mode="exercise")
    wb = openpyxl.load_workbook(write_workbook(result, tmp_path / "exercise.xlsx"))
    numbers = {round(e.expected, 3) for e in _turn_entries(result.ledger)
               if isinstance(e.expected, float) and abs(e.expected) > 1e-6}
    ws = wb["Turn error"]
    shown = {round(c.value, 3) for row in ws.iter_rows() for c in row
             if isinstance(c.value, float)}
    texts = " ".join(str(c.value) for row in ws.iter_rows() for c in row
                     if isinstance(c.value, str))
    assert not numbers & shown
    assert not any(f"{n:.0f}°" in texts for n in (312, 270, 315))
