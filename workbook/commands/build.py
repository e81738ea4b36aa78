"""``compass-workbook build``: a template → the thesis workbook (.xlsx with live formulas).

Calls `workbook.writing.build.build_file`; prints the path written and the size of its ledger.
"""

from __future__ import annotations

import argparse

from ..templates import DEFAULT_SCENARIO
from ..writing.i18n import LANGUAGES

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "build",
        help="build the workbook of a template (live formulas, charts, defined names)",
        description=(
            "Build an Excel workbook from a TOML template: Parameters, one sheet per swing "
            "(appendix 2 with live LINEST and eq. 6.8-6.14), charts, Comparison, Azimuth, "
            "SCU and Errata. TEMPLATE is a .toml file or the name of a shipped template "
            "('compass-workbook templates' lists them); without it, thesis-2008 is built into "
            "./thesis-2008.xlsx."
        ),
    )
    parser.add_argument("template", nargs="?", default=None, metavar="TEMPLATE",
                        help=f"a .toml file or a shipped template's name (default {DEFAULT_SCENARIO})")
    parser.add_argument("-o", "--output", default=None, metavar="FILE",
                        help="the .xlsx to write (default: ./<scenario name>.xlsx)")
    parser.add_argument("--lang", choices=LANGUAGES, default="en",
                        help="language of the labels (default en)")
    parser.add_argument("--force", action="store_true", help="overwrite an existing output")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..templates import resolve
    from ..writing.build import build_file

    template = resolve(args.template or DEFAULT_SCENARIO)
    path, built = build_file(template, args.output, lang=args.lang, force=args.force)
    print(f"wrote {path} ({len(built.workbook.worksheets)} sheets, "
          f"{len(built.ledger)} formula cells, {len(built.names)} defined names)")
    return 0
