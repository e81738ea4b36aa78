"""Open a workbook that came from outside (a student's submission) without trusting it.

Every check that can be made on the raw bytes is made *before* openpyxl parses
anything: the file's signature (empty, text, an old ``.xls``, a password-protected
workbook, an ``.ods`` renamed to ``.xlsx``), the zip archive's integrity and its
size limits (zip bombs), the OOXML package structure, and a scan of the XML parts
for document type declarations (entity expansion, external entities). openpyxl then
parses through defusedxml, which is required. Each fault becomes one
:class:`~workbook.errors.SubmissionError` subclass whose one-line message names the
file, says what is wrong and what to do; see ``docs/security.md``.
"""

from __future__ import annotations

import functools
import io
import os
import unicodedata
import warnings
import zipfile
import zlib
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import NoReturn
from xml.etree.ElementTree import ParseError
from xml.parsers import expat

import openpyxl
import openpyxl.xml
import openpyxl.xml.functions
from defusedxml import DefusedXmlException
from defusedxml.ElementTree import fromstring as defused_fromstring
from openpyxl.workbook.workbook import Workbook
from openpyxl.xml.constants import XLSM, XLSX, XLTM, XLTX

from ..errors import (
    ArchiveLimitError,
    CorruptArchiveError,
    EmptyFileError,
    LegacyXlsError,
    NotAnXlsxError,
    NotAZipError,
    OpenDocumentError,
    PasswordProtectedError,
    SubmissionError,
    UnreadableFileError,
    UnsafeXmlParserError,
    WorkbookParseError,
    XmlAttackError,
)

__all__ = [
    "ZipLimits",
    "CheckedPackage",
    "check_untrusted_package",
    "open_untrusted_workbook",
    "iter_open",
    "require_defused_xml",
    "one_line",
]

MiB = 1024 * 1024

OLE2_SIGNATURE = bytes.fromhex("D0CF11E0A1B11AE1")
ZIP_SIGNATURES = (b"PK\x03\x04", b"PK\x05\x06", b"PK\x07\x08")
# An encrypted OOXML file (ECMA-376 part 2 / MS-OFFCRYPTO) is an OLE2 compound file
# holding these two streams; an ordinary .xls holds "Workbook" or "Book" instead.
_ENCRYPTION_STREAMS = ("EncryptionInfo", "EncryptedPackage")
_WORKBOOK_TYPES = (XLSX, XLSM, XLTX, XLTM)
# Parts that openpyxl parses as XML; media (images, SVG) are never parsed.
_XML_SUFFIXES = (".xml", ".rels", ".vml")
_DTD_MARKERS = tuple(
    marker.encode(enc)
    for marker in ("<!DOCTYPE", "<!doctype", "<!ENTITY", "<!entity")
    for enc in ("ascii", "utf-16-le", "utf-16-be")
)
_CHUNK = 64 * 1024
_MAX_DETAIL = 160


@dataclass(frozen=True)
class ZipLimits:
    """Archive limits checked before parsing (zip-bomb guard).

    Attributes
    ----------
    max_file_bytes : int
        Largest file read at all (compressed size on disk), default 100 MiB.
    max_total_uncompressed : int
        Largest sum of the members' uncompressed sizes, default 200 MiB; checked on
        the central directory and again on the bytes actually inflated.
    max_members : int
        Largest number of archive members, default 10 000.
    max_ratio : float
        Largest uncompressed/compressed ratio of one member, default 200.
    ratio_grace_bytes : int
        Members whose uncompressed size is at most this (default 1 MiB) are exempt from
        the ratio check: small, repetitive XML parts legitimately compress very well.
    """

    max_file_bytes: int = 100 * MiB
    max_total_uncompressed: int = 200 * MiB
    max_members: int = 10_000
    max_ratio: float = 200.0
    ratio_grace_bytes: int = 1 * MiB


def require_defused_xml() -> None:
    """Raise :class:`UnsafeXmlParserError` unless openpyxl parses through defusedxml.

    openpyxl picks its parser when it is imported: defusedxml if installed and
    ``OPENPYXL_DEFUSEDXML`` is not ``False``, but lxml (without defusedxml) whenever lxml
    is installed and ``OPENPYXL_LXML`` is not ``False``.  Importing `workbook` sets
    ``OPENPYXL_LXML=False``; a program that imported openpyxl first, with lxml installed,
    is refused here.
    """
    if openpyxl.xml.LXML:
        raise UnsafeXmlParserError(
            "openpyxl was imported reading through lxml, which bypasses defusedxml, so "
            "untrusted workbooks are not opened; import workbook before openpyxl, or set "
            "OPENPYXL_LXML=False"
        )
    functions = openpyxl.xml.functions
    defused = (openpyxl.xml.DEFUSEDXML
               and functions.iterparse.__module__.startswith("defusedxml")
               and functions.fromstring.__module__.startswith("defusedxml"))
    if not defused:
        raise UnsafeXmlParserError(
            "openpyxl is not using defusedxml, so untrusted workbooks are not opened; "
            "install defusedxml and do not set OPENPYXL_DEFUSEDXML=False"
        )


def open_untrusted_workbook(
    path: str | Path,
    *,
    data_only: bool = True,
    read_only: bool = False,
    limits: ZipLimits = ZipLimits(),  # noqa: B008 - frozen dataclass, immutable
) -> Workbook:
    """Check a submitted file and load it with openpyxl.

    Parameters
    ----------
    path : str or Path
        The submitted file.
    data_only : bool
        Read the values a spreadsheet saved (``True``, what ``verify`` needs) or the
        formulas (``False``).
    read_only : bool
        openpyxl's read-only mode (lazy sheets). All archive and XML checks are still
        made before returning.
    limits : ZipLimits
        The archive limits.

    Returns
    -------
    openpyxl.Workbook

    Raises
    ------
    SubmissionError
        One of its subclasses (see ``workbook.errors``); the error carries ``path``.
    UnsafeXmlParserError
        When openpyxl is not protected by defusedxml (nothing is read).
    """
    require_defused_xml()
    path = Path(path)
    data = check_untrusted_package(path, limits).data
    return _load(path, data, data_only=data_only, read_only=read_only)


@dataclass(frozen=True)
class CheckedPackage:
    """A submission's bytes after every check of steps 1–7 (see ``docs/security.md``)."""

    data: bytes
    workbook_part: str
    """The workbook part the content types name (normally ``xl/workbook.xml``)."""
    content_types: dict[str, str]
    """Part name (without the leading ``/``) → content type, from the overrides."""
    archive: zipfile.ZipFile | None = None
    """The open archive of ``data`` (only without ``scan``; the caller closes it)."""


def check_untrusted_package(
    path: str | Path,
    limits: ZipLimits = ZipLimits(),  # noqa: B008 - frozen dataclass, immutable
    *,
    scan: bool = True,
) -> CheckedPackage:
    """Read a submitted file once and make every check short of parsing its sheets.

    Without ``scan`` the members are not inflated (step 7): for a reader that inflates
    only the parts it parses, bounded, and refuses DTDs itself (`workbook.reading.cellreader`).

    Raises
    ------
    SubmissionError
        One of its subclasses (see ``workbook.errors``); the error carries ``path``.
    """
    path = Path(path)
    data = _read_bytes(path, limits)
    _check_signature(path, data)
    archive = _open_zip(path, data)
    try:
        _check_members(path, archive, limits)
        part, types = _check_package(path, archive)
        if scan:
            _scan_members(path, archive, limits)
    except BaseException:
        archive.close()
        raise
    if scan:
        archive.close()
        return CheckedPackage(data, part, types)
    return CheckedPackage(data, part, types, archive)


def iter_open(
    paths: Iterable[str | Path],
    *,
    data_only: bool = True,
    read_only: bool = False,
    limits: ZipLimits = ZipLimits(),  # noqa: B008 - frozen dataclass, immutable
) -> Iterator[tuple[Path, Workbook | SubmissionError]]:
    """Open many submissions; yield ``(path, workbook)`` or ``(path, error)`` for each.

    A bad file never stops the batch: its :class:`SubmissionError` is yielded in place
    of the workbook and the next file is opened. Other errors (such as
    :class:`UnsafeXmlParserError`) are raised, since they concern every file.
    """
    require_defused_xml()
    for item in paths:
        path = Path(item)
        try:
            yield path, open_untrusted_workbook(
                path, data_only=data_only, read_only=read_only, limits=limits
            )
        except SubmissionError as exc:
            yield path, exc


# --------------------------------------------------------------------------- helpers


def one_line(text: object) -> str:
    """Text with control characters (newlines too) replaced, for a one-line message."""
    return "".join(
        "?" if unicodedata.category(ch).startswith("C") else ch for ch in str(text)
    ).strip()


def _detail(exc: BaseException) -> str:
    text = one_line(exc) or type(exc).__name__
    if len(text) > _MAX_DETAIL:
        text = text[: _MAX_DETAIL - 1] + "…"
    return text


def _fail(cls: type[SubmissionError], path: Path, fault: str, todo: str) -> NoReturn:
    error = cls(f"{one_line(path)}: {fault}; {todo}")
    error.path = path  # type: ignore[attr-defined]
    raise error


def _read_bytes(path: Path, limits: ZipLimits) -> bytes:
    try:
        with path.open("rb") as handle:
            most = limits.max_file_bytes + 1
            # A buffer the size the file has, not the largest allowed; the rest when it
            # holds more than its size says (a pipe, a file that grew).
            size = os.fstat(handle.fileno()).st_size
            data = handle.read(min(size + 1, most))
            if size < len(data) < most:
                data += handle.read(most - len(data))
    except FileNotFoundError:
        _fail(UnreadableFileError, path, "no such file", "check the path")
    except IsADirectoryError:
        _fail(UnreadableFileError, path, "is a folder, not a file", "give the .xlsx file inside it")
    except OSError as exc:
        _fail(UnreadableFileError, path, f"cannot be read ({_detail(exc)})",
              "check the file's permissions")
    if not data:
        _fail(EmptyFileError, path, "the file is empty (0 bytes)",
              "save the workbook again in Excel or LibreOffice and resubmit it")
    if len(data) > limits.max_file_bytes:
        _fail(ArchiveLimitError, path,
              f"the file is larger than {limits.max_file_bytes // MiB} MiB",
              "an exercise workbook is far smaller; resubmit the right file")
    return data


def _is_encrypted_ole2(data: bytes) -> bool:
    """Whether an OLE2 compound file holds the streams of an encrypted OOXML package.

    A directory entry is 128 bytes, aligned on 128 in the file, and starts with its
    name in UTF-16LE followed by a NUL; the name's byte length (NUL included) is the
    little-endian word at offset 64.
    """
    for name in _ENCRYPTION_STREAMS:
        needle = (name + "\0").encode("utf-16-le")
        start = data.find(needle)
        while start != -1:
            length = data[start + 64: start + 66]
            if start % 128 == 0 and int.from_bytes(length, "little") == len(needle):
                return True
            start = data.find(needle, start + 1)
    return False


def _check_signature(path: Path, data: bytes) -> None:
    if data.startswith(OLE2_SIGNATURE):
        if _is_encrypted_ole2(data):
            _fail(PasswordProtectedError, path, "the workbook is password-protected (encrypted)",
                  "open it, remove the password (File > Info > Protect Workbook) and save again")
        _fail(LegacyXlsError, path, "an old Excel 97-2003 file (.xls), not an .xlsx",
              "open it and save it as Excel Workbook (.xlsx)")
    if data.startswith(b"%PDF"):
        _fail(NotAZipError, path, "a PDF document, not an Excel workbook",
              "hand in the .xlsx workbook itself, not a printout of it")
    if not data.startswith(ZIP_SIGNATURES):
        kind = "a text file" if _looks_like_text(data) else "not a zip archive"
        _fail(NotAZipError, path, f"not an Excel workbook ({kind})",
              "open it in Excel or LibreOffice and save it as Excel Workbook (.xlsx)")


def _looks_like_text(data: bytes) -> bool:
    head = data[:4096]
    try:
        head.decode("utf-8")
    except UnicodeDecodeError as exc:
        # A multi-byte character cut at the end of the sample is still text.
        if exc.start < len(head) - 4:
            return False
    return b"\0" not in head


def _open_zip(path: Path, data: bytes) -> zipfile.ZipFile:
    try:
        return zipfile.ZipFile(io.BytesIO(data))
    except (zipfile.BadZipFile, zlib.error, EOFError, ValueError, OSError) as exc:
        _fail(CorruptArchiveError, path, f"the zip archive is damaged or truncated ({_detail(exc)})",
              "save the workbook again and resubmit the complete file")


def _check_members(path: Path, archive: zipfile.ZipFile, limits: ZipLimits) -> None:
    """Limits and sanity from the central directory alone, before inflating anything."""
    infos = archive.infolist()
    if len(infos) > limits.max_members:
        _fail(ArchiveLimitError, path,
              f"the archive has {len(infos)} members (limit {limits.max_members})",
              "refused as a possible zip bomb; resubmit the workbook saved by a spreadsheet")
    total = 0
    seen: set[str] = set()
    for info in infos:
        if info.filename in seen:
            _fail(CorruptArchiveError, path, f"the archive holds {info.filename!r} twice",
                  "save the workbook again in Excel or LibreOffice")
        seen.add(info.filename)
        if info.flag_bits & 0x1:
            _fail(PasswordProtectedError, path, "the zip archive is encrypted",
                  "remove the password and save the workbook again")
        total += info.file_size
        if info.file_size > limits.ratio_grace_bytes:
            ratio = info.file_size / max(info.compress_size, 1)
            if ratio > limits.max_ratio:
                _fail(ArchiveLimitError, path,
                      f"member {one_line(info.filename)!r} inflates {ratio:.0f}-fold "
                      f"(limit {limits.max_ratio:g})",
                      "refused as a possible zip bomb; resubmit the workbook saved by a spreadsheet")
    if total > limits.max_total_uncompressed:
        _fail(ArchiveLimitError, path,
              f"the archive inflates to {total / MiB:.0f} MiB "
              f"(limit {limits.max_total_uncompressed // MiB} MiB)",
              "refused as a possible zip bomb; resubmit the workbook saved by a spreadsheet")


def _check_package(path: Path, archive: zipfile.ZipFile) -> tuple[str, dict[str, str]]:
    """The archive is an OOXML spreadsheet package, not an .ods or some other zip."""
    names = set(archive.namelist())
    if "mimetype" in names:
        mimetype = archive.read("mimetype")[:100].decode("ascii", "replace").strip()
        if mimetype.startswith("application/vnd.oasis.opendocument"):
            named = " named like an .xlsx" if path.suffix.lower() == ".xlsx" else ""
            _fail(OpenDocumentError, path,
                  f"an OpenDocument spreadsheet ({one_line(mimetype)}){named}, not an .xlsx",
                  "open it in LibreOffice and save it as Excel 2007-365 (.xlsx)")
    if "[Content_Types].xml" not in names:
        _fail(NotAnXlsxError, path, "a zip archive but not an Excel workbook (no [Content_Types].xml)",
              "open the original in a spreadsheet and save it as .xlsx")
    raw = archive.read("[Content_Types].xml")
    _refuse_dtd(path, "[Content_Types].xml", raw)
    types, defaults = _remembered_content_types(raw) or _content_types_defused(path, raw)
    part = next((name for name, kind in types.items() if kind in _WORKBOOK_TYPES), None)
    if part is None and defaults & set(_WORKBOOK_TYPES):
        part = "xl/workbook.xml"
    if part is None or part not in names:
        missing = part or "a workbook part"
        _fail(NotAnXlsxError, path, f"a zip archive without the workbook ({missing} is missing)",
              "open the original in a spreadsheet and save it as .xlsx")
    return part, types


_ContentTypes = tuple[dict[str, str], set[str]]


class _NotPlain(Exception):
    """A DTD where none belongs: `_content_types_defused` says what it is."""


def _content_types(raw: bytes) -> _ContentTypes | None:
    """The overrides (part name without the leading ``/`` → content type) and the default
    content types of ``[Content_Types].xml``, as `_content_types_defused` reads them from
    the root's children, by one expat pass without a tree; None when expat refuses the
    part or it declares a DTD (then defusedxml reads it and says why it is refused)."""
    types: dict[str, str] = {}
    defaults: set[str] = set()
    depth = 0

    def start(name: str, attrs: dict[str, str]) -> None:
        nonlocal depth
        depth += 1
        if depth == 2:
            local = name.rpartition("}")[2]
            if local == "Override":
                types.setdefault(attrs.get("PartName", "").lstrip("/"), attrs.get("ContentType", ""))
            elif local == "Default":
                defaults.add(attrs.get("ContentType", ""))

    def end(_name: str) -> None:
        nonlocal depth
        depth -= 1

    def refuse(*_args: object) -> NoReturn:
        raise _NotPlain

    parser = expat.ParserCreate(namespace_separator="}")  # names as ElementTree reads them
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    parser.StartDoctypeDeclHandler = parser.EntityDeclHandler = refuse
    parser.ExternalEntityRefHandler = refuse
    parser.StartElementHandler, parser.EndElementHandler = start, end
    try:
        parser.Parse(raw, True)
    except (expat.ExpatError, _NotPlain):
        return None
    return types, defaults


_REMEMBERED_BYTES = 64 * 1024


def _remembered_content_types(raw: bytes) -> _ContentTypes | None:
    """`_content_types`, remembered by the bytes of a small part (every file of a class
    holds the same)."""
    if len(raw) > _REMEMBERED_BYTES:
        return _content_types(raw)
    found = _content_types_of(raw)
    return None if found is None else (dict(found[0]), set(found[1]))


@functools.lru_cache(maxsize=16)
def _content_types_of(raw: bytes) -> tuple[tuple[tuple[str, str], ...], frozenset[str]] | None:
    found = _content_types(raw)
    return None if found is None else (tuple(found[0].items()), frozenset(found[1]))


def _content_types_defused(path: Path, raw: bytes) -> _ContentTypes:
    """`_content_types` through defusedxml, which names what it refuses."""
    try:
        root = defused_fromstring(raw)
    except DefusedXmlException as exc:
        _fail(XmlAttackError, path, f"[Content_Types].xml: {type(exc).__name__}",
              "refused unread; save the workbook again from Excel or LibreOffice")
    except Exception as exc:  # noqa: BLE001 - any parse fault is the file's
        _fail(NotAnXlsxError, path, f"[Content_Types].xml is unreadable ({_detail(exc)})",
              "save the workbook again from Excel or LibreOffice")
    types: dict[str, str] = {}
    defaults: set[str] = set()
    for element in root:
        local = element.tag.rpartition("}")[2]
        if local == "Override":
            types.setdefault(element.get("PartName", "").lstrip("/"), element.get("ContentType", ""))
        elif local == "Default":
            defaults.add(element.get("ContentType", ""))
    return types, defaults


def _refuse_dtd(path: Path, member: str, chunk: bytes) -> None:
    for marker in _DTD_MARKERS:
        if marker in chunk:
            _fail(XmlAttackError, path,
                  f"{one_line(member)} declares a DTD or entities (XML entity expansion / XXE)",
                  "refused unread; save the workbook again from Excel or LibreOffice")


def _scan_members(path: Path, archive: zipfile.ZipFile, limits: ZipLimits) -> None:
    """Inflate every member once: CRCs, the real inflated total, DTDs in XML parts."""
    total = 0
    overlap = max(len(m) for m in _DTD_MARKERS)
    for info in archive.infolist():
        if info.is_dir():
            continue
        is_xml = info.filename.lower().endswith(_XML_SUFFIXES)
        tail = b""
        try:
            with archive.open(info) as member:
                while chunk := member.read(_CHUNK):
                    total += len(chunk)
                    if total > limits.max_total_uncompressed:
                        _fail(ArchiveLimitError, path,
                              f"the archive inflates beyond {limits.max_total_uncompressed // MiB} MiB",
                              "refused as a possible zip bomb; resubmit the workbook saved by a spreadsheet")
                    if is_xml:
                        _refuse_dtd(path, info.filename, tail + chunk)
                        tail = chunk[-overlap:]
        except (zipfile.BadZipFile, zlib.error, EOFError, ValueError, OSError) as exc:
            _fail(CorruptArchiveError, path,
                  f"member {one_line(info.filename)!r} is damaged ({_detail(exc)})",
                  "save the workbook again and resubmit the complete file")
        except NotImplementedError as exc:
            _fail(CorruptArchiveError, path,
                  f"member {one_line(info.filename)!r} uses an unsupported compression ({_detail(exc)})",
                  "save the workbook again in Excel or LibreOffice")
        except RuntimeError as exc:  # zipfile: "File ... is encrypted, password required"
            _fail(PasswordProtectedError, path, f"the zip archive is encrypted ({_detail(exc)})",
                  "remove the password and save the workbook again")


def _chain(exc: BaseException) -> Iterator[BaseException]:
    """``exc`` and the exceptions it was raised from (openpyxl wraps parse errors)."""
    seen: set[int] = set()
    current: BaseException | None = exc
    while current is not None and id(current) not in seen:
        seen.add(id(current))
        yield current
        current = current.__cause__ or current.__context__


def _load(path: Path, data: bytes, *, data_only: bool, read_only: bool) -> Workbook:
    try:
        with warnings.catch_warnings():
            # openpyxl warns about extensions it drops (data validation, …); not a fault.
            warnings.simplefilter("ignore")
            return openpyxl.load_workbook(
                io.BytesIO(data), read_only=read_only, data_only=data_only, keep_links=False
            )
    except Exception as exc:  # noqa: BLE001 - whatever openpyxl raises, the file is at fault
        _classify(path, exc)


def _classify(path: Path, exc: Exception) -> NoReturn:
    for cause in _chain(exc):
        if isinstance(cause, DefusedXmlException):
            _fail(XmlAttackError, path,
                  f"the XML declares entities or external references ({type(cause).__name__})",
                  "refused unread; save the workbook again from Excel or LibreOffice")
    for cause in _chain(exc):
        if isinstance(cause, zipfile.BadZipFile | zlib.error | EOFError):
            _fail(CorruptArchiveError, path, f"the zip archive is damaged ({_detail(cause)})",
                  "save the workbook again and resubmit the complete file")
        if isinstance(cause, ParseError):
            _fail(WorkbookParseError, path, f"malformed XML ({_detail(cause)})",
                  "open it in Excel or LibreOffice and save it again")
        if isinstance(cause, KeyError):
            _fail(WorkbookParseError, path, f"a part of the workbook is missing ({_detail(cause)})",
                  "open it in Excel or LibreOffice and save it again")
    _fail(WorkbookParseError, path,
          f"openpyxl cannot read it ({type(exc).__name__}: {_detail(exc)})",
          "open it in Excel or LibreOffice and save it again")
