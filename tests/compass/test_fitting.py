"""The fitting engine: every basis through one shared test, and the solver comparison."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

from compass.compensation import compensate
from compass.deviation import swing_headings_deg
from compass.errors import IllConditionedWarning, NonFiniteInputError, UnderdeterminedFitError
from compass.fitting import (
    ILL_CONDITIONED,
    ChebyshevBasis,
    HarmonicBasis,
    PolynomialBasis,
    compare_polynomial_solvers,
    fit,
    fit_normal_equations,
    normal_equations_condition,
    normal_equations_matrix,
)

EXACT = 1e-9  # a basis fitted to a curve it contains recovers it to rounding

BASES = [
    PolynomialBasis(3),
    HarmonicBasis(2),
    HarmonicBasis(3, pi=3.14),
    ChebyshevBasis(4),
]


@pytest.mark.parametrize("basis", BASES, ids=lambda b: b.describe())
def test_every_basis_recovers_its_own_coefficients(basis):
    x = np.linspace(0, 345, 24)
    rng = np.random.default_rng(7)
    true = rng.normal(size=basis.n_terms) / basis.column_scales(x)
    y = basis.evaluate(true, x)
    result = fit(basis, x, y)
    np.testing.assert_allclose(result.coefficients, true, rtol=EXACT)
    assert result.rank == basis.n_terms
    assert len(result.named()) == basis.n_terms
    assert result.max_abs_residual < EXACT


@pytest.mark.parametrize("basis", BASES, ids=lambda b: b.describe())
def test_every_basis_refuses_too_few_points(basis):
    x = np.linspace(0, 300, basis.n_terms - 1)
    with pytest.raises(UnderdeterminedFitError, match="lower the order"):
        fit(basis, x, np.ones_like(x))


def test_harmonic_names_follow_eq_5_4():
    assert HarmonicBasis(3).names == ("A", "B", "C", "D", "E", "F", "G")


def test_harmonic_basis_sees_0_and_360_as_one_heading():
    # 0°, 90°, 180°, 270°, 360° are four distinct headings: order 2 (5 terms) is not determined.
    x = np.linspace(0, 360, 5)
    with pytest.raises(UnderdeterminedFitError):
        fit(HarmonicBasis(2), x, np.ones_like(x))


def test_nan_is_refused():
    with pytest.raises(NonFiniteInputError):
        fit(PolynomialBasis(1), [0, 1, math.nan], [1, 2, 3])


def test_normal_equations_matrix_is_eq_6_4():
    # eq. 6.4: M[j][l] = Σ x_i^(j+l); for x = 1, 2, 3 and k = 1: [[3, 6], [6, 14]].
    np.testing.assert_array_equal(normal_equations_matrix([1, 2, 3], 1), [[3, 6], [6, 14]])


def test_normal_equations_agree_on_a_well_posed_line():
    # y = 2 + 3x exactly: both solvers give (2, 3).
    result = fit_normal_equations([0, 1, 2, 3], [2, 5, 8, 11], 1)
    np.testing.assert_allclose(result.coefficients, [2, 3], atol=1e-12)


def test_normal_equations_of_the_thesis_are_ill_conditioned(appendix2):
    # docs/errata.md (eq. 6.4): the normal equations in raw degrees have a condition number near 1e29.
    comparison = compare_polynomial_solvers(appendix2["psi_deg"], appendix2["delta_deg"], 6)
    assert 1e28 < comparison.normal.condition_number < 1e31
    assert comparison.normal.ill_conditioned and not comparison.stable.ill_conditioned
    assert comparison.stable.condition_number < 1e6  # column scaling tames it
    # Despite that, the curves agree well below the printed precision here.
    assert comparison.max_curve_difference < 1e-6


SWING_25 = np.arange(0.0, 361.0, 15.0)  # appendix 2's headings, 0°…360°


def test_an_ill_conditioned_fit_warns_at_the_callers_line_and_is_still_returned():
    # Order 14 through the 25 headings: the column-scaled Vandermonde matrix has condition
    # number ~3.6e10 (numpy's SVD, computed here independently of `fit`).
    x = SWING_25
    scaled = np.vander(x / 360.0, 15, increasing=True)
    singular = np.linalg.svd(scaled, compute_uv=False)
    assert singular[0] / singular[-1] > ILL_CONDITIONED
    with pytest.warns(IllConditionedWarning, match="condition number") as caught:
        result = fit(PolynomialBasis(14), x, np.sin(np.radians(x)))
    assert caught[0].filename == __file__  # stacklevel=2: the line that called fit
    assert result.ill_conditioned
    assert result.condition_number == pytest.approx(singular[0] / singular[-1], rel=1e-6)


@pytest.mark.parametrize("basis", [PolynomialBasis(6), PolynomialBasis(12), HarmonicBasis(3),
                                   ChebyshevBasis(12)])
def test_well_conditioned_fits_do_not_warn(basis):
    # The workbook's order-6 trendline (scaled cond ~2e4) up to order 12 (~8e8): no warning.
    with warnings.catch_warnings():
        warnings.simplefilter("error", IllConditionedWarning)
        result = fit(basis, SWING_25, np.sin(np.radians(SWING_25)))
    assert not result.ill_conditioned


def test_the_normal_equations_of_eq_6_4_are_reported_not_warned_about(appendix2):
    # The thesis's own method, solved only to be compared: its cond ~5e29 is the finding.
    with warnings.catch_warnings():
        warnings.simplefilter("error", IllConditionedWarning)
        normal = fit_normal_equations(appendix2["psi_deg"], appendix2["delta_deg"], 6)
    assert normal.ill_conditioned


@pytest.mark.parametrize("n_headings", [4, 8, 12, 24])
def test_the_condition_number_of_eq_6_4_is_that_of_its_matrix(n_headings):
    # numpy's cond of the power-sum matrix, computed here; the compensation reports the same
    # number whether or not its normal-equation fit has been solved.
    psi = swing_headings_deg(n_headings)
    order = min(6, n_headings)
    expected = float(np.linalg.cond(normal_equations_matrix(psi, order)))
    assert normal_equations_condition(psi, order) == expected
    comp = compensate(psi, np.sin(np.radians(psi)), 6, reduce_order=True)
    assert comp.normal_condition_number == expected
    assert comp.solvers.normal.condition_number == expected
    assert comp.solvers.stable.coefficients.tolist() == comp.fit.coefficients.tolist()
