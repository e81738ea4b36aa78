"""Hand-ins saved as .ods or .xls, read through LibreOffice as a temporary .xlsx.

LibreOffice converts the file headless (`workbook.recalc.convert`: a private profile
per call, with LibreOffice's default macro security, a timeout, formulas recalculated
on load)
into a scratch folder, and the .xlsx it writes is read like any submission, through
every check of `workbook.reading.untrusted`.  Before LibreOffice sees the file, its size and,
for an .ods (a zip archive), its archive's member count, inflated size and compression
ratio are held to the limits of `workbook.reading.untrusted.ZipLimits`.

A file is converted only when its name and its content agree (``.ods`` and an
OpenDocument spreadsheet, ``.xls`` and an OLE2 compound file) and LibreOffice is
installed; otherwise `convertible_kind` says '' and the file takes the .xlsx path,
whose refusal says how to save it as .xlsx.  python-calamine (which reads .ods and
.xls) was not chosen: its Python API gives sheets and cell values but not the defined
names verify finds every answer by, and it would be a second reader beside the
untrusted .xlsx path.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

from ..errors import ArchiveLimitError, CorruptArchiveError, LibreOfficeError, UnreadableFileError
from ..recalc import convert, find_soffice
from .untrusted import OLE2_SIGNATURE, ZipLimits

__all__ = ["CONVERTIBLE", "convertible_kind", "convert_to_xlsx"]

CONVERTIBLE = ("ods", "xls")
"""The file kinds (suffixes) verify reads through LibreOffice."""

_ODS_MIMETYPE = b"application/vnd.oasis.opendocument.spreadsheet"


def convertible_kind(path: str | Path) -> str:
    """'ods' or 'xls' when ``path`` is one and LibreOffice can convert it, else ''."""
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    if kind not in CONVERTIBLE or find_soffice() is None:
        return ""
    try:
        with open(path, "rb") as handle:
            head = handle.read(128)
    except OSError:
        return ""
    if kind == "xls":
        return kind if head.startswith(OLE2_SIGNATURE) else ""
    # An .ods starts with its uncompressed "mimetype" member (OpenDocument 1.2, part 3, 3.3).
    return kind if head.startswith(b"PK\x03\x04") and _ODS_MIMETYPE in head else ""


def _check_limits(path: Path, kind: str, limits: ZipLimits) -> None:
    """Refuse, before LibreOffice reads it, a file larger than the limits allow."""
    size = path.stat().st_size
    if size > limits.max_file_bytes:
        raise ArchiveLimitError(f"{path.name}: {size // (1024 * 1024)} MiB is more than an "
                                f"exercise can be (limit {limits.max_file_bytes // (1024 * 1024)} "
                                "MiB); refused unread")
    if kind != "ods":
        return
    try:
        with zipfile.ZipFile(path) as archive:
            infos = archive.infolist()
    except (zipfile.BadZipFile, OSError, ValueError) as exc:
        raise CorruptArchiveError(f"{path.name}: the .ods archive is damaged ({exc}); save it "
                                  "again in LibreOffice and resubmit it") from None
    total = sum(i.file_size for i in infos)
    ratios = [i.file_size / max(i.compress_size, 1) for i in infos
              if i.file_size > limits.ratio_grace_bytes]
    if (len(infos) > limits.max_members or total > limits.max_total_uncompressed
            or any(r > limits.max_ratio for r in ratios)):
        raise ArchiveLimitError(f"{path.name}: the .ods archive exceeds the size limits "
                                "(refused as a possible zip bomb); save it again in "
                                "LibreOffice and resubmit it")


def convert_to_xlsx(path: str | Path, scratch: str | Path, *,
                    limits: ZipLimits | None = None) -> Path:
    """Convert the .ods or .xls ``path`` into an .xlsx inside ``scratch``; its path.

    Raises
    ------
    SubmissionError
        If the file is over the limits, damaged, or LibreOffice cannot convert it
        (one line naming the file).
    """
    path = Path(path)
    kind = path.suffix.lower().lstrip(".")
    try:
        _check_limits(path, kind, limits or ZipLimits())
    except OSError as exc:
        raise UnreadableFileError(f"{path.name}: cannot be read ({exc.strerror})") from None
    try:
        return convert(path, "xlsx", scratch)
    except LibreOfficeError as exc:
        detail = str(exc).removeprefix(f"{path.resolve().name}: ")
        raise UnreadableFileError(f"{path.name}: not readable as an .{kind} ({detail}); open it "
                                  "in LibreOffice and save it as Excel 2007-365 (.xlsx)") from None
