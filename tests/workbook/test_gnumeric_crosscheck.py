"""Gnumeric, a second engine beside LibreOffice, recalculates the workbooks to the core's values.

``ssconvert --recalc`` (Gnumeric 1.12) evaluates every formula of the written file; each
ledger cell must agree with the core within the engine tolerance (workbook.writing.ledger:
1e-9 relative, 1e-12 absolute) and no cell may hold an error value.  The thesis workbooks
are given to Gnumeric with every cached value poisoned (−999), so what is read back can
only be Gnumeric's own arithmetic; the exercise is filled with the formulas a student
types (tests/workbook/test_end_to_end.py) and carries no cached answers at all.
Required in CI by ``COMPASS_REQUIRE_GNUMERIC=1`` (.ci/run).
"""

from __future__ import annotations

import gzip
import subprocess

import openpyxl
import pytest

from tests.gnumeric import require_gnumeric
from tests.workbook.test_end_to_end import fill_like_a_student
from workbook.recalc import find_ssconvert, recalculate_with_gnumeric
from workbook.writing.build import build_workbook, write_workbook
from workbook.writing.cached import ERROR_VALUES
from workbook.writing.ledger import ENGINE_ABS_TOL, ENGINE_REL_TOL, values_agree
from workbook.writing.reproducible import save_workbook_reproducibly

pytestmark = [pytest.mark.gnumeric, pytest.mark.filterwarnings("ignore::UserWarning")]
POISON = -999.0


def disagreements(ledger, wb) -> list[str]:
    bad = []
    for entry in ledger:
        found = wb[entry.sheet][entry.cell].value
        if not values_agree(found, entry.expected, ENGINE_REL_TOL, ENGINE_ABS_TOL):
            bad.append(f"{entry.sheet}!{entry.cell} {entry.name} {entry.formula[:60]}: "
                       f"{found!r} != {entry.expected!r}")
    return bad


def error_cells(wb) -> list[str]:
    return [f"{ws.title}!{c.coordinate}={c.value}" for ws in wb.worksheets
            for row in ws.iter_rows() for c in row
            if c.data_type == "e" or (isinstance(c.value, str) and c.value in ERROR_VALUES)]


@pytest.fixture(scope="module")
def gnumeric_results(workbook_kinds, tmp_path_factory):
    """Kind → (ledger, the workbook Gnumeric recalculated and saved)."""
    require_gnumeric()
    folder = tmp_path_factory.mktemp("gnumeric")
    results = {}
    for kind in ("thesis-en", "thesis-cs"):
        built = workbook_kinds[kind].built
        poisoned = {sheet: dict.fromkeys(cells, POISON) for sheet, cells in built.cached.items()}
        source = save_workbook_reproducibly(built.workbook, folder / f"{kind}.xlsx",
                                            cached=poisoned)
        results[kind] = (built.ledger, source)
    exercise = workbook_kinds["exercise"]
    scenario = exercise.built.results.scenario
    typed = fill_like_a_student(exercise.path, scenario, folder / "exercise-typed.xlsx")
    results["exercise (typed)"] = (build_workbook(scenario, mode="exercise").ledger, typed)
    # The thesis's own scenario as an exercise: it has the model field beside the printed one.
    thesis = workbook_kinds["thesis-en"].built.results.scenario
    built = build_workbook(thesis, mode="exercise")
    blank = write_workbook(built, folder / "thesis-exercise.xlsx")
    results["thesis exercise (typed)"] = (
        built.ledger, fill_like_a_student(blank, thesis, folder / "thesis-exercise-typed.xlsx"))
    return {kind: (ledger, openpyxl.load_workbook(
                recalculate_with_gnumeric(source, folder / f"{kind}-gnumeric.xlsx"),
                data_only=True))
            for kind, (ledger, source) in results.items()}


@pytest.mark.parametrize("kind", ["thesis-en", "thesis-cs", "exercise (typed)",
                                  "thesis exercise (typed)"])
def test_every_ledger_cell_agrees_with_the_core_in_gnumeric(gnumeric_results, kind):
    ledger, wb = gnumeric_results[kind]
    assert len(ledger) > 500
    bad = disagreements(ledger, wb)
    assert not bad, f"{len(bad)} of {len(ledger)} cells disagree, e.g. {bad[:5]}"


@pytest.mark.parametrize("kind", ["thesis-en", "thesis-cs", "exercise (typed)",
                                  "thesis exercise (typed)"])
def test_no_cell_holds_an_error_value_in_gnumeric(gnumeric_results, kind):
    _, wb = gnumeric_results[kind]
    assert error_cells(wb) == []


def test_gnumeric_reads_every_chart(workbook_kinds, tmp_path):
    # Gnumeric's reader drops a chart whose DrawingML prefixes are declared below the
    # root element (as openpyxl writes them); workbook.writing.parts declares them on the root.
    require_gnumeric()
    source = workbook_kinds["thesis-en"].path
    charts = sum(len(ws._charts) for ws in openpyxl.load_workbook(source).worksheets)  # noqa: SLF001
    native = tmp_path / "thesis.gnumeric"
    subprocess.run([find_ssconvert(), str(source), str(native)], check=True,
                   capture_output=True, timeout=120)
    with gzip.open(native) as handle:
        text = handle.read().decode("utf-8")
    assert charts == 12 and text.count("<gnm:SheetObjectGraph") == charts  # 9 + turn + 2 calibration
