"""Annotated copies of checked submissions, to give back to the student.

Wrong cells are red and missing ones yellow, each with a comment that says why without
giving the answer away: a wrong value is "not within 0.1 % of the expected value" (a
relative tolerance of `workbook.classwork.grading`, said as a percentage so that it tells nothing
about the expected value's size) or "not within ±0.0005" (an absolute one), a missing
one is empty, text or an error value.  A first sheet, "Checked" ("Kontrola" in Czech),
holds the file, the student, the score, the colour legend and, per block of the rubric
(per defined name without one), its cells, how many are right, wrong, missing and
consistent, and its points.  A consistent cell is not coloured; its comment says what it
is consistent with.  Every text is in the report's
language (`workbook.classwork.messages`).  The expected values stay in the instructor's report
(terminal, ``--json``).  The copy goes beside the submission as
``<stem>-checked.xlsx`` (`checked_copy_path`) and the original is never touched.
"""

from __future__ import annotations

from pathlib import Path

from openpyxl.comments import Comment
from openpyxl.packaging.custom import StringProperty
from openpyxl.styles import Alignment, Font, PatternFill
from openpyxl.utils import get_column_letter
from openpyxl.workbook.workbook import Workbook

from ..errors import WorkbookError
from ..reading.untrusted import open_untrusted_workbook
from ..writing.cached import saved_values
from ..writing.reproducible import save_workbook_reproducibly
from ..writing.textcells import write_text
from .grading import Tolerance, tolerance_for
from .messages import (
    MESSAGES,
    consistent_reason,
    equation_text,
    message,
    number,
    percent,
    reason_text,
)
from .report import STATUS_ORDER, CellResult, SubmissionReport, show_points, student_label

__all__ = [
    "ANNOTATED_PROPERTY",
    "CHECKED_SHEET",
    "annotate_submission",
    "checked_copy_path",
    "cell_comment",
]

CHECKED_SHEET = "Checked"
"""The title of the summary sheet put first in the annotated copy (in English; its
Czech title is ``message("sheet.checked", "cs")``, "Kontrola")."""

_WRONG_FILL = PatternFill("solid", start_color="FFFF9999", end_color="FFFF9999")
_MISSING_FILL = PatternFill("solid", start_color="FFFFE699", end_color="FFFFE699")
_AUTHOR = "compass-workbook verify"
_BOLD = Font(name="Calibri", bold=True)  # the workbooks' font (workbook.writing.styles)


ANNOTATED_PROPERTY = "compass_workbook_checked"
"""The custom document property that marks an annotated copy (verify skips such files)."""


def checked_copy_path(path: str | Path, folder: str | Path | None = None) -> Path:
    """Where the annotated copy of a submission goes: ``<stem>-checked.xlsx`` beside it,
    or in ``folder`` when one is given."""
    path = Path(path)
    name = f"{path.stem}-checked.xlsx"
    return Path(folder) / name if folder is not None else path.with_name(name)


def cell_comment(result: CellResult, lang: str = "en") -> str:
    """The comment on a wrong or missing cell, in ``lang``: why, never the expected value.

    A wrong number gets its tolerance as the rule says it, never as a width computed
    from the expected value: a relative tolerance as a percentage of the expected value
    (with its absolute floor), an absolute one as ± a number (`workbook.classwork.grading.Tolerance`).
    """
    equation = (message("comment.equation", lang, equation=equation_text(result.equation, lang))
                if result.equation else "")
    if result.status == "consistent":
        return message("comment.consistent", lang,
                       reason=consistent_reason(result.upstream, lang), equation=equation)
    if result.status == "wrong":
        if isinstance(result.expected, str):
            return message("comment.wrong_text", lang, equation=equation)
        return _wrong_number(tolerance_for(result.name, result.index, result.quantity),
                             equation, lang)
    reason = result.reason
    if reason == "empty":
        why = message("comment.empty", lang)
    else:
        held = reason_text(reason, lang, held=True)
        why = message("comment.holds", lang, what=held) if held else reason_text(reason, lang)
    if not reason.endswith("not a number"):
        why += message("comment.number_expected", lang)
    return message("comment.missing", lang, why=why, equation=equation)


def _wrong_number(tol: Tolerance, equation: str, lang: str) -> str:
    if tol.rel > 0:
        key = "comment.wrong_relative_floor" if tol.abs > 0 else "comment.wrong_relative"
        return message(key, lang, rel=number(100 * tol.rel, lang, 3),
                       abs=number(tol.abs, lang, 2), equation=equation)
    return message("comment.wrong_absolute", lang, abs=number(tol.abs, lang, 3),
                   equation=equation)


def annotate_submission(report: SubmissionReport, out: str | Path | None = None, *,
                        force: bool = False, readable: str | Path | None = None) -> Path:
    """Write a copy of the submission for the student: the "Checked" sheet first, wrong
    cells red and missing ones yellow, each with a comment (`cell_comment`) that never
    shows the expected value; the original is never touched.

    ``readable`` is the .xlsx to read when the submission itself is not one (an .ods
    converted by LibreOffice); the copy is named after the submission.

    openpyxl reads the charts back and writes them again, so the copy keeps them (with
    only the chart formatting openpyxl models); shapes and text boxes drawn by hand are
    not kept.

    Raises
    ------
    OutputExistsError
        If the copy exists and ``force`` is false.
    SubmissionError
        If the submission cannot be read (it could be when it was checked).
    """
    source = Path(report.path)
    target = Path(out) if out is not None else checked_copy_path(source)
    if target.resolve() == source.resolve():
        raise WorkbookError(f"{target}: the annotated copy would overwrite the submission")
    lang = report.lang or "en"
    wb = open_untrusted_workbook(source if readable is None else Path(readable), data_only=False)
    cached = saved_values(wb, open_untrusted_workbook(source if readable is None else Path(readable), data_only=True))
    for r in report.cells:
        if r.status == "right" or not r.cell or r.sheet not in wb.sheetnames:
            continue
        cell = wb[r.sheet][r.cell]
        if r.status != "consistent":  # a consistent cell earns its points: no colour
            cell.fill = _WRONG_FILL if r.status == "wrong" else _MISSING_FILL
        cell.comment = Comment(cell_comment(r, lang), _AUTHOR, width=260, height=70)
    _add_checked_sheet(wb, report, lang)
    if ANNOTATED_PROPERTY not in wb.custom_doc_props.names:
        wb.custom_doc_props.append(StringProperty(name=ANNOTATED_PROPERTY, value=_AUTHOR))
    return save_workbook_reproducibly(wb, target, force=force, cached=cached)


def _add_checked_sheet(wb: Workbook, report: SubmissionReport, lang: str) -> None:
    """The summary sheet, first and selected (openpyxl renames it if the title is taken)."""
    ws = wb.create_sheet(message("sheet.checked", lang), 0)
    for sheet in wb.worksheets:
        sheet.sheet_view.tabSelected = False
    ws.sheet_view.tabSelected = True
    wb.active = 0
    write_text(ws["A1"], message("checked.title", lang)).font = Font(name="Calibri", bold=True,
                                                                        size=14)
    score = message("checked.score_text", lang, points=show_points(report.points, lang),
                    max=show_points(report.max_points, lang),
                    percent=percent(report.percent, lang))
    rows = [(message("checked.file", lang), Path(report.path).name),
            (message("checked.student", lang), student_label(report, lang)),
            (message("checked.score", lang), score)]
    for r, (label, text) in enumerate(rows, start=3):
        write_text(ws.cell(r, 1), label).font = _BOLD
        write_text(ws.cell(r, 2), text)
    if report.read_from:
        write_text(ws.cell(6, 1), message("checked.read_from", lang)).font = _BOLD
        write_text(ws.cell(6, 2), f".{report.read_from}")
    write_text(ws["A7"], message("checked.colours", lang)).font = _BOLD
    ws["A8"].fill = _WRONG_FILL
    write_text(ws["A8"], message("checked.red", lang))
    write_text(ws["B8"], message("checked.red_means", lang))
    ws["A9"].fill = _MISSING_FILL
    write_text(ws["A9"], message("checked.yellow", lang))
    write_text(ws["B9"], message("checked.yellow_means", lang))
    write_text(ws["B10"], message("checked.comments", lang))
    if report.count("consistent"):
        write_text(ws["A11"], message("checked.no_colour", lang))
        write_text(ws["B11"], message("checked.consistent_means", lang))
    blocks = report.blocks
    present = {c.status for c in report.cells}
    extra = [s for s in STATUS_ORDER if s in present] + sorted(present - set(STATUS_ORDER))
    statuses = ["right", "wrong", "missing", *(s for s in extra
                                               if s not in ("right", "wrong", "missing"))]
    with_points = any(b.points is not None for b in blocks)
    header = [message("checked.block" if with_points else "checked.name", lang),
              message("checked.range", lang),
              *(_status_word(s, lang) for s in statuses)]
    if with_points:
        header += [message("summary.points", lang), message("checked.max_points", lang)]
    for c, text in enumerate(header, start=1):
        cell = write_text(ws.cell(12, c), text)
        cell.font = _BOLD
        if c >= 3:  # above the counts, aligned as they are
            cell.alignment = Alignment(horizontal="right")
    for r, block in enumerate(blocks, start=13):
        write_text(ws.cell(r, 1), block.name)
        write_text(ws.cell(r, 2), block.range.split("!", 1)[-1])
        for c, status in enumerate(statuses, start=3):
            ws.cell(r, c, block.counts.get(status, 0))
        if with_points and block.points is not None:
            ws.cell(r, 3 + len(statuses), block.points)
            ws.cell(r, 4 + len(statuses), block.max_points)
    ws.page_setup.fitToWidth, ws.page_setup.fitToHeight = 1, 0  # printed: one page wide
    ws.sheet_properties.pageSetUpPr.fitToPage = True
    ws.column_dimensions["A"].width = 24
    # the ranges (a block of several names has several); the longer texts of column B run over
    ws.column_dimensions["B"].width = min(40, max([12, *(len(b.range.split("!", 1)[-1]) + 2
                                                         for b in blocks)]))
    for c in range(3, len(header) + 1):
        ws.column_dimensions[get_column_letter(c)].width = 12


def _status_word(status: str, lang: str) -> str:
    key = f"status.{status}"
    return message(key, lang) if key in MESSAGES else status
