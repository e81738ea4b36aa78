"""The rubric: blocks of defined names, their points, and the class template's [rubric]."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from compass.errors import TemplateError
from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT
from workbook.classwork.rubric import DEFAULT_RUBRIC, load_rubric, parse_rubric, score_blocks
from workbook.writing.build import build_workbook


def test_the_class_template_spells_out_the_default_of_100_points():
    assert load_rubric(ROOT / "templates" / "class-exercise.toml") == DEFAULT_RUBRIC
    # every answer a class exercise grades today lies in a listed block: no block of its own
    variant = draw_variant(load_class_template(ROOT / "templates" / "class-exercise.toml"),
                           2024, "101")
    ledger = build_workbook(variant.scenario, mode="exercise").ledger
    answers = [e.name for e in ledger.answers()]
    blocks = {b.key: b for b in DEFAULT_RUBRIC.blocks(answers)}
    assert sum(b.points for b in blocks.values()) == 100
    listed = {n.replace("{n}", s) for r in DEFAULT_RUBRIC.rules for n in r.names
              for s in ("24", "12", "8", "4")}
    assert set(answers) <= listed
    # the sheets: 4 swings × 16, 3-D calibration 10, Azimuth 12, SCU 6, Turn error 8
    by_sheet: dict[str, float] = {}
    sheet_of = {e.name: e.sheet for e in ledger.answers()}
    for b in blocks.values():
        by_sheet[sheet_of[b.names[0]]] = by_sheet.get(sheet_of[b.names[0]], 0) + b.points
    assert by_sheet == {"Swing 24": 16, "Swing 12": 16, "Swing 8": 16, "Swing 4": 16,
                        "3-D calibration": 10, "Azimuth": 12, "SCU": 6, "Turn error": 8}
    # understanding above copying a column: the 7 coefficients outweigh the 25 cells of K,
    # the turn error at the set heading its table of 50 cells
    assert blocks["trendline_24"].points > blocks["K_24"].points
    assert blocks["turn_heading"].points > blocks["turn_table"].points
    # answers no longer graded (checks the exercise computes itself) are in no block
    assert not {"CA_check", "scu_recovered"} & {n for r in DEFAULT_RUBRIC.rules for n in r.names}


def test_points_are_shared_by_the_right_and_consistent_cells_of_a_block():
    rubric = parse_rubric({"other": 2, "trend_{n}": {"names": ["coef_{n}"], "points": 6}})
    cells = [SimpleNamespace(name="coef_8", status=s)
             for s in ("right", "consistent", "wrong", "missing", "right", "right")]
    cells.append(SimpleNamespace(name="pitch", status="wrong"))
    scores = {s.key: s for s in score_blocks(cells, rubric)}
    assert scores["trend_8"].points == pytest.approx(6 * 4 / 6)
    assert scores["pitch"].max_points == 2 and scores["pitch"].points == 0


@pytest.mark.parametrize("section, message", [
    ({"x": {"points": -1}}, "points must be a number >= 0"),
    ({"x": {"names": "pitch"}}, "expected points"),
    ({"x": {"names": [], "points": 1}}, "names must be a list"),
    ({"other": 1}, "no block"),
])
def test_a_bad_rubric_is_refused_naming_the_entry(section, message):
    with pytest.raises(TemplateError, match=message):
        parse_rubric(section)
