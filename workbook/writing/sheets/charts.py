"""Scatter charts: δ against ψ with the polynomial trendline of appendix 3, the residual
δk curve of each swing, and the four swings compared.

The trendline is Excel's own (openpyxl ``Trendline``, polynomial, order 6 or the order
the swing can determine); its legend entry names the cells of the full coefficients
instead of an equation label (see `_trendline`).  The ψ axis is at the bottom
(``axPos="b"``, crossing δ at its minimum), ticks every 45°; the legend is below the plot.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import cache
from operator import is_

import numpy as np
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.chart.data_source import NumData
from openpyxl.chart.shapes import GraphicalProperties
from openpyxl.chart.trendline import Trendline
from openpyxl.compat import safe_string
from openpyxl.drawing.line import LineProperties

from ..layout import BuildContext, Sheet, cell_ref
from ..recording import (
    PendingPoints,
    RecordedChart,
    RecordingWorkbook,
    RecordingWorksheet,
    chart_skeleton,
    number_points,
)

__all__ = ["add_swing_charts", "comparison_chart", "projection_chart", "CHART_ROWS"]

CHART_ROWS = 22
"""Rows a chart covers (its height at the default row height)."""

CHART_HEIGHT = 10.5
"""Height of a swing chart [cm]."""

_COLOURS = ("1F4E79", "C00000", "548235", "7030A0", "BF8F00")


def _chart(title: str, x_title: str, y_title: str, width: float, height: float) -> ScatterChart:
    chart = ScatterChart(scatterStyle="lineMarker")  # the schema requires the element
    chart.title = title
    chart.style = 2
    chart.width, chart.height = width, height
    chart.x_axis.title = x_title
    chart.y_axis.title = y_title
    chart.x_axis.scaling.min, chart.x_axis.scaling.max = 0, 360
    chart.x_axis.majorUnit = 45
    chart.x_axis.number_format = "0"
    chart.y_axis.number_format = "0.0"
    chart.x_axis.tickLblPos = "low"
    chart.x_axis.axPos = "b"  # openpyxl writes "l" for both value axes of a scatter chart
    chart.x_axis.crosses = "min"
    chart.x_axis.delete = False
    chart.y_axis.delete = False
    chart.legend.position = "b"
    return chart


def _deviation_axis(delta) -> tuple[int, int]:
    """Whole-degree bounds of the δ axis: the data with a margin above and below."""
    low, high = float(np.min(delta)), float(np.max(delta))
    span = max(high - low, 1.0)
    return math.floor(low - 0.1 * span), math.ceil(high + 0.1 * span)


def _residual_axis(dk) -> tuple[float, float]:
    """Symmetric bounds of a δk axis, in tenths of a degree: the residuals stay inside,
    and a swing that interpolates (δk ≈ 0 everywhere) draws its points mid-height, not
    on the ψ axis."""
    largest = float(max(abs(float(v)) for v in dk)) if len(dk) else 0.0
    bound = max(math.ceil(largest * 1.1 * 10) / 10, 0.1)
    return -bound, bound


_TRACES: list[list] = []
"""The `_points` calls of the charts `_made_once` is making (innermost last)."""

_MADE: dict[tuple, tuple[bytes, list, tuple]] = {}
"""A chart's inputs → its XML with empty point caches, where its points come from (sheet,
column, rows, and whether the chart caches them) and the stand-ins of its numbers."""
_MADE_KEPT = 512

_STAND_INS = tuple(float(f"{k}e299") for k in range(1, 10))
"""Numbers no chart holds, for the skeleton of a chart whose axis bounds differ from
student to student; openpyxl writes them ``"1e+299"``, ``"2e+299"``, …"""


def _number(value: float) -> bytes:
    """A chart attribute's number as openpyxl writes it (``val="5"``)."""
    return b'val="' + safe_string(float(value)).encode() + b'"'


def _with_numbers(skeleton: bytes, stand_ins: tuple, numbers: tuple) -> bytes:
    for stand_in, number in zip(stand_ins, numbers, strict=True):
        skeleton = skeleton.replace(_number(stand_in), _number(number))
    return skeleton


def _made_once(ctx: BuildContext, key: tuple, make: Callable[..., ScatterChart],
               numbers: tuple = ()):
    """``make(*numbers)``, a chart; in a recording, the chart's part as a `RecordedChart`,
    whose XML without points is written once per ``key`` in this process and whose points
    are read from this workbook's cells.  ``key`` names every input of ``make`` but the
    values of the cells its series cache and ``numbers`` (axis bounds, each written once
    as a ``val`` attribute): texts, sheet titles, rows, columns.  The skeleton is made
    with stand-ins for ``numbers``, whose text is then replaced by theirs."""
    book = ctx.workbook
    if not isinstance(book, RecordingWorkbook):
        return make(*numbers)
    made = _MADE.get(key)
    if made is not None:
        skeleton, sources, stand_ins = made
        caches = [_points(ctx, book[title], col, first, last)
                  for title, col, first, last, _ in sources]
        if all(isinstance(cache, PendingPoints) if pending else cache is None
               for cache, (*_, pending) in zip(caches, sources, strict=True)):
            return RecordedChart(_with_numbers(skeleton, stand_ins, numbers),
                                 [cache for cache in caches if cache is not None])
        return make(*numbers)
    stand_ins = _STAND_INS[:len(numbers)]
    _TRACES.append([])
    try:
        chart = make(*stand_ins)
    finally:
        trace = _TRACES.pop()
    # Where a cell had no value (an exercise's empty answer) the chart has no cache.
    caches = [cache for _, cache in trace if cache is not None]
    recorded = None if not all(isinstance(cache, PendingPoints) for cache in caches) \
        else chart_skeleton(chart, caches)
    if recorded is None or any(recorded.skeleton.count(_number(stand_in)) != 1
                               for stand_in in stand_ins):
        return make(*numbers) if stand_ins else chart
    if len(_MADE) >= _MADE_KEPT:
        _MADE.clear()
    _MADE[key] = (recorded.skeleton, [(*source, cache is not None) for source, cache in trace],
                  stand_ins)
    return RecordedChart(_with_numbers(recorded.skeleton, stand_ins, numbers), caches)


def _points(ctx: BuildContext, ws, col: int, first: int, last: int) -> NumData | None:
    """The cached points of a chart series over rows ``first``–``last`` of column ``col``:
    the cached value of each formula (`BuildContext.cached`) or the plain number written
    there; None when a cell has neither (an exercise's empty answers).  A recording gets
    them as `PendingPoints`, written as text with the chart."""
    points = _values(ctx, ws, col, first, last)
    if points is not None:
        if isinstance(ws, RecordingWorksheet) and all(map(math.isfinite, points)):
            points = _pending(ctx, (ws.title, col, first, last), points)
        else:
            points = number_points(points)
    if _TRACES:
        _TRACES[-1].append(((ws.title, col, first, last), points))
    return points


def _pending(ctx: BuildContext, source: tuple, values: list[float]) -> PendingPoints:
    """The `PendingPoints` of ``values`` read from ``source`` (sheet, column, rows): those
    of an earlier series of this build over the same cells when they read the very same
    number objects (a swing's ψ is in three charts)."""
    made = ctx.chart_points.get(source)
    if made is not None and len(made[0]) == len(values) and all(map(is_, made[0], values)):
        return made[1]
    points = PendingPoints(values)
    ctx.chart_points[source] = (values, points)
    return points


_UNCACHED = object()  # a cell with no cached value: its own value is read


@cache
def _column_refs(col: int, first: int, last: int) -> tuple[str, ...]:
    letter = cell_ref(col, 1)[:-1]
    return tuple(f"{letter}{row}" for row in range(first, last + 1))


def _values(ctx: BuildContext, ws, col: int, first: int, last: int) -> list[float] | None:
    cached = ctx.cached.get(ws.title, {})
    values = []
    cell = ws.cell
    for row, ref in enumerate(_column_refs(col, first, last), start=first):
        value = cached.get(ref, _UNCACHED)
        if value is _UNCACHED:
            value = cell(row, col).value
        if type(value) is not float and (isinstance(value, bool)
                                         or not isinstance(value, int | float)):
            return None
        values.append(float(value))
    return values


def _series(ctx: BuildContext, ws, col: int, first: int, last: int, title: str, colour: str,
            *, line: bool, marker: str = "circle") -> Series:
    """A series of column ``col`` against ψ (column A), carrying its points as the chart's
    cache, so a reader that does not calculate (Excel's Protected View) draws them."""
    values = Reference(ws, min_col=col, min_row=first, max_row=last)
    xs = Reference(ws, min_col=1, min_row=first, max_row=last)
    series = Series(values, xs, title=title)
    series.xVal.numRef.numCache = _points(ctx, ws, 1, first, last)
    series.yVal.numRef.numCache = _points(ctx, ws, col, first, last)
    series.marker.symbol = marker
    series.marker.size = 6
    series.marker.graphicalProperties = GraphicalProperties(solidFill=colour)
    series.marker.graphicalProperties.line.solidFill = colour
    if line:
        series.graphicalProperties = GraphicalProperties(ln=LineProperties(solidFill=colour, w=15875))
    else:
        series.graphicalProperties = GraphicalProperties(ln=LineProperties(noFill=True))
    series.smooth = False
    return series


def _trendline(name: str, order: int) -> Trendline:
    """The polynomial trendline of a swing, named ``name`` (`_trendline_name`), without an
    equation label.

    LibreOffice ignores the label's layout and number format: it puts the label at the
    top-left corner of the curve's bounding box, over the curve's peak, with six
    significant digits, too few to recompute δ within the grading tolerance.  So no
    chart shows the equation; on a solution sheet the trendline's legend entry names the
    cells that hold the full coefficients (LINEST, eq. 6.8).  An exercise's legend does
    not point at them: the coefficients are the student's to find.  Without a label no
    ``trendlineLbl`` is written (MS-OI29500 §2.1.1606(d) forbids one that shows nothing).
    """
    return Trendline(name=name, trendlineType="poly", order=order, dispEq=False, dispRSqr=False,
                     spPr=GraphicalProperties(ln=LineProperties(solidFill=_COLOURS[1], w=19050)))


def _trendline_name(ctx: BuildContext, n: int, order: int) -> str:
    """The legend entry of swing ``n``'s trendline (`_trendline`)."""
    if ctx.exercise:
        return ctx.t("chart.trendline", order=order)
    where = ctx.names[f"coef_{n}"].split("!")[-1].replace("$", "")
    return ctx.t("chart.trendline_coefficients", order=order, name=f"coef_{n}", cells=where)


def add_swing_charts(ctx: BuildContext, sh: Sheet, n: int, lay, comp, row: int) -> int:
    """δ with its trendline and the residual δk, side by side from ``row``; returns the last row."""
    ws = sh.ws
    bounds = _deviation_axis(comp.table.delta)
    trendline_name, order = _trendline_name(ctx, n, comp.order_used), comp.order_used

    def deviation(low: float, high: float) -> ScatterChart:
        chart = _chart(ctx.t("chart.delta", n=n), ctx.t("chart.psi"), ctx.t("chart.delta_axis"),
                       18.5, CHART_HEIGHT)
        series = _series(ctx, ws, lay.col["delta"], lay.first, lay.last,
                         ctx.t("chart.delta_series"), _COLOURS[0], line=False)
        series.trendline = _trendline(trendline_name, order)
        chart.series.append(series)
        chart.y_axis.scaling.min, chart.y_axis.scaling.max = low, high
        return chart

    ws.add_chart(_made_once(ctx, ("deviation", ctx.lang, ws.title, n, lay.col["delta"], lay.first,
                                  lay.last, trendline_name, order), deviation, bounds),
                 f"A{row}")

    # in an exercise the bounds would tell the size of the answers
    residual_bounds = None if ctx.exercise else _residual_axis(comp.table.dk)

    def residual(*bounds: float) -> ScatterChart:
        chart = _chart(ctx.t("chart.residual", n=n), ctx.t("chart.psi"),
                       ctx.t("chart.residual_axis"), 16.5, CHART_HEIGHT)
        chart.y_axis.number_format = "0.00"
        if bounds:
            chart.y_axis.scaling.min, chart.y_axis.scaling.max = bounds
        chart.series.append(_series(ctx, ws, lay.col["dk"], lay.first, lay.last,
                                    ctx.t("chart.residual_series"), _COLOURS[2], line=True))
        return chart

    ws.add_chart(_made_once(ctx, ("residual", ctx.lang, ws.title, n, lay.col["dk"], lay.first,
                                  lay.last, residual_bounds is None), residual,
                            residual_bounds or ()),
                 f"J{row}")
    return row + CHART_ROWS


def comparison_chart(ctx: BuildContext, sheets: dict[int, tuple[object, object]]):
    """δk against ψ of every swing in one chart; ``sheets`` maps N → (worksheet, layout).
    In a recording, the chart's part (`RecordedChart`)."""

    def make() -> ScatterChart:
        chart = _chart(ctx.t("chart.compare"), ctx.t("chart.psi"), ctx.t("chart.residual_axis"),
                       24, 12)
        chart.y_axis.number_format = "0.00"
        for i, (n, (ws, lay)) in enumerate(sheets.items()):
            chart.series.append(_series(ctx, ws, lay.col["dk"], lay.first, lay.last,
                                        ctx.t("chart.compare_series", n=n),
                                        _COLOURS[i % len(_COLOURS)], line=True,
                                        marker=("circle", "square", "triangle", "diamond",
                                                "x")[i % 5]))
        return chart

    return _made_once(ctx, ("comparison", ctx.lang, *((n, ws.title, lay.col["dk"], lay.first,
                                                        lay.last)
                                                       for n, (ws, lay) in sheets.items())), make)


def projection_chart(ctx: BuildContext, title: str, x_title: str, y_title: str,
                     series: list[tuple]):
    """Points of y against x, one series per (worksheet, x column, y column, first row,
    last row, title): e.g. two projections of raw and calibrated magnetometer samples.
    In a recording, the chart's part (`RecordedChart`)."""

    def make() -> ScatterChart:
        chart = _chart(title, x_title, y_title, 13.5, 11)
        chart.x_axis.scaling.min = chart.x_axis.scaling.max = None
        chart.x_axis.majorUnit = None
        chart.x_axis.number_format = chart.y_axis.number_format = "0"
        for i, (ws, x_col, y_col, first, last, name) in enumerate(series):
            values = Reference(ws, min_col=y_col, min_row=first, max_row=last)
            xs = Reference(ws, min_col=x_col, min_row=first, max_row=last)
            points = Series(values, xs, title=name)
            points.xVal.numRef.numCache = _points(ctx, ws, x_col, first, last)
            points.yVal.numRef.numCache = _points(ctx, ws, y_col, first, last)
            colour = _COLOURS[i % len(_COLOURS)]
            points.marker.symbol = ("circle", "triangle")[i % 2]
            points.marker.size = 5
            points.marker.graphicalProperties = GraphicalProperties(solidFill=colour)
            points.marker.graphicalProperties.line.solidFill = colour
            points.graphicalProperties = GraphicalProperties(ln=LineProperties(noFill=True))
            points.smooth = False
            chart.series.append(points)
        return chart

    return _made_once(ctx, ("projection", title, x_title, y_title,
                            *((ws.title, *rest) for ws, *rest in series)), make)
