"""The turn error: what the tilt-compensated compass reads in a coordinated turn.

Section 4.2.4 of the thesis says the two accelerometers correct the compass "in any
turn" („v jakékoli zatáčce").  They do not.  In a coordinated (balanced) turn at bank φ
the aircraft accelerates towards the centre of the turn, g·tanφ horizontally, and the
specific force the accelerometers feel — gravity less that acceleration — lies along
the body z axis, of size g/cosφ.  So the accelerometers read

    a_x = 0,   a_y = 0,   (a_z = g/cosφ, which the thesis's DDU does not measure),

exactly as in level flight: eq. 4.9 gives ϑ = 0 and eq. 4.13 γ = 0, the DDU levels the
field with C(0, 0) = 1, i.e. not at all, and takes the heading from the banked field

    b = A(0, φ)·R_ψ·I = (H·cosψ, −H·sinψ·cosφ + V·sinφ, H·sinψ·sinφ + V·cosφ),

    ψ_read = atan2(−b_y, b_x) = atan2(H·sinψ·cosφ − V·sinφ, H·cosψ),

with H = |I|·cos ε and V = |I|·sin ε.  The error ψ_read − ψ grows with tan ε·sinφ (at 000 it is −atan(tan ε·sinφ)); at
30° bank and ε = 65.7° (Brno), heading 000 reads 312° and 090 reads 270°.  This is the
northerly turning error of the magnetic compass, which a strapdown compass levelled by
accelerometers alone keeps; only an attitude that does not come from the accelerometers
(a gyro) removes it.

Frames and signs are those of `compass.attitude` and `compass.heading` (earth
north-east-down, body x nose, y right wing, z down; bank positive right wing down, so a
positive bank is a right turn); the accelerations are the gravity-vector components of
eq. 4.8/4.12, A·(0, 0, g) at rest.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from . import attitude, heading
from ._checks import finite_array, finite_scalar
from .correction import wrap_180
from .errors import InputError
from .field import earth_field_vector

__all__ = ["TurnReading", "turn_reading", "turn_table", "turn_error_deg", "MAX_BANK_DEG", "EXAMPLE_BANK_DEG",
           "UNDEFINED_CLEARANCE_DEG", "clear_of_undefined_heading"]

MAX_BANK_DEG = 80.0
"""The steepest bank accepted: at 90° a coordinated turn needs an infinite load factor."""

EXAMPLE_BANK_DEG = 30.0
"""The bank of the workbook's turn (the Turn error sheet): a rate-one turn of a light
aircraft at about 110 kt."""

UNDEFINED_CLEARANCE_DEG = 1.0
"""How far an inclination is kept from 90° − bank (`clear_of_undefined_heading`)."""


def clear_of_undefined_heading(inclination_deg: float, bank_deg: float = EXAMPLE_BANK_DEG) -> float:
    """``inclination_deg`` moved at least `UNDEFINED_CLEARANCE_DEG` away from 90° − bank.

    At ψ = 090 the turn's body field is (0, −|I|·cos(ε + φ), …): with ε + φ = 90° it has no
    horizontal part and the heading is undefined (ATAN2(0, 0)), and near it the reading
    flips between 090 and 270.  A class drawing inclinations keeps each student's clear of
    that, towards the nearer side.
    """
    critical = 90.0 - bank_deg
    if abs(inclination_deg - critical) >= UNDEFINED_CLEARANCE_DEG:
        return inclination_deg
    side = 1.0 if inclination_deg >= critical else -1.0
    return critical + side * UNDEFINED_CLEARANCE_DEG


@dataclass(frozen=True)
class TurnReading:
    """The compass in one coordinated turn.

    Attributes
    ----------
    bank_deg, heading_deg, inclination_deg : float
        The inputs: φ (right wing down positive), the magnetic heading ψ the aircraft
        really has, and ε.
    level_acceleration : numpy.ndarray, shape (3,)
        The felt gravity in the level frame along the heading: (0, −g·tanφ, g).
    acceleration : numpy.ndarray, shape (3,)
        What the accelerometers read, (a_x, a_y, a_z) = (0, 0, g/cosφ).
    pitch_deg, roll_deg : float
        The attitude the DDU computes from a_x, a_y (eq. 4.9, 4.13): 0 and 0.
    b_body : numpy.ndarray, shape (3,)
        The field along the body axes, unit of ``total``.
    levelled : numpy.ndarray, shape (3,)
        h = C(ϑ, γ)·b with the DDU's attitude: the wrongly levelled field.
    reading_deg : float
        The heading the compass shows, [0, 360).
    error_deg : float
        reading − ψ, in [−180, 180).
    """

    bank_deg: float
    heading_deg: float
    inclination_deg: float
    level_acceleration: np.ndarray
    acceleration: np.ndarray
    pitch_deg: float
    roll_deg: float
    b_body: np.ndarray
    levelled: np.ndarray
    reading_deg: float
    error_deg: float


def _bank(bank_deg: float) -> float:
    bank = finite_scalar("bank", bank_deg)
    if abs(bank) > MAX_BANK_DEG:
        raise InputError(f"bank must lie within ±{MAX_BANK_DEG:g}° for a coordinated turn, "
                         f"got {bank_deg!r}")
    return bank


def _in_the_turn(bank: float, gravity: float) -> tuple:
    """What the bank alone sets: the apparent gravity in the level frame, the body-from-level
    matrix, the accelerations the sensors measure, and the pitch and roll the DDU derives."""
    level = np.array([0.0, -gravity * math.tan(math.radians(bank)), gravity])
    body_from_level = attitude.earth2body_matrix(0.0, bank)
    acceleration = body_from_level @ level
    pitch = attitude.pitch_deg(float(acceleration[0]), gravity)
    roll = attitude.roll_deg(float(acceleration[0]), float(acceleration[1]), gravity)
    return level, body_from_level, acceleration, pitch, roll


def turn_reading(bank_deg: float, heading_deg: float, inclination_deg: float,
                 total: float = 1.0, g: float = attitude.STANDARD_GRAVITY) -> TurnReading:
    """What the tilt-compensated compass of section 4.2.4 reads in a coordinated turn.

    Parameters
    ----------
    bank_deg : float
        φ, degrees, right wing down positive (a right turn), |φ| ≤ `MAX_BANK_DEG`.
    heading_deg : float
        The aircraft's magnetic heading ψ, degrees clockwise from magnetic north.
    inclination_deg : float
        ε, down positive.
    total : float, optional
        |I| in any unit (default 1).
    g : float, optional
        Gravity (default 9.80665 m/s²).

    Raises
    ------
    InputError, NonFiniteInputError
        For a bank beyond `MAX_BANK_DEG` or a value that is not a finite number.
    """
    bank = _bank(bank_deg)
    psi = finite_scalar("heading", heading_deg)
    incl = finite_scalar("inclination", inclination_deg)
    gravity = finite_scalar("g", g)
    level, body_from_level, acceleration, pitch, roll = _in_the_turn(bank, gravity)
    b_body = body_from_level @ attitude.heading_matrix(psi) @ earth_field_vector(total, incl)
    levelled = heading.levelled_field(b_body, pitch, roll)
    reading = heading.heading_from_levelled_deg(levelled)
    return TurnReading(bank, psi, incl, level, acceleration, pitch, roll, b_body, levelled,
                       reading, float(wrap_180(reading - psi)))


def turn_table(bank_deg: float, headings_deg, inclination_deg: float, total: float = 1.0,
               g: float = attitude.STANDARD_GRAVITY) -> tuple[np.ndarray, np.ndarray]:
    """The reading and the error of `turn_reading` at each heading of ``headings_deg``.

    What does not depend on the heading (the accelerations, the DDU's attitude, its
    levelling matrix, the earth field) is worked once; each heading then goes through
    the very operations `turn_reading` applies (its matrices stacked, multiplied matrix
    by matrix in one numpy call each), so the numbers are the same to the bit.

    Returns
    -------
    (readings, errors) : two numpy.ndarray like ``headings_deg`` flattened, degrees
    """
    bank = _bank(bank_deg)
    headings = finite_array("headings", headings_deg).ravel()
    incl = finite_scalar("inclination", inclination_deg)
    gravity = finite_scalar("g", g)
    _, body_from_level, _, pitch, roll = _in_the_turn(bank, gravity)
    levelling = attitude.body2earth_matrix(pitch, roll)  # heading.levelled_field's C
    field = earth_field_vector(total, incl)
    b_body = body_from_level @ attitude.heading_matrices(headings) @ field
    levelled = (levelling @ b_body[:, :, None])[:, :, 0]
    readings = np.array([heading.heading_from_levelled_deg(h) for h in levelled])
    return readings, wrap_180(readings - headings)


def turn_error_deg(bank_deg: float, headings_deg, inclination_deg: float) -> np.ndarray:
    """reading − ψ in [−180, 180) of `turn_reading` at each heading of ``headings_deg``."""
    return turn_table(bank_deg, headings_deg, inclination_deg)[1]
