"""The first sheet: what the workbook is, how to read it, the legend of cell colours;
in exercise mode the instructions and the student's identity (named text cells).
"""

from __future__ import annotations

import math
import re

from ...errors import WorkbookError
from .. import styles
from ..layout import BuildContext

__all__ = ["build_readme", "IDENTITY_NAME"]

IDENTITY_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]{0,63}$")
"""What an identity key must look like to become a defined name (student_id, variant_id…)."""

_WIDTHS = {"A": 28, "B": 60, "C": 40}
_WIDTH_AC = sum(_WIDTHS.values())
_NOTE_CHARS_PER_WIDTH = 1.15  # characters of the 9 pt note font per unit of column width
_NOTE_LINE_PT = 12.0


def _note_height(text: str, width: float) -> float:
    """Row height [pt] that shows ``text`` wrapped in a merged cell ``width`` wide."""
    lines = math.ceil(len(text) / (width * _NOTE_CHARS_PER_WIDTH))
    return max(20.0, lines * _NOTE_LINE_PT + 6.0)


def build_readme(ctx: BuildContext) -> None:
    sc = ctx.results.scenario
    sh = ctx.new_sheet("readme", ctx.t("sheet.readme"))
    ws = sh.ws
    sh.label("A1", "readme.title_exercise" if ctx.exercise else "readme.title", styles.TITLE)
    if ctx.exercise:
        sh.label("A2", "readme.subtitle_exercise", styles.SUBTITLE)
    else:
        sh.text("A2", sc.title, styles.SUBTITLE)
    row = 4
    if ctx.exercise:
        sh.label(f"A{row}", "readme.exercise_header", styles.HEADER)
        sh.merge(f"A{row}:C{row}")
        row += 1
        for i in range(1, 7):
            cell = sh.label(f"A{row}", f"readme.exercise.{i}", styles.NOTE)
            sh.merge(f"A{row}:C{row}")
            sh.height(row, _note_height(str(cell.value), _WIDTH_AC))
            row += 1
        row += 1
    if ctx.identity:
        sh.label(f"A{row}", "readme.identity", styles.HEADER)
        sh.merge(f"A{row}:C{row}")
        row += 1
        for key, value in ctx.identity.items():
            if not IDENTITY_NAME.match(key):
                raise WorkbookError(
                    f"identity key {key!r} cannot be a defined name; use letters, digits "
                    "and _ (e.g. student_id)")
            sh.text(f"A{row}", key, styles.LABEL)
            sh.text(f"B{row}", str(value), styles.GIVEN)
            ctx.define(key, ws, f"B{row}")
            row += 1
        row += 1
    sh.label(f"A{row}", "readme.legend", styles.HEADER)
    sh.merge(f"A{row}:C{row}")
    row += 1
    # An exercise has no inputs to change (its answers are checked against its own data).
    legend = [(styles.INPUT, "readme.legend.input", "readme.legend.input"),
              (styles.GIVEN, "readme.legend.given", "readme.legend.given"),
              (styles.FORMULA, "readme.legend.formula", "readme.legend.formula")]
    if ctx.exercise:
        legend = [(styles.GIVEN, "readme.legend.given", "readme.legend.given_exercise"),
                  (styles.FORMULA, "readme.legend.formula", "readme.legend.formula_exercise"),
                  (styles.ANSWER, "readme.legend.answer", "readme.legend.answer")]
    for style, name, key in legend:
        sh.label(f"A{row}", f"{name}.name", style)
        sh.label(f"B{row}", key, styles.NOTE)
        sh.merge(f"B{row}:C{row}")
        sh.height(row, 20)
        row += 1
    row += 1
    sh.label(f"A{row}", "readme.sheets", styles.HEADER)
    sh.merge(f"A{row}:C{row}")
    row += 1
    sheets = ["parameters", "swing", "comparison", "methods", "calibration", "azimuth", "scu",
              "turn", "errata"]
    if ctx.exercise:
        sheets.remove("methods")  # solution only (workbook.writing.build.SOLUTION_ONLY)
    for key in sheets:
        sh.label(f"A{row}", f"readme.sheet.{key}.name", styles.LABEL)
        text = f"readme.sheet.{key}"
        sh.label(f"B{row}", f"{text}_exercise" if ctx.exercise and key == "parameters" else text,
                 styles.NOTE)
        sh.merge(f"B{row}:C{row}")
        sh.height(row, 26)
        row += 1
    row += 1
    sh.label(f"A{row}", "readme.names", styles.NOTE)
    sh.merge(f"A{row}:C{row + 1}")
    sh.height(row, 30)
    row += 2
    sh.label(f"A{row}", "readme.source", styles.NOTE)
    sh.merge(f"A{row}:C{row + 1}")
    sh.height(row, 30)
    sh.widths(_WIDTHS)
    sh.page(f"A1:C{row + 1}", landscape=False)
