"""The formula evaluator as a third engine, and the ledger's dependency graph.

Every ledger formula of the thesis workbook, of an exercise and of a class exercise is
evaluated by `workbook.writing.formulas` on the core's expected values of the cells it reads
(and the workbook's own given cells), and must give the core's expected value within
the engine tolerance the LibreOffice cross-check uses (ENGINE_REL_TOL, ENGINE_ABS_TOL).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from openpyxl.utils import get_column_letter, range_boundaries

from compass.scenario import load_scenario
from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT, THESIS_TEMPLATE
from workbook.writing.build import build_workbook
from workbook.writing.formulas import (
    FormulaError,
    Ref,
    cell_value,
    column_form,
    evaluate,
    filled_down,
    references,
)
from workbook.writing.ledger import ENGINE_ABS_TOL, ENGINE_REL_TOL

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
COLUMN_ULPS = 2
"""A column evaluated at once against each of its rows alone (12 orders of magnitude below
any grading tolerance)."""


class _Expected:
    """Resolver: the core's expected value for a ledger cell, the written value otherwise."""

    def __init__(self, built) -> None:
        self.ledger, self.wb = built.ledger, built.workbook

    def cells(self, sheet, ref):
        min_col, min_row, max_col, max_row = range_boundaries(ref)
        out = np.empty((max_row - min_row + 1, max_col - min_col + 1))
        for r in range(min_row, max_row + 1):
            for c in range(min_col, max_col + 1):
                coordinate = f"{get_column_letter(c)}{r}"
                try:
                    value = self.ledger.at(sheet, coordinate).expected
                except KeyError:
                    value = self.wb[sheet][coordinate].value
                    if isinstance(value, str) and value.startswith("="):
                        # a given input that is a formula (=inclination on Turn error)
                        value = cell_value(evaluate(value, sheet, self), 0)
                out[r - min_row, c - min_col] = value if isinstance(value, int | float) else np.nan
        return out

    def name(self, name):
        (sheet, ref), = list(self.wb.defined_names[name].destinations)
        return self.cells(sheet, ref.replace("$", ""))


def _builds():
    thesis = load_scenario(THESIS_TEMPLATE)
    student = draw_variant(load_class_template(CLASS_TEMPLATE), 2024, "101").scenario
    return {"thesis solution": build_workbook(thesis, mode="solution"),
            "thesis exercise": build_workbook(thesis, mode="exercise"),
            "class exercise": build_workbook(student, mode="exercise", lang="cs")}


@pytest.fixture(scope="module")
def builds():
    return _builds()


@pytest.mark.parametrize("which", ["thesis solution", "thesis exercise", "class exercise"])
def test_every_ledger_formula_evaluates_to_the_core_value(builds, which):
    built = builds[which]
    resolver = _Expected(built)
    checked, disagree = 0, []
    for entry in built.ledger:
        if isinstance(entry.expected, str):
            continue
        if built.mode == "exercise" and not entry.answer:
            # the given data (δ) of an exercise are values; the formula behind them reads
            # the hidden model, which an exercise does not carry
            continue
        value = cell_value(evaluate(entry.formula, entry.sheet, resolver),
                           built.ledger.array_position(entry))
        checked += 1
        if not math.isclose(value, float(entry.expected), rel_tol=ENGINE_REL_TOL,
                            abs_tol=ENGINE_ABS_TOL):
            disagree.append((entry.sheet, entry.cell, entry.formula[:60], value, entry.expected))
    assert disagree == []
    answers = sum(not isinstance(e.expected, str) for e in built.ledger.answers())
    assert checked >= answers and checked > 400


def test_spreadsheet_precedence_and_functions():
    class Nothing:
        def cells(self, sheet, ref):
            raise AssertionError(ref)

        def name(self, name):
            raise AssertionError(name)

    def ev(text):
        return evaluate(text, "S", Nothing())

    # values a spreadsheet shows for these (Excel and LibreOffice alike)
    assert ev("=-2^2")[0, 0] == 4.0 and ev("=0-2^2")[0, 0] == -4.0
    assert ev("=2^3^2")[0, 0] == 64.0
    assert ev("=MOD(-30,360)")[0, 0] == 330.0
    assert ev("=DEGREES(ATAN2(1,-1))")[0, 0] == pytest.approx(-45.0)  # ATAN2(x, y)
    assert ev("=50%")[0, 0] == 0.5
    assert ev("={1,2,3}^{2}").tolist() == [[1.0, 4.0, 9.0]]
    assert ev("=INDEX({1,2;3,4},2,1)")[0, 0] == 3.0
    assert ev("=MMULT({1,2;3,4},TRANSPOSE({1,1}))").tolist() == [[3.0], [7.0]]
    assert ev("=STDEVP({2,4,4,4,5,5,7,9})")[0, 0] == 2.0
    # LINEST of an exact line y = 2x + 1 returns [slope, intercept]
    assert ev("=LINEST({3,5,7,9},{1,2,3,4})") == pytest.approx(np.array([[2.0, 1.0]]))
    # inverse and determinant of [[2, 1], [1, 1]] by hand: det 1, inverse [[1, −1], [−1, 2]]
    assert ev("=MINVERSE({2,1;1,1})") == pytest.approx(np.array([[1.0, -1.0], [-1.0, 2.0]]))
    assert ev("=MDETERM({2,1;1,1})")[0, 0] == pytest.approx(1.0)
    assert ev("=MMULT(MINVERSE({2,1;1,1}),{2,1;1,1})") == pytest.approx(np.eye(2))
    # IF takes one branch; an exercise's check shows "" (text: NaN here) until computable
    assert ev('=IF(COUNT({1,2})<2,"",5)')[0, 0] == 5.0
    assert math.isnan(ev('=IF(COUNT({1,2})<3,"",5)')[0, 0])
    assert ev("=IF(0,1/0,7)")[0, 0] == 7.0
    assert ev("=DEGREES(ASIN(0.5))")[0, 0] == pytest.approx(30.0)
    with pytest.raises(FormulaError):
        ev("=VLOOKUP(1,{1},2)")


def test_a_formula_filled_down_moves_the_rows_without_a_dollar():
    # what a spreadsheet writes when the cell is copied 3 rows down (fill handle, Ctrl+D)
    assert filled_down("=$K$5*A5^6+K$6*$A5", 3) == "$K$5*A8^6+K$6*$A8"
    assert filled_down("='Swing 24'!C5 - D5", 2) == "'Swing 24'!C7-D7"
    assert filled_down("=SUM(B5:B7)", 1) == "SUM(B6:B8)"
    assert column_form("=$K$5*A5^6+MOD(A6,360)", 25) == "=$K$5*A5:A29^6+MOD(A6:A30,360)"
    # a range, a name, an aggregate, IF or an array constant is no element-by-element column
    for formula in ("=SUM(B5:B7)", "=dk_24*2", "=MAX(A5,B5)", '=IF(A5>0,A5,"")', "=A5*{1,2}"):
        assert column_form(formula, 3) is None, formula


@pytest.mark.parametrize("which", ["thesis solution", "class exercise"])
def test_a_column_of_filled_down_formulas_evaluates_as_each_row_alone(builds, which):
    """Follow-through evaluates a run of rows filled down from one formula (y, L, δk of a
    swing) as one column: each row of it must be what that row's own formula gives."""
    built = builds[which]
    resolver = _Expected(built)
    runs: dict[tuple[str, str], list] = {}
    for entry in built.ledger:
        if entry.name and built.ledger.array_position(entry) == 0:
            runs.setdefault((entry.sheet, entry.name), []).append(entry)
    columns = 0
    for (sheet, _), entries in runs.items():
        first = entries[0]
        start = int(first.cell.lstrip("ABCDEFGHIJKLMNOPQRSTUVWXYZ"))
        if len(entries) < 2 or any(filled_down(first.formula, k) != filled_down(e.formula, 0)
                                   for k, e in enumerate(entries)):
            continue
        form = column_form(first.formula, len(entries))
        if form is None:
            continue
        column = evaluate(form, sheet, resolver)
        alone = [cell_value(evaluate(e.formula, sheet, resolver), 0) for e in entries]
        assert column.shape == (len(entries), 1)
        # numpy may take another loop for a column than for one value (x² by SIMD or by
        # libm): the same to within COLUMN_ULPS units in the last place
        np.testing.assert_array_max_ulp(column[:, 0], np.array(alone), maxulp=COLUMN_ULPS)
        assert int(entries[-1].cell.lstrip("ABCDEFGHIJKLMNOPQRSTUVWXYZ")) == \
            start + len(entries) - 1
        columns += 1
    assert columns >= 8  # y, L, δk, δk² of each swing, the turn error's columns …


def test_references_cover_cells_ranges_sheets_and_names():
    refs = references("='Swing 24'!$K$5*A5^6+SUM(dk2_24)+B1:B3+ROW($A$1:$A$360)")
    assert refs == [Ref("Swing 24", "K5"), Ref("", "A5"), Ref(name="dk2_24"), Ref("", "B1:B3")]


def test_dependency_graph_has_the_hand_checked_edges(builds):
    """Edges read off the thesis workbook's layout (docs/workbook-tour.md): y of a row is
    the trendline (eq. 6.8) of that row's ψ, L = K − y (eq. 6.9), δk = L − ψ (eq. 6.10)."""
    ledger = builds["thesis solution"].ledger
    graph = ledger.dependency_graph()
    y = ledger.named("y_24")[2]
    assert set(graph[(y.sheet, y.cell)]) == {("Swing 24", f"K{r}") for r in range(5, 12)}
    assert [e.name for e in ledger.reads(y)] == ["coef_24"] * 7
    L = ledger.named("L_24")[2]
    assert [(e.name, e.index) for e in ledger.reads(L)] == [("K_24", 2), ("y_24", 2)]
    dk = ledger.named("dk_24")[2]
    assert [(e.name, e.index) for e in ledger.reads(dk)] == [("L_24", 2)]
    total = ledger.named("total_error_24")[0]
    assert {e.name for e in ledger.reads(total)} == {"dk2_24"} and len(ledger.reads(total)) == 25
    heading = ledger.named("heading_magnetic")[0]
    assert {e.name for e in ledger.reads(heading)} == {"field_level"}
    matrix = ledger.named("A_matrix")[0]
    assert {e.name for e in ledger.reads(matrix)} == {"A_roll", "A_pitch"}
    pitch_row = ledger.named("A_pitch")[0]
    assert [e.name for e in ledger.reads(pitch_row)] == ["pitch"]
    # the given columns are no entries: the trendline reads only given data
    coef = ledger.named("coef_24")[0]
    assert [e.name for e in ledger.reads(coef)] == ["delta_24"] * 25
    assert ledger.reads(ledger.named("coef_24")[0]) == \
        [e for e in ledger.named("delta_24")]
    assert ledger.array_position(ledger.named("coef_4")[2]) == 0  # K7:K11 of K5:K11
