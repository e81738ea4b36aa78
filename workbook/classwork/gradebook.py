"""The gradebook: one row per roster student (and per file no student could be told from),
as a CSV for the instructor and as a Moodle grade import.

`gradebook_rows` turns the reports of a run into `GradebookRow`\\ s: with a class key,
one per student of the roster (the manifest's students, in roster order), whether they
handed in nothing (status "no submission", no points), one file, or several; then a row
for each file that names no student of the roster.  A flagged file's points are
withheld (the points column empty, the would-be points in the status) unless the
instructor accepts flagged files; a file that could not be checked has no points.
`write_gradebook` writes them all; `write_moodle_import` writes the two columns Moodle's
CSV grade import maps (the roster id as the user's "ID number", and the points).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import WorkbookError
from .csv_safe import write_csv
from .messages import error_text, flag_text, message, number, percent_value
from .rubric import tidy_points

if TYPE_CHECKING:  # annotations only: reading the delimiters must not import openpyxl
    from .classkey import ClassKey
    from .report import SubmissionReport

__all__ = [
    "GRADEBOOK_HEADER",
    "GRADEBOOK_DELIMITERS",
    "MOODLE_ID_COLUMN",
    "MOODLE_GRADE_COLUMN",
    "GradebookRow",
    "gradebook_rows",
    "write_gradebook",
    "write_moodle_import",
]

GRADEBOOK_DELIMITERS = {"comma": ",", "semicolon": ";"}
"""The field separators by name: comma for a learning-management-system import (the
default), semicolon for a Czech (or other decimal-comma) Excel opening it by double click,
which reads a comma-separated file as one column."""

GRADEBOOK_HEADER = ("id", "name", "file", "points", "max", "percent", "status")
"""The columns of the gradebook CSV."""

MOODLE_ID_COLUMN = "ID number"
"""The identifier column of the Moodle import: the roster id, mapped in Moodle's
"Identify user by" to the user field "ID number" (``useridnumber``)."""

MOODLE_GRADE_COLUMN = "compass-workbook points"
"""The default grade column of the Moodle import (mapped to a grade item on import)."""


@dataclass
class GradebookRow:
    """One row of the gradebook: a roster student, or a file that names none.

    ``status`` is 'ok', 'no submission', 'flagged' or 'error'; ``points`` is None
    when there are none to give (no submission, an error, withheld).
    """

    student_id: str
    student_name: str
    files: list[str]
    status: str
    points: float | None = None
    max_points: float | None = None
    would_be: tuple[float, float] | None = None
    """The points a flagged file would get, when they are withheld."""
    flags: list[str] = field(default_factory=list)
    error: str = ""
    blocks: dict[str, float | None] = field(default_factory=dict)
    """The points of each block of the rubric ("trendline_24": 4); None where withheld."""

    @property
    def percent(self) -> float | None:
        if self.points is None or not self.max_points:
            return None
        return percent_value(100.0 * self.points / self.max_points)

    def to_dict(self) -> dict:
        return {"student_id": self.student_id, "student_name": self.student_name,
                "files": list(self.files), "status": self.status, "points": self.points,
                "max_points": self.max_points, "percent": self.percent,
                "would_be": list(self.would_be) if self.would_be else None,
                "flags": list(self.flags), "error": self.error, "blocks": dict(self.blocks)}

    def label(self, lang: str = "en") -> str:
        text = f"{self.student_id} {self.student_name}".strip()
        return text or ", ".join(self.files) or message("report.no_identity", lang)

    def points_text(self, lang: str = "en") -> str:
        if self.points is None:
            return "—"
        return f"{number(self.points, lang)}/{number(self.max_points or 0, lang)}"

    def status_text(self, lang: str = "en") -> str:
        """'ok', 'no submission', 'flagged: …; points withheld, would be 404/404', 'error: …'."""
        if self.status == "error":
            return f"{message('grade.error', lang)}: {error_text(self.error, lang)}"
        parts = []
        if self.status == "no submission":
            parts.append(message("grade.no_submission", lang))
        if self.flags:
            flagged = "; ".join(flag_text(f, lang) for f in self.flags)
            parts.append(f"{message('grade.flagged', lang)}: {flagged}")
        if self.would_be is not None:
            parts.append(message("grade.withheld", lang, points=number(self.would_be[0], lang),
                                 max=number(self.would_be[1], lang)))
        return "; ".join(parts) or message("grade.ok", lang)


def _row_of(reports: Sequence[SubmissionReport], student_id: str, student_name: str,
            accept_flagged: bool) -> GradebookRow:
    """The row of one student (or one unnamed file) from their reports (maybe none)."""
    files = [Path(r.path).name for r in reports]
    checked = [r for r in reports if r.status != "error"]
    if not reports:
        return GradebookRow(student_id, student_name, files, "no submission")
    if not checked:
        return GradebookRow(student_id, student_name, files, "error",
                            error="; ".join(r.error for r in reports))
    flags = list(dict.fromkeys(f for r in checked for f in r.flags))
    errors = [r.error for r in reports if r.status == "error"]
    if len(checked) > 1:  # several files: which counts is the instructor's decision
        return GradebookRow(student_id, student_name, files, "flagged", flags=flags,
                            error="; ".join(errors))
    report = checked[0]
    points, most = report.points, report.max_points
    if report.status == "flagged" and not accept_flagged:
        return GradebookRow(student_id, student_name, files, "flagged", None, most,
                            would_be=(points, most), flags=flags,
                            blocks={b.key: None for b in report.scores})
    return GradebookRow(student_id, student_name, files,
                        "flagged" if report.status == "flagged" else "ok", points, most,
                        flags=flags,
                        blocks={b.key: tidy_points(b.points) for b in report.scores})


def gradebook_rows(reports: Sequence[SubmissionReport], key: ClassKey | None = None, *,
                   accept_flagged: bool = False) -> list[GradebookRow]:
    """The gradebook's rows: with ``key`` one per roster student (in roster order), then one
    per file that names none of them; without a key one per file."""
    if key is None:
        return [_row_of([r], r.student_id, r.student_name, accept_flagged) for r in reports]
    from .classkey import student_for_file

    mine: dict[str, list[SubmissionReport]] = {s.id.casefold(): [] for s in key.students}
    strays = []
    for r in reports:
        student = (key.by_id.get(r.student_id.casefold()) if r.student_id
                   else student_for_file(key, r.path))
        if student is None:
            strays.append(r)
        else:
            mine[student.id.casefold()].append(r)
    rows = []
    for s in key.students:
        row = _row_of(mine[s.id.casefold()], s.id, s.name, accept_flagged)
        handed_in_by = [r for r in reports if r.data_owner == s.id and r.student_id != s.id]
        if row.status == "no submission":
            row.flags += [_handed_in_flag(r) for r in handed_in_by]
        rows.append(row)
    rows += [_row_of([r], r.student_id, r.student_name, accept_flagged) for r in strays]
    return rows


def _handed_in_flag(report: SubmissionReport) -> str:
    return (f"their data were handed in by student {report.student_id} "
            f"({report.student_name}) in {Path(report.path).name}")


def write_gradebook(reports: Sequence[SubmissionReport] | Sequence[GradebookRow],
                    path: str | Path, *, key: ClassKey | None = None,
                    accept_flagged: bool = False, force: bool = False,
                    delimiter: str = ",") -> Path:
    """One CSV row per `gradebook_rows` row (``GRADEBOOK_HEADER``), formula-injection-safe
    (`workbook.classwork.csv_safe`), UTF-8 with BOM.  The status column is English whatever the
    class's language (a script may read it); the points column is empty for a student
    who handed in nothing, a file that could not be checked, and a flagged file whose
    points are withheld.  After the status, one column per block of the rubric
    ("trendline_24", …) holds the points of that block, empty where the points are.

    ``delimiter`` is ``","`` or ``";"``, or its name in `GRADEBOOK_DELIMITERS`.

    Raises
    ------
    WorkbookError
        If ``delimiter`` is another one.
    """
    separator = GRADEBOOK_DELIMITERS.get(delimiter, delimiter)
    if separator not in GRADEBOOK_DELIMITERS.values():
        raise WorkbookError(f"gradebook delimiter {delimiter!r}: use one of "
                            f"{', '.join(GRADEBOOK_DELIMITERS)}")
    rows = _as_rows(reports, key, accept_flagged)
    blocks = list(dict.fromkeys(k for r in rows for k in r.blocks))
    lines = [(r.student_id, r.student_name, ", ".join(r.files), _blank(r.points),
              _blank(r.max_points), _blank(r.percent), r.status_text("en"),
              *(_blank(r.blocks.get(k)) for k in blocks)) for r in rows]
    return write_csv(path, (*GRADEBOOK_HEADER, *blocks), lines, force=force,
                     delimiter=separator)


def write_moodle_import(reports: Sequence[SubmissionReport] | Sequence[GradebookRow],
                        path: str | Path, *, key: ClassKey | None = None,
                        accept_flagged: bool = False, force: bool = False,
                        grade_column: str = MOODLE_GRADE_COLUMN) -> Path:
    """A CSV for Moodle's grade import: ``ID number`` (the roster id) and one grade column.

    One line per row that has a student id; a row without points gets an empty grade,
    which Moodle imports as "no grade".  A file that names no student has no line: a
    line with an empty identifier would not be rejected by Moodle's import but given to
    the user of the line before it.
    """
    rows = [r for r in _as_rows(reports, key, accept_flagged) if r.student_id]
    lines = [(r.student_id, _blank(r.points)) for r in rows]
    return write_csv(path, (MOODLE_ID_COLUMN, grade_column), lines, force=force)


def _as_rows(reports, key, accept_flagged) -> list[GradebookRow]:
    if reports and isinstance(reports[0], GradebookRow):
        return list(reports)
    return gradebook_rows(reports, key, accept_flagged=accept_flagged)


def _blank(value: float | None) -> float | str:
    return "" if value is None else value

