"""3-D calibration of a three-axis magnetometer: an ellipsoid fitted to raw readings.

Turned through many attitudes, a magnetometer with hard iron V and soft iron W reads
b = W·b_e + V, with |b_e| = B in every attitude: the readings lie on the ellipsoid
(b − V)ᵀ·A·(b − V) = B², A = W⁻ᵀW⁻¹ (NXP AN4246, T. Ozyagcilar, *Calibrating an
eCompass in the Presence of Hard- and Soft-Iron Interference*, Rev. 4.0, 2015,
sections 2 and 4).  The same quantities are MATLAB ``magcal``'s ``b`` (our V), ``A``
(our W⁻¹, applied to row vectors as C = (D − b)·A; symmetric, so the same matrix) and
``expmfs`` (our B), and ArduPilot's CompassCalibrator offsets (−V), diagonals and
off-diagonals (W⁻¹) and radius (B).

The fit is linear least squares on the quadric, written so that a spreadsheet's LINEST
does it.  The general quadric bᵀMb + pᵀb + q = 0 is scaled to trace M = 3 (never 0 for
an ellipsoid) and, with r = x² + y² + z², rewritten as the regression

    r = c₁(x² + y² − 2z²) + c₂(x² − 2y² + z²) + c₃xy + c₄xz + c₅yz + c₆x + c₇y + c₈z + c₀

(9 unknowns: the 10-element fit less its scale), from which
M = [[1 − c₁ − c₂, −c₃/2, −c₄/2], [·, 1 − c₁ + 2c₂, −c₅/2], [·, ·, 1 + 2c₁ − c₂]],
p = −(c₆, c₇, c₈), q = −c₀; the centre V = −½M⁻¹p; k = VᵀMV − q; A = M/det(M)^⅓
(unit determinant, AN4246 section 5) and B = √k / det(M)^⅙.  The 4-element fit
(hard iron and B only, W⁻¹ = I) is r = c₆x + c₇y + c₈z + c₀: V = (c₆, c₇, c₈)/2 and
B = √(c₀ + |V|²) (AN4246 section 6).

W⁻¹ is the symmetric square root of A, which a spreadsheet has no function for.  It
is computed by the Denman–Beavers iteration Y₀ = A, Z₀ = I,
Y ← (Y + Z⁻¹)/2, Z ← (Z + Y⁻¹)/2 (both from the previous pair), which converges
quadratically to Y = A^½, Z = A^-½ using only matrix inverses (MINVERSE) — the sheet
runs the same `SQRT_ITERATIONS` steps.  An ellipsoid determines W⁻¹ only up to a
rotation; the symmetric root is the one nearest the identity, exact when the true
soft iron is symmetric.  An antisymmetric part of the soft iron is a rotation of the
field, which no calibration by magnitudes can see: it remains as a constant heading
error (the thesis's coefficient A, section 5.1), which a swing still has to find.

The fit error is AN4246's, as NXP's reference implementation of the note computes it
(the fUpdateCalibration4INV/7EIG/10EIG routines of its sensor-fusion library): ε = 100 %·√(Σrᵢ²/N) / (2B²) with rᵢ = |W⁻¹(bᵢ − V)|² − B²
(scale-free: the quadric's own residuals give the same ε); since |c|² − B² ≈ 2B(|c| − B),
ε is about the relative RMS error of the corrected magnitude.  ArduPilot's fitness,
the RMS of |c| − B in the field's unit, is given beside it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import cached_property

import numpy as np

from ._checks import finite_array, read_utf8_text
from .errors import DegenerateSamplesError, InputError, PoorCoverageError, TooFewSamplesError

__all__ = [
    "ELEMENTS",
    "SQRT_ITERATIONS",
    "PLANARITY_LIMIT",
    "MIN_COVERAGE",
    "Calibration",
    "design_matrix",
    "denman_beavers",
    "direction_coverage",
    "planarity",
    "quadric_from_coefficients",
    "fit_ellipsoid",
    "fit_error_percent",
    "level_heading_deg",
    "SWING_HEADINGS",
    "SWING_ORDER",
    "SAMPLE_DECIMALS",
    "CalibrationStudy",
    "iron_model",
    "solve_calibration",
    "tilted_errors_deg",
    "SampleFile",
    "parse_samples_csv",
    "read_samples_csv",
    "tilt_range_deg",
]

ELEMENTS = (4, 10)
"""The fits offered: 4 elements (V, B) and 10 (V, symmetric W⁻¹, B), as AN4246 names them."""

SQRT_ITERATIONS = 8
"""Denman–Beavers steps: from A with eigenvalues within [1/4, 4] the 8th step is exact to
rounding (quadratic convergence); `fit_ellipsoid` refuses a result that has not converged."""

PLANARITY_LIMIT = 0.05
"""Smallest over largest singular value of the centred samples below which they count as
lying in one plane (a level swing gives ~σ/B)."""

MIN_COVERAGE = 0.05
"""Least `direction_coverage` for a 10-element fit (1 = the whole sphere, 0 = a plane)."""

_SQRT_TOLERANCE = 1e-12


@dataclass(frozen=True)
class Calibration:
    """An ellipsoid (or sphere) fit of ``n_samples`` readings.

    offset             V (3,), the hard iron, in the readings' unit
    soft_iron_inverse  W⁻¹ (3, 3), symmetric, unit determinant (I for the 4-element fit)
    field_strength     B, the corrected field's magnitude
    fit_error_percent  AN4246's ε
    fitness            ArduPilot's RMS of |c| − B, in the readings' unit
    coverage           `direction_coverage` of the corrected directions
    coefficients       c₁ … c₈ (0 where the fit has none) and, last, c₀
    quadric            M (3, 3), trace 3;  ``ellipsoid`` A = M/det(M)^⅓
    """

    elements: int
    offset: np.ndarray
    soft_iron_inverse: np.ndarray
    field_strength: float
    fit_error_percent: float
    fitness: float
    coverage: float
    coefficients: np.ndarray
    quadric: np.ndarray
    ellipsoid: np.ndarray
    n_samples: int

    def correct(self, samples) -> np.ndarray:
        """c = W⁻¹(b − V) for every row of ``samples``."""
        b = np.atleast_2d(finite_array("samples", samples))
        return (b - self.offset) @ self.soft_iron_inverse.T

    def as_dict(self) -> dict:
        return {
            "elements": self.elements,
            "samples": self.n_samples,
            "offset": self.offset.tolist(),
            "soft_iron_inverse": self.soft_iron_inverse.tolist(),
            "field_strength": self.field_strength,
            "fit_error_percent": self.fit_error_percent,
            "fitness": self.fitness,
            "coverage": self.coverage,
        }


def _samples(samples) -> np.ndarray:
    b = finite_array("samples", samples)
    if b.ndim != 2 or b.shape[1] != 3:
        raise InputError(f"samples must be N rows of (x, y, z), got shape {b.shape}")
    return b


def design_matrix(samples, elements: int = 10) -> tuple[np.ndarray, np.ndarray]:
    """The regressors (N, 8) or (N, 3) and the response r = x² + y² + z² (module docstring)."""
    b = _samples(samples)
    x, y, z = b.T
    r = x * x + y * y + z * z
    if elements == 4:
        return np.column_stack([x, y, z]), r
    if elements != 10:
        raise InputError(f"elements must be one of {ELEMENTS}, got {elements!r}")
    columns = [x * x + y * y - 2 * z * z, x * x - 2 * y * y + z * z, x * y, x * z, y * z, x, y, z]
    return np.column_stack(columns), r


def planarity(samples) -> float:
    """Smallest over largest singular value of the samples about their mean (0 = one plane)."""
    b = _samples(samples)
    s = np.linalg.svd(b - b.mean(axis=0), compute_uv=False)
    return float(s[-1] / s[0]) if s[0] > 0 else 0.0


def direction_coverage(directions) -> float:
    """3 × the least eigenvalue of the covariance of the unit directions: 1 for directions
    spread evenly over the sphere, 0 when they lie on one circle (a level swing)."""
    d = _samples(directions)
    u = d / np.linalg.norm(d, axis=1, keepdims=True)
    return float(3.0 * np.linalg.eigvalsh(np.cov(u.T, bias=True))[0])


def denman_beavers(a, iterations: int = SQRT_ITERATIONS) -> list[tuple[np.ndarray, np.ndarray]]:
    """The pairs (Yₖ, Zₖ), k = 0 … iterations, of the Denman–Beavers iteration for A^½."""
    y = np.asarray(a, dtype=float)
    z = np.eye(y.shape[0])
    pairs = [(y, z)]
    for _ in range(iterations):
        y, z = (y + np.linalg.inv(z)) / 2.0, (z + np.linalg.inv(y)) / 2.0
        pairs.append((y, z))
    return pairs


def quadric_from_coefficients(c: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """M (trace 3), p and q of the quadric bᵀMb + pᵀb + q = 0 from c₁ … c₈, c₀."""
    c1, c2, c3, c4, c5, c6, c7, c8, c0 = c
    m = np.array([[1 - c1 - c2, -c3 / 2, -c4 / 2],
                  [-c3 / 2, 1 - c1 + 2 * c2, -c5 / 2],
                  [-c4 / 2, -c5 / 2, 1 + 2 * c1 - c2]])
    return m, -np.array([c6, c7, c8]), -c0


def fit_error_percent(corrected, field_strength: float) -> float:
    """AN4246's ε = 100·√(Σ(|cᵢ|² − B²)²/N) / (2B²), of corrected readings cᵢ."""
    c = _samples(corrected)
    residual = np.einsum("ij,ij->i", c, c) - field_strength**2
    return float(100.0 * math.sqrt(np.mean(residual**2)) / (2.0 * field_strength**2))


def fit_ellipsoid(samples, elements: int = 10) -> Calibration:
    """The 4- or 10-element calibration of N × 3 raw readings (module docstring).

    Raises
    ------
    TooFewSamplesError
        If N is below the number of elements.
    DegenerateSamplesError
        If the samples lie (nearly) in one plane, or the fitted quadric is no ellipsoid.
    PoorCoverageError
        If the corrected directions cover less of the sphere than `MIN_COVERAGE`.
    """
    return _fit_and_root(samples, elements)[0]


def _fit_and_root(samples, elements: int) -> tuple[Calibration, list]:
    """`fit_ellipsoid`, and the Denman–Beavers pairs it took W⁻¹ from."""
    if elements not in ELEMENTS:
        raise InputError(f"elements must be one of {ELEMENTS}, got {elements!r}")
    b = _samples(samples)
    n = len(b)
    if n < elements:
        raise TooFewSamplesError(
            f"{n} samples cannot determine the {elements}-element calibration; "
            f"record at least {elements}")
    flat = planarity(b)
    if flat < PLANARITY_LIMIT:
        raise DegenerateSamplesError(
            f"the {n} samples lie nearly in one plane (thickness {flat:.3g} of their spread, "
            f"below {PLANARITY_LIMIT}): a level swing cannot calibrate in 3-D; pitch and roll "
            "the sensor too")
    regressors, r = design_matrix(b, elements)
    design = np.column_stack([regressors, np.ones(n)])
    scale = np.abs(design).max(axis=0)
    solution, _, rank, _ = np.linalg.lstsq(design / scale, r, rcond=None)
    if rank < design.shape[1]:
        raise DegenerateSamplesError(
            f"the samples determine only {rank} of the {design.shape[1]} terms of the fit; "
            "record more varied attitudes")
    solution = solution / scale
    if elements == 4:
        coefficients = np.concatenate([np.zeros(5), solution])
        offset = solution[:3] / 2.0
        k = solution[3] + offset @ offset
        quadric = np.eye(3)
        det = 1.0
    else:
        coefficients = solution
        quadric, p, q = quadric_from_coefficients(solution)
        if np.linalg.eigvalsh(quadric)[0] <= 0:
            raise DegenerateSamplesError(
                "the fitted quadric is no ellipsoid (its matrix is not positive definite): "
                "the samples cover too few attitudes; tilt the sensor further")
        offset = -0.5 * np.linalg.solve(quadric, p)
        k = offset @ quadric @ offset - q
        det = float(np.linalg.det(quadric))
    if k <= 0:
        raise DegenerateSamplesError("the fitted quadric encloses no points (k <= 0); "
                                     "the samples outline no ellipsoid")
    ellipsoid = quadric / det ** (1.0 / 3.0)
    field_strength = float(math.sqrt(k) / det ** (1.0 / 6.0))
    pairs = denman_beavers(ellipsoid)
    root = pairs[-1][0]
    if np.abs(root - pairs[-2][0]).max() > _SQRT_TOLERANCE * np.abs(root).max():
        raise DegenerateSamplesError(
            f"the soft iron is too strong for {SQRT_ITERATIONS} Denman–Beavers steps "
            "(the ellipsoid's axes differ by more than a factor of 4); check the samples")
    soft_iron_inverse = (root + root.T) / 2.0
    corrected = (b - offset) @ soft_iron_inverse.T
    coverage = direction_coverage(corrected)
    if elements == 10 and coverage < MIN_COVERAGE:
        raise PoorCoverageError(
            f"the samples' directions cover too little of the sphere (coverage {coverage:.3f}, "
            f"below {MIN_COVERAGE}); record more attitudes or use the 4-element fit")
    magnitude = np.linalg.norm(corrected, axis=1)
    calibration = Calibration(
        elements=elements,
        offset=offset,
        soft_iron_inverse=soft_iron_inverse,
        field_strength=field_strength,
        fit_error_percent=fit_error_percent(corrected, field_strength),
        fitness=float(math.sqrt(np.mean((magnitude - field_strength) ** 2))),
        coverage=coverage,
        coefficients=coefficients,
        quadric=quadric,
        ellipsoid=ellipsoid,
        n_samples=n,
    )
    return calibration, pairs


def level_heading_deg(field) -> np.ndarray:
    """ψ = atan2(−b_y, b_x) in [0°, 360°) of level body-frame fields (rows), as
    `compass.heading` computes it when pitch and roll are zero."""
    b = np.atleast_2d(np.asarray(field, dtype=float))
    return np.mod(np.degrees(np.arctan2(-b[:, 1], b[:, 0])), 360.0)


SWING_HEADINGS = 24
"""Headings of the 2-D swing the calibration is compared with (section 6.2's finest)."""

SWING_ORDER = 2
"""Harmonic order of the swing's compensation: A..E of eq. 5.4."""

SAMPLE_DECIMALS = 6
"""The simulated readings (A/m) and the swing's δ (°) are rounded to this many decimals."""


@dataclass(frozen=True)
class CalibrationStudy:
    """One simulated aircraft calibrated both ways, judged on the 1° grid (level flight).

    ``run`` and ``calibration``: the 3-D calibration run and its 10-element fit, with the
    Denman–Beavers ``sqrt_pairs``; ``swing_psi``/``swing_delta``: a level swing of
    `SWING_HEADINGS` headings read with the same sensor ``noise`` (drawn from ``seed``), and
    ``swing_fit`` its harmonic fit (A..E).  On ψ = 0…359° (``grid_deg``):
    ``true_deviation`` (the aircraft's exact δ), ``swing_error`` = true δ − fitted δ (what
    the swing's compensation leaves) and ``calibrated_error`` = heading from W⁻¹(b − V) − ψ.

    The swing and the grid are worked when first asked for: an exercise's sheet shows the
    calibration only (the comparison needs the true iron, which the student is to find).
    """

    model: object
    total: float
    inclination_deg: float
    run: object
    calibration: Calibration
    sqrt_pairs: list
    noise: float
    seed: object

    @cached_property
    def _swing(self) -> tuple[np.ndarray, np.ndarray, object]:
        from .correction import wrap_180
        from .fitting import HarmonicBasis, fit
        from .iron import measured_fields

        psi = np.arange(SWING_HEADINGS) * (360.0 / SWING_HEADINGS)
        rng = np.random.default_rng(self.seed)
        readings = measured_fields(psi, self.model, self.total, self.inclination_deg)
        readings = readings + self.noise * rng.standard_normal(readings.shape)
        delta = np.round(wrap_180(level_heading_deg(readings) - psi), SAMPLE_DECIMALS)
        return psi, delta, fit(HarmonicBasis(SWING_ORDER), psi, delta)

    @property
    def swing_psi(self) -> np.ndarray:
        return self._swing[0]

    @property
    def swing_delta(self) -> np.ndarray:
        return self._swing[1]

    @property
    def swing_fit(self):
        return self._swing[2]

    @cached_property
    def grid_deg(self) -> np.ndarray:
        return np.arange(360.0)

    @cached_property
    def true_deviation(self) -> np.ndarray:
        from .iron import deviation_curve_deg

        return deviation_curve_deg(self.grid_deg, self.model, self.total, self.inclination_deg)

    @cached_property
    def swing_error(self) -> np.ndarray:
        from .fitting import HarmonicBasis

        fitted = HarmonicBasis(SWING_ORDER).design_matrix(self.grid_deg) @ self.swing_fit.coefficients
        return self.true_deviation - fitted

    @cached_property
    def calibrated_error(self) -> np.ndarray:
        from .correction import wrap_180
        from .iron import measured_fields

        fields = measured_fields(self.grid_deg, self.model, self.total, self.inclination_deg)
        return wrap_180(level_heading_deg(self.calibration.correct(fields)) - self.grid_deg)

    @staticmethod
    def _rms(values: np.ndarray) -> float:
        return float(math.sqrt(np.mean(values**2)))

    @property
    def swing_rms(self) -> float:
        return self._rms(self.swing_error)

    @property
    def swing_max(self) -> float:
        return float(np.abs(self.swing_error).max())

    @property
    def calibrated_rms(self) -> float:
        return self._rms(self.calibrated_error)

    @property
    def calibrated_max(self) -> float:
        return float(np.abs(self.calibrated_error).max())


def iron_model(plan):
    """The `compass.iron.IronModel` of a scenario's `CalibrationPlan`."""
    from .iron import IronModel, symmetric_soft_iron

    return IronModel(tuple(plan.hard_iron), symmetric_soft_iron(*plan.soft_iron))


def solve_calibration(scenario) -> CalibrationStudy:
    """Simulate the scenario's calibration run and swing, fit both, judge both on the grid.

    The field is the scenario's (total in A/m, inclination); the iron and noise are its
    `CalibrationPlan`'s; the noise seeds follow the swing's seed.
    """
    from .iron import simulate_calibration_run

    plan = scenario.calibration
    total, inclination = scenario.field.total_A_per_m, scenario.field.inclination_deg
    model = iron_model(plan)
    seed = scenario.swing.seed
    iron_scaled = type(model)(tuple(total * np.asarray(plan.hard_iron)), model.soft_iron)
    run = simulate_calibration_run(iron_scaled, plan.samples, total=total,
                                   inclination_deg=inclination, noise_std=plan.noise_A_per_m,
                                   max_tilt_deg=plan.max_tilt_deg, seed=[seed, 3])
    # Readings as the sheet shows them (6 decimals of A/m, a logger's resolution), so that
    # the workbook's given samples are exactly the ones fitted.
    run = replace(run, samples=np.round(run.samples, SAMPLE_DECIMALS))
    calibration, pairs = _fit_and_root(run.samples, 10)
    return CalibrationStudy(iron_scaled, total, inclination, run, calibration, pairs,
                            plan.noise_A_per_m, [seed, 2])


_MAX_CSV_ROWS = 100_000
_FIELD_NAMES = ({"x", "mx", "mag_x", "bx"}, {"y", "my", "mag_y", "by"}, {"z", "mz", "mag_z", "bz"})
_ACCEL_NAMES = ({"ax", "acc_x", "accel_x"}, {"ay", "acc_y", "accel_y"}, {"az", "acc_z", "accel_z"})


@dataclass(frozen=True)
class SampleFile:
    """Magnetometer samples (N, 3) read from a CSV, and the accelerometer's (N, 3) or None."""

    samples: np.ndarray
    accelerations: np.ndarray | None


def _columns(header: list[str], names: tuple[set[str], ...]) -> list[int] | None:
    lowered = [h.strip().lower() for h in header]
    found = [next((i for i, h in enumerate(lowered) if h in group), None) for group in names]
    return None if None in found else found


def parse_samples_csv(text: str) -> SampleFile:
    """Rows of x,y,z from CSV text (comma or semicolon), or any columns under a header
    naming x, y, z (or mx, my, mz) and optionally ax, ay, az.

    Raises
    ------
    InputError
        Naming the line of a row that is not all finite numbers, a header without the
        field's columns, or a file without rows.
    """
    import csv
    import io

    sample = next((line for line in text.splitlines() if line.strip()), "")
    delimiter = ";" if sample.count(";") > sample.count(",") else ","
    rows = [[c.strip() for c in row] for row in csv.reader(io.StringIO(text), delimiter=delimiter)]
    rows = [(number, row) for number, row in enumerate(rows, start=1) if any(row)]
    if len(rows) > _MAX_CSV_ROWS:
        raise InputError(f"the file has {len(rows)} rows; at most {_MAX_CSV_ROWS} are read")
    if not rows:
        raise InputError("no rows of x,y,z found")

    def number(cell: str) -> float | None:
        try:
            value = float(cell.replace(",", ".") if delimiter == ";" else cell)
        except ValueError:
            return None
        return value if math.isfinite(value) else None

    field_cols, accel_cols = [0, 1, 2], None
    first_number, first_row = rows[0]
    if any(number(c) is None for c in first_row):
        field_cols = _columns(first_row, _FIELD_NAMES)
        if field_cols is None:
            raise InputError(f"line {first_number}: the header {first_row!r} names no x, y, z "
                             "(or mx, my, mz) columns")
        accel_cols = _columns(first_row, _ACCEL_NAMES)
        rows = rows[1:]
    elif len(first_row) != 3:
        raise InputError(f"line {first_number}: expected three numbers x,y,z (or a header naming "
                         f"the columns), got {len(first_row)} values")
    wanted = field_cols + (accel_cols or [])
    values = []
    for line, row in rows:
        picked = [number(row[i]) if i < len(row) else None for i in wanted]
        if None in picked:
            raise InputError(f"line {line}: expected numbers in the columns "
                             f"{', '.join(str(i + 1) for i in wanted)}, got {row!r}")
        values.append(picked)
    if not values:
        raise InputError("no rows of samples after the header")
    table = np.array(values)
    return SampleFile(table[:, :3], table[:, 3:6] if accel_cols else None)


def read_samples_csv(path) -> SampleFile:
    """`parse_samples_csv` of a file (UTF-8, a byte-order mark allowed)."""
    text = read_utf8_text(path, "an x,y,z CSV")
    try:
        return parse_samples_csv(text)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None


def tilt_range_deg(accelerations) -> float:
    """The largest angle between a sample's gravity vector and their mean direction:
    how far the run tilted, whatever the accelerometer's sign convention."""
    a = _samples(accelerations)
    u = a / np.linalg.norm(a, axis=1, keepdims=True)
    mean = u.mean(axis=0)
    mean = mean / np.linalg.norm(mean)
    return float(np.degrees(np.arccos(np.clip(u @ mean, -1.0, 1.0))).max())


def tilted_errors_deg(study: CalibrationStudy, pitch_deg: float,
                      roll_deg: float) -> tuple[np.ndarray, np.ndarray]:
    """Heading errors on the 1° grid when the aircraft flies pitched and rolled.

    Both methods use the tilt-compensated heading of the DDU (`compass.heading`, pitch and
    roll known).  The swing's compensation subtracts its level-fitted δ(ψ) from the heading
    of the raw field; the calibration computes the heading of W⁻¹(b − V).  Returns
    (swing error, calibration error), degrees.
    """
    from .correction import wrap_180
    from .fitting import HarmonicBasis
    from .heading import heading_from_attitude_deg, simulate_body_field

    soft = np.eye(3) + study.model.S
    raw = np.array([soft @ simulate_body_field(g, pitch_deg, roll_deg, study.total,
                                               study.inclination_deg) + study.model.h
                    for g in study.grid_deg])
    fitted = HarmonicBasis(SWING_ORDER).design_matrix(study.grid_deg) @ study.swing_fit.coefficients
    swing = np.array([heading_from_attitude_deg(b, pitch_deg, roll_deg) for b in raw]) - fitted
    calibrated = np.array([heading_from_attitude_deg(c, pitch_deg, roll_deg)
                           for c in study.calibration.correct(raw)])
    return wrap_180(swing - study.grid_deg), wrap_180(calibrated - study.grid_deg)
