"""A 3-D iron model: hard and soft iron acting on the earth's field, and the deviation they cause.

Body frame x nose, y right wing, z down (`compass.attitude`).  The field the sensors
measure is

    b = (I + S)·b_earth + h,

b_earth the earth's field in body axes (`compass.heading.simulate_body_field`), S a 3×3
soft-iron matrix (field induced in the aircraft's iron, proportional to the field it
sits in), h the hard-iron vector (permanent magnetism, fixed to the airframe).  The
aircraft is level; the heading chain is `compass.heading.heading_from_attitude_deg`
(ψ' = atan2(−b_y, b_x) when level).

Which coefficients they produce (Archibald Smith's analysis; NGA Pub. 226,
*Handbook of Magnetic Compass Adjustment*, ch. III; Admiralty Manual of Navigation).
Write I + S = [[1+a, b, c], [d, 1+e, f], [g, h', 1+k]] (Poisson's parameters), h =
(P, Q, R), H and Z the earth's horizontal and vertical (down) field, ζ the magnetic
heading.  Level, b_earth = (H cosζ, −H sinζ, Z), and

    b_x = (1+a)H cosζ − bH sinζ + cZ + P,    b_y = dH cosζ − (1+e)H sinζ + fZ + Q.

The navigator's deviation d = ζ − ζ' (magnetic − compass, east positive) then obeys,
exactly (sin(ζ − ζ') ∝ b_x sinζ + b_y cosζ, cos(ζ − ζ') ∝ b_x cosζ − b_y sinζ):

    tan d = (𝔄 + 𝔅 sinζ + ℭ cosζ + 𝔇 sin2ζ + 𝔈 cos2ζ)
            / (1 + 𝔅 cosζ − ℭ sinζ + 𝔇 cos2ζ − 𝔈 sin2ζ),

    λ = 1 + (a + e)/2,  𝔄 = (d − b)/(2λ),  𝔅 = (cZ + P)/(λH),  ℭ = (fZ + Q)/(λH),
    𝔇 = (a − e)/(2λ),   𝔈 = (b + d)/(2λ).

So, to first order in the small quantities (A ≈ 𝔄 in radians, …):

* hard iron P, Q (and vertical soft iron c, f induced by Z — the Flinders-bar part)
  → B, C, the semicircular deviation (eq. 5.1);
* the symmetric part of horizontal soft iron, a − e and b + d → D, E, the quadrantal
  deviation (eq. 5.2);
* its antisymmetric part d − b → A, a constant (section 5.1 puts A on the housing
  only); a + e only scales the field (λ); R and the z row act on nothing when level.

The thesis's δ = compass − magnetic is −d: its A..E are the negatives of these.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ._checks import finite_array, finite_scalar
from .attitude import accelerations, heading_matrices, pitch_matrices, roll_matrices
from .correction import wrap_180
from .deviation import DeviationCoefficients
from .errors import InputError, ZeroHorizontalFieldError
from .field import THESIS_INCLINATION_DEG, earth_field_vector
from .fitting import Fit, HarmonicBasis, fit
from .harmonic import CONVENTIONS
from .heading import HORIZONTAL_FIELD_REL_TOL, simulate_body_field

__all__ = [
    "IronModel",
    "SmithParameters",
    "measured_field",
    "measured_fields",
    "compass_heading_deg",
    "deviation_curve_deg",
    "smith_parameters",
    "exact_deviation_deg",
    "approximate_coefficients",
    "fit_iron_deviation",
    "CalibrationRun",
    "symmetric_soft_iron",
    "simulate_calibration_run",
]


@dataclass(frozen=True)
class IronModel:
    """Hard iron h (3,), in the unit of the earth's field, and soft iron S (3, 3), dimensionless."""

    hard_iron: tuple[float, float, float] = (0.0, 0.0, 0.0)
    soft_iron: tuple[tuple[float, float, float], ...] = field(
        default=((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)))

    def __post_init__(self) -> None:
        h = finite_array("hard iron", self.hard_iron)
        s = finite_array("soft iron", self.soft_iron)
        if h.shape != (3,) or s.shape != (3, 3):
            raise InputError(f"hard iron must be 3 numbers and soft iron 3×3, got {h.shape}, {s.shape}")
        if abs(np.linalg.det(np.eye(3) + s)) < 1e-9:
            raise InputError("I + S is singular: the soft iron would cancel the field")

    @property
    def h(self) -> np.ndarray:
        return np.asarray(self.hard_iron, dtype=float)

    @property
    def S(self) -> np.ndarray:
        return np.asarray(self.soft_iron, dtype=float)


def measured_field(heading_deg: float, model: IronModel, total: float = 1.0,
                   inclination_deg: float = THESIS_INCLINATION_DEG) -> np.ndarray:
    """b = (I + S)·b_earth + h for a level aircraft at magnetic heading ``heading_deg``."""
    earth = simulate_body_field(heading_deg, 0.0, 0.0, total, inclination_deg)
    return (np.eye(3) + model.S) @ earth + model.h


def measured_fields(heading_deg, model: IronModel, total: float = 1.0,
                    inclination_deg: float = THESIS_INCLINATION_DEG) -> np.ndarray:
    """`measured_field` at many headings at once: rows b = (I + S)·R_ψ·I_earth + h.

    Level, R_ψ·(H, 0, Z) = (H cos ψ, −H sin ψ, Z) (`compass.attitude.heading_matrix`).
    """
    psi_rad = np.radians(np.atleast_1d(finite_array("heading", heading_deg)))
    earth = earth_field_vector(total, inclination_deg)
    level = np.column_stack([earth[0] * np.cos(psi_rad), -earth[0] * np.sin(psi_rad),
                             np.full(psi_rad.shape, earth[2])])
    return level @ (np.eye(3) + model.S).T + model.h


def compass_heading_deg(heading_deg, model: IronModel, total: float = 1.0,
                        inclination_deg: float = THESIS_INCLINATION_DEG) -> np.ndarray:
    """What the compass reads at each magnetic heading: ψ = atan2(−b_y, b_x) of the level
    measured field (the heading chain of `compass.heading` with pitch and roll zero)."""
    b = measured_fields(heading_deg, model, total, inclination_deg)
    horizontal = np.hypot(b[:, 0], b[:, 1])
    if np.any(horizontal <= HORIZONTAL_FIELD_REL_TOL * np.linalg.norm(b, axis=1)):
        raise ZeroHorizontalFieldError("the measured horizontal field is (nearly) zero at some "
                                       "heading: the compass heading is undefined there")
    return np.mod(np.degrees(np.arctan2(-b[:, 1], b[:, 0])), 360.0)


def deviation_curve_deg(heading_deg, model: IronModel, total: float = 1.0,
                        inclination_deg: float = THESIS_INCLINATION_DEG) -> np.ndarray:
    """The thesis's δ = compass − magnetic heading, reduced to [−180°, 180°), degrees."""
    psi = np.atleast_1d(finite_array("heading", heading_deg))
    return wrap_180(compass_heading_deg(psi, model, total, inclination_deg) - psi)


@dataclass(frozen=True)
class SmithParameters:
    """λ and Smith's exact coefficients 𝔄..𝔈 (dimensionless; module docstring)."""

    lam: float
    A: float
    B: float
    C: float
    D: float
    E: float


def smith_parameters(model: IronModel, total: float = 1.0,
                     inclination_deg: float = THESIS_INCLINATION_DEG) -> SmithParameters:
    """λ, 𝔄, 𝔅, ℭ, 𝔇, 𝔈 from Poisson's parameters and the earth's H and Z.

    Raises
    ------
    ZeroHorizontalFieldError
        If the earth's horizontal field is (nearly) zero (total 0, inclination ±90°).
    """
    H, _, Z = earth_field_vector(total, inclination_deg)
    if H <= HORIZONTAL_FIELD_REL_TOL * math.hypot(H, Z):
        raise ZeroHorizontalFieldError(
            f"the earth's horizontal field H = {H!r} (total {total!r}, inclination "
            f"{inclination_deg!r}°) is (nearly) zero: Smith's coefficients divide by it"
        )
    (a, b, c), (d, e, f), _ = model.S.tolist()
    P, Q, _ = model.h.tolist()
    lam = 1.0 + (a + e) / 2.0
    return SmithParameters(lam, (d - b) / (2 * lam), (c * Z + P) / (lam * H),
                           (f * Z + Q) / (lam * H), (a - e) / (2 * lam), (b + d) / (2 * lam))


def exact_deviation_deg(heading_deg, model: IronModel, total: float = 1.0,
                        inclination_deg: float = THESIS_INCLINATION_DEG) -> np.ndarray:
    """δ = compass − magnetic from Smith's exact tan formula (the negative of his d)."""
    psi_rad = np.radians(finite_array("heading", heading_deg))
    p = smith_parameters(model, total, inclination_deg)
    s1, c1, s2, c2 = np.sin(psi_rad), np.cos(psi_rad), np.sin(2 * psi_rad), np.cos(2 * psi_rad)
    numerator = p.A + p.B * s1 + p.C * c1 + p.D * s2 + p.E * c2
    denominator = 1.0 + p.B * c1 - p.C * s1 + p.D * c2 - p.E * s2
    return -np.degrees(np.arctan2(numerator, denominator))


def approximate_coefficients(model: IronModel, total: float = 1.0,
                             inclination_deg: float = THESIS_INCLINATION_DEG,
                             convention: str = "thesis") -> DeviationCoefficients:
    """The approximate coefficients A..E in degrees: arcsin of 𝔄..𝔈 (Pub. 226 ch. III).

    ``convention`` ``"navigator"`` gives them for d = magnetic − compass (Smith's sign),
    ``"thesis"`` for δ = compass − magnetic (their negatives).

    Raises
    ------
    InputError
        For an unknown convention, or a Smith coefficient beyond ±1 (no arcsin).
    """
    if convention not in CONVENTIONS:
        raise InputError(f"convention must be one of {', '.join(CONVENTIONS)}, got {convention!r}")
    p = smith_parameters(model, total, inclination_deg)
    sign = -1.0 if convention == "thesis" else 1.0
    smith = {"A": p.A, "B": p.B, "C": p.C, "D": p.D, "E": p.E}
    beyond = [name for name, v in smith.items() if abs(v) > 1.0]
    if beyond:
        raise InputError(
            f"Smith's coefficient {beyond[0]} = {smith[beyond[0]]:.4g} exceeds 1: the iron is "
            "too strong for the approximate coefficients; use exact_deviation_deg"
        )
    values = [sign * math.degrees(math.asin(v)) for v in smith.values()]
    return DeviationCoefficients(*values)


def fit_iron_deviation(model: IronModel, order: int = 3, total: float = 1.0,
                       inclination_deg: float = THESIS_INCLINATION_DEG,
                       step_deg: float = 1.0) -> Fit:
    """Harmonic least-squares fit (one engine, true π) of the deviation every ``step_deg``.

    Raises
    ------
    InputError
        For a step outside (0°, 360°], or too coarse for ``order`` (UnderdeterminedFitError).
    """
    step = finite_scalar("step_deg", step_deg)
    if not 0.0 < step <= 360.0:
        raise InputError(f"step_deg must lie in (0°, 360°], got {step_deg!r}")
    psi = np.arange(0.0, 360.0, step)
    return fit(HarmonicBasis(order), psi, deviation_curve_deg(psi, model, total, inclination_deg))


@dataclass(frozen=True)
class CalibrationRun:
    """A simulated 3-D calibration: the sensor turned through ``heading``, ``pitch`` and
    ``roll`` (degrees), the magnetometer's ``samples`` (N, 3) with noise, the accelerometer's
    ``a_x``, ``a_y`` (eq. 4.8, 4.12), and the noise standard deviation per axis."""

    samples: np.ndarray
    heading: np.ndarray
    pitch: np.ndarray
    roll: np.ndarray
    a_x: np.ndarray
    a_y: np.ndarray
    noise_std: float


def _body_fields(heading, pitch, roll, total: float, inclination_deg: float) -> np.ndarray:
    """`compass.heading.simulate_body_field` at many attitudes, as (N, 3, 1) columns.

    The same matrices and the same products, A^γ·A^ϑ, then ·R_ψ, then ·I, each of
    them a stack multiplied matrix by matrix in one call, so the numbers are those of
    the one-attitude function to the bit.
    """
    return (roll_matrices(roll) @ pitch_matrices(pitch) @ heading_matrices(heading)
            @ earth_field_vector(total, inclination_deg)[:, None])


def symmetric_soft_iron(xx: float, yy: float, zz: float, xy: float, xz: float,
                        yz: float) -> tuple[tuple[float, float, float], ...]:
    """A symmetric soft-iron matrix S from its six elements (the form an ellipsoid fit
    recovers exactly: a rotation, the antisymmetric part, is invisible to it)."""
    return ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


def simulate_calibration_run(model: IronModel, n_samples: int, *, total: float = 1.0,
                             inclination_deg: float = THESIS_INCLINATION_DEG,
                             noise_std: float = 0.0, max_tilt_deg: float = 60.0,
                             seed=0) -> CalibrationRun:
    """Readings b = (I + S)·b_earth + h + noise over random attitudes.

    Heading uniform over 0…360°, pitch uniform within ±min(max_tilt, 85°) and roll within
    ±max_tilt (up to 180°: a sensor tumbled by hand covers the whole sphere; an aircraft
    on the ground much less).  Noise is Gaussian, ``noise_std`` per axis, in the unit of
    ``total``.  ``seed`` seeds ``numpy.random.default_rng``.

    Raises
    ------
    InputError
        For fewer than one sample, a negative noise or a tilt outside (0°, 180°].
    """
    if isinstance(n_samples, bool) or not isinstance(n_samples, int | np.integer) or n_samples < 1:
        raise InputError(f"n_samples must be a whole number >= 1, got {n_samples!r}")
    noise = finite_scalar("noise_std", noise_std)
    tilt = finite_scalar("max_tilt_deg", max_tilt_deg)
    if noise < 0:
        raise InputError(f"noise_std must be >= 0, got {noise_std!r}")
    if not 0.0 < tilt <= 180.0:
        raise InputError(f"max_tilt_deg must lie in (0°, 180°], got {max_tilt_deg!r}")
    rng = np.random.default_rng(seed)
    heading = rng.uniform(0.0, 360.0, n_samples)
    pitch = rng.uniform(-min(tilt, 85.0), min(tilt, 85.0), n_samples)
    roll = rng.uniform(-tilt, tilt, n_samples)
    samples = (np.eye(3) + model.S) @ _body_fields(heading, pitch, roll, total, inclination_deg)
    samples = samples[:, :, 0] + model.h + noise * rng.standard_normal((n_samples, 3))
    acc = np.array([accelerations(theta, gamma)  # as Python floats: the same numbers, read faster
                    for theta, gamma in zip(pitch.tolist(), roll.tolist(), strict=True)])
    return CalibrationRun(samples, heading, pitch, roll, acc[:, 0], acc[:, 1], noise)
