"""The per-file budget: a file whose check runs too long or grows too large is stopped
and reported as that file's error, and the limits are lifted afterwards."""

from __future__ import annotations

import functools
import resource
import sys
import time

import pytest

from workbook.classwork import verify
from workbook.errors import SubmissionTimeoutError
from workbook.reading import budget

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="setitimer and RLIMIT_AS as Linux has them")


def test_too_long_is_stopped_within_the_limit(tmp_path):
    start = time.perf_counter()
    with pytest.raises(SubmissionTimeoutError, match="took more than 0.3 s"):
        with budget.file_budget(tmp_path / "slow.xlsx", seconds=0.3):
            while True:
                pass
    assert time.perf_counter() - start < 1.0


def test_too_large_is_a_memory_error_and_the_limit_is_lifted(tmp_path):
    before = resource.getrlimit(resource.RLIMIT_AS)
    with pytest.raises(MemoryError):
        with budget.file_budget(tmp_path / "big.xlsx", megabytes=100):
            bytearray(300 * 1024 * 1024)
    assert resource.getrlimit(resource.RLIMIT_AS) == before
    bytearray(300 * 1024 * 1024)  # allowed again outside the block


@pytest.mark.parametrize("hang", ["time", "memory"])
def test_verify_reports_a_file_past_its_budget_and_goes_on(tmp_path, monkeypatch, hang):
    def hostile_read(path, **kwargs):
        if hang == "time":
            while True:
                pass
        return bytearray(1024 * 1024 * 1024)

    monkeypatch.setattr(verify, "open_submission_values", hostile_read)
    monkeypatch.setattr(verify, "file_budget",
                        functools.partial(budget.file_budget, seconds=0.3, megabytes=200))
    path = tmp_path / "7-Eva.xlsx"
    report = verify.verify_submission(path)
    assert report.status == "error" and "\n" not in report.error
    assert report.error.startswith("7-Eva.xlsx: checking it ")
    assert ("took more than 0.3 s" if hang == "time" else "MB and was stopped") in report.error
