"""Attitude (pitch ϑ and roll γ) from two accelerometers, and the Euler rotation matrices.

Thesis section 4.2.4, eq. 4.8–4.19.

Frames and signs (the thesis's, made explicit):

* earth frame north-east-down (x north, y east, z down), as eq. "4.3";
* aircraft (body) frame x along the nose, y along the right wing, z down;
* pitch ϑ positive nose up (rotation about y, eq. 4.14–4.15), then roll γ positive
  right wing down (rotation about the new x, eq. 4.16–4.17); this is the standard
  aerospace y-then-x Euler sequence, and A = A^γ·A^ϑ (eq. 4.18) takes earth-frame
  components to body-frame components;
* the accelerations a_x, a_y are the components, along the body x and y axes, of
  the gravity vector (0, 0, g) of the earth frame: (a_x, a_y, a_z) = A·(0, 0, g) =
  (−g·sinϑ, g·sinγ·cosϑ, g·cosγ·cosϑ).  That is eq. 4.8 and eq. 4.12.  (An
  accelerometer that reports specific force reads the negative; change the sign of
  its readings before calling these functions.)

Only a static (non-accelerating) aircraft is covered, as in the thesis.  With two
accelerometers the roll of eq. 4.13 is confined to [−90°, 90°] (an inverted aircraft
looks like an upright one).
"""

from __future__ import annotations

import math

import numpy as np

from ._checks import finite_array, finite_scalar
from .errors import (
    AccelerationExceedsGravityError,
    InputError,
    PitchSingularityError,
)

__all__ = [
    "STANDARD_GRAVITY",
    "GRAVITY_REL_TOL",
    "pitch_deg",
    "roll_level_deg",
    "roll_deg",
    "accelerations",
    "pitch_matrix",
    "roll_matrix",
    "heading_matrix",
    "pitch_matrices",
    "roll_matrices",
    "heading_matrices",
    "earth2body_matrix",
    "body2earth_matrix",
    "body2earth_matrix_as_printed",
]

STANDARD_GRAVITY = 9.80665
"""Standard gravity g in m/s² (CGPM 1901)."""

GRAVITY_REL_TOL = 1e-12
"""Relative slack for rounding when comparing accelerations with g.

|a_x| up to g·(1 + tol) is taken as |a_x| = g (and likewise a_x² + a_y² against g²),
so that readings simulated at exactly ±90° survive round-off; anything beyond raises
`AccelerationExceedsGravityError`.  For roll, g² − a_x² <= tol·g² counts as pitch at
±90° (`PitchSingularityError`): there roll would have no correct digits left.
"""


def _gravity(g: float) -> float:
    value = finite_scalar("g", g)
    if value <= 0.0:
        raise InputError(f"g must be > 0, got {value!r}")
    return value


def _ratio(name: str, a: float, g: float) -> float:
    """a/g clipped to [−1, 1] after checking |a| <= g within `GRAVITY_REL_TOL`."""
    if abs(a) > g * (1.0 + GRAVITY_REL_TOL):
        raise AccelerationExceedsGravityError(
            f"|{name}| = {abs(a)!r} exceeds g = {g!r}: the aircraft is not static or the "
            "reading is not in the unit of g"
        )
    return max(-1.0, min(1.0, a / g))


def pitch_deg(a_x: float, g: float = STANDARD_GRAVITY) -> float:
    """Pitch from the longitudinal acceleration, eq. 4.9: ϑ = −arcsin(a_x / g).

    Inverse of eq. 4.8, a_x = −g·sinϑ.  Positive nose up.

    Parameters
    ----------
    a_x : float
        Acceleration along the body x axis, same unit as ``g``.
    g : float, optional
        Gravity, > 0 (default 9.80665 m/s²).

    Returns
    -------
    float
        ϑ in [−90, 90] degrees.

    Raises
    ------
    NonFiniteInputError
        If a_x or g is NaN or infinite.
    AccelerationExceedsGravityError
        If |a_x| > g.
    """
    gravity = _gravity(g)
    ax = finite_scalar("a_x", a_x)
    return -math.degrees(math.asin(_ratio("a_x", ax, gravity)))


def roll_level_deg(a_y: float, g: float = STANDARD_GRAVITY) -> float:
    """Roll with the aircraft otherwise level, eq. 4.11 as printed: γ = −arctg(a_y / g).

    Kept as the thesis prints it.  It is inconsistent with eq. 4.12: for ϑ = 0 eq. 4.12
    gives a_y = g·sinγ, so the roll alone is γ = arcsin(a_y/g) (what `roll_deg` returns
    for a_x = 0), not −arctan(a_y/g).  Eq. 4.10 (a_y = −g·tgγ) is wrong in sign and has
    tan for sin; the two agree only to first order in γ, and then with opposite sign.

    Raises
    ------
    AccelerationExceedsGravityError
        If |a_y| > g (no static aircraft reads that).
    """
    gravity = _gravity(g)
    ay = finite_scalar("a_y", a_y)
    _ratio("a_y", ay, gravity)
    return -math.degrees(math.atan(ay / gravity))


def roll_deg(a_x: float, a_y: float, g: float = STANDARD_GRAVITY) -> float:
    """Roll with any pitch, eq. 4.13: γ = arcsin(a_y / √(g² − a_x²)).

    Inverse of eq. 4.12, a_y = g·sinγ·cosϑ, with cosϑ = √(1 − (a_x/g)²).  Positive right
    wing down; in [−90, 90] degrees.

    Raises
    ------
    NonFiniteInputError
        If an argument is NaN or infinite.
    AccelerationExceedsGravityError
        If |a_x| > g or a_x² + a_y² > g².
    PitchSingularityError
        If |a_x| = g (pitch ±90°), where eq. 4.13 divides by zero.
    """
    gravity = _gravity(g)
    ax = finite_scalar("a_x", a_x)
    ay = finite_scalar("a_y", a_y)
    _ratio("a_x", ax, gravity)
    g2 = gravity * gravity
    if ax * ax + ay * ay > g2 * (1.0 + GRAVITY_REL_TOL):
        raise AccelerationExceedsGravityError(
            f"a_x² + a_y² = {ax * ax + ay * ay!r} exceeds g² = {g2!r}: the aircraft is "
            "not static or the readings are not in the unit of g"
        )
    rest = g2 - ax * ax
    if rest <= GRAVITY_REL_TOL * g2:
        raise PitchSingularityError(
            f"a_x = {ax!r} equals ±g: pitch is ±90°, where roll is undefined "
            "(eq. 4.13 divides by √(g² − a_x²) = 0)"
        )
    ratio = max(-1.0, min(1.0, ay / math.sqrt(rest)))
    return math.degrees(math.asin(ratio))


def accelerations(
    theta_deg: float, gamma_deg: float, g: float = STANDARD_GRAVITY
) -> tuple[float, float]:
    """The two accelerometer readings for a pitch and roll: the inverse of eq. 4.9/4.13.

    (a_x, a_y) = (−g·sinϑ, g·sinγ·cosϑ), eq. 4.8 and eq. 4.12; these are the first two
    components of A·(0, 0, g) with A of eq. 4.18.

    Returns
    -------
    tuple of float
        (a_x, a_y), same unit as ``g``.
    """
    gravity = _gravity(g)
    theta_rad = math.radians(finite_scalar("theta_deg", theta_deg))
    gamma_rad = math.radians(finite_scalar("gamma_deg", gamma_deg))
    return (
        -gravity * math.sin(theta_rad),
        gravity * math.sin(gamma_rad) * math.cos(theta_rad),
    )


def pitch_matrix(theta_deg: float) -> np.ndarray:
    """A^ϑ, the rotation about y by the pitch ϑ, eq. 4.15 (from eq. 4.14).

    [[cosϑ, 0, −sinϑ], [0, 1, 0], [sinϑ, 0, cosϑ]]; b₁ = A^ϑ·b₀.
    """
    return np.array(_pitch(math.radians(finite_scalar("theta_deg", theta_deg)))).reshape(3, 3)


def _pitch(theta_rad: float) -> tuple[float, ...]:
    c, s = math.cos(theta_rad), math.sin(theta_rad)
    return (c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c)


def roll_matrix(gamma_deg: float) -> np.ndarray:
    """A^γ, the rotation about x₁ by the roll γ, eq. 4.17 (from eq. 4.16).

    [[1, 0, 0], [0, cosγ, sinγ], [0, −sinγ, cosγ]]; b₂ = A^γ·b₁.
    """
    return np.array(_roll(math.radians(finite_scalar("gamma_deg", gamma_deg)))).reshape(3, 3)


def _roll(gamma_rad: float) -> tuple[float, ...]:
    c, s = math.cos(gamma_rad), math.sin(gamma_rad)
    return (1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c)


def heading_matrix(psi_deg: float) -> np.ndarray:
    """R_ψ, the rotation about the vertical z by the heading ψ (not in the thesis).

    [[cosψ, sinψ, 0], [−sinψ, cosψ, 0], [0, 0, 1]]: takes north-east-down components to
    those of a level frame whose x points along the heading ψ (clockwise from north).
    The thesis handles heading in the horizontal plane by eq. 4.5 instead; this matrix
    completes the y-x sequence of eq. 4.18 to the usual z-y-x one, b = A·R_ψ·I.
    """
    return np.array(_heading(math.radians(finite_scalar("psi_deg", psi_deg)))).reshape(3, 3)


def _heading(psi_rad: float) -> tuple[float, ...]:
    c, s = math.cos(psi_rad), math.sin(psi_rad)
    return (c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0)


def _stacked(entries, name: str, angles_deg) -> np.ndarray:
    """The matrices ``entries`` of each angle (degrees), stacked: shape (N, 3, 3)."""
    angles = finite_array(name, angles_deg).ravel().tolist()
    return np.array([v for angle in angles for v in entries(math.radians(angle))],
                    dtype=float).reshape(len(angles), 3, 3)


def pitch_matrices(theta_deg) -> np.ndarray:
    """`pitch_matrix` of each pitch of ``theta_deg``, stacked: shape (N, 3, 3)."""
    return _stacked(_pitch, "theta_deg", theta_deg)


def roll_matrices(gamma_deg) -> np.ndarray:
    """`roll_matrix` of each roll of ``gamma_deg``, stacked: shape (N, 3, 3)."""
    return _stacked(_roll, "gamma_deg", gamma_deg)


def heading_matrices(psi_deg) -> np.ndarray:
    """`heading_matrix` of each heading of ``psi_deg``, stacked: shape (N, 3, 3)."""
    return _stacked(_heading, "psi_deg", psi_deg)


def earth2body_matrix(theta_deg: float, gamma_deg: float) -> np.ndarray:
    """A = A^γ·A^ϑ, earth (level) frame → aircraft frame, eq. 4.18.

    [[cosϑ, 0, −sinϑ],
     [sinγ·sinϑ, cosγ, sinγ·cosϑ],
     [sinϑ·cosγ, −sinγ, cosγ·cosϑ]]

    The thesis's product is right.  It calls A "symmetric"; it is not (A[0,1] = 0 while
    A[1,0] = sinγ·sinϑ).  A is orthogonal, which is why Aᵀ = A⁻¹.
    """
    return roll_matrix(gamma_deg) @ pitch_matrix(theta_deg)


def body2earth_matrix(theta_deg: float, gamma_deg: float) -> np.ndarray:
    """C = Aᵀ = A⁻¹, aircraft frame → earth (level) frame (eq. 4.19, corrected).

    [[cosϑ, sinγ·sinϑ, cosγ·sinϑ],
     [0, cosγ, −sinγ],
     [−sinϑ, sinγ·cosϑ, cosγ·cosϑ]]

    The matrix printed as eq. 4.19 is not this; see `body2earth_matrix_as_printed`.
    """
    return earth2body_matrix(theta_deg, gamma_deg).T


def body2earth_matrix_as_printed(theta_deg: float, gamma_deg: float) -> np.ndarray:
    """C exactly as eq. 4.19 prints it.  Kept for the errata; do not use it to level a field.

    [[cosγ·cosϑ, −sinγ, sinϑ·cosγ],
     [sinγ·cosϑ, cosγ, sinγ·sinϑ],
     [−sinϑ, 0, cosϑ]]

    This is A with its rows and columns both reversed (J·A·J, J the exchange matrix).
    It is a rotation (orthogonal, det +1) but not the inverse of A: it equals Aᵀ only
    when γ = 0, and C·A ≠ I whenever γ ≠ 0.  At ϑ = 0 it is a rotation about z by γ,
    i.e. it would turn a roll into a change of heading.
    """
    theta_rad = math.radians(finite_scalar("theta_deg", theta_deg))
    gamma_rad = math.radians(finite_scalar("gamma_deg", gamma_deg))
    ct, st = math.cos(theta_rad), math.sin(theta_rad)
    cg, sg = math.cos(gamma_rad), math.sin(gamma_rad)
    return np.array(
        [
            [cg * ct, -sg, st * cg],
            [sg * ct, cg, sg * st],
            [-st, 0.0, ct],
        ]
    )
