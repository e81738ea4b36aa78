"""Write output files all at once or not at all, and never over an existing file by accident.

The content goes to a temporary file in the destination folder (same file system,
so the final rename is atomic) named ``.<name>.tmp-XXXXXXXX``; on success it is
renamed onto the destination, on any exception (a crash, Ctrl-C) it is removed.
Without ``force`` an existing destination is refused *before* any work is done and
is checked again at the rename, where a file that appeared meanwhile is not
replaced.

On Linux, content written as bytes (`atomic_write_bytes`, `AtomicFile`) goes to an
unnamed file in the destination folder instead (``O_TMPFILE``), linked in under its name
when complete: a process killed at any moment, even by ``kill -9``, leaves nothing
behind.  Where the system or the file system has no unnamed files, `AtomicFile` holds
its content in memory until `AtomicFile.publish` writes it through the named temporary
file.
"""

from __future__ import annotations

import contextlib
import io
import os
import secrets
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
    "AtomicFile",
    "unnamed_file",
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
        raise _write_error(path, exc) from None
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
    out = AtomicFile(path, force=force)
    out.write(data)
    return out.publish()


def _write_named(path: Path, data, *, force: bool) -> Path:
    with atomic_write(path, force=force) as tmp:
        tmp.write_bytes(data)
    return path


def unnamed_file(folder: str | Path):
    """A new unnamed file in ``folder``, open for reading and writing (Linux ``O_TMPFILE``:
    it has no name, so nothing of it is left when the process ends), or None where the
    system or the file system has none, or the folder cannot be written."""
    flag = getattr(os, "O_TMPFILE", None)
    if flag is None:
        return None
    try:
        fd = os.open(folder, flag | os.O_RDWR, 0o666)  # the umask applies, as to any file
    except OSError:
        return None
    return os.fdopen(fd, "w+b")


class AtomicFile:
    """A file that appears at ``path`` whole or not at all, written as its content comes.

    `write` the content, then `publish` (or `discard`).  On Linux it goes to an unnamed
    file in ``path``'s folder (`unnamed_file`) that `publish` links in under its name: a
    process killed before that leaves nothing, and the content is not held in memory.
    Elsewhere it is held in memory and written through `atomic_write` at `publish`.  An
    existing ``path`` is refused at once unless ``force``.

    Raises
    ------
    OutputExistsError, OutputFolderError
        As `check_output_free`, when made.
    OutputWriteError
        From `write` or `publish` when the content cannot be written (a full disk);
        nothing is left behind.
    """

    def __init__(self, path: str | Path, *, force: bool = False) -> None:
        self.path = Path(path)
        self.force = force
        check_output_free(self.path, force=force)
        unnamed = unnamed_file(self.path.parent)
        self._unnamed = unnamed is not None
        self.file = unnamed if unnamed is not None else io.BytesIO()

    def write(self, data) -> None:
        try:
            self.file.write(data)
        except OSError as exc:
            self.discard()
            raise _write_error(self.path, exc) from None

    def publish(self) -> Path:
        """Put the content at `path` (replacing a file there only with ``force``)."""
        try:
            if not self._unnamed:
                with self.file.getbuffer() as data:
                    return _write_named(self.path, data, force=self.force)
            try:
                self.file.flush()
                os.chmod(self.file.fileno(), _FILE_MODE)
                _link(self.file.fileno(), self.path, force=self.force)
            except OutputExistsError:
                raise
            except OSError as exc:
                if not Path(f"/proc/self/fd/{self.file.fileno()}").exists():
                    self.file.seek(0)  # no /proc to link through: written under a name
                    return _write_named(self.path, self.file.read(), force=self.force)
                raise _write_error(self.path, exc) from None
            return self.path
        finally:
            self.discard()

    def discard(self) -> None:
        """Drop the content; nothing is written."""
        self.file.close()


def _link(fd: int, path: Path, *, force: bool) -> None:
    """Give the unnamed file ``fd`` the name ``path``: ``linkat`` of its /proc entry,
    followed (which needs no privilege), into the folder."""
    try:
        _link_as(fd, path.name, path.parent)
        return
    except FileExistsError:
        if not force:
            raise OutputExistsError(
                f"{path}: the file appeared while it was being written and is left untouched; "
                "pass --force to overwrite it") from None
    temporary = path.with_name(f".{path.name}.tmp-{secrets.token_hex(4)}")
    try:
        _link_as(fd, temporary.name, path.parent)
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


def _link_as(fd: int, name: str, folder: Path) -> None:
    folder_fd = os.open(folder, os.O_RDONLY | getattr(os, "O_DIRECTORY", 0))
    try:  # a folder descriptor makes os.link call linkat, which can follow the /proc link
        os.link(f"/proc/self/fd/{fd}", name, dst_dir_fd=folder_fd, follow_symlinks=True)
    finally:
        os.close(folder_fd)


def _write_error(path: Path, exc: OSError) -> OutputWriteError:
    return OutputWriteError(
        f"{path}: could not be written ({exc.strerror or exc}); nothing was left "
        "behind — check the free space and the folder, then run again")


def atomic_write_text(
    path: str | Path, text: str, *, force: bool = False, encoding: str = "utf-8"
) -> Path:
    """Write ``text`` to ``path`` atomically (no newline translation); return ``path``."""
    path = Path(path)
    with atomic_write(path, force=force) as tmp:
        with open(tmp, "w", encoding=encoding, newline="") as handle:
            handle.write(text)
    return path
