"""One sheet per swing (24, 12, 8, 4 headings), mirroring appendix 2 of the thesis.

Columns ψ, δ (eq. 5.4 on the Parameters), K, y (eq. 6.8 written out on the trendline
coefficients), L (eq. 6.9), δk (eq. 6.10), δk²; the coefficients as a live LINEST
(a legacy CSE array formula) on ψ in degrees as the thesis's Excel trendline did, and
the same fit on x = ψ/360 rescaled beside it; the metrics of eq. 6.11–6.14 as the
spreadsheet computed them and the corrected ones beside them.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache, lru_cache

import numpy as np

from compass.solve import SwingResult

from .. import styles
from ..layout import BuildContext, FormulaColumn, Sheet, cell_ref
from . import charts

__all__ = ["build_swing_sheets", "build_swing_sheet", "deviation_formula", "SwingLayout",
           "Column", "Metric", "TABLE", "COLUMNS", "METRICS", "THESIS_METRICS",
           "COEFFICIENTS", "quantity_of_name", "HEADER_ROW", "FIRST_ROW", "POWERS"]

HEADER_ROW = 4
FIRST_ROW = 5


@dataclass(frozen=True)
class Column:
    """One column of the swing table: its defined name is ``{stem}_{n}`` ('dk2_24'), its
    header the label ``col.{stem}``, its values `CompensationTable.column` (stem)."""

    stem: str
    quantity: str
    equation: str
    number_kind: str
    role: str


@dataclass(frozen=True)
class Metric:
    """One metric of a swing: defined name ``{stem}_{n}``, label ``metric.{stem}``, the
    formula with ``{n}`` for the swing, the core's value as ``source.attribute`` of the
    compensation ('thesis.total_error')."""

    stem: str
    quantity: str
    equation: str
    number_kind: str
    formula: str
    source: str

    def value(self, comp) -> float:
        block, attribute = self.source.split(".")
        return float(getattr(getattr(comp, block), attribute))


TABLE = (
    Column("psi", "heading", "", "int", "given"),
    Column("delta", "deviation", "5.4", "deg", "given"),
    Column("K", "heading", "6.2 step 2", "deg", "answer"),
    Column("y", "deviation", "6.8", "deg", "answer"),
    Column("L", "heading", "6.9", "deg", "answer"),
    Column("dk", "residual", "6.10", "deg", "answer"),
    Column("dk2", "residual_sq", "6.11", "deg2", "answer"),
)
"""The swing table, left to right: what the builder writes and `workbook.classwork.rebuild` reads."""
COLUMNS = tuple(column.stem for column in TABLE)

COEFFICIENTS = Column("coef", "coefficient", "6.8", "coef", "answer")
"""The trendline coefficients ``coef_{n}``, x⁶ first (`POWERS`)."""

METRICS = (
    Metric("total_error", "total_error", "6.11", "metric",
           "=SUM(dk2_{n})/COUNT(dk2_{n})", "thesis.total_error"),
    Metric("variance", "variance", "6.12", "metric",
           "=SUMSQ(delta_{n})/COUNT(delta_{n})", "thesis.variance"),
    Metric("std_dev", "std_dev", "6.13", "metric", "=SQRT(variance_{n})", "thesis.std_dev"),
    Metric("efficiency", "efficiency", "6.14", "percent",
           "=100*SQRT(total_error_{n})/std_dev_{n}", "thesis.efficiency"),
    Metric("efficiency_printed", "efficiency_printed", "6.14 (printed)", "metric",
           "=std_dev_{n}/total_error_{n}", "thesis.efficiency_as_printed"),
    Metric("residual_rms", "residual_rms", "6.11 (corr.)", "metric",
           "=SQRT(total_error_{n})", "corrected.residual_rms"),
    Metric("residual_max", "residual_max", "6.5", "metric",
           "=MAX(MAX(dk_{n}),-MIN(dk_{n}))", "corrected.residual_max"),
    Metric("deviation_std", "deviation_std", "6.12 (corr.)", "metric",
           "=STDEVP(delta_{n})", "corrected.deviation_std"),
    Metric("reduction", "reduction", "6.14 (corr.)", "percent",
           "=100-efficiency_{n}", "corrected.reduction_percent"),
)
"""The metrics of a swing: eq. 6.11–6.14 as the thesis's spreadsheet computed them
(source 'thesis'), then the corrected ones ('corrected')."""
_PRINTED_EFFICIENCY = "efficiency_printed"  # undefined when the trendline interpolates

THESIS_METRICS = ("total_error", "variance", "std_dev", "efficiency")
"""The metrics of eq. 6.11–6.14 every swing has: what an exercise checked without its key
is graded on besides the table and the coefficients (`workbook.classwork.rebuild`)."""

_QUANTITY_OF_STEM = {spec.stem: spec.quantity for spec in (*TABLE, COEFFICIENTS, *METRICS)}


def quantity_of_name(name: str) -> str | None:
    """The quantity of a swing's defined name by this spec ('dk2_24' → 'residual_sq'),
    or None for a name that is no swing's."""
    stem, _, n = name.rpartition("_")
    return _QUANTITY_OF_STEM.get(stem) if n.isdigit() else None

NOISE_COL = len(COLUMNS) + 1
"""The noise column, after the table, on a solution sheet of a noisy swing."""
POWERS = ("x⁶", "x⁵", "x⁴", "x³", "x²", "x¹", "x⁰")
"""Row labels of the trendline coefficients, x⁶ first (as LINEST returns them)."""


class SwingLayout:
    """Where one swing's blocks are (used by the charts and the comparison sheet)."""

    def __init__(self, n_rows: int) -> None:
        self.n_rows = n_rows
        self.first = FIRST_ROW
        self.last = FIRST_ROW + n_rows - 1
        self.col = {name: i + 1 for i, name in enumerate(COLUMNS)}

    def column_ref(self, name: str) -> str:
        col = self.col[name]
        return f"{cell_ref(col, self.first)}:{cell_ref(col, self.last)}"


def build_swing_sheets(ctx: BuildContext) -> None:
    """A swing sheet for every swing of the scenario, in the template's order."""
    for n, result in ctx.results.swings.items():
        build_swing_sheet(ctx, n, result)


def deviation_formula(angle: str) -> str:
    """Eq. 5.4 at ``angle`` (degrees) with the Parameters' dev_A…dev_G and pi_used
    (no leading '=')."""
    rad = f"{angle}*pi_used/180"
    return (f"dev_A+dev_B*SIN({rad})+dev_C*COS({rad})+dev_D*SIN(2*{rad})"
            f"+dev_E*COS(2*{rad})+dev_F*SIN(3*{rad})+dev_G*COS(3*{rad})")


@cache
def _row_formulas(r: int, noise: bool) -> tuple[str, str, tuple[tuple[str, str], ...]]:
    """Row ``r`` of the table: the ψ cell, the noise cell, and the (cell, formula) of each
    column of `TABLE` after ψ; δ adds the noise cell when the sheet has one."""
    col = SwingLayout(1).col
    psi, delta, K, y, L, dk = (cell_ref(col[c], r) for c in COLUMNS[:6])
    noise_cell = cell_ref(NOISE_COL, r)
    delta_formula = "=" + deviation_formula(psi) + (f"+{noise_cell}" if noise else "")
    coef = [f"$K${FIRST_ROW + k}" for k in range(7)]
    poly = "+".join(f"{coef[k]}*{psi}^{6 - k}" for k in range(6)) + f"+{coef[6]}"
    formulas = {"delta": delta_formula, "K": f"={psi}+{delta}", "y": "=" + poly,
                "L": f"={K}-{y}", "dk": f"={L}-{psi}", "dk2": f"={dk}^2"}
    return psi, noise_cell, tuple((cell_ref(col[column.stem], r), formulas[column.stem])
                                  for column in TABLE[1:])


@lru_cache(maxsize=64)
def _table_cells(n_rows: int, noise: bool) -> tuple[tuple[str, ...], tuple[str, ...], tuple]:
    """The ψ cells, the noise cells and each row's (cell, formula) pairs (`_row_formulas`)
    of a table of ``n_rows`` rows."""
    rows = [_row_formulas(FIRST_ROW + i, noise) for i in range(n_rows)]
    return tuple(psi for psi, _, _ in rows), tuple(cell for _, cell, _ in rows), \
        tuple(formulas for _, _, formulas in rows)


@lru_cache(maxsize=64)
def _formula_columns(n: int) -> tuple[FormulaColumn, ...]:
    """The registered columns of swing ``n``'s table, δ to δk²."""
    return tuple(FormulaColumn(column.quantity, f"{column.stem}_{n}", column.equation,
                               column.role, column.number_kind) for column in TABLE[1:])


def build_swing_sheet(ctx: BuildContext, n: int, result: SwingResult) -> Sheet:
    comp = result.compensation
    table = comp.table
    # An exercise gives the measured δ only: its noise column would give away δ − noise,
    # the noise-free model the student is to recover.
    noise = bool(ctx.results.scenario.swing.noise_std_deg > 0) and not ctx.exercise
    lay = SwingLayout(len(table.psi))
    sh = ctx.new_sheet(f"swing_{n}", ctx.t("sheet.swing", n=n))
    ws = sh.ws
    sh.label("A1", "swing.title", styles.TITLE, n=n, rows=lay.n_rows)
    sh.label("A2", "swing.subtitle_exercise" if ctx.exercise else "swing.subtitle",
             styles.SUBTITLE, rows=lay.n_rows)

    headers = [ctx.t(f"col.{name}") for name in COLUMNS]
    if noise:
        headers.append(ctx.t("col.noise"))
    sh.header(HEADER_ROW, 1, headers)
    sh.height(HEADER_ROW, 58)  # four wrapped lines: the Czech headers are longer

    # Right-hand panel: coefficients (vertical, x⁶ first) and metrics.
    coef_row = FIRST_ROW
    coef_ref = f"K{coef_row}:K{coef_row + 6}"
    order = comp.order_used

    # As Python floats (the same numbers, read faster); the formulas are the same in every build.
    values = {column.stem: np.asarray(table.column(column.stem)).tolist() for column in TABLE}
    psi_cells, noise_cells, formulas = _table_cells(lay.n_rows, noise)
    sh.values(psi_cells, values["psi"], styles.GIVEN, TABLE[0].number_kind)
    if noise:
        sh.values(noise_cells, np.asarray(result.swing.noise_deg).tolist(), styles.GIVEN, "deg")
    sh.formula_rows(_formula_columns(n), formulas, [values[column.stem] for column in TABLE[1:]])
    for name in COLUMNS:
        ctx.define(f"{name}_{n}", ws, lay.column_ref(name))

    # Trendline coefficients, eq. 6.8.
    sh.label(f"J{HEADER_ROW - 1}", "coef.title", styles.HEADER)
    sh.merge(f"J{HEADER_ROW - 1}:L{HEADER_ROW - 1}")
    sh.header(HEADER_ROW, 10, [ctx.t("coef.power"), ctx.t("coef.linest"), ctx.t("coef.scaled")])
    padded = comp.coefficients_x6_first()
    unused = 6 - order
    for k in range(7):
        sh.text(f"J{coef_row + k}", POWERS[k], styles.LABEL)
    powers = ",".join(str(p) for p in range(1, order + 1))
    linest_ref = f"K{coef_row + unused}:K{coef_row + 6}"
    for k in range(unused):
        sh.formula(f"K{coef_row + k}", "=0", 0.0, quantity=COEFFICIENTS.quantity,
                   equation=COEFFICIENTS.equation, name=f"coef_{n}", index=k, role="computed",
                   kind=COEFFICIENTS.number_kind)
    sh.array(linest_ref, f"=TRANSPOSE(LINEST(delta_{n},psi_{n}^{{{powers}}}))",
             padded[unused:], quantity=COEFFICIENTS.quantity, equation=COEFFICIENTS.equation,
             name=f"coef_{n}", role=COEFFICIENTS.role, kind=COEFFICIENTS.number_kind,
             first_index=unused)
    ctx.define(f"coef_{n}", ws, coef_ref)
    if not ctx.exercise:
        scaled_ref = f"L{coef_row + unused}:L{coef_row + 6}"
        scales = ",".join(str(order - k) for k in range(order + 1))
        sh.array(scaled_ref,
                 f"=TRANSPOSE(LINEST(delta_{n},(psi_{n}/360)^{{{powers}}})/360^{{{scales}}})",
                 padded[unused:], quantity="coefficient", equation="6.8", kind="coef")
        for k in range(unused):
            sh.formula(f"L{coef_row + k}", "=0", 0.0, quantity="coefficient", equation="6.8",
                       role="computed", kind="coef")
    note_row = coef_row + 7
    sh.label(f"J{note_row}", "coef.note", styles.NOTE,
             cond=comp.normal_condition_number,
             scaled=float(comp.fit.condition_number))
    sh.merge(f"J{note_row}:L{note_row + 2}")
    row = note_row + 3
    if comp.order_reduced:
        sh.label(f"J{row}", "swing.underdetermined", styles.WARNING,
                 points=lay.n_rows, requested=comp.order_requested, used=order,
                 zeros=", ".join(POWERS[:unused]))
        sh.merge(f"J{row}:L{row + 3}")
        for extra in range(4):
            sh.height(row + extra, 30)
        row += 5

    row = _metrics(ctx, sh, n, comp, row)
    sh.widths({"A": 12, "B": 13, "C": 13, "D": 13, "E": 13, "F": 13, "G": 13, "H": 13,
               "I": 3, "J": 52, "K": 24, "L": 24, "M": 16})
    chart_row = max(lay.last, row) + 2
    last_row = charts.add_swing_charts(ctx, sh, n, lay, comp, chart_row)
    sh.page(f"A1:M{last_row}", freeze=f"B{FIRST_ROW}", fit_height=1)
    return sh


def _metrics(ctx: BuildContext, sh: Sheet, n: int, comp, row: int) -> int:
    """δc, σ², σ, η (eq. 6.11–6.14) and the corrected metrics; returns the next free row."""
    interpolating = comp.order_reduced
    sh.header(row, 10, [ctx.t("metric.header"), ctx.t("metric.value"), ctx.t("metric.equation")])
    sh.text(f"M{row}", ctx.t("metric.name"), styles.HEADER)
    row += 1
    blocks: dict[str, list[tuple]] = {"thesis": [], "corrected": []}
    for metric in METRICS:
        if interpolating and metric.stem == _PRINTED_EFFICIENCY:
            continue
        blocks[metric.source.split(".")[0]].append(
            (f"metric.{metric.stem}", f"{metric.stem}_{n}", metric.formula.format(n=n),
             metric.value(comp), metric.number_kind, metric.equation, metric.quantity))
    rows, corrected_rows = blocks["thesis"], blocks["corrected"]
    for block, items in (("", rows), ("metric.corrected", corrected_rows)):
        if block:
            sh.label(f"J{row}", block, styles.HEADER)
            sh.merge(f"J{row}:M{row}")
            row += 1
        row = sh.named_rows(row, items, columns="JKLM")
        if interpolating and not block:
            sh.label(f"J{row}", "metric.efficiency_printed")
            sh.label(f"K{row}", "metric.undefined", styles.NOTE)
            sh.text(f"L{row}", ctx.eq("6.14 (printed)"), styles.EQUATION)
            row += 1
    return row
