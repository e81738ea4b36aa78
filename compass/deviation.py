"""Deviation of the compass: the error model of section 5 and simulated swings.

The thesis models the compass error at heading ψ as (eq. 5.4)

    δ = A + B sinψ + C cosψ + D sin2ψ + E cos2ψ + F sin3ψ + G cos3ψ,

with ψ the magnetic heading of the swing's reference and δ = K − ψ the error of the
compass reading K (compass − reference, so K = ψ + δ; docs/theory.md).  The thesis calls
δ "east positive", which its own K = ψ + δ contradicts (erratum text-6.2-reading-sign):
a positive δ reads high.  Its spreadsheet turned degrees into radians
with π ≈ 3.14; ``pi`` is therefore a parameter here (appendix 2; docs/errata.md, text-6.2-pi-3.14).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from functools import lru_cache

import numpy as np

from ._checks import finite_array, finite_scalar, whole_number
from .errors import InputError

__all__ = [
    "DeviationCoefficients",
    "THESIS_COEFFICIENTS",
    "THESIS_PI",
    "to_radians",
    "hard_iron_deg",
    "soft_iron_deg",
    "near_source_deg",
    "deviation_deg",
    "swing_headings_deg",
    "Swing",
    "simulate_swing",
    "GRID_DEG",
]

GRID_DEG = np.arange(0.0, 360.0, 1.0)
"""The held-out grid of headings 0°, 1°, …, 359°, on which a fitted curve is judged."""

THESIS_PI = 3.14
"""The value of π the thesis's spreadsheet used to turn degrees into radians."""


@dataclass(frozen=True)
class DeviationCoefficients:
    """Coefficients A..G of eq. 5.4, in degrees.

    A: sensor housing (section 5.1); B, C: hard iron (eq. 5.1);
    D, E: soft iron (eq. 5.2); F, G: a field source near the sensors (eq. 5.3).
    """

    A: float = 0.0
    B: float = 0.0
    C: float = 0.0
    D: float = 0.0
    E: float = 0.0
    F: float = 0.0
    G: float = 0.0

    def __post_init__(self) -> None:
        for item in fields(self):
            finite_scalar(f"deviation coefficient {item.name}", getattr(self, item.name))

    def as_dict(self) -> dict[str, float]:
        return {item.name: float(getattr(self, item.name)) for item in fields(self)}

    @classmethod
    def names(cls) -> tuple[str, ...]:
        return tuple(item.name for item in fields(cls))


THESIS_COEFFICIENTS = DeviationCoefficients(A=1.0, B=-4.0, C=2.0, D=1.0, E=0.5)
"""The coefficients that reproduce the δ column of appendix 2 (with π = 3.14)."""


def to_radians(angle_deg, pi: float = math.pi) -> np.ndarray:
    """Degrees to radians as ``angle·pi/180``; the thesis's table used ``pi = 3.14``."""
    return finite_array("angle", angle_deg) * (finite_scalar("pi", pi) / 180.0)


def hard_iron_deg(psi_deg, B: float, C: float, pi: float = math.pi) -> np.ndarray:
    """Hard-iron deviation δt = B sinψ + C cosψ (eq. 5.1), degrees."""
    psi_rad = to_radians(psi_deg, pi)
    return B * np.sin(psi_rad) + C * np.cos(psi_rad)


def soft_iron_deg(psi_deg, D: float, E: float, pi: float = math.pi) -> np.ndarray:
    """Soft-iron deviation δm = D sin2ψ + E cos2ψ (eq. 5.2), degrees."""
    psi_rad = to_radians(psi_deg, pi)
    return D * np.sin(2 * psi_rad) + E * np.cos(2 * psi_rad)


def near_source_deg(psi_deg, F: float, G: float, pi: float = math.pi) -> np.ndarray:
    """Deviation of a field source close to the sensors δn = F sin3ψ + G cos3ψ (eq. 5.3)."""
    psi_rad = to_radians(psi_deg, pi)
    return F * np.sin(3 * psi_rad) + G * np.cos(3 * psi_rad)


def deviation_deg(
    psi_deg, coefficients: DeviationCoefficients, pi: float = math.pi
) -> np.ndarray:
    """Total deviation δ(ψ) of eq. 5.4, degrees: K − ψ, positive when the compass reads high.

    Parameters
    ----------
    psi_deg : array_like, shape (n,)
        Magnetic headings ψ of the reference, degrees.
    coefficients : DeviationCoefficients
        A..G in degrees.
    pi : float
        The π used for degrees → radians (3.14 reproduces the thesis).
    """
    c = coefficients
    return (
        c.A
        + hard_iron_deg(psi_deg, c.B, c.C, pi)
        + soft_iron_deg(psi_deg, c.D, c.E, pi)
        + near_source_deg(psi_deg, c.F, c.G, pi)
    )


def swing_headings_deg(n_headings: int) -> np.ndarray:
    """Headings of a swing at ``n_headings`` equally spaced points, 0° to 360° inclusive.

    The thesis's "24-point" swing is 0°, 15°, …, 360°: 25 rows, both ends kept.
    """
    n_headings = whole_number("number of headings", n_headings, low=1)
    if 360 % n_headings:
        raise InputError(
            f"number of headings must divide 360 (e.g. 4, 8, 12, 24), got {n_headings}"
        )
    return _headings(n_headings).copy()


@lru_cache(maxsize=32)
def _headings(n_headings: int) -> np.ndarray:
    return np.linspace(0.0, 360.0, n_headings + 1)


@dataclass(frozen=True)
class Swing:
    """A compass swing: reference (magnetic) headings ψ and the δ = K − ψ recorded at each (degrees).

    ``noise_deg`` is the measurement noise included in ``delta_deg`` (zeros when none).
    """

    psi_deg: np.ndarray
    delta_deg: np.ndarray
    noise_deg: np.ndarray

    @property
    def n_headings(self) -> int:
        """The number of distinct headings (rows minus the repeated 360°)."""
        return len(self.psi_deg) - 1


def simulate_swing(
    n_headings: int,
    coefficients: DeviationCoefficients,
    pi: float = math.pi,
    noise_std_deg: float = 0.0,
    seed: int | list[int] | None = None,
) -> Swing:
    """Simulate a swing from eq. 5.4, optionally with Gaussian measurement noise.

    The noise is drawn from ``numpy.random.default_rng(seed)``; the same seed gives
    the same swing.
    """
    psi = swing_headings_deg(n_headings)
    delta = deviation_deg(psi, coefficients, pi)
    noise_std_deg = finite_scalar("noise standard deviation", noise_std_deg)
    if noise_std_deg < 0:
        raise InputError(f"noise standard deviation must be >= 0, got {noise_std_deg}")
    noise = np.zeros_like(delta)
    if noise_std_deg > 0:
        noise = np.random.default_rng(seed).normal(0.0, noise_std_deg, size=delta.shape)
    return Swing(psi_deg=psi, delta_deg=delta + noise, noise_deg=noise)
