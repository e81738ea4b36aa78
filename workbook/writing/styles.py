"""The workbook's look: named cell styles, fills, number formats and the legend.

Named styles (registered once per workbook) keep the files small and the build fast:
a cell takes a style by name instead of carrying its own font, fill and border.
"""

from __future__ import annotations

from openpyxl.styles import Alignment, Border, Font, NamedStyle, PatternFill, Side
from openpyxl.workbook.workbook import Workbook

__all__ = [
    "TITLE",
    "SUBTITLE",
    "HEADER",
    "LABEL",
    "NOTE",
    "INPUT",
    "GIVEN",
    "FORMULA",
    "ANSWER",
    "EQUATION",
    "EQUATION_TOP",
    "WARNING",
    "FORMATS",
    "ANSWER_FILL",
    "register_styles",
]

TITLE, SUBTITLE, HEADER, LABEL, NOTE = "cw title", "cw subtitle", "cw header", "cw label", "cw note"
INPUT, GIVEN, FORMULA, ANSWER = "cw input", "cw given", "cw formula", "cw answer"
EQUATION, WARNING = "cw equation", "cw warning"
EQUATION_TOP = "cw equation top"  # an equation/key label at the top of a tall wrapped row

FORMATS = {
    "deg": "0.000000",
    "deg2": "0.000000",
    "coef": "0.000000000000000E+00",
    "metric": "0.000000000",
    "percent": "0.000000000",
    "matrix": "0.000000000000",
    "mV": "0.000000",
    "field": "0.000000",
    "accel": "0.000000000",
    "int": "0",
    "general": "General",
}
"""Number formats by kind: six decimals where appendix 2 prints six, enough digits elsewhere."""

_FONT = "Calibri"
_THIN = Side(style="thin", color="B0B0B0")
_BOX = Border(left=_THIN, right=_THIN, top=_THIN, bottom=_THIN)
INPUT_FILL = PatternFill("solid", start_color="FFF2CC")  # pale yellow: change me
GIVEN_FILL = PatternFill("solid", start_color="DDEBF7")  # pale blue: measured data
ANSWER_FILL = PatternFill("solid", start_color="FCE4D6")  # pale orange: fill in
HEADER_FILL = PatternFill("solid", start_color="D9D9D9")


def _styles() -> list[NamedStyle]:
    wrap = Alignment(wrap_text=True, vertical="top")
    return [
        NamedStyle(TITLE, font=Font(name=_FONT, bold=True, size=14)),
        NamedStyle(SUBTITLE, font=Font(name=_FONT, italic=True, size=10, color="404040")),
        NamedStyle(HEADER, font=Font(name=_FONT, bold=True), fill=HEADER_FILL, border=_BOX,
                   alignment=Alignment(horizontal="center", vertical="center", wrap_text=True)),
        NamedStyle(LABEL, font=Font(name=_FONT, bold=False), alignment=Alignment(vertical="top")),
        NamedStyle(NOTE, font=Font(name=_FONT, size=9, color="404040"), alignment=wrap),
        NamedStyle(INPUT, fill=INPUT_FILL, border=_BOX, font=Font(name=_FONT, bold=True)),
        NamedStyle(GIVEN, fill=GIVEN_FILL, border=_BOX, font=Font(name=_FONT)),
        NamedStyle(FORMULA, border=_BOX, font=Font(name=_FONT)),
        NamedStyle(ANSWER, fill=ANSWER_FILL, border=_BOX, font=Font(name=_FONT)),
        NamedStyle(EQUATION, font=Font(name=_FONT, size=9, italic=True, color="1F4E79"),
                   alignment=Alignment(vertical="center")),
        NamedStyle(EQUATION_TOP, font=Font(name=_FONT, size=9, italic=True, color="1F4E79"),
                   alignment=wrap),
        NamedStyle(WARNING, font=Font(name=_FONT, bold=True, color="C00000"), alignment=wrap),
    ]


def register_styles(wb: Workbook) -> None:
    """Add the named styles to ``wb`` (once)."""
    present = set(wb.named_styles)
    for style in _styles():
        if style.name not in present:
            wb.add_named_style(style)
