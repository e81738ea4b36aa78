"""The Azimuth sheet: the DDU's computation from three field readings and two accelerations.

Pitch (eq. 4.9), roll (eq. 4.13, with eq. 4.11 as printed beside it), A^ϑ (eq. 4.15),
A^γ (eq. 4.17), A = A^γ·A^ϑ (eq. 4.18, MMULT), C = Aᵀ (eq. 4.19 corrected, TRANSPOSE),
the levelled field h = C·b (MMULT), the heading by the two-argument arctangent (eq.
4.6–4.7 corrected) and by the printed one-argument form, declination, and the
inclination of eq. 2.1 read back.  The readings are simulated by the core for the
scenario's attitude; an exercise does not say which (the attitude is the answer).
"""

from __future__ import annotations

from .. import styles
from ..layout import BuildContext, Sheet

__all__ = ["build_azimuth"]


def _matrix_label(sh: Sheet, row: int, key: str, equation: str, name: str) -> None:
    sh.label(f"A{row}", key)
    sh.text(f"E{row}", sh.ctx.eq(equation), styles.EQUATION)
    sh.text(f"F{row}", name, styles.EQUATION)


def _scalar_rows(sh: Sheet, row: int, rows) -> int:
    """`Sheet.named_rows` in columns A, B, E, F with the matrix number format.

    ``rows`` holds (label key, defined name, formula, expected, equation, quantity);
    returns the next free row.
    """
    return sh.named_rows(row, [(key, name, formula, expected, "matrix", equation, quantity)
                               for key, name, formula, expected, equation, quantity in rows])


def build_azimuth(ctx: BuildContext) -> None:
    az = ctx.results.azimuth
    sc = ctx.results.scenario
    sh = ctx.new_sheet("azimuth", ctx.t("sheet.azimuth"))
    ws = sh.ws
    sh.label("A1", "az.title", styles.TITLE)
    if ctx.exercise:
        sh.label("A2", "az.subtitle_exercise", styles.SUBTITLE)
    else:
        sh.label("A2", "az.subtitle", styles.SUBTITLE, heading=sc.azimuth.heading_deg,
                 pitch=sc.azimuth.pitch_deg, roll=sc.azimuth.roll_deg)
    sh.header(4, 1, [ctx.t("az.quantity"), "x", "y", "z", ctx.t("metric.equation"),
                     ctx.t("metric.name")])
    # Given readings.
    row = 5
    sh.label(f"A{row}", "az.readings", styles.HEADER)
    sh.merge(f"A{row}:F{row}")
    row += 1
    sh.label(f"A{row}", "az.b_body")
    for j, value in enumerate(az.b_body):
        sh.value(f"{'BCD'[j]}{row}", value, styles.GIVEN, "accel")
    sh.text(f"E{row}", "A/m", styles.EQUATION)
    sh.text(f"F{row}", "field_body", styles.EQUATION)
    ctx.define("field_body", ws, f"B{row}:D{row}", given=True)
    row += 1
    sh.label(f"A{row}", "az.accel")
    sh.value(f"B{row}", az.a_x, styles.GIVEN, "accel")
    sh.value(f"C{row}", az.a_y, styles.GIVEN, "accel")
    sh.text(f"E{row}", ctx.eq("4.8, 4.12") + " (m/s²)", styles.EQUATION)
    sh.text(f"F{row}", "accel_x, accel_y", styles.EQUATION)
    ctx.define("accel_x", ws, f"B{row}", given=True)
    ctx.define("accel_y", ws, f"C{row}", given=True)
    row += 2

    sh.label(f"A{row}", "az.attitude", styles.HEADER)
    sh.merge(f"A{row}:F{row}")
    row += 1
    scalars = [
        ("az.pitch", "pitch", "=-DEGREES(ASIN(accel_x/gravity))", az.pitch_deg, "4.9", "attitude"),
        ("az.roll", "roll", "=DEGREES(ASIN(accel_y/SQRT(gravity^2-accel_x^2)))", az.roll_deg,
         "4.13", "attitude"),
        ("az.roll_level", "roll_level", "=-DEGREES(ATAN(accel_y/gravity))", az.roll_level_deg,
         "4.11 (printed)", "attitude"),
    ]
    row = _scalar_rows(sh, row, scalars)
    sh.label(f"A{row}", "az.roll_note", styles.NOTE)
    sh.merge(f"A{row}:F{row}")
    sh.height(row, 28)
    row += 2

    # Rotation matrices, element by element (eq. 4.15, 4.17).
    cos_t, sin_t = "COS(RADIANS(pitch))", "SIN(RADIANS(pitch))"
    cos_g, sin_g = "COS(RADIANS(roll))", "SIN(RADIANS(roll))"
    element_blocks = [
        ("az.A_pitch", "A_pitch", "4.15", az.pitch_matrix,
         [[cos_t, "0", f"-{sin_t}"], ["0", "1", "0"], [sin_t, "0", cos_t]]),
        ("az.A_roll", "A_roll", "4.17", az.roll_matrix,
         [["1", "0", "0"], ["0", cos_g, sin_g], ["0", f"-{sin_g}", cos_g]]),
    ]
    for key, name, equation, expected, cells in element_blocks:
        _matrix_label(sh, row, key, equation, name)
        for i in range(3):
            for j in range(3):
                sh.formula(f"{'BCD'[j]}{row + i}", f"={cells[i][j]}", expected[i, j],
                           quantity="matrix", equation=equation, name=name, index=3 * i + j,
                           kind="matrix")
        ctx.define(name, ws, f"B{row}:D{row + 2}")
        row += 4
    # C·A is the identity whoever computes it: a check on the student's C and A, not an
    # answer (its label says what it must be).
    array_blocks = [
        ("az.A", "A_matrix", "4.18", az.earth2body, "=MMULT(A_roll,A_pitch)", "answer"),
        ("az.C", "C_matrix", "4.19 (corr.)", az.body2earth, "=TRANSPOSE(A_matrix)", "answer"),
        ("az.CA", "CA_check", "4.19", az.inverse_check,
         '=IF(COUNT(C_matrix,A_matrix)<18,"",MMULT(C_matrix,A_matrix))' if ctx.exercise
         else "=MMULT(C_matrix,A_matrix)", "computed"),
    ]  # in an exercise the check stays empty until both matrices are filled in
    for key, name, equation, expected, formula, role in array_blocks:
        _matrix_label(sh, row, key, equation, name)
        sh.array(f"B{row}:D{row + 2}", formula, expected, quantity="matrix", equation=equation,
                 name=name, kind="matrix", role=role)
        ctx.define(name, ws, f"B{row}:D{row + 2}")
        row += 4
    sh.label(f"A{row}", "az.C_note", styles.NOTE)
    sh.merge(f"A{row}:F{row}")
    sh.height(row, 28)
    row += 2

    sh.label(f"A{row}", "az.levelled_block", styles.HEADER)
    sh.merge(f"A{row}:F{row}")
    row += 1
    sh.label(f"A{row}", "az.levelled")
    sh.array(f"B{row}:D{row}", "=TRANSPOSE(MMULT(C_matrix,TRANSPOSE(field_body)))",
             az.levelled, quantity="field", equation="4.19", name="field_level", kind="accel")
    sh.text(f"E{row}", ctx.eq("4.19") + " (A/m)", styles.EQUATION)
    sh.text(f"F{row}", "field_level", styles.EQUATION)
    ctx.define("field_level", ws, f"B{row}:D{row}")
    row += 1
    h_x, h_y, h_z = "INDEX(field_level,1,1)", "INDEX(field_level,1,2)", "INDEX(field_level,1,3)"
    results = [
        ("az.heading_magnetic", "heading_magnetic",
         f"=MOD(DEGREES(ATAN2({h_x},-{h_y})),360)", az.heading_magnetic_deg, "4.6–4.7 (corr.)",
         "heading"),
        ("az.heading_printed", "heading_printed", f"=DEGREES(ATAN(-{h_y}/{h_x}))",
         az.heading_printed_deg, "4.7 (printed)", "heading"),
        ("az.heading_true", "heading_true", "=MOD(heading_magnetic+declination,360)",
         az.heading_true_deg, "2.1, 4.2.4", "heading"),
        ("az.inclination", "inclination_level",
         f"=DEGREES(ATAN(ABS({h_z})/SQRT({h_x}^2+{h_y}^2)))", az.inclination_deg, "2.1",
         "attitude"),
        ("az.field_total", "field_total_level", "=SQRT(SUMSQ(field_level))", az.field_total,
         "4.3", "field"),
    ]
    row = _scalar_rows(sh, row, results)
    sh.label(f"A{row}", "az.atan2_note", styles.NOTE)
    sh.merge(f"A{row}:F{row + 1}")
    sh.height(row, 30)
    row += 2
    sh.widths({"A": 52, "B": 19, "C": 19, "D": 19, "E": 20, "F": 18})
    sh.page(f"A1:F{row}", landscape=False, freeze="B5")
