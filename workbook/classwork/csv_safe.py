"""CSV output (the gradebook) that a spreadsheet opens without running anything.

CSV injection: a spreadsheet that opens a CSV evaluates any field starting with
``=``, ``+``, ``-`` or ``@`` (and, in some, after a leading tab or carriage return)
as a formula, e.g. ``=HYPERLINK(...)`` or a DDE call. Following the OWASP rule
(https://owasp.org/www-community/attacks/CSV_Injection), such text fields get a
leading apostrophe, which Excel and LibreOffice show as text. Numbers (``int``,
``float``) are written as numbers, so a genuine ``-3.5`` stays a number; only text is
neutralised. Full-width look-alikes (``＝ ＋ － ＠``), which some Excel locales treat
as the ASCII characters, and triggers behind leading spaces are neutralised too.

Encoding: UTF-8 *with* a byte-order mark. Without it Excel on Windows reads a CSV
in the ANSI code page (Windows-1250 in Czech) and shows ``Novák`` as ``NovĂˇk``;
with it Excel, LibreOffice and learning-management imports (Moodle, which strips
the BOM) read the diacritics right. Lines end in CRLF, as RFC 4180 specifies.
"""

from __future__ import annotations

import csv
import math
import numbers
import re
from collections.abc import Iterable, Sequence
from pathlib import Path

from ..atomic import atomic_write

__all__ = ["CSV_TRIGGERS", "CSV_ENCODING", "neutralise_csv_field", "write_csv"]

CSV_TRIGGERS = ("=", "+", "-", "@", "\t", "\r", "\uff1d", "\uff0b", "\uff0d", "\uff20")
CSV_ENCODING = "utf-8-sig"


# Control characters other than tab and line ends (ESC starts a terminal escape sequence
# when the file is shown, NUL truncates it in some readers) become U+FFFD.
_CONTROL = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")


def neutralise_csv_field(value: object) -> str | int | float:
    """A CSV field that a spreadsheet will not evaluate as a formula.

    Parameters
    ----------
    value : object
        ``None`` → ``""``; ``bool`` → ``"TRUE"``/``"FALSE"``; ``int``/``float`` (and other
        real numbers) are returned unchanged (NaN and infinities as text ``"nan"``,
        ``"inf"``, ``"-inf"`` — with ``-inf`` neutralised); anything else is ``str()``-ed.

    Returns
    -------
    str or int or float
        Text starting (after any spaces) with one of :data:`CSV_TRIGGERS` gets a
        leading ``'``; control characters other than tab, CR and LF become U+FFFD;
        other values are returned as they are.
    """
    if value is None:
        return ""
    if isinstance(value, bool):
        return "TRUE" if value else "FALSE"
    if isinstance(value, numbers.Real) and math.isfinite(value):
        return value
    text = _CONTROL.sub("\ufffd", str(value))
    if text.startswith(("\t", "\r")) or text.lstrip(" ").startswith(CSV_TRIGGERS):
        return "'" + text
    return text


def write_csv(
    path: str | Path,
    header: Sequence[object],
    rows: Iterable[Sequence[object]],
    *,
    force: bool = False,
    delimiter: str = ",",
) -> Path:
    """Write a CSV atomically (see :mod:`workbook.atomic`), every field neutralised.

    Parameters
    ----------
    path : str or Path
    header : sequence
        The column names.
    rows : iterable of sequences
        One sequence per row (same length as the header is not enforced).
    force : bool
        Overwrite an existing file (otherwise :class:`OutputExistsError` before writing).
    delimiter : str
        ``","`` (default, what LMS imports expect) or ``";"`` (what Czech Excel opens
        by double click).

    Returns
    -------
    Path
    """
    path = Path(path)
    with atomic_write(path, force=force) as tmp:
        with open(tmp, "w", encoding=CSV_ENCODING, newline="") as handle:
            writer = csv.writer(handle, delimiter=delimiter, lineterminator="\r\n")
            writer.writerow([neutralise_csv_field(v) for v in header])
            for row in rows:
                writer.writerow([neutralise_csv_field(v) for v in row])
    return path
