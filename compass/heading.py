"""Tilt-compensated magnetic heading (azimuth) and its inverse, the simulated sensor readings.

Thesis section 4.2.4, eq. 4.4–4.7 and 4.19, with the frames of `compass.attitude`
(earth north-east-down; body x nose, y right wing, z down).

Derivation.  With heading ψ (clockwise from magnetic north), pitch ϑ and roll γ, the
three body-frame field components are

    b = A·R_ψ·I,   I = (I·cos ε, 0, I·sin ε)   (eq. "4.3"),

A = A^γ·A^ϑ (eq. 4.18), R_ψ the rotation about z (`compass.attitude.heading_matrix`).
Levelling with C = Aᵀ (eq. 4.19, corrected) removes pitch and roll:

    h = C·b = R_ψ·I = (H·cosψ, −H·sinψ, V),   H = I·cos ε, V = I·sin ε,

the field in a level frame whose x points along the nose's horizontal projection.  So

    ψ = atan2(−h_y, h_x)  reduced to [0, 360).

The thesis writes the horizontal field as I∇ = (H·sinψ, H·cosψ, V) (eq. 4.5) and
ψ = arctg(i0x / i0y) (eq. 4.6–4.7).  Its i0x is our −h_y and its i0y our h_x; eq. 4.5
puts sinψ on the x component although eq. "4.3" puts north on x (inconsistent axes),
and the one-argument arctangent of eq. 4.7 cannot tell ψ from ψ ± 180° and divides by
zero at 90° and 270°.  The two-argument form above gives the full 0–360°.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from . import attitude
from ._checks import finite_array, finite_scalar
from .errors import InputError, ZeroHorizontalFieldError
from .field import THESIS_INCLINATION_DEG, earth_field_vector, true_from_magnetic, wrap_360

__all__ = [
    "HORIZONTAL_FIELD_REL_TOL",
    "SensorReadings",
    "levelled_field",
    "heading_from_levelled_deg",
    "heading_from_attitude_deg",
    "heading_deg",
    "heading_as_printed_deg",
    "magnetic_to_true",
    "simulate_body_field",
    "simulate_readings",
]

HORIZONTAL_FIELD_REL_TOL = 1e-6
"""Heading is refused when the levelled horizontal field is at most this fraction of |b|.

That is an inclination within about 6e-5° of ±90°: below it, round-off of order
1e-16·|b| in h_x, h_y would already move the heading by more than 1e-10 rad, and a
real sensor's noise by far more.  Near the magnetic poles (section 2.2) the limit
a compass can use is much larger; this threshold only stops meaningless digits.
"""


class SensorReadings(NamedTuple):
    """What the compass's sensors read: body-frame field and the two accelerations."""

    b_body: np.ndarray
    """Field components along the body x, y, z axes, shape (3,), the unit of ``total``."""
    a_x: float
    """Acceleration along the body x axis (eq. 4.8), the unit of ``g``."""
    a_y: float
    """Acceleration along the body y axis (eq. 4.12), the unit of ``g``."""


def _body_vector(b_body) -> np.ndarray:
    b = finite_array("b_body", b_body)
    if b.shape != (3,):
        raise InputError(f"b_body must hold 3 components (x, y, z), got shape {b.shape}")
    return b


def levelled_field(b_body, pitch_deg: float, roll_deg: float) -> np.ndarray:
    """h = C·b, the body-frame field turned into the level frame (eq. 4.19 with C = Aᵀ).

    Parameters
    ----------
    b_body : array_like, shape (3,)
        Field along the body x (nose), y (right wing), z (down) axes.
    pitch_deg, roll_deg : float
        ϑ and γ in degrees.

    Returns
    -------
    numpy.ndarray, shape (3,)
        (h_x, h_y, h_z): along the horizontal projection of the nose, horizontal to the
        right, down.
    """
    b = _body_vector(b_body)
    return attitude.body2earth_matrix(pitch_deg, roll_deg) @ b


def heading_from_levelled_deg(h) -> float:
    """ψ = atan2(−h_y, h_x) in [0, 360) from a levelled field (eq. 4.6–4.7 corrected).

    Raises
    ------
    ZeroHorizontalFieldError
        If √(h_x² + h_y²) <= `HORIZONTAL_FIELD_REL_TOL`·|h| (or h = 0).
    """
    vec = _body_vector(h)
    horizontal = math.hypot(vec[0], vec[1])
    total = math.sqrt(vec.dot(vec))  # what np.linalg.norm computes, without its dispatch
    if total == 0.0 or horizontal <= HORIZONTAL_FIELD_REL_TOL * total:
        raise ZeroHorizontalFieldError(
            f"horizontal field {horizontal!r} is (nearly) zero against the total {total!r}: "
            "magnetic heading is undefined"
        )
    return wrap_360(math.degrees(math.atan2(-vec[1], vec[0])))


def heading_from_attitude_deg(b_body, pitch_deg: float, roll_deg: float) -> float:
    """Tilt-compensated heading from the field and a known pitch and roll, degrees [0, 360)."""
    return heading_from_levelled_deg(levelled_field(b_body, pitch_deg, roll_deg))


def heading_deg(
    b_body, a_x: float, a_y: float, g: float = attitude.STANDARD_GRAVITY
) -> float:
    """Tilt-compensated magnetic heading from three field components and two accelerations.

    The DDU's computation (section 4.2.4): pitch by eq. 4.9, roll by eq. 4.13, the
    field levelled with C = Aᵀ (eq. 4.19 corrected), heading by eq. 4.6–4.7 with the
    two-argument arctangent: ψ = atan2(−h_y, h_x), reduced to [0, 360).

    Parameters
    ----------
    b_body : array_like, shape (3,)
        Field along body x (nose), y (right wing), z (down), any unit; offset-free and
        sensitivity-equalised (`compass.sensor`).
    a_x, a_y : float
        Accelerations along body x and y (the gravity vector's components, eq. 4.8
        and 4.12), unit of ``g``.
    g : float, optional
        Gravity (default 9.80665 m/s²).

    Returns
    -------
    float
        Magnetic heading ψ in [0, 360) degrees, clockwise from magnetic north.

    Raises
    ------
    NonFiniteInputError, AccelerationExceedsGravityError, PitchSingularityError
        From the attitude (see `compass.attitude.roll_deg`).
    ZeroHorizontalFieldError
        If the levelled horizontal field vanishes (see `HORIZONTAL_FIELD_REL_TOL`).
    """
    b = _body_vector(b_body)
    theta = attitude.pitch_deg(a_x, g)
    gamma = attitude.roll_deg(a_x, a_y, g)
    return heading_from_attitude_deg(b, theta, gamma)


def heading_as_printed_deg(i0x: float, i0y: float) -> float:
    """Eq. 4.7 exactly as printed: ψ = arctg(i0x / i0y), in (−90, 90).  Kept for the errata.

    The one-argument arctangent returns the same angle for ψ and ψ ± 180° (north and
    south read alike) and the quotient is undefined at i0y = 0.  With the thesis's eq.
    4.5, i0x = H·sinψ and i0y = H·cosψ; in this module's frame i0x = −h_y, i0y = h_x.

    Raises
    ------
    InputError
        If i0y = 0 (ψ = 90° or 270°), where the printed quotient divides by zero.
    """
    x = finite_scalar("i0x", i0x)
    y = finite_scalar("i0y", i0y)
    if y == 0.0:
        raise InputError("i0y = 0: eq. 4.7 as printed divides by zero (heading 90° or 270°)")
    return math.degrees(math.atan(x / y))


def magnetic_to_true(magnetic_heading_deg: float, declination_east_deg: float) -> float:
    """True heading = magnetic heading + east declination, in [0, 360) (section 4.2.4).

    Same as `compass.field.true_from_magnetic`; the thesis's Δ = ψm − ψ (section 2.1)
    equals −declination_east_deg.
    """
    return true_from_magnetic(magnetic_heading_deg, declination_east_deg)


def simulate_body_field(
    heading_deg: float,
    pitch_deg: float,
    roll_deg: float,
    total: float = 1.0,
    inclination_deg: float = THESIS_INCLINATION_DEG,
) -> np.ndarray:
    """The three body-frame field components for a given attitude: b = A·R_ψ·I.

    I from eq. "4.3", A from eq. 4.18, R_ψ = `compass.attitude.heading_matrix`.

    Parameters
    ----------
    heading_deg : float
        Magnetic heading ψ, degrees clockwise from magnetic north.
    pitch_deg, roll_deg : float
        ϑ (nose up positive) and γ (right wing down positive), degrees.
    total : float, optional
        |I| in any unit (default 1: heading depends only on the field's direction).
    inclination_deg : float, optional
        ε, positive down (default 63°, the thesis's value).

    Returns
    -------
    numpy.ndarray, shape (3,)
        (b_x, b_y, b_z) in the unit of ``total``.
    """
    earth = earth_field_vector(total, inclination_deg)
    rotation = attitude.earth2body_matrix(pitch_deg, roll_deg) @ attitude.heading_matrix(
        heading_deg
    )
    return rotation @ earth


def simulate_readings(
    heading_deg: float,
    pitch_deg: float,
    roll_deg: float,
    total: float = 1.0,
    inclination_deg: float = THESIS_INCLINATION_DEG,
    g: float = attitude.STANDARD_GRAVITY,
) -> SensorReadings:
    """Field and accelerations a static aircraft's sensors read; `heading_deg` inverts it.

    Returns
    -------
    SensorReadings
        ``(b_body, a_x, a_y)`` from `simulate_body_field` and
        `compass.attitude.accelerations` (eq. 4.8, 4.12).
    """
    b = simulate_body_field(heading_deg, pitch_deg, roll_deg, total, inclination_deg)
    a_x, a_y = attitude.accelerations(pitch_deg, roll_deg, g)
    return SensorReadings(b, a_x, a_y)
