"""Benchmark: build + save of the thesis workbook against bare openpyxl writing the same cells.

Run ``.venv/bin/python bench/bench_build.py [--runs N]``.  Two baselines write exactly
the cells of the built workbook into a fresh openpyxl workbook through openpyxl's
public API and save it with ``Workbook.save``:

* "values": the same values, formulas, array formulas and defined names, unformatted;
* "formatted": the same, with the workbook's named styles registered once and each
  cell given its named style and number format, as a competent openpyxl user writes
  formatted cells — the same cells as the built workbook holds;
* "content": the formatted cells and the same charts (the built chart objects, added
  to the bare sheets), merged ranges and column widths — the same workbook content.

What none of them has is the project's own cost: the core's computation (``solve``),
the ledger, the layout helpers, page setup, and the cached value of every formula cell
(``workbook.writing.cached``; openpyxl alone writes formulas with an empty ``<v/>``).  The target (build within 1.5×) is judged
against "content", the raw openpyxl cost of the same output; the other two ratios are
printed beside it.  All are timed in the same process; medians of the runs.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from copy import copy
from pathlib import Path

os.environ.setdefault("OPENPYXL_LXML", "False")  # openpyxl as the package runs it (no lxml)

from openpyxl import Workbook  # noqa: E402
from openpyxl.workbook.defined_name import DefinedName  # noqa: E402
from openpyxl.worksheet.formula import ArrayFormula  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from compass.scenario import load_scenario  # noqa: E402
from workbook.writing.build import DEFAULT_TEMPLATE, build_workbook, write_workbook  # noqa: E402

TARGET_RATIO = 1.5


def _cells(built):
    """Per sheet: every cell that holds a value or a format, (row, col, value, style,
    number format), and the sheet's charts, merged ranges and column widths."""
    sheets = []
    for ws in built.workbook.worksheets:
        cells = [(c.row, c.column, c.value, c.style, c.number_format)
                 for row in ws.iter_rows() for c in row if c.value is not None or c.has_style]
        extras = (list(ws._charts), [str(r) for r in ws.merged_cells.ranges],  # noqa: SLF001
                  {k: d.width for k, d in ws.column_dimensions.items() if d.width})
        sheets.append((ws.title, cells, extras))
    return sheets, dict(built.names)


def bare_write(sheets, names, named_styles, path: Path, *, formatted: bool,
               content: bool = False) -> None:
    """Write the cells as a competent openpyxl user would: named styles registered once,
    then per cell its value, named style and number format; with ``content`` also the
    same charts, merged ranges and column widths."""
    wb = Workbook()
    wb.remove(wb.active)
    if formatted:
        for style in named_styles:
            if style.name not in wb.named_styles:
                wb.add_named_style(copy(style))
    for title, cells, (charts, merged, widths) in sheets:
        ws = wb.create_sheet(title)
        if content:
            for chart in charts:
                ws.add_chart(chart)
            for ref in merged:
                ws.merge_cells(ref)
            for column, width in widths.items():
                ws.column_dimensions[column].width = width
        for row, col, value, style, number_format in cells:
            cell = ws.cell(row, col)
            if isinstance(value, ArrayFormula):
                cell.value = ArrayFormula(value.ref, value.text)
            elif value is not None:
                cell.value = value
            if formatted:
                cell.style = style
                cell.number_format = number_format
    for name, ref in names.items():
        wb.defined_names[name] = DefinedName(name, attr_text=ref)
    wb.save(path)


def build_and_save(scenario, path: Path) -> None:
    write_workbook(build_workbook(scenario), path, force=True)


def _median_time(func, runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        func()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    args = parser.parse_args(argv)
    scenario = load_scenario(DEFAULT_TEMPLATE)
    built = build_workbook(scenario)
    sheets, names = _cells(built)
    named_styles = list(built.workbook._named_styles)  # noqa: SLF001
    n_cells = sum(len(cells) for _, cells, _ in sheets)
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        build_and_save(scenario, folder / "warm.xlsx")  # imports and caches warm
        bare_write(sheets, names, named_styles, folder / "warm-bare.xlsx", formatted=True)
        ours = _median_time(lambda: build_and_save(scenario, folder / "b.xlsx"), args.runs)
        values = _median_time(
            lambda: bare_write(sheets, names, named_styles, folder / "v.xlsx", formatted=False), args.runs)
        formatted = _median_time(
            lambda: bare_write(sheets, names, named_styles, folder / "f.xlsx", formatted=True), args.runs)
        content = _median_time(
            lambda: bare_write(sheets, names, named_styles, folder / "c.xlsx", formatted=True,
                               content=True), args.runs)
    ratio = ours / content
    print(f"thesis workbook: {len(sheets)} sheets, {n_cells} cells, {len(built.ledger)} "
          f"ledger entries, {len(names)} defined names; median of {args.runs} runs")
    print(f"build + save (compass-workbook):     {ours * 1000:8.1f} ms")
    print(f"bare openpyxl, same content:         {content * 1000:8.1f} ms   "
          f"ratio {ratio:.2f} (target <= {TARGET_RATIO})   cells, formats, charts, merges, widths")
    print(f"bare openpyxl, same cells formatted: {formatted * 1000:8.1f} ms   "
          f"ratio {ours / formatted:.2f}   no charts")
    print(f"bare openpyxl, same values only:     {values * 1000:8.1f} ms   "
          f"ratio {ours / values:.2f}   no formats, no charts")
    return 0 if ratio <= TARGET_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
