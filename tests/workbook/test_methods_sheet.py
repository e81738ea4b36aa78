"""The Methods sheet (workbook.writing.sheets.methods): formulas, ledger, LibreOffice cross-check.

The second engine is LibreOffice: it recalculates every formula of the sheet (the grid
RMS and max are single-cell array formulas that make the 1° grid inside themselves) and
each result is compared with the core's `compass.evaluation.compare_methods`.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import openpyxl
import pytest
from openpyxl import Workbook
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula

from compass.evaluation import compare_methods
from compass.scenario import load_scenario
from compass.solve import solve
from tests.conftest import THESIS_TEMPLATE
from workbook.errors import WorkbookError
from workbook.recalc import recalculate
from workbook.writing.build import SHEETS, build_workbook, with_sheet, write_workbook
from workbook.writing.i18n import label
from workbook.writing.layout import BuildContext
from workbook.writing.ledger import Ledger, values_agree
from workbook.writing.sheets.comparison import build_comparison
from workbook.writing.sheets.methods import GRID_INDEX, SHEET_TITLE, build_methods

HEADINGS = (24, 12, 8, 4)
LIVE = ("harmonic", "chebyshev")
STATS = ("grid_rms", "grid_max", "fitted_rms")
MAX_ROWS = 80
"""The sheet is a summary, a coefficient block and a 30° table: no materialised grid."""


@pytest.fixture(scope="module")
def built():
    return build_workbook(load_scenario(THESIS_TEMPLATE))


def _entries(built):
    return [e for e in built.ledger if e.sheet == SHEET_TITLE]


def test_sheet_is_registered_after_the_comparison():
    assert SHEETS.index(build_methods) == SHEETS.index(build_comparison) + 1
    assert with_sheet(build_methods, after=build_comparison) == SHEETS


def test_harmonic_fit_is_linest_on_sin_cos_columns(built):
    entries = built.ledger.named("harm_24")
    assert len(entries) == 5
    assert "LINEST(delta_24,SIN({1,1,2,2}*psi_24*pi_used/180+{0,1,0,1}*PI()/2)" in entries[0].formula
    # LINEST order E, D, C, B, A; the thesis's A = 1, B = −4, C = 2, D = 1, E = 0.5.
    assert [e.expected for e in entries] == pytest.approx([0.5, 1.0, 2.0, -4.0, 1.0], abs=1e-12)
    assert len(built.ledger.named("harm_4")) == 3  # order 1 at 4 headings


def test_shorter_fits_share_the_rows_of_their_labels(built):
    # harm_4 is C, B, A and cheb_4 is a4 … a0: bottom-aligned, so A (a0) is on one row.
    for short, full in (("harm_4", "harm_24"), ("cheb_4", "cheb_24")):
        assert range_boundaries(built.names[short].split("!")[1])[3] == \
            range_boundaries(built.names[full].split("!")[1])[3]


def test_results_carry_the_comparison_the_sheet_reads(built):
    # An independent call of the core gives the same numbers as solve()'s Results.methods.
    comparison = compare_methods(load_scenario(THESIS_TEMPLATE))
    assert built.results.methods is not None
    for n in HEADINGS:
        for method in LIVE:
            for stat in STATS:
                [entry] = built.ledger.named(f"{stat}_{method}_{n}")
                assert entry.expected == getattr(comparison.score(method, n), stat)
                assert entry.expected == getattr(built.results.methods.score(method, n), stat)
    # The swings the sheet fits are the solve() swings.
    for n, result in built.results.swings.items():
        delta = [e.expected for e in built.ledger.named(f"delta_{n}")]
        assert np.allclose(delta, result.swing.delta_deg)


def test_results_without_the_comparison_are_refused():
    results = dataclasses.replace(solve(load_scenario(THESIS_TEMPLATE)), methods=None)
    with pytest.raises(WorkbookError, match="compass.solve.solve"):
        build_methods(BuildContext(Workbook(), Ledger(), results))


def test_grid_statistics_are_single_cell_array_formulas_over_the_grid(built):
    ws = built.workbook[SHEET_TITLE]
    for n in HEADINGS:
        for method in LIVE:
            for stat in ("grid_rms", "grid_max"):
                [entry] = built.ledger.named(f"{stat}_{method}_{n}")
                value = ws[entry.cell].value
                assert isinstance(value, ArrayFormula) and value.ref == entry.cell
                assert GRID_INDEX in entry.formula and "dev_B" in entry.formula


def test_no_grid_is_stored_and_the_print_has_no_titles(built):
    ws = built.workbook[SHEET_TITLE]
    assert ws.max_row < MAX_ROWS
    assert ws.print_title_rows is None
    assert ws.page_setup.orientation == "landscape"
    assert len(ws.row_breaks.brk) == 1  # page 1: summary and coefficients; page 2: the table


def test_every_methods_formula_is_registered(built):
    ws = built.workbook[SHEET_TITLE]
    registered = {e.cell for e in _entries(built)}
    formulas = 0
    for row in ws.iter_rows():
        for cell in row:
            value = cell.value
            text = value.text if hasattr(value, "text") else value
            if isinstance(text, str) and text.startswith("="):
                formulas += 1
                assert cell.coordinate in registered, cell.coordinate
    assert formulas > 0


def test_czech_labels():
    cs = build_workbook(load_scenario(THESIS_TEMPLATE), lang="cs")
    ws = cs.workbook[label("sheet.methods", "cs")]
    assert ws.title == "Metody"
    assert ws["A1"].value == label("methods.title", "cs")
    assert ws["A5"].value == label("methods.method.harmonic", "cs")
    assert ws["C4"].value == "24bodová kompenzace"  # as the Comparison sheet heads it


def test_libreoffice_recalculates_the_methods_sheet_to_the_core(libreoffice, built, tmp_path):
    source = write_workbook(built, tmp_path / "thesis.xlsx")
    saved = recalculate(source, tmp_path / "saved.xlsx")
    ws = openpyxl.load_workbook(saved, data_only=True)[SHEET_TITLE]
    entries = _entries(built)
    wrong = [(e.cell, ws[e.cell].value, e.expected) for e in entries
             if not values_agree(ws[e.cell].value, e.expected)]
    assert not wrong, wrong[:10]
    # 3 stats × 2 live methods × 4 swings, 5+5+5+3 harmonic and 7+7+7+5 Chebyshev
    # coefficients, the 30° table: 12 true values and 12 × 8 errors.
    assert len(entries) == 24 + 18 + 26 + 12 + 96
