"""The Errata sheet: every erratum of `compass.errata`, and live cells that show the
disagreement where this workbook computes both sides.

The list is the core's data, in the workbook's language (`Erratum.text`; the Czech
texts are ``*_cs``); the numbers each erratum quotes are shown as given values, and for
the errata that the workbook's own sheets compute, two formula cells put the printed
form beside the correct one.
"""

from __future__ import annotations

import math
import textwrap
from decimal import Decimal
from functools import lru_cache

from openpyxl.styles import Alignment

from compass.errata import ERRATA, SEVERITIES_CS, Erratum

from .. import styles
from ..i18n import LANGUAGES
from ..layout import BuildContext

__all__ = ["build_errata", "live_rows", "place", "severity_name", "number_text", "row_height"]

WIDTHS = {"A": 30, "B": 14, "C": 11, "D": 13, "E": 34, "F": 34, "G": 60, "H": 44}
"""Column widths of the list (Excel character units)."""

_CHARS_PER_WIDTH = 1.2  # 9-pt Calibri/Carlito fits ~1.4 characters per unit of width; a margin
_LINE_PT = 11.5  # one line of 9-pt text in LibreOffice and Excel, with its leading
_PAD_PT = 4.0
_MAX_ROW_PT = 409.0  # Excel's largest row height

# Where-labels of `compass.errata` ("text after eq. 2.1", "appendix 2") in Czech.
_PLACE_CS = (
    ("text after eq. ", "text za rov. "),
    ("text before eq. ", "text před rov. "),
    ("table ", "tab. "),
    ("appendix ", "příloha "),
    ("(field)", "(pole)"),
)


def place(text: str, lang: str) -> str:
    """An erratum's equation or section label ("text after eq. 4.18") in ``lang``."""
    if lang != "cs":
        return text
    for english, czech in _PLACE_CS:
        text = text.replace(english, czech)
    return text


def severity_name(erratum: Erratum, lang: str) -> str:
    """The erratum's severity in ``lang`` (`compass.errata.SEVERITIES_CS` for Czech)."""
    return SEVERITIES_CS[erratum.severity][0] if lang == "cs" else erratum.severity


def number_text(value: float, lang: str) -> str:
    """A quoted number as the text prints it (no exponent), with the decimal comma in Czech."""
    text = format(Decimal(repr(value)), "f")
    return text.replace(".", ",") if lang == "cs" else text


@lru_cache(maxsize=1024)  # the live rows' labels: the same for every workbook of a language
def _lines(text: str, width: float) -> int:
    chars = max(1, int(width * _CHARS_PER_WIDTH))
    return sum(1 if len(part) <= chars  # fits: no need to wrap (most cells)
               else max(1, len(textwrap.wrap(part, chars, break_on_hyphens=False)))
               for part in text.split("\n"))


@lru_cache(maxsize=8)
def _top_aligned(horizontal: str | None) -> Alignment:
    return Alignment(horizontal=horizontal, vertical="top")


def _height(lines: int) -> float:
    return min(_MAX_ROW_PT, math.ceil(lines * _LINE_PT + _PAD_PT))


def row_height(cells: dict[str, str]) -> float:
    """Row height [pt] that shows every wrapped text of ``cells`` (column letter → text)."""
    return _height(max(_lines(text, WIDTHS[column]) for column, text in cells.items()))


def live_rows(ctx: BuildContext) -> list[tuple[str, str, str, float, str, float]]:
    """(erratum key, label key, printed formula, its value, correct formula, its value)."""
    res = ctx.results
    rows: list[tuple[str, str, str, float, str, float]] = []
    first = next(iter(res.swings))
    comp = res.swings[first].compensation
    swing = res.swings[first].swing
    if not comp.order_reduced:
        rows.append(("eq-6.14-efficiency", "errata.live.efficiency",
                     f"=efficiency_printed_{first}", comp.thesis.efficiency_as_printed,
                     f"=efficiency_{first}", comp.thesis.efficiency))
    rows += [
        ("eq-6.12-mean-square", "errata.live.std",
         f"=std_dev_{first}", comp.thesis.std_dev,
         f"=deviation_std_{first}", comp.corrected.deviation_std),
        ("eq-6.11-units", "errata.live.units",
         f"=total_error_{first}", comp.thesis.total_error,
         f"=residual_rms_{first}", comp.corrected.residual_rms),
        ("text-6.2-pi-3.14", "errata.live.pi",
         f"=INDEX(delta_{first},{len(swing.psi_deg)})", float(swing.delta_deg[-1]),
         f"=INDEX(delta_{first},1)", float(swing.delta_deg[0])),
    ]
    if res.azimuth is not None:
        az = res.azimuth
        rows += [
            ("eq-4.11-roll-inverse", "errata.live.roll", "=roll_level", az.roll_level_deg,
             "=roll", az.roll_deg),
            ("text-4.2.4-symmetric", "errata.live.symmetric", "=INDEX(A_matrix,1,2)",
             float(az.earth2body[0, 1]), "=INDEX(A_matrix,2,1)", float(az.earth2body[1, 0])),
        ]
    if res.scu is not None:
        rows.append(("eq-4.4-scu-identity", "errata.live.scu", "=INDEX(scu_printed,1,2)",
                     float(res.scu.equalised_as_printed_mV[1]), "=INDEX(scu_equalised,1,2)",
                     float(res.scu.equalised_mV[1])))
    known = {e.key for e in ERRATA}
    return [row for row in rows if row[0] in known]


@lru_cache(maxsize=len(LANGUAGES) * 2)
def _listed(lang: str, exercise: bool) -> tuple[tuple[tuple[tuple[str, str], ...], float], ...]:
    """The list's rows in ``lang``, the same for every workbook: (column, text) of each
    cell and the row's height."""
    rows = []
    summary_width = sum(WIDTHS[c] for c in "EFGH")
    for erratum in ERRATA:
        cells = {
            "A": erratum.key,
            "B": place(erratum.equation, lang),
            "C": place(erratum.section, lang),
            "D": severity_name(erratum, lang),
        }
        if exercise:
            height = max(row_height(cells),
                         _height(_lines(erratum.text("summary", lang), summary_width)))
            cells["E"] = erratum.text("summary", lang)
        else:
            cells["E"] = erratum.text("printed", lang)
            cells["F"] = erratum.text("correct", lang)
            cells["G"] = erratum.text("how_it_shows", lang)
            cells["H"] = "\n".join(f"{name} = {number_text(value, lang)}"
                                   for name, value in erratum.numbers.items())
            height = row_height(cells)
        rows.append((tuple(cells.items()), height))
    return tuple(rows)


def build_errata(ctx: BuildContext) -> None:
    sh = ctx.new_sheet("errata", ctx.t("sheet.errata"))
    ws = sh.ws
    sh.label("A1", "errata.title", styles.TITLE)
    sh.label("A2", "errata.subtitle", styles.SUBTITLE, count=len(ERRATA))
    row = 4
    sh.label(f"A{row}", "errata.live", styles.HEADER)
    sh.merge(f"A{row}:H{row}")
    row += 1
    sh.header(row, 1, [ctx.t("errata.key"), ctx.t("errata.what"), "", "",
                       ctx.t("errata.printed_value"), ctx.t("errata.correct_value"), "", ""])
    sh.merge(f"B{row}:D{row}")
    row += 1
    for key, label_key, printed, printed_value, correct, correct_value in live_rows(ctx):
        sh.text(f"A{row}", key, styles.EQUATION_TOP)
        what = sh.label(f"B{row}", label_key, styles.NOTE)
        sh.merge(f"B{row}:D{row}")
        for column, formula, value in (("E", printed, printed_value),
                                       ("F", correct, correct_value)):
            sh.formula(f"{column}{row}", formula, value, quantity="erratum", role="computed",
                       kind="metric")
            cell = ws[f"{column}{row}"]
            cell.alignment = _top_aligned(cell.alignment.horizontal)
        merged_width = WIDTHS["B"] + WIDTHS["C"] + WIDTHS["D"]
        sh.height(row, max(30, _height(_lines(what.value, merged_width))))
        row += 1
    row += 1
    sh.label(f"A{row}", "errata.list", styles.HEADER)
    sh.merge(f"A{row}:H{row}")
    row += 1
    # An exercise carries the short list (one line each); the full texts are in the
    # solution workbook and docs/errata.md (and writing them costs a fifth of a class run).
    headers = [ctx.t("errata.key"), ctx.t("errata.equation"), ctx.t("errata.section"),
               ctx.t("errata.severity")]
    headers += ([ctx.t("errata.summary")] if ctx.exercise else
                [ctx.t("errata.printed"), ctx.t("errata.correct"), ctx.t("errata.how"),
                 ctx.t("errata.numbers")])
    sh.header(row, 1, headers)
    if ctx.exercise:
        sh.merge(f"E{row}:H{row}")
    header_row = row
    row += 1
    for cells, height in _listed(ctx.lang, ctx.exercise):
        for column, text in cells:  # both styles are top-aligned and wrapped
            sh.text(f"{column}{row}", text, styles.EQUATION_TOP if column == "A" else styles.NOTE)
        if ctx.exercise:
            sh.merge(f"E{row}:H{row}")
        sh.height(row, height)
        row += 1
    if ctx.exercise:
        sh.label(f"A{row}", "errata.exercise_note", styles.NOTE)
        sh.merge(f"A{row}:H{row}")
        row += 1
    sh.widths(WIDTHS)
    sh.page(f"A1:H{row}", freeze=f"A{header_row + 1}")
    ws.print_title_rows = f"{header_row}:{header_row}"
