"""verify's feedback: the class's language, comments that tell nothing of the answer, the
short report, the complete gradebook and the Moodle import.

The submissions are the stand-in workbook of ``synthetic.py`` (the real defined names,
another layout); ``test_czech_class.py`` runs the real exercise through LibreOffice.
"""

from __future__ import annotations

import csv
import re

import openpyxl
import pytest

from tests.conftest import ROOT
from tests.workbook import synthetic
from workbook.classwork.annotate import annotate_submission, cell_comment
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.gradebook import gradebook_rows, write_gradebook, write_moodle_import
from workbook.classwork.grading import TOLERANCES, tolerance_for
from workbook.classwork.messages import MESSAGES, PLURALS, count, flag_text, message, number
from workbook.classwork.report import CellResult, SubmissionReport, format_report, format_summary
from workbook.classwork.rubric import DEFAULT_RUBRIC, tidy_points
from workbook.classwork.verify import check_submissions, verify_submission, verify_submissions
from workbook.writing.i18n import LABELS

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
ROSTER = "id;jméno\n101;Jiří Nováček\n102;Eva Dvořáková\n103;Ondřej Žák\n"


def _build(variant, identity, lang):
    return synthetic.build_synthetic(variant.scenario, mode="exercise", identity=identity)


@pytest.fixture(scope="module")
def czech_class(tmp_path_factory):
    folder = tmp_path_factory.mktemp("czech")
    roster = folder / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    return make_class(roster, CLASS_TEMPLATE, folder / "out", seed=9, quiet=True, lang="cs",
                      build=_build, write=synthetic.write_synthetic)


def _fill(member, target, spoil=None):
    """Every answer typed in, ``spoil`` = {(name, index): value} replaced."""
    identity = {"student_id": member.student.id, "student_name": member.student.name,
                "variant_id": member.variant.variant_id, "class_seed": "9"}
    built = synthetic.build_synthetic(member.variant.scenario, identity=identity)
    for entry in built.ledger.answers():
        built.workbook[entry.sheet][entry.cell] = (spoil or {}).get((entry.name, entry.index),
                                                                   entry.expected)
    synthetic.write_synthetic(built, target, force=True)
    return target


# --- texts as data ------------------------------------------------------------------


def test_every_message_has_both_languages_and_the_same_fields():
    field = re.compile(r"{(\w+)}")
    for key, (en, cs) in MESSAGES.items():
        assert en and cs, key
        assert set(field.findall(en)) == set(field.findall(cs)), key
    for word, (en, cs) in PLURALS.items():
        assert len(en) == 2 and len(cs) == 3, word


def test_czech_counts_and_numbers_read_as_a_czech_teacher_writes_them():
    # Czech plural: 1 buňka, 2–4 buňky, 5 and more buněk
    assert [count(n, "cell", "cs") for n in (1, 3, 5, 25)] == [
        "1 buňka", "3 buňky", "5 buněk", "25 buněk"]
    assert count(13, "wrong", "cs") == "13 chybných" and count(2, "wrong", "cs") == "2 chybné"
    assert count(1, "cell") == "1 cell" and count(2, "cell") == "2 cells"
    assert number(0.0264, "cs", 3) == "0,0264" and number(0.0264, "en", 3) == "0.0264"
    assert number(1e-9, "cs") == "1·10⁻⁹" and number(4.6e-22, "en", 2) == "4.6·10⁻²²"


def test_flags_are_said_in_czech():
    assert flag_text("data of student 103 (Ondřej Žák)", "cs") == "data studenta 103 (Ondřej Žák)"
    assert flag_text("two files for student 101: a.xlsx, b.xlsx", "cs") == (
        "více souborů studenta 101: a.xlsx, b.xlsx")
    assert flag_text("their data were handed in by student 103 (Ondřej Žák) in x.xlsx",
                     "cs") == "jeho data odevzdal i student 103 (Ondřej Žák) v souboru x.xlsx"
    assert flag_text("no answers filled in", "en") == "no answers filled in"
    from workbook.classwork.messages import skip_text

    assert skip_text("the class's answer key", "cs") == "klíč správných odpovědí třídy"
    assert skip_text("an annotated copy written by verify --annotate", "cs") == (
        "opravená kopie zapsaná příkazem verify --annotate")


@pytest.mark.parametrize("case", ["empty", "text", "csv", "xls", "encrypted", "ods",
                                  "truncated", "no_workbook", "plain_zip", "bad_xml"])
def test_why_a_common_broken_file_was_not_checked_is_said_in_czech(case, tmp_path):
    """The faults students hand in (an empty or truncated upload, a renamed text, .xls or
    .ods, a password, a damaged sheet), as the reader words them, each have their Czech
    sentence; the file name and the library's own detail stay as they are."""
    from tests.workbook import hostile
    from workbook.classwork.messages import error_text
    from workbook.classwork.report import format_report

    make, _ = hostile.CASES[case]
    path = make(tmp_path)
    report = verify_submission(path, recalc=False)
    assert report.status == "error"
    czech = error_text(report.error, "cs")
    assert czech != report.error and czech.startswith(f"{path}: ")
    fault = report.error.removeprefix(f"{path}: ").split(" (")[0].split(";")[0]
    assert fault not in czech  # the English fault is gone, not merely followed by Czech
    assert format_report(report, lang="cs") == \
        f"{path.name}: CHYBA {czech.removeprefix(f'{path}: ')}"
    assert error_text(report.error, "en") == report.error


# --- comments that do not leak --------------------------------------------------------


_SUPERSCRIPTS = str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")


def _numbers(text: str) -> list[float]:
    """Every number a text says: 0.1, 0,1, 1·10⁻⁹."""
    found = []
    for m in re.finditer(r"(\d+(?:[.,]\d+)?)(?:·10([⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+))?", text):
        value = float(m.group(1).replace(",", "."))
        if m.group(2):
            value *= 10.0 ** int(m.group(2).translate(_SUPERSCRIPTS))
        found.append(value)
    return found


def _wrong(name, quantity, expected, index=0):
    return CellResult(name, index, quantity, "Swing 24", "K16", expected, expected * 1.5 + 1,
                      "wrong", "", "6.11")


@pytest.mark.parametrize("lang", ["en", "cs"])
def test_a_relative_tolerance_says_nothing_of_the_expected_value(lang):
    # A comment that depends on the expected value leaks it: "±6e-05" on δc said that
    # δc ≈ 0.06 (1e-3 relative).  For every kind with a relative tolerance, the comment on
    # a wrong cell is the same whatever the expected value, and holds no number derived
    # from it.
    relative = [(name, quantity) for name, quantity in
                (("total_error_24", "total_error"), ("reduction_24", "percent"),
                 ("coef_24", "coefficient"), ("field_total_level", "field"),
                 ("dk2_24", "residual_squared"))]
    for name, quantity in relative:
        tol = tolerance_for(name, 2, quantity)
        assert tol.rel > 0, name
        texts = set()
        for expected in (0.0712, 57.3, 3.7e-9, 4321.5):
            text = cell_comment(_wrong(name, quantity, expected, index=2), lang)
            texts.add(text)
            for said in _numbers(text):  # none is the value or its tolerance width, ±10 %
                for leaked in (expected, tol.rel * expected):
                    assert not 0.9 <= said / leaked <= 1.1, (name, text)
        assert len(texts) == 1, texts
    # the metric's rule as the teaching guide gives it: 1e-3 relative, 1e-9 absolute
    assert TOLERANCES["metric"].rel == 1e-3 and TOLERANCES["metric"].abs == 1e-9
    assert cell_comment(_wrong("total_error_24", "total_error", 0.07), "cs") == (
        "Chybně: hodnota neleží ani v rozmezí 0,1 % očekávané hodnoty, ani v rozmezí "
        "±1·10⁻⁹ od ní (rov. 6.11).")


def test_an_absolute_tolerance_is_given_as_its_number():
    # angles are right within 5e-4° absolute (TOLERANCES["angle"])
    assert TOLERANCES["angle"] .rel == 0 and TOLERANCES["angle"].abs == 5e-4
    text = cell_comment(_wrong("y_24", "deviation", 12.3), "cs")
    assert text == "Chybně: hodnota neleží v rozmezí ±0,0005 od očekávané hodnoty (rov. 6.11)."
    missing = CellResult("K_24", 0, "heading", "Swing 24", "C5", 1.0, "#DIV/0!", "missing",
                         "error value #DIV/0!", "6.8")
    assert cell_comment(missing, "cs") == ("Chybí: buňka obsahuje chybovou hodnotu #DIV/0!; "
                                           "očekává se číslo (rov. 6.8).")
    empty = CellResult("K_24", 0, "heading", "Swing 24", "C5", 1.0, None, "missing", "empty")
    assert cell_comment(empty, "cs") == "Chybí: buňka je prázdná; očekává se číslo."


# --- the short report --------------------------------------------------------------


def _column(name, n, status, found_offset):
    return [CellResult(name, i, "deviation", "Swing 12", f"E{5 + i}", 0.5 * i,
                       0.5 * i + found_offset * (i + 1), status) for i in range(n)]


def test_a_wrong_column_is_one_line_with_its_largest_error_and_verbose_lists_the_cells():
    # A trendline of the wrong order spoils the whole y column: 13 cells, one line.
    cells = [*_column("K_12", 13, "right", 0.0), *_column("y_12", 13, "wrong", 0.002)]
    report = SubmissionReport("x.xlsx", "checked", "101", "Jiří Nováček", cells=cells)
    lines = format_report(report).splitlines()
    # the largest |found − expected| is that of the last row, 13 × 0.002
    assert lines[1:] == ["  wrong   y_12 (Swing 12!E5:E17, 13 cells): 13 wrong, "
                         "largest error 0.026"]
    report.lang = "cs"
    lines = format_report(report).splitlines()
    assert lines[0] == ("x.xlsx: 101 Jiří Nováček: 13/26 bodů (50,0 %), správně 13, "
                        "chybně 13, chybí 0")
    assert lines[1] == ("  chybně  y_12 (Swing 12!E5:E17, 13 buněk): 13 chybných, "
                        "největší odchylka 0,026")
    empty = [CellResult("K_24", i, "heading", "Swing 24", f"C{5 + i}", float(i), None,
                        "missing", "empty") for i in range(25)]
    lines = format_report(SubmissionReport("x.xlsx", "checked", cells=empty, lang="cs")).splitlines()
    assert lines[1] == ("  chybí   K_24 (Swing 24!C5:C29, 25 buněk): 25 chybějících "
                        "(nevyplněno)")
    verbose = format_report(report, verbose=True).splitlines()
    assert len(verbose) == 2 + 13
    assert verbose[2] == "    chybně  y_12[0] (Swing 12!E5): očekáváno 0, nalezeno 0,002"


def test_a_block_that_reports_points_and_a_new_status_slots_in():
    # A grader that gives points per block and a verdict "consistent" (computed right
    # from the student's own upstream answers) is shown without a change of the text code.
    cells = _column("y_12", 3, "consistent", 0.01) + _column("L_12", 2, "wrong", 0.1)
    report = SubmissionReport("x.xlsx", "checked", cells=cells)
    blocks = report.blocks
    assert [b.name for b in blocks] == ["y_12", "L_12"]
    assert blocks[0].status == "consistent" and blocks[0].counts == {"consistent": 3}
    blocks[0].points, blocks[0].max_points = 6, 6
    from workbook.classwork.report import _block_line

    assert _block_line(blocks[0], "en") == ("  consistent y_12 (Swing 12!E5:E7, 3 cells): "
                                            "3 consistent (consistent with your own values) "
                                            "— 6/6 points")
    blocks[0].cells = [c._replace(upstream=("coef_12",)) for c in blocks[0].cells]
    assert _block_line(blocks[0], "cs") == ("  konzistentní y_12 (Swing 12!E5:E7, 3 buňky): "
                                            "3 konzistentní (shodné s vašimi koeficienty) "
                                            "— 6/6 bodů")


def test_summary_table_and_gradebook_rows_for_a_czech_class(czech_class, tmp_path):
    key = load_key(czech_class.manifest)
    assert key.lang == "cs"
    a, b, c = czech_class.members
    (tmp_path / "in").mkdir()
    mine = _fill(a, tmp_path / "in" / a.path.name, spoil={("K_24", 3): 99.0})
    # 103 hands in 101's finished file under their own name; 102 hands in nothing
    copied = _fill(a, tmp_path / "in" / c.path.name)
    run = check_submissions([mine, copied], key=czech_class.manifest, quiet=True,
                            gradebook=tmp_path / "grades.csv", moodle=tmp_path / "moodle.csv")
    assert run.lang == "cs" and [r.lang for r in run.reports] == ["cs", "cs"]
    by_id = {r.student_id: r for r in run.reports}
    assert by_id["103"].flags == ["data of student 101 (Jiří Nováček)"]
    # the student whose data were handed in by another is flagged too
    assert by_id["101"].status == "flagged"
    assert by_id["101"].flags == [f"their data were handed in by student 103 (Ondřej Žák) "
                                  f"in {c.path.name}"]
    rows = run.rows
    assert [(r.student_id, r.status, r.points) for r in rows] == [
        ("101", "flagged", None), ("102", "no submission", None), ("103", "flagged", None)]
    most = by_id["101"].max_points
    # K_24[3] spoiled: the K block's points shared by its 25 cells (the default rubric)
    k_points = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "K_{n}")
    less = tidy_points(most - k_points / 25)
    assert rows[0].would_be == (less, most) and rows[2].would_be == (most, most)
    table = format_summary(rows, "cs").splitlines()
    assert table[0] == "Přehled"
    assert table[1].split() == ["student", "body", "stav"]
    assert table[2].split()[:4] == ["101", "Jiří", "Nováček", "—"]
    assert table[2].endswith(f"body zadrženy, jinak {number(less, 'cs')}/{most}")
    assert table[3].split()[3:] == ["—", "neodevzdáno"]
    with open(tmp_path / "grades.csv", encoding="utf-8-sig", newline="") as handle:
        grades = list(csv.reader(handle))
    assert [g[:4] for g in grades[1:]] == [["101", "Jiří Nováček", a.path.name, ""],
                                           ["102", "Eva Dvořáková", "", ""],
                                           ["103", "Ondřej Žák", c.path.name, ""]]
    assert grades[2][6] == "no submission"
    assert grades[3][6] == (f"flagged: data of student 101 (Jiří Nováček); points withheld, "
                            f"would be {most}/{most}")
    # Moodle: the roster id as "ID number", one grade column, no points = empty grade
    with open(tmp_path / "moodle.csv", encoding="utf-8-sig", newline="") as handle:
        moodle = list(csv.reader(handle))
    assert moodle == [["ID number", "compass-workbook points"], ["101", ""], ["102", ""],
                      ["103", ""]]
    # the instructor accepts the flagged files: the points are given
    accepted = gradebook_rows(run.reports, key, accept_flagged=True)
    assert [(r.student_id, r.points) for r in accepted] == [("101", less), ("102", None),
                                                           ("103", most)]
    out = write_moodle_import(accepted, tmp_path / "moodle-accepted.csv")
    assert out.read_text(encoding="utf-8-sig").splitlines()[1:] == [
        f"101,{less}", "102,", f"103,{most}"]


def test_a_non_submitter_whose_data_were_handed_in_is_flagged_in_the_gradebook(czech_class,
                                                                               tmp_path):
    key = load_key(czech_class.manifest)
    a, b, _c = czech_class.members
    copied = _fill(a, tmp_path / b.path.name)  # 102 hands in 101's file; 101 hands in nothing
    reports = verify_submissions([copied], key, quiet=True)
    rows = gradebook_rows(reports, key)
    assert rows[0].status == "no submission" and rows[0].points is None
    assert rows[0].flags == [f"their data were handed in by student 102 (Eva Dvořáková) in "
                             f"{b.path.name}"]
    out = write_gradebook(rows, tmp_path / "grades.csv")
    first = out.read_text(encoding="utf-8-sig").splitlines()[1]
    assert first.startswith("101,Jiří Nováček,,,,,no submission; flagged: their data")


def test_the_language_comes_from_the_manifest_and_lang_overrides_it(czech_class, tmp_path):
    a = czech_class.members[0]
    path = _fill(a, tmp_path / a.path.name, spoil={("y_24", 2): 1.0, ("variance_8", 0): None})
    run = check_submissions([path], key=czech_class.manifest, quiet=True, annotate=True)
    text = format_report(run.reports[0])
    assert re.match(rf"{re.escape(a.path.name)}: 101 Jiří Nováček: \d+(,\d+)?/\d+ bodů "
                    r"\(\d+,\d %\), správně ", text.splitlines()[0])
    wb = openpyxl.load_workbook(run.annotated[0])
    assert wb.sheetnames[0] == "Kontrola" and wb.active.title == "Kontrola"
    sheet = [[c.value for c in row] for row in wb["Kontrola"].iter_rows()]
    assert sheet[0][0] == "Zkontrolováno programem compass-workbook verify"
    assert sheet[2][:2] == ["Soubor", path.name] and sheet[3][:2] == ["Student", "101 Jiří Nováček"]
    assert re.fullmatch(r"\d+(,\d+)?/\d+ bodů \(\d+,\d %\)", sheet[4][1])
    assert sheet[11][:5] == ["Blok", "Buňky", "správně", "chybně", "chybí"]
    assert sheet[11][5:7] == ["body", "z"]
    comments = {c.comment.text for ws in wb.worksheets for row in ws.iter_rows()
                for c in row if c.comment is not None}
    assert comments == {"Chybně: hodnota neleží v rozmezí ±0,0005 od očekávané hodnoty "
                        "(rov. 6.9).", "Chybí: buňka je prázdná; očekává se číslo (rov. 6.11)."}
    # No text of the Checked sheet gives an expected value away.
    expected = [c.expected for c in run.reports[0].cells if c.status != "right"]
    flat = " ".join(str(v) for row in sheet for v in row if v is not None)
    for value in expected:
        for digits in (2, 3, 6, 10):
            assert number(value, "cs", digits) not in flat and number(value, "en", digits) not in flat
    english = check_submissions([path], key=czech_class.manifest, quiet=True, lang="en",
                                annotate=True, force=True)
    assert format_report(english.reports[0]).splitlines()[0].startswith(
        f"{a.path.name}: 101 Jiří Nováček: ") and " right, " in format_report(english.reports[0])
    assert openpyxl.load_workbook(english.annotated[0]).sheetnames[0] == "Checked"


def test_without_a_key_the_workbook_speaks_its_own_language(tmp_path):
    # The built workbook's sheet titles say its language (Parametry, Srovnání, Azimut).
    from workbook.classwork.messages import workbook_language

    assert workbook_language(["Čti mě", LABELS["sheet.parameters"][1]]) == "cs"
    assert workbook_language(["Read me", "Parameters"]) == "en"
    assert workbook_language(["Sheet1"]) == ""
    assert message("report.no_identity", "cs") == "(bez identity studenta)"


def test_annotated_copy_of_a_report_keeps_the_checked_sheet_in_english_by_default(
        czech_class, tmp_path):
    a = czech_class.members[0]
    path = _fill(a, tmp_path / a.path.name, spoil={("y_24", 2): 1.0})
    report = verify_submissions([path], load_key(czech_class.manifest), quiet=True)[0]
    assert report.lang == ""  # the synthetic workbook's sheet titles are in no language
    wb = openpyxl.load_workbook(annotate_submission(report))
    assert wb.sheetnames[0] == "Checked"


def test_the_equation_a_comment_cites_is_said_in_the_class_language():
    from workbook.classwork.messages import equation_text

    # the ledger's references (workbook/writing/sheets/*): as printed, corrected, sections, tables
    assert equation_text("6.14 (printed)", "cs") == "rov. 6.14 ve vytištěném tvaru"
    assert equation_text("6.11 (corr.)", "cs") == "opravená rov. 6.11"
    assert equation_text("6.11 (corr.)") == "eq. 6.11 corrected"
    assert equation_text("2.1, 4.2.4", "cs") == "rov. 2.1, kap. 4.2.4"
    assert equation_text("6.2 step 2", "cs") == "rov. 6.2, krok 2"
    assert equation_text("tab. 4.1", "cs") == "tab. 4.1"
    wrong = CellResult("efficiency_printed_12", 0, "efficiency", "Swing 12", "K20", 41.7, 41.6,
                       "wrong", "", "6.14 (printed)")
    assert cell_comment(wrong, "cs").endswith("(rov. 6.14 ve vytištěném tvaru).")


def test_two_files_of_one_student_are_one_row_without_points_even_accepted(czech_class,
                                                                             tmp_path):
    key = load_key(czech_class.manifest)
    a = czech_class.members[0]
    first = _fill(a, tmp_path / "a.xlsx")
    second = _fill(a, tmp_path / "b.xlsx", spoil={("K_24", 0): 1.0})
    reports = verify_submissions([first, second], key, quiet=True)
    for accept in (False, True):
        rows = gradebook_rows(reports, key, accept_flagged=accept)
        assert len(rows) == 3  # one per roster student
        assert rows[0].files == ["a.xlsx", "b.xlsx"] and rows[0].points is None
        assert rows[0].status_text() == ("flagged: two files for student 101: a.xlsx, b.xlsx")
        assert [r.status for r in rows[1:]] == ["no submission", "no submission"]


def test_a_rubric_block_of_several_names_is_one_line_with_its_rectangles():
    # metrics_24 = two metrics in K16:K17 and one in K19 (a gap), all graded as one block
    # of the rubric: one line, its cells as the rectangles they fill, the block's points.
    from workbook.classwork.rubric import parse_rubric, score_blocks

    cells = [CellResult("total_error_24", 0, "total_error", "Swing 24", "K16", 1.0, 2.0, "wrong"),
             CellResult("variance_24", 0, "variance", "Swing 24", "K17", 1.0, 1.0, "right"),
             CellResult("std_dev_24", 0, "std_dev", "Swing 24", "K19", 1.0, 3.0, "wrong")]
    rubric = parse_rubric({"metrics_{n}": {"names": ["total_error_{n}", "variance_{n}",
                                                      "std_dev_{n}"], "points": 6}})
    report = SubmissionReport("x.xlsx", "checked", cells=cells,
                              scores=score_blocks(cells, rubric))
    (block,) = report.blocks
    assert block.name == "metrics_24" and block.range == "Swing 24!K16:K17, K19"
    assert (block.points, block.max_points) == (2, 6)  # 1 of 3 cells right: 6 / 3
    assert format_report(report).splitlines()[1] == (
        "  wrong   metrics_24 (Swing 24!K16:K17, K19, 3 cells): 2 wrong, largest error 2; "
        "1 right — 2/6 points")
