"""``compass-workbook verify`` in-process: reports, JSON, gradebook, annotate, exit status."""

from __future__ import annotations

import csv
import json
import re
import zipfile

import openpyxl
import pytest

from tests.conftest import ROOT
from workbook.cli import main

CLASS_TEMPLATE = str(ROOT / "templates" / "class-exercise.toml")


def _class(tmp_path, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n1;Jiří Nováček\n2;Eva Dvořáková\n", encoding="utf-8")
    assert main(["class", str(roster), "-t", CLASS_TEMPLATE, "-o", str(tmp_path / "c")]) == 0
    capsys.readouterr()
    return tmp_path / "c"


def _submit(folder, file_name, target, spoil=None):
    """The student's values typed in (what a spreadsheet saves), ``spoil`` = {name: value}."""
    manifest = json.loads((folder / "manifest.json").read_text(encoding="utf-8"))
    student = next(s for s in manifest["students"] if s["file"] == file_name)
    wb = openpyxl.load_workbook(folder / file_name)
    for item in manifest["answers"]:
        for cell, value in zip(item["cells"], student["expected"][item["name"]], strict=True):
            wb[item["sheet"]][cell] = value
    for name, value in (spoil or {}).items():
        item = next(a for a in manifest["answers"] if a["name"] == name)
        wb[item["sheet"]][item["cells"][0]] = value
    wb.save(target)
    return target


def test_report_gradebook_annotate_and_a_broken_file(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    subs = tmp_path / "subs"
    subs.mkdir()
    good = _submit(folder, "1-Jiri-Novacek.xlsx", subs / "1-Jiri-Novacek.xlsx")
    spoiled = _submit(folder, "2-Eva-Dvorakova.xlsx", subs / "2-Eva-Dvorakova.xlsx",
                      spoil={"variance_24": 1.0, "total_error_12": "#DIV/0!"})
    broken = subs / "3-broken.xlsx"
    broken.write_bytes(b"")
    grades = tmp_path / "grades.csv"
    status = main(["verify", str(good), str(spoiled), str(broken), "--key",
                   str(folder / "manifest.json"), "--gradebook", str(grades), "--annotate"])
    out, err = capsys.readouterr()
    assert status == 1  # one file could not be read
    lines = out.splitlines()
    assert lines[0].startswith("1-Jiri-Novacek.xlsx: 1 Jiří Nováček: 100/100 points (100.0 %), "
                               "533 right")
    # The default rubric: the 9 metrics of a swing share 5 points; two of them are lost.
    assert "2-Eva-Dvorakova.xlsx: 2 Eva Dvořáková: 98.89/100" in out and 100 - 2 * 5 / 9 == \
        pytest.approx(98.89, abs=0.005)
    assert "  wrong   variance_24 (Swing 24!" in out and "found 1" in out
    assert "  missing total_error_12 (Swing 12!" in out and "error value #DIV/0!" in out
    assert lines[-1] == (f"2 of 3 files checked; gradebook {grades}; "
                         "2 annotated copies (*-checked.xlsx)")
    # the class's table: one line per roster student
    table = lines[lines.index("Summary") + 1:-1]
    assert table[0].split() == ["student", "points", "status"]
    assert table[1].split()[:4] == ["1", "Jiří", "Nováček", "100/100"]
    assert table[2].split()[:4] == ["2", "Eva", "Dvořáková", "98.89/100"]
    assert err.startswith("3-broken.xlsx: ERROR ") and err.count("\n") == 1
    assert err.count("3-broken.xlsx") == 1  # the file is named once
    with open(grades, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    assert rows[1][:6] == ["1", "Jiří Nováček", "1-Jiri-Novacek.xlsx", "100", "100", "100.0"]
    assert rows[2][3:7] == ["98.89", "100", "98.9", "ok"]
    assert rows[3][3] == "" and rows[3][6].startswith("error: ")  # no student named
    copy = subs / "2-Eva-Dvorakova-checked.xlsx"
    annotated = openpyxl.load_workbook(copy)
    assert annotated.sheetnames[0] == "Checked"
    assert annotated.sheetnames[1:] == openpyxl.load_workbook(spoiled).sheetnames
    comments = [c.comment.text for ws in annotated.worksheets for row in ws.iter_rows()
                for c in row if c.comment is not None]
    wrong, missing = sorted(comments, key=lambda t: not t.startswith("Wrong"))
    # variance_24 is a metric: its relative tolerance said as a percentage (no size)
    assert re.fullmatch(r"Wrong: neither within 0\.1 % of the expected value nor within "
                        r"±1·10⁻⁹ of it \(eq\. [0-9.]+\)\.", wrong), wrong
    assert missing.startswith("Missing: the cell holds error value #DIV/0!")
    # The copy keeps the charts of the exercise (docs/teaching-guide.md says so).
    charts = [n for n in zipfile.ZipFile(copy).namelist() if n.startswith("xl/charts/chart")]
    handed_out = [n for n in zipfile.ZipFile(folder / "2-Eva-Dvorakova.xlsx").namelist()
                  if n.startswith("xl/charts/chart")]
    assert len(charts) == len(handed_out) > 0

    # The outputs exist now: refused without --force, before anything is checked.
    status = main(["verify", str(good), "--key", str(folder), "--gradebook", str(grades)])
    assert status == 1 and "--force" in capsys.readouterr().err


def test_json_and_exit_zero_with_wrong_answers(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "1-Jiri-Novacek.xlsx", tmp_path / "1-Jiri-Novacek.xlsx",
                  spoil={"K_24": 0.0})
    assert main(["verify", str(sub), "--key", str(folder / "manifest.json"), "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["all_read"] is True
    (report,) = data["submissions"]
    assert (report["student_id"], report["wrong"], report["missing"]) == ("1", 1, 0)
    wrong = [c for c in report["cells"] if c["status"] == "wrong"]
    assert wrong[0]["name"] == "K_24" and wrong[0]["found"] == 0.0
    # one gradebook row per roster student: 2 handed in nothing
    rows = data["gradebook_rows"]
    assert [(r["student_id"], r["status"], r["points"]) for r in rows] == [
        ("1", "ok", report["points"]), ("2", "no submission", None)]


def test_another_students_file_is_flagged(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "2-Eva-Dvorakova.xlsx", tmp_path / "1-Jiri-Novacek.xlsx")
    assert main(["verify", str(sub), "--key", str(folder)]) == 0
    out = capsys.readouterr().out
    assert "  FLAG data of student 2 (Eva Dvořáková)" in out and "1 flagged" in out


def test_without_key_the_core_checks_an_exercise(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "1-Jiri-Novacek.xlsx", tmp_path / "mine.xlsx")
    assert main(["verify", str(sub)]) == 0
    assert "mine.xlsx: 1 Jiří Nováček:" in capsys.readouterr().out


def test_the_class_answer_key_and_annotated_copies_are_skipped(tmp_path, capsys):
    # `verify DIR/*.xlsx` on a class folder meets the answer key and, on a second run,
    # the copies the first run annotated; neither is a student's submission.
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n1;Eva\n", encoding="utf-8")
    out = tmp_path / "class"
    assert main(["class", str(roster), "-t", str(ROOT / "templates" / "class-exercise.toml"), "-o", str(out), "--quiet"]) == 0
    assert main(["verify", str(out / "1-Eva.xlsx"), "--key", str(out / "manifest.json"),
                 "--annotate", "--quiet"]) == 0
    assert (out / "1-Eva-checked.xlsx").is_file()
    # A copy recognised by its name alone would hide a student called "Adam Checked".
    (out / "2-Adam-checked.xlsx").write_bytes((out / "1-Eva.xlsx").read_bytes())
    capsys.readouterr()
    files = sorted(str(p) for p in out.glob("*.xlsx"))
    assert main(["verify", *files, "--key", str(out / "manifest.json"), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "answer-key.xlsx: skipped, the class's answer key" in text
    assert "1-Eva-checked.xlsx: skipped, an annotated copy" in text
    assert "2-Adam-checked.xlsx: 1 Eva:" in text
    assert "2 of 2 files checked" in text


def test_a_key_of_another_class_gives_errors_not_grades(tmp_path, capsys):
    # The acceptance run: submissions of the seed-2025 class checked with the seed-2024
    # key (the template's default) were graded 105/404 with exit 0.
    key_folder = _class(tmp_path, capsys)
    roster = tmp_path / "roster.csv"
    other = tmp_path / "c2025"
    assert main(["class", str(roster), "-t", CLASS_TEMPLATE, "-o", str(other),
                 "--seed", "2025", "--quiet"]) == 0
    capsys.readouterr()
    sub = _submit(other, "1-Jiri-Novacek.xlsx", tmp_path / "1-Jiri-Novacek.xlsx")
    grades = tmp_path / "grades.csv"
    status = main(["verify", str(sub), "--key", str(key_folder / "manifest.json"),
                   "--gradebook", str(grades), "--quiet"])
    out, err = capsys.readouterr()
    assert status == 1
    assert err == ("1-Jiri-Novacek.xlsx: ERROR this workbook is from "
                   "class seed 2025 but the key is for seed 2024; use that class's "
                   "manifest.json\n")
    with open(grades, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    # a roster student whose one file could not be checked: no points, the error
    assert rows[1][:2] == ["1", "Jiří Nováček"]
    assert rows[1][3:6] == ["", "", ""] and rows[1][6].startswith("error: ")
    assert rows[2][:2] == ["2", "Eva Dvořáková"] and rows[2][3] == ""
    assert rows[2][6] == "no submission"


def test_gradebook_for_a_czech_excel_is_semicolon_separated(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "2-Eva-Dvorakova.xlsx", tmp_path / "2-Eva-Dvorakova.xlsx")
    grades = tmp_path / "grades.csv"
    assert main(["verify", str(sub), "--key", str(folder), "--gradebook", str(grades),
                 "--gradebook-delimiter", "semicolon", "--quiet"]) == 0
    raw = grades.read_bytes()
    assert raw.startswith(b"\xef\xbb\xbf")  # UTF-8 with BOM, as with commas
    lines = raw.decode("utf-8-sig").splitlines()
    assert lines[0].startswith("id;name;file;points;max;percent;status;K_24;y_24;L_24;dk_24;dk2_24;"
                               "trendline_24;metrics_24;")
    assert lines[1].startswith("1;Jiří Nováček;;;;;no submission;;;")
    assert lines[2].startswith("2;Eva Dvořáková;2-Eva-Dvorakova.xlsx;100;100;100.0;ok;1;2;1;2;1;4;5;")


def test_results_are_kept_when_an_annotated_copy_cannot_be_written(tmp_path, capsys, monkeypatch):
    # A read-only folder of submissions (simulated: the tests may run as root, whom
    # permissions do not stop): the report and the gradebook are still written, the
    # message points to --annotate-dir, and with it the copies go elsewhere.
    from workbook.classwork import annotate
    from workbook.errors import OutputFolderError

    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "1-Jiri-Novacek.xlsx", tmp_path / "1-Jiri-Novacek.xlsx")
    real_save = annotate.save_workbook_reproducibly

    def read_only(wb, target, **kwargs):
        if target.parent == sub.parent:
            raise OutputFolderError(f"{target}: cannot write in the folder "
                                    f"'{target.parent}' (Read-only file system); choose a "
                                    "folder you may write to")
        return real_save(wb, target, **kwargs)

    monkeypatch.setattr(annotate, "save_workbook_reproducibly", read_only)
    grades = tmp_path / "grades.csv"
    assert main(["verify", str(sub), "--key", str(folder), "--gradebook", str(grades),
                 "--annotate", "--quiet"]) == 1
    out, err = capsys.readouterr()
    assert "1-Jiri-Novacek.xlsx: 1 Jiří Nováček: 100/100 points" in out
    assert grades.is_file() and "--annotate-dir DIR" in err
    copies = tmp_path / "copies"  # not there yet: created, as `class -o` creates its folder
    assert main(["verify", str(sub), "--key", str(folder), "--annotate-dir", str(copies),
                 "--quiet"]) == 0
    assert (copies / "1-Jiri-Novacek-checked.xlsx").is_file()
    nowhere = tmp_path / "no-such-parent" / "copies"
    assert main(["verify", str(sub), "--key", str(folder), "--annotate-dir", str(nowhere),
                 "--quiet"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "does not exist; create it" in err
    assert not nowhere.parent.exists()


def test_the_gradebook_failing_keeps_the_reports(tmp_path, capsys, monkeypatch):
    from workbook.classwork import verify
    from workbook.errors import OutputWriteError

    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "1-Jiri-Novacek.xlsx", tmp_path / "1-Jiri-Novacek.xlsx")

    def full_disk(*args, **kwargs):
        raise OutputWriteError("grades.csv: could not be written (No space left on device); "
                               "nothing was left behind — check the free space and the "
                               "folder, then run again")

    monkeypatch.setattr(verify, "write_gradebook", full_disk)
    assert main(["verify", str(sub), "--key", str(folder), "--gradebook",
                 str(tmp_path / "grades.csv"), "--quiet"]) == 1
    out, err = capsys.readouterr()
    assert "100/100 points" in out and "No space left on device" in err


def test_a_file_given_three_times_is_checked_once(tmp_path, capsys):
    folder = _class(tmp_path, capsys)
    sub = _submit(folder, "1-Jiri-Novacek.xlsx", tmp_path / "1-Jiri-Novacek.xlsx")
    grades = tmp_path / "grades.csv"
    assert main(["verify", str(sub), str(sub), str(tmp_path / "." / sub.name), "--key",
                 str(folder), "--gradebook", str(grades), "--annotate", "--quiet"]) == 0
    out = capsys.readouterr().out
    assert out.count("skipped, given more than once") == 2
    assert "1 of 1 files checked" in out
    with open(grades, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    # one row for the file given three times, one for the roster's student who handed in nothing
    assert [row[:3] for row in rows[1:]] == [["1", "Jiří Nováček", "1-Jiri-Novacek.xlsx"],
                                             ["2", "Eva Dvořáková", ""]]


def test_control_characters_of_a_roster_never_reach_the_terminal(tmp_path, capsys):
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n1;Eva\x1b[2J Dvořáková\n", encoding="utf-8")
    out = tmp_path / "c"
    assert main(["class", str(roster), "-t", CLASS_TEMPLATE, "-o", str(out), "--quiet"]) == 0
    capsys.readouterr()
    sub = next(out.glob("1-*.xlsx"))
    assert main(["verify", str(sub), "--key", str(out), "--quiet"]) == 0
    text = capsys.readouterr().out
    assert "Dvořáková" in text and "\x1b" not in text
