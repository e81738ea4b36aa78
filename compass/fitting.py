"""One least-squares engine with pluggable bases (after ``numpy.polynomial``).

A basis supplies only its design matrix and the names of its coefficients; the
engine validates the data, scales the columns, solves, and reports rank and
condition number.  Beside the stable solver stands the solution of the normal
equations exactly as eq. 6.4 prints them, so that the two can be compared.
"""

from __future__ import annotations

import math
import warnings
from abc import ABC, abstractmethod
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ._checks import finite_array, finite_scalar, whole_number
from .errors import IllConditionedWarning, InputError, UnderdeterminedFitError

__all__ = [
    "Basis",
    "PolynomialBasis",
    "HarmonicBasis",
    "ChebyshevBasis",
    "BasisCurve",
    "FittedCurve",
    "Fit",
    "fit",
    "normal_equations_matrix",
    "normal_equations_condition",
    "fit_normal_equations",
    "SolverComparison",
    "compare_polynomial_solvers",
    "ILL_CONDITIONED",
]

ILL_CONDITIONED = 1e-6 / np.finfo(float).eps  # ≈ 4.5e9
"""Condition number above which `fit` warns (`IllConditionedWarning`).

A least-squares solution by SVD is good to about cond · eps relative (small residuals):
above this the coefficients may keep fewer than six significant digits, the precision
appendix 2 prints.  The workbook's fits (order ≤ 6, column-scaled) stay below 1e6."""


class Basis(ABC):
    """A family of functions f_j(x); the fitted curve is Σ c_j·f_j(x)."""

    @property
    @abstractmethod
    def names(self) -> tuple[str, ...]:
        """Names of the coefficients, in the order of the design-matrix columns."""

    @abstractmethod
    def design_matrix(self, x: np.ndarray) -> np.ndarray:
        """The matrix of f_j(x_i), shape (len(x), len(names))."""

    @property
    def n_terms(self) -> int:
        return len(self.names)

    def column_scales(self, x: np.ndarray) -> np.ndarray:
        """Typical magnitude of each column, used to scale before solving.

        The default suits bases bounded by 1 (sines, cosines, Chebyshev).  Scaling by
        a typical magnitude, not by each column's actual norm, keeps a column that is
        zero up to rounding (sin 2ψ at 0°, 90°, 180°, 270°) from being blown up into a
        spurious independent direction.
        """
        return np.ones(self.n_terms)

    def evaluate(self, coefficients, x) -> np.ndarray:
        """Σ c_j·f_j(x) for each x."""
        return self.design_matrix(finite_array("x", x)) @ np.asarray(coefficients, dtype=float)

    def describe(self) -> str:
        return type(self).__name__


@dataclass(frozen=True)
class PolynomialBasis(Basis):
    """Powers 1, x, …, x^k of eq. 6.1 (x in the data's own units, degrees here)."""

    order: int

    def __post_init__(self) -> None:
        whole_number("polynomial order", self.order)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(f"p{j}" for j in range(self.order + 1))

    def design_matrix(self, x: np.ndarray) -> np.ndarray:
        return np.vander(np.asarray(x, dtype=float), self.order + 1, increasing=True)

    def column_scales(self, x: np.ndarray) -> np.ndarray:
        """(max |x|)^j: equivalent to fitting in x / max|x|, the usual cure for eq. 6.4."""
        reach = float(np.abs(x).max()) if len(x) else 1.0
        return (reach if reach > 0 else 1.0) ** np.arange(self.order + 1)

    def describe(self) -> str:
        return f"polynomial of order {self.order}"


@dataclass(frozen=True)
class HarmonicBasis(Basis):
    """The periodic terms of eq. 5.4: 1, sinψ, cosψ, sin2ψ, cos2ψ, … up to ``order``.

    Coefficients are named A, B, C, D, E, F, G as in the thesis (order ≤ 3), then
    S4, C4, … beyond.  ``pi`` converts degrees to radians.
    """

    order: int = 2
    pi: float = math.pi

    def __post_init__(self) -> None:
        whole_number("harmonic order", self.order)
        if not finite_scalar("pi", self.pi) > 0:
            raise InputError(f"pi (of degrees → radians) must be > 0, got {self.pi!r}")

    @property
    def names(self) -> tuple[str, ...]:
        letters = "ABCDEFG"
        names = ["A"]
        for k in range(1, self.order + 1):
            if k <= 3:
                names += [letters[2 * k - 1], letters[2 * k]]
            else:
                names += [f"S{k}", f"C{k}"]
        return tuple(names)

    def design_matrix(self, x: np.ndarray) -> np.ndarray:
        psi_rad = np.asarray(x, dtype=float) * (self.pi / 180.0)
        columns = [np.ones_like(psi_rad)]
        for k in range(1, self.order + 1):
            columns += [np.sin(k * psi_rad), np.cos(k * psi_rad)]
        return np.column_stack(columns)

    def describe(self) -> str:
        return f"harmonic series of order {self.order}"


@dataclass(frozen=True)
class ChebyshevBasis(Basis):
    """Chebyshev polynomials T_0 … T_k of x mapped from ``domain`` onto [−1, 1] (eq. 6.6)."""

    order: int
    domain: tuple[float, float] = (0.0, 360.0)

    def __post_init__(self) -> None:
        whole_number("Chebyshev order", self.order)
        if np.shape(self.domain) != (2,):
            raise InputError(f"Chebyshev domain must be a pair (low, high), got {self.domain!r}")
        low, high = (finite_scalar("Chebyshev domain bound", v) for v in self.domain)
        if not high > low:
            raise InputError(f"Chebyshev domain must be an increasing pair, got {self.domain!r}")

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(f"a{j}" for j in range(self.order + 1))

    def to_unit(self, x) -> np.ndarray:
        """Map x from the domain onto t ∈ [−1, 1]."""
        low, high = self.domain
        return (2.0 * np.asarray(x, dtype=float) - (low + high)) / (high - low)

    def design_matrix(self, x: np.ndarray) -> np.ndarray:
        return np.polynomial.chebyshev.chebvander(self.to_unit(x), self.order)

    def describe(self) -> str:
        return f"Chebyshev series of order {self.order}"


class BasisCurve:
    """Σ c_j·f_j(x) from a ``basis`` and its ``coefficients``: call it with x, name the c_j.

    Shared by every fitted curve (`Fit`, `compass.minimax.MinimaxFit`,
    `compass.chebyshev.ChebyshevSeries`); the subclass supplies the two attributes.
    """

    basis: Basis
    coefficients: np.ndarray

    def __call__(self, x) -> np.ndarray:
        return self.basis.evaluate(self.coefficients, x)

    def named(self) -> dict[str, float]:
        """Coefficient name → value, in basis order."""
        return dict(zip(self.basis.names, map(float, self.coefficients), strict=True))


class FittedCurve(BasisCurve):
    """A `BasisCurve` fitted to data, with its ``residuals`` y − curve at the points."""

    residuals: np.ndarray

    @property
    def rms(self) -> float:
        return float(np.sqrt(np.mean(self.residuals**2)))

    @property
    def max_abs_residual(self) -> float:
        return float(np.max(np.abs(self.residuals)))


@dataclass(frozen=True)
class Fit(FittedCurve):
    """A least-squares fit: coefficients in basis order and what the engine saw."""

    basis: Basis
    coefficients: np.ndarray
    rank: int
    condition_number: float
    residuals: np.ndarray

    @property
    def ill_conditioned(self) -> bool:
        """Whether ``condition_number`` is above `ILL_CONDITIONED`."""
        return self.condition_number > ILL_CONDITIONED


def _validated(x, y) -> tuple[np.ndarray, np.ndarray]:
    x = finite_array("x", x)
    y = finite_array("y", y)
    if x.ndim != 1 or x.shape != y.shape:
        raise InputError(f"x and y must be 1-D of equal length, got shapes {x.shape} and {y.shape}")
    return x, y


def fit(basis: Basis, x, y) -> Fit:
    """Least-squares fit of ``y`` on ``basis`` at ``x``, by SVD of the column-scaled matrix.

    Raises
    ------
    UnderdeterminedFitError
        When the data cannot determine every coefficient (rank < number of terms),
        e.g. a polynomial of order k through fewer than k + 1 distinct points.

    Warns
    -----
    IllConditionedWarning
        When the scaled design matrix's condition number is above `ILL_CONDITIONED`
        (e.g. a polynomial of order 14 through 25 headings); the fit is returned.
    """
    x, y = _validated(x, y)
    design = basis.design_matrix(x)
    scale = basis.column_scales(x)
    scaled = design / scale
    solution, _, rank, singular = np.linalg.lstsq(scaled, y, rcond=None)
    if rank < basis.n_terms:
        raise UnderdeterminedFitError(
            f"a {basis.describe()} has {basis.n_terms} coefficients but the {len(x)} points "
            f"determine only {rank}; lower the order or take more headings"
        )
    condition = float(singular[0] / singular[-1])
    result = Fit(basis, coefficients=solution / scale, rank=int(rank), condition_number=condition,
                 residuals=y - design @ (solution / scale))
    if result.ill_conditioned:
        warnings.warn(f"a {basis.describe()} through {len(x)} points: the scaled design matrix "
                      f"has condition number {condition:.1e}, so its coefficients may keep fewer "
                      "than six significant digits; lower the order",
                      IllConditionedWarning, stacklevel=2)
    return result


def normal_equations_matrix(x, order: int) -> np.ndarray:
    """The (k+1)×(k+1) matrix of power sums Σ x_i^(j+l) of eq. 6.4."""
    x = finite_array("x", x)
    powers = np.arange(order + 1)
    return np.array([[np.sum(x ** (j + m)) for m in powers] for j in powers])


def normal_equations_condition(x, order: int) -> float:
    """The condition number of eq. 6.4's matrix (`normal_equations_matrix`) for headings ``x``.

    It depends on the headings alone, which every student's swing of N headings shares:
    it is computed once per headings and order.
    """
    x = finite_array("x", x)
    return _condition_of_headings(x.tobytes(), order)


@lru_cache(maxsize=64)
def _condition_of_headings(x_bytes: bytes, order: int) -> float:
    return float(np.linalg.cond(normal_equations_matrix(np.frombuffer(x_bytes), order)))


def fit_normal_equations(x, y, order: int) -> Fit:
    """Polynomial fit solved exactly as eq. 6.4 prints it: p = M⁻¹·(Σ x^j·y).

    No scaling, so the condition number of M is the square of that of the raw
    design matrix (near 1e29 for order 6 in degrees); it is reported, not hidden, and
    not warned about: this is the thesis's printed method, solved only to be compared
    with `fit` (``ill_conditioned`` is True).
    """
    x, y = _validated(x, y)
    basis = PolynomialBasis(order)
    if len(np.unique(x)) <= order:
        raise UnderdeterminedFitError(
            f"a polynomial of order {order} needs at least {order + 1} distinct points, "
            f"got {len(np.unique(x))}; lower the order or take more headings"
        )
    matrix = normal_equations_matrix(x, order)
    right = np.array([np.sum(x**j * y) for j in range(order + 1)])
    coefficients = np.linalg.solve(matrix, right)
    condition = normal_equations_condition(x, order)
    residuals = y - basis.design_matrix(x) @ coefficients
    return Fit(basis, coefficients, order + 1, condition, residuals)


@dataclass(frozen=True)
class SolverComparison:
    """The stable fit beside the normal-equation fit of eq. 6.4."""

    stable: Fit
    normal: Fit
    max_relative_difference: float
    max_curve_difference: float


def compare_polynomial_solvers(x, y, order: int) -> SolverComparison:
    """Fit by both solvers and report how far apart coefficients and curves are."""
    stable = fit(PolynomialBasis(order), x, y)
    normal = fit_normal_equations(x, y, order)
    relative = np.abs(normal.coefficients - stable.coefficients) / np.maximum(
        np.abs(stable.coefficients), np.finfo(float).tiny
    )
    curve = np.max(np.abs(stable.residuals - normal.residuals))
    return SolverComparison(stable, normal, float(np.max(relative)), float(curve))
