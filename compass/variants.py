"""Per-student variants of a class exercise, drawn deterministically.

A *class template* is an ordinary scenario template (see `compass.scenario`) with two
more tables::

    [class]
    seed = 2024          # default class seed (the command line's --seed overrides it)
    decimals = 1         # coefficients are rounded to this many decimals

    [ranges]
    A = [-1.5, 1.5]      # eq. 5.4 coefficient drawn uniformly from [low, high], degrees
    B = [-5.0, 5.0]
    noise_std_deg = [0.0, 0.05]   # optional: the measurement noise of the swing

Everything else (``[scenario]``, ``[deviation] pi``, ``[swing] headings``, …) is fixed
for the whole class and validated by `parse_scenario`.  A coefficient without a range
keeps the value of ``[deviation]`` (0 when absent).

A student's variant is drawn from ``numpy.random.default_rng`` seeded with a SHA-256
digest of (class seed, student id) — never Python's salted ``hash()`` — so the same
template, seed and id always give the same variant, on every machine and run.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .deviation import DeviationCoefficients
from .errors import InputError, TemplateError
from .scenario import Scenario, parse_scenario, read_toml, template_section
from .turn import clear_of_undefined_heading

__all__ = [
    "SCENARIO_RANGES",
    "ScenarioRange",
    "load_template",
    "ClassTemplate",
    "Variant",
    "VARIANT_ID_LENGTH",
    "parse_class_template",
    "load_class_template",
    "student_seed",
    "variant_id",
    "draw_variant",
]

VARIANT_ID_LENGTH = 10
"""Hex digits of a variant id (40 bits: a collision in a class of 300 has odds ~4e-8)."""

# The 3-D calibration run (compass.scenario.CalibrationPlan): every hard-iron component
# (in units of the earth's field), every soft-iron element and the magnetometer noise.
_CALIBRATION_LIMITS = {"hard_iron": 0.5, "soft_iron": 0.2, "calibration_noise_A_per_m": 5.0}
_COEFFICIENT_LIMIT = 30.0  # the range parse_scenario accepts for A..G
_NOISE_LIMIT = 5.0


@dataclass(frozen=True)
class ScenarioRange:
    """A ``[ranges]`` key that draws a value of the Azimuth or SCU sheets' data.

    section, key : where the value lives in a template (``[azimuth] pitch_deg``)
    limits       : the bounds a range must stay within (what `parse_scenario` accepts)
    decimals     : the drawn value is rounded to this many decimals
    axes         : for a per-axis key, the channels drawn (each independently)
    """

    section: str
    key: str
    limits: tuple[float, float]
    decimals: int
    axes: tuple[int, ...] = ()


SCENARIO_RANGES: dict[str, ScenarioRange] = {
    "heading_deg": ScenarioRange("azimuth", "heading_deg", (0.0, 360.0), 2),
    "pitch_deg": ScenarioRange("azimuth", "pitch_deg", (-80.0, 80.0), 2),
    "roll_deg": ScenarioRange("azimuth", "roll_deg", (-80.0, 80.0), 2),
    "total_A_per_m": ScenarioRange("field", "total_A_per_m", (1.0, 1000.0), 2),
    "inclination_deg": ScenarioRange("field", "inclination_deg", (-89.9, 89.9), 2),
    "declination_deg": ScenarioRange("field", "declination_deg", (-180.0, 180.0), 1),
    "sensitivity_mV_per_V_per_kA_per_m": ScenarioRange(
        "sensor", "sensitivity_mV_per_V_per_kA_per_m", (0.1, 100.0), 1),
    "offsets_mV_per_V": ScenarioRange("sensor", "offsets_mV_per_V", (-50.0, 50.0), 3,
                                      axes=(0, 1, 2)),
    # Channel x is the reference of eq. 4.3: its relative sensitivity stays 1.
    "relative_sensitivity": ScenarioRange("sensor", "relative_sensitivity", (0.1, 10.0), 3,
                                          axes=(1, 2)),
    "scu_gain": ScenarioRange("sensor", "scu_gain", (1.0, 100000.0), 0),
}
"""The ``[ranges]`` keys beyond A..G and the noise, in the order they are drawn (a new key
goes at the end, so that adding one never changes the values drawn for the others).
The answers computed from these values (the attitude, the field, the SCU chain) are
graded to many digits, so a value is drawn with enough decimals that it is not a round
number a text of the exercise could show by chance."""

_RANGE_KEYS = (set(DeviationCoefficients.names()) | {"noise_std_deg"} | set(SCENARIO_RANGES)
               | set(_CALIBRATION_LIMITS))


@dataclass(frozen=True)
class ClassTemplate:
    """A validated class template.

    base     : the fixed part, an ordinary `Scenario` (coefficients without a range
               keep their values from it)
    ranges   : name → (low, high) for A..G, ``noise_std_deg`` and `SCENARIO_RANGES`
    seed     : the default class seed
    decimals : coefficients are rounded to this many decimals (easier to read)
    source   : where it was read from
    """

    base: Scenario
    ranges: dict[str, tuple[float, float]]
    seed: int = 0
    decimals: int = 2
    source: str = "<memory>"


@dataclass(frozen=True)
class Variant:
    """One student's exercise: the scenario they compute and its identity."""

    student_id: str
    class_seed: int
    scenario: Scenario
    variant_id: str


def _range(where: str, value: Any, *, limits: tuple[float, float]) -> tuple[float, float]:
    if (not isinstance(value, list) or len(value) != 2
            or any(isinstance(v, bool) or not isinstance(v, int | float) for v in value)):
        raise TemplateError(f"{where}: expected [low, high] (two numbers), got {value!r}")
    low, high = float(value[0]), float(value[1])
    if not (math.isfinite(low) and math.isfinite(high)):
        raise TemplateError(f"{where}: the bounds must be finite, got {value!r}")
    if low > high:
        raise TemplateError(f"{where}: low {low} is above high {high}")
    if low < limits[0] or high > limits[1]:
        raise TemplateError(f"{where}: must lie within [{limits[0]:g}, {limits[1]:g}], "
                            f"got {value!r}")
    return low, high


def parse_class_template(data: dict, source: str = "<memory>") -> ClassTemplate:
    """Validate a class-template mapping (as read from TOML).

    Raises
    ------
    TemplateError
        Naming the key and the problem (the fixed part is checked by `parse_scenario`).
    """
    if not isinstance(data, dict):
        raise TemplateError(f"expected a table of sections, got {data!r}")
    head = template_section(data, "class", {"seed", "decimals"})
    seed = head.get("seed", 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise TemplateError(f"[class] seed: expected an integer >= 0, got {seed!r}")
    decimals = head.get("decimals", 2)
    if isinstance(decimals, bool) or not isinstance(decimals, int) or not 0 <= decimals <= 12:
        raise TemplateError(f"[class] decimals: expected an integer 0..12, got {decimals!r}")
    if "ranges" not in data:
        raise TemplateError("[ranges]: missing; a class template gives e.g. B = [-5, 5]")
    ranges_raw = template_section(data, "ranges", _RANGE_KEYS)
    ranges = {}
    for key in sorted(ranges_raw):
        if key in SCENARIO_RANGES:
            ranges[key] = _range(f"[ranges] {key}", ranges_raw[key],
                                 limits=SCENARIO_RANGES[key].limits)
            continue
        limit = _NOISE_LIMIT if key == "noise_std_deg" else _COEFFICIENT_LIMIT
        limit = _CALIBRATION_LIMITS.get(key, limit)
        low, high = _range(f"[ranges] {key}", ranges_raw[key], limits=(-limit, limit))
        if key in ("noise_std_deg", "calibration_noise_A_per_m") and low < 0:
            raise TemplateError(f"[ranges] {key}: must be >= 0, got {low}")
        ranges[key] = (low, high)
    # [rubric] is grading configuration, read by the workbook layer (workbook.classwork.rubric)
    base = parse_scenario({k: v for k, v in data.items() if k not in ("class", "ranges", "rubric")},
                          source=source)
    return ClassTemplate(base=base, ranges=ranges, seed=seed, decimals=decimals, source=source)


def load_class_template(path: str | Path) -> ClassTemplate:
    """Read and validate a class template (TOML).

    Raises
    ------
    TemplateError
        If the file is missing, not TOML, or a key is wrong (the message names it).
    """
    data = read_toml(path, "class template")
    try:
        return parse_class_template(data, source=str(path))
    except TemplateError as exc:
        raise TemplateError(f"{path}: {exc}") from None


def load_template(path: str | Path) -> Scenario:
    """The scenario of any template: a scenario template as it is, or the fixed part (the
    base) of a class template, so that ``build`` and ``plot`` take either.

    Raises
    ------
    TemplateError
        If the file is missing, not TOML, or a key is wrong (the message names it).
    """
    data = read_toml(path)
    is_class = "class" in data or "ranges" in data
    try:
        if is_class:
            return parse_class_template(data, source=str(path)).base
        return parse_scenario(data, source=str(path))
    except TemplateError as exc:
        raise TemplateError(f"{path}: {exc}") from None


def student_seed(class_seed: int, student_id: str) -> list[int]:
    """The random-number seed of one student: SHA-256 of (class seed, id), as four 32-bit words.

    The id is stripped and compared as text, so ``" 7"`` and ``"7"`` give the same variant.
    """
    text = f"compass-class\x1f{int(class_seed)}\x1f{str(student_id).strip()}".encode()
    digest = hashlib.sha256(text).digest()
    return [int.from_bytes(digest[i:i + 4], "big") for i in range(0, 16, 4)]


def _variant_data(scenario: Scenario) -> dict:
    fd, sn, az = scenario.field, scenario.sensor, scenario.azimuth
    return {
        "coefficients": scenario.coefficients.as_dict(),
        "pi": scenario.pi,
        "headings": list(scenario.swing.headings),
        "order": scenario.swing.order,
        "noise_std_deg": scenario.swing.noise_std_deg,
        "seed": scenario.swing.seed,
        "field": [fd.total_A_per_m, fd.inclination_deg, fd.declination_deg],
        "sensor": [sn.supply_V, sn.sensitivity_mV_per_V_per_kA_per_m,
                   list(sn.offsets_mV_per_V), list(sn.relative_sensitivity), sn.scu_gain],
        "attitude": [az.heading_deg, az.pitch_deg, az.roll_deg, az.g],
        "calibration": dataclasses.asdict(scenario.calibration),
    }


def variant_id(scenario: Scenario) -> str:
    """A short hex digest of what a variant's numbers depend on (coefficients, π, swing plan,
    noise and its seed, field, sensors, attitude): equal ids mean equal exercise data."""
    text = json.dumps(_variant_data(scenario), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:VARIANT_ID_LENGTH]


def _draw_calibration(template: ClassTemplate, rng: np.random.Generator):
    """The calibration plan with the iron and noise drawn from their ranges (3 decimals);
    always 3 + 6 + 1 draws, after the swing's, so that they reorder nothing."""
    plan = template.base.calibration
    draws = {"hard_iron": rng.random(3), "soft_iron": rng.random(6),
             "calibration_noise_A_per_m": rng.random(1)}
    drawn = {}
    for key, u in draws.items():
        if key in template.ranges:
            low, high = template.ranges[key]
            drawn[key] = tuple(round(low + (high - low) * float(v), 3) + 0.0 for v in u)
    if "calibration_noise_A_per_m" in drawn:
        drawn["noise_A_per_m"] = drawn.pop("calibration_noise_A_per_m")[0]
    return dataclasses.replace(plan, **drawn)


def draw_variant(template: ClassTemplate, class_seed: int | None, student_id: str) -> Variant:
    """Draw one student's scenario from the template's ranges.

    Parameters
    ----------
    template : ClassTemplate
    class_seed : int or None
        The class seed (None: the template's ``[class] seed``).
    student_id : str
        The roster id; the variant depends on it and the class seed only.

    Returns
    -------
    Variant
        Coefficients of eq. 5.4 uniform in their ranges, rounded to ``decimals``; the
        noise standard deviation likewise (rounded to 3 decimals); the swing's noise
        seed drawn from the same generator; then every key of `SCENARIO_RANGES` in its
        order (the attitude, the field, the sensors), rounded to its decimals.

    Raises
    ------
    TemplateError
        If the class seed is not an integer >= 0.
    InputError
        If the student id is not a non-empty text.
    """
    seed = template.seed if class_seed is None else class_seed
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise TemplateError(f"class seed must be an integer >= 0, got {class_seed!r}")
    seed = int(seed)
    if not isinstance(student_id, str) or not student_id.strip():
        raise InputError(f"student id must be a non-empty text, got {student_id!r}")
    rng = np.random.default_rng(student_seed(seed, student_id))
    base = template.base
    values = base.coefficients.as_dict()
    # Draw in a fixed order (A..G, then noise) so that adding a range never reorders others.
    for key in DeviationCoefficients.names():
        u = rng.random()
        if key in template.ranges:
            low, high = template.ranges[key]
            values[key] = round(low + (high - low) * u, template.decimals) + 0.0
    u = rng.random()
    noise = base.swing.noise_std_deg
    if "noise_std_deg" in template.ranges:
        low, high = template.ranges["noise_std_deg"]
        noise = round(low + (high - low) * u, 3) + 0.0
    swing_seed = int(rng.integers(0, 2**31 - 1))
    scenario = dataclasses.replace(
        base,
        name=f"{base.name}-{str(student_id).strip()}",
        coefficients=DeviationCoefficients(**values),
        swing=dataclasses.replace(base.swing, noise_std_deg=noise, seed=swing_seed),
        calibration=_draw_calibration(template, rng),
    )
    scenario = _draw_scenario_ranges(template, scenario, rng)
    return Variant(str(student_id).strip(), seed, scenario, variant_id(scenario))


def _draw_scenario_ranges(template: ClassTemplate, scenario: Scenario,
                          rng: np.random.Generator) -> Scenario:
    """``scenario`` with the values of `SCENARIO_RANGES` drawn from ``template.ranges``.

    Every key draws its numbers (one per axis) whether it has a range or not, so the
    values of one key never depend on which other keys the template gives.
    """
    changes: dict[str, dict[str, Any]] = {}
    for name, spec in SCENARIO_RANGES.items():
        draws = rng.random(len(spec.axes) or 1)
        if name not in template.ranges:
            continue
        low, high = template.ranges[name]
        drawn = [round(low + (high - low) * float(u), spec.decimals) + 0.0 for u in draws]
        section = getattr(scenario, spec.section)
        if spec.axes:
            value: Any = list(getattr(section, spec.key))
            for axis, v in zip(spec.axes, drawn, strict=True):
                value[axis] = v
            value = tuple(value)
        else:
            value = drawn[0]
        changes.setdefault(spec.section, {})[spec.key] = value
    if "inclination_deg" in changes.get("field", {}):
        # The Turn error sheet's table has ψ = 090, where ε = 90° − bank leaves no heading.
        changes["field"]["inclination_deg"] = clear_of_undefined_heading(
            changes["field"]["inclination_deg"])
    if "field" in changes:
        # Drawn field values replace a place and date the fixed part may name.
        changes["field"].update(latitude_deg=None, longitude_deg=None, date=None, model=None)
    return dataclasses.replace(scenario, **{
        section: dataclasses.replace(getattr(scenario, section), **values)
        for section, values in changes.items()})
