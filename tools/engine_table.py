"""Print the engine table of docs/compatibility.md (``python tools/engine_table.py``).

Writes the thesis workbook (English, Czech) and a student's exercise filled with the
formulas a student types, lets every engine found on the machine compute them, and
counts, per engine and workbook, the ledger cells that agree with the core within the
engine tolerance (workbook.writing.ledger), the largest relative difference and the cells
holding an error value.  "cached values" is what a reader that does not recalculate
sees (Excel's Protected View, pandas, openpyxl ``data_only=True``).  The thesis
workbooks go to LibreOffice and Gnumeric with a poisoned cache (−999 everywhere), so
their figures are their own arithmetic.  The same checks, as assertions, are
tests/workbook/test_libreoffice_crosscheck.py, test_gnumeric_crosscheck.py and
test_fidelity.py.
"""

from __future__ import annotations

import math
import os
import re
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
os.environ.setdefault("OPENPYXL_LXML", "False")  # openpyxl as the package runs it

import openpyxl  # noqa: E402

from compass.scenario import load_scenario  # noqa: E402
from tests.workbook.test_end_to_end import fill_like_a_student  # noqa: E402
from workbook.recalc import (  # noqa: E402
    find_soffice,
    find_ssconvert,
    recalculate,
    recalculate_with_gnumeric,
)
from workbook.writing.build import DEFAULT_TEMPLATE, build_workbook, write_workbook  # noqa: E402
from workbook.writing.cached import ERROR_VALUES  # noqa: E402
from workbook.writing.ledger import ENGINE_ABS_TOL, ENGINE_REL_TOL, values_agree  # noqa: E402
from workbook.writing.reproducible import save_workbook_reproducibly  # noqa: E402

POISON = -999.0


def _version(command: list[str]) -> str:
    """The version number a program prints for ``command`` ('7.4.7.2'), or '?'."""
    try:
        out = subprocess.run(command, capture_output=True, text=True, timeout=60).stdout
    except (OSError, subprocess.TimeoutExpired):
        return "?"
    found = re.search(r"[0-9]+(?:\.[0-9]+)+", out)
    return found.group(0) if found else "?"


def _row(engine: str, workbook: str, ledger, path: Path) -> str:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        wb = openpyxl.load_workbook(path, data_only=True)
    agree, worst, where = 0, 0.0, "—"
    for entry in ledger:
        found = wb[entry.sheet][entry.cell].value
        if values_agree(found, entry.expected, ENGINE_REL_TOL, ENGINE_ABS_TOL):
            agree += 1
        if isinstance(found, float | int) and not isinstance(found, bool) \
                and math.isfinite(found) and abs(entry.expected) > ENGINE_ABS_TOL:
            difference = abs(found - entry.expected) / abs(entry.expected)
            if difference > worst:
                worst, where = difference, entry.name or f"{entry.sheet}!{entry.cell}"
    errors = sum(1 for ws in wb.worksheets for row in ws.iter_rows() for c in row
                 if c.data_type == "e" or (isinstance(c.value, str) and c.value in ERROR_VALUES))
    return (f"| {engine} | {workbook} | {len(ledger)} | {agree} | {worst:.1e} ({where}) "
            f"| {errors} |")


def main() -> int:
    scenario = load_scenario(DEFAULT_TEMPLATE)
    rows = ["| engine | workbook | ledger cells | agree with the core | largest rel. difference "
            "(where) | error values |", "| --- | --- | ---: | ---: | ---: | ---: |"]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        books = []
        for lang in ("en", "cs"):
            built = build_workbook(scenario, lang=lang)
            path = write_workbook(built, folder / f"thesis-{lang}.xlsx")
            poisoned = save_workbook_reproducibly(
                built.workbook, folder / f"poisoned-{lang}.xlsx",
                cached={s: dict.fromkeys(c, POISON) for s, c in built.cached.items()})
            books.append((f"thesis ({lang})", built.ledger, path, poisoned))
        exercise = write_workbook(build_workbook(scenario, mode="exercise"),
                                  folder / "exercise.xlsx")
        typed = fill_like_a_student(exercise, scenario, folder / "typed.xlsx")
        books.append(("exercise, filled", build_workbook(scenario, mode="exercise").ledger,
                      None, typed))
        for name, ledger, path, _ in books:
            if path is not None:
                rows.append(_row("cached values (no recalculation)", name, ledger, path))
        engines = []
        if find_soffice():
            engines.append((f"LibreOffice {_version([find_soffice(), '--version'])}",
                            lambda src, dst: recalculate(src, dst)))
        if find_ssconvert():
            engines.append((f"Gnumeric {_version([find_ssconvert(), '--version'])}",
                            recalculate_with_gnumeric))
        for engine, run in engines:
            for k, (name, ledger, _, source) in enumerate(books):
                out = run(source, folder / f"{engine.split()[0]}-{k}.xlsx")
                rows.append(_row(engine, name, ledger, out))
    print("\n".join(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
