"""verify: answers found by defined name, graded by tolerance, identity and broken files.

These tests use a stand-in workbook (``synthetic.py``) with the real defined names but
another layout, so they test the grading machinery whatever ``workbook.writing.build`` lays
out; ``test_end_to_end.py`` runs the real exercise through LibreOffice.
"""

from __future__ import annotations

import csv
import json
import shutil
import unicodedata
from pathlib import Path

import openpyxl
import pytest

from tests.conftest import ROOT
from tests.workbook import hostile, synthetic
from workbook.classwork.annotate import annotate_submission
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.gradebook import write_gradebook
from workbook.classwork.grading import TOLERANCES, Expectation, grade_value, tolerance_for
from workbook.classwork.report import show_value
from workbook.classwork.rubric import DEFAULT_RUBRIC, tidy_points
from workbook.classwork.verify import verify_submission, verify_submissions

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
ROSTER = "id;jméno\n101;Jiří Nováček\n102;Eva Dvořáková\n103;=HYPERLINK(\"x\")\n"



def _points(rule: str) -> float:
    """The points of a block of the default rubric ("trendline_{n}")."""
    return next(r.points for r in DEFAULT_RUBRIC.rules if r.key == rule)

def _build(variant, identity, lang, row_offset=0):
    return synthetic.build_synthetic(variant.scenario, mode="exercise", identity=identity,
                                     row_offset=row_offset)


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    folder = tmp_path_factory.mktemp("class")
    roster = folder / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    result = make_class(roster, CLASS_TEMPLATE, folder / "out", seed=9, quiet=True,
                        build=_build, write=synthetic.write_synthetic)
    return result


@pytest.fixture(scope="module")
def other_klass(tmp_path_factory):
    """The same roster and template with another class seed (another term's class)."""
    folder = tmp_path_factory.mktemp("other-class")
    roster = folder / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    return make_class(roster, CLASS_TEMPLATE, folder / "out", seed=10, quiet=True,
                      build=_build, write=synthetic.write_synthetic)


def _fill(member, target: Path, *, row_offset=0, spoil=(), class_seed="9") -> Path:
    """Write the submission a student would hand in: every answer filled (in the layout
    moved by ``row_offset``), with ``spoil`` = {(name, index): value} replaced; no
    ``class_seed`` cell when ``class_seed`` is None."""
    identity = {"student_id": member.student.id, "student_name": member.student.name,
                "variant_id": member.variant.variant_id, "class_seed": class_seed}
    if class_seed is None:
        del identity["class_seed"]
    built = synthetic.build_synthetic(member.variant.scenario, mode="exercise",
                                      identity=identity, row_offset=row_offset)
    spoil = dict(spoil)
    for entry in built.ledger.answers():
        ws = built.workbook[entry.sheet]
        ws[entry.cell] = spoil.get((entry.name, entry.index), entry.expected)
    synthetic.write_synthetic(built, target, force=True)
    return target


def test_full_marks_for_a_correct_submission_even_with_rows_inserted(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    for offset in (0, 7):
        report = verify_submission(_fill(member, tmp_path / member.path.name, row_offset=offset), key)
        assert report.status == "checked", report.flags
        assert len(report.cells) > 250 and report.points == report.max_points
        assert report.student_id == "101" and report.student_name == "Jiří Nováček"


def test_wrong_and_missing_cells_are_reported_with_reasons(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[1]
    spoil = {("K_24", 3): 99.0, ("dk2_12", 0): "#DIV/0!", ("coef_8", 2): "abc",
             ("total_error_24", 0): None, ("L_4", 1): "#NAME?"}
    report = verify_submission(_fill(member, tmp_path / member.path.name, spoil=spoil), key)
    bad = {(c.name, c.index): c for c in report.cells if c.status != "right"}
    assert set(bad) == set(spoil)
    assert bad[("K_24", 3)].status == "wrong" and bad[("K_24", 3)].found == 99.0
    assert bad[("K_24", 3)].expected == pytest.approx(45.0, abs=10)  # 45° heading + δ
    assert bad[("dk2_12", 0)].reason == "error value #DIV/0!"
    assert bad[("L_4", 1)].reason == "error value #NAME?"
    assert bad[("coef_8", 2)].reason.startswith("text 'abc'")
    assert bad[("total_error_24", 0)].reason == "empty"
    assert report.count("right") == len(report.cells) - 5
    # The default rubric (workbook.classwork.rubric.DEFAULT_RUBRIC) shares a block's points among
    # its cells: K / 25 cells, δk² / 13, the trendline / 7, the 4 metrics of the
    # synthetic layout / 4, L / 5 rows of the 4-heading swing.
    lost = (_points("K_{n}") / 25 + _points("dk2_{n}") / 13 + _points("trendline_{n}") / 7
            + _points("metrics_{n}") / 4 + _points("L_{n}") / 5)
    assert report.points == pytest.approx(report.max_points - lost, abs=0.005)


def test_tolerance_boundaries_by_quantity():
    angle = Expectation("dk_24", 3, "residual", 0.123456)
    assert grade_value(angle, 0.123456 + 4.9e-4)[0] == "right"  # typed to 3 decimals
    assert grade_value(angle, 0.123456 + 5.1e-4)[0] == "wrong"
    metric = Expectation("total_error_24", 0, "total_error", 0.070964767)
    # the thesis's δc with N = 24 instead of 25 rows (a classic slip) is 4 % off: wrong
    assert grade_value(metric, 0.070964767 * 25 / 24)[0] == "wrong"
    assert grade_value(metric, 0.07097)[0] == "right"  # the thesis's printed 0.07097
    coef = Expectation("coef_24", 0, "coefficient", -1.6e-14)
    assert grade_value(coef, -1.6e-14 * (1 + 5e-7))[0] == "right"
    assert grade_value(coef, -1.6e-14 * (1 + 5e-6))[0] == "wrong"
    unused = Expectation("coef_4", 0, "coefficient", 0.0)
    assert grade_value(unused, 1e-25)[0] == "right"  # 1e-25·360⁶ ≈ 2e-10°
    assert grade_value(unused, 1e-18)[0] == "wrong"  # 1e-18·360⁶ ≈ 2e-3°
    assert tolerance_for("dk2_24").abs == TOLERANCES["angle_squared"].abs
    # Azimuth and SCU answers a student types: a matrix element near zero to 5 decimals,
    # the pitch to 3 decimals, the bridge voltage to 4 significant digits.
    element = Expectation("C_matrix", 1, "matrix", -0.0151344359)
    assert grade_value(element, -0.01513)[0] == "right"
    assert grade_value(element, -0.0151)[0] == "wrong"
    pitch = Expectation("pitch", 0, "attitude", 5.0)
    assert grade_value(pitch, 5.0004)[0] == "right"
    assert grade_value(pitch, 5.001)[0] == "wrong"
    bridge = Expectation("scu_bridge", 0, "voltage", 5.004848)
    assert grade_value(bridge, 5.0049)[0] == "right"
    assert grade_value(bridge, 5.006)[0] == "wrong"


def test_a_renamed_file_of_another_student_is_flagged(klass, tmp_path):
    key = load_key(klass.manifest)
    a, b = klass.members[0], klass.members[1]
    # Student 101 hands in 102's finished file under their own name.
    copied = _fill(b, tmp_path / a.path.name)
    report = verify_submission(copied, key)
    assert report.status == "flagged"
    assert report.student_id == "101"
    assert "data of student 102 (Eva Dvořáková)" in report.flags
    assert report.points == report.max_points  # graded against the data's owner


def test_identity_of_one_student_with_data_of_another_is_flagged(klass, tmp_path):
    key = load_key(klass.manifest)
    a, b = klass.members[0], klass.members[2]
    path = _fill(a, tmp_path / "whatever.xlsx")
    wb = openpyxl.load_workbook(path)
    for n in (24, 12, 8, 4):  # copy b's given δ into a's workbook
        b_built = synthetic.build_synthetic(b.variant.scenario)
        for (sheet, ref), (_s, ref_b) in zip(_cells(wb, f"delta_{n}"), _cells(b_built.workbook, f"delta_{n}"), strict=True):
            wb[sheet][ref] = b_built.workbook[_s][ref_b].value
    wb.save(path)
    report = verify_submission(path, key)
    assert report.status == "flagged"
    assert report.student_id == "101"
    assert any(f.startswith("data of student 103") for f in report.flags)


def _cells(wb, name):
    return [(s, r.replace("$", "")) for s, ref in wb.defined_names[name].destinations
            for row in wb[s][ref.replace("$", "")] for r in [c.coordinate for c in row]]


def test_broken_files_get_one_line_and_the_rest_are_checked(klass, tmp_path):
    key = load_key(klass.manifest)
    good = _fill(klass.members[0], tmp_path / klass.members[0].path.name)
    broken = [hostile.make_empty(tmp_path), hostile.make_truncated_zip(tmp_path),
              hostile.make_ods_renamed(tmp_path)]
    reports = verify_submissions([broken[0], good, *broken[1:]], key, quiet=True)
    assert [r.status for r in reports] == ["error", "checked", "error", "error"]
    for r in reports:
        if r.status == "error":
            assert "\n" not in r.error and Path(r.path).name in r.error


def test_unmatched_submission_is_an_error(klass, tmp_path):
    key = load_key(klass.manifest)
    report = verify_submission(hostile.make_good_xlsx(tmp_path, "stranger.xlsx"), key)
    assert report.status == "error" and "cannot tell whose submission" in report.error


def test_a_workbook_of_another_class_is_an_error_not_a_grade(klass, other_klass, tmp_path):
    # The instructor's acceptance run: a perfect seed-10 submission checked with the
    # seed-9 key was graded (a third of the cells "right" by chance) instead of refused.
    key = load_key(klass.manifest)
    stranger = other_klass.members[0]
    assert stranger.student.id == klass.members[0].student.id  # same roster, same ids
    path = _fill(stranger, tmp_path / stranger.path.name, class_seed="10")
    report = verify_submission(path, key)
    assert report.status == "error" and report.cells == [] and report.points == 0
    assert report.error == (f"{path.name}: this workbook is from class seed 10 but the key "
                            "is for seed 9; use that class's manifest.json")
    from workbook.classwork.classkey import match_student
    from workbook.errors import ForeignClassError
    from workbook.reading.submission import open_submission_values, read_identity

    values = open_submission_values(path)
    with pytest.raises(ForeignClassError):
        match_student(key, path, values, read_identity(values))
    # Without its class_seed cell: neither its data nor its variant id are of this class.
    (tmp_path / "no-seed").mkdir()
    path = _fill(stranger, tmp_path / "no-seed" / stranger.path.name, class_seed=None)
    report = verify_submission(path, key)
    assert report.status == "error" and report.cells == []
    assert "matches no student of this class key (class seed 9)" in report.error
    assert "\n" not in report.error


def test_why_a_file_of_no_student_or_another_class_was_refused_is_said_in_czech(
        klass, other_klass, tmp_path):
    """A stranger's workbook, one of another class (with and without its seed cell) and one
    whose formulas were never computed: the refusals, as verify words them, in Czech."""
    from workbook.classwork.messages import error_text

    key = load_key(klass.manifest)
    stranger = other_klass.members[0]
    (tmp_path / "no-seed").mkdir()
    member = klass.members[0]
    paths = [hostile.make_good_xlsx(tmp_path, "stranger.xlsx"),
             _fill(stranger, tmp_path / stranger.path.name, class_seed="10"),
             _fill(stranger, tmp_path / "no-seed" / stranger.path.name, class_seed=None),
             _fill(member, tmp_path / "uncomputed.xlsx", spoil={("K_24", 0): "=1+1"})]
    czech = [error_text(verify_submission(p, key, recalc=False).error, "cs") for p in paths]
    assert czech[0].startswith("stranger.xlsx: nelze určit, čí je to odevzdání")
    assert czech[1] == (f"{stranger.path.name}: sešit je ze třídy se semínkem 10, ale klíč "
                        "patří semínku 9; použijte manifest.json té třídy")
    assert "nepatří žádnému studentovi tohoto klíče (semínko třídy 9)" in czech[2]
    assert czech[3].startswith("uncomputed.xlsx: vzorce bez vypočtených hodnot")


def test_changed_swing_data_of_this_class_stay_a_graded_flag(klass, tmp_path):
    # The variant id still names the student: the δ were changed in a file of this class.
    key = load_key(klass.manifest)
    member = klass.members[0]
    path = _fill(member, tmp_path / member.path.name, class_seed=None)
    wb = openpyxl.load_workbook(path)
    sheet, ref = _cells(wb, "delta_24")[3]
    wb[sheet][ref] = wb[sheet][ref].value + 0.5
    wb.save(path)
    report = verify_submission(path, key)
    assert report.status == "flagged" and report.student_id == "101"
    assert "the given data (δ, sensor readings) match no student of the class" in report.flags
    assert len(report.cells) > 250


def test_every_flag_verify_raises_is_said_in_czech(klass, tmp_path):
    """The flags of a copied file, of changed given data and of an untouched exercise, as
    verify writes them, each have their Czech sentence in a Czech report (none is left in
    English because its English wording changed)."""
    from workbook.classwork.messages import flag_text
    from workbook.classwork.report import format_report

    key = load_key(klass.manifest)
    first, second = klass.members[0], klass.members[1]
    copied = _fill(first, tmp_path / second.path.name)  # 102 hands in 101's work
    (tmp_path / "changed").mkdir()
    changed = _fill(first, tmp_path / "changed" / first.path.name, class_seed=None)
    wb = openpyxl.load_workbook(changed)
    sheet, ref = _cells(wb, "delta_24")[3]
    wb[sheet][ref] = wb[sheet][ref].value + 0.5
    wb.save(changed)
    reports = verify_submissions([copied, changed, klass.members[2].path], key, quiet=True)
    flags = [flag for r in reports for flag in r.flags]
    assert len(flags) >= 4
    for flag in flags:
        czech = flag_text(flag, "cs")
        assert czech != flag, flag
        assert czech in format_report(next(r for r in reports if flag in r.flags), lang="cs")


def test_program_written_formulas_without_values_are_refused_without_libreoffice(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    path = _fill(member, tmp_path / member.path.name, spoil={("K_24", 0): "=1+1"})
    report = verify_submission(path, key, recalc=False)
    assert report.status == "error"
    assert "formulas without computed values" in report.error and "save it" in report.error


def test_gradebook_rows_are_injection_safe(klass, tmp_path):
    key = load_key(klass.manifest)
    reports = [verify_submission(_fill(m, tmp_path / m.path.name), key) for m in klass.members]
    reports.append(verify_submission(hostile.make_empty(tmp_path), key))
    out = write_gradebook(reports, tmp_path / "grades.csv")
    with open(out, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[0][:7] == ["id", "name", "file", "points", "max", "percent", "status"]
    # then one column per block of the rubric: the trendline of Swing 24 at full points
    trendline = rows[0].index("trendline_24")
    assert rows[1][trendline] == f"{_points('trendline_{n}'):g}" and rows[4][trendline] == ""  # the broken file: none
    assert rows[1][:2] == ["101", "Jiří Nováček"] and rows[1][3] == rows[1][4]
    assert rows[3][1] == "'=HYPERLINK(\"x\")"  # neutralised, not a formula
    assert rows[4][6].startswith("error: ") and "empty.xlsx" in rows[4][6]
    with pytest.raises(Exception, match="exists"):
        write_gradebook(reports, out)


def test_two_files_of_one_student_and_an_untouched_exercise_are_flagged(klass, tmp_path):
    key = load_key(klass.manifest)
    first, second = klass.members[0], klass.members[1]
    a = _fill(first, tmp_path / "a.xlsx")
    b = _fill(first, tmp_path / "b.xlsx", spoil={("K_24", 0): 1.0})
    other = _fill(second, tmp_path / second.path.name)
    untouched = klass.members[2].path  # the exercise handed out, handed back as it was
    reports = verify_submissions([a, other, b, untouched], key, quiet=True)
    assert [r.status for r in reports] == ["flagged", "checked", "flagged", "flagged"]
    duplicate = "two files for student 101: a.xlsx, b.xlsx"
    assert reports[0].flags == [duplicate] and reports[2].flags == [duplicate]
    assert reports[0].points == reports[0].max_points  # still graded, each on its own
    assert reports[2].count("wrong") == 1  # K_24[0]: K's points shared by 25 cells
    assert reports[2].points == pytest.approx(reports[2].max_points - _points("K_{n}") / 25,
                                              abs=0.005)
    assert reports[3].flags == ["no answers filled in"] and reports[3].points == 0
    out = write_gradebook(reports, tmp_path / "grades.csv")
    with open(out, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    # Without the key one row per file; a flagged file's points are withheld.
    most = reports[0].max_points
    assert rows[1][3:7] == ["", str(most), "",
                            f"flagged: {duplicate}; points withheld, would be {most}/{most}"]
    assert rows[3][3] == "" and rows[3][6].endswith(
        f"would be {tidy_points(most - _points('K_{n}') / 25)}/{most}")
    assert rows[2][3] == str(most) and rows[2][6] == "ok"
    assert rows[4][3] == "" and rows[4][6] == ("flagged: no answers filled in; points "
                                               f"withheld, would be 0/{most}")


def test_two_workers_report_what_one_process_reports(klass, tmp_path):
    """The reports that come back from the workers, as tuples made results again, equal
    those made in one process; the collector paused while they are gathered is running
    again after, and what was frozen meanwhile is unfrozen; a collector the caller paused
    stays paused, and what the caller froze stays frozen."""
    import gc

    key = load_key(klass.manifest)
    a = _fill(klass.members[0], tmp_path / klass.members[0].path.name,
              spoil={("K_24", 0): 1.0, ("y_24", 3): "x"})
    b = _fill(klass.members[1], tmp_path / klass.members[1].path.name)
    paths = [a, b, klass.members[2].path, tmp_path / "missing.xlsx"]
    here = verify_submissions(paths, key, quiet=True, workers=1)
    pooled = verify_submissions(paths, key, quiet=True, workers=2)
    assert pooled == here
    assert [r.status for r in pooled] == ["checked", "checked", "flagged", "error"]
    assert gc.isenabled() and gc.get_freeze_count() == 0  # what it froze, it unfroze
    gc.disable()
    gc.freeze()
    frozen = gc.get_freeze_count()
    try:
        verify_submissions(paths[:2], key, quiet=True, workers=2)
        assert not gc.isenabled() and gc.get_freeze_count() == frozen
    finally:
        gc.unfreeze()
        gc.enable()


def test_annotated_copy_marks_cells_and_leaves_the_original(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    path = _fill(member, tmp_path / member.path.name,
                 spoil={("y_24", 2): 1.0, ("variance_8", 0): None})
    before = path.read_bytes()
    report = verify_submission(path, key)
    copy = annotate_submission(report)
    assert copy.name == f"{path.stem}-checked.xlsx" and path.read_bytes() == before
    wb = openpyxl.load_workbook(copy)
    marked = {(c.name, c.index): wb[c.sheet][c.cell] for c in report.cells if c.status != "right"}
    assert set(marked) == {("y_24", 2), ("variance_8", 0)}
    # The copy goes back to the student: the comments say why, never the expected value.
    # y is an angle, right within 5e-4° (TOLERANCES["angle"]); the synthetic ledger
    # cites eq. 6.9 for the table and 6.11 for the metrics.
    assert marked[("y_24", 2)].comment.text == (
        "Wrong: not within ±0.0005 of the expected value (eq. 6.9).")
    assert TOLERANCES["angle"].abs == 5e-4
    assert marked[("y_24", 2)].fill.start_color.rgb == "FFFF9999"
    assert marked[("variance_8", 0)].comment.text == (
        "Missing: the cell is empty; a number is expected (eq. 6.11).")
    assert marked[("variance_8", 0)].fill.start_color.rgb == "FFFFE699"
    for c in report.cells:
        if c.status != "right":
            text = wb[c.sheet][c.cell].comment.text
            assert show_value(c.expected) not in text and "off by" not in text, text
    # The "Checked" sheet comes first: file, student, score, legend, counts per name.
    assert wb.sheetnames[0] == "Checked" and wb.active.title == "Checked"
    checked = wb["Checked"]
    values = [[cell.value for cell in row] for row in checked.iter_rows()]
    assert values[2][:2] == ["File", path.name]
    assert values[3][:2] == ["Student", "101 Jiří Nováček"]
    assert report.count("right") == len(report.cells) - 2
    assert values[4][1].startswith(f"{report.points}/{report.max_points} points (")
    assert values[7][0] == "red" and checked["A8"].fill.start_color.rgb == "FFFF9999"
    assert values[8][0] == "yellow" and checked["A9"].fill.start_color.rgb == "FFFFE699"
    assert values[11][:5] == ["Block", "Cells", "right", "wrong", "missing"]
    assert values[11][5:7] == ["points", "of"]  # per block of the rubric
    counts = {row[0]: tuple(row[2:5]) for row in values[12:]}
    ranges = {row[0]: row[1] for row in values[12:]}
    assert ranges["y_24"] == "E4:E28"  # the synthetic layout's y column (synthetic.py)
    # the 24-point swing has 25 rows (0..360° inclusive, appendix 2); variance is one of
    # the 4 metrics of the synthetic layout, in the block metrics_8
    assert counts["y_24"] == (24, 1, 0) and counts["metrics_8"] == (3, 0, 1)
    assert counts["K_24"] == (25, 0, 0)
    assert all(checked.cell(r, 1).data_type == "s" for r in range(13, checked.max_row + 1))
    with pytest.raises(Exception, match="exists"):
        annotate_submission(report)


def test_json_report_is_plain_data(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    report = verify_submission(_fill(member, tmp_path / member.path.name,
                                     spoil={("K_24", 0): "#VALUE!"}), key)
    data = json.loads(json.dumps(report.to_dict()))
    assert data["missing"] == 1 and data["cells"][0]["name"] == "K_24"


def test_damaged_key_is_refused(tmp_path):
    from workbook.errors import KeyFileError

    (tmp_path / "manifest.json").write_text("{}", encoding="utf-8")
    with pytest.raises(KeyFileError, match="not a class key"):
        load_key(tmp_path)
    (tmp_path / "manifest.json").write_text("[1, 2]", encoding="utf-8")  # JSON, not an object
    with pytest.raises(KeyFileError, match=r"not a class key .*\(format: "):
        load_key(tmp_path)
    shutil.rmtree(tmp_path)
    with pytest.raises(KeyFileError, match="not found"):
        load_key(tmp_path / "manifest.json")


def _tamper(data: dict, case: str) -> None:
    student = data["students"][0]
    if case == "expected_null":
        student["expected"][data["answers"][0]["name"]] = None
    elif case == "expected_nan_text":
        student["expected"][data["answers"][0]["name"]][0] = {"x": 1}
    elif case == "answer_key_is_a_submission":
        data["answer_key"] = student["file"]
    elif case == "answer_key_outside":
        data["answer_key"] = "../../etc/passwd"
    elif case == "file_outside":
        student["file"] = "../other/1-Eva.xlsx"
    elif case == "bad_hash":
        student["sha256"] = "not-a-digest"
    elif case == "seed_text":
        data["class_seed"] = "9"
    elif case == "ids_equal_after_nfc":
        student["id"] = "Jiří"
        data["students"][1]["id"] = unicodedata.normalize("NFD", "Jiří")
    elif case == "cells_not_references":
        data["answers"][0]["cells"][0] = "../A1"


@pytest.mark.parametrize("case", ["expected_null", "expected_nan_text",
                                  "answer_key_is_a_submission", "answer_key_outside",
                                  "file_outside", "bad_hash", "seed_text", "ids_equal_after_nfc",
                                  "cells_not_references"])
def test_a_tampered_manifest_is_refused_with_one_line(klass, tmp_path, case):
    from workbook.errors import KeyFileError

    data = json.loads(klass.manifest.read_text(encoding="utf-8"))
    load_key(klass.manifest)  # the untouched one is a key
    _tamper(data, case)
    path = tmp_path / "manifest.json"
    path.write_text(json.dumps(data), encoding="utf-8")
    with pytest.raises(KeyFileError, match="not a class key written by compass-workbook") as raised:
        load_key(path)
    assert "\n" not in str(raised.value)


def test_a_class_seed_saved_as_7_0_is_the_seed_7(klass, tmp_path):
    path = _fill(klass.members[0], tmp_path / klass.members[0].path.name, class_seed="9.0")
    report = verify_submission(path, load_key(klass.manifest))
    assert report.status == "checked" and report.points == report.max_points
    other = _fill(klass.members[0], tmp_path / "other.xlsx", class_seed="7.0")
    report = verify_submission(other, load_key(klass.manifest))
    assert report.status == "error" and "class seed 7 but the key is for seed 9" in report.error


def test_without_key_an_exercise_is_checked_against_the_core_from_its_own_data(klass, tmp_path):
    member = klass.members[0]
    good = verify_submission(_fill(member, tmp_path / "a.xlsx"), None)
    assert good.against == "core from the swing data"
    assert good.status == "checked" and good.points == good.max_points and len(good.cells) > 250
    bad = verify_submission(_fill(member, tmp_path / "b.xlsx", spoil={("std_dev_12", 0): 1.0}), None)
    assert [(c.name, c.status) for c in bad.cells if c.status != "right"] == [("std_dev_12", "wrong")]


def test_report_says_a_block_in_one_line_and_a_lone_bad_cell_by_its_address():
    from workbook.classwork.report import CellResult, SubmissionReport, format_report

    empty = [CellResult("K_24", i, "heading", "Swing 24", f"C{5 + i}", float(i), None,
                        "missing", "empty") for i in range(25)]
    wrong = CellResult("K_24", 25, "heading", "Swing 24", "C30", 1.0, 2.0, "wrong")
    text_cell = CellResult("y_24", 0, "deviation", "Swing 24", "D5", 1.0, "abc", "missing",
                           "text 'abc', not a number")
    right = CellResult("y_24", 1, "deviation", "Swing 24", "D6", 1.0, 1.0, "right")
    report = SubmissionReport(path="x.xlsx", status="checked",
                              cells=[*empty, wrong, text_cell, right])
    lines = format_report(report).splitlines()
    assert lines[0].startswith("x.xlsx: (no student identity): 1/28 points (3.6 %), 1 right, 1 wrong, "
                                "26 missing")
    # |2 − 1| = 1 is the largest (the only) error of the block
    assert lines[1] == ("  wrong   K_24 (Swing 24!C5:C30, 26 cells): 1 wrong, largest error 1; "
                        "25 missing (empty)")
    assert lines[2] == "  missing y_24[0] (Swing 24!D5): text 'abc', not a number"
    assert len(lines) == 3
    unnamed = [CellResult("K_24", i, "heading", "Swing 24", "", float(i), None, "missing",
                          "defined name K_24 not found") for i in range(3)]
    lines = format_report(SubmissionReport(path="x.xlsx", status="checked",
                                           cells=unnamed)).splitlines()
    assert lines[1] == "  missing K_24 (3 cells): 3 missing (defined name K_24 not found)"


def test_comment_on_a_text_cell_says_so_once_and_never_the_expected_value():
    from workbook.classwork.annotate import cell_comment
    from workbook.classwork.report import CellResult

    typed = CellResult("total_error_24", 0, "metric", "Swing 24", "K16", 0.070964767,
                       "0,07097", "missing", "text '0,07097', not a number", "6.11")
    assert cell_comment(typed) == ("Missing: the cell holds text '0,07097', not a number "
                                   "(eq. 6.11).")
    # δc is a metric, right within 1e-3 relative (TOLERANCES["metric"]): 0.070964767e-3
    wrong = CellResult("total_error_24", 0, "metric", "Swing 24", "K16", 0.070964767,
                       0.0712, "wrong", "off by +0.000235", "6.11")
    assert TOLERANCES["metric"].rel == 1e-3
    # said as the rule, 0.1 % and the floor of 1e-9, never as 1e-3·|expected| ≈ 7e-05
    assert cell_comment(wrong) == ("Wrong: neither within 0.1 % of the expected value nor "
                                   "within ±1·10⁻⁹ of it (eq. 6.11).")


def test_only_full_marks_say_100_percent():
    from workbook.classwork.gradebook import GradebookRow
    from workbook.classwork.messages import percent

    assert percent(99.96) == "99.9" and percent(99.96, "cs") == "99,9"
    assert percent(100.0) == "100.0" and percent(99.44) == "99.4" and percent(3.571) == "3.6"
    row = GradebookRow("1", "A", ["a.xlsx"], "ok", points=99.96, max_points=100)
    assert row.percent == 99.9
