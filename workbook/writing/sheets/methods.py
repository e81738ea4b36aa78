"""The Methods sheet: harmonic, polynomial/Chebyshev, Chebyshev-series and minimax fits judged on a 1° grid.

Live formulas, every one registered in the ledger with the core's value from
``Results.methods`` (`compass.evaluation.compare_methods`, computed by `compass.solve.solve`):

* the harmonic least-squares fit of every swing as ``LINEST`` on sin/cos columns,
  ``SIN({1,1,2,2}*psi*pi_used/180 + {0,1,0,1}*PI()/2)`` (cos x = sin(x + π/2), so one
  array expression gives sinψ, cosψ, sin2ψ, cos2ψ, with the template's π in ψ·π/180);
* the thesis's order-6 trendline refitted as ``LINEST`` on Chebyshev columns
  T_k(u) = COS(k·ACOS(u)), u = (ψ − 180)/180: the same curve as the trendline in
  degrees, but evaluated on the grid without losing seven digits to cancellation
  (the raw-degree form sums terms of ±500 to get 3);
* the grid RMS and maximum of true model − fit on ψ = 0…359°, each ONE single-cell
  array formula that makes the grid inside itself, g = ROW($A$1:$A$360) − 1
  (non-volatile, unlike INDIRECT), e.g. ``{=MAX(ABS(true(g) − fit(g)))}`` with the true
  model (eq. 5.4 with dev_A…dev_G and pi_used) and the fit written out on the
  coefficient cells; no grid is stored;
* the RMS at the fitted rows, and a small table of the true model and each fit's
  error every 30°.

The Chebyshev series (eq. 6.7) and the minimax fits (eq. 6.5) have no spreadsheet
function; their numbers are written as values from the core, marked as such.
"""

from __future__ import annotations

import numpy as np
from openpyxl.styles import Alignment
from openpyxl.worksheet.pagebreak import Break

from compass.deviation import deviation_deg
from compass.evaluation import GRID_DEG, MethodComparison

from ...errors import WorkbookError
from .. import styles
from ..layout import BuildContext, Sheet, absolute, cell_ref
from .swing import deviation_formula

__all__ = ["build_methods", "SHEET_TITLE", "GRID_INDEX", "TABLE_STEP_DEG"]

SHEET_TITLE = "Methods"
"""The sheet's English title (``sheet.methods``)."""

GRID_INDEX = f"(ROW($A$1:$A${len(GRID_DEG)})-1)"
"""g = 0, 1, …, 359 as an array inside a formula: the held-out grid `GRID_DEG`, in degrees."""

TABLE_STEP_DEG = 30
"""The visible table shows the true model and the errors at every 30° of the grid."""

_CENTRED = Alignment(horizontal="center", vertical="center")
_HARMONIC_NAMES = ("A", "B", "C", "D", "E")
_CHEBYSHEV_ROWS = 7  # a6 … a0 at the thesis's order 6
_LIVE = ("harmonic", "chebyshev")
_CORE = ("polynomial", "chebyshev_series", "minimax", "minimax_harmonic")
_STATS = (("grid_rms", "fit_rms"), ("grid_max", "fit_max"), ("fitted_rms", "fit_rms"))


def _harmonic_linest(n: int, order: int) -> str:
    k = ",".join(str(j) for j in range(1, order + 1) for _ in (0, 1))
    phase = ",".join("0,1" for _ in range(order))
    return (f"=TRANSPOSE(LINEST(delta_{n},SIN({{{k}}}*psi_{n}*pi_used/180"
            f"+{{{phase}}}*PI()/2)))")


def _chebyshev_linest(n: int, order: int) -> str:
    k = ",".join(str(j) for j in range(1, order + 1))
    return f"=TRANSPOSE(LINEST(delta_{n},COS({{{k}}}*ACOS((psi_{n}-180)/180))))"


def _harmonic_curve(coef: dict[str, str], angle: str) -> str:
    rad = f"{angle}*pi_used/180"
    terms = [coef["A"]]
    for k, (s, c) in enumerate((("B", "C"), ("D", "E")), start=1):
        if s in coef:
            terms += [f"{coef[s]}*SIN({k}*{rad})", f"{coef[c]}*COS({k}*{rad})"]
    return "+".join(terms)


def _chebyshev_curve(coef: list[str], angle: str) -> str:
    theta = f"ACOS(({angle}-180)/180)"
    terms = [coef[0]] + [f"{c}*COS({k}*{theta})" for k, c in enumerate(coef[1:], start=1)]
    return "+".join(terms)


def _curve(method: str, cells, angle: str) -> str:
    return (_harmonic_curve if method == "harmonic" else _chebyshev_curve)(cells, angle)


def _comparison(ctx: BuildContext) -> MethodComparison:
    """The core's comparison, `Results.methods`, checked to cover the workbook's swings."""
    comparison = ctx.results.methods
    if comparison is None or set(comparison.headings) != set(ctx.results.swings):
        raise WorkbookError("the results carry no comparison of the methods for their swings; "
                            "make them with compass.solve.solve(scenario)")
    return comparison


def _coefficients(sh: Sheet, comparison: MethodComparison, headings: tuple[int, ...],
                  top: int) -> tuple[dict[int, dict[str, str]], dict[int, list[str]], int]:
    """The LINEST blocks from row ``top``; each column bottom-aligned, so A and a0 share a row."""
    ctx = sh.ctx
    sh.label(f"A{top}", "methods.coef")
    sh.label(f"B{top}", "methods.coef_order", styles.EQUATION)
    h_top, c_top = top + 1, top + 2 + len(_HARMONIC_NAMES)
    for i, name in enumerate(reversed(_HARMONIC_NAMES)):
        sh.label(f"A{h_top + i}", "methods.coef_harmonic", name=name)
    for k in range(_CHEBYSHEV_ROWS):
        sh.label(f"A{c_top + k}", "methods.coef_chebyshev", k=_CHEBYSHEV_ROWS - 1 - k)
    harmonic: dict[int, dict[str, str]] = {}
    chebyshev: dict[int, list[str]] = {}
    for j, n in enumerate(headings):
        col = 3 + j
        h_score = comparison.score("harmonic", n)
        names = _HARMONIC_NAMES[: 2 * h_score.order + 1]
        first = h_top + len(_HARMONIC_NAMES) - len(names)
        last = h_top + len(_HARMONIC_NAMES) - 1
        ref = f"{cell_ref(col, first)}:{cell_ref(col, last)}"
        # LINEST lists the last column first: E, D, C, B, A.
        sh.array(ref, _harmonic_linest(n, h_score.order),
                 [h_score.coefficients[name] for name in reversed(names)],
                 quantity="harmonic_coefficient", name=f"harm_{n}", role="computed", kind="coef")
        ctx.define(f"harm_{n}", sh.ws, ref)
        harmonic[n] = {name: absolute(cell_ref(col, last - i)) for i, name in enumerate(names)}
        c_score = comparison.score("chebyshev", n)
        c_rows = c_score.order + 1
        c_first, c_last = c_top + _CHEBYSHEV_ROWS - c_rows, c_top + _CHEBYSHEV_ROWS - 1
        c_ref = f"{cell_ref(col, c_first)}:{cell_ref(col, c_last)}"
        sh.array(c_ref, _chebyshev_linest(n, c_score.order),
                 [c_score.coefficients[f"a{k}"] for k in reversed(range(c_rows))],
                 quantity="chebyshev_coefficient", name=f"cheb_{n}", role="computed", kind="coef")
        ctx.define(f"cheb_{n}", sh.ws, c_ref)
        chebyshev[n] = [absolute(cell_ref(col, c_last - k)) for k in range(c_rows)]
        for row in [*range(h_top, first), *range(c_top, c_first)]:
            sh.label(cell_ref(col, row), "methods.not_fitted", styles.EQUATION)
    return harmonic, chebyshev, c_top + _CHEBYSHEV_ROWS


def _summary(sh: Sheet, comparison: MethodComparison, headings: tuple[int, ...], top: int,
             fits: dict[str, dict[int, object]]) -> int:
    """Grid RMS, grid max and fitted-row RMS per method × swing from row ``top``."""
    ctx = sh.ctx
    row = top
    for stat, quantity in _STATS:
        for method in _LIVE:
            sh.label(f"A{row}", f"methods.method.{method}")
            sh.label(f"B{row}", f"methods.stat.{stat}", styles.EQUATION)
            for j, n in enumerate(headings):
                ref, name = cell_ref(3 + j, row), f"{stat}_{method}_{n}"
                expected = getattr(comparison.score(method, n), stat)
                if stat == "fitted_rms":
                    # An array formula, as the grid statistics: entered as a normal formula,
                    # Gnumeric reduces SIN(psi_N) inside SUMPRODUCT to one cell (implicit
                    # intersection) and gives #VALUE! or a wrong value.
                    curve = _curve(method, fits[method][n], f"psi_{n}")
                    sh.array(ref, f"=SQRT(SUMPRODUCT((delta_{n}-({curve}))^2)/COUNT(delta_{n}))",
                             [expected], quantity=quantity, name=name, role="computed",
                             kind="metric")
                else:
                    error = f"({deviation_formula(GRID_INDEX)})-({_curve(method, fits[method][n], GRID_INDEX)})"
                    formula = (f"=SQRT(SUMSQ({error})/{len(GRID_DEG)})" if stat == "grid_rms"
                               else f"=MAX(ABS({error}))")
                    sh.array(ref, formula, [expected], quantity=quantity, name=name,
                             role="computed", kind="metric")
                ctx.define(name, sh.ws, ref)
            row += 1
        for method in _CORE:
            sh.text(f"A{row}", ctx.t("methods.from_core",
                                     method=ctx.t(f"methods.method.{method}")), styles.LABEL)
            sh.label(f"B{row}", f"methods.stat.{stat}", styles.EQUATION)
            for j, n in enumerate(headings):
                sh.value(cell_ref(3 + j, row), getattr(comparison.score(method, n), stat),
                         styles.GIVEN, "metric")
            row += 1
        row += 1
    sh.label(f"A{row}", "methods.core_note", styles.NOTE)
    sh.merge(f"A{row}:{cell_ref(2 + len(headings), row + 1)}")
    return row + 2


def _table(sh: Sheet, comparison: MethodComparison, headings: tuple[int, ...], top: int,
           fits: dict[str, dict[int, object]]) -> int:
    """The true model and each live fit's error every `TABLE_STEP_DEG` from row ``top``."""
    ctx = sh.ctx
    psi = np.arange(0, len(GRID_DEG), TABLE_STEP_DEG)
    true_values = deviation_deg(GRID_DEG[psi], comparison.coefficients, comparison.pi)
    sh.label(f"A{top}", "methods.table", styles.SUBTITLE)
    row = top + 1
    true_cells: dict[int, str] = {}
    for method in _LIVE:
        sh.header(row, 1, [ctx.t(f"methods.table.{method}"),
                           ctx.t("methods.table.true") if method == _LIVE[0] else ""]
                  + [ctx.t("methods.swing", n=n) for n in headings])
        sh.height(row, 30)
        row += 1
        errors = {n: comparison.grid_error(method, n) for n in headings}
        for i, index in enumerate(psi):
            sh.value(f"A{row}", int(GRID_DEG[index]), styles.LABEL, "int").alignment = _CENTRED
            if method == _LIVE[0]:
                sh.formula(f"B{row}", f"={deviation_formula(f'$A{row}')}", true_values[i],
                           quantity="deviation", equation="5.4", role="computed", kind="deg")
                true_cells[i] = f"$B{row}"
            for j, n in enumerate(headings):
                sh.formula(cell_ref(3 + j, row),
                           f"={true_cells[i]}-({_curve(method, fits[method][n], f'$A{row}')})",
                           errors[n][index], quantity="residual", role="computed", kind="deg")
            row += 1
        row += 1
    return row - 2


def build_methods(ctx: BuildContext) -> None:
    """Add the Methods sheet after the swing sheets (they define psi_N and delta_N)."""
    comparison = _comparison(ctx)
    headings = tuple(ctx.results.swings)
    sh = ctx.new_sheet("methods", ctx.t("sheet.methods"))
    ws = sh.ws
    sh.label("A1", "methods.title", styles.TITLE)
    sh.label("A2", "methods.subtitle", styles.SUBTITLE)
    sh.label("A3", "methods.subtitle_grid", styles.SUBTITLE)
    sh.header(4, 1, [ctx.t("methods.method"), ctx.t("methods.quantity")]
              + [ctx.t("methods.swing", n=n) for n in headings])
    summary_rows = len(_STATS) * (len(_LIVE) + len(_CORE) + 1) + 2
    coef_top = 5 + summary_rows + 1
    harmonic, chebyshev, coef_end = _coefficients(sh, comparison, headings, coef_top)
    fits = {"harmonic": harmonic, "chebyshev": chebyshev}
    _summary(sh, comparison, headings, 5, fits)
    table_top = coef_end + 1
    last = _table(sh, comparison, headings, table_top, fits)
    last_col = 2 + len(headings)
    sh.widths({"A": 56, "B": 24, **{cell_ref(3 + j, 1)[:-1]: 23 for j in range(len(headings))}})
    sh.page(f"A1:{cell_ref(last_col, last)}")
    ws.row_breaks.append(Break(id=table_top - 1))
