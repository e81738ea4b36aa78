"""The Errata sheet shows every erratum of compass.errata in the workbook's language."""

from __future__ import annotations

import pytest

from compass.errata import ERRATA
from compass.scenario import load_scenario
from tests.conftest import THESIS_TEMPLATE
from workbook.writing.build import build_workbook
from workbook.writing.i18n import label


@pytest.mark.parametrize("lang", ["en", "cs"])
def test_every_erratum_is_on_the_sheet_in_the_workbook_language(lang):
    built = build_workbook(load_scenario(THESIS_TEMPLATE), lang=lang)
    ws = built.workbook.worksheets[-1]
    texts = {str(c.value) for row in ws.iter_rows() for c in row if isinstance(c.value, str)}
    for erratum in ERRATA:
        assert erratum.key in texts, erratum.key
        for field in ("correct", "how_it_shows"):
            assert erratum.text(field, lang) in texts, (erratum.key, field, lang)
    other = "en" if lang == "cs" else "cs"
    assert not any(e.text("how_it_shows", other) in texts for e in ERRATA)


@pytest.mark.parametrize("lang", ["en", "cs"])
def test_an_exercise_lists_each_erratum_in_one_line(lang):
    built = build_workbook(load_scenario(THESIS_TEMPLATE), lang=lang, mode="exercise")
    ws = built.workbook.worksheets[-1]
    texts = {str(c.value) for row in ws.iter_rows() for c in row if isinstance(c.value, str)}
    for erratum in ERRATA:
        assert erratum.key in texts and erratum.text("summary", lang) in texts, erratum.key
        assert erratum.text("how_it_shows", lang) not in texts
    # The note sends the student to the solution workbook (a student has no docs/ folder).
    assert label("errata.exercise_note", lang) in texts
