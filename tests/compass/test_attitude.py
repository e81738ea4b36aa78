"""Tests of compass.attitude: eq. 4.8–4.19."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from compass.attitude import (
    STANDARD_GRAVITY,
    accelerations,
    body2earth_matrix,
    body2earth_matrix_as_printed,
    earth2body_matrix,
    heading_matrices,
    heading_matrix,
    pitch_deg,
    pitch_matrices,
    pitch_matrix,
    roll_deg,
    roll_level_deg,
    roll_matrices,
    roll_matrix,
)
from compass.errors import (
    AccelerationExceedsGravityError,
    InputError,
    NonFiniteInputError,
    PitchSingularityError,
)

ORTHO_TOL = 1e-12  # |MᵀM − I| and |det M − 1| for products of a few sines and cosines
ANGLE_TOL = 1e-9  # degrees, for arcsin/arctan of exactly representable ratios
G = STANDARD_GRAVITY

angles = st.floats(-360.0, 360.0, allow_nan=False)
static = st.floats(-80.0, 80.0, allow_nan=False)


def _printed_4_18(theta_deg: float, gamma_deg: float) -> np.ndarray:
    """Eq. 4.18 entry by entry as the thesis prints the product A^γ·A^ϑ."""
    t, g = math.radians(theta_deg), math.radians(gamma_deg)
    return np.array(
        [
            [math.cos(t), 0.0, -math.sin(t)],
            [math.sin(g) * math.sin(t), math.cos(g), math.sin(g) * math.cos(t)],
            [math.sin(t) * math.cos(g), -math.sin(g), math.cos(g) * math.cos(t)],
        ]
    )


def _assert_rotation(matrix: np.ndarray) -> None:
    np.testing.assert_allclose(matrix.T @ matrix, np.eye(3), atol=ORTHO_TOL)
    assert abs(np.linalg.det(matrix) - 1.0) <= ORTHO_TOL


@given(angles)
def test_pitch_matrix_is_a_rotation(theta):
    _assert_rotation(pitch_matrix(theta))


@given(angles)
def test_roll_matrix_is_a_rotation(gamma):
    _assert_rotation(roll_matrix(gamma))


@given(angles)
def test_heading_matrix_is_a_rotation(psi):
    _assert_rotation(heading_matrix(psi))


@given(angles, angles)
def test_earth2body_matrix_is_a_rotation(theta, gamma):
    _assert_rotation(earth2body_matrix(theta, gamma))


@given(angles, angles)
def test_body2earth_inverts_earth2body(theta, gamma):
    product = body2earth_matrix(theta, gamma) @ earth2body_matrix(theta, gamma)
    np.testing.assert_allclose(product, np.eye(3), atol=ORTHO_TOL)


def test_pitch_and_roll_matrices_as_printed():
    # eq. 4.15 and 4.17 at 30°: cos 30° = √3/2, sin 30° = 1/2
    c, s = math.sqrt(3.0) / 2.0, 0.5
    np.testing.assert_allclose(
        pitch_matrix(30.0), [[c, 0, -s], [0, 1, 0], [s, 0, c]], atol=ORTHO_TOL
    )
    np.testing.assert_allclose(
        roll_matrix(30.0), [[1, 0, 0], [0, c, s], [0, -s, c]], atol=ORTHO_TOL
    )


@pytest.mark.parametrize("theta, gamma", [(0, 0), (10, 20), (-35, 50), (80, -75), (123, 211)])
def test_product_matches_printed_eq_4_18(theta, gamma):
    np.testing.assert_allclose(
        earth2body_matrix(theta, gamma), _printed_4_18(theta, gamma), atol=ORTHO_TOL
    )


def test_a_is_not_symmetric():
    # erratum: the thesis calls A "symmetric"; A[0,1] = 0 but A[1,0] = sinγ·sinϑ
    matrix = earth2body_matrix(30.0, 40.0)
    assert not np.allclose(matrix, matrix.T, atol=1e-3)


@pytest.mark.parametrize("theta, gamma", [(10, 20), (0, 30), (-35, 50), (60, -15)])
def test_printed_eq_4_19_is_not_the_inverse(theta, gamma):
    printed = body2earth_matrix_as_printed(theta, gamma)
    a = earth2body_matrix(theta, gamma)
    assert not np.allclose(printed, a.T, atol=1e-3)
    assert not np.allclose(printed @ a, np.eye(3), atol=1e-3)
    # it is A with rows and columns reversed, itself a rotation, the wrong one
    np.testing.assert_allclose(printed, a[::-1, ::-1], atol=ORTHO_TOL)
    _assert_rotation(printed)


def test_printed_eq_4_19_is_right_only_without_roll():
    printed = body2earth_matrix_as_printed(25.0, 0.0)
    np.testing.assert_allclose(printed, earth2body_matrix(25.0, 0.0).T, atol=ORTHO_TOL)


def test_pitch_eq_4_9_known_values():
    # sin 30° = 1/2 exactly: a_x = −g/2 is a 30° nose-up pitch (eq. 4.8)
    assert pitch_deg(-G / 2.0) == pytest.approx(30.0, abs=ANGLE_TOL)
    assert pitch_deg(G / 2.0) == pytest.approx(-30.0, abs=ANGLE_TOL)
    assert pitch_deg(0.0) == 0.0
    assert pitch_deg(-G) == pytest.approx(90.0, abs=ANGLE_TOL)
    assert pitch_deg(-0.5, g=1.0) == pytest.approx(30.0, abs=ANGLE_TOL)


def test_roll_eq_4_13_known_values():
    assert roll_deg(0.0, G / 2.0) == pytest.approx(30.0, abs=ANGLE_TOL)
    # ϑ = 60°, γ = 30°: a_x = −g·√3/2, a_y = g·sin30°·cos60° = g/4
    assert roll_deg(-G * math.sqrt(3.0) / 2.0, G / 4.0) == pytest.approx(30.0, abs=ANGLE_TOL)
    assert roll_deg(0.0, -G) == pytest.approx(-90.0, abs=ANGLE_TOL)


def test_roll_eq_4_11_as_printed_disagrees_with_eq_4_12():
    # erratum: with ϑ = 0, eq. 4.12 gives a_y = g·sinγ; eq. 4.11 reads −arctan(a_y/g)
    a_y = G / 2.0  # a 30° roll by eq. 4.12
    assert roll_level_deg(a_y) == pytest.approx(-math.degrees(math.atan(0.5)), abs=ANGLE_TOL)
    assert roll_level_deg(a_y) == pytest.approx(-26.56505117707799, abs=ANGLE_TOL)
    assert roll_deg(0.0, a_y) == pytest.approx(30.0, abs=ANGLE_TOL)


@given(static, static)
def test_accelerations_are_a_times_gravity(theta, gamma):
    # eq. 4.8 and 4.12 are the first two components of A·(0, 0, g)
    expected = earth2body_matrix(theta, gamma) @ np.array([0.0, 0.0, G])
    a_x, a_y = accelerations(theta, gamma)
    np.testing.assert_allclose([a_x, a_y], expected[:2], atol=1e-12 * G)


@given(st.floats(-89.9, 89.9), st.floats(-90.0, 90.0))
def test_pitch_round_trip(theta, gamma):
    a_x, _ = accelerations(theta, gamma)
    assert pitch_deg(a_x) == pytest.approx(theta, abs=ANGLE_TOL)


@given(st.floats(-80.0, 80.0), st.floats(-80.0, 80.0))
def test_attitude_round_trip_static_range(theta, gamma):
    a_x, a_y = accelerations(theta, gamma)
    assert roll_deg(a_x, a_y) == pytest.approx(gamma, abs=ANGLE_TOL)


@pytest.mark.parametrize(
    "call",
    [
        lambda: pitch_deg(float("nan")),
        lambda: pitch_deg(1.0, g=float("nan")),
        lambda: roll_deg(float("nan"), 0.0),
        lambda: roll_deg(0.0, float("inf")),
        lambda: roll_level_deg(float("nan")),
        lambda: pitch_matrix(float("nan")),
        lambda: roll_matrix(float("inf")),
        lambda: earth2body_matrix(0.0, float("nan")),
        lambda: body2earth_matrix_as_printed(float("nan"), 0.0),
        lambda: accelerations(float("nan"), 0.0),
    ],
)
def test_nan_raises_non_finite(call):
    with pytest.raises(NonFiniteInputError):
        call()


@pytest.mark.parametrize(
    "call",
    [
        lambda: pitch_deg(1.01 * G),
        lambda: pitch_deg(-1.5 * G),
        lambda: roll_deg(1.01 * G, 0.0),
        lambda: roll_deg(0.0, 1.01 * G),
        lambda: roll_deg(0.8 * G, 0.8 * G),
        lambda: roll_level_deg(2.0 * G),
    ],
)
def test_acceleration_beyond_g_raises(call):
    with pytest.raises(AccelerationExceedsGravityError):
        call()


@pytest.mark.parametrize("a_x", [G, -G])
def test_roll_at_pitch_90_raises_singularity(a_x):
    with pytest.raises(PitchSingularityError):
        roll_deg(a_x, 0.0)


@pytest.mark.parametrize("g", [0.0, -9.81])
def test_non_positive_gravity_is_refused(g):
    with pytest.raises(InputError):
        pitch_deg(0.0, g=g)


@pytest.mark.parametrize(("stacked", "single"), [(pitch_matrices, pitch_matrix),
                                                 (roll_matrices, roll_matrix),
                                                 (heading_matrices, heading_matrix)])
def test_stacked_rotations_are_the_single_ones_to_the_bit(stacked, single):
    angles = np.random.default_rng(3).uniform(-360.0, 360.0, 50)
    stack = stacked(angles)
    assert stack.shape == (50, 3, 3) and stacked([]).shape == (0, 3, 3)
    for angle, matrix in zip(angles, stack, strict=True):
        assert matrix.tolist() == single(angle).tolist()
    with pytest.raises(NonFiniteInputError):
        stacked([0.0, math.nan])
