"""Atomic output: all or nothing, and no overwrite without force."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from workbook.atomic import (
    AtomicFile,
    atomic_write,
    atomic_write_bytes,
    atomic_write_text,
    check_output_free,
    unnamed_file,
)
from workbook.errors import OutputExistsError, OutputFolderError


class Crash(Exception):
    pass


def test_success_leaves_only_the_file(tmp_path: Path) -> None:
    target = tmp_path / "out.xlsx"
    with atomic_write(target) as tmp:
        assert tmp.parent == tmp_path and tmp.name.startswith(".out.xlsx.tmp-")
        assert not target.exists()
        tmp.write_bytes(b"data")
    assert target.read_bytes() == b"data"
    assert os.listdir(tmp_path) == ["out.xlsx"]


@pytest.mark.parametrize("exc", [Crash, KeyboardInterrupt])
def test_a_crash_inside_leaves_no_file_and_no_temp_file(tmp_path: Path, exc: type) -> None:
    target = tmp_path / "out.xlsx"
    with pytest.raises(exc):
        with atomic_write(target) as tmp:
            tmp.write_bytes(b"half a workbook")
            raise exc()
    assert os.listdir(tmp_path) == []


def test_an_existing_file_is_refused_before_any_work(tmp_path: Path) -> None:
    target = tmp_path / "answer-key.xlsx"
    target.write_bytes(b"the instructor's key")
    before = target.stat()
    ran = False
    with pytest.raises(OutputExistsError, match="--force"):
        with atomic_write(target):
            ran = True
    assert not ran
    assert target.read_bytes() == b"the instructor's key"
    assert target.stat().st_mtime_ns == before.st_mtime_ns
    assert os.listdir(tmp_path) == ["answer-key.xlsx"]


def test_force_replaces(tmp_path: Path) -> None:
    target = tmp_path / "out.csv"
    target.write_text("old")
    atomic_write_text(target, "new\r\n", force=True)
    assert target.read_bytes() == b"new\r\n"
    assert os.listdir(tmp_path) == ["out.csv"]


def test_a_file_appearing_meanwhile_is_not_replaced(tmp_path: Path) -> None:
    target = tmp_path / "out.xlsx"
    with pytest.raises(OutputExistsError, match="appeared"):
        with atomic_write(target) as tmp:
            tmp.write_bytes(b"mine")
            target.write_bytes(b"someone else's")
    assert target.read_bytes() == b"someone else's"
    assert os.listdir(tmp_path) == ["out.xlsx"]


def test_output_gets_the_usual_mode_not_mkstemps_0600(tmp_path: Path) -> None:
    umask = os.umask(0o022)
    os.umask(umask)
    path = atomic_write_bytes(tmp_path / "f.bin", b"x")
    assert path.stat().st_mode & 0o777 == 0o666 & ~umask


def test_folder_problems(tmp_path: Path) -> None:
    with pytest.raises(OutputFolderError, match="does not exist"):
        atomic_write_bytes(tmp_path / "missing" / "f.bin", b"x")
    with pytest.raises(OutputFolderError, match="is a folder"):
        atomic_write_bytes(tmp_path, b"x", force=True)


def _no_file_may_be_created(*args, **kwargs):
    # What the operating system answers in a folder without write permission (the
    # tests may run as root, where chmod does not take the permission away).
    raise PermissionError(13, "Permission denied")


def test_an_unwritable_folder_is_an_output_folder_error(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr("workbook.atomic.tempfile.mkstemp", _no_file_may_be_created)
    ran = False
    with pytest.raises(OutputFolderError, match="cannot write in the folder.*Permission denied"):
        with atomic_write(tmp_path / "out.xlsx"):
            ran = True
    assert not ran
    assert os.listdir(tmp_path) == []


def test_check_output_free_checks_a_whole_class_first(tmp_path: Path) -> None:
    paths = [tmp_path / f"{i}.xlsx" for i in range(3)]
    check_output_free(paths)
    paths[2].write_bytes(b"")
    with pytest.raises(OutputExistsError, match="2.xlsx"):
        check_output_free(paths)
    check_output_free(paths, force=True)


def test_a_killed_process_never_leaves_a_half_written_destination(tmp_path: Path) -> None:
    # SIGKILL-like death (os._exit) skips all clean-up: the destination must still not
    # exist; only the hidden temporary file remains.
    script = (
        "import os, sys\n"
        "from workbook.atomic import atomic_write\n"
        "with atomic_write(sys.argv[1]) as tmp:\n"
        "    tmp.write_bytes(b'half')\n"
        "    os._exit(3)\n"
    )
    target = tmp_path / "out.xlsx"
    result = subprocess.run([sys.executable, "-c", script, str(target)], check=False)
    assert result.returncode == 3
    assert not target.exists()
    leftovers = os.listdir(tmp_path)
    assert len(leftovers) == 1 and leftovers[0].startswith(".out.xlsx.tmp-")


def test_a_write_that_fails_midway_is_one_error_and_leaves_nothing(tmp_path):
    # A full disk shows as OSError(ENOSPC) from inside the block.
    import errno

    from workbook.errors import OutputWriteError

    target = tmp_path / "out.xlsx"
    with pytest.raises(OutputWriteError, match="could not be written"):
        with atomic_write(target) as tmp:
            tmp.write_bytes(b"half")
            raise OSError(errno.ENOSPC, "No space left on device")
    assert list(tmp_path.iterdir()) == []


def _unnamed_files_here(folder: Path) -> bool:
    probe = unnamed_file(folder)
    if probe is None:
        return False
    probe.close()
    return True


@pytest.mark.parametrize("unnamed", [True, False])
def test_an_atomic_file_is_nowhere_until_published(tmp_path: Path, monkeypatch, unnamed) -> None:
    if not unnamed:  # a system or file system without unnamed files: held in memory
        monkeypatch.setattr("workbook.atomic.unnamed_file", lambda folder: None)
    elif not _unnamed_files_here(tmp_path):
        pytest.skip("no unnamed files (O_TMPFILE) here")
    target = tmp_path / "answer-key.xlsx"
    out = AtomicFile(target)
    for _ in range(100):
        out.write(b"x" * 1000)
    assert os.listdir(tmp_path) == []
    assert out.publish() == target
    assert target.read_bytes() == b"x" * 100_000
    assert os.listdir(tmp_path) == ["answer-key.xlsx"]
    umask = os.umask(0o022)
    os.umask(umask)
    assert target.stat().st_mode & 0o777 == 0o666 & ~umask
    discarded = AtomicFile(tmp_path / "other.xlsx")
    discarded.write(b"half")
    discarded.discard()
    assert os.listdir(tmp_path) == ["answer-key.xlsx"]


def test_a_killed_process_leaves_nothing_of_an_unnamed_file(tmp_path: Path) -> None:
    if not _unnamed_files_here(tmp_path):
        pytest.skip("no unnamed files (O_TMPFILE) here")
    script = (
        "import os, sys\n"
        "from workbook.atomic import AtomicFile\n"
        "out = AtomicFile(sys.argv[1])\n"
        "out.write(b'half')\n"
        "os._exit(3)\n"
    )
    result = subprocess.run([sys.executable, "-c", script, str(tmp_path / "out.xlsx")],
                            check=False)
    assert result.returncode == 3
    assert os.listdir(tmp_path) == []


@pytest.mark.parametrize("unnamed", [True, False])
def test_an_atomic_file_keeps_a_file_that_appeared_unless_forced(tmp_path: Path, monkeypatch,
                                                                unnamed) -> None:
    if not unnamed:
        monkeypatch.setattr("workbook.atomic.unnamed_file", lambda folder: None)
    target = tmp_path / "manifest.json"
    out = AtomicFile(target)
    out.write(b"mine")
    target.write_bytes(b"someone else's")
    with pytest.raises(OutputExistsError, match="appeared|exists"):
        out.publish()
    assert target.read_bytes() == b"someone else's"
    forced = AtomicFile(target, force=True)
    forced.write(b"mine")
    forced.publish()
    assert target.read_bytes() == b"mine"
    assert os.listdir(tmp_path) == ["manifest.json"]


def test_an_atomic_file_that_cannot_be_written_is_one_error_and_leaves_nothing(tmp_path):
    import errno

    from workbook.errors import OutputWriteError

    out = AtomicFile(tmp_path / "out.xlsx")
    out.file.close()

    def full(data):
        raise OSError(errno.ENOSPC, "No space left on device")

    out.file = type("Full", (), {"write": staticmethod(full), "close": lambda self: None})()
    with pytest.raises(OutputWriteError, match="No space left"):
        out.write(b"x")
    assert os.listdir(tmp_path) == []
