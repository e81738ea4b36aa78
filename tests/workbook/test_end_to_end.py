"""A class end to end: roster → class → a student's formulas → LibreOffice → verify.

The student's work is simulated faithfully: the exercise file handed out is opened,
every empty answer cell gets the formula a student would type (the solution's formula
from the ledger), and the file is saved by a real spreadsheet engine (LibreOffice),
which computes the values verify then reads.  LibreOffice is the independent engine:
its values are compared with the core's through the class key.
"""

from __future__ import annotations

import shutil
from pathlib import Path

import openpyxl
import pytest
from openpyxl.utils.cell import coordinate_to_tuple
from openpyxl.worksheet.formula import ArrayFormula

from compass.scenario import load_scenario
from tests.conftest import ROOT, THESIS_TEMPLATE
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.rubric import DEFAULT_RUBRIC
from workbook.classwork.verify import verify_submission
from workbook.recalc import recalculate
from workbook.writing.build import build_workbook, write_workbook

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
ROSTER = "Osobní číslo;Příjmení;Jméno\n101;Nováček;Jiří\n102;Dvořáková;Eva\n103;Žák;Ondřej\n"
# Leaf answers (no other formula reads them), so spoiling them spoils nothing else.
SPOILED = {("reduction_24", 0): 1.5, ("efficiency_printed_12", 0): 2.5,
           ("deviation_std_8", 0): 3.5}


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    folder = tmp_path_factory.mktemp("e2e")
    roster = folder / "roster.csv"
    roster.write_bytes(ROSTER.encode("cp1250"))  # as Czech Excel exports it
    return make_class(roster, CLASS_TEMPLATE, folder / "class", seed=31, quiet=True)


def fill_like_a_student(exercise: Path, scenario, target: Path, spoil=None,
                        lang: str = "en") -> Path:
    """Type the solution's formulas into every empty answer cell of ``exercise`` (built in
    ``lang``)."""
    solution = build_workbook(scenario, mode="solution", lang=lang)
    wb = openpyxl.load_workbook(exercise)
    spoil = spoil or {}
    # One formula filling a whole block of a name is an array formula (LINEST, MMULT):
    # entered with Ctrl+Shift+Enter over the block, as a student would.
    blocks: dict[tuple[str, str, str], list] = {}
    for entry in solution.ledger.answers():
        blocks.setdefault((entry.sheet, entry.name, entry.formula), []).append(entry)
    for (sheet, _name, formula), entries in blocks.items():
        ws = wb[sheet]
        if len(entries) > 1 and _is_block([e.cell for e in entries]):
            ws[entries[0].cell] = ArrayFormula(f"{entries[0].cell}:{entries[-1].cell}", formula)
        else:
            for e in entries:
                ws[e.cell] = formula
    for entry in solution.ledger.answers():
        if (entry.name, entry.index) in spoil:
            wb[entry.sheet][entry.cell] = spoil[(entry.name, entry.index)]
    wb.save(target)
    return target


def _is_block(cells: list[str]) -> bool:
    coords = [coordinate_to_tuple(c) for c in cells]
    rows = {r for r, _ in coords}
    cols = {c for _, c in coords}
    return (len(cells) == len(rows) * len(cols) == (max(rows) - min(rows) + 1)
            * (max(cols) - min(cols) + 1))


def test_formulas_saved_by_libreoffice_get_full_marks_and_spoiled_cells_are_exactly_wrong(
        libreoffice, klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    typed = fill_like_a_student(member.path, member.variant.scenario, tmp_path / "typed.xlsx")
    saved = recalculate(typed, tmp_path / member.path.name)
    report = verify_submission(saved, key)
    assert report.status == "checked", report.flags
    assert report.student_id == "101" and report.student_name == "Jiří Nováček"
    assert len(report.cells) >= 380
    wrong = [(c.name, c.index, c.reason) for c in report.cells if c.status != "right"]
    assert wrong == [] and report.points == report.max_points

    spoiled_typed = fill_like_a_student(member.path, member.variant.scenario,
                                        tmp_path / "spoiled-typed.xlsx", spoil=SPOILED)
    (tmp_path / "spoiled").mkdir()
    spoiled = recalculate(spoiled_typed, tmp_path / "spoiled" / member.path.name)
    report = verify_submission(spoiled, key)
    wrong = {(c.name, c.index): c for c in report.cells if c.status != "right"}
    assert set(wrong) == set(SPOILED)
    for (name, index), value in SPOILED.items():
        assert wrong[(name, index)].status == "wrong" and wrong[(name, index)].found == value
    # the default rubric: each spoiled metric is 1/9 of its swing's metrics block (the
    # 24-, 12- and 8-heading swings have 9 metrics each)
    metrics = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "metrics_{n}")
    assert report.points == pytest.approx(report.max_points - 3 * metrics / 9, abs=0.01)

    # A program-written file (formulas, no values) is recalculated by verify itself.
    report = verify_submission(typed, key)
    assert report.recalculated and report.points == report.max_points
    assert report.student_id == "101"


def test_a_file_of_another_student_is_flagged(klass, tmp_path):
    key = load_key(klass.manifest)
    mine, theirs = klass.members[0], klass.members[2]
    handed_in = shutil.copyfile(theirs.path, tmp_path / mine.path.name)
    report = verify_submission(handed_in, key)
    assert report.status == "flagged"
    assert report.student_id == "101"
    assert "data of student 103 (Ondřej Žák)" in report.flags


def test_the_exercise_is_an_exercise(klass):
    member = klass.members[1]
    wb = openpyxl.load_workbook(member.path)
    key = load_key(klass.manifest)
    student = key.by_id["102"]
    for e in student.expected:  # every answer cell is empty in the handed-out file
        assert wb[e.sheet][e.cell].value is None, (e.name, e.index)
    props = {p.name: p.value for p in wb.custom_doc_props}
    assert props["student_id"] == "102" and props["variant_id"] == member.variant.variant_id
    assert props["student_name"] == "Eva Dvořáková" and props["class_seed"] == "31"
    # Nothing hands out the hidden model: no coefficient values, no noise column, no
    # Methods sheet (its fits are judged against A..G).
    assert "Methods" not in wb.sheetnames
    for name in ("dev_A", "dev_B", "dev_C", "dev_D", "dev_E"):
        sheet, ref = next(iter(wb.defined_names[name].destinations))
        assert wb[sheet][ref.replace("$", "")].value is None, name
    headers = [c.value for c in wb["Swing 24"][4] if c.value]
    assert not any("noise" in str(h) or "šum" in str(h) for h in headers), headers


def test_thesis_workbook_with_changed_parameters_checks_against_the_core(libreoffice, tmp_path):
    # Without --key: the student changes B on the Parameters sheet of the thesis workbook.
    built = build_workbook(load_scenario(THESIS_TEMPLATE))
    source = write_workbook(built, tmp_path / "thesis.xlsx")
    wb = openpyxl.load_workbook(source)
    sheet, ref = next(iter(wb.defined_names["dev_B"].destinations))
    wb[sheet][ref.replace("$", "")] = -2.5
    wb.save(tmp_path / "changed.xlsx")
    saved = recalculate(tmp_path / "changed.xlsx", tmp_path / "saved.xlsx")
    report = verify_submission(saved)
    assert report.against == "core from the Parameters"
    assert len(report.cells) > 400
    assert [c for c in report.cells if c.status != "right"] == []


def test_files_saved_without_values_are_recalculated_in_one_libreoffice_call(
        libreoffice, klass, tmp_path, monkeypatch):
    # Two students' files typed by a program (formulas, no computed values): verify sends
    # both to LibreOffice in one call, not one start-up per file, and grades each in full.
    import workbook.classwork.verify as verify_module
    from workbook.classwork.verify import verify_submissions

    typed = []
    for member in klass.members[:2]:
        (tmp_path / member.student.id).mkdir()
        typed.append(fill_like_a_student(member.path, member.variant.scenario,
                                         tmp_path / member.student.id / member.path.name))
    calls = []
    real = verify_module.recalculate_many
    monkeypatch.setattr(verify_module, "recalculate_many",
                        lambda paths, out_dir: calls.append(list(paths)) or real(paths, out_dir))
    reports = verify_submissions(typed, load_key(klass.manifest), quiet=True, workers=1)
    assert calls == [typed]
    for report, member in zip(reports, klass.members[:2], strict=True):
        assert report.recalculated and report.student_id == member.student.id
        assert report.points == report.max_points
