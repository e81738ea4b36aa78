"""The report of one checked submission: its graded cells, its blocks, its dict form and text.

A `SubmissionReport` holds a `CellResult` per answer cell (*right*, *wrong* with what
was expected and found, *missing* with the reason, or *consistent*: wrong against the
key but computed correctly from the student's own answers), the points per block of the
rubric (`scores`, `workbook.classwork.rubric`), the identity found, and the flags.  `blocks` groups
the cells as the report shows them (`Block`: name, range, cells, counts per status,
largest error, points): one block per rubric block, else per defined name;
`format_report` writes one line per block that is not all right (``verbose``: and every
cell of it), in the report's language (`workbook.classwork.messages`), ``to_dict`` the JSON of
``--json`` (English keys), and `format_summary` the table that ends a class run.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

from .grading import quantity_kind
from .messages import (
    MESSAGES,
    PLURALS,
    consistent_reason,
    count,
    error_text,
    flag_text,
    message,
    number,
    percent,
    reason_text,
)
from .rubric import BlockScore, tidy_points

__all__ = [
    "CellResult",
    "Block",
    "blocks",
    "SubmissionReport",
    "NO_IDENTITY",
    "show_value",
    "show_points",
    "student_label",
    "format_report",
    "format_summary",
    "STATUS_ORDER",
]

NO_IDENTITY = "(no student identity)"
"""What a report says for a workbook naming no student (the thesis workbook)."""

STATUS_ORDER = ("wrong", "missing", "consistent", "right")
"""The statuses of a cell, the one a block line names first; a status not listed here
(a new verdict of the grader) is counted after them."""


class CellResult(NamedTuple):
    """The verdict on one answer cell: ``status`` is 'right', 'wrong', 'missing' or
    'consistent' (wrong against the key, right from the student's own inputs: it earns
    its points).

    A named tuple: verification makes one per answer cell (160 000 for a class of 300),
    and a tuple is made, pickled between processes and held at C speed."""

    name: str
    index: int
    quantity: str
    sheet: str
    cell: str
    expected: float | str
    found: Any
    status: str
    reason: str = ""
    equation: str = ""
    """The thesis equation the answer comes from ('6.11'), '' when none is known."""
    upstream: tuple[str, ...] = ()
    """For a 'consistent' cell: the defined names of the student's inputs that differ from
    the key (the error it carries forward, `workbook.classwork.followthrough`)."""

    @property
    def where(self) -> str:
        single = quantity_kind(self.name, self.quantity) == "metric" and self.index == 0
        label = self.name if single else f"{self.name}[{self.index}]"
        return f"{label} ({self.sheet}!{self.cell})" if self.cell else label


@dataclass
class Block:
    """The cells of one defined name, in order, as one line of the report shows them."""

    name: str
    cells: list[CellResult]
    points: float | None = None
    max_points: float | None = None
    """The block's points when a rubric grades blocks (None: one point per cell)."""

    @property
    def sheet(self) -> str:
        return self.cells[0].sheet

    @property
    def range(self) -> str:
        """'Swing 24!C5:C29', 'Swing 24!K16', '3-D calibration!N13:N52, B100:B101' (a block
        of several names: its rectangles), or '' when the cells were not found."""
        found = [c.cell for c in self.cells if c.cell]
        if not found:
            return ""
        return f"{self.sheet}!{', '.join(_spans(found))}"

    @property
    def counts(self) -> dict[str, int]:
        """Cells per status, in `STATUS_ORDER` (only the statuses present)."""
        out: dict[str, int] = {}
        for c in self.cells:
            out[c.status] = out.get(c.status, 0) + 1
        order = {s: i for i, s in enumerate(STATUS_ORDER)}
        return dict(sorted(out.items(), key=lambda item: order.get(item[0], len(order))))

    @property
    def status(self) -> str:
        """The status the block's line is named by: the first of `STATUS_ORDER` present."""
        return next(iter(self.counts))

    @property
    def largest_error(self) -> float | None:
        """The largest |found − expected| of the wrong numeric cells (None: none)."""
        errors = [abs(float(c.found) - float(c.expected)) for c in self.cells
                  if c.status == "wrong" and _is_number(c.found) and _is_number(c.expected)]
        return max(errors) if errors else None


_COORDINATE = re.compile(r"\$?([A-Z]+)\$?(\d+)")


def _spans(coordinates: list[str]) -> list[str]:
    """The cells as rectangles, in the order they first appear: runs of rows per column,
    then neighbouring columns with the same run joined ('B61:D63', 'K16:K20')."""
    cells: list[tuple[int, int, str]] = []
    for coordinate in coordinates:
        m = _COORDINATE.fullmatch(coordinate)
        if m is None:
            return [coordinate]
        number = 0
        for ch in m.group(1):
            number = number * 26 + ord(ch) - 64
        cells.append((number, int(m.group(2)), m.group(1)))
    first = {(c, r): i for i, (c, r, _) in reversed(list(enumerate(cells)))}
    letters = {c: letter for c, _, letter in cells}
    runs: list[list[int]] = []  # [column, first row, last row, order]
    for c, r in sorted({(c, r) for c, r, _ in cells}):
        if runs and runs[-1][0] == c and runs[-1][2] == r - 1:
            runs[-1][2] = r
            runs[-1][3] = min(runs[-1][3], first[(c, r)])
        else:
            runs.append([c, r, r, first[(c, r)]])
    boxes: list[list[int]] = []  # [first column, last column, first row, last row, order]
    for c, top, bottom, order in sorted(runs, key=lambda run: (run[1], run[2], run[0])):
        if boxes and boxes[-1][1] == c - 1 and boxes[-1][2:4] == [top, bottom]:
            boxes[-1][1] = c
            boxes[-1][4] = min(boxes[-1][4], order)
        else:
            boxes.append([c, c, top, bottom, order])
    out = []
    for left, right, top, bottom, _ in sorted(boxes, key=lambda box: box[4]):
        a, b = f"{letters[left]}{top}", f"{letters[right]}{bottom}"
        out.append(a if a == b else f"{a}:{b}")
    return out


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def blocks(cells: list[CellResult]) -> list[Block]:
    """The cells grouped by defined name, in the order the names first appear."""
    by_name: dict[str, list[CellResult]] = {}
    for c in cells:
        by_name.setdefault(c.name, []).append(c)
    return [Block(name, group) for name, group in by_name.items()]


@dataclass
class SubmissionReport:
    """What verify found in one file.

    status : 'checked' (graded), 'flagged' (graded, but the data belong to another
             student or the identity disagrees), or 'error' (not checked; see ``error``)
    """

    path: str
    status: str
    student_id: str = ""
    student_name: str = ""
    variant_id: str = ""
    cells: list[CellResult] = field(default_factory=list)
    flags: list[str] = field(default_factory=list)
    error: str = ""
    recalculated: bool = False
    against: str = ""
    lang: str = ""
    """The language of the report's texts ('en' or 'cs'; '' before `check_submissions`
    decides it: the workbook's own language when it shows one)."""
    read_from: str = ""
    """'ods' or 'xls' when the file was converted by LibreOffice before it was read."""
    data_owner: str = ""
    """The id of the student whose given data the file holds (with a class key)."""
    scores: list[BlockScore] = field(default_factory=list)
    """Points per block of the rubric (`workbook.classwork.rubric`); empty: one point per cell."""

    @property
    def blocks(self) -> list[Block]:
        """The cells as the report shows them: per rubric block when scored, else per name."""
        if not self.scores:
            return blocks(self.cells)
        by_name = {n: s for s in self.scores for n in s.names}
        cells: dict[str, list[CellResult]] = {s.key: [] for s in self.scores}
        for c in self.cells:
            cells[by_name[c.name].key].append(c)
        return [Block(s.key, cells[s.key], tidy_points(s.points), tidy_points(s.max_points))
                for s in self.scores if cells[s.key]]

    @property
    def points(self) -> float:
        """The points earned: by the rubric's blocks, else one per right or consistent cell
        (a whole number is an int: '100', not '100.0')."""
        if self.scores:
            return tidy_points(sum(b.points for b in self.scores))
        return sum(c.status in ("right", "consistent") for c in self.cells)

    @property
    def max_points(self) -> float:
        if self.scores:
            return tidy_points(sum(b.max_points for b in self.scores))
        return len(self.cells)

    @property
    def percent(self) -> float:
        return 100.0 * self.points / self.max_points if self.max_points else 0.0

    def count(self, status: str) -> int:
        return sum(c.status == status for c in self.cells)

    def to_dict(self) -> dict:
        def plain(value: Any) -> Any:
            if isinstance(value, float) and not math.isfinite(value):
                return str(value)
            return value if value is None or isinstance(value, int | float | str) else str(value)

        return {
            "file": self.path, "status": self.status, "error": self.error,
            "student_id": self.student_id, "student_name": self.student_name,
            "variant_id": self.variant_id, "against": self.against, "flags": list(self.flags),
            "recalculated": self.recalculated, "read_from": self.read_from,
            "data_owner": self.data_owner, "lang": self.lang, "points": self.points,
            "max_points": self.max_points, "percent": round(self.percent, 2),
            "right": self.count("right"), "wrong": self.count("wrong"),
            "missing": self.count("missing"), "consistent": self.count("consistent"),
            "blocks": [b.to_dict() for b in self.scores],
            "cells": [
                {"name": c.name, "index": c.index, "quantity": c.quantity, "sheet": c.sheet,
                 "cell": c.cell, "status": c.status, "reason": c.reason,
                 "expected": plain(c.expected), "found": plain(c.found),
                 "upstream": list(c.upstream)}
                for c in self.cells
            ],
        }


def show_value(value: Any, lang: str = "en") -> str:
    """A found or expected value as a report or a cell comment shows it."""
    if isinstance(value, float):
        return number(value, lang)
    return message("report.empty", lang) if value is None else str(value)[:60]


def show_points(points: float, lang: str = "en") -> str:
    """Points as a report shows them: '100', '87.5' ('87,5' in Czech), '3.33'."""
    return number(float(tidy_points(points)), lang)


def student_label(report: SubmissionReport, lang: str = "") -> str:
    """'101 Jiří Nováček', or `NO_IDENTITY` (in ``lang``) when the workbook names no student."""
    return (f"{report.student_id} {report.student_name}".strip()
            or message("report.no_identity", lang or report.lang))


def format_report(report: SubmissionReport, *, show_right: bool = False,
                  verbose: bool = False, accept_flagged: bool = False,
                  lang: str = "") -> str:
    """A human-readable report: one summary line, the flags, then one line per block
    (defined name) that is not all right.

    A block with a single bad cell gets that cell's line (expected and found, or why it
    is missing); ``verbose`` adds every bad cell under its block's line, and
    ``show_right`` the right cells too.  A flagged file's points are said to be withheld
    unless ``accept_flagged``.  ``lang`` defaults to the report's own.
    """
    lang = lang or report.lang or "en"
    name = Path(report.path).name
    if report.status == "error":
        # The error names its file already (verify says which file): once is enough.
        error = report.error or ""
        for prefix in (f"{report.path}: ", f"{name}: "):
            error = error.removeprefix(prefix)
        return message("report.error", lang, file=name, error=error_text(error, lang))
    head = message("report.head", lang, file=name, student=student_label(report, lang),
                   points=show_points(report.points, lang),
                   max=show_points(report.max_points, lang),
                   percent=percent(report.percent, lang), right=report.count("right"),
                   wrong=report.count("wrong"), missing=report.count("missing"))
    if report.count("consistent"):
        head += message("report.head_consistent", lang, consistent=report.count("consistent"))
    notes = []
    if report.read_from:
        notes.append(message("report.read_from", lang, kind=report.read_from))
    if report.recalculated:
        notes.append(message("report.recalculated", lang))
    if notes:
        head += f" [{'; '.join(notes)}]"
    lines = [head]
    lines += [message("report.flag", lang, flag=flag_text(flag, lang)) for flag in report.flags]
    if report.status == "flagged" and not accept_flagged:
        lines.append(message("report.withheld", lang, points=show_points(report.points, lang),
                             max=show_points(report.max_points, lang)))
    for block in report.blocks:
        bad = [c for c in block.cells if c.status != "right"]
        if len(bad) == 1:
            lines.append(_cell_line(bad[0], lang, "  ") + _points_part(block, lang))
        elif bad:
            lines.append(_block_line(block, lang))
            if verbose:
                lines += [_cell_line(c, lang, "    ") for c in bad]
        if show_right:
            lines += [_cell_line(c, lang, "    " if len(bad) > 1 else "  ")
                      for c in block.cells if c.status == "right"]
    return "\n".join(lines)


def _label(status: str, lang: str) -> str:
    key = f"status.{status}"
    return f"{message(key, lang) if key in MESSAGES else status:<7}"


def _cell_line(c: CellResult, lang: str, indent: str) -> str:
    if c.status == "missing":
        what = reason_text(c.reason, lang)
    elif c.status == "right":
        what = show_value(c.found, lang)
    else:
        what = message("report.cell_wrong", lang, expected=show_value(c.expected, lang),
                       found=show_value(c.found, lang))
        if c.status == "consistent":
            what += f" ({consistent_reason(c.upstream, lang)})"
        elif c.status != "wrong" and c.reason:
            what += f" ({c.reason})"
    return f"{indent}{_label(c.status, lang)} {c.where}: {what}"


def _block_line(block: Block, lang: str) -> str:
    """'wrong   y_12 (Swing 12!D5:D17, 13 cells): 13 wrong, largest error 2.31'."""
    where = ", ".join(p for p in (block.range, count(len(block.cells), "cell", lang)) if p)
    parts = []
    for status, n in block.counts.items():
        if status == "right":
            continue
        part = count(n, status, lang) if status in PLURALS else f"{n} {status}"
        if status == "wrong" and block.largest_error is not None:
            part += ", " + message("report.largest_error", lang,
                                   error=number(block.largest_error, lang, digits=3))
        elif status == "missing":
            reasons = list(dict.fromkeys(c.reason for c in block.cells if c.status == "missing"))
            shown = ", ".join(reason_text(r, lang) for r in reasons[:2])
            part += f" ({shown}{', …' if len(reasons) > 2 else ''})"
        elif status == "consistent":
            reasons = list(dict.fromkeys(consistent_reason(c.upstream, lang)
                                         for c in block.cells if c.status == "consistent"))
            part += f" ({'; '.join(reasons[:2])}{'; …' if len(reasons) > 2 else ''})"
        parts.append(part)
    if block.counts.get("right"):
        parts.append(count(block.counts["right"], "right", lang))
    line = f"  {_label(block.status, lang)} {block.name} ({where}): {'; '.join(parts)}"
    return line + _points_part(block, lang)


def _points_part(block: Block, lang: str) -> str:
    """' — 4.44/5 points' when a rubric gives the block points, else ''."""
    if block.points is None or block.max_points is None:
        return ""
    return " — " + message("report.block_points", lang, points=show_points(block.points, lang),
                           max=show_points(block.max_points, lang))


def format_summary(rows: list, lang: str = "en") -> str:
    """The table that ends a class run: one line per student (or file) with the points
    and the status.  ``rows`` are `workbook.classwork.gradebook.GradebookRow`\\ s."""
    table = [(message("summary.student", lang), message("summary.points", lang),
              message("summary.status", lang))]
    for row in rows:
        table.append((row.label(lang), row.points_text(lang), row.status_text(lang)))
    widths = [max(len(r[i]) for r in table) for i in range(2)]
    lines = [message("summary.title", lang)]
    lines += [f"  {a:<{widths[0]}}  {b:<{widths[1]}}  {c}".rstrip() for a, b, c in table]
    return "\n".join(lines)
