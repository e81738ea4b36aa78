"""``compass-workbook class``: one exercise workbook per student, an answer key, a manifest.

Calls `workbook.classwork.classroom.make_class` and prints what it wrote.
"""

from __future__ import annotations

import argparse

from ..templates import DEFAULT_CLASS
from ..writing.i18n import LANGUAGES

__all__ = ["add_parser", "run"]


def add_parser(subparsers) -> argparse.ArgumentParser:
    parser = subparsers.add_parser(
        "class",
        help="generate a class: an exercise per student, the answer key and manifest.json",
        description=(
            "Read ROSTER (CSV: id and name; comma or semicolon; UTF-8 or Windows-1250) and "
            "write DIR/<id>-<name>.xlsx for every student with their own data drawn from the "
            "class seed and their id, DIR/answer-key.xlsx and DIR/manifest.json (the key for "
            "'compass-workbook verify --key')."
        ),
    )
    parser.add_argument("roster", metavar="ROSTER", help="the class roster (.csv)")
    parser.add_argument("-t", "--template", default=DEFAULT_CLASS, metavar="TEMPLATE",
                        help="the class template: a .toml file or a shipped template's name "
                             f"(default {DEFAULT_CLASS})")
    parser.add_argument("-o", "--output", required=True, metavar="DIR",
                        help="output folder (created if missing)")
    parser.add_argument("--seed", type=int, default=None, metavar="N",
                        help="class seed (default: the template's [class] seed)")
    parser.add_argument("--lang", choices=LANGUAGES, default="en",
                        help="language of the workbooks (default en)")
    parser.add_argument("--force", action="store_true",
                        help="regenerate over an earlier class: same class seed only, and only "
                             "files still exactly as that class run wrote them (manifest.json "
                             "records their SHA-256); a changed file (a submission) is refused")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(func=run)
    return parser


def run(args: argparse.Namespace) -> int:
    from ..classwork.classroom import make_class
    from ..templates import resolve

    result = make_class(args.roster, resolve(args.template), args.output, seed=args.seed,
                        force=args.force, lang=args.lang, quiet=args.quiet)
    print(f"{len(result.members)} exercise workbooks in {result.out_dir} "
          f"(class seed {result.class_seed})")
    print(f"answer key  {result.answer_key}")
    print(f"manifest    {result.manifest}  (use: compass-workbook verify --key {result.manifest} …)")
    return 0
