"""The texts of an exercise, as a student reads them: no words for the tool's user, Czech
in a Czech exercise (its equation column, its decimal commas, the Czech names of the
spreadsheet functions), and references rendered in the workbook's language."""

from __future__ import annotations

import re

import pytest

from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT
from workbook.writing.build import build_workbook
from workbook.writing.i18n import equation_text, label

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"

# Words that speak to whoever runs the tool, not to a student.
JARGON = ("seed", "semínko", "compass.errata", "compass.evaluation", "simulated", "simulov",
          "build again", "vytvořte znovu", "the core", "jádr", "docs/", "for you to find",
          "the whole workbook follows", "celý sešit se přepočítá")


@pytest.fixture(scope="module", params=["en", "cs"])
def exercise(request):
    variant = draw_variant(load_class_template(CLASS_TEMPLATE), 2025, "101")
    identity = {"student_id": "101", "student_name": "Jiří Nováček",
                "variant_id": variant.variant_id, "class_seed": "2025"}
    built = build_workbook(variant.scenario, lang=request.param, mode="exercise",
                           identity=identity)
    return request.param, built


def _texts(built):
    """(sheet, cell, text) of every text cell but the identity's and the formulas."""
    identity = {ref.split("!")[1].replace("$", "")
                for name, ref in built.names.items() if name in
                ("student_id", "student_name", "variant_id", "class_seed")}
    for ws in built.workbook.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                if (isinstance(cell.value, str) and not cell.value.startswith("=")
                        and not (ws is built.workbook.worksheets[0]
                                 and cell.coordinate in identity)):
                    yield ws.title, cell.coordinate, cell.value


def test_no_words_for_the_tools_user(exercise):
    _, built = exercise
    hits = [(s, c, t) for s, c, t in _texts(built) for word in JARGON
            if word in t.lower() and t not in ("class_seed",)]
    assert not hits, hits[:10]


def test_a_czech_exercise_has_a_czech_equation_column_and_subtitle(exercise):
    lang, built = exercise
    texts = [t for _, _, t in _texts(built)]
    if lang == "en":
        assert any(t.startswith("eq. ") for t in texts)
        return
    english = re.compile(r"\beq\.|\(corr\.\)|\(printed\)|\bsec\. |as printed|exercise\b")
    assert not [t for t in texts if english.search(t)], [t for t in texts if english.search(t)][:5]
    assert "Compass compensation exercise" not in texts
    assert label("readme.subtitle_exercise", "cs") in texts
    assert any(t.startswith("rov. ") and "(opravená)" in t for t in texts)


def test_czech_instructions_name_the_czech_functions_beside_the_english(exercise):
    lang, built = exercise
    if lang != "cs":
        return
    for _, _, text in _texts(built):
        for english, czech in (("LINEST", "LINREGRESE"), ("MMULT", "SOUČIN.MATIC"),
                               ("TRANSPOSE", "TRANSPOZICE"), ("ATAN2", "ARCTG2")):
            if english in text and not text.startswith(("=", "ψ")):
                assert czech in text, (english, text)


# A reference (rov. 6.11, kap. 4.2.2, tab. 4.1, an erratum's key eq-4.4-…, "6.14" in the
# errata's equation column) keeps its dots in Czech; a decimal number takes a comma.
_REFERENCES = re.compile(
    r"(?:rov|kap|tab|příloh[ay]?)\.?\s*\d+(?:\.\d+)*(?:[–-]\d+(?:\.\d+)*)?"
    r"(?:,\s*\d+\.\d+(?:[–-]\d+\.\d+)?)*|\beq-[\w.-]+|[a-z]+-\d[\w.-]*|^\s*[\d.,–\s()a-zA-Z]*$"
    r"|(?:číslo|text|čísla|kapitol\w*)\s+\d+(?:\.\d+)+", re.IGNORECASE)


def test_czech_prose_has_decimal_commas(exercise):
    lang, built = exercise
    if lang != "cs":
        return
    decimal_point = re.compile(r"\d\.\d")
    hits = [(s, c, t) for s, c, t in _texts(built)
            if decimal_point.search(_REFERENCES.sub(" ", t))]
    assert not hits, hits


def test_a_number_in_a_czech_label_gets_a_decimal_comma():
    text = label("coef.note", "cs", cond=5.2e29, scaled=1.9e4)
    assert "5,2e+29" in text and "1,9e+04" in text
    assert "5.2e+29" in label("coef.note", "en", cond=5.2e29, scaled=1.9e4)


def test_a_label_formats_each_value_by_its_type_however_often_asked():
    # Equal values of other types print apart (str.format); a remembered text must not
    # stand in for another's.
    for _ in range(2):
        assert [label("sheet.swing", "en", n=n) for n in (1, 1.0, True, 0.0, -0.0, "1")] \
            == ["Swing 1", "Swing 1.0", "Swing True", "Swing 0.0", "Swing -0.0", "Swing 1"]
        assert [label("sheet.swing", "cs", n=n) for n in (2, 2.5, "2.5")] \
            == ["Kompenzace 2", "Kompenzace 2,5", "Kompenzace 2.5"]


@pytest.mark.parametrize("equation, en, cs", [
    ("6.11 (corr.)", "eq. 6.11 (corr.)", "rov. 6.11 (opravená)"),
    ("4.7 (printed)", "eq. 4.7 (printed)", "rov. 4.7 (vytištěná)"),
    ("4.6–4.7 (corr.)", "eq. 4.6–4.7 (corr.)", "rov. 4.6–4.7 (opravená)"),
    ("4.2.2", "sec. 4.2.2", "kap. 4.2.2"),
    ("2.1, 4.2.4", "eq. 2.1, sec. 4.2.4", "rov. 2.1, kap. 4.2.4"),
    ("tab. 4.1", "tab. 4.1", "tab. 4.1"),
    ("", "", ""),
])
def test_references_in_both_languages(equation, en, cs):
    assert equation_text(equation, "en") == en
    assert equation_text(equation, "cs") == cs
