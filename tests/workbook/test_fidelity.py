"""What a reader sees without recalculating, and what the OOXML standard says.

Cached values: every formula cell of every workbook kind carries a value in ``<v>``
(Excel's Protected View, pandas and openpyxl ``data_only=True`` show it without
calculating), and that value is the core's (the ledger); an exercise's answer cells stay
empty.  The cache is compared with LibreOffice in test_libreoffice_crosscheck.py.

Schema: every XML part validates against ISO/IEC 29500-4:2016 transitional and ECMA-376
Part 2 (tests/schemas/, lxml), with no error at all.
"""

from __future__ import annotations

import zipfile

import openpyxl
import pytest
from lxml import etree
from openpyxl.utils.cell import range_boundaries

from tests.ooxml import part_errors, xml_parts
from workbook.writing.cached import saved_values

pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")
KINDS = ("thesis-en", "thesis-cs", "exercise", "answer-key")
MAIN = "{http://schemas.openxmlformats.org/spreadsheetml/2006/main}"


def formula_cells_without_value(path) -> list[str]:
    """Read from the raw sheet XML: formula cells, and cells of an array formula's range,
    whose ``<v>`` is missing or empty."""
    missing = []
    with zipfile.ZipFile(path) as archive:
        for name in archive.namelist():
            if not name.startswith("xl/worksheets/sheet"):
                continue
            root = etree.fromstring(archive.read(name))
            cells = {c.get("r"): c for c in root.iter(f"{MAIN}c")}
            needed = set()
            for ref, cell in cells.items():
                formula = cell.find(f"{MAIN}f")
                if formula is None:
                    continue
                needed.add(ref)
                if formula.get("t") == "array":
                    low_col, low_row, high_col, high_row = range_boundaries(formula.get("ref"))
                    needed.update(f"{openpyxl.utils.get_column_letter(c)}{r}"
                                  for r in range(low_row, high_row + 1)
                                  for c in range(low_col, high_col + 1))
            for ref in needed:
                value = cells[ref].find(f"{MAIN}v") if ref in cells else None
                if value is None or not (value.text or "").strip():
                    missing.append(f"{name}:{ref}")
    return missing


@pytest.mark.parametrize("kind", KINDS)
def test_every_formula_cell_has_a_cached_value(workbook_kinds, kind):
    assert formula_cells_without_value(workbook_kinds[kind].path) == []


@pytest.mark.parametrize("kind", ("thesis-en", "thesis-cs", "exercise"))
def test_the_cached_values_are_the_core_values_and_answers_stay_empty(workbook_kinds, kind):
    written = workbook_kinds[kind]
    values = openpyxl.load_workbook(written.path, data_only=True)
    formulas = openpyxl.load_workbook(written.path)
    cached = saved_values(formulas, values)
    exercise = written.built.mode == "exercise"
    checked = 0
    for entry in written.built.ledger:
        found = values[entry.sheet][entry.cell].value
        if exercise and entry.answer:
            assert found is None and formulas[entry.sheet][entry.cell].value is None, entry
            continue
        if exercise and entry.cell not in cached.get(entry.sheet, {}):
            continue  # the measured swing, written as plain numbers in an exercise
        # The number written is the core's double itself (shortest repr round-trips).
        assert found == entry.expected and type(found) in (float, int), (entry, found)
        checked += 1
    # The one formula outside the ledger: the turn's inclination, =inclination (the thesis's
    # 63°, eq. 2.1) or in an exercise =inclination_level, an answer still empty (0).
    ledger_cells = {(e.sheet, e.cell) for e in written.built.ledger}
    plain = {(s, ref) for s, cells in cached.items() for ref in cells if (s, ref) not in ledger_cells}
    turn, ref = written.built.names["turn_inclination"].replace("$", "").split("!")
    assert plain == {(turn.strip("'"), ref)}
    assert values[turn.strip("'")][ref].value == (0 if exercise else 63)
    assert checked == sum(len(cells) for cells in cached.values()) - len(plain)
    assert checked > (30 if exercise else 700)


@pytest.mark.parametrize("kind", KINDS)
def test_every_xml_part_validates_against_the_schemas(workbook_kinds, kind):
    path = workbook_kinds[kind].path
    parts = xml_parts(path)
    assert "[Content_Types].xml" in parts and "xl/workbook.xml" in parts
    if kind != "answer-key":
        assert any(p.startswith("xl/charts/") for p in parts)
    errors = part_errors(path)
    assert errors == {}, {part: found[:3] for part, found in errors.items()}


def test_an_annotated_copy_validates_and_keeps_the_saved_values(annotated_copy):
    parts = xml_parts(annotated_copy)
    assert any(p.startswith("xl/comments") for p in parts)
    errors = part_errors(annotated_copy)
    assert errors == {}, {part: found[:3] for part, found in errors.items()}
    assert formula_cells_without_value(annotated_copy) == []
