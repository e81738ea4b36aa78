"""File names derived from untrusted text (roster names and ids) that stay put.

A stem is made of ASCII letters, digits, ``-`` and ``_`` only, so it cannot hold a
path separator, ``..``, a drive letter, a control character or a trailing dot or
space; it is never empty and never a reserved Windows device name. Collisions left
after that normalisation are resolved deterministically and case-insensitively
(Windows and macOS file systems ignore case).
"""

from __future__ import annotations

import re
import unicodedata
from collections.abc import Iterable
from pathlib import Path

from ..errors import UnsafePathError

__all__ = [
    "MAX_STEM_LENGTH",
    "FALLBACK_STEM",
    "WINDOWS_RESERVED",
    "safe_stem",
    "student_file_name",
    "unique_paths",
    "path_inside",
]

MAX_STEM_LENGTH = 80
FALLBACK_STEM = "student"
# Device names Windows reserves in every folder and with any extension ("con.xlsx").
WINDOWS_RESERVED = frozenset(
    {"CON", "PRN", "AUX", "NUL"}
    | {f"COM{i}" for i in range(1, 10)}
    | {f"LPT{i}" for i in range(1, 10)}
)
_UNSAFE_RUN = re.compile(r"[^A-Za-z0-9_-]+")
_DASHES = re.compile(r"-{2,}")
_SUFFIX = re.compile(r"\.[A-Za-z0-9]{1,10}")


def safe_stem(text: object, *, max_length: int = MAX_STEM_LENGTH, fallback: str = FALLBACK_STEM) -> str:
    """A file-name stem from arbitrary text.

    Parameters
    ----------
    text : object
        Any text (``str()`` is applied), e.g. ``"Jiří Nováček"`` → ``"Jiri-Novacek"``.
    max_length : int
        Longest stem returned.
    fallback : str
        Returned when nothing usable remains (must itself be safe).

    Returns
    -------
    str
        Non-empty; only ``[A-Za-z0-9_-]``; no leading or trailing ``-``; not a
        reserved Windows name (``"con"`` → ``"con_"``). ``safe_stem`` is idempotent.
    """
    ascii_text = unicodedata.normalize("NFKD", str(text)).encode("ascii", "ignore").decode("ascii")
    stem = _DASHES.sub("-", _UNSAFE_RUN.sub("-", ascii_text)).strip("-")
    stem = stem[:max_length].rstrip("-")
    if not stem:
        stem = fallback
    if stem.upper() in WINDOWS_RESERVED:
        stem = stem[: max_length - 1] + "_"
    return stem


def _check_suffix(suffix: str) -> None:
    if suffix and not _SUFFIX.fullmatch(suffix):
        raise UnsafePathError(f"file suffix {suffix!r} is not '.' followed by letters or digits")


def student_file_name(student_id: object, name: object, suffix: str = ".xlsx") -> str:
    """``'<id>-<name><suffix>'`` made safe, e.g. ``(17, "Eva Dvořáková")`` →
    ``"17-Eva-Dvorakova.xlsx"``. The id comes first so that truncation keeps it."""
    _check_suffix(suffix)
    return safe_stem(f"{student_id}-{name}") + suffix


def unique_paths(out_dir: str | Path, stems: Iterable[object], *, suffix: str = ".xlsx") -> list[Path]:
    """One distinct path inside ``out_dir`` for each stem, in the order given.

    Each stem goes through :func:`safe_stem` (a name from :func:`student_file_name`
    may be passed without its suffix). The first of equal stems (compared ignoring
    case) keeps its stem, the next get ``-2``, ``-3``, …, skipping any candidate that is
    already taken, so the result depends only on the input order.

    Raises
    ------
    UnsafePathError
        If a resulting path would leave ``out_dir`` (cannot happen for safe stems).
    """
    _check_suffix(suffix)
    taken: set[str] = set()
    result: list[Path] = []
    for raw in stems:
        base = safe_stem(raw)
        candidate = base
        number = 1
        while candidate.casefold() in taken:
            number += 1
            tail = f"-{number}"
            candidate = base[: MAX_STEM_LENGTH - len(tail)].rstrip("-") + tail
        taken.add(candidate.casefold())
        result.append(path_inside(out_dir, candidate + suffix))
    return result


def path_inside(out_dir: str | Path, name: str) -> Path:
    """``out_dir / name``, refusing any ``name`` that would resolve outside ``out_dir``.

    ``name`` must be a relative name; ``..``, absolute paths, drive letters and
    symbolic links that lead out are refused, as is a name that resolves to
    ``out_dir`` itself.

    Raises
    ------
    UnsafePathError
    """
    folder = Path(out_dir)
    if not name or "\0" in name:
        raise UnsafePathError(f"file name {name!r} is empty or holds a NUL character")
    candidate = folder / name
    if Path(name).is_absolute() or Path(name).drive or "\\" in name:
        raise UnsafePathError(f"file name {name!r} is not a plain relative name")
    root = folder.resolve()
    resolved = candidate.resolve()
    if resolved == root or not resolved.is_relative_to(root):
        raise UnsafePathError(f"file name {name!r} would leave the output folder {str(folder)!r}")
    return candidate
