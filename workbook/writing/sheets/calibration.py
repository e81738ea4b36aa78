"""The 3-D calibration sheet: an ellipsoid fitted to a calibration run as live formulas.

From the samples of `compass.calibration.solve_calibration` (the scenario's
`CalibrationPlan`): the design columns of the quadric, the fit as one ``LINEST``,
the quadric M, p, q, the hard iron V = −½M⁻¹p (MINVERSE, MMULT), A = M/det(M)^⅓
(MDETERM), B, the symmetric root W⁻¹ = A^½ by the Denman–Beavers iteration (the same
`SQRT_ITERATIONS` steps as the core), the corrected samples, their magnitudes and
AN4246's fit error, and a chart of raw and corrected samples in two projections.

In an exercise the student's answers are the fit (LINEST, M, p, q, V, k, det M, B, A),
the corrected magnitudes |c| and the fit error and fitness; the design columns, the
Denman–Beavers steps and the corrected components are worked formulas that follow the
student's A and V.  In a solution the sheet then sets the heading from the calibrated field beside the
thesis's 2-D swing compensation of the same aircraft (a level 24-heading swing read
with the same noise, its harmonic LINEST), both judged on the 1° grid as the Methods
sheet judges fits: one array formula each over g = ROW($A$1:$A$360) − 1.  An exercise
leaves that part out: it needs the true iron, which the student is to find.
"""

from __future__ import annotations

import math
from functools import cache, lru_cache

import numpy as np

from compass.calibration import SQRT_ITERATIONS, SWING_HEADINGS, solve_calibration

from .. import styles
from ..layout import BuildContext, FormulaColumn, Sheet, absolute, cell_ref
from .charts import CHART_ROWS, projection_chart
from .methods import GRID_INDEX

__all__ = ["build_calibration", "SHEET_TITLE"]

SHEET_TITLE = "3-D calibration"
"""The sheet's English title (``sheet.calibration``)."""

_TOP = 13  # first sample row
_DESIGN = ("x²+y²−2z²", "x²−2y²+z²", "xy", "xz", "yz")
# LINEST over B:I (x, y, z, the five design columns) lists them last first, then c₀:
# yz, xz, xy, u₂, u₁, z, y, x, c₀ — as c₅, c₄, c₃, c₂, c₁, c₈, c₇, c₆, c₀.
_LINEST_ORDER = (4, 3, 2, 1, 0, 7, 6, 5, 8)


def _matrix(sh: Sheet, top: int, col: int, formula, expected, *, name: str,
            quantity: str) -> None:
    """A 3×3 block of scalar answer formulas ``formula(i, j)`` from (col, top), under ``name``."""
    for i in range(3):
        for j in range(3):
            sh.formula(cell_ref(col + j, top + i), formula(i, j), expected[i][j],
                       quantity=quantity, name=name, index=3 * i + j, role="answer",
                       kind="matrix")
    sh.ctx.define(name, sh.ws, f"{cell_ref(col, top)}:{cell_ref(col + 2, top + 2)}")


def _design_formulas(row: int) -> tuple[tuple[str, str], ...]:
    """(cell, formula) of the design columns E…J of sample row ``row``."""
    b, c, d = f"$B{row}", f"$C{row}", f"$D{row}"
    design = (f"={b}^2+{c}^2-2*{d}^2", f"={b}^2-2*{c}^2+{d}^2", f"={b}*{c}", f"={b}*{d}",
              f"={c}*{d}", f"={b}^2+{c}^2+{d}^2")
    return tuple((cell_ref(col, row), formula) for col, formula in enumerate(design, start=5))


_DESIGN_COLUMNS = tuple(FormulaColumn("field", "cal_r" if col == 10 else f"cal_u{col - 4}",
                                      role="computed", kind="field") for col in range(5, 11))
"""The design columns E…J: u₁…u₅ and r."""


@lru_cache(maxsize=16)
def _sample_rows(n: int) -> tuple[tuple[str, ...], tuple[tuple[str, ...], ...], tuple]:
    """The cells of ``n`` samples: their numbers (A), x, y and z (B, C, D, one tuple per
    column), and each row's design cells (`_design_formulas`)."""
    rows = range(_TOP, _TOP + n)
    return (tuple(f"A{row}" for row in rows),
            tuple(tuple(f"{column}{row}" for row in rows) for column in "BCD"),
            tuple(_design_formulas(row) for row in rows))


def _samples(sh: Sheet, study, n: int) -> int:
    ctx = sh.ctx
    last = _TOP + n - 1
    sh.header(_TOP - 1, 1, ["i", "x [A/m]", "y [A/m]", "z [A/m]", *_DESIGN, "r = x²+y²+z²",
                            "c_x", "c_y", "c_z", "|c|", "|c|² − B²"])
    # Python floats: the same IEEE operations as numpy's scalars, without their overhead.
    samples = np.asarray(study.run.samples, dtype=float).tolist()
    numbers, sample_cells, design_cells = _sample_rows(n)
    sh.values(numbers, range(1, n + 1), styles.LABEL, "int")
    for refs, values in zip(sample_cells, zip(*samples, strict=True), strict=True):
        sh.values(refs, values, styles.GIVEN, "field")
    design = [(x * x + y * y - 2 * z * z, x * x - 2 * y * y + z * z, x * y, x * z, y * z,
               x * x + y * y + z * z) for x, y, z in samples]
    sh.formula_rows(_DESIGN_COLUMNS, design_cells, list(zip(*design, strict=True)))
    for col, stem in ((2, "x"), (3, "y"), (4, "z"), *((4 + k, f"u{k}") for k in range(1, 6)),
                      (10, "r")):
        ctx.define(f"cal_{stem}", sh.ws, f"{cell_ref(col, _TOP)}:{cell_ref(col, last)}")
    return last


def _fit(sh: Sheet, study, top: int, last: int) -> int:
    """LINEST, the quadric, V, k, det, A and B from row ``top``; returns the row after them."""
    ctx, cal = sh.ctx, study.calibration
    sh.label(f"A{top}", "cal.linest", styles.HEADER)
    sh.header(top, 2, ["yz", "xz", "xy", "x²−2y²+z²", "x²+y²−2z²", "z", "y", "x", "c₀"])
    linest = f"{cell_ref(2, top + 1)}:{cell_ref(10, top + 1)}"
    sh.array(linest, f"=LINEST($J${_TOP}:$J${last},$B${_TOP}:$I${last})",
             [cal.coefficients[k] for k in _LINEST_ORDER], quantity="calibration",
             name="cal_linest", kind="general")
    ctx.define("cal_linest", sh.ws, linest)
    # c_k in the core's order: c₁ … c₈, c₀ (module docstring of compass.calibration)
    c = {k: absolute(cell_ref(2 + _LINEST_ORDER.index(k), top + 1)) for k in range(9)}
    c1, c2, c3, c4, c5, c6, c7, c8, c0 = (c[k] for k in range(9))
    row = top + 3
    sh.label(f"A{row}", "cal.quadric")
    m_formulas = [[f"=1-{c1}-{c2}", f"=-{c3}/2", f"=-{c4}/2"],
                  [f"=-{c3}/2", f"=1-{c1}+2*{c2}", f"=-{c5}/2"],
                  [f"=-{c4}/2", f"=-{c5}/2", f"=1+2*{c1}-{c2}"]]
    _matrix(sh, row, 2, lambda i, j: m_formulas[i][j], cal.quadric, name="cal_M",
            quantity="calibration")
    sh.label(f"F{row}", "cal.p", styles.EQUATION)
    for i, ck in enumerate((c6, c7, c8)):
        sh.formula(cell_ref(7, row + i), f"=-{ck}", -cal.coefficients[5 + i],
                   quantity="calibration", name="cal_p", index=i, kind="general")
    ctx.define("cal_p", sh.ws, f"G{row}:G{row + 2}")
    sh.label(f"I{row}", "cal.q", styles.EQUATION)
    sh.formula(f"J{row}", f"=-{c0}", -cal.coefficients[8], quantity="calibration", name="cal_q",
               kind="general")
    ctx.define("cal_q", sh.ws, f"J{row}")
    row += 4
    sh.label(f"A{row}", "cal.offset")
    sh.array(f"B{row}:B{row + 2}", "=-0.5*MMULT(MINVERSE(cal_M),cal_p)", cal.offset,
             quantity="field", name="cal_V", kind="field")
    ctx.define("cal_V", sh.ws, f"B{row}:B{row + 2}")
    k = float(cal.offset @ cal.quadric @ cal.offset + cal.coefficients[8])
    det = float(np.linalg.det(cal.quadric))
    scalars = (("cal.k", "cal_k", "=SUMPRODUCT(MMULT(cal_M,cal_V),cal_V)-cal_q", k, "general"),
               ("cal.det", "cal_det", "=MDETERM(cal_M)", det, "matrix"),
               ("cal.field", "cal_B", "=SQRT(cal_k)/cal_det^(1/6)", cal.field_strength, "field"))
    for i, (key, name, formula, expected, kind) in enumerate(scalars):
        sh.label(f"D{row + i}", key)
        ref = f"G{row + i}"
        if name == "cal_k":
            sh.array(ref, formula, [expected], quantity="calibration", name=name, kind=kind)
        else:
            sh.formula(ref, formula, expected, quantity="field" if kind == "field" else "calibration",
                       name=name, kind=kind)
        sh.text(f"H{row + i}", name, styles.EQUATION)
        ctx.define(name, sh.ws, ref)
    row += 4
    sh.label(f"A{row}", "cal.ellipsoid")
    sh.array(f"B{row}:D{row + 2}", "=cal_M/cal_det^(1/3)", cal.ellipsoid, quantity="matrix",
             name="cal_A", kind="matrix")
    ctx.define("cal_A", sh.ws, f"B{row}:D{row + 2}")
    return row + 4


@cache
def _sqrt_steps(start: int) -> tuple[tuple[int, str, str, str, str], ...]:
    """(row, Y range, its formula, Z range, its formula) of each Denman–Beavers step after
    the start pair Y₀, Z₀ at rows ``start``…``start`` + 2."""
    y_prev = f"{cell_ref(2, start)}:{cell_ref(4, start + 2)}"
    z_prev = f"{cell_ref(6, start)}:{cell_ref(8, start + 2)}"
    steps = []
    for step in range(1, SQRT_ITERATIONS + 1):
        row = start + 3 * step
        y_ref = f"{cell_ref(2, row)}:{cell_ref(4, row + 2)}"
        z_ref = f"{cell_ref(6, row)}:{cell_ref(8, row + 2)}"
        steps.append((row, y_ref, f"=({absolute(y_prev)}+MINVERSE({absolute(z_prev)}))/2",
                      z_ref, f"=({absolute(z_prev)}+MINVERSE({absolute(y_prev)}))/2"))
        y_prev, z_prev = y_ref, z_ref
    return tuple(steps)


def _square_root(sh: Sheet, study, top: int) -> int:
    """The Denman–Beavers steps Y ← (Y + Z⁻¹)/2, Z ← (Z + Y⁻¹)/2 from Y₀ = A, Z₀ = I."""
    ctx = sh.ctx
    sh.label(f"A{top}", "cal.sqrt", styles.HEADER)
    sh.merge(f"A{top}:J{top}")
    row = top + 1
    sh.header(row, 2, ["Y", "", "", "", "Z"])
    row += 1
    sh.label(f"A{row}", "cal.sqrt_start")
    start = study.sqrt_pairs[0][0]
    for i in range(3):
        for j in range(3):
            sh.formula(cell_ref(2 + j, row + i), f"=INDEX(cal_A,{i + 1},{j + 1})", start[i, j],
                       quantity="matrix", role="computed", kind="matrix")
            sh.value(cell_ref(6 + j, row + i), 1.0 if i == j else 0.0, styles.GIVEN, "matrix")
    steps = _sqrt_steps(row)
    for step, ((y, z), (label_row, y_ref, y_formula, z_ref, z_formula)) in enumerate(
            zip(study.sqrt_pairs[1:], steps, strict=True), start=1):
        sh.label(f"A{label_row}", "cal.sqrt_step", k=step)
        final = step == SQRT_ITERATIONS
        sh.array(y_ref, y_formula, y, quantity="matrix", name="cal_Winv" if final else "",
                 role="computed", kind="matrix")
        sh.array(z_ref, z_formula, z, quantity="matrix", role="computed", kind="matrix")
    row = steps[-1][0]
    ctx.define("cal_Winv", sh.ws, steps[-1][1])
    sh.text(f"J{row}", ctx.t("cal.winv"), styles.EQUATION)
    return row + 4


def _corrected_formulas(row: int) -> tuple[tuple[str, str], ...]:
    """(cell, formula) of c = W⁻¹(b − V) in columns K…M of sample row ``row``, then of
    |c| and |c|² − B² in N and O."""
    w = [[f"INDEX(cal_Winv,{i + 1},{j + 1})" for j in range(3)] for i in range(3)]
    v = [f"INDEX(cal_V,{i + 1})" for i in range(3)]
    b = (f"$B{row}", f"$C{row}", f"$D{row}")
    return (*((cell_ref(11 + i, row),
               "=" + "+".join(f"{w[i][j]}*({b[j]}-{v[j]})" for j in range(3)))
              for i in range(3)),
            (f"N{row}", f"=SQRT(SUMSQ(K{row}:M{row}))"), (f"O{row}", f"=N{row}^2-cal_B^2"))


_CORRECTED_COLUMNS = (*(FormulaColumn("field", f"cal_c{axis}", role="computed", kind="field")
                        for axis in "xyz"),
                      FormulaColumn("field", "cal_mag", kind="field"),
                      FormulaColumn("field", "cal_res", role="computed", kind="field"))
"""c_x, c_y, c_z, |c| (an answer) and |c|² − B² (`_corrected_formulas`)."""


@lru_cache(maxsize=16)
def _corrected_rows(first: int, last: int) -> tuple[tuple[tuple[str, str], ...], ...]:
    return tuple(_corrected_formulas(row) for row in range(first, last + 1))


def _corrected(sh: Sheet, study, last: int) -> None:
    """c = W⁻¹(b − V), |c| and |c|² − B² in columns K…O of every sample row."""
    cal = study.calibration
    corrected = cal.correct(study.run.samples)
    magnitude = (corrected**2).sum(axis=1) ** 0.5
    components, sizes = corrected.tolist(), magnitude.tolist()
    b2 = cal.field_strength**2
    # Python's float ** 2 is numpy's scalar power: pow(), not the array's x·x
    sh.formula_rows(_CORRECTED_COLUMNS, _corrected_rows(_TOP, last),
                    [*zip(*components, strict=True), sizes, [size ** 2 - b2 for size in sizes]])
    for col, name in ((11, "cal_cx"), (12, "cal_cy"), (13, "cal_cz"), (14, "cal_mag"),
                      (15, "cal_res")):
        sh.ctx.define(name, sh.ws, f"{cell_ref(col, _TOP)}:{cell_ref(col, last)}")


def _quality(sh: Sheet, study, row: int) -> int:
    cal = study.calibration
    rows = [
        ("cal.fit_error", "cal_fit_error",
         "=100*SQRT(SUMSQ(cal_res)/COUNT(cal_res))/(2*cal_B^2)", cal.fit_error_percent,
         "percent", "AN4246", "percent"),
        ("cal.fitness", "cal_fitness", "=SQRT(SUMPRODUCT((cal_mag-cal_B)^2)/COUNT(cal_mag))",
         cal.fitness, "field", "ArduPilot", "field"),
    ]
    return sh.named_rows(row, rows)


def _field_terms(g: str) -> tuple[str, str, str]:
    """The level aircraft's raw field (b_x, b_y, b_z) at magnetic heading ``g`` (degrees)."""
    rad = f"({g})*PI()/180"
    earth = (f"cal_horizontal*COS({rad})", f"(-cal_horizontal*SIN({rad}))", "cal_vertical")
    rows = []
    for i in range(3):
        terms = "+".join(f"INDEX(cal_soft,{i + 1},{j + 1})*{earth[j]}" for j in range(3))
        rows.append(f"({terms}+INDEX(cal_hard,1,{i + 1}))")
    return tuple(rows)


def _wrap(x: str) -> str:
    return f"(MOD({x}+180,360)-180)"


def _true_deviation(g: str) -> str:
    bx, by, _ = _field_terms(g)
    return _wrap(f"DEGREES(ATAN2({bx},-{by}))-({g})")


def _swing_curve(g: str) -> str:
    rad = f"({g})*PI()/180"
    coef = {name: f"INDEX(cal_harm,{5 - k})" for k, name in enumerate("ABCDE")}
    return (f"({coef['A']}+{coef['B']}*SIN({rad})+{coef['C']}*COS({rad})"
            f"+{coef['D']}*SIN(2*{rad})+{coef['E']}*COS(2*{rad}))")


def _calibrated_error(g: str) -> str:
    b = _field_terms(g)
    c = ["+".join(f"INDEX(cal_Winv,{i + 1},{j + 1})*({b[j]}-INDEX(cal_V,{j + 1}))"
                  for j in range(3)) for i in range(2)]
    return _wrap(f"DEGREES(ATAN2({c[0]},-({c[1]})))-({g})")


def _heading(sh: Sheet, study, top: int) -> int:
    """The aircraft, its 24-heading swing and harmonic LINEST, and both methods on the grid."""
    ctx = sh.ctx
    sh.label(f"A{top}", "cal.heading", styles.SUBTITLE)
    row = top + 1
    sh.label(f"A{row}", "cal.heading_note", styles.NOTE)
    sh.merge(f"A{row}:O{row + 1}")
    sh.height(row, 30)
    row += 3
    sh.label(f"A{row}", "cal.true_hard")
    for i, value in enumerate(study.model.h):
        sh.value(cell_ref(2 + i, row), float(value), styles.GIVEN, "field")
    ctx.define("cal_hard", sh.ws, f"B{row}:D{row}")
    sh.label(f"F{row}", "cal.H")
    sh.formula(f"G{row}", "=field_total*COS(RADIANS(inclination))",
               study.total * math.cos(math.radians(study.inclination_deg)),
               quantity="field", name="cal_horizontal", role="computed", kind="field")
    ctx.define("cal_horizontal", sh.ws, f"G{row}")
    sh.label(f"F{row + 1}", "cal.Z")
    sh.formula(f"G{row + 1}", "=field_total*SIN(RADIANS(inclination))",
               study.total * math.sin(math.radians(study.inclination_deg)),
               quantity="field", name="cal_vertical", role="computed", kind="field")
    ctx.define("cal_vertical", sh.ws, f"G{row + 1}")
    row += 1
    sh.label(f"A{row}", "cal.true_soft")
    soft = study.model.S + np.eye(3)
    for i in range(3):
        for j in range(3):
            sh.value(cell_ref(2 + j, row + i), float(soft[i, j]), styles.GIVEN, "matrix")
    ctx.define("cal_soft", sh.ws, f"B{row}:D{row + 2}")
    row += 4
    first = row + 1
    sh.header(row, 1, ["ψ [°]", ctx.t("cal.swing_delta")])
    for k, (psi, delta) in enumerate(zip(study.swing_psi, study.swing_delta, strict=True)):
        r = first + k
        sh.value(f"A{r}", float(psi), styles.GIVEN, "deg")
        sh.value(f"B{r}", float(delta), styles.GIVEN, "deg")
    last = first + SWING_HEADINGS - 1
    ctx.define("cal_swing_psi", sh.ws, f"A{first}:A{last}")
    ctx.define("cal_swing_delta", sh.ws, f"B{first}:B{last}")
    sh.label(f"D{row}", "cal.harm")
    coef = study.swing_fit.named()
    sh.array(f"D{first}:D{first + 4}",
             "=TRANSPOSE(LINEST(cal_swing_delta,SIN({1,1,2,2}*cal_swing_psi*PI()/180"
             "+{0,1,0,1}*PI()/2)))",
             [coef[name] for name in "EDCBA"], quantity="harmonic_coefficient", name="cal_harm",
             role="computed", kind="metric")
    ctx.define("cal_harm", sh.ws, f"D{first}:D{first + 4}")
    for k, name in enumerate("EDCBA"):
        sh.text(f"E{first + k}", name, styles.EQUATION)
    grid = [
        ("cal.swing_rms", "cal_swing_rms", "fit_rms", study.swing_rms,
         f"=SQRT(SUMSQ({_true_deviation(GRID_INDEX)}-{_swing_curve(GRID_INDEX)})/360)"),
        ("cal.swing_max", "cal_swing_max", "fit_max", study.swing_max,
         f"=MAX(ABS({_true_deviation(GRID_INDEX)}-{_swing_curve(GRID_INDEX)}))"),
        ("cal.cal_rms", "cal_3d_rms", "fit_rms", study.calibrated_rms,
         f"=SQRT(SUMSQ({_calibrated_error(GRID_INDEX)})/360)"),
        ("cal.cal_max", "cal_3d_max", "fit_max", study.calibrated_max,
         f"=MAX(ABS({_calibrated_error(GRID_INDEX)}))"),
    ]
    for i, (key, name, quantity, expected, formula) in enumerate(grid):
        r = first + 6 + i
        sh.label(f"D{r}", key)
        sh.array(f"H{r}", formula, [expected], quantity=quantity, name=name,
                 role="computed", kind="deg")
        sh.text(f"I{r}", name, styles.EQUATION)
        ctx.define(name, sh.ws, f"H{r}")
    table = first + 11
    sh.header(table, 4, ["ψ [°]", ctx.t("cal.table_true"), ctx.t("cal.table_swing"),
                         ctx.t("cal.table_cal")])
    for k, g in enumerate(range(0, 360, 30)):
        r = table + 1 + k
        sh.value(f"D{r}", g, styles.LABEL, "int")
        sh.formula(f"E{r}", f"={_true_deviation(f'$D{r}')}", study.true_deviation[g],
                   quantity="deviation", role="computed", kind="deg")
        sh.formula(f"F{r}", f"=$E{r}-{_swing_curve(f'$D{r}')}", study.swing_error[g],
                   quantity="residual", role="computed", kind="deg")
        sh.formula(f"G{r}", f"={_calibrated_error(f'$D{r}')}", study.calibrated_error[g],
                   quantity="residual", role="computed", kind="deg")
    return max(last, table + 12)


def build_calibration(ctx: BuildContext) -> None:
    """Add the 3-D calibration sheet (uses the Parameters' field_total and inclination)."""
    study = solve_calibration(ctx.results.scenario)
    cal = study.calibration
    n = cal.n_samples
    sh = ctx.new_sheet("calibration", ctx.t("sheet.calibration"))
    sh.label("A1", "cal.title", styles.TITLE)
    sh.label("A2", "cal.subtitle", styles.SUBTITLE)
    sh.label("A3", "cal.method", styles.NOTE)
    sh.merge("A3:O4")
    sh.height(3, 45)
    plan = ctx.results.scenario.calibration
    for i, (key, value, kind) in enumerate((("cal.samples", n, "int"),
                                            ("cal.noise", plan.noise_A_per_m, "field"),
                                            ("cal.tilt", plan.max_tilt_deg, "deg"),
                                            ("cal.coverage", cal.coverage, "metric"))):
        sh.label(f"A{6 + i}", key)
        sh.value(f"B{6 + i}", value, styles.GIVEN, kind)
    sh.label("D9", "cal.coverage_note", styles.NOTE)
    if ctx.exercise:
        sh.label("A10", "cal.exercise", styles.WARNING)
        sh.merge("A10:O11")
        sh.height(10, 30)
    last = _samples(sh, study, n)
    row = _square_root(sh, study, _fit(sh, study, last + 2, last))
    _corrected(sh, study, last)
    row = _quality(sh, study, row) + 1
    raw, corrected = ctx.t("cal.raw"), ctx.t("cal.corrected")
    for i, (y_col, y_title) in enumerate(((3, "y [A/m]"), (4, "z [A/m]"))):
        chart = projection_chart(ctx, ctx.t("cal.chart", axis=y_title[0]), "x [A/m]", y_title,
                                 [(sh.ws, 2, y_col, _TOP, last, raw),
                                  (sh.ws, 11, 9 + y_col, _TOP, last, corrected)])
        sh.ws.add_chart(chart, f"{'AH'[i]}{row}")
    row += CHART_ROWS + 1
    if not ctx.exercise:
        row = _heading(sh, study, row)
    sh.widths({"A": 34, **{cell_ref(c, 1)[:-1]: 17 for c in range(2, 16)}})
    sh.page(f"A1:O{row}")
    sh.ws.freeze_panes = f"B{_TOP}"
