"""One bad cell must not sink a class: each damaged copy of a correct submission gets
exactly its outcome (one error line, or the grade of the correct file less the damaged
cell), in bounded time and memory; a batch of all of them still grades the correct file
and writes the gradebook, also on the parallel path.

The correct submission is the real class exercise with every answer cell holding the
expected value the class key records (as ``bench/bench_class.py`` fills it).
"""

from __future__ import annotations

import csv
import json
import time
import tracemalloc
from pathlib import Path

import openpyxl
import pytest

from tests.conftest import ROOT
from tests.workbook import hostile
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.verify import check_submissions, verify_submission
from workbook.reading.submission import named_cells, open_submission_values

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
# The bound for a cell at XFD1048576 or a whole-sheet name: 10 s and 500 MB.
MAX_SECONDS = 10.0
MAX_PEAK_MB = 500.0


def _fill(member, expected: dict, schema: list, target: Path, date_cell=None) -> Path:
    wb = openpyxl.load_workbook(member.path)
    for item in schema:
        ws = wb[item["sheet"]]
        for cell, value in zip(item["cells"], expected[item["name"]], strict=True):
            ws[cell] = value
            if (item["sheet"], cell) == date_cell:
                ws[cell].number_format = "yyyy-mm-dd hh:mm"
    wb.save(target)
    return target


@pytest.fixture(scope="module")
def correct(tmp_path_factory):
    folder = tmp_path_factory.mktemp("hostile-class")
    roster = folder / "roster.csv"
    roster.write_text("id;name\n1;Eva Dvořáková\n2;Jan Novák\n", encoding="utf-8")
    result = make_class(roster, CLASS_TEMPLATE, folder / "out", seed=3, quiet=True, workers=1)
    manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
    schema, student = manifest["answers"], manifest["students"][0]
    good = _fill(result.members[0], student["expected"], schema, folder / "1-Eva.xlsx")
    item = next(a for a in schema if a["name"].startswith("K_"))
    target = hostile.Target(item["name"], item["sheet"], item["cells"][0],
                            hostile.sheet_part(good, item["sheet"]))
    report = verify_submission(good, load_key(result.manifest))
    assert report.status == "checked" and report.points == report.max_points
    return result, good, target, report, (schema, student)


def _measured(func):
    tracemalloc.start()
    start = time.perf_counter()
    try:
        value = func()
    finally:
        seconds = time.perf_counter() - start
        peak = tracemalloc.get_traced_memory()[1] / 1e6
        tracemalloc.stop()
    return value, seconds, peak


@pytest.mark.parametrize("name", sorted(hostile.CELL_CASES))
def test_each_damaged_file_gets_exactly_its_outcome(correct, tmp_path, name):
    klass, good, target, good_report, _ = correct
    path = hostile.make_cell_case(good, tmp_path, name, target)
    report, seconds, peak = _measured(lambda: verify_submission(path, load_key(klass.manifest)))
    outcome = hostile.CELL_CASES[name][1]
    if isinstance(outcome, type):
        assert report.status == "error", report.cells[:1]
        assert "\n" not in report.error and path.name in report.error
        with pytest.raises(outcome) as raised:
            named_cells(open_submission_values(path), target.name)
        assert type(raised.value) is outcome
    else:
        _, lost, reason = outcome
        assert report.status == "checked", report.error
        assert report.max_points == good_report.max_points
        assert report.count("right") == good_report.count("right") - lost
        # The rubric gives the damaged cell's block its points in proportion to its cells
        # right (workbook.classwork.rubric.BlockScore.points); the report rounds to 2 decimals.
        block = next(b for b in good_report.scores if target.name in b.names)
        per_cell = block.max_points / block.cells
        assert report.points == pytest.approx(good_report.points - lost * per_cell, abs=0.005)
        damaged = next(r for r in report.cells if r.name == target.name and r.cell == target.cell)
        if reason is None:
            assert damaged.status == "right"
        else:
            assert (damaged.status, damaged.reason) == ("missing", reason)
    assert seconds < MAX_SECONDS and peak < MAX_PEAK_MB, (seconds, peak)


def test_a_number_in_a_date_formatted_cell_is_a_number(correct, tmp_path):
    klass, _, target, good_report, (schema, student) = correct
    path = _fill(klass.members[0], student["expected"], schema, tmp_path / "1-Eva.xlsx",
                 date_cell=(target.sheet, target.cell))
    assert "yyyy" in openpyxl.load_workbook(path)[target.sheet][target.cell].number_format
    report = verify_submission(path, load_key(klass.manifest))
    assert report.points == good_report.max_points


def test_a_batch_of_every_damaged_file_grades_the_correct_one(correct, tmp_path, capsys):
    # Ten files or more go to two worker processes: the parallel path.
    klass, good, target, good_report, _ = correct
    damaged = [hostile.make_cell_case(good, tmp_path, name, target)
               for name in sorted(hostile.CELL_CASES)]
    files = [damaged[0], good, *damaged[1:]]
    gradebook = tmp_path / "grades.csv"
    run = check_submissions(files, key=klass.manifest, gradebook=gradebook, quiet=True)
    assert [Path(r.path) for r in run.reports] == files
    assert run.reports[1].points == good_report.max_points
    for report, path in zip(run.reports, files, strict=True):
        assert report.status in ("checked", "flagged", "error")
        if report.status == "error":
            assert "\n" not in report.error and path.name in report.error
    rows = _read_csv(gradebook)
    # One row per roster student: every file is Eva's, and several checked files of one
    # student get no points (which one counts is the instructor's decision).
    assert [row[:4] for row in rows[1:]] == [
        ["1", "Eva Dvořáková", ", ".join(p.name for p in files), ""],
        ["2", "Jan Novák", "", ""]]
    assert rows[1][6].startswith("flagged") and rows[2][6] == "no submission"
    # With the damaged files that cannot be read, the correct file's points stand.
    unreadable = [p for p, r in zip(files, run.reports, strict=True) if r.status == "error"]
    assert len(unreadable) == sum(isinstance(o, type) for _, o in hostile.CELL_CASES.values())
    second = tmp_path / "grades-2.csv"
    check_submissions([good, *unreadable], key=klass.manifest, gradebook=second, quiet=True)
    eva = _read_csv(second)[1]
    assert eva[2].split(", ")[0] == good.name
    assert eva[3:6] == [str(good_report.max_points), str(good_report.max_points), "100.0"]


def _read_csv(path: Path) -> list[list[str]]:
    with open(path, encoding="utf-8-sig", newline="") as handle:
        return list(csv.reader(handle))
