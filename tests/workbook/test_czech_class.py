"""A Czech class of three through LibreOffice, checked as an instructor checks it.

Jiří Nováček fills his exercise with the solution's formulas in LibreOffice, but types
the y column of the 12-heading swing by hand, 0.01° off (so L, δk, δk² and the metrics
after it follow the wrong y), and hands it in as an .ods saved by LibreOffice; Ondřej
Žák hands in a copy of Jiří's .xlsx under his own name; Eva Dvořáková hands in nothing.
verify (through the command line, as an instructor runs it) must read the .ods as the
.xlsx it came from, speak Czech (the class was generated with --lang cs), say each
spoiled block in one line, follow the error through (L, δk, δk² and the metrics are
consistent with his y: only the y block loses its points), withhold the copy's points
and flag both students, and give Eva a gradebook row without points.
"""

from __future__ import annotations

import csv
import shutil

import openpyxl
import pytest

from tests.workbook.test_end_to_end import CLASS_TEMPLATE, fill_like_a_student
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.rubric import DEFAULT_RUBRIC
from workbook.classwork.verify import verify_submission
from workbook.cli import main
from workbook.recalc import convert, recalculate

pytestmark = pytest.mark.libreoffice

ROSTER = "Osobní číslo;Příjmení;Jméno\n101;Nováček;Jiří\n102;Dvořáková;Eva\n103;Žák;Ondřej\n"
Y_OFF = 0.01  # degrees: outside the 5e-4° of an angle (TOLERANCES["angle"])
Y_POINTS = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "y_{n}")
WOULD_BE = f"{100 - Y_POINTS:g}/100"  # the default rubric: only the y_12 block is lost


@pytest.fixture(scope="module")
def handed_in(tmp_path_factory):
    from tests.libreoffice import require_libreoffice

    require_libreoffice()
    folder = tmp_path_factory.mktemp("czech-class")
    roster = folder / "roster.csv"
    roster.write_bytes(ROSTER.encode("cp1250"))  # as a Czech Excel exports it
    klass = make_class(roster, CLASS_TEMPLATE, folder / "class", seed=31, quiet=True,
                       lang="cs")
    jiri, _eva, ondrej = klass.members
    key = load_key(klass.manifest)
    y_typed = {(e.name, e.index): e.value + Y_OFF for e in key.by_id["101"].expected
               if e.name == "y_12"}
    work = folder / "work"
    work.mkdir()
    typed = fill_like_a_student(jiri.path, jiri.variant.scenario, work / "typed.xlsx",
                                spoil=y_typed, lang="cs")
    saved = recalculate(typed, work / jiri.path.name)  # saved by LibreOffice
    inbox = folder / "submissions"
    inbox.mkdir()
    ods = convert(saved, "ods", inbox)  # Jiří saves it as .ods
    copy = shutil.copyfile(saved, inbox / ondrej.path.name)  # Ondřej hands in Jiří's file
    return klass, saved, ods, copy


def test_an_ods_hand_in_is_graded_as_the_xlsx_it_was_saved_from(handed_in):
    klass, saved, ods, _copy = handed_in
    key = load_key(klass.manifest)
    from_ods = verify_submission(ods, key)
    from_xlsx = verify_submission(saved, key)
    assert from_ods.read_from == "ods" and from_xlsx.read_from == ""
    assert from_ods.student_id == "101" and from_ods.max_points == from_xlsx.max_points == 100
    assert len(from_ods.cells) > 300
    assert [(c.name, c.index, c.status) for c in from_ods.cells] == \
        [(c.name, c.index, c.status) for c in from_xlsx.cells]
    wrong = {c.name for c in from_ods.cells if c.status != "right"}
    # y_12 typed 0.01° off: L = K − y, δk = L − ψ, δk², and the 12-heading metrics follow
    assert {"y_12", "L_12", "dk_12", "dk2_12"} <= wrong
    assert all(name.endswith("_12") for name in wrong), wrong
    # only y itself is wrong: what follows it is computed right from his y
    assert {c.name for c in from_ods.cells if c.status == "wrong"} == {"y_12"}
    assert from_ods.points == 100 - Y_POINTS
    # the same work saved as an Excel 97-2003 .xls by LibreOffice
    xls = convert(saved, "xls", ods.parent.parent / "xls")
    from_xls = verify_submission(xls, key)
    assert from_xls.read_from == "xls" and from_xls.student_id == "101"
    assert [(c.name, c.index, c.status) for c in from_xls.cells] == \
        [(c.name, c.index, c.status) for c in from_xlsx.cells]
    y = [c for c in from_ods.cells if c.name == "y_12"]
    assert all(c.status == "wrong" and c.found == pytest.approx(c.expected + Y_OFF, abs=1e-9)
               for c in y)


def test_the_instructor_run_in_czech(handed_in, tmp_path, capsys):
    klass, _saved, ods, copy = handed_in
    grades, moodle = tmp_path / "hodnoceni.csv", tmp_path / "moodle.csv"
    status = main(["verify", str(ods), str(copy), "--key", str(klass.manifest),
                   "--gradebook", str(grades), "--moodle", str(moodle), "--annotate",
                   "--quiet"])
    out, err = capsys.readouterr()
    assert status == 0 and err == ""
    lines = out.splitlines()
    jiri = lines[0]
    assert jiri.startswith(f"{ods.name}: 101 Jiří Nováček: {WOULD_BE} bodů (98,0 %), správně ")
    assert jiri.endswith("[načteno z .ods]")
    assert "  POZOR jeho data odevzdal i student 103 (Ondřej Žák) v souboru " \
           f"{copy.name}" in lines
    # one line per spoiled block (13 cells each), not one per cell
    y_line = next(line for line in lines if " y_12 " in line)
    assert y_line.startswith("  chybně  y_12 (Kompenzace 12!") and y_line.endswith(
        f"13 buněk): 13 chybných, největší odchylka 0,01 — 0/{Y_POINTS:g} bodů")
    L_line = next(line for line in lines if " L_12 " in line)
    assert L_line.startswith("  konzistentní L_12 (Kompenzace 12!") and (
        "13 buněk): 13 konzistentních (shodné s vaším sloupcem y) — " in L_line)
    assert sum(f"jinak {WOULD_BE})" in line for line in lines) == 2
    assert sum(" y_12" in line for line in lines) == 2  # Jiří's and Ondřej's copy
    ondrej = next(line for line in lines if line.startswith(f"{copy.name}: "))
    assert ondrej.startswith(f"{copy.name}: 103 Ondřej Žák: {WOULD_BE} bodů ")
    assert "  POZOR data studenta 101 (Jiří Nováček)" in lines
    assert sum(line.startswith("  body zadrženy, protože je soubor označen") for line in lines) == 2
    table = lines[lines.index("Přehled") + 1:-1]
    assert table[0].split() == ["student", "body", "stav"]
    assert [row.split()[:4] for row in table[1:]] == [
        ["101", "Jiří", "Nováček", "—"], ["102", "Eva", "Dvořáková", "—"],
        ["103", "Ondřej", "Žák", "—"]]
    assert table[2].endswith("neodevzdáno")
    assert lines[-1].startswith("zkontrolováno souborů: 2/2, označeno: 2, bez odevzdání: 1; ")
    with open(grades, encoding="utf-8-sig", newline="") as handle:
        rows = list(csv.reader(handle))
    assert [r[:4] for r in rows[1:]] == [["101", "Jiří Nováček", ods.name, ""],
                                         ["102", "Eva Dvořáková", "", ""],
                                         ["103", "Ondřej Žák", copy.name, ""]]
    assert rows[2][6] == "no submission"
    with open(moodle, encoding="utf-8-sig", newline="") as handle:
        assert list(csv.reader(handle)) == [["ID number", "compass-workbook points"],
                                            ["101", ""], ["102", ""], ["103", ""]]
    # The annotated copy of the .ods is an .xlsx in Czech: Kontrola first, Czech comments.
    checked = ods.with_name(f"{ods.stem}-checked.xlsx")
    wb = openpyxl.load_workbook(checked)
    assert wb.sheetnames[0] == "Kontrola" and "Kompenzace 12" in wb.sheetnames
    sheet = [[c.value for c in row] for row in wb["Kontrola"].iter_rows()]
    assert sheet[5][:2] == ["Načteno z", ".ods"]
    comments = {c.comment.text for ws in wb.worksheets for row in ws.iter_rows()
                for c in row if c.comment is not None}
    assert "Chybně: hodnota neleží v rozmezí ±0,0005 od očekávané hodnoty (rov. 6.8)." \
        in comments
    assert "Číslo se liší od klíče, ale je shodné s vaším sloupcem y: plný počet bodů " \
        "(rov. 6.9)." in comments
    assert all(t.startswith(("Chybně: ", "Chybí: ", "Číslo se liší od klíče, ale je shodné "))
               for t in comments), comments
    header = sheet[11]
    blocks = {row[0]: row for row in sheet[12:] if row[0]}
    assert blocks["y_12"][header.index("body")] == 0
    assert blocks["L_12"][header.index("body")] == blocks["L_12"][header.index("z")]

    # The instructor accepts the flagged files: the .ods gets its points.
    assert main(["verify", str(ods), str(copy), "--key", str(klass.manifest), "--moodle",
                 str(moodle), "--accept-flagged", "--force", "--quiet"]) == 0
    capsys.readouterr()
    key = load_key(klass.manifest)
    points = verify_submission(ods, key).points
    with open(moodle, encoding="utf-8-sig", newline="") as handle:
        assert list(csv.reader(handle))[1:] == [["101", str(points)], ["102", ""],
                                                ["103", str(points)]]
