"""compass.turn against a computation written here from the body axes themselves.

The independent computation does not use compass.attitude or compass.heading: it writes
the aircraft's three axes as vectors in the north-east-down frame (nose along the
heading, the right wing tipped down by the bank), projects the field and the felt
gravity on them, and takes the heading as a level compass would.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from compass.errors import InputError
from compass.turn import turn_error_deg, turn_reading, turn_table

G = 9.80665
ANGLE_TOL_DEG = 1e-9  # two exact computations of the same geometry


def body_axes(heading_deg: float, bank_deg: float) -> np.ndarray:
    psi, phi = math.radians(heading_deg), math.radians(bank_deg)
    nose = np.array([math.cos(psi), math.sin(psi), 0.0])
    right = np.array([-math.sin(psi), math.cos(psi), 0.0])
    down = np.array([0.0, 0.0, 1.0])
    wing = math.cos(phi) * right + math.sin(phi) * down
    belly = -math.sin(phi) * right + math.cos(phi) * down
    return np.vstack([nose, wing, belly])


def independent(bank_deg: float, heading_deg: float, inclination_deg: float):
    axes = body_axes(heading_deg, bank_deg)
    eps = math.radians(inclination_deg)
    field = np.array([math.cos(eps), 0.0, math.sin(eps)])
    # A coordinated turn accelerates g·tanφ towards the centre (to the right wing's side
    # for a right turn); the accelerometers feel gravity less that acceleration.
    right = np.array([-math.sin(math.radians(heading_deg)), math.cos(math.radians(heading_deg)), 0.0])
    felt = np.array([0.0, 0.0, G]) - G * math.tan(math.radians(bank_deg)) * right
    b, a = axes @ field, axes @ felt
    # The accelerometers see no tilt (a_x = a_y = 0), so the compass uses b unlevelled.
    reading = math.degrees(math.atan2(-b[1], b[0])) % 360.0
    return a, b, reading


@pytest.mark.parametrize("bank", [-45.0, -30.0, 0.0, 15.0, 30.0, 60.0])
@pytest.mark.parametrize("heading", [0.0, 30.0, 90.0, 135.0, 180.0, 250.0, 315.0])
def test_reading_equals_the_independent_rotation(bank, heading):
    result = turn_reading(bank, heading, 65.7, g=G)
    a, b, reading = independent(bank, heading, 65.7)
    np.testing.assert_allclose(result.acceleration, a, atol=1e-12)
    np.testing.assert_allclose(result.b_body, b, atol=1e-12)
    assert abs(((result.reading_deg - reading) + 180) % 360 - 180) < ANGLE_TOL_DEG


def test_the_accelerometers_feel_no_lateral_component():
    result = turn_reading(30.0, 45.0, 65.7, g=G)
    assert result.acceleration[:2] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert result.acceleration[2] == pytest.approx(G / math.cos(math.radians(30.0)), rel=1e-12)
    assert (result.pitch_deg, result.roll_deg) == pytest.approx((0.0, 0.0), abs=1e-12)
    np.testing.assert_allclose(result.levelled, result.b_body, atol=1e-12)


def test_the_published_readings_at_30_degrees_bank_and_65_7_inclination():
    # 30° bank, ε = 65.7° (Brno): heading 000 reads 312°, 090 reads 270° — the
    # independent rotation above, rounded to whole degrees as a compass card shows it.
    assert round(independent(30.0, 0.0, 65.7)[2]) == 312
    assert round(independent(30.0, 90.0, 65.7)[2]) == 270
    assert round(turn_reading(30.0, 0.0, 65.7).reading_deg) == 312
    assert round(turn_reading(30.0, 90.0, 65.7).reading_deg) == 270
    assert turn_reading(30.0, 270.0, 65.7).error_deg == pytest.approx(0.0, abs=1e-9)


def test_level_flight_reads_true_and_the_error_follows_tan_eps_sin_phi():
    assert np.abs(turn_error_deg(0.0, np.arange(0, 360, 15), 65.7)).max() < 1e-9
    # At heading 000 the error is −atan(tanε·sinφ) exactly.
    for bank, eps in [(10.0, 63.0), (30.0, 65.7), (45.0, 40.0)]:
        expected = -math.degrees(math.atan(math.tan(math.radians(eps)) * math.sin(math.radians(bank))))
        assert turn_reading(bank, 0.0, eps).error_deg == pytest.approx(expected, abs=1e-9)


def test_bad_bank_is_refused():
    with pytest.raises(InputError, match="bank must lie within"):
        turn_reading(85.0, 0.0, 65.7)


def test_a_class_inclination_is_kept_clear_of_the_undefined_heading():
    # At ψ = 090, bank φ: the body field's horizontal part is |I|·cos(ε + φ) (an independent
    # rotation: b_y = −H·cosφ + V·sinφ with b_x = 0), zero for ε = 90° − φ = 60° at 30°.
    from compass.turn import EXAMPLE_BANK_DEG, UNDEFINED_CLEARANCE_DEG, clear_of_undefined_heading

    critical = 90.0 - EXAMPLE_BANK_DEG
    assert clear_of_undefined_heading(critical) == critical + UNDEFINED_CLEARANCE_DEG
    assert clear_of_undefined_heading(critical - 0.3) == critical - UNDEFINED_CLEARANCE_DEG
    assert clear_of_undefined_heading(65.7) == 65.7
    eps, phi = math.radians(critical - UNDEFINED_CLEARANCE_DEG), math.radians(EXAMPLE_BANK_DEG)
    assert abs(-math.cos(eps) * math.cos(phi) + math.sin(eps) * math.sin(phi)) > 0.015


def test_a_class_drawing_inclinations_near_60_builds_every_turn_heading():
    from compass.turn import turn_reading
    from compass.variants import draw_variant, parse_class_template

    template = parse_class_template({
        "class": {"seed": 5}, "scenario": {"name": "c"},
        "ranges": {"inclination_deg": [59.5, 60.5]}})
    for sid in range(40):
        incl = draw_variant(template, 5, str(sid)).scenario.field.inclination_deg
        assert abs(incl - 60.0) >= 1.0 - 1e-12, incl
        turn_reading(30.0, 90.0, incl)  # defined: no ZeroHorizontalFieldError


@pytest.mark.parametrize("bank", [-45.0, 0.0, 30.0, 60.0])
@pytest.mark.parametrize("inclination", [-70.0, 0.0, 48.3, 65.7, 80.0])
def test_the_table_is_turn_reading_at_every_heading_to_the_bit(bank, inclination):
    # The independent source is the scalar function itself: the workbook's Turn table
    # and its cached values must not depend on which of the two computed them.
    headings = np.arange(0, 375, 15)
    readings, errors = turn_table(bank, headings, inclination, total=1.7, g=9.81)
    for psi, reading, error in zip(headings, readings, errors, strict=True):
        one = turn_reading(bank, float(psi), inclination, total=1.7, g=9.81)
        assert (reading, error) == (one.reading_deg, one.error_deg)
