"""The swing charts: Excel's own polynomial trendline, and axes that hold the data."""

from __future__ import annotations

import dataclasses

import pytest

from compass.deviation import DeviationCoefficients
from compass.scenario import load_scenario
from tests.conftest import THESIS_TEMPLATE
from workbook.writing.build import build_workbook


@pytest.mark.parametrize("coefficients", [
    DeviationCoefficients(A=1, B=-4, C=2, D=1, E=0.5),     # the thesis (appendix 3)
    DeviationCoefficients(A=-1.5, B=-4, C=3, D=-1, E=0.8),  # a class extreme: δ near −9.5°
    DeviationCoefficients(A=0.2),                            # almost flat
])
def test_deviation_chart_holds_every_point_and_the_trendline(coefficients):
    scenario = dataclasses.replace(load_scenario(THESIS_TEMPLATE), coefficients=coefficients)
    built = build_workbook(scenario)
    for n, result in built.results.swings.items():
        delta_chart = built.workbook[f"Swing {n}"]._charts[0]  # noqa: SLF001
        low, high = delta_chart.y_axis.scaling.min, delta_chart.y_axis.scaling.max
        delta = result.compensation.table.delta
        assert low < delta.min() and delta.max() < high, (n, low, high)
        trend = delta_chart.series[0].trendline
        assert trend.trendlineType == "poly"
        assert trend.order == result.compensation.order_used  # 6, or 4 for 4 headings
        # No equation label (LibreOffice would put it over the curve's peak with six
        # digits): the legend entry names the cells of the full coefficients instead.
        assert not trend.dispEq and not trend.dispRSqr and trend.trendlineLbl is None
        cells = built.names[f"coef_{n}"].split("!")[1].replace("$", "")
        assert f"coef_{n} ({cells})" in trend.name
        first = cells.split(":")[0]
        assert built.ledger.at(f"Swing {n}", first).name == f"coef_{n}"


def test_every_chart_has_the_psi_axis_at_the_bottom_with_ticks_every_45_degrees():
    built = build_workbook(load_scenario(THESIS_TEMPLATE))
    charts = {(ws.title, i): c for ws in built.workbook.worksheets
              for i, c in enumerate(ws._charts)}  # noqa: SLF001
    # δ and δk of four swings, the comparison, the turn error against ψ, and the two
    # projections of the 3-D calibration (x against y and z, in A/m: no ψ axis).
    assert len(charts) == 12
    for (title, _), chart in charts.items():
        assert chart.x_axis.axPos == "b" and chart.y_axis.axPos == "l"
        assert chart.scatterStyle == "lineMarker"
        if title == "3-D calibration":
            continue
        assert chart.x_axis.majorUnit in (30, 45)
        assert (chart.x_axis.scaling.min, chart.x_axis.scaling.max) == (0, 360)


def test_an_exercise_chart_shows_the_trendline_but_not_its_equation():
    # The coefficients (coef_N) are answers; the solution workbook shows the equation.
    built = build_workbook(load_scenario(THESIS_TEMPLATE), mode="exercise")
    for n in built.results.swings:
        trend = built.workbook[f"Swing {n}"]._charts[0].series[0].trendline  # noqa: SLF001
        assert trend.trendlineType == "poly"
        assert not trend.dispEq and not trend.dispRSqr and trend.trendlineLbl is None
        assert "coef_" not in trend.name


def test_residual_axes_hold_the_residuals_and_tell_an_exercise_nothing():
    built = build_workbook(load_scenario(THESIS_TEMPLATE))
    for n, result in built.results.swings.items():
        axis = built.workbook[f"Swing {n}"]._charts[1].y_axis.scaling  # noqa: SLF001
        dk = result.compensation.table.dk
        assert axis.min == -axis.max and axis.min < dk.min() and dk.max() < axis.max
        assert axis.max >= 0.1  # Swing 4 interpolates: δk ≈ 0 drawn mid-height
    exercise = build_workbook(load_scenario(THESIS_TEMPLATE), mode="exercise")
    for n in exercise.results.swings:
        axis = exercise.workbook[f"Swing {n}"]._charts[1].y_axis.scaling  # noqa: SLF001
        assert axis.min is None and axis.max is None  # the bounds would tell |δk|


def test_chart_series_carry_the_core_values_as_their_cache():
    # Excel's Protected View draws a chart from its cache: the points are the core's.
    built = build_workbook(load_scenario(THESIS_TEMPLATE))
    checked = 0
    for ws in built.workbook.worksheets:
        for chart in ws._charts:  # noqa: SLF001
            for series in chart.series:
                for data in (series.xVal, series.yVal):
                    sheet, cells = data.numRef.f.split("!")
                    first, last = (int("".join(c for c in x if c.isdigit()))
                                   for x in cells.split(":"))
                    column = cells.split(":")[0].replace("$", "").rstrip("0123456789")
                    points = [float(p.v) for p in data.numRef.numCache.pt]
                    expected = []
                    for row in range(first, last + 1):
                        ref = f"{column}{row}"
                        cell = built.workbook[sheet.strip("'")][ref].value
                        try:
                            expected.append(built.ledger.at(sheet.strip("'"), ref).expected)
                        except KeyError:
                            expected.append(cell)  # a plain number (ψ of the thesis swing)
                    assert points == expected, (ws.title, data.numRef.f)
                    checked += 1
    # 17 series: δ and δk of four swings, four in the comparison, the turn error, and
    # raw and calibrated samples in each of the two calibration projections.
    assert checked == 2 * 17


def test_an_exercise_chart_has_no_cache_for_the_answers():
    built = build_workbook(load_scenario(THESIS_TEMPLATE), mode="exercise")
    residual = built.workbook["Swing 24"]._charts[1].series[0]  # noqa: SLF001
    assert residual.yVal.numRef.numCache is None  # δk is the student's to compute
    delta = built.workbook["Swing 24"]._charts[0].series[0]  # noqa: SLF001
    assert len(delta.yVal.numRef.numCache.pt) == 25  # δ is given data


def test_a_series_over_cells_shown_before_shares_their_points_until_a_cell_changes():
    from workbook.writing.layout import BuildContext
    from workbook.writing.ledger import Ledger
    from workbook.writing.recording import RecordingWorkbook
    from workbook.writing.sheets.charts import _points

    ctx = BuildContext(RecordingWorkbook(), Ledger(), None)
    sheet = ctx.new_sheet("x", "X")
    sheet.values(["A1", "A2"], [0.0, 1.5])
    first = _points(ctx, sheet.ws, 1, 1, 2)
    assert _points(ctx, sheet.ws, 1, 1, 2) is first
    sheet.cell("A1").value = -0.0  # equal to 0.0, but written "-0"
    changed = _points(ctx, sheet.ws, 1, 1, 2)
    assert changed is not first
    assert changed.points == b'<pt idx="0"><v>-0</v></pt><pt idx="1"><v>1.5</v></pt>'
