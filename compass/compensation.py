"""The compensation table and its metrics (section 6.2, eq. 6.8–6.14).

The thesis's spreadsheet: fit a polynomial trendline y(ψ) to the swing's δ
(eq. 6.8), correct the reading K = ψ + δ to L = K − y (eq. 6.9), keep the
residual δk = L − ψ (eq. 6.10), and judge the result by eq. 6.11–6.14.  The
metrics are computed here the way the spreadsheet computed them (docs/errata.md, eq. 6.11–6.14),
and beside them the corrected definitions.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ._checks import finite_array
from .errors import InputError
from .fitting import (
    Fit,
    PolynomialBasis,
    SolverComparison,
    compare_polynomial_solvers,
    fit,
    normal_equations_condition,
)

__all__ = [
    "CompensationTable",
    "ThesisMetrics",
    "CorrectedMetrics",
    "Compensation",
    "compensation_table",
    "thesis_metrics",
    "corrected_metrics",
    "compensate",
    "max_determined_order",
]


@dataclass(frozen=True)
class CompensationTable:
    """Appendix 2 as arrays, one row per heading (degrees; ``dk2`` in degrees²)."""

    psi: np.ndarray
    delta: np.ndarray
    K: np.ndarray
    y: np.ndarray
    L: np.ndarray
    dk: np.ndarray
    dk2: np.ndarray

    COLUMNS = ("psi", "delta", "K", "y", "L", "dk", "dk2")

    def column(self, name: str) -> np.ndarray:
        return getattr(self, name)


@dataclass(frozen=True)
class ThesisMetrics:
    """Eq. 6.11–6.14 as the thesis's spreadsheet evaluated them.

    total_error : δc = (1/N)·Σδk², degrees² (printed as degrees) — eq. 6.11
    variance    : (1/N)·Σδ², the mean square of δ (not a variance about the mean) — eq. 6.12
    std_dev     : √variance, the RMS of δ — eq. 6.13
    efficiency  : 100·√δc/σ in %, what the published 7.8045 % is; eq. 6.14 prints σ/δc
    efficiency_as_printed : σ/δc, eq. 6.14 taken literally
    """

    n: int
    total_error: float
    variance: float
    std_dev: float
    efficiency: float
    efficiency_as_printed: float


@dataclass(frozen=True)
class CorrectedMetrics:
    """What eq. 6.11–6.14 should say, in honest units.

    residual_rms       : √(mean δk²), degrees
    residual_max       : max |δk|, degrees
    deviation_rms      : √(mean δ²), degrees
    deviation_std      : standard deviation of δ about its mean, degrees
    remaining_percent  : 100·residual_rms/deviation_rms — the share of the error left
    reduction_percent  : 100 − remaining_percent — how much the compensation removed
    """

    residual_rms: float
    residual_max: float
    deviation_rms: float
    deviation_std: float
    remaining_percent: float
    reduction_percent: float


@dataclass(frozen=True)
class Compensation:
    """A compensated swing: the fit, the table, both sets of metrics, the solver check."""

    order_requested: int
    order_used: int
    fit: Fit
    table: CompensationTable
    thesis: ThesisMetrics
    corrected: CorrectedMetrics

    @cached_property
    def solvers(self) -> SolverComparison:
        """The fit solved again by eq. 6.4's normal equations, beside the stable one.

        Solved when first asked for: an exercise shows only `normal_condition_number`.
        """
        return compare_polynomial_solvers(self.table.psi, self.table.delta, self.order_used)

    @property
    def normal_condition_number(self) -> float:
        """The condition number of eq. 6.4's matrix for these headings (``solvers.normal``'s)."""
        return normal_equations_condition(self.table.psi, self.order_used)

    @property
    def coefficients_descending(self) -> np.ndarray:
        """Trendline coefficients a…g of eq. 6.8 (x^k first), length order_used + 1."""
        return self.fit.coefficients[::-1].copy()

    def coefficients_x6_first(self, width: int = 7) -> np.ndarray:
        """The coefficients padded to ``width`` cells, highest power first, unused powers 0."""
        padded = np.zeros(width)
        padded[width - self.order_used - 1 :] = self.coefficients_descending
        return padded

    @property
    def order_reduced(self) -> bool:
        return self.order_used != self.order_requested


def compensation_table(psi_deg, delta_deg, trendline: Fit) -> CompensationTable:
    """Columns K, y, L, δk, δk² of appendix 2 for a fitted trendline (eq. 6.8–6.10)."""
    psi = finite_array("psi", psi_deg)
    delta = finite_array("delta", delta_deg)
    K = psi + delta
    y = trendline(psi)
    L = K - y
    dk = L - psi
    return CompensationTable(psi, delta, K, y, L, dk, dk**2)


def thesis_metrics(table: CompensationTable) -> ThesisMetrics:
    """Eq. 6.11–6.14 as the spreadsheet computed them (N = number of rows, 25 for 24 headings)."""
    n = len(table.psi)
    total_error = float(table.dk2.mean())
    variance = float((table.delta**2).mean())
    std_dev = float(np.sqrt(variance))
    efficiency = 100.0 * np.sqrt(total_error) / std_dev if std_dev > 0 else float("inf")
    as_printed = std_dev / total_error if total_error > 0 else float("inf")
    return ThesisMetrics(n, total_error, variance, std_dev, float(efficiency), float(as_printed))


def corrected_metrics(table: CompensationTable) -> CorrectedMetrics:
    """The metrics with the right names and units (see `CorrectedMetrics`)."""
    residual_rms = float(np.sqrt(table.dk2.mean()))
    deviation_rms = float(np.sqrt((table.delta**2).mean()))
    remaining = 100.0 * residual_rms / deviation_rms if deviation_rms > 0 else float("inf")
    return CorrectedMetrics(
        residual_rms=residual_rms,
        residual_max=float(np.abs(table.dk).max()),
        deviation_rms=deviation_rms,
        deviation_std=float(table.delta.std()),
        remaining_percent=float(remaining),
        reduction_percent=float(100.0 - remaining),
    )


def max_determined_order(psi_deg) -> int:
    """The highest polynomial order the distinct headings determine (points − 1)."""
    return len(set(finite_array("psi", psi_deg).tolist())) - 1  # 0.0 and -0.0 are one point


def compensate(psi_deg, delta_deg, order: int = 6, *, reduce_order: bool = False) -> Compensation:
    """Compensate a swing the thesis's way: polynomial trendline in degrees, eq. 6.8–6.14.

    Parameters
    ----------
    psi_deg, delta_deg : array_like, shape (n,)
        Reference (magnetic) headings ψ and the δ = K − ψ recorded at each, degrees.
    order : int
        Trendline order (6 in the thesis).
    reduce_order : bool
        When the headings cannot determine ``order`` (k ≥ n distinct points, the
        4-heading swing), lower the order to n − 1 instead of raising
        `UnderdeterminedFitError`; ``order_used`` records what was done.
    """
    psi = finite_array("psi", psi_deg)
    delta = finite_array("delta", delta_deg)
    if psi.shape != delta.shape or psi.ndim != 1:
        raise InputError(f"psi and delta must be 1-D of equal length, got {psi.shape}, {delta.shape}")
    order_used = order
    if reduce_order:
        order_used = min(order, max_determined_order(psi))
    trendline = fit(PolynomialBasis(order_used), psi, delta)
    table = compensation_table(psi, delta, trendline)
    return Compensation(
        order_requested=order,
        order_used=order_used,
        fit=trendline,
        table=table,
        thesis=thesis_metrics(table),
        corrected=corrected_metrics(table),
    )
