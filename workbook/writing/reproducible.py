"""Save openpyxl workbooks byte for byte reproducibly.

openpyxl stamps the time of saving in two places: the document properties
(``docProps/core.xml``: ``dcterms:created``, ``dcterms:modified``) and the
date-time of every zip member. Both are replaced by one fixed instant:

* ``SOURCE_DATE_EPOCH`` (seconds since 1970-01-01 UTC) when set in the environment,
  following https://reproducible-builds.org/specs/source-date-epoch/ ;
* otherwise :data:`DEFAULT_TIMESTAMP`, 2008-06-06 00:00:00 UTC, the date the thesis
  this project reproduces was signed ("V Brně dne 6. června 2008").

Formula cells get their cached values (`workbook.writing.cached`) as the worksheet parts pass
into the archive, so a reader that does not recalculate sees what the core expects, and
chart parts get the schema repairs of `workbook.writing.parts`.

The archive is written once, by openpyxl's own writer into a zip that gives every
member (in openpyxl's deterministic order) that date-time, mode ``0644``, Unix as
creator system, and deflate at one fixed level, `_COMPRESS_LEVEL`. Identical workbooks therefore
give identical bytes with the same Python, zlib and openpyxl versions (a different zlib may
compress differently).
"""

from __future__ import annotations

import datetime as dt
import io
import os
import re
import zipfile
import zlib
from collections.abc import Mapping
from pathlib import Path
from typing import NamedTuple

from openpyxl.drawing.spreadsheet_drawing import SpreadsheetDrawing
from openpyxl.workbook.workbook import Workbook
from openpyxl.worksheet._writer import WorksheetWriter
from openpyxl.writer.excel import ExcelWriter

from ..atomic import atomic_write_bytes, check_output_free
from ..errors import SourceDateEpochError
from .cached import CachedValues, fill_cached_values
from .parts import CHART_PART, DRAWING_PART, fix_chart_part, fix_drawing_part
from .textcells import clean_text

__all__ = [
    "DEFAULT_TIMESTAMP",
    "Deflated",
    "deflated",
    "finished_part",
    "sheet_values",
    "reproducible_timestamp",
    "stamp_properties",
    "clean_properties",
    "workbook_bytes",
    "save_workbook_reproducibly",
    "in_memory_rows",
    "reproducible_archive",
    "stream_part",
]

DEFAULT_TIMESTAMP = dt.datetime(2008, 6, 6, 0, 0, 0, tzinfo=dt.UTC)
_COMPRESS_LEVEL = 1
"""zlib's fastest level: an exercise's XML deflates 1.7 times as fast as at the default
level 6, for a file about an eighth larger (an exercise 84 kB instead of 76 kB, the thesis
workbook 121 kB instead of 107 kB); a class compresses every student's sheets anew, and
the size of such files does not matter."""
_ZIP_EPOCH = dt.datetime(1980, 1, 1, tzinfo=dt.UTC)  # earliest date a zip entry can hold
_ZIP_END = dt.datetime(2107, 12, 31, 23, 59, 58, tzinfo=dt.UTC)
_MEMBER_MODE = 0o100644  # regular file, rw-r--r--
_WORKSHEET_PART = re.compile(r"xl/worksheets/sheet([0-9]+)\.xml")


def reproducible_timestamp(environ: dict[str, str] | None = None) -> dt.datetime:
    """The fixed instant stamped into workbooks (timezone-aware, UTC).

    Parameters
    ----------
    environ : mapping, optional
        Where to look for ``SOURCE_DATE_EPOCH``; ``os.environ`` by default.

    Raises
    ------
    SourceDateEpochError
        If ``SOURCE_DATE_EPOCH`` is set but not a non-negative whole number.
    """
    env = os.environ if environ is None else environ
    raw = env.get("SOURCE_DATE_EPOCH", "").strip()
    if not raw:
        return DEFAULT_TIMESTAMP
    if not raw.isdigit():
        raise SourceDateEpochError(
            f"SOURCE_DATE_EPOCH={raw!r} is not a whole number of seconds since "
            "1970-01-01 UTC; set it to e.g. $(git log -1 --format=%ct) or unset it"
        )
    try:
        return dt.datetime.fromtimestamp(int(raw), tz=dt.UTC)
    except (OverflowError, OSError, ValueError):
        raise SourceDateEpochError(
            f"SOURCE_DATE_EPOCH={raw!r} is out of range; give a date before year 10000"
        ) from None


def _zip_date_time(stamp: dt.datetime) -> tuple[int, int, int, int, int, int]:
    stamp = min(max(stamp, _ZIP_EPOCH), _ZIP_END)
    # DOS time stores seconds in steps of two.
    return (stamp.year, stamp.month, stamp.day, stamp.hour, stamp.minute, stamp.second // 2 * 2)


class _FixedTimeZip(zipfile.ZipFile):
    """A zip whose every member gets one date-time, mode 0644 and one deflate level.

    openpyxl's writer adds members with ``writestr(name, data)`` and, for worksheets,
    ``write(temporary_file, name)``; both are routed here, so the archive is written
    once, already reproducible, instead of being written and then rewritten.
    """

    def __init__(self, file, date_time: tuple[int, int, int, int, int, int],
                 sheet_values: Mapping[int, Mapping[str, object]] | None = None,
                 raw: dict[str, bytes] | None = None,
                 finished: dict[str, bytes] | None = None) -> None:
        super().__init__(file, "w", zipfile.ZIP_DEFLATED, allowZip64=True)
        self._date_time = date_time
        self._sheet_values = sheet_values or {}
        self._raw = raw
        self._finished = finished

    def _member(self, name: str) -> zipfile.ZipInfo:
        member = zipfile.ZipInfo(name, date_time=self._date_time)
        member.compress_type = zipfile.ZIP_DEFLATED
        member.create_system = 3
        member.external_attr = _MEMBER_MODE << 16
        return member

    def writestr(self, zinfo_or_arcname, data, compress_type=None, compresslevel=None):
        name = getattr(zinfo_or_arcname, "filename", zinfo_or_arcname)
        data = data.encode("utf-8") if isinstance(data, str) else data
        if self._raw is not None:
            self._raw[name] = data
        part = finished_part(name, data, self._sheet_values)
        if self._finished is not None:
            self._finished[name] = part
        self.add_finished(name, part)

    def write(self, filename, arcname=None, compress_type=None, compresslevel=None):
        with open(filename, "rb") as handle:
            self.writestr(arcname or os.path.basename(filename), handle.read())

    def add_finished(self, name: str, data: bytes) -> None:
        """Add a part that already is as it goes into the archive (`finished_part`)."""
        super().writestr(self._member(name), data, compresslevel=_COMPRESS_LEVEL)

    def add_deflated(self, name: str, part: Deflated) -> None:
        """Add a finished part already compressed (`deflated`): the bytes `add_finished`
        writes for it, without compressing it again.  Follows ``ZipFile.writestr`` on a
        seekable file (the header then holds the CRC and the sizes; no data descriptor)."""
        member = self._member(name)
        member.file_size = part.size
        if part.size * 1.05 > zipfile.ZIP64_LIMIT:  # writestr would write ZIP64 fields
            raise ValueError(f"{name}: too large to add already compressed")
        member.compress_size, member.CRC, member.flag_bits = len(part.data), part.crc, 0
        self.fp.seek(self.start_dir)
        member.header_offset = self.fp.tell()
        self._writecheck(member)
        self._didModify = True
        self.fp.write(member.FileHeader(False))
        self.fp.write(part.data)
        self.start_dir = self.fp.tell()
        self.filelist.append(member)
        self.NameToInfo[name] = member


class Deflated(NamedTuple):
    """A finished part as `_FixedTimeZip` compresses it: its size, CRC-32 and deflate data."""

    size: int
    crc: int
    data: bytes


def deflated(data: bytes) -> Deflated:
    """``data`` compressed as ``_FixedTimeZip.add_finished`` compresses it."""
    compressor = zlib.compressobj(_COMPRESS_LEVEL, zlib.DEFLATED, -15)  # as zipfile does
    return Deflated(len(data), zlib.crc32(data), compressor.compress(data) + compressor.flush())


def finished_part(name: str, data: bytes,
                  sheet_values: Mapping[int, Mapping[str, object]]) -> bytes:
    """The part ``name`` as openpyxl wrote it (``data``) made into what the archive holds:
    worksheet ``sheetN.xml`` with the cached values ``sheet_values[N]``, chart and drawing
    parts with the repairs of `workbook.writing.parts`; any other part unchanged.

    The one place these changes are made, for the direct path and for `workbook.writing.stamp`.
    """
    part = _WORKSHEET_PART.fullmatch(name)
    if part:
        values = sheet_values.get(int(part.group(1)))
        return fill_cached_values(data.decode("utf-8"), values).encode("utf-8") if values else data
    if CHART_PART.fullmatch(name):
        return fix_chart_part(data)
    if DRAWING_PART.fullmatch(name):
        return fix_drawing_part(data)
    return data


def sheet_values(worksheets, cached: CachedValues | None) -> dict[int, Mapping[str, object]]:
    """Worksheet part number → its cached values; openpyxl numbers the worksheet parts
    sheet1.xml, sheet2.xml, … in workbook order."""
    return {number: cached[ws.title]
            for number, ws in enumerate(worksheets, 1) if cached and ws.title in cached}


def stamp_properties(properties, timestamp: dt.datetime | None = None) -> dt.datetime:
    """Set the document properties' created and modified times to the reproducible
    instant (naive UTC, as openpyxl expects); return that instant."""
    stamp = reproducible_timestamp() if timestamp is None else timestamp
    if stamp.tzinfo is None:
        stamp = stamp.replace(tzinfo=dt.UTC)  # a naive timestamp is taken as UTC
    naive_utc = stamp.astimezone(dt.UTC).replace(tzinfo=None, microsecond=0)
    properties.created = naive_utc
    properties.modified = naive_utc
    return stamp


class _InMemoryExcelWriter(ExcelWriter):
    """openpyxl's writer, each worksheet serialised in memory.

    openpyxl writes every worksheet to a scratch file in the system's temporary folder
    first; a process killed meanwhile leaves it there (an answer key's expected values
    among them), and a full disk fails outside the atomic-write guard.  The bytes are
    the same.
    """

    def write_worksheet(self, ws):
        ws._drawing = SpreadsheetDrawing()
        ws._drawing.charts = ws._charts
        ws._drawing.images = ws._images
        if self.workbook.write_only:  # its rows already went out (see in_memory_rows)
            if not ws.closed:
                ws.close()
            writer = ws._writer
        else:
            writer = WorksheetWriter(ws, out=io.BytesIO())
            writer.write()
        ws._rels = writer._rels
        self._archive.writestr(ws.path[1:], writer.read())
        self.manifest.append(ws)
        if not isinstance(writer.out, io.BytesIO):
            writer.cleanup()


def in_memory_rows(ws) -> None:
    """Have a write-only worksheet stream its rows into memory, not into a scratch file
    of the system's temporary folder (call it right after ``create_sheet``)."""
    if ws._writer is None:
        ws._writer = WorksheetWriter(ws, out=io.BytesIO())
        ws._writer.write_top()


def reproducible_archive(file, timestamp: dt.datetime | None = None) -> _FixedTimeZip:
    """A zip to write into ``file`` whose members get what `workbook_bytes` gives its own
    (one date-time, mode 0644, deflate at the fixed level): add whole parts with its
    ``add_finished``, a part written piece by piece with `stream_part`."""
    stamp = reproducible_timestamp() if timestamp is None else timestamp
    return _FixedTimeZip(file, _zip_date_time(stamp))


def stream_part(archive: _FixedTimeZip, name: str):
    """A writable stream for the part ``name`` of a `reproducible_archive`, compressed as
    it is written (its bytes are those ``add_finished`` would give the whole part)."""
    member = archive._member(name)
    member._compresslevel = _COMPRESS_LEVEL
    return archive.open(member, "w")


def clean_properties(wb: Workbook) -> None:
    """Document properties as XML can carry them: roster text (a name holding ESC) would
    otherwise be refused by lxml or written unchecked by the standard library."""
    for prop in wb.custom_doc_props:
        if isinstance(prop.value, str):
            prop.value = clean_text(prop.value)
    for attr in ("title", "subject", "creator", "keywords", "description", "category"):
        value = getattr(wb.properties, attr, None)
        if isinstance(value, str):
            setattr(wb.properties, attr, clean_text(value))


def workbook_bytes(wb: Workbook, *, timestamp: dt.datetime | None = None,
                   cached: CachedValues | None = None, raw: dict[str, bytes] | None = None,
                   finished: dict[str, bytes] | None = None) -> bytes:
    """The reproducible ``.xlsx`` bytes of ``wb`` (see the module docstring).

    ``cached`` (sheet title → cell → value) gives the formula cells their cached values.
    ``raw``, when given, receives every part as openpyxl wrote it, in archive order,
    before `finished_part` (what `workbook.writing.stamp` splices into); ``finished``
    every part as the archive holds it, after `finished_part`.
    Sets ``wb.properties.created`` and ``.modified`` to the timestamp (naive UTC, as
    openpyxl expects) and serialises through openpyxl's own `ExcelWriter`.
    """
    stamp = stamp_properties(wb.properties, timestamp)
    clean_properties(wb)
    out = io.BytesIO()
    # openpyxl's save_workbook() would stamp properties.modified with the clock.
    _InMemoryExcelWriter(wb, _FixedTimeZip(out, _zip_date_time(stamp),
                                           sheet_values(wb.worksheets, cached), raw,
                                           finished)).save()
    return out.getvalue()


def save_workbook_reproducibly(
    wb: Workbook,
    path: str | Path,
    *,
    force: bool = False,
    timestamp: dt.datetime | None = None,
    cached: CachedValues | None = None,
) -> Path:
    """Save ``wb`` to ``path`` reproducibly and atomically; return ``path``.

    Parameters
    ----------
    wb : openpyxl.Workbook
    path : str or Path
    force : bool
        Overwrite an existing file (otherwise :class:`OutputExistsError`, raised before
        the workbook is serialised).
    timestamp : datetime, optional
        Overrides ``SOURCE_DATE_EPOCH`` / :data:`DEFAULT_TIMESTAMP`.
    cached : mapping, optional
        Sheet title → cell → the value its formula gives (`workbook.writing.cached`).
    """
    path = Path(path)
    check_output_free(path, force=force)
    return atomic_write_bytes(path, workbook_bytes(wb, timestamp=timestamp, cached=cached),
                              force=force)
