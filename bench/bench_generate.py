"""Benchmark class generation: stamped exercises against bare openpyxl, 300 and 3 000 students.

    .venv/bin/python bench/bench_generate.py [--students 300] [--large 3000] [--workers N]
                                             [--runs 2] [--cpu-students 60]

Printed, in one run:

1. ``make_class`` for a roster of N students (the exercises stamped from the first one,
   `workbook.writing.stamp`), wall time and the peak memory of the run (this process and its
   workers);
2. bare openpyxl writing the same cells (the values of every non-empty cell of one
   exercise, no styles, names or charts) into N fresh workbooks, on one process — the
   reference the target is stated against (generation ≤ 0.3 × bare openpyxl); 1 and 2
   are run ``--runs`` times, alternately, and the faster run of each is printed (the load
   of a shared machine changes between runs);
3. the CPU time per student of the direct path (build into openpyxl, serialise) and of
   the stamped path (build into a recording, splice), in this process, which a loaded
   machine disturbs less than wall time; and that of ``make_class`` itself for a class
   of ``--cpu-students`` in this process (one worker: the answer key, the manifest and
   the first exercise included);
4. the CPU time per student of the answer key and the manifest's entries (what the main
   process does while the workers build), from the class's own manifest;
5. with ``--large``, the same class of M students, and the ratio of its time to the
   small class's against the target M/N (± 10 %); the memory `load_key` holds and needs
   at its peak for that class's manifest (measured by tracemalloc).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import shutil
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path
from types import SimpleNamespace

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from reference import bare_write, peak_mb, write_roster  # noqa: E402

import workbook  # noqa: E402, F401  (first: it chooses openpyxl's XML writer, see workbook/__init__.py)
from compass.variants import draw_variant, load_class_template  # noqa: E402
from workbook.classwork.answer_key import AnswerKey  # noqa: E402
from workbook.classwork.classkey import load_key  # noqa: E402
from workbook.classwork.classroom import _StudentEntries, make_class  # noqa: E402
from workbook.writing.build import build_workbook  # noqa: E402
from workbook.writing.reproducible import workbook_bytes  # noqa: E402
from workbook.writing.stamp import ExerciseStamp  # noqa: E402

TEMPLATE = ROOT / "templates" / "class-exercise.toml"
TARGET_RATIO = 0.3


def _cpu_seconds() -> float:
    """CPU time of this process and of its finished workers (a class run joins its pool)."""
    own = resource.getrusage(resource.RUSAGE_SELF)
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


_CPU: dict[int, float] = {}
"""Class size → CPU seconds of its run (what other load on a shared machine changes less)."""


def _class(tmp: Path, n: int, workers: int | None, *, folder: str = "") -> float:
    roster = write_roster(tmp / f"roster-{n}.csv", n)
    start, cpu = time.perf_counter(), _cpu_seconds()
    make_class(roster, TEMPLATE, tmp / (folder or f"class-{n}"), seed=1, quiet=True,
               workers=workers)
    _CPU[n] = min(_CPU.get(n, math.inf), _cpu_seconds() - cpu)
    return time.perf_counter() - start


def _class_cpu_per_student(tmp: Path, n: int) -> float:
    """CPU seconds per student of ``make_class`` on one process."""
    roster = write_roster(tmp / f"roster-cpu-{n}.csv", n)
    start = time.process_time()
    make_class(roster, TEMPLATE, tmp / f"class-cpu-{n}", seed=1, quiet=True, workers=1)
    return (time.process_time() - start) / n


def _cpu_per_student(n: int = 20) -> tuple[float, float]:
    """CPU seconds per student: direct build + save, and record + stamp."""
    template = load_class_template(TEMPLATE)
    variants = [draw_variant(template, 1, str(1000 + i)) for i in range(n)]
    ids = [{"student_id": v.student_id, "student_name": f"Student {i}",
            "variant_id": v.variant_id, "class_seed": "1"} for i, v in enumerate(variants)]

    def build(i, record=False):
        return build_workbook(variants[i].scenario, mode="exercise", identity=ids[i],
                              record=record)

    first = build(0)
    stamp = ExerciseStamp(first.workbook, first.cached, build(0, record=True).workbook)
    assert stamp.usable, stamp.reason
    start = time.process_time()
    for i in range(n):
        built = build(i)
        workbook_bytes(built.workbook, cached=built.cached)
    direct = time.process_time() - start
    start = time.process_time()
    for i in range(n):
        recorded = build(i, record=True)
        assert stamp.stamp(recorded.workbook, recorded.cached) is not None
    stamped = time.process_time() - start
    return direct / n, stamped / n


def _key_cpu_per_student(manifest: Path, out: Path) -> float:
    """CPU seconds per student of the answer key and the manifest's entries, in this process."""
    data = json.loads(manifest.read_text(encoding="utf-8"))
    students = data["students"]
    members = [SimpleNamespace(student=SimpleNamespace(id=s["id"], name=s["name"]),
                               path=Path(s["file"]), variant=SimpleNamespace(variant_id=s["variant_id"]))
               for s in students]
    start = time.process_time()
    key, entries = AnswerKey(data["answers"]), _StudentEntries()
    for member, student in zip(members, students, strict=True):
        key.add(member, student["expected"])
        entries.append(student)
    key.save(out / "answer-key.xlsx")
    entries.write(out / "manifest.json", {**data, "students": entries.PLACE}, force=False)
    return (time.process_time() - start) / len(students)


def _key_memory(manifest: Path) -> tuple[float, float]:
    """MB that `load_key` holds, and needs at its peak, for ``manifest``."""
    tracemalloc.start()
    key = load_key(manifest)
    held, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    del key
    return held / 2**20, peak / 2**20


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--large", type=int, default=0, help="also a class of this many")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--runs", type=int, default=2,
                        help="runs of the class and of bare openpyxl, alternately; the faster "
                             "of each is printed")
    parser.add_argument("--cpu-students", type=int, default=60,
                        help="the class make_class is timed for on one process")
    args = parser.parse_args(argv)
    n = args.students
    with tempfile.TemporaryDirectory(prefix="bench-generate-") as scratch:
        tmp = Path(scratch)
        t_class = _class(tmp, n, args.workers)
        peak = peak_mb()
        bare_dir = tmp / "bare"
        bare_dir.mkdir()
        first = sorted((tmp / f"class-{n}").glob("1000-*.xlsx"))[0]
        t_bare = bare_write(first, bare_dir, n)
        # the machine's load changes between runs: alternately again, the faster of each
        for run in range(2, args.runs + 1):
            t_class = min(t_class, _class(tmp, n, args.workers, folder=f"class-{n}-{run}"))
            shutil.rmtree(tmp / f"class-{n}-{run}")
            t_bare = min(t_bare, bare_write(first, bare_dir, n))
        direct, stamped = _cpu_per_student()
        in_class = _class_cpu_per_student(tmp, args.cpu_students)
        (tmp / "key").mkdir()
        key_cpu = _key_cpu_per_student(tmp / f"class-{n}" / "manifest.json", tmp / "key")
        t_large = _class(tmp, args.large, args.workers) if args.large else None
        peak_large = peak_mb() if args.large else None
        key_memory = _key_memory(tmp / f"class-{args.large}" / "manifest.json") \
            if args.large else None
    ratio = t_class / t_bare
    print(f"class of {n} students on {os.cpu_count()} cores (workers: {args.workers or 'default'})")
    print(f"generate (make_class)          {t_class:6.2f} s   peak memory {peak:.0f} MB")
    print(f"  bare openpyxl, same cells    {t_bare:6.2f} s   (one process; ratio {ratio:.2f}, "
          f"target ≤ {TARGET_RATIO}: {'OK' if ratio <= TARGET_RATIO else 'OVER'})")
    print(f"  CPU per student: direct {1e3 * direct:.1f} ms, stamped {1e3 * stamped:.1f} ms "
          f"({direct / stamped:.1f}× less); make_class on one process "
          f"{1e3 * in_class:.1f} ms ({args.cpu_students} students)")
    print(f"  CPU per student of the answer key and the manifest: {1e3 * key_cpu:.1f} ms")
    if t_large is not None:
        scale = t_large / t_class
        target = args.large / n
        ok = abs(scale / target - 1) <= 0.1 or scale < target
        print(f"class of {args.large}: {t_large:6.2f} s   peak memory {peak_large:.0f} MB   "
              f"({scale:.2f}× the class of {n}; target ≤ {target:.0f}× ± 10 %: "
              f"{'OK' if ok else 'OVER'})")
        print(f"  CPU time, this process and its workers: {_CPU[args.large]:.1f} s against "
              f"{_CPU[n]:.1f} s ({_CPU[args.large] / _CPU[n]:.2f}×)")
        print(f"  its key loaded (load_key): {key_memory[0]:.0f} MB held, "
              f"{key_memory[1]:.0f} MB at the peak")
    return 0


if __name__ == "__main__":
    sys.exit(main())
