"""The exception tree of the workbook layer; each leaf says what to do."""

from __future__ import annotations

__all__ = [
    "InputLimitError",
    "SubmissionTimeoutError",
    "WorkbookError",
    "LibreOfficeError",
    "RosterError",
    "SubmissionError",
    "OutputExistsError",
    # Leaves raised by workbook.reading.untrusted / safe_paths / atomic / reproducible (docs/security.md).
    "UnreadableFileError",
    "EmptyFileError",
    "NotAZipError",
    "LegacyXlsError",
    "PasswordProtectedError",
    "OpenDocumentError",
    "CorruptArchiveError",
    "ArchiveLimitError",
    "NotAnXlsxError",
    "XmlAttackError",
    "WorkbookParseError",
    "UnsafeXmlParserError",
    "UnsafePathError",
    "OutputFolderError",
    "OutputWriteError",
    "SourceDateEpochError",
    # Leaves raised while checking submissions (workbook.classwork.verify, workbook.classwork.classkey).
    "UncalculatedWorkbookError",
    "UnmatchedSubmissionError",
    "ForeignClassError",
    "KeyFileError",
    # Leaves raised by workbook.classwork.classroom when regenerating a class with --force.
    "ClassSeedMismatchError",
    "ChangedClassFileError",
]


class WorkbookError(Exception):
    """Base of every error raised by the ``workbook`` layer."""


class LibreOfficeError(WorkbookError):
    """LibreOffice is missing, failed or timed out; install ``libreoffice-calc-nogui``
    or open and save the file in a spreadsheet program."""


class RosterError(WorkbookError):
    """The class roster cannot be used; the message names the line and the problem."""


class SubmissionError(WorkbookError):
    """A submitted workbook cannot be checked; the message names the file and the fault."""


class OutputExistsError(WorkbookError):
    """The output file exists; choose another path or pass ``--force`` to overwrite it."""


# --- Untrusted workbooks (workbook.reading.untrusted). Each is a SubmissionError, so a batch that
# catches SubmissionError reports the file and goes on with the next one.


class UnreadableFileError(SubmissionError):
    """The file cannot be read (missing, a folder, no permission); check the path."""


class EmptyFileError(SubmissionError):
    """The file is empty (0 bytes); ask for the file again, saved from the spreadsheet."""


class NotAZipError(SubmissionError):
    """The file is not an .xlsx (not a zip archive: text, CSV, HTML, …); open it in
    Excel or LibreOffice and save it as Excel Workbook (.xlsx)."""


class LegacyXlsError(SubmissionError):
    """The file is an old binary Excel 97-2003 workbook (.xls); open it and save it as
    Excel Workbook (.xlsx)."""


class PasswordProtectedError(SubmissionError):
    """The workbook is password-protected (encrypted); open it, remove the password and
    save it again."""


class OpenDocumentError(SubmissionError):
    """The file is an OpenDocument spreadsheet (.ods) with an .xlsx name; open it in
    LibreOffice and save it as Excel 2007-365 (.xlsx)."""


class CorruptArchiveError(SubmissionError):
    """The zip archive is damaged or truncated (bad central directory, CRC mismatch); ask
    for the file again."""


class ArchiveLimitError(SubmissionError):
    """The archive exceeds a safety limit (size, member count or compression ratio) and is
    refused as a possible zip bomb; a real exercise workbook is far below the limits."""


class InputLimitError(ArchiveLimitError):
    """The workbook holds more than an exercise can need (a defined name or a sheet too
    large, too many shared strings, a string too long) and is refused unread."""


class SubmissionTimeoutError(SubmissionError):
    """Checking the file ran past its time or memory limit and was stopped."""


class NotAnXlsxError(SubmissionError):
    """The zip archive is not an Excel workbook (no [Content_Types].xml or no workbook
    part); open the original in a spreadsheet and save it as .xlsx."""


class XmlAttackError(SubmissionError):
    """The workbook's XML declares entities or external references (entity expansion,
    XXE) and is refused unread; save the workbook again from Excel or LibreOffice."""


class WorkbookParseError(SubmissionError):
    """openpyxl could not parse the workbook; the message names the fault. Open it in
    Excel or LibreOffice and save it again."""


class UnsafeXmlParserError(WorkbookError):
    """openpyxl is not using defusedxml, so untrusted files are not read; install
    ``defusedxml`` and do not set ``OPENPYXL_DEFUSEDXML=False``."""


# --- Output files (workbook.classwork.safe_paths, workbook.atomic, workbook.writing.reproducible).


class UnsafePathError(WorkbookError):
    """A file name would leave the output folder or is not a plain name; this is a bug in
    the caller (names must come from ``workbook.classwork.safe_paths``)."""


class OutputFolderError(WorkbookError):
    """The output folder does not exist or is not a folder; create it or choose another."""


class OutputWriteError(WorkbookError):
    """An output file could not be written (disk full, folder removed meanwhile); nothing
    was left behind — free some space or check the folder, then run again."""


class SourceDateEpochError(WorkbookError):
    """``SOURCE_DATE_EPOCH`` is not a whole number of seconds since 1970-01-01 UTC; set it
    to e.g. ``$(git log -1 --format=%ct)`` or unset it."""


# --- Checking submissions (workbook.classwork.verify, workbook.classwork.classkey).


class UncalculatedWorkbookError(SubmissionError):
    """The workbook holds formulas without computed values (it was written by a program
    and never opened in a spreadsheet), and LibreOffice is not available to recalculate
    it; open it in Excel or LibreOffice, save it, and check it again (or install
    ``libreoffice-calc-nogui``)."""


class UnmatchedSubmissionError(SubmissionError):
    """The submission cannot be matched to a student of the class key: no identity cell,
    file name or swing data belongs to any of them; check that the key is the right class."""


class ForeignClassError(UnmatchedSubmissionError):
    """The submission comes from another class (its class seed, or its data and variant id,
    are not the key's); check it with the manifest.json of the class it came from."""


class KeyFileError(WorkbookError):
    """The class key (manifest.json) is missing or damaged; give the manifest.json that
    ``compass-workbook class`` wrote, or regenerate the class with the same seed."""


# --- Regenerating a class over an earlier one (workbook.classwork.classroom, --force).


class ClassSeedMismatchError(WorkbookError):
    """The output folder holds a class generated with another class seed; pass that seed
    (``--seed N``) to regenerate the same class, or choose another output folder."""


class ChangedClassFileError(WorkbookError):
    """A file in the class folder is not what an earlier class run wrote (it changed since,
    e.g. a collected submission, or the manifest does not know it), so ``--force`` leaves
    it alone; move it out of the folder first, then run again."""
