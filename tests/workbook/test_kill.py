"""``kill -9`` of ``class`` or ``verify``: no worker process and no scratch file remain.

The workers ask the kernel to kill them when their parent dies (Linux
``PR_SET_PDEATHSIG``), and no workbook is serialised through a scratch file in the
temporary folder (``workbook.writing.reproducible``), so nothing is left with expected values.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"),
                                reason="parent-death signal and /proc are Linux's")

CLI = [sys.executable, "-m", "workbook"]


def _children(pid: int) -> list[int]:
    found = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == pid:
                found.append(int(entry.name))
    return found


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def _kill_when_workers_run(command: list[str], env: dict, cwd: Path) -> list[int]:
    proc = subprocess.Popen(command, env=env, cwd=cwd, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    workers: list[int] = []
    while time.monotonic() < deadline and proc.poll() is None:
        workers = _children(proc.pid)
        if len(workers) >= 2:
            break
        time.sleep(0.05)
    assert proc.poll() is None and len(workers) >= 2, "the pool never started"
    time.sleep(1.0)  # the workers are writing
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(_alive(p) for p in workers):
        time.sleep(0.05)
    left = [p for p in workers if _alive(p)]
    for pid in left:  # a failing run must not leave them to the next test
        os.kill(pid, signal.SIGKILL)
    return left


def _environment(tmp: Path) -> dict:
    env = dict(os.environ, TMPDIR=str(tmp), PYTHONPATH=str(ROOT))
    env.pop("SOURCE_DATE_EPOCH", None)
    return env


def _only_complete_workbooks(folder: Path) -> None:
    for path in folder.iterdir():
        assert not path.name.startswith("."), f"left behind: {path.name}"
        if path.suffix == ".xlsx":
            with zipfile.ZipFile(path) as zf:
                assert zf.testzip() is None


def test_kill_9_of_class_leaves_no_worker_and_no_scratch_file(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n" + "".join(f"{i};Student {i}\n" for i in range(1, 200)),
                      encoding="utf-8")
    out = tmp_path / "class"
    left = _kill_when_workers_run(
        [*CLI, "class", str(roster), "-t", str(ROOT / "templates" / "class-exercise.toml"),
         "-o", str(out), "--quiet"], _environment(scratch), tmp_path)
    assert left == []
    assert list(scratch.iterdir()) == []
    assert out.is_dir() and not (out / "manifest.json").exists()
    _only_complete_workbooks(out)


def test_kill_9_of_verify_leaves_no_worker_and_no_scratch_file(tmp_path):
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n" + "".join(f"{i};Student {i}\n" for i in range(1, 9)),
                      encoding="utf-8")
    out = tmp_path / "class"
    subprocess.run([*CLI, "class", str(roster), "-t",
                    str(ROOT / "templates" / "class-exercise.toml"), "-o", str(out), "--quiet"],
                   env=_environment(scratch), check=True, stdout=subprocess.DEVNULL)
    files = sorted(str(p) for p in out.glob("[0-9]*.xlsx"))
    # Many copies of the class, so the run lasts long enough to be killed mid-way.
    subs = tmp_path / "subs"
    subs.mkdir()
    copies = []
    for n in range(400):
        target = subs / f"{n}-{Path(files[n % len(files)]).name}"
        target.write_bytes(Path(files[n % len(files)]).read_bytes())
        copies.append(str(target))
    left = _kill_when_workers_run(
        [*CLI, "verify", *copies, "--key", str(out / "manifest.json"), "--quiet",
         "--gradebook", str(tmp_path / "grades.csv")], _environment(scratch), tmp_path)
    assert left == []
    assert list(scratch.iterdir()) == []
    assert not (tmp_path / "grades.csv").exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
