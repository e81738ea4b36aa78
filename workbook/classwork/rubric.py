"""The rubric: points per block of answers, set in the class template's ``[rubric]``.

A block is a group of defined names (``metrics_24`` = total_error_24, variance_24, …)
worth a number of points; within a block the points are shared in proportion to the
cells that are right or consistent (`workbook.classwork.followthrough`).  A block whose key or
names hold ``{n}`` is repeated for every swing (24, 12, 8, 4 headings).  An answer no
block lists forms a block of its own worth ``other`` points.  ``[rubric]`` in a class
template::

    [rubric]
    other = 1
    "trendline_{n}" = { names = ["coef_{n}"], points = 5 }
    attitude = { names = ["pitch", "roll", "roll_level"], points = 3 }

replaces the whole default (`DEFAULT_RUBRIC`, documented in docs/teaching-guide.md):
100 points that weigh the understanding (the trendline, the metrics, the calibration
fit, the attitude and heading, the turn error) above copying a column (K = ψ + δ is 1
point for 25 cells, the turn table's 50 cells 1 point).
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from compass.errors import TemplateError

__all__ = [
    "BlockRule",
    "Rubric",
    "Block",
    "BlockScore",
    "DEFAULT_RUBRIC",
    "parse_rubric",
    "load_rubric",
    "score_blocks",
    "tidy_points",
]

_SWING = "{n}"


@dataclass(frozen=True)
class BlockRule:
    """One ``[rubric]`` entry: a block key, its defined names (may hold ``{n}``), points."""

    key: str
    names: tuple[str, ...]
    points: float


@dataclass(frozen=True)
class Block:
    """A block of one class: its defined names present among the answers, and points."""

    key: str
    names: tuple[str, ...]
    points: float


@dataclass(frozen=True)
class Rubric:
    """The rules; `blocks` applies them to the answers of a key."""

    rules: tuple[BlockRule, ...]
    other: float = 1.0

    def blocks(self, answer_names: Iterable[str]) -> list[Block]:
        """The blocks for these answer names (in their order): each rule with ``{n}``
        once per swing found, rules none of whose names is an answer dropped, and every
        answer no rule lists a block of its own worth ``other``."""
        names = list(dict.fromkeys(answer_names))
        present = set(names)
        blocks: list[Block] = []
        claimed: set[str] = set()
        for rule in self.rules:
            for key, members in _expand(rule, names):
                members = tuple(m for m in members if m in present and m not in claimed)
                if members:
                    blocks.append(Block(key, members, rule.points))
                    claimed.update(members)
        blocks += [Block(n, (n,), self.other) for n in names if n not in claimed]
        order = {n: i for i, n in enumerate(names)}
        return sorted(blocks, key=lambda b: min(order[m] for m in b.names))

    def to_dict(self) -> dict:
        return {"other": self.other,
                "blocks": [{"key": r.key, "names": list(r.names), "points": r.points}
                           for r in self.rules]}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> Rubric:
        return cls(tuple(BlockRule(str(b["key"]), tuple(str(n) for n in b["names"]),
                                   float(b["points"])) for b in data["blocks"]),
                   float(data.get("other", 1.0)))


def _expand(rule: BlockRule, names: Sequence[str]) -> list[tuple[str, tuple[str, ...]]]:
    if not any(_SWING in n for n in rule.names):
        return [(rule.key, rule.names)]
    swings: list[str] = []
    for pattern in rule.names:
        regex = re.compile(re.escape(pattern).replace(re.escape(_SWING), r"(\d+)") + "$")
        for name in names:
            m = regex.match(name)
            if m and m.group(1) not in swings:
                swings.append(m.group(1))
    key = rule.key if _SWING in rule.key else rule.key + "_" + _SWING
    return [(key.replace(_SWING, n), tuple(p.replace(_SWING, n) for p in rule.names))
            for n in swings]


_METRICS = ("total_error", "variance", "std_dev", "efficiency", "efficiency_printed",
            "residual_rms", "residual_max", "deviation_std", "reduction")

DEFAULT_RUBRIC = Rubric((
    # per swing: 16 points, the trendline and the metrics most
    BlockRule("K_{n}", ("K_{n}",), 1),
    BlockRule("trendline_{n}", ("coef_{n}",), 4),
    BlockRule("y_{n}", ("y_{n}",), 2),
    BlockRule("L_{n}", ("L_{n}",), 1),
    BlockRule("dk_{n}", ("dk_{n}",), 2),
    BlockRule("dk2_{n}", ("dk2_{n}",), 1),
    BlockRule("metrics_{n}", tuple(f"{m}_{{n}}" for m in _METRICS), 5),
    # 3-D calibration: 10 points, the fit and the hard/soft iron it gives most
    BlockRule("cal_fit", ("cal_linest", "cal_M", "cal_p", "cal_q"), 3),
    BlockRule("cal_hard_iron", ("cal_V", "cal_k", "cal_det", "cal_B"), 3),
    BlockRule("cal_soft_iron", ("cal_A",), 2),
    BlockRule("cal_check", ("cal_mag", "cal_fit_error", "cal_fitness"), 2),
    # Azimuth: 12 points
    BlockRule("attitude", ("pitch", "roll", "roll_level"), 3),
    BlockRule("matrices", ("A_pitch", "A_roll", "A_matrix", "C_matrix"), 2),
    BlockRule("field_level", ("field_level", "field_total_level", "inclination_level"), 3),
    BlockRule("heading", ("heading_magnetic", "heading_printed", "heading_true"), 4),
    # SCU: 6 points
    BlockRule("scu_design", ("scu_s_vcc", "scu_amplitude", "scu_gain_needed"), 2),
    BlockRule("scu_chain", ("scu_sensitivity", "scu_offset", "scu_bridge", "scu_removed",
                            "scu_equalised", "scu_printed", "scu_amplified"), 4),
    # Turn error: 8 points, the error at the set heading most, its table least
    BlockRule("turn_felt", ("turn_lateral", "turn_ay", "turn_az", "turn_pitch", "turn_roll"), 2),
    BlockRule("turn_field", ("turn_bx", "turn_by", "turn_bz", "turn_hx", "turn_hy", "turn_hz"),
              2),
    BlockRule("turn_heading", ("turn_reading", "turn_error"), 3),
    BlockRule("turn_table", ("turn_table_reading", "turn_table_error"), 1),
), other=1.0)
"""The default rubric: 100 points for the exercise layout (4 swings × 16, 3-D calibration
10, Azimuth 12, SCU 6, Turn error 8)."""


def _points(where: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value) \
            or value < 0:
        raise TemplateError(f"{where}: points must be a number >= 0, got {value!r}")
    return float(value)


def parse_rubric(section: Mapping[str, Any]) -> Rubric:
    """The rubric of a ``[rubric]`` table.

    Raises
    ------
    TemplateError
        Naming the entry and the problem.
    """
    if not isinstance(section, Mapping):
        raise TemplateError(f"[rubric]: expected a table, got {section!r}")
    other = _points("[rubric] other", section.get("other", 1))
    rules = []
    for key, value in section.items():
        if key == "other":
            continue
        where = f"[rubric] {key}"
        if isinstance(value, int | float) and not isinstance(value, bool):
            rules.append(BlockRule(key, (key,), _points(where, value)))
            continue
        if not isinstance(value, Mapping) or set(value) - {"names", "points"} or "points" not in value:
            raise TemplateError(f"{where}: expected points, or {{ names = [...], points = P }}, "
                                f"got {value!r}")
        names = value.get("names", [key])
        if isinstance(names, str):
            names = [names]
        if not names or not all(isinstance(n, str) and n for n in names):
            raise TemplateError(f"{where}: names must be a list of defined names, got {names!r}")
        rules.append(BlockRule(key, tuple(names), _points(where, value["points"])))
    if not rules:
        raise TemplateError("[rubric]: no block; give e.g. \"trendline_{n}\" = "
                            "{ names = [\"coef_{n}\"], points = 5 }, or remove the section")
    return Rubric(tuple(rules), other)


def load_rubric(template: str | Path) -> Rubric:
    """The rubric of a class template: its ``[rubric]``, else `DEFAULT_RUBRIC`.

    Raises
    ------
    TemplateError
    """
    from compass.scenario import read_toml

    data = read_toml(template, "class template")
    if "rubric" not in data:
        return DEFAULT_RUBRIC
    try:
        return parse_rubric(data["rubric"])
    except TemplateError as exc:
        raise TemplateError(f"{template}: {exc}") from None


def tidy_points(points: float) -> float:
    """Points rounded to 2 decimals, a whole number as an int ('100', not '100.0')."""
    points = round(float(points), 2)
    return int(points) if points.is_integer() else points


@dataclass
class BlockScore:
    """The points of one block in one submission."""

    key: str
    names: tuple[str, ...]
    max_points: float
    cells: int = 0
    counts: dict[str, int] = field(default_factory=dict)

    @property
    def earned_cells(self) -> int:
        return self.counts.get("right", 0) + self.counts.get("consistent", 0)

    @property
    def points(self) -> float:
        return self.max_points * self.earned_cells / self.cells if self.cells else 0.0

    def to_dict(self) -> dict:
        return {"block": self.key, "names": list(self.names), "points": tidy_points(self.points),
                "max_points": tidy_points(self.max_points), "cells": self.cells,
                "right": self.counts.get("right", 0),
                "consistent": self.counts.get("consistent", 0),
                "wrong": self.counts.get("wrong", 0), "missing": self.counts.get("missing", 0)}


@functools.lru_cache(maxsize=64)  # every submission of a class has the same answer names
def _blocks_of(rubric: Rubric, names: tuple[str, ...]) -> tuple[Block, ...]:
    return tuple(rubric.blocks(names))


def score_blocks(cells: Iterable[Any], rubric: Rubric) -> list[BlockScore]:
    """The block scores of graded cells (anything with ``name`` and ``status``)."""
    cells = list(cells)
    blocks = _blocks_of(rubric, tuple(c.name for c in cells))
    by_name = {n: b for b in blocks for n in b.names}
    scores = {b.key: BlockScore(b.key, b.names, b.points) for b in blocks}
    for c in cells:
        s = scores[by_name[c.name].key]
        s.cells += 1
        s.counts[c.status] = s.counts.get(c.status, 0) + 1
    return list(scores.values())
