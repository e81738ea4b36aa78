"""A small stand-in for the exercise workbook, with the defined names of the real one.

The layout is deliberately different from ``workbook.writing.build`` (one sheet per swing,
columns in another order): verify must find answers by their defined names only.
Expected values come from the core (`compass.solve`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import openpyxl
from openpyxl.packaging.custom import StringProperty
from openpyxl.utils import get_column_letter
from openpyxl.workbook.defined_name import DefinedName

from compass.solve import Results, solve
from workbook.writing.ledger import Ledger, LedgerEntry
from workbook.writing.textcells import write_text

__all__ = ["SyntheticBuilt", "build_synthetic", "write_synthetic", "COLUMNS"]

COLUMNS = ("psi", "delta", "K", "y", "L", "dk", "dk2")
# The quantities as a key of an older version wrote them ('deviation_squared', and
# 'metric' below), outside workbook.writing.quantities.QUANTITIES: the verify tests grade them
# through the swing sheet's spec of their defined names (workbook.classwork.grading.quantity_of).
_QUANTITY = {"psi": "heading", "delta": "deviation", "K": "heading", "y": "deviation",
             "L": "heading", "dk": "deviation", "dk2": "deviation_squared"}


@dataclass
class SyntheticBuilt:
    workbook: openpyxl.Workbook
    ledger: Ledger
    results: Results


def _name(wb, name: str, sheet: str, ref: str) -> None:
    wb.defined_names[name] = DefinedName(name, attr_text=f"'{sheet}'!{ref}")


def build_synthetic(scenario, *, mode: str = "exercise", identity: dict | None = None,
                    row_offset: int = 0) -> SyntheticBuilt:
    """``row_offset`` moves every block down, as a student who inserted rows would."""
    results = solve(scenario)
    wb = openpyxl.Workbook()
    wb.active.title = "Start"
    ledger = Ledger()
    for n, sr in results.swings.items():
        sheet = f"Swing {n}"
        ws = wb.create_sheet(sheet)
        table, comp = sr.compensation.table, sr.compensation
        rows = len(table.psi)
        for c, col in enumerate(COLUMNS, start=2):
            letter = get_column_letter(c)
            ws.cell(3 + row_offset, c, col)
            _name(wb, f"{col}_{n}", sheet, f"${letter}${4 + row_offset}:${letter}${3 + rows + row_offset}")
            if col == "delta":
                ledger.declare_given(f"delta_{n}")
            for i, value in enumerate(table.column(col)):
                ref = f"{letter}{4 + i + row_offset}"
                given = col in ("psi", "delta")
                if given or mode == "solution":
                    ws[ref] = float(value)
                if not given:
                    ledger.add(LedgerEntry(sheet, ref, f"{col}_{n}", i, "", float(value),
                                           _QUANTITY[col], "6.9"))
        for i, value in enumerate(comp.coefficients_x6_first()):
            ref = f"K{4 + i + row_offset}"
            _name(wb, f"coef_{n}", sheet, f"$K${4 + row_offset}:$K${10 + row_offset}")
            if mode == "solution":
                ws[ref] = float(value)
            ledger.add(LedgerEntry(sheet, ref, f"coef_{n}", i, "", float(value), "coefficient", "6.8"))
        for r, metric in enumerate(("total_error", "variance", "std_dev", "efficiency")):
            ref = f"M{4 + r + row_offset}"
            value = float(getattr(comp.thesis, metric))
            _name(wb, f"{metric}_{n}", sheet, f"$M${4 + r + row_offset}")
            if mode == "solution":
                ws[ref] = value
            ledger.add(LedgerEntry(sheet, ref, f"{metric}_{n}", 0, "", value, "metric", "6.11"))
    if identity:
        start = wb["Start"]
        for r, (key, value) in enumerate(identity.items(), start=1):
            start.cell(r, 1, key)
            write_text(start.cell(r, 2), str(value))
            _name(wb, key, "Start", f"$B${r}")
            wb.custom_doc_props.append(StringProperty(name=key, value=str(value)))
    return SyntheticBuilt(wb, ledger, results)


def write_synthetic(built: SyntheticBuilt, path: Path, force: bool = False) -> None:
    from workbook.writing.reproducible import save_workbook_reproducibly

    save_workbook_reproducibly(built.workbook, path, force=force)
