"""The four swings compared: metrics and coefficients side by side, residual curves in one chart.

Every cell refers to the swing sheets through their defined names, so the table follows
whatever the student changes there.
"""

from __future__ import annotations

from .. import styles
from ..layout import BuildContext, cell_ref
from . import charts
from .swing import METRICS, POWERS, SwingLayout

__all__ = ["build_comparison", "COMPARED"]

COMPARED = ("total_error", "variance", "std_dev", "efficiency", "residual_rms", "residual_max",
            "reduction")
"""The swing metrics (`workbook.writing.sheets.swing.METRICS`) the table sets side by side."""


def build_comparison(ctx: BuildContext) -> None:
    swings = ctx.results.swings
    sh = ctx.new_sheet("comparison", ctx.t("sheet.comparison"))
    ws = sh.ws
    sh.label("A1", "compare.title", styles.TITLE)
    sh.label("A2", "compare.subtitle", styles.SUBTITLE)
    headers = [ctx.t("compare.quantity"), ctx.t("metric.equation")]
    headers += [ctx.t("compare.swing", n=n) for n in swings]
    sh.header(4, 1, headers)
    sh.height(4, 30)
    row = 5
    sh.label(f"A{row}", "compare.points")
    sh.text(f"B{row}", "", styles.EQUATION)
    for j, (n, result) in enumerate(swings.items()):
        sh.formula(cell_ref(3 + j, row), f"=COUNT(psi_{n})", float(len(result.swing.psi_deg)),
                   quantity="count", role="computed", kind="int")
    row += 1
    sh.label(f"A{row}", "compare.order")
    sh.text(f"B{row}", ctx.eq("6.8"), styles.EQUATION)
    for j, (_, result) in enumerate(swings.items()):
        sh.value(cell_ref(3 + j, row), result.compensation.order_used, styles.GIVEN, "int")
    row += 1
    for metric in (m for m in METRICS if m.stem in COMPARED):
        sh.label(f"A{row}", f"metric.{metric.stem}")
        sh.text(f"B{row}", ctx.eq(metric.equation), styles.EQUATION)
        for j, (n, result) in enumerate(swings.items()):
            sh.formula(cell_ref(3 + j, row), f"={metric.stem}_{n}",
                       metric.value(result.compensation), quantity=metric.quantity,
                       equation=metric.equation, role="computed", kind=metric.number_kind)
        row += 1
    row += 1
    sh.label(f"A{row}", "coef.title", styles.HEADER)
    sh.merge(f"A{row}:{cell_ref(2 + len(swings), row)}")
    row += 1
    coefficients = {n: result.compensation.coefficients_x6_first().tolist()
                    for n, result in swings.items()}
    for k in range(7):
        sh.text(f"A{row}", POWERS[k], styles.LABEL)
        sh.text(f"B{row}", ctx.eq("6.8"), styles.EQUATION)
        for j, n in enumerate(swings):
            sh.formula(cell_ref(3 + j, row), f"=INDEX(coef_{n},{k + 1})", coefficients[n][k],
                       quantity="coefficient", equation="6.8", role="computed", kind="coef")
        row += 1
    row += 1
    sh.label(f"A{row}", "compare.lesson", styles.NOTE)
    sh.merge(f"A{row}:{cell_ref(2 + len(swings), row)}")
    sh.height(row, 30)
    row += 2
    layouts = {n: (ctx.sheets[f"swing_{n}"], SwingLayout(len(result.swing.psi_deg)))
               for n, result in swings.items()}
    ws.add_chart(charts.comparison_chart(ctx, layouts), f"A{row}")
    last = row + 24
    sh.widths({"A": 50, "B": 14, **{chr(ord("C") + j): 24 for j in range(len(swings))}})
    sh.page(f"A1:{cell_ref(2 + len(swings), last)}", freeze="C5", fit_height=1)
