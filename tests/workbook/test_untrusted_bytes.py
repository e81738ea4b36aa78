"""A submission is read in one buffer of its own size, and whole whatever its size says:
a pipe (size 0) or a file larger than the limit is read as it was read with a buffer of
the largest size allowed, the independent reading here."""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from tests.workbook import hostile
from workbook import errors
from workbook.reading.untrusted import ZipLimits, _read_bytes


def _through_pipe(tmp_path: Path, payload: bytes) -> Path:
    fifo = tmp_path / "pipe.xlsx"
    os.mkfifo(fifo)

    def write() -> None:
        with open(fifo, "wb") as handle:
            handle.write(payload)

    threading.Thread(target=write, daemon=True).start()
    return fifo


def _largest_buffer(path: Path, limits: ZipLimits) -> bytes:
    with path.open("rb") as handle:
        return handle.read(limits.max_file_bytes + 1)


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes")
def test_a_pipe_is_read_whole(tmp_path):
    payload = hostile.make_good_xlsx(tmp_path).read_bytes()
    assert _read_bytes(_through_pipe(tmp_path, payload), ZipLimits()) == payload


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no named pipes")
def test_a_pipe_holding_more_than_the_limit_is_refused(tmp_path):
    limits = ZipLimits(max_file_bytes=1000)
    with pytest.raises(errors.ArchiveLimitError, match="larger than 0 MiB"):
        _read_bytes(_through_pipe(tmp_path, b"PK\x03\x04" + b"x" * 5000), limits)


@pytest.mark.parametrize("size", [1, 999, 1000, 1001, 70_000])
def test_a_file_reads_as_with_the_largest_buffer(tmp_path, size):
    path = tmp_path / "f.xlsx"
    path.write_bytes(b"PK\x03\x04" + bytes(range(256)) * (size // 256) + b"z" * (size % 256))
    limits = ZipLimits(max_file_bytes=1000 + 4)
    expected = _largest_buffer(path, limits)
    if len(expected) > limits.max_file_bytes:
        with pytest.raises(errors.ArchiveLimitError):
            _read_bytes(path, limits)
    else:
        assert _read_bytes(path, limits) == expected
