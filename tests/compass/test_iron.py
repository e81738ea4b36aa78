"""The 3-D iron model and the coefficients it produces (compass.iron)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass.attitude import accelerations
from compass.errors import InputError
from compass.heading import simulate_body_field
from compass.iron import (
    IronModel,
    approximate_coefficients,
    deviation_curve_deg,
    exact_deviation_deg,
    fit_iron_deviation,
    simulate_calibration_run,
    smith_parameters,
)

CHAIN_VS_FORMULA = 1e-10
"""The heading chain (atan2 of the measured field) against Smith's exact tan formula."""

PSI = np.arange(0.0, 360.0, 3.0)

GENERAL = IronModel(
    hard_iron=(0.02, -0.03, 0.1),
    soft_iron=((0.01, 0.02, 0.03), (-0.01, -0.02, 0.01), (0.1, 0.1, 0.1)),
)


def second_order(*values: float) -> float:
    """Tolerance for the first-order (approximate) coefficients: a few times the square."""
    return 3.0 * math.degrees(max(abs(v) for v in values) ** 2) + 1e-12


def test_heading_chain_equals_smiths_exact_formula():
    # Two independent derivations: numerical atan2 chain vs. the closed form (module docstring;
    # A. Smith's exact coefficients, NGA Pub. 226 ch. III).
    assert deviation_curve_deg(PSI, GENERAL) == pytest.approx(
        exact_deviation_deg(PSI, GENERAL), abs=CHAIN_VS_FORMULA)


def test_no_iron_no_deviation():
    assert np.max(np.abs(deviation_curve_deg(PSI, IronModel()))) < 1e-12


def test_hard_iron_fore_and_aft_gives_B_only():
    # P along the nose: 𝔅 = P/(λH), δ = −d ≈ −B sinψ (thesis convention); A, C, D, E vanish.
    model = IronModel(hard_iron=(0.01, 0.0, 0.0))
    named = fit_iron_deviation(model).named()
    B = math.degrees(math.asin(0.01 / math.cos(math.radians(63.0))))
    assert named["B"] == pytest.approx(-B, abs=second_order(0.01 / math.cos(math.radians(63))))
    for name in "ACE":
        assert abs(named[name]) < 1e-12


def test_hard_iron_athwartships_gives_C_only():
    model = IronModel(hard_iron=(0.0, 0.01, 0.0))
    named = fit_iron_deviation(model).named()
    Q = 0.01 / math.cos(math.radians(63.0))
    assert named["C"] == pytest.approx(-math.degrees(math.asin(Q)), abs=second_order(Q))
    assert abs(named["A"]) < 1e-12 and abs(named["B"]) < second_order(Q)


def test_vertical_soft_iron_acts_like_hard_iron_through_Z():
    # c·Z adds to P (the Flinders-bar term): same B as a hard iron P = c·Z.
    c = 0.005
    Z = math.sin(math.radians(63.0))
    soft = IronModel(soft_iron=((0.0, 0.0, c), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    hard = IronModel(hard_iron=(c * Z, 0.0, 0.0))
    assert deviation_curve_deg(PSI, soft) == pytest.approx(deviation_curve_deg(PSI, hard), abs=1e-12)


def test_symmetric_soft_iron_gives_D_and_E_antisymmetric_gives_A():
    a_minus_e = IronModel(soft_iron=((0.01, 0.0, 0.0), (0.0, -0.01, 0.0), (0.0, 0.0, 0.0)))
    named = fit_iron_deviation(a_minus_e).named()
    assert named["D"] == pytest.approx(-math.degrees(0.01), abs=second_order(0.01))
    assert abs(named["A"]) < 1e-12 and abs(named["E"]) < 1e-12
    b_plus_d = IronModel(soft_iron=((0.0, 0.01, 0.0), (0.01, 0.0, 0.0), (0.0, 0.0, 0.0)))
    named = fit_iron_deviation(b_plus_d).named()
    assert named["E"] == pytest.approx(-math.degrees(0.01), abs=second_order(0.01))
    assert abs(named["A"]) < second_order(0.01) and abs(named["D"]) < 1e-12
    rotation = IronModel(soft_iron=((0.0, -0.01, 0.0), (0.01, 0.0, 0.0), (0.0, 0.0, 0.0)))
    named = fit_iron_deviation(rotation).named()
    assert named["A"] == pytest.approx(-math.degrees(math.atan(0.01)), abs=1e-9)
    for name in "BCDE":
        assert abs(named[name]) < 1e-9


def test_general_model_fit_agrees_with_approximate_coefficients_to_second_order():
    p = smith_parameters(GENERAL)
    approx = approximate_coefficients(GENERAL)
    named = fit_iron_deviation(GENERAL).named()
    tolerance = second_order(p.A, p.B, p.C, p.D, p.E)
    for name in "ABCDE":
        assert named[name] == pytest.approx(getattr(approx, name), abs=tolerance), name
    nav = approximate_coefficients(GENERAL, convention="navigator")
    assert nav.B == -approx.B


def test_lambda_scales_the_field():
    model = IronModel(soft_iron=((0.1, 0.0, 0.0), (0.0, 0.1, 0.0), (0.0, 0.0, 0.0)),
                      hard_iron=(0.011, 0.0, 0.0))
    assert smith_parameters(model).lam == pytest.approx(1.1)
    assert np.max(np.abs(deviation_curve_deg(PSI, model) - deviation_curve_deg(
        PSI, IronModel(hard_iron=(0.01, 0.0, 0.0))))) < 1e-12


def test_invalid_iron_is_refused():
    with pytest.raises(InputError):
        IronModel(hard_iron=(0.0, 0.0))
    with pytest.raises(InputError):
        IronModel(soft_iron=((-1.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))


def test_many_headings_at_once_are_the_heading_chain_at_each():
    # The vectorised level field and heading against the per-heading path through
    # compass.heading (eq. 4.18-4.19 with pitch = roll = 0), to rounding.
    from compass.heading import heading_from_attitude_deg
    from compass.iron import IronModel, compass_heading_deg, measured_field, measured_fields

    model = IronModel((0.05, -0.03, 0.02), ((0.04, 0.01, 0.0), (0.01, -0.02, 0.005),
                                            (0.0, 0.005, 0.03)))
    psi = np.arange(0.0, 360.0, 7.5)
    rows = measured_fields(psi, model, 40.0, 65.7)
    for p, row in zip(psi, rows, strict=True):
        np.testing.assert_allclose(row, measured_field(p, model, 40.0, 65.7), rtol=0, atol=1e-12)
    one_by_one = [heading_from_attitude_deg(measured_field(p, model, 40.0, 65.7), 0.0, 0.0)
                  for p in psi]
    np.testing.assert_allclose(compass_heading_deg(psi, model, 40.0, 65.7), one_by_one,
                               rtol=0, atol=1e-9)


@pytest.mark.parametrize("seed", [0, 7, 2024])
def test_a_calibration_run_reads_what_the_sensors_read_at_each_attitude(seed):
    # Each sample worked alone (b = (I + S)·simulate_body_field + h, the noise drawn after
    # the attitudes from the same generator): the run's samples are these, to the bit.
    run = simulate_calibration_run(GENERAL, 25, total=40.0, inclination_deg=66.0,
                                   noise_std=0.1, max_tilt_deg=120.0, seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(3):
        rng.uniform(size=25)
    noise = 0.1 * rng.standard_normal((25, 3))
    soft = np.eye(3) + GENERAL.S
    for k, (psi, theta, gamma) in enumerate(zip(run.heading, run.pitch, run.roll, strict=True)):
        alone = soft @ simulate_body_field(psi, theta, gamma, 40.0, 66.0) + GENERAL.h + noise[k]
        assert run.samples[k].tolist() == alone.tolist()
        assert (run.a_x[k], run.a_y[k]) == accelerations(theta, gamma)
