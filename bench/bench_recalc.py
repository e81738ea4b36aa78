"""Benchmark: ``compass-workbook recalc`` against one bare ``soffice --convert-to``, and a
batch recalculation against one call per file.

Run ``.venv/bin/python bench/bench_recalc.py [--runs N] [--batch K]``.  In the same run,
interleaved so that the machine's load falls on both alike (medians of the runs):

* "soffice": ``soffice --headless --convert-to xlsx`` of the thesis workbook, with a
  fresh private profile as every isolated conversion needs (the figure recalc is held to);
* "recalc": the ``compass-workbook recalc`` command, a new process each time (Python's
  start-up, the private profile, the conversion, the atomic write);
* "K files, one call each" against "K files, one batch" (`workbook.recalc.recalculate_many`,
  what ``verify`` uses for submissions saved without values).

The target: recalc within 1.2 × soffice.  Exit status 1 when it is missed.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from compass.scenario import load_scenario  # noqa: E402
from workbook.recalc import find_soffice, recalculate, recalculate_many  # noqa: E402
from workbook.writing.build import DEFAULT_TEMPLATE, build_workbook, write_workbook  # noqa: E402

TARGET_RATIO = 1.2
CLI = ROOT / ".venv" / "bin" / "compass-workbook"


def bare_soffice(source: Path, scratch: Path, run: int) -> None:
    profile = scratch / f"profile-{run}"
    subprocess.run([find_soffice(), f"-env:UserInstallation={profile.as_uri()}", "--headless",
                    "--norestore", "--nologo", "--nodefault", "--nolockcheck",
                    "--convert-to", "xlsx", "--outdir", str(scratch / f"bare-{run}"),
                    str(source)], check=True, capture_output=True)


def cli_recalc(source: Path, scratch: Path, run: int) -> None:
    command = [str(CLI)] if CLI.exists() else [sys.executable, "-m", "workbook"]
    subprocess.run([*command, "recalc", str(source), "-o", str(scratch / f"cli-{run}.xlsx")],
                   check=True, capture_output=True)


def _timed(func) -> float:
    start = time.perf_counter()
    func()
    return time.perf_counter() - start


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--batch", type=int, default=4)
    args = parser.parse_args(argv)
    if find_soffice() is None:
        print("LibreOffice (soffice) is not installed: nothing to measure")
        return 1
    with tempfile.TemporaryDirectory() as tmp:
        scratch = Path(tmp)
        source = write_workbook(build_workbook(load_scenario(DEFAULT_TEMPLATE)),
                                scratch / "thesis.xlsx")
        bare_soffice(source, scratch, -1)  # page the program in once
        soffice, recalc = [], []
        for run in range(args.runs):
            soffice.append(_timed(lambda run=run: bare_soffice(source, scratch, run)))
            recalc.append(_timed(lambda run=run: cli_recalc(source, scratch, run)))
        copies = []
        for k in range(args.batch):
            (scratch / f"class-{k}").mkdir()
            copies.append(scratch / f"class-{k}" / "thesis.xlsx")
            copies[-1].write_bytes(source.read_bytes())

        def one_each() -> None:
            for k, copy in enumerate(copies):
                recalculate(copy, scratch / f"each-{k}.xlsx", force=True)

        def one_batch() -> None:
            results = recalculate_many(copies, scratch / "batch")
            assert all(isinstance(r, Path) for r in results), results

        each, batch = _timed(one_each), _timed(one_batch)
    s, r = statistics.median(soffice), statistics.median(recalc)
    print(f"thesis workbook, median of {args.runs} runs (interleaved)")
    print(f"soffice --convert-to xlsx (bare):   {s:6.2f} s")
    print(f"compass-workbook recalc:            {r:6.2f} s   ratio {r / s:.2f} "
          f"(target <= {TARGET_RATIO})")
    print(f"{args.batch} files, one LibreOffice call each: {each:6.2f} s")
    print(f"{args.batch} files, one batch call:          {batch:6.2f} s   "
          f"({each / batch:.1f}x faster)")
    return 0 if r / s <= TARGET_RATIO else 1


if __name__ == "__main__":
    sys.exit(main())
