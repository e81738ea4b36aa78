"""The closed set of quantities a ledger entry can hold, and what grading needs of each.

Every registered formula names one of `QUANTITIES` (`workbook.writing.layout.Sheet.formula`
refuses any other name), so the tolerance of a cell follows from its quantity's *kind*
(a key of `workbook.classwork.grading.TOLERANCES`), never from the spelling of its defined name.
A coefficient's quantity also says the basis it multiplies, because the absolute floor
of its tolerance depends on how large that basis gets over a swing (ψ from 0° to 360°):
ψ^k reaches 360^k, a sine, a cosine or a Chebyshev polynomial T_k(u), |u| ≤ 1, at most 1.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Quantity", "QUANTITIES", "TRENDLINE_DEGREE", "quantity_named", "is_quantity"]

TRENDLINE_DEGREE = 6
"""The degree of the swing's trendline, eq. 6.8: its coefficients run x⁶ first to x⁰."""

_PSI_MAX_DEG = 360.0

BASES = ("", "psi_power", "harmonic", "chebyshev")
"""What a coefficient multiplies: powers of ψ in degrees (x⁶ first, as LINEST returns
them), sines and cosines of multiples of ψ, Chebyshev polynomials of ψ mapped onto
[−1, 1]; '' for a quantity that is no coefficient."""


@dataclass(frozen=True)
class Quantity:
    """One kind of number a workbook computes.

    name  : what the ledger entry holds ('heading', 'residual_sq', …)
    kind  : its tolerance class, a key of `workbook.classwork.grading.TOLERANCES`
    unit  : its unit as the sheet shows it ('°', '°²', 'A/m', …; '' for a pure number)
    basis : for a coefficient, the functions it multiplies (`BASES`), else ''
    """

    name: str
    kind: str
    unit: str = ""
    basis: str = ""

    def __post_init__(self) -> None:
        if self.basis not in BASES:
            raise ValueError(f"quantity {self.name!r}: unknown basis {self.basis!r}")
        if bool(self.basis) != (self.kind == "coefficient"):
            raise ValueError(f"quantity {self.name!r}: a coefficient, and only one, has a basis")

    def power(self, index: int) -> int:
        """The power of ψ a trendline coefficient at position ``index`` multiplies
        (x⁶ first: index 0 → 6); 0 for any other quantity."""
        return TRENDLINE_DEGREE - index if self.basis == "psi_power" else 0

    def basis_max(self, index: int) -> float:
        """The largest magnitude the basis function of the coefficient at ``index``
        reaches over ψ = 0…360°: 360^k for ψ^k, 1 for a harmonic or Chebyshev term."""
        return _PSI_MAX_DEG ** self.power(index) if self.basis == "psi_power" else 1.0


def _table(*quantities: Quantity) -> dict[str, Quantity]:
    return {q.name: q for q in quantities}


QUANTITIES: dict[str, Quantity] = _table(
    # angles in degrees
    Quantity("heading", "angle", "°"),
    Quantity("deviation", "angle", "°"),
    Quantity("residual", "angle", "°"),
    Quantity("angle", "angle", "°"),
    Quantity("attitude", "angle", "°"),
    Quantity("residual_sq", "angle_squared", "°²"),
    # coefficients of a fitted deviation curve
    Quantity("coefficient", "coefficient", "°/°^k", "psi_power"),
    Quantity("harmonic_coefficient", "coefficient", "°", "harmonic"),
    Quantity("chebyshev_coefficient", "coefficient", "°", "chebyshev"),
    # the swing's metrics, eq. 6.11–6.14 and the corrected ones
    Quantity("total_error", "metric", "°²"),
    Quantity("variance", "metric", "°²"),
    Quantity("std_dev", "metric", "°"),
    Quantity("efficiency", "metric", "%"),
    Quantity("efficiency_printed", "metric"),
    Quantity("residual_rms", "metric", "°"),
    Quantity("residual_max", "metric", "°"),
    Quantity("deviation_std", "metric", "°"),
    Quantity("reduction", "metric", "%"),
    Quantity("percent", "metric", "%"),
    # statistics of the Methods and Calibration sheets' fits, computed, never typed
    Quantity("fit_rms", "other", "°"),
    Quantity("fit_max", "other", "°"),
    # rotation matrices, field, sensor
    Quantity("matrix", "unit"),
    Quantity("field", "physical", "A/m"),
    Quantity("voltage", "physical", "mV"),
    Quantity("sensitivity", "physical", "(mV/V)/(kA/m)"),
    Quantity("acceleration", "physical", "m/s²"),
    Quantity("calibration", "other"),
    Quantity("count", "other"),
    Quantity("erratum", "other"),
)
"""Every quantity a ledger entry can hold, by name."""


def is_quantity(name: str) -> bool:
    return name in QUANTITIES


def quantity_named(name: str) -> Quantity:
    """The `Quantity` called ``name``.

    Raises
    ------
    ValueError
        If ``name`` is none of `QUANTITIES` (a builder's slip: add it there, with its kind).
    """
    try:
        return QUANTITIES[name]
    except KeyError:
        raise ValueError(f"unknown quantity {name!r}; use one of "
                         f"{', '.join(sorted(QUANTITIES))} (workbook/writing/quantities.py)") from None
