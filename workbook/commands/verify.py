"""``compass-workbook verify``: check students' saved workbooks, with or without a class key.

Calls `workbook.classwork.verify.check_submissions` and prints one summary line per file (then
one line per defined name that is not all right; ``--verbose``: every cell), a table of
the class (per student: points, status) and a closing line, in the class's language;
or with ``--json`` one JSON object.  Exit status 0 when every file could be read and
checked (even with wrong answers), 1 otherwise.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
from typing import TYPE_CHECKING

from ..classwork.gradebook import GRADEBOOK_DELIMITERS
from ..classwork.messages import message, skip_text
from ..writing.i18n import LANGUAGES

if TYPE_CHECKING:
    from ..classwork.verify import VerifyRun

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "verify",
        help="check submitted workbooks against a class key or against the core",
        description=(
            "Read the values a spreadsheet saved in each SUBMISSION, find the answers by "
            "their defined names and compare them with the expected values (the class key, "
            "or without --key the core recomputed from the workbook's own parameters). "
            "Reports each defined name that is not all right in one line (how many cells are "
            "wrong or missing, the largest error), every cell with --verbose, and ends with "
            "a table of the class. An .ods or .xls hand-in is read through LibreOffice."
        ),
    )
    parser.add_argument("submissions", nargs="+", metavar="SUBMISSION",
                        help="submitted .xlsx files (.ods and .xls are converted by "
                             "LibreOffice when it is installed)")
    parser.add_argument("--key", metavar="DIR/manifest.json",
                        help="the class key written by 'compass-workbook class' (a folder "
                             "holding manifest.json also works)")
    parser.add_argument("--json", action="store_true", help="print one JSON report instead")
    parser.add_argument("--gradebook", metavar="FILE.csv",
                        help="write one CSV row per submission (id, name, file, points, max, "
                             "percent, status) for a learning-management system")
    parser.add_argument("--moodle", metavar="FILE.csv",
                        help="write a CSV for Moodle's grade import: 'ID number' (the roster "
                             "id) and the points, one line per roster student")
    parser.add_argument("--accept-flagged", action="store_true",
                        help="give flagged files their points in the gradebook and the "
                             "Moodle import (withheld by default)")
    parser.add_argument("--lang", choices=LANGUAGES,
                        help="language of the report, the Checked sheet and the comments "
                             "(default: the class's, from the manifest; else the workbook's; "
                             "else en)")
    parser.add_argument("--gradebook-delimiter", choices=sorted(GRADEBOOK_DELIMITERS),
                        default="comma",
                        help="the gradebook's field separator: comma (default, what "
                             "learning-management systems import) or semicolon (what a "
                             "Czech Excel opens as columns)")
    parser.add_argument("--annotate", action="store_true",
                        help="write <stem>-checked.xlsx beside each submission for the "
                             "student: a first 'Checked' sheet (score, legend, counts), wrong "
                             "cells red and missing ones yellow, with comments saying why "
                             "(never the expected value)")
    parser.add_argument("--annotate-dir", metavar="DIR",
                        help="write the annotated copies into DIR (created if missing) instead "
                             "of beside the submissions (a read-only folder); implies --annotate")
    parser.add_argument("--force", action="store_true",
                        help="overwrite an existing gradebook or annotated copy")
    parser.add_argument("--no-recalc", action="store_true",
                        help="refuse files without computed values instead of recalculating "
                             "them in LibreOffice")
    parser.add_argument("--verbose", action="store_true",
                        help="list every wrong or missing cell under its defined name's line")
    parser.add_argument("--all-cells", action="store_true",
                        help="list the right cells too")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)
    return parser


_CONTROL = re.compile("[\x00-\x08\x0b-\x1f\x7f-\x9f]")


def _printable(text: str) -> str:
    """Text for the terminal: a control character from a roster or a file name (ESC
    starts an escape sequence) becomes '?'; line ends stay."""
    return _CONTROL.sub("?", text)


def run(args: argparse.Namespace) -> int:
    from ..classwork.report import format_report, format_summary
    from ..classwork.verify import check_submissions

    result = check_submissions(
        args.submissions, key=args.key, gradebook=args.gradebook, annotate=args.annotate,
        annotate_dir=args.annotate_dir,
        force=args.force, recalc=not args.no_recalc, quiet=args.quiet or args.json,
        gradebook_delimiter=GRADEBOOK_DELIMITERS[args.gradebook_delimiter],
        lang=args.lang or "", accept_flagged=args.accept_flagged, moodle=args.moodle,
    )
    if args.json:
        print(json.dumps(result.to_dict(), ensure_ascii=False, indent=1))
        return 0 if result.all_read else 1
    lang = result.lang
    for path, why in result.skipped:
        print(_printable(message("summary.skipped", lang, file=path.name,
                                 why=skip_text(why, lang))))
    for report in result.reports:
        stream = sys.stderr if report.status == "error" else sys.stdout
        print(_printable(format_report(report, show_right=args.all_cells, verbose=args.verbose,
                                       accept_flagged=args.accept_flagged)), file=stream)
    for message_text in result.annotate_errors:
        print(_printable(f"Error: {message_text}"), file=sys.stderr)
    if args.key or len(result.reports) > 1:
        print(_printable(format_summary(result.rows, lang)))
    print(_printable(_closing_line(result)))
    return 0 if result.all_read else 1


def _closing_line(result: VerifyRun) -> str:
    lang = result.lang
    checked = sum(r.status != "error" for r in result.reports)
    parts = [message("summary.files", lang, checked=checked, total=len(result.reports))]
    flagged = sum(r.status == "flagged" for r in result.reports)
    if flagged:
        parts[0] += ", " + message("summary.flagged", lang, count=flagged)
    absent = sum(row.status == "no submission" for row in result.rows)
    if absent:
        parts[0] += ", " + message("summary.no_submission", lang, count=absent)
    if result.gradebook:
        parts.append(message("summary.gradebook", lang, path=result.gradebook))
    if result.moodle:
        parts.append(message("summary.moodle", lang, path=result.moodle))
    if result.annotated:
        parts.append(message("summary.annotated", lang, count=len(result.annotated)))
    return "; ".join(parts)
