"""The closed set of quantities (workbook/writing/quantities.py) and the sheet specs that name them."""

from __future__ import annotations

import io

import numpy as np
import openpyxl
import pytest

from compass.scenario import load_scenario
from tests.conftest import THESIS_TEMPLATE
from workbook.classwork.grading import (
    TOLERANCES,
    Expectation,
    grade_value,
    quantity_kind,
    tolerance_for,
)
from workbook.classwork.rebuild import expectations_from_workbook, scenario_from_parameters
from workbook.writing.build import build_workbook
from workbook.writing.quantities import QUANTITIES, TRENDLINE_DEGREE, quantity_named
from workbook.writing.reproducible import workbook_bytes
from workbook.writing.sheets.parameters import PARAMETERS
from workbook.writing.sheets.swing import TABLE

FLOOR_DEG = 1e-6
"""What a coefficient may add to the deviation curve anywhere on a swing and still be
right (the floor workbook/classwork/grading.py documents)."""

PSI_GRID_DEG = np.linspace(0.0, 360.0, 3601)
"""ψ over a whole swing, every 0.1°."""


def _basis(basis: str, index: int, n_terms: int) -> np.ndarray:
    """The function a coefficient at ``index`` multiplies, written out from the sheets'
    formulas: the trendline's ψ^k x⁶ first (eq. 6.8), the harmonic LINEST's E, D, C, B, A
    (cos 2ψ, sin 2ψ, cos ψ, sin ψ, 1), the Chebyshev LINEST's a_order … a0 with
    T_k(u) = cos(k·acos u), u = (ψ − 180)/180."""
    psi = PSI_GRID_DEG
    if basis == "psi_power":
        return psi ** (TRENDLINE_DEGREE - index)
    if basis == "harmonic":
        return [np.cos(2 * np.radians(psi)), np.sin(2 * np.radians(psi)),
                np.cos(np.radians(psi)), np.sin(np.radians(psi)), np.ones_like(psi)][index]
    k = n_terms - 1 - index
    return np.cos(k * np.arccos((psi - 180.0) / 180.0))


@pytest.fixture(scope="module")
def scenario():
    return load_scenario(THESIS_TEMPLATE)


@pytest.fixture(scope="module")
def built(scenario):
    return build_workbook(scenario)


def test_every_entry_of_every_sheet_names_a_quantity_with_a_tolerance(built, scenario):
    exercise = build_workbook(scenario, mode="exercise")
    for ledger in (built.ledger, exercise.ledger):
        assert {e.quantity for e in ledger} <= set(QUANTITIES)
    assert {q.kind for q in QUANTITIES.values()} <= set(TOLERANCES)
    with pytest.raises(ValueError, match="unknown quantity 'dk2'"):
        quantity_named("dk2")


@pytest.mark.parametrize(("stem", "quantity", "n_terms"), [
    ("coef_24", "coefficient", 7), ("harm_24", "harmonic_coefficient", 5),
    ("cheb_24", "chebyshev_coefficient", 7)])
def test_a_coefficient_floor_is_one_micro_degree_of_the_curve_on_its_basis(stem, quantity,
                                                                           n_terms):
    # Independent figure: the largest value of the basis function over ψ = 0…360°,
    # computed on a 0.1° grid, times the floor is 1e-6° for every coefficient.
    basis = quantity_named(quantity).basis
    for index in range(n_terms):
        floor = tolerance_for(stem, index, quantity).abs
        largest = float(np.max(np.abs(_basis(basis, index, n_terms))))
        assert floor * largest == pytest.approx(FLOOR_DEG, rel=1e-9), (quantity, index)


def test_harmonic_coefficients_no_longer_get_the_trendlines_floors(built):
    # A harmonic E (cos 2ψ) of 0 found as 5e-7 moves the curve by at most 5e-7°: right.
    # As a trendline x⁶ coefficient it would move it by 5e-7·360⁶ ≈ 1e9°: wrong.
    harm = next(e for e in built.ledger if e.name == "harm_24" and e.index == 0)
    assert harm.quantity == "harmonic_coefficient"
    off = 5e-7
    moved = float(np.max(np.abs(off * _basis("harmonic", 0, 5))))
    assert moved <= FLOOR_DEG
    assert grade_value(Expectation("harm_24", 0, harm.quantity, 0.0), off)[0] == "right"
    assert grade_value(Expectation("harm_24", 0, harm.quantity, 0.0), 3 * FLOOR_DEG)[0] == "wrong"
    assert grade_value(Expectation("coef_24", 0, "coefficient", 0.0), off)[0] == "wrong"


def test_a_key_of_an_older_version_is_graded_by_the_swing_spec_of_its_name():
    # Older keys wrote 'dk2' (the rebuild's column label) or 'deviation_squared'; the
    # spec of the swing sheet says dk2_N is δk², graded as an angle squared.
    for quantity in ("", "dk2", "deviation_squared"):
        assert quantity_kind("dk2_24", quantity) == "angle_squared"
    assert quantity_kind("total_error_8", "metric") == "metric"
    assert quantity_kind("unknown_name", "no such quantity") == "other"
    assert tolerance_for("coef_24", 6, "").abs == FLOOR_DEG  # x⁰: 1e-6° itself


def _saved(built_workbook) -> openpyxl.Workbook:
    data = workbook_bytes(built_workbook.workbook, cached=built_workbook.cached)
    return openpyxl.load_workbook(io.BytesIO(data), data_only=True)


def test_rebuild_names_and_grades_what_the_builder_registered(scenario, tmp_path):
    # An exercise checked without its key: the answers recomputed from its own ψ, δ
    # carry the quantity the builder gave the same cells, and the core's same values.
    solution = build_workbook(scenario)
    exercise = _saved(build_workbook(scenario, mode="exercise"))
    expectations, source = expectations_from_workbook(exercise, tmp_path / "e.xlsx")
    assert source == "core from the swing data"
    by_cell = {(e.name, e.index): e for e in solution.ledger if e.name}
    assert {x.name.rsplit("_", 1)[0] for x in expectations} >= {c.stem for c in TABLE[2:]}
    for x in expectations:
        entry = by_cell[(x.name, x.index)]
        assert x.quantity == entry.quantity, x.name
        assert x.value == pytest.approx(entry.expected, rel=1e-9, abs=1e-12), x.name


def test_the_parameters_spec_reads_back_the_scenario_it_wrote(scenario, tmp_path):
    rebuilt = scenario_from_parameters(_saved(build_workbook(scenario)), tmp_path / "s.xlsx")
    for parameter in PARAMETERS:
        assert parameter.value_in(rebuilt) == pytest.approx(parameter.value_in(scenario)), \
            parameter.name


def test_the_default_rubric_scores_every_metric_the_swing_sheet_writes():
    # The rubric lists the metric names itself (it must not import the sheet builders:
    # `compass-workbook --help` stays free of openpyxl); this keeps the two in step.
    from workbook.classwork.rubric import DEFAULT_RUBRIC
    from workbook.writing.sheets.swing import METRICS

    rule = next(r for r in DEFAULT_RUBRIC.rules if r.key == "metrics_{n}")
    assert rule.names == tuple(f"{m.stem}_{{n}}" for m in METRICS)
