"""Follow-through: a mistake costs once.

A student fits Swing 24 with a 5th-order trendline instead of the 6th (eq. 6.8) and
computes everything after it from those coefficients.  The trendline block is wrong;
y, L, δk, δk² and the metrics of Swing 24 are *consistent* and earn their points, so the
submission loses exactly the trendline block of the default rubric (4 of 100 points).

The student's values are computed here independently of the evaluator: numpy's
polynomial fit and the thesis's equations 6.8–6.14 written out in the test; the
LibreOffice test has a real spreadsheet compute them from typed formulas.
"""

from __future__ import annotations

import re

import numpy as np
import openpyxl
import pytest
from openpyxl.worksheet.formula import ArrayFormula

from tests.conftest import ROOT
from tests.workbook.test_end_to_end import fill_like_a_student
from workbook.classwork.annotate import annotate_submission
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.classwork.followthrough import consistent_reason
from workbook.classwork.rubric import DEFAULT_RUBRIC
from workbook.classwork.verify import verify_submission
from workbook.recalc import recalculate

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
ROSTER = "id,name\n101,Jiří Nováček\n102,Eva Dvořáková\n"
TRENDLINE_POINTS = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "trendline_{n}")
Y_POINTS = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "y_{n}")
SWING_24_AFTER_TRENDLINE = ("y_24", "L_24", "dk_24", "dk2_24", "total_error_24",
                            "efficiency_24", "efficiency_printed_24", "residual_rms_24",
                            "residual_max_24", "reduction_24")


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fair")
    roster = folder / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    return make_class(roster, CLASS_TEMPLATE, folder / "class", seed=77, quiet=True, lang="cs")


def _given(wb, name):
    sheet, ref = next(iter(wb.defined_names[name].destinations))
    return np.array([c[0].value for c in wb[sheet][ref.replace("$", "")]], dtype=float)


def _order_5_answers(wb) -> dict[str, np.ndarray]:
    """Swing 24 computed by the thesis's steps with a 5th-order trendline (x⁶ term 0)."""
    psi, delta = _given(wb, "psi_24"), _given(wb, "delta_24")
    c5 = np.polynomial.polynomial.polyfit(psi / 360, delta, 5) / 360.0 ** np.arange(6)
    coef = np.concatenate([[0.0], c5[::-1]])  # x⁶ first, as the Swing sheet lists them
    K = psi + delta
    y = np.polyval(coef, psi)
    L = K - y
    dk = L - psi
    dk2 = dk ** 2
    total_error = dk2.mean()                                   # eq. 6.11
    std_dev = np.sqrt((delta ** 2).mean())                     # eq. 6.12, 6.13
    efficiency = 100 * np.sqrt(total_error) / std_dev          # eq. 6.14
    return {"coef_24": coef, "y_24": y, "L_24": L, "dk_24": dk, "dk2_24": dk2,
            "total_error_24": np.array([total_error]), "efficiency_24": np.array([efficiency]),
            "efficiency_printed_24": np.array([std_dev / total_error]),
            "residual_rms_24": np.array([np.sqrt(total_error)]),
            "residual_max_24": np.array([np.abs(dk).max()]),
            "reduction_24": np.array([100 - efficiency])}


def _assert_only_the_trendline_lost(report):
    by_name: dict[str, set[str]] = {}
    for c in report.cells:
        by_name.setdefault(c.name, set()).add(c.status)
    assert by_name["coef_24"] == {"wrong"}
    for name in SWING_24_AFTER_TRENDLINE:
        assert by_name[name] <= {"consistent", "right"} and "consistent" in by_name[name], name
    others = {s for n, statuses in by_name.items() if n not in SWING_24_AFTER_TRENDLINE
              and n != "coef_24" for s in statuses}
    assert others == {"right"}
    y = next(c for c in report.cells if c.name == "y_24" and c.status == "consistent")
    assert y.reason == "consistent with your coefficients" and y.upstream == ("coef_24",)
    assert consistent_reason(y.upstream, "cs") == "shodné s vašimi koeficienty"
    trendline = next(b for b in report.scores if b.key == "trendline_24")
    assert trendline.points == 0 and trendline.max_points == TRENDLINE_POINTS
    assert report.max_points == 100 and report.points == 100 - TRENDLINE_POINTS


def test_a_wrong_trendline_order_costs_only_the_trendline(klass, tmp_path):
    key = load_key(klass.manifest)
    assert key.rubric == DEFAULT_RUBRIC
    member = klass.members[0]
    student = key.by_id["101"]
    wb = openpyxl.load_workbook(member.path)
    mine = _order_5_answers(wb)
    for e in student.expected:
        wb[e.sheet][e.cell] = float(mine[e.name][e.index]) if e.name in mine else e.value
    wb.save(tmp_path / member.path.name)
    report = verify_submission(tmp_path / member.path.name, key)
    assert report.status == "checked", report.flags
    _assert_only_the_trendline_lost(report)
    # JSON: the verdict, its reason and the block points (new keys; the old ones kept)
    data = report.to_dict()
    assert data["consistent"] == report.count("consistent") > 30
    trendline = next(b for b in data["blocks"] if b["block"] == "trendline_24")
    assert trendline["points"] == 0 and trendline["wrong"] == 7 and data["points"] == 100 - TRENDLINE_POINTS
    # The annotated copy: a consistent cell keeps its colour and says why it earns points;
    # the Checked sheet lists the points per block.
    copy = openpyxl.load_workbook(annotate_submission(report))
    y = next(c for c in report.cells if c.name == "y_24" and c.status == "consistent")
    assert copy[y.sheet][y.cell].comment.text == (  # the class is Czech: so is its copy
        "Číslo se liší od klíče, ale je shodné s vašimi koeficienty: plný počet bodů (rov. 6.8).")
    assert copy[y.sheet][y.cell].fill.fgColor.rgb != "FFFF9999"  # not the wrong cells' red
    sheet = copy["Kontrola"]
    header = [c.value for c in sheet[12]]
    points, of = header.index("body"), header.index("z")
    checked = {row[0].value: (row[points].value, row[of].value)
               for row in sheet.iter_rows(min_row=13) if row[0].value}
    assert checked["trendline_24"] == (0, TRENDLINE_POINTS)
    assert checked["y_24"] == (Y_POINTS, Y_POINTS)


def _move_down(wb, sheet: str, rows: int) -> None:
    """What inserting ``rows`` rows at the top of ``sheet`` does: cells and names move."""
    ws = wb[sheet]
    ws.move_range(f"A1:Z{ws.max_row}", rows=rows)
    quoted = f"'{sheet}'!"
    for defined in wb.defined_names.values():
        if defined.attr_text.startswith(quoted):
            defined.attr_text = quoted + re.sub(
                r"\$(\d+)", lambda m: f"${int(m.group(1)) + rows}",
                defined.attr_text[len(quoted):])


def test_follow_through_finds_the_given_data_of_a_moved_sheet(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    student = key.by_id["101"]
    wb = openpyxl.load_workbook(member.path)
    mine = _order_5_answers(wb)
    for e in student.expected:
        wb[e.sheet][e.cell] = float(mine[e.name][e.index]) if e.name in mine else e.value
    sheet = next(e.sheet for e in student.expected if e.name == "y_24")
    _move_down(wb, sheet, 3)
    wb.save(tmp_path / member.path.name)
    report = verify_submission(tmp_path / member.path.name, key)
    y = [c for c in report.cells if c.name == "y_24"]
    assert y[0].cell == "D8" and {c.status for c in y} <= {"consistent", "right"}
    _assert_only_the_trendline_lost(report)


def test_a_wrong_cell_that_no_own_input_explains_stays_wrong(klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[1]
    student = key.by_id["102"]
    wb = openpyxl.load_workbook(member.path)
    for e in student.expected:
        wb[e.sheet][e.cell] = e.value
    y = next(e for e in student.expected if e.name == "y_24" and e.index == 3)
    wb[y.sheet][y.cell] = y.value + 0.25  # a slip in one y; L of that row from it
    L = next(e for e in student.expected if e.name == "L_24" and e.index == 3)
    K = next(e for e in student.expected if e.name == "K_24" and e.index == 3)
    wb[L.sheet][L.cell] = K.value - (y.value + 0.25)
    wb.save(tmp_path / member.path.name)
    report = verify_submission(tmp_path / member.path.name, key)
    status = {(c.name, c.index): c.status for c in report.cells if c.status != "right"}
    # y is wrong (their coefficients are right, so y is not what they imply); L follows
    # their y: consistent; δk was left at the key's value: right (never taken away).
    assert status == {("y_24", 3): "wrong", ("L_24", 3): "consistent"}
    L_result = next(c for c in report.cells if (c.name, c.index) == ("L_24", 3))
    assert L_result.reason == "consistent with your y column"


def test_order_5_typed_in_libreoffice_loses_only_the_trendline(libreoffice, klass, tmp_path):
    key = load_key(klass.manifest)
    member = klass.members[0]
    typed = fill_like_a_student(member.path, member.variant.scenario, tmp_path / "typed.xlsx",
                                lang="cs")
    wb = openpyxl.load_workbook(typed)
    sheet = next(e.sheet for e in key.by_id["101"].expected if e.name == "coef_24")
    ws = wb[sheet]
    ws["K5"] = 0  # no x⁶ term: LINEST with 5 powers fills the 6 cells below
    ws["K6"] = ArrayFormula("K6:K11", "=TRANSPOSE(LINEST(delta_24,psi_24^{1,2,3,4,5}))")
    wb.save(typed)
    saved = recalculate(typed, tmp_path / member.path.name)
    report = verify_submission(saved, key)
    assert report.status == "checked", report.flags
    _assert_only_the_trendline_lost(report)


def test_the_charts_six_digit_equation_loses_nothing(libreoffice, klass, tmp_path):
    """The exercise offers the chart's trendline equation (6 significant digits) instead of
    LINEST: the rounded coefficients are right (coefficient tolerance 6 significant
    digits) and y computed from them is consistent with them (it is up to ~0.02° from
    the key's y, beyond the angle tolerance of 5e-4°)."""
    key = load_key(klass.manifest)
    member = klass.members[0]
    typed = fill_like_a_student(member.path, member.variant.scenario, tmp_path / "typed.xlsx",
                                lang="cs")
    wb = openpyxl.load_workbook(typed)
    coefficients = [e for e in key.by_id["101"].expected if e.name == "coef_24"]
    for e in coefficients:
        wb[e.sheet][e.cell] = float(f"{e.value:.6g}")
    wb.save(typed)
    saved = recalculate(typed, tmp_path / member.path.name)
    report = verify_submission(saved, key)
    statuses = {c.status for c in report.cells if c.name == "coef_24"}
    assert statuses == {"right"}
    y = [c for c in report.cells if c.name == "y_24"]
    assert {c.status for c in y} <= {"right", "consistent"}
    assert any(c.status == "consistent" and c.reason == "consistent with your coefficients"
               for c in y)
    assert report.points == report.max_points == 100


def test_a_wrong_pitch_carries_into_the_matrices_h_and_the_heading(klass, tmp_path):
    """The Azimuth sheet from a pitch 1° off: the rotation matrices (thesis section 3,
    A = A_roll · A_pitch, C = Aᵀ), h = C · b and the heading, written out here with
    numpy, are consistent with that pitch; only the pitch loses its points."""
    key = load_key(klass.manifest)
    member = klass.members[1]
    expected = {(e.name, e.index): e for e in key.by_id["102"].expected}
    wb = openpyxl.load_workbook(member.path)
    for e in expected.values():
        wb[e.sheet][e.cell] = e.value
    pitch = np.radians(expected[("pitch", 0)].value + 1.0)
    roll = np.radians(expected[("roll", 0)].value)
    a_pitch = np.array([[np.cos(pitch), 0, -np.sin(pitch)], [0, 1, 0],
                        [np.sin(pitch), 0, np.cos(pitch)]])
    a_roll = np.array([[1, 0, 0], [0, np.cos(roll), np.sin(roll)],
                       [0, -np.sin(roll), np.cos(roll)]])
    a = a_roll @ a_pitch
    c = a.T
    sheet, ref = next(iter(wb.defined_names["field_body"].destinations))
    body = np.array([cell.value for row in wb[sheet][ref.replace("$", "")] for cell in row])
    h = c @ body
    heading = np.degrees(np.arctan2(-h[1], h[0])) % 360
    mine = {"pitch": [np.degrees(pitch)], "A_pitch": a_pitch.ravel(), "A_matrix": a.ravel(),
            "C_matrix": c.ravel(), "CA_check": (c @ a).ravel(), "field_level": h,
            "heading_magnetic": [heading],
            "heading_printed": [np.degrees(np.arctan(-h[1] / h[0]))],
            "inclination_level": [np.degrees(np.arctan(abs(h[2]) / np.hypot(h[0], h[1])))]}
    declination = next(e for e in expected.values() if e.name == "heading_true").value - \
        next(e for e in expected.values() if e.name == "heading_magnetic").value
    mine["heading_true"] = [(heading + declination) % 360]
    for (name, index), e in expected.items():
        if name in mine:
            wb[e.sheet][e.cell] = float(mine[name][index])
    wb.save(tmp_path / member.path.name)
    report = verify_submission(tmp_path / member.path.name, key)
    status = {}
    for cell in report.cells:
        status.setdefault(cell.name, set()).add(cell.status)
    assert status["pitch"] == {"wrong"}
    for name in ("A_pitch", "A_matrix", "C_matrix", "field_level", "heading_magnetic",
                 "heading_printed", "heading_true", "inclination_level"):
        assert "consistent" in status[name] and status[name] <= {"consistent", "right"}, name
    assert "CA_check" not in status  # C·A = I is a check the exercise computes, not graded
    heading_cell = next(x for x in report.cells if x.name == "heading_magnetic")
    assert heading_cell.reason == "consistent with your h vector"
    lost = {b.key: b.max_points - b.points for b in report.scores if b.points < b.max_points}
    attitude = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "attitude")
    assert lost == {"attitude": pytest.approx(attitude / 3)}  # 1 of the 3 attitude cells
