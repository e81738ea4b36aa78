"""The Turn error sheet: what the tilt-compensated compass reads in a coordinated turn.

Bank, heading and inclination in; the felt gravity, the two accelerometer readings, the
attitude the DDU computes from them (eq. 4.9, 4.13), the field along the banked body
axes, the field levelled with that attitude (eq. 4.19 corrected) and the heading it
gives out, then the same for every 15° of heading with a chart of the error.  The
expected values are `compass.turn`'s; the sheet is the erratum of section 4.2.4 („v
jakékoli zatáčce", erratum ``text-4.2.4-any-turn``).
"""

from __future__ import annotations

from functools import cache, lru_cache

import numpy as np

from compass.turn import EXAMPLE_BANK_DEG, turn_reading, turn_table

from .. import styles
from ..layout import BuildContext, FormulaColumn
from .charts import CHART_ROWS, _chart, _made_once, _series

__all__ = ["build_turn", "TURN_BANK_DEG", "TURN_HEADING_DEG", "TABLE_STEP_DEG"]

TURN_BANK_DEG = EXAMPLE_BANK_DEG
"""The bank of the example (`compass.turn.EXAMPLE_BANK_DEG`)."""

TURN_HEADING_DEG = 0.0
"""The heading of the worked example: where the error is largest on a northerly turn."""

TABLE_STEP_DEG = 15

_RAD = "RADIANS"


def _levelled(b: tuple[str, str, str], pitch: str, roll: str) -> tuple[str, str, str]:
    """h = C·b with C = Aᵀ (eq. 4.19 corrected), written out element by element."""
    bx, by, bz = b
    sp, cp = f"SIN({_RAD}({pitch}))", f"COS({_RAD}({pitch}))"
    sr, cr = f"SIN({_RAD}({roll}))", f"COS({_RAD}({roll}))"
    return (f"={cp}*{bx}+{sr}*{sp}*{by}+{cr}*{sp}*{bz}",
            f"={cr}*{by}-{sr}*{bz}",
            f"=-{sp}*{bx}+{sr}*{cp}*{by}+{cr}*{cp}*{bz}")


def _body_field(psi: str) -> tuple[str, str, str]:
    """b = A(0, φ)·R_ψ·(cos ε, 0, sin ε), the unit field along the banked body axes."""
    h, v = f"COS({_RAD}(turn_inclination))", f"SIN({_RAD}(turn_inclination))"
    sb, cb = f"SIN({_RAD}(turn_bank))", f"COS({_RAD}(turn_bank))"
    sp, cp = f"SIN({_RAD}({psi}))", f"COS({_RAD}({psi}))"
    return (f"={h}*{cp}", f"=-{h}*{sp}*{cb}+{v}*{sb}", f"={h}*{sp}*{sb}+{v}*{cb}")


def _reading(hx: str, hy: str) -> str:
    return f"=MOD(DEGREES(ATAN2({hx},-{hy})),360)"


def _error(reading: str, psi: str) -> str:
    return f"=MOD({reading}-{psi}+180,360)-180"


@cache
def _table_formulas(r: int) -> tuple[str, str]:
    """The reading and the error formulas of the table's row ``r`` (the same in every build)."""
    b_row = tuple(f"({f[1:]})" for f in _body_field(f"$A{r}"))
    hx, hy, _ = (f"({f[1:]})" for f in _levelled(b_row, "turn_pitch", "turn_roll"))
    return _reading(hx, hy), _error(f"B{r}", f"$A{r}")


_TABLE_COLUMNS = (FormulaColumn("heading", "turn_table_reading", "4.6–4.7", kind="deg"),
                  FormulaColumn("deviation", "turn_table_error", kind="deg"))


@lru_cache(maxsize=16)
def _table_cells(first: int, n: int) -> tuple[tuple[str, ...], tuple]:
    """The ψ cells of a table of ``n`` rows from row ``first``, and each row's (cell,
    formula) of the reading and the error."""
    rows = range(first, first + n)
    return (tuple(f"A{r}" for r in rows),
            tuple(tuple(zip((f"B{r}", f"C{r}"), _table_formulas(r), strict=True)) for r in rows))


def build_turn(ctx: BuildContext) -> None:
    incl = ctx.results.scenario.field.inclination_deg
    g = ctx.results.scenario.azimuth.g
    example = turn_reading(TURN_BANK_DEG, TURN_HEADING_DEG, incl, g=g)
    sh = ctx.new_sheet("turn", ctx.t("sheet.turn"))
    ws = sh.ws
    sh.label("A1", "turn.title", styles.TITLE)
    sh.label("A2", "turn.subtitle", styles.SUBTITLE)
    sh.merge("A2:F2")
    sh.header(4, 1, [ctx.t("az.quantity"), ctx.t("param.value")])
    sh.header(4, 5, [ctx.t("metric.equation"), ctx.t("metric.name")])

    def given(row: int, key: str, name: str, value: float, kind: str, note: str) -> None:
        sh.label(f"A{row}", key)
        sh.value(f"B{row}", value, styles.GIVEN if ctx.exercise else styles.INPUT, kind)
        sh.text(f"E{row}", note, styles.EQUATION)
        sh.text(f"F{row}", name, styles.EQUATION)
        ctx.define(name, ws, f"B{row}")

    given(5, "turn.bank", "turn_bank", TURN_BANK_DEG, "deg", ctx.t("turn.note_bank"))
    given(6, "turn.heading", "turn_heading", TURN_HEADING_DEG, "deg", "ψ")
    sh.label("A7", "turn.inclination")
    # An exercise hides the field (its inclination is an Azimuth answer): the turn is
    # worked with the student's own inclination_level, so a wrong one carries forward.
    # Its cached value is what an engine shows: the scenario's inclination, or in an
    # exercise 0 (inclination_level is still empty; its value would give the answer away).
    sh.plain_formula("B7", "=inclination_level" if ctx.exercise else "=inclination", kind="deg",
                     cached=0 if ctx.exercise else incl)
    sh.text("E7", ctx.t("turn.note_inclination_exercise" if ctx.exercise
                        else "turn.note_inclination"), styles.EQUATION)
    sh.text("F7", "turn_inclination", styles.EQUATION)
    ctx.define("turn_inclination", ws, "B7")
    given(8, "turn.ax", "turn_ax", float(example.acceleration[0]), "accel",
          ctx.t("turn.note_ax"))

    b = _body_field("turn_heading")
    h = _levelled(("turn_bx", "turn_by", "turn_bz"), "turn_pitch", "turn_roll")
    rows = [
        ("turn.lateral", "turn_lateral", "=-gravity*TAN(RADIANS(turn_bank))",
         example.level_acceleration[1], "accel", "g·tanφ", "acceleration"),
        ("turn.ay", "turn_ay", "=turn_lateral*COS(RADIANS(turn_bank))+gravity*SIN(RADIANS(turn_bank))",
         example.acceleration[1], "accel", "4.12", "acceleration"),
        ("turn.az", "turn_az", "=-turn_lateral*SIN(RADIANS(turn_bank))+gravity*COS(RADIANS(turn_bank))",
         example.acceleration[2], "accel", "g/cosφ", "acceleration"),
        ("turn.pitch", "turn_pitch", "=-DEGREES(ASIN(turn_ax/gravity))",
         example.pitch_deg, "deg", "4.9", "angle"),
        ("turn.roll", "turn_roll", "=DEGREES(ASIN(turn_ay/SQRT(gravity^2-turn_ax^2)))",
         example.roll_deg, "deg", "4.13", "angle"),
        ("turn.bx", "turn_bx", b[0], example.b_body[0], "matrix", "4.18", "matrix"),
        ("turn.by", "turn_by", b[1], example.b_body[1], "matrix", "4.18", "matrix"),
        ("turn.bz", "turn_bz", b[2], example.b_body[2], "matrix", "4.18", "matrix"),
        ("turn.hx", "turn_hx", h[0], example.levelled[0], "matrix", "4.19", "matrix"),
        ("turn.hy", "turn_hy", h[1], example.levelled[1], "matrix", "4.19", "matrix"),
        ("turn.hz", "turn_hz", h[2], example.levelled[2], "matrix", "4.19", "matrix"),
        ("turn.reading", "turn_reading", _reading("turn_hx", "turn_hy"),
         example.reading_deg, "deg", "4.6–4.7", "heading"),
        ("turn.error", "turn_error", _error("turn_reading", "turn_heading"),
         example.error_deg, "deg", ctx.t("turn.note_error"), "deviation"),
    ]
    row = sh.named_rows(9, rows) + 1
    sh.label(f"A{row}", "turn.table", styles.HEADER)
    sh.merge(f"A{row}:C{row}")
    row += 1
    sh.header(row, 1, ["ψ [°]", ctx.t("turn.col_reading"), ctx.t("turn.col_error")])
    first = row + 1
    headings = np.arange(0, 360 + TABLE_STEP_DEG, TABLE_STEP_DEG)
    readings, errors = turn_table(TURN_BANK_DEG, headings, incl, g=g)
    psi_cells, formulas = _table_cells(first, len(headings))
    sh.values(psi_cells, [int(psi) for psi in headings], styles.GIVEN, "int")
    sh.formula_rows(_TABLE_COLUMNS, formulas, [readings.tolist(), errors.tolist()])
    last = first + len(headings) - 1
    for name, col in (("turn_table_psi", "A"), ("turn_table_reading", "B"),
                      ("turn_table_error", "C")):
        ctx.define(name, ws, f"{col}{first}:{col}{last}")
    note = last + 2
    sh.label(f"A{note}", "turn.erratum", styles.NOTE)
    sh.merge(f"A{note}:F{note + 1}")
    sh.height(note, 30)

    def make():
        chart = _chart(ctx.t("turn.chart"), ctx.t("turn.chart_x"), ctx.t("turn.col_error"),
                       18.5, 10.5)
        chart.y_axis.scaling.min, chart.y_axis.scaling.max = -180, 180
        chart.y_axis.majorUnit = 45
        chart.y_axis.number_format = "0"
        chart.series.append(_series(ctx, ws, 3, first, last, ctx.t("turn.col_error"), "C00000",
                                    line=True))
        return chart

    chart_row = note + 3
    ws.add_chart(_made_once(ctx, ("turn", ctx.lang, ws.title, first, last), make),
                 f"A{chart_row}")
    sh.widths({"A": 48, "B": 16, "C": 14, "D": 4, "E": 30, "F": 16})
    sh.page(f"A1:F{chart_row + CHART_ROWS}", landscape=False)
