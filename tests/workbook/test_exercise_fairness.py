"""A fair exercise: every student's Azimuth and SCU answers are their own, no answer is
printed anywhere in the exercise, and copy detection covers the given data of every sheet.

The leak search is independent of the builders: it collects the answers from the
ledger, reads the written file back (cells with openpyxl, chart titles, document
properties and defined names from the package's XML) and looks for each answer at the
precision the answer cell displays, as a number in a given cell and as a number token
in any text or formula.
"""

from __future__ import annotations

import re
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import openpyxl
import pytest

from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT
from workbook.writing.build import build_workbook, write_workbook

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
SEED = 2025
STUDENTS = ("101", "102")

_NUMBER = re.compile(r"(?<![\w.,])[-−]?\d+(?:[.,]\d+)?(?:[eE][-+]?\d+)?")
# References beside a formula ("eq. 6.11–6.14", "rov. 4.6–4.7", "kap. 4.2.2", "tab. 4.1",
# "section 6.2", "příloha 2") name the thesis, not a value: they are not searched.
_REFERENCE = re.compile(
    r"(?:eq|rov|sec|kap|tab)\.\s*\d+(?:\.\d+)*(?:\s*[–-]\s*\d+(?:\.\d+)*)?"
    r"|(?:section|sections|kapitol[ay]?|appendix|příloh[ay]|chapter)\s+\d+(?:\.\d+)*"
    r"(?:(?:,|\s+a|\s+and)\s+\d+(?:\.\d+)*)*", re.IGNORECASE)


def _shown(number_format: str, value: float) -> tuple[str, float]:
    """(the precision, ``value`` as an answer cell's number format shows it)."""
    if "E" in number_format:
        mantissa = number_format.split("E")[0]
        digits = len(mantissa.split(".")[1]) if "." in mantissa else 0
        return f"e{digits}", float(f"{value:.{digits}e}") + 0.0
    decimals = len(number_format.split(".")[1]) if "." in number_format else 0
    if number_format == "General":
        return "g10", float(f"{value:.10g}") + 0.0
    return f"f{decimals}", round(value, decimals) + 0.0


def _at(precision: str, value: float) -> float:
    kind, digits = precision[0], int(precision[1:])
    if kind == "e":
        return float(f"{value:.{digits}e}") + 0.0
    if kind == "g":
        return float(f"{value:.{digits}g}") + 0.0
    return round(value, digits) + 0.0


def _build(lang: str, student: str, tmp_path: Path, mode: str = "exercise"):
    variant = draw_variant(load_class_template(CLASS_TEMPLATE), SEED, student)
    identity = {"student_id": student, "student_name": "Jiří Nováček",
                "variant_id": variant.variant_id, "class_seed": str(SEED)}
    built = build_workbook(variant.scenario, lang=lang, mode=mode, identity=identity)
    path = tmp_path / f"{student}-{lang}-{mode}.xlsx"
    write_workbook(built, path)
    return built, path


def _answers(built, path: Path, other) -> dict[tuple[str, float], list[str]]:
    """(precision, displayed answer value) → the answers ('pitch[0]', 'K_24[3]') shown so.

    Left out: answers that are the same in ``other``, another student's workbook — the
    method's structure, not a student's datum: the fixed 0 and 1 of the rotation
    matrices (eq. 4.15, 4.17), and the 4-heading swing, where the polynomial passes
    through every point so that L = ψ, δk = 0 and the reduction is 100 % (the lesson that
    sheet states, and where y = δ at every given point for the same reason); and K at
    ψ = 0°, which is δ(0°) by eq. 6.9's K = ψ + δ (the first row of a column computed
    like every other row); answers shown as 0 (a δk² below the last decimal shown), which
    tell nothing.
    """
    interpolating = {str(n) for n, r in built.results.swings.items()
                     if r.compensation.order_reduced}
    wb = openpyxl.load_workbook(path)
    out: dict[float, list[str]] = {}
    for entry in built.ledger.answers():
        if isinstance(entry.expected, str):
            continue
        if entry.name.startswith("K_") and entry.index == 0:
            continue
        if entry.name.rsplit("_", 1)[-1] in interpolating:
            continue
        number_format = wb[entry.sheet][entry.cell].number_format
        precision, shown = _shown(number_format, entry.expected)
        theirs = other.ledger.at(entry.sheet, entry.cell).expected
        if shown == 0 or _shown(number_format, theirs)[1] == shown:
            continue
        if entry.name.startswith("turn_table_") and abs(entry.expected / 90 - round(entry.expected / 90)) < 1e-9:
            # At ψ = 090 and 270 of a coordinated turn the levelled field has h_x = 0 exactly,
            # so the compass reads 090 or 270 (an error of 0 or ±180°) for every inclination:
            # the physics of the turn, not a datum of the student.
            continue
        out.setdefault((precision, shown), []).append(f"{entry.name}[{entry.index}]")
    return out


def _texts_of_package(path: Path) -> list[tuple[str, str]]:
    """(where, text): chart texts, document properties, defined names and their comments."""
    found = []
    with zipfile.ZipFile(path) as package:
        for member in package.namelist():
            if not (member.startswith(("xl/charts/", "docProps/")) or member == "xl/workbook.xml"):
                continue
            if not member.endswith(".xml"):
                continue
            root = ElementTree.fromstring(package.read(member))
            for element in root.iter():
                tag = element.tag.rsplit("}", 1)[-1]
                if member.startswith("xl/charts/") and tag not in ("t", "v", "name"):
                    continue  # chart XML: only its texts (titles, series names)
                if member == "xl/workbook.xml":
                    if tag == "definedName":
                        found.append((f"{member} name {element.get('name')}",
                                      element.get("comment") or ""))
                    continue
                if element.text and element.text.strip():
                    found.append((f"{member} {tag}", element.text))
    return found


def _significant_digits(token: str) -> int:
    return len(token.split("e")[0].split("E")[0].replace("-", "").replace("−", "")
               .replace(".", "").replace(",", "").lstrip("0"))


def _leaks(built, path: Path, other) -> list[str]:
    """Every place of the file at ``path`` that shows an answer of ``built``.

    A single-digit number in a text ("2. Fill in", "sin 2ψ", "6th order") is not taken
    for an answer; in a given number cell every digit counts.
    """
    answers = _answers(built, path, other)
    precisions = sorted({precision for precision, _ in answers})
    values: dict[float, list[str]] = {}
    for (_, shown), names in answers.items():
        values.setdefault(shown, []).extend(names)
    hits = []

    def search_text(where: str, text: str) -> None:
        for token in _NUMBER.findall(_REFERENCE.sub(" ", text)):
            value = float(token.replace("−", "-").replace(",", ".")) + 0.0
            if value in values and _significant_digits(token) >= 2:
                hits.append(f"{where}: {token!r} in {text[:80]!r} is {values[value]}")

    wb = openpyxl.load_workbook(path)
    answer_cells = {(e.sheet, e.cell) for e in built.ledger.answers()}
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                if cell.value is None or (ws.title, cell.coordinate) in answer_cells:
                    continue
                where = f"{ws.title}!{cell.coordinate}"
                if isinstance(cell.value, bool):
                    continue
                if isinstance(cell.value, int | float):
                    for precision in precisions:
                        shown = (precision, _at(precision, float(cell.value)))
                        if shown in answers:
                            hits.append(f"{where}: given {cell.value!r} is {answers[shown]}")
                            break
                else:
                    search_text(where, str(cell.value))
        for text in (ws.oddHeader.center.text, ws.oddFooter.center.text):
            if text:
                search_text(f"{ws.title} header/footer", text)
    for where, text in _texts_of_package(path):
        search_text(where, text)
    return hits


@pytest.mark.parametrize("lang", ["en", "cs"])
@pytest.mark.parametrize("student", STUDENTS)
def test_no_answer_appears_anywhere_in_the_exercise(tmp_path, lang, student):
    built, path = _build(lang, student, tmp_path)
    other, _ = _build(lang, next(s for s in STUDENTS if s != student), tmp_path)
    assert len(_answers(built, path, other)) > 300  # the search has something to look for
    hits = _leaks(built, path, other)
    assert not hits, "\n".join(hits[:20])


def test_the_search_finds_the_set_points_a_solution_prints(tmp_path):
    # The same search on the solution workbook, which shows the attitude set-points and
    # the field on Parameters and in the Azimuth subtitle, must find them: it can fail.
    built, path = _build("en", STUDENTS[0], tmp_path, mode="solution")
    other, _ = _build("en", STUDENTS[1], tmp_path, mode="solution")
    hits = "\n".join(_leaks(built, path, other))
    for name in ("pitch[0]", "roll[0]", "heading_magnetic[0]", "inclination_level[0]",
                 "field_total_level[0]"):
        assert name in hits, name
    assert "Azimuth!A2" in hits  # the subtitle "ψ = …°, ϑ = …°, γ = …°"


def test_the_azimuth_and_scu_answers_of_two_students_differ(tmp_path):
    a, _ = _build("en", STUDENTS[0], tmp_path)
    b, _ = _build("en", STUDENTS[1], tmp_path)
    sheets = ("Azimuth", "SCU")

    def by_name(built):
        out: dict[str, list[float]] = {}
        for e in built.ledger.answers():
            if e.sheet in sheets:
                out.setdefault(e.name, []).append(e.expected)
        return out

    first, second = by_name(a), by_name(b)
    assert first.keys() == second.keys() and len(first) >= 20
    same = [name for name in first if first[name] == second[name]]
    assert not same, f"the same for both students: {same}"
    for name in ("pitch", "roll", "heading_magnetic", "inclination_level", "field_total_level",
                 "scu_s_vcc", "scu_offset", "scu_amplified"):
        assert first[name] != second[name]


def test_copy_detection_covers_the_azimuth_and_scu_data(tmp_path):
    from workbook.classwork.classkey import load_key, match_student
    from workbook.classwork.classroom import make_class
    from workbook.reading.submission import open_submission_values, read_identity

    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n101;Jiří Nováček\n102;Eva Dvořáková\n", encoding="utf-8")
    result = make_class(roster, CLASS_TEMPLATE, tmp_path / "class", seed=SEED, quiet=True)
    key = load_key(result.manifest)
    assert {"field_body", "accel_x", "accel_y", "offset_x", "rel_sens_y", "scu_gain",
            "delta_24"} <= set(key.fingerprint_names)
    first, second = (m.path for m in result.members)

    def matched(path):
        wb = open_submission_values(path)
        return match_student(key, path, wb, read_identity(wb))

    submitter, owner, flags = matched(first)
    assert (submitter.id, owner.id, flags) == ("101", "101", [])

    # 101's file with 102's Azimuth readings (and so the SCU chain) pasted in: the swings
    # are 101's own, but the file no longer holds the data of any one student.
    theirs = openpyxl.load_workbook(second)
    mixed = openpyxl.load_workbook(first)
    for name in ("field_body", "accel_x", "accel_y"):
        (sheet, ref), = theirs.defined_names[name].destinations
        for row_theirs, row_mine in zip(theirs[sheet][ref.replace("$", "")] if ":" in ref
                                        else ((theirs[sheet][ref.replace("$", "")],),),
                                        mixed[sheet][ref.replace("$", "")] if ":" in ref
                                        else ((mixed[sheet][ref.replace("$", "")],),),
                                        strict=True):
            for a, b in zip(row_theirs, row_mine, strict=True):
                b.value = a.value
    copied = tmp_path / "101-copied-azimuth.xlsx"
    mixed.save(copied)
    _, _, flags = matched(copied)
    assert any("match no student" in flag for flag in flags), flags


def test_the_checks_of_an_exercise_stay_empty_until_filled_and_then_hold(libreoffice,
                                                                          tmp_path):
    # LibreOffice, the second engine: a fresh exercise shows no error value in C·A or in
    # the field read back; filled with the solution's formulas, C·A is the identity and
    # the SCU gives back the given field b (eq. 4.19; section 4.2.2), to engine precision.
    import numpy as np

    from tests.workbook.test_end_to_end import fill_like_a_student
    from workbook.recalc import recalculate

    built, path = _build("en", STUDENTS[0], tmp_path)  # filled by the English solution
    fresh = openpyxl.load_workbook(recalculate(path, tmp_path / "fresh.xlsx"), data_only=True)
    filled = fill_like_a_student(path, built.results.scenario, tmp_path / "filled.xlsx")
    done = openpyxl.load_workbook(recalculate(filled, tmp_path / "done.xlsx"), data_only=True)

    def values(wb, name):
        return [wb[e.sheet][e.cell].value for e in built.ledger.named(name)]

    for name in ("CA_check", "scu_recovered"):
        assert all(v in (None, "") for v in values(fresh, name)), (name, values(fresh, name))
    np.testing.assert_allclose(np.reshape(values(done, "CA_check"), (3, 3)), np.eye(3),
                               rtol=0, atol=1e-12)
    np.testing.assert_allclose(values(done, "scu_recovered"), built.results.azimuth.b_body,
                               rtol=1e-9)
