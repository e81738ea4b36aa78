"""Check students' saved workbooks: every answer cell found by its defined name and graded.

``verify_submission(path, key)`` reads the values a submission saved
(`workbook.reading.submission`), finds each answer by its workbook-scope defined name and
grades it under the tolerance of its kind of quantity (`workbook.classwork.grading`).  With a
class key (`workbook.classwork.classkey`) the expected values are the student's, and a
submission holding another student's data is flagged; without one the workbook is
checked against the core itself (`workbook.classwork.rebuild`).  `check_submissions` checks many
files (on processes) and writes the gradebook (`workbook.classwork.gradebook`) and annotated
copies (`workbook.classwork.annotate`); `workbook.classwork.report` holds the reports and their text.

A file saved by a program, never by a spreadsheet (formulas but no cached values),
is recalculated in LibreOffice when it is installed, and refused otherwise with
`UncalculatedWorkbookError`, which says how to fix it.
"""

from __future__ import annotations

import dataclasses
import multiprocessing
import tempfile
from collections.abc import Iterable, Sequence
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field
from pathlib import Path

from openpyxl.cell.cell import Cell
from openpyxl.workbook.workbook import Workbook

from ..atomic import check_output_free, make_output_folder
from ..errors import (
    LibreOfficeError,
    OutputExistsError,
    OutputFolderError,
    OutputWriteError,
    SubmissionError,
    UncalculatedWorkbookError,
    WorkbookError,
)
from ..parallel import long_lived_frozen, process_map
from ..progress import Progress
from ..reading.budget import MEMORY_LIMIT_MB, file_budget
from ..reading.cellreader import SubmissionCells, custom_properties
from ..reading.converted import convert_to_xlsx, convertible_kind
from ..reading.submission import named_cells, open_submission_values, read_identity
from ..reading.untrusted import one_line
from ..recalc import find_soffice, recalculate, recalculate_many
from .annotate import ANNOTATED_PROPERTY, annotate_submission, checked_copy_path
from .classkey import ClassKey, load_key, match_student
from .followthrough import follow_through
from .gradebook import GradebookRow, gradebook_rows, write_gradebook, write_moodle_import
from .grading import Expectation, Tolerance, grade_found, tolerance_for
from .messages import workbook_language
from .rebuild import expectations_from_workbook
from .report import CellResult, SubmissionReport
from .rubric import DEFAULT_RUBRIC, BlockScore, Rubric, score_blocks

__all__ = [
    "verify_submission",
    "verify_submissions",
    "VerifyRun",
    "check_submissions",
    "UNTOUCHED_FLAG",
]


def _grade(wb: Workbook, cells: Sequence[Expectation],
           values: Sequence[float | str]) -> list[CellResult]:
    """A result per answer cell: ``cells`` say where and what (their own values unused),
    ``values`` what is expected in each."""
    results = []
    append = results.append
    found_by_name: dict[str, list[tuple[str, str, Cell]] | None] = {}
    for e, expected, tolerance in zip(cells, values, _tolerances(cells), strict=True):
        found = found_by_name.get(e.name, _UNREAD)
        if found is _UNREAD:
            found = found_by_name[e.name] = named_cells(wb, e.name)
        if found is None:
            append(CellResult(e.name, e.index, e.quantity, e.sheet, "", expected, None,
                              "missing", f"defined name {e.name} not found", e.equation))
        elif e.index >= len(found):
            append(CellResult(e.name, e.index, e.quantity, found[0][0], "", expected, None,
                              "missing", f"outside the range of {e.name}", e.equation))
        else:
            sheet, coordinate, cell = found[e.index]
            value = cell.value
            status, reason = grade_found(tolerance, expected, value, cell)
            append(CellResult(e.name, e.index, e.quantity, sheet, coordinate, expected, value,
                              status, reason, e.equation))
    return results


_UNREAD = object()

_TOLERANCES: dict[int, tuple[Sequence[Expectation], list[Tolerance]]] = {}


def _tolerances(cells: Sequence[Expectation]) -> list[Tolerance]:
    """The tolerance of every answer cell (`tolerance_for`), worked out once for the
    answer cells every student of a class key shares."""
    known = _TOLERANCES.get(id(cells))
    if known is None or known[0] is not cells:
        if len(_TOLERANCES) >= 8:
            _TOLERANCES.clear()
        known = _TOLERANCES[id(cells)] = (
            cells, [tolerance_for(e.name, e.index, e.quantity) for e in cells])
    return known[1]


FOLLOW_THROUGH = True
"""Grade errors carried forward as consistent (the benchmark measures it switched off)."""


def _grade_fairly(wb: Workbook, cells: Sequence[Expectation], values: Sequence[float | str],
                  rubric: Rubric) -> tuple[list[CellResult], list[BlockScore]]:
    """The cells graded (`_grade`) with follow-through (`workbook.classwork.followthrough`),
    and the points of every block of the rubric (`workbook.classwork.rubric`)."""
    results = _grade(wb, cells, values)
    if FOLLOW_THROUGH:
        results = follow_through(wb, cells, results)
    return results, score_blocks(results, rubric)


def _has_uncached_formulas(wb: SubmissionCells, results: Sequence[CellResult]) -> bool:
    """Whether the empty answer cells hold formulas whose values were never computed."""
    for r in results:
        if r.status == "missing" and r.reason == "empty" and r.cell and r.sheet:
            if wb.cell(r.sheet, r.cell).formula:
                return True
    return False


UNTOUCHED_FLAG = "no answers filled in"
"""The flag of a submission whose every answer cell is empty (the exercise handed back)."""


def _untouched(results: Sequence[CellResult]) -> bool:
    return bool(results) and all(r.status == "missing" and r.reason == "empty"
                                 for r in results)


def _check_open(path: Path, key: ClassKey | None, wb: Workbook) -> SubmissionReport:
    identity = read_identity(wb)
    if key is None:
        expectations, against = expectations_from_workbook(wb, path)
        results, scores = _grade_fairly(wb, expectations, [e.value for e in expectations],
                                        DEFAULT_RUBRIC)
        flags = [UNTOUCHED_FLAG] if _untouched(results) else []
        return SubmissionReport(str(path), "flagged" if flags else "checked",
                                identity.get("student_id", ""),
                                identity.get("student_name", ""),
                                identity.get("variant_id", ""), results, flags,
                                against=against, lang=workbook_language(wb.sheetnames),
                                scores=scores)
    submitter, owner, flags = match_student(key, path, wb, identity)
    results, scores = _grade_fairly(wb, owner.cells, owner.values, key.rubric)
    if _untouched(results):
        flags.append(UNTOUCHED_FLAG)
    return SubmissionReport(
        str(path), "flagged" if flags else "checked", submitter.id, submitter.name,
        identity.get("variant_id", owner.variant_id), results, flags,
        against=f"key of student {owner.id}", lang=workbook_language(wb.sheetnames),
        data_owner=owner.id,
        scores=scores,
    )


_NEEDS_RECALC = "needs recalculation"
"""The status of a report `verify_submissions` recalculates in its one LibreOffice call."""


def verify_submission(path: str | Path, key: ClassKey | None = None, *,
                      recalc: bool = True, recalculated: Path | None = None,
                      defer_recalc: bool = False) -> SubmissionReport:
    """Check one submitted workbook.

    Parameters
    ----------
    path : str or Path
    key : ClassKey, optional
        The class key; without it the workbook is checked against the core.
    recalc : bool
        Recalculate in LibreOffice a file whose formulas carry no saved values.
    recalculated : Path, optional
        That recalculation, made already (`verify_submissions` makes them in one call).
    defer_recalc : bool
        Instead of recalculating it here, return a report of status "needs
        recalculation" (for `verify_submissions`' batch).

    Returns
    -------
    SubmissionReport
        Never raises for a fault of the file: ``status == 'error'`` and ``error`` holds
        the one-line message.
    """
    path = Path(path)
    try:
        kind = convertible_kind(path) if recalc else ""
        if kind:
            return _verify_converted(path, kind, key)
        if recalculated is not None:
            report, _ = _read_and_check(path, recalculated, key)
            report.recalculated = True
            return report
        report, uncached = _read_and_check(path, path, key)
        if uncached:
            if defer_recalc and recalc and find_soffice() is not None:
                return SubmissionReport(str(path), _NEEDS_RECALC)
            if not recalc or find_soffice() is None:
                raise UncalculatedWorkbookError(
                    f"{path.name}: formulas without computed values (saved by a program, never "
                    "by a spreadsheet); open it in Excel or LibreOffice, save it and check it "
                    "again, or install LibreOffice (libreoffice-calc-nogui) to recalculate it"
                )
            with tempfile.TemporaryDirectory(prefix="compass-verify-") as scratch:
                try:
                    recalculated = recalculate(path, Path(scratch) / "recalculated.xlsx")
                except LibreOfficeError as exc:
                    raise UncalculatedWorkbookError(f"{path.name}: formulas without computed "
                                                    f"values, and {exc}") from None
                report, _ = _read_and_check(path, recalculated, key)
            report.recalculated = True
        return report
    except SubmissionError as exc:
        message = one_line(exc)
        if path.name not in message:
            message = f"{one_line(path.name)}: {message}"
        return SubmissionReport(str(path), "error", error=message)
    except MemoryError:
        return SubmissionReport(str(path), "error", error=(
            f"{one_line(path.name)}: checking it needed more than {MEMORY_LIMIT_MB} MB and was "
            "stopped; an exercise needs a few MB, so hand in a fresh copy"))
    except Exception as exc:  # noqa: BLE001 - whatever one file holds, the batch goes on
        return SubmissionReport(str(path), "error", error=(
            f"{one_line(path.name)}: could not be checked ({type(exc).__name__}: "
            f"{one_line(exc)[:160]}); open it in Excel or LibreOffice, save it and hand it in "
            "again"))


def _verify_converted(path: Path, kind: str, key: ClassKey | None) -> SubmissionReport:
    """An .ods or .xls converted by LibreOffice (outside the file's budget) into a
    temporary .xlsx, read as any .xlsx: the same reader, limits and budget."""
    with tempfile.TemporaryDirectory(prefix="compass-verify-") as scratch:
        xlsx = convert_to_xlsx(path, scratch)
        try:
            report, _ = _read_and_check(path, xlsx, key)
        except SubmissionError as exc:  # named after the hand-in, not the scratch file
            detail = one_line(exc).removeprefix(f"{xlsx}: ").removeprefix(f"{xlsx.name}: ")
            raise type(exc)(f"{one_line(path.name)} (converted from .{kind}): {detail}") \
                from None
    report.read_from = kind
    return report


def _read_and_check(path: Path, source: Path,
                    key: ClassKey | None) -> tuple[SubmissionReport, bool]:
    """Read ``source`` (the submission or its recalculation) within the file's time and
    memory budget, grade it as ``path``; also whether empty answers hold formulas never
    computed.  The grading is inside the budget too: follow-through reads the cells the
    key's formulas refer to, and without a key the core is rebuilt from the file."""
    with file_budget(path):
        wb = open_submission_values(source, names=key.graded_names if key else None)
        # grading may read more of the file (a cell a formula of the key refers to)
        report = _check_open(path, key, wb)
        return report, _has_uncached_formulas(wb, report.cells)


def _verify_job(job: tuple[Path, bool, Path | None], key: ClassKey | None
                ) -> SubmissionReport | tuple:
    path, recalc, recalculated = job
    report = verify_submission(path, key, recalc=recalc, recalculated=recalculated,
                               defer_recalc=True)
    # From a worker the report's cells travel as plain tuples: pickle writes and reads a
    # named tuple through its class, five times as slowly.
    return _packed(report) if multiprocessing.parent_process() is not None else report


def _packed(report: SubmissionReport) -> tuple:
    head = {f.name: getattr(report, f.name) for f in dataclasses.fields(report)
            if f.name != "cells"}
    return head, list(map(tuple, report.cells))


def _unpacked(item: SubmissionReport | tuple) -> SubmissionReport:
    if isinstance(item, SubmissionReport):
        return item
    head, cells = item
    return SubmissionReport(**head, cells=list(map(CellResult._make, cells)))


def verify_submissions(paths: Iterable[str | Path], key: ClassKey | None = None, *,
                       recalc: bool = True, quiet: bool = False,
                       workers: int | None = None) -> list[SubmissionReport]:
    """Check many files; a broken one gets an error report and the rest are still checked.

    ``workers`` processes share the files (default: 2 on a multi-core machine for 8 files
    or more); the reports come back in the order of ``paths`` whatever it is.  Two or
    more checked files of one student are all flagged ("two files for student 101: a.xlsx,
    b.xlsx"); which one counts is the instructor's decision.
    """
    jobs = [(Path(p), recalc, None) for p in paths]
    reports: list[SubmissionReport] = []
    with Progress(len(jobs), "submissions", quiet=quiet) as bar, long_lived_frozen():
        try:
            # a report holds hundreds of results that live as long as the run (1.6 million
            # for a class of 3 000): no collection walks them while they are gathered
            with process_map(_verify_job, jobs, workers, shared=key,
                             pause_collector=True) as outcomes:
                for outcome in outcomes:
                    reports.append(_unpacked(outcome))
                    bar.advance()
        except BrokenProcessPool:
            # A worker was killed (the system's out-of-memory killer, say): the files
            # it had not reported are checked here, each within its own budget.
            for job in jobs[len(reports):]:
                reports.append(_unpacked(_verify_job(job, key)))
                bar.advance()
    _recalculate_together(reports, key)
    _flag_duplicates(reports)
    _flag_data_owners(reports)
    return reports


def _recalculate_together(reports: list[SubmissionReport], key: ClassKey | None) -> None:
    """The files saved without computed values (and past every check of the reader),
    recalculated in one LibreOffice call, not one start-up per file, and checked again."""
    waiting = [i for i, r in enumerate(reports) if r.status == _NEEDS_RECALC]
    if not waiting:
        return
    with tempfile.TemporaryDirectory(prefix="compass-verify-") as scratch:
        paths = [Path(reports[i].path) for i in waiting]
        try:
            results = recalculate_many(paths, scratch)
        except LibreOfficeError as exc:
            results = [exc] * len(paths)
        for i, path, result in zip(waiting, paths, results, strict=True):
            if isinstance(result, LibreOfficeError):
                reports[i] = SubmissionReport(str(path), "error", error=(
                    f"{one_line(path.name)}: formulas without computed values, and "
                    f"{one_line(result)}"))
            else:
                reports[i] = verify_submission(path, key, recalculated=result)


_COUNT_WORDS = {2: "two", 3: "three", 4: "four"}


def _flag_duplicates(reports: Sequence[SubmissionReport]) -> None:
    """Flag every checked report whose student id another checked report has too."""
    by_student: dict[str, list[SubmissionReport]] = {}
    for r in reports:
        if r.status != "error" and r.student_id:
            by_student.setdefault(r.student_id.casefold(), []).append(r)
    for group in by_student.values():
        if len(group) < 2:
            continue
        names = ", ".join(Path(r.path).name for r in group)
        count = _COUNT_WORDS.get(len(group), str(len(group)))
        for r in group:
            r.flags.append(f"{count} files for student {group[0].student_id}: {names}")
            r.status = "flagged"


def _flag_data_owners(reports: Sequence[SubmissionReport]) -> None:
    """Flag the file of a student whose given data another student's file holds."""
    by_student = {r.student_id: r for r in reports if r.status != "error" and r.student_id}
    for r in reports:
        if r.status == "error" or not r.data_owner or r.data_owner == r.student_id:
            continue
        owner = by_student.get(r.data_owner)
        if owner is not None:
            owner.flags.append(f"their data were handed in by student {r.student_id} "
                               f"({r.student_name}) in {Path(r.path).name}")
            owner.status = "flagged"


@dataclass
class VerifyRun:
    """What `check_submissions` did: the reports and the files it wrote."""

    reports: list[SubmissionReport]
    gradebook: Path | None = None
    annotated: list[Path] = field(default_factory=list)
    annotate_errors: list[str] = field(default_factory=list)
    skipped: list[tuple[Path, str]] = field(default_factory=list)
    """Files given but not checked, with the reason (the class's own outputs)."""
    rows: list[GradebookRow] = field(default_factory=list)
    """The gradebook's rows (one per roster student with a key), whether written or not."""
    moodle: Path | None = None
    lang: str = "en"
    accept_flagged: bool = False

    @property
    def all_read(self) -> bool:
        """True when every file could be read and checked (the exit status is 0)."""
        return all(r.status != "error" for r in self.reports) and not self.annotate_errors

    def to_dict(self) -> dict:
        return {"all_read": self.all_read,
                "gradebook": str(self.gradebook) if self.gradebook else None,
                "moodle": str(self.moodle) if self.moodle else None, "lang": self.lang,
                "annotated": [str(p) for p in self.annotated],
                "annotate_errors": self.annotate_errors,
                "skipped": [{"file": str(p), "reason": why} for p, why in self.skipped],
                "submissions": [r.to_dict() for r in self.reports],
                "gradebook_rows": [row.to_dict() for row in self.rows]}


def _class_output(path: Path, key: ClassKey | None) -> str:
    """Why ``path`` is not a submission ('' when it is one): the class's answer key, or
    an annotated copy that an earlier ``verify --annotate`` wrote (recognised by the
    document property it carries, not by its name, so ``verify DIR/*.xlsx`` can be run
    again and a student called "Eva Checked" is still graded)."""
    if key is not None and key.answer_key and \
            path.resolve() == (Path(key.path).parent / key.answer_key).resolve():
        return "the class's answer key"
    if ANNOTATED_PROPERTY in custom_properties(path):
        return "an annotated copy written by verify --annotate"
    return ""


def _once(paths: Sequence[str | Path]) -> tuple[list[Path], list[tuple[Path, str]]]:
    """The paths with each file once (the first time it is given), and the repeats."""
    seen: set[Path] = set()
    kept, repeats = [], []
    for item in paths:
        path = Path(item)
        try:
            real = path.resolve()
        except (OSError, RuntimeError):
            real = path.absolute()
        if real in seen:
            repeats.append((path, "given more than once; checked once"))
        else:
            seen.add(real)
            kept.append(path)
    return kept, repeats


def check_submissions(paths: Sequence[str | Path], *, key: str | Path | None = None,
                      gradebook: str | Path | None = None, annotate: bool = False,
                      annotate_dir: str | Path | None = None,
                      force: bool = False, recalc: bool = True,
                      quiet: bool = False, gradebook_delimiter: str = ",",
                      lang: str = "", accept_flagged: bool = False,
                      moodle: str | Path | None = None) -> VerifyRun:
    """Verify many submissions; optionally write a gradebook, a Moodle import and
    annotated copies.

    ``gradebook_delimiter`` separates the gradebook's fields: ``","`` (what
    learning-management systems import) or ``";"`` (what a Czech Excel opens), or their
    names (`workbook.classwork.gradebook.GRADEBOOK_DELIMITERS`).  ``annotate_dir`` puts the
    annotated copies there instead of beside each submission (a read-only folder of
    submissions); it implies ``annotate``.

    ``lang`` ('en' or 'cs') is the language of the reports and annotated copies; by
    default the class's (its manifest), else each workbook's own (its sheet titles),
    else English.  ``accept_flagged`` gives a flagged file its points in the gradebook
    (withheld otherwise).

    The outputs are checked before any work (`OutputExistsError` without ``force``).
    A file given twice is checked once.  A broken submission gets an error report and
    the others are still checked; the gradebook is written first, and an output that
    cannot be written (a full disk, a read-only folder) is recorded in
    ``annotate_errors`` while the reports and the other outputs are kept.
    """
    class_key = load_key(key) if key is not None else None
    unique, skipped = _once(paths)
    reasons = [(p, _class_output(p, class_key)) for p in unique]
    skipped = [(p, why) for p, why in reasons if why] + skipped
    paths = [p for p, why in reasons if not why]
    folder = Path(annotate_dir) if annotate_dir is not None else None
    annotate = annotate or folder is not None
    for output in (gradebook, moodle):
        if output is not None:
            check_output_free(output, force=force)
    if folder is not None:
        make_output_folder(folder, "a folder for the annotated copies")
    if annotate:
        check_output_free([checked_copy_path(p, folder) for p in paths], force=force)
    reports = verify_submissions(paths, class_key, recalc=recalc, quiet=quiet)
    run_lang = lang or (class_key.lang if class_key is not None else "")
    for report in reports:
        report.lang = run_lang or report.lang or "en"
    run = VerifyRun(reports, skipped=skipped, accept_flagged=accept_flagged,
                    lang=run_lang or next((r.lang for r in reports), "en"))
    run.rows = gradebook_rows(reports, class_key, accept_flagged=accept_flagged)
    # The gradebook and the Moodle import first: a copy that cannot be written loses nothing.
    if gradebook is not None:
        try:
            run.gradebook = write_gradebook(run.rows, gradebook, force=force,
                                            delimiter=gradebook_delimiter)
        except (OutputWriteError, OutputFolderError, OutputExistsError) as exc:
            run.annotate_errors.append(one_line(exc))
    if moodle is not None:
        try:
            run.moodle = write_moodle_import(run.rows, moodle, force=force)
        except (OutputWriteError, OutputFolderError, OutputExistsError) as exc:
            run.annotate_errors.append(one_line(exc))
    if annotate:
        for report in reports:
            if report.status == "error":
                continue
            try:
                run.annotated.append(
                    _annotate(report, checked_copy_path(report.path, folder), force))
            except MemoryError:
                run.annotate_errors.append(
                    f"{one_line(Path(report.path).name)}: the annotated copy needed more than "
                    f"{MEMORY_LIMIT_MB} MB and was not written")
            except (WorkbookError, OSError) as exc:
                text = one_line(exc)
                if isinstance(exc, OutputFolderError) and folder is None:
                    text += " (or write the copies elsewhere with --annotate-dir DIR)"
                run.annotate_errors.append(text)
    return run


def _annotate(report: SubmissionReport, target: Path, force: bool) -> Path:
    """The annotated copy, written within the file's budget (openpyxl loads the whole
    student's file); an .ods or .xls is converted again, by LibreOffice outside it."""
    if not report.read_from:
        with file_budget(report.path):
            return annotate_submission(report, target, force=force)
    with tempfile.TemporaryDirectory(prefix="compass-annotate-") as scratch:
        readable = convert_to_xlsx(report.path, scratch)
        with file_budget(report.path):
            return annotate_submission(report, target, force=force, readable=readable)
