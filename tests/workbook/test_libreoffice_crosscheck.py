"""LibreOffice recalculates the thesis workbook to the core's values, cell by cell.

Second engine: LibreOffice Calc (headless, forced recalculation on load) evaluates
every formula of the written file; the core (`compass.solve`) gave the ledger's
expected values, which the file also carries as cached values.  Published source: the thesis's appendix 2 and 3
(tests/reference/thesis-appendix2.csv, thesis-results.csv).
"""

from __future__ import annotations

import dataclasses

import openpyxl
import pytest

from compass.calibration import solve_calibration
from compass.scenario import load_scenario
from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT, THESIS_TEMPLATE
from tests.libreoffice import require_libreoffice
from workbook.recalc import recalculate
from workbook.writing.build import build_workbook, write_workbook
from workbook.writing.cached import saved_values
from workbook.writing.ledger import ENGINE_ABS_TOL, ENGINE_REL_TOL, values_agree
from workbook.writing.reproducible import save_workbook_reproducibly

pytestmark = pytest.mark.libreoffice

PRINTED_DECIMALS = 1e-6  # appendix 2 prints six decimals
PRINTED_SIGNIFICANT = 1e-7  # appendix 3 and the summary print 10–15 significant digits
ERROR_VALUES = ("#DIV/0!", "#N/A", "#NAME?", "#NULL!", "#NUM!", "#REF!", "#VALUE!")
CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
CHANGED_B = -3.0  # a student changes dev_B from the thesis's −4

APPENDIX2 = {  # appendix-2 column → defined name stem
    "psi_deg": "psi", "delta_deg": "delta", "K_deg": "K", "y_deg": "y", "L_deg": "L",
    "delta_k_deg": "dk", "delta_k_sq": "dk2",
}
SUMMARY = {"total_error_deg2": "total_error_24", "variance": "variance_24",
           "std_dev": "std_dev_24", "efficiency_percent": "efficiency_24"}


def _named_values(wb, name: str) -> list:
    sheet, ref = wb.defined_names[name].attr_text.split("!")
    cells = wb[sheet.strip("'")][ref.replace("$", "")]
    if not isinstance(cells, tuple):
        return [cells.value]
    return [c.value for row in cells for c in row]


def _disagreements(ledger, wb) -> list[str]:
    bad = []
    for entry in ledger:
        found = wb[entry.sheet][entry.cell].value
        if not values_agree(found, entry.expected, ENGINE_REL_TOL, ENGINE_ABS_TOL):
            bad.append(f"{entry.sheet}!{entry.cell} {entry.formula}: {found!r} != {entry.expected!r}")
    return bad


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(THESIS_TEMPLATE)


@pytest.fixture(scope="module")
def recalculated(scenario, tmp_path_factory):
    require_libreoffice()
    folder = tmp_path_factory.mktemp("crosscheck")
    built = build_workbook(scenario)
    path = write_workbook(built, folder / "thesis.xlsx")
    out = recalculate(path, folder / "thesis-recalculated.xlsx")
    return built, path, openpyxl.load_workbook(out, data_only=True)


def test_every_ledger_cell_agrees_with_the_core(recalculated):
    built, _, wb = recalculated
    assert len(built.ledger) > 500
    bad = _disagreements(built.ledger, wb)
    assert not bad, f"{len(bad)} cells disagree, e.g. {bad[:5]}"


def test_every_cached_value_is_what_libreoffice_computes(recalculated):
    # LibreOffice recalculates every formula on load (the profile of workbook.recalc
    # never trusts a cache), so its values are its own; the cache must match them.
    built, path, engine = recalculated
    formulas = openpyxl.load_workbook(path)
    cached = saved_values(formulas, openpyxl.load_workbook(path, data_only=True))
    ledger_cells = {(e.sheet, e.cell) for e in built.ledger}
    compared, bad = 0, []
    for sheet, cells in cached.items():
        for ref, value in cells.items():
            found = engine[sheet][ref].value
            compared += 1
            if not values_agree(found, value, ENGINE_REL_TOL, ENGINE_ABS_TOL):
                bad.append(f"{sheet}!{ref}: cached {value!r}, LibreOffice {found!r}")
    # Every formula cell, once: the ledger's and the turn's inclination (=inclination).
    assert compared == len(ledger_cells) + 1 == len(built.ledger) + 1
    assert cached["Turn error"]["B7"] == engine["Turn error"]["B7"].value == 63
    assert not bad, f"{len(bad)} cached values differ, e.g. {bad[:5]}"


def test_no_cell_holds_an_error_value(recalculated):
    _, _, wb = recalculated
    errors = [f"{ws.title}!{c.coordinate}={c.value}" for ws in wb.worksheets
              for row in ws.iter_rows() for c in row
              if c.data_type == "e" or (isinstance(c.value, str) and c.value in ERROR_VALUES)]
    assert not errors, errors[:5]


@pytest.mark.parametrize("column", APPENDIX2)
def test_swing_24_reproduces_appendix_2(recalculated, appendix2, column):
    _, _, wb = recalculated
    values = _named_values(wb, f"{APPENDIX2[column]}_24")
    assert values == pytest.approx(appendix2[column], abs=PRINTED_DECIMALS, rel=0)


def test_swing_24_reproduces_the_appendix_3_trendline(recalculated, published):
    _, _, wb = recalculated
    expected = [published[f"trendline_x{k}"] for k in range(6, -1, -1)]
    assert _named_values(wb, "coef_24") == pytest.approx(expected, rel=PRINTED_SIGNIFICANT)


@pytest.mark.parametrize("quantity", SUMMARY)
def test_swing_24_reproduces_the_appendix_2_summary(recalculated, published, quantity):
    _, _, wb = recalculated
    assert _named_values(wb, SUMMARY[quantity]) == pytest.approx(
        [published[quantity]], rel=PRINTED_SIGNIFICANT)


def test_changing_dev_b_in_the_file_makes_the_workbook_follow(recalculated, scenario, tmp_path):
    built, path, before = recalculated
    wb = openpyxl.load_workbook(path)
    sheet, ref = wb.defined_names["dev_B"].attr_text.split("!")
    wb[sheet.strip("'")][ref.replace("$", "")].value = CHANGED_B
    edited = tmp_path / "edited.xlsx"
    wb.save(edited)
    after = openpyxl.load_workbook(recalculate(edited, tmp_path / "edited-r.xlsx"), data_only=True)

    changed = dataclasses.replace(
        scenario, coefficients=dataclasses.replace(scenario.coefficients, B=CHANGED_B))
    expected = build_workbook(changed)
    bad = _disagreements(expected.ledger, after)
    assert not bad, f"{len(bad)} cells disagree with the changed scenario, e.g. {bad[:5]}"
    # And the change is visible: δ, K and the metrics moved.
    for name in ("delta_24", "K_24", "total_error_24", "efficiency_24", "coef_12"):
        assert _named_values(after, name) != _named_values(before, name)


def test_the_turn_sheet_recalculates_equal_to_the_core(recalculated, scenario):
    # compass.turn is checked against an independent rotation in tests/compass/test_turn.py;
    # here LibreOffice evaluates the sheet's own formulas to the same numbers.
    from compass.turn import turn_reading
    from workbook.writing.sheets.turn import TURN_BANK_DEG, TURN_HEADING_DEG

    built, _, wb = recalculated
    entries = [e for e in built.ledger if e.sheet == "Turn error"]
    assert len(entries) == 13 + 25 * 2  # the worked example and the table
    assert not _disagreements(entries, wb)
    expected = turn_reading(TURN_BANK_DEG, TURN_HEADING_DEG, scenario.field.inclination_deg)
    assert _named_values(wb, "turn_reading")[0] == pytest.approx(expected.reading_deg,
                                                                 abs=PRINTED_DECIMALS)
    errors = _named_values(wb, "turn_table_error")
    assert len(errors) == 25 and max(abs(e) for e in errors) > 40  # the error is large


def test_the_printed_inclination_stands_beside_the_model_for_2008(recalculated):
    # IGRF-14 at Brno on 6 June 2008 (tests/compass/test_igrf.py): 65.3°; the thesis 63°.
    _, _, wb = recalculated
    assert _named_values(wb, "inclination")[0] == 63.0
    assert _named_values(wb, "inclination_model")[0] == pytest.approx(65.3, abs=0.1)
    assert _named_values(wb, "inclination_error")[0] == pytest.approx(63.0 - 65.3, abs=0.1)


def _sheet_disagreements(ledger, wb, title: str) -> tuple[int, list[str]]:
    entries = [e for e in ledger if e.sheet == title]
    return len(entries), _disagreements(entries, wb)


def test_the_3d_calibration_sheet_equals_the_core(recalculated, scenario):
    """Every cell of the ellipsoid fit (LINEST, MINVERSE, MDETERM, the Denman–Beavers
    steps, the corrected samples, the grid comparison) as LibreOffice computes it, and
    the recovered calibration read by name against `compass.calibration`'s."""
    built, _, wb = recalculated
    count, bad = _sheet_disagreements(built.ledger, wb, "3-D calibration")
    assert count > 600
    assert not bad, f"{len(bad)} cells disagree, e.g. {bad[:5]}"
    cal = solve_calibration(scenario).calibration
    found = {"cal_V": cal.offset, "cal_Winv": cal.soft_iron_inverse.ravel(),
             "cal_B": [cal.field_strength], "cal_fit_error": [cal.fit_error_percent]}
    for name, expected in found.items():
        assert _named_values(wb, name) == pytest.approx(list(expected), rel=ENGINE_REL_TOL,
                                                        abs=ENGINE_ABS_TOL), name


def test_a_students_calibration_sheet_equals_the_core(tmp_path):
    """A class variant has its own iron and noise (the class template's ranges); its
    calibration sheet recalculates to its own core values."""
    require_libreoffice()
    variant = draw_variant(load_class_template(CLASS_TEMPLATE), 11, "student-3")
    built = build_workbook(variant.scenario)
    path = write_workbook(built, tmp_path / "variant.xlsx")
    wb = openpyxl.load_workbook(recalculate(path, tmp_path / "variant-r.xlsx"), data_only=True)
    count, bad = _sheet_disagreements(built.ledger, wb, "3-D calibration")
    assert count > 600
    assert not bad, f"{len(bad)} cells disagree, e.g. {bad[:5]}"


def test_libreoffice_never_trusts_the_cache(recalculated, tmp_path):
    # The same workbook with every cached value poisoned: LibreOffice still gives the core's.
    built, _, _ = recalculated
    poisoned = {sheet: dict.fromkeys(cells, -999.0) for sheet, cells in built.cached.items()}
    path = save_workbook_reproducibly(built.workbook, tmp_path / "poisoned.xlsx",
                                      cached=poisoned)
    assert openpyxl.load_workbook(path, data_only=True)["Swing 24"]["B5"].value == -999.0
    engine = openpyxl.load_workbook(recalculate(path, tmp_path / "poisoned-r.xlsx"),
                                    data_only=True)
    bad = _disagreements(built.ledger, engine)
    assert not bad, f"{len(bad)} cells kept the poisoned cache, e.g. {bad[:5]}"
