"""The workbook as written: every computed cell a formula, the ledger complete, the
exercise mode empty where the student answers, identity readable back.

Expected values come from the core (`compass.solve`); these tests need no LibreOffice.
"""

from __future__ import annotations

import openpyxl
import pytest
from openpyxl.utils.cell import range_boundaries
from openpyxl.worksheet.formula import ArrayFormula

from compass.scenario import load_scenario
from tests.conftest import THESIS_TEMPLATE
from workbook.errors import OutputExistsError, WorkbookError
from workbook.writing.build import SHEETS, BuiltWorkbook, build_workbook, with_sheet, write_workbook
from workbook.writing.i18n import LABELS
from workbook.writing.styles import ANSWER

WRITTEN_FLOAT_REL_TOL = 1e-15
"""openpyxl writes numbers with 16 significant digits (not the 17 of a round trip)."""

IDENTITY = {"student_id": "s-042", "student_name": "=HYPERLINK(\"x\")Žluťoučký kůň",
            "variant_id": "v-7f3a", "class_seed": "2026"}


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(THESIS_TEMPLATE)


@pytest.fixture(scope="module")
def written(scenario, tmp_path_factory):
    built = build_workbook(scenario)
    path = write_workbook(built, tmp_path_factory.mktemp("build") / "thesis.xlsx")
    return built, openpyxl.load_workbook(path)


@pytest.fixture(scope="module")
def exercise(scenario, tmp_path_factory):
    built = build_workbook(scenario, mode="exercise", identity=IDENTITY)
    path = write_workbook(built, tmp_path_factory.mktemp("exercise") / "exercise.xlsx")
    return built, openpyxl.load_workbook(path)


def _array_members(wb) -> set[tuple[str, str]]:
    """Every cell covered by a legacy array formula, as (sheet, address)."""
    members = set()
    for ws in wb.worksheets:
        for row in ws.iter_rows():
            for cell in row:
                if isinstance(cell.value, ArrayFormula):
                    min_col, min_row, max_col, max_row = range_boundaries(cell.value.ref)
                    for r in range(min_row, max_row + 1):
                        for c in range(min_col, max_col + 1):
                            members.add((ws.title, ws.cell(r, c).coordinate))
    return members


def test_every_ledger_cell_is_a_formula_in_the_written_file(written):
    built, wb = written
    arrays = _array_members(wb)
    not_formulas = []
    for entry in built.ledger:
        value = wb[entry.sheet][entry.cell].value
        is_formula = (isinstance(value, str) and value.startswith("=")) or isinstance(
            value, ArrayFormula) or (entry.sheet, entry.cell) in arrays
        if not is_formula:
            not_formulas.append(f"{entry.sheet}!{entry.cell}")
    assert not not_formulas, not_formulas[:10]


def test_ledger_covers_the_swing_columns_and_metrics(written, scenario):
    built, _ = written
    names = set(built.ledger.names())
    for n in scenario.swing.headings:
        rows = n + 1  # 0° … 360° inclusive (appendix 2: the 24-point table has 25 rows)
        for stem in ("delta", "K", "y", "L", "dk", "dk2"):
            assert len(built.ledger.named(f"{stem}_{n}")) == rows
        assert [e.index for e in built.ledger.named(f"coef_{n}")] == list(range(7))
        for stem in ("total_error", "variance", "std_dev", "efficiency"):
            assert f"{stem}_{n}" in names


def test_expected_values_are_the_cores(written):
    # The ledger's expected values are the core's (compass.solve), cell by cell.
    built, _ = written
    comp = built.results.swings[24].compensation
    assert [e.expected for e in built.ledger.named("dk_24")] == list(comp.table.dk)
    assert [e.expected for e in built.ledger.named("coef_24")] == list(comp.coefficients_x6_first())
    assert built.ledger.named("efficiency_24")[0].expected == comp.thesis.efficiency


def test_linest_is_a_legacy_array_formula_on_raw_degrees(written):
    _, wb = written
    ws = wb["Swing 24"]
    anchors = [c.value for row in ws.iter_rows() for c in row if isinstance(c.value, ArrayFormula)]
    texts = [a.text for a in anchors]
    assert "=TRANSPOSE(LINEST(delta_24,psi_24^{1,2,3,4,5,6}))" in texts
    four = [c.value.text for row in wb["Swing 4"].iter_rows() for c in row
            if isinstance(c.value, ArrayFormula)]
    assert "=TRANSPOSE(LINEST(delta_4,psi_4^{1,2,3,4}))" in four


def test_delta_formula_reads_the_parameters(written):
    _, wb = written
    formula = wb["Swing 24"]["B6"].value
    for name in ("dev_A", "dev_B", "dev_C", "dev_D", "dev_E", "dev_F", "dev_G", "pi_used"):
        assert name in formula


def test_four_heading_sheet_says_the_fit_is_not_determined(written):
    _, wb = written
    texts = [c.value for row in wb["Swing 4"].iter_rows() for c in row if isinstance(c.value, str)]
    assert any("not determined" in t and "Order 4" in t for t in texts)


def test_written_names_point_where_the_build_says(written):
    built, wb = written
    for name, ref in built.names.items():
        assert wb.defined_names[name].attr_text == ref


def test_exercise_leaves_answers_empty_keeps_names_and_data(exercise):
    built, wb = exercise
    answers = built.ledger.answers()
    assert answers
    for entry in answers:
        cell = wb[entry.sheet][entry.cell]
        assert cell.value is None, f"{entry.sheet}!{entry.cell}"
        assert cell.style == ANSWER
    for name in ("K_24", "coef_24", "efficiency_24", "dk_4", "pitch", "A_matrix"):
        assert name in wb.defined_names
    # The measured swing is given as plain numbers, equal to the core's δ.
    delta = built.ledger.named("delta_24")
    assert [wb["Swing 24"][e.cell].value for e in delta] == pytest.approx(
        [e.expected for e in delta], rel=WRITTEN_FLOAT_REL_TOL)
    # A..G are not revealed.
    params = wb["Parameters"]
    dev_b = wb.defined_names["dev_B"].attr_text.split("!")[1].replace("$", "")
    assert params[dev_b].value is None


def test_exercise_instructions_on_the_first_sheet(exercise):
    _, wb = exercise
    first = wb.worksheets[0]
    texts = " ".join(str(c.value) for row in first.iter_rows() for c in row if c.value)
    assert "orange" in texts and "fill in" in texts


def test_identity_as_document_properties_and_named_text_cells(exercise):
    _, wb = exercise
    props = {p.name: p.value for p in wb.custom_doc_props.props}
    assert props == IDENTITY
    for key, value in IDENTITY.items():
        sheet, ref = wb.defined_names[key].attr_text.split("!")
        cell = wb[sheet.strip("'")][ref.replace("$", "")]
        assert cell.value == value and cell.data_type == "s"  # a name starting '=' stays text
        assert sheet.strip("'") == wb.worksheets[0].title


def test_identity_key_must_be_a_name(scenario):
    with pytest.raises(WorkbookError, match="defined name"):
        build_workbook(scenario, identity={"student id": "1"})


def test_bad_language_and_mode_are_refused(scenario):
    with pytest.raises(WorkbookError, match="language"):
        build_workbook(scenario, lang="de")
    with pytest.raises(WorkbookError, match="mode"):
        build_workbook(scenario, mode="answers")


def test_czech_labels(scenario):
    built = build_workbook(scenario, lang="cs")
    assert "Kompenzace 24" in built.workbook.sheetnames
    assert built.workbook["Parametry"]["A1"].value.startswith("Parametry")


def test_every_label_has_both_languages():
    missing = [key for key, (en, cs) in LABELS.items() if not en.strip() or not cs.strip()]
    assert not missing


def test_write_refuses_to_overwrite(scenario, tmp_path):
    built = build_workbook(scenario)
    path = write_workbook(built, tmp_path / "a.xlsx")
    before = path.read_bytes()
    with pytest.raises(OutputExistsError):
        write_workbook(built, path)
    assert path.read_bytes() == before
    write_workbook(built, path, force=True)


def test_same_scenario_gives_identical_bytes(scenario, tmp_path):
    one = write_workbook(build_workbook(scenario), tmp_path / "one.xlsx")
    two = write_workbook(build_workbook(scenario), tmp_path / "two.xlsx")
    assert one.read_bytes() == two.read_bytes()


def test_sheet_registry_takes_a_new_sheet_in_one_line(scenario):
    def build_extra(ctx):
        sheet = ctx.new_sheet("extra", "Extra")
        sheet.formula("A1", "=efficiency_24", ctx.results.swings[24].compensation.thesis.efficiency,
                      quantity="efficiency", role="computed")

    sheets = with_sheet(build_extra)
    built: BuiltWorkbook = build_workbook(scenario, sheets=sheets)
    assert built.workbook.sheetnames[-1] == "Extra"
    assert built.ledger.at("Extra", "A1").formula == "=efficiency_24"
    assert build_extra not in SHEETS and sheets[:-1] == SHEETS  # the registry is untouched
    assert with_sheet(build_extra, sheets=sheets) == sheets  # already there: unchanged


def test_a_place_and_date_template_says_where_the_field_came_from(tmp_path):
    # The field of such a template comes from compass.geomag (WMM; its official test
    # values are checked in tests/compass/test_geomag.py); the sheet must say so.
    from compass.scenario import parse_scenario

    scenario = parse_scenario({"scenario": {"name": "brno"},
                               "field": {"latitude_deg": 49.2, "longitude_deg": 16.6,
                                         "date": "2026-12-12"}})
    built = build_workbook(scenario)
    texts = [c.value for row in built.workbook["Parameters"].iter_rows() for c in row
             if isinstance(c.value, str)]
    note = next(t for t in texts if "geomagnetic model" in t)
    assert scenario.field.model in note and "49.2000°" in note and "2026-12-12" in note


def test_a_cell_has_one_role_and_a_quantity_of_the_closed_set(scenario):
    from workbook.writing.layout import BuildContext, Sheet
    from workbook.writing.ledger import Ledger
    from workbook.writing.styles import register_styles

    wb = openpyxl.Workbook()
    register_styles(wb)
    ctx = BuildContext(wb, Ledger(), None, mode="exercise")
    sheet = Sheet(ctx, wb.active)
    with pytest.raises(ValueError, match="role 'both' is none of answer, given, computed"):
        sheet.formula("A1", "=1", 1.0, quantity="deviation", role="both")
    with pytest.raises(ValueError, match="unknown quantity 'residual_squared'"):
        sheet.formula("A1", "=1", 1.0, quantity="residual_squared")
    with pytest.raises(ValueError, match="an array formula is an answer or computed"):
        sheet.array("C1:C2", "={1;2}", [1.0, 2.0], quantity="deviation", role="given")
    assert len(ctx.ledger) == 0  # a refused cell leaves no entry behind
    given = sheet.formula("A2", "=1", 1.5, quantity="deviation", name="d", role="given")
    answer = sheet.formula("A3", "=A2*2", 3.0, quantity="deviation", role="answer")
    computed = sheet.formula("A4", "=A2", 1.5, quantity="deviation", role="computed")
    # in an exercise: the given cell holds its value, the answer is empty, the check
    # keeps its formula; only the answer is one in the ledger, only the given is declared
    assert [wb.active[r].value for r in ("A2", "A3", "A4")] == [1.5, None, "=A2"]
    assert (given.answer, answer.answer, computed.answer) == (False, True, False)
    assert ctx.ledger.given_names == ("d",)
