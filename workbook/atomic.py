"""Write output files all at once or not at all, and never over an existing file by accident.

The content goes to a temporary file in the destination folder (same file system,
so the final rename is atomic) named ``.<name>.tmp-XXXXXXXX``; on success it is
renamed onto the destination, on any exception (a crash, Ctrl-C) it is removed.
Without ``force`` an existing destination is refused *before* any work is done and
is checked again at the rename, where a file that appeared meanwhile is not
replaced.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterable, Iterator
from pathlib import Path

from .errors import OutputExistsError, OutputFolderError, OutputWriteError

__all__ = [
    "make_output_folder",
    "check_output_free",
    "atomic_write",
    "atomic_write_bytes",
    "atomic_write_text",
]

# mkstemp creates files readable by the owner only; outputs get the usual mode.
_UMASK = os.umask(0o022)
os.umask(_UMASK)
_FILE_MODE = 0o666 & ~_UMASK


def make_output_folder(folder: str | Path, what: str = "an output folder") -> Path:
    """``folder``, created if missing; its parent must exist (a typo in a path makes no
    tree of folders).

    Raises
    ------
    OutputFolderError
        If ``folder`` is a file, its parent does not exist, or it cannot be created.
    """
    out = Path(folder)
    if out.exists() and not out.is_dir():
        raise OutputFolderError(f"{out}: exists and is not a folder; choose {what}")
    if not out.parent.is_dir():
        raise OutputFolderError(f"{out}: the folder {str(out.parent)!r} does not exist; create it")
    try:
        out.mkdir(exist_ok=True)
    except OSError as exc:
        raise OutputFolderError(f"{out}: cannot create the folder ({exc.strerror}); choose a "
                                "folder you may write to") from None
    return out


def check_output_free(paths: str | Path | Iterable[str | Path], *, force: bool = False) -> None:
    """Refuse, before any work, to write where a file exists (unless ``force``).

    Accepts one path or many (a class run checks all its outputs first).

    Raises
    ------
    OutputExistsError
        Naming the first existing path; the message suggests ``--force``.
    OutputFolderError
        If a destination's folder does not exist, or a destination is a folder.
    """
    if isinstance(paths, str | Path):
        paths = [paths]
    for item in paths:
        path = Path(item)
        if path.is_dir():
            raise OutputFolderError(f"{path}: is a folder; give a file name to write")
        if not path.parent.is_dir():
            raise OutputFolderError(
                f"{path}: the folder {str(path.parent)!r} does not exist; create it first"
            )
        if not force and (path.exists() or path.is_symlink()):
            raise OutputExistsError(
                f"{path}: the file exists and is left untouched; choose another output "
                "or pass --force to overwrite it"
            )


@contextlib.contextmanager
def atomic_write(path: str | Path, *, force: bool = False, fsync: bool = False) -> Iterator[Path]:
    """Yield a temporary path to write; it becomes ``path`` when the block succeeds.

    Parameters
    ----------
    path : str or Path
        The destination.
    force : bool
        Replace an existing file.
    fsync : bool
        Flush the file to disk before the rename (survives a power cut, costs time).

    Examples
    --------
    >>> with atomic_write("out.xlsx") as tmp:  # doctest: +SKIP
    ...     workbook.save(tmp)

    Raises
    ------
    OutputExistsError, OutputFolderError
        See :func:`check_output_free`; raised before the block runs.  Also
        `OutputFolderError` when no file can be created in the folder (no permission,
        a read-only or virtual file system).
    OutputWriteError
        When writing or renaming fails inside the block (e.g. the disk is full); the
        temporary file is removed and the destination is left as it was.
    """
    path = Path(path)
    check_output_free(path, force=force)
    try:
        fd, name = tempfile.mkstemp(prefix=f".{path.name}.tmp-", dir=path.parent)
    except OSError as exc:
        raise OutputFolderError(
            f"{path}: cannot write in the folder {str(path.parent)!r} ({exc.strerror}); "
            "choose a folder you may write to"
        ) from None
    os.close(fd)
    tmp = Path(name)
    try:
        yield tmp
        os.chmod(tmp, _FILE_MODE)
        if fsync:
            with open(tmp, "rb") as handle:
                os.fsync(handle.fileno())
        if force:
            os.replace(tmp, path)
        else:
            _rename_no_clobber(tmp, path)
    except OSError as exc:  # a full disk, a vanished folder: one line, no half-written file
        raise OutputWriteError(
            f"{path}: could not be written ({exc.strerror or exc}); nothing was left "
            "behind — check the free space and the folder, then run again"
        ) from None
    finally:
        tmp.unlink(missing_ok=True)


def _rename_no_clobber(tmp: Path, path: Path) -> None:
    """Move ``tmp`` to ``path`` unless ``path`` exists, atomically where possible."""
    try:
        os.link(tmp, path)  # fails with FileExistsError if path appeared meanwhile
    except FileExistsError:
        raise OutputExistsError(
            f"{path}: the file appeared while it was being written and is left untouched; "
            "pass --force to overwrite it"
        ) from None
    except OSError:
        # No hard links here (FAT, some network shares): check, then rename.
        if path.exists():
            raise OutputExistsError(
                f"{path}: the file appeared while it was being written and is left "
                "untouched; pass --force to overwrite it"
            ) from None
        os.replace(tmp, path)
    # After a successful link the temporary name is removed by atomic_write's finally.


def atomic_write_bytes(path: str | Path, data: bytes, *, force: bool = False) -> Path:
    """Write ``data`` to ``path`` atomically; return ``path``."""
    path = Path(path)
    with atomic_write(path, force=force) as tmp:
        tmp.write_bytes(data)
    return path


def atomic_write_text(
    path: str | Path, text: str, *, force: bool = False, encoding: str = "utf-8"
) -> Path:
    """Write ``text`` to ``path`` atomically (no newline translation); return ``path``."""
    path = Path(path)
    with atomic_write(path, force=force) as tmp:
        with open(tmp, "w", encoding=encoding, newline="") as handle:
            handle.write(text)
    return path
