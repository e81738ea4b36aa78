"""Benchmark a class of 300: generation and verification, beside bare openpyxl.

    .venv/bin/python bench/bench_class.py [--students 300] [--workers N] [--large 3000]

1. ``make_class`` for a roster of N students (the real exercise build, on the
   default number of worker processes), twice, alternately with bare openpyxl writing
   the same cells (4.), the faster run of each; the peak memory of the run (this process
   and its workers);
2. the submissions: every answer cell of each exercise filled with the expected value
   by openpyxl (no LibreOffice; a student's saved values, without formulas);
3. ``verify_submissions`` of all N with the class key, with follow-through (every third
   submission fits Swing 24 with a 5th-order trendline and computes the rest of the
   sheet from it: its y, L, δk, δk² and metrics are graded "consistent") and, in the
   same run, without it (``workbook.classwork.verify.FOLLOW_THROUGH = False``), alternately, the
   faster of two runs of each; the target: follow-through at most 1.2 × without;
4. for reference, in the same run: bare openpyxl writing the same cells (the values
   of every non-empty cell of one exercise) into N fresh workbooks, and bare openpyxl
   loading the N submissions, read-only (``read_only=True, data_only=True``: the
   cheapest openpyxl load, which parses no sheet) and fully (``data_only=True``);
5. with ``--large M``: a class of M students generated, and its M exercises as handed
   out verified (``verify_submissions``, untouched: every answer empty), beside the N
   exercises of the first class verified the same way: each at most M/N times the
   class of N (± 10 %); the class of M, and one of N for comparison, are generated in
   a process of their own, whose peak memory (with its workers') is printed: flat with
   the class size.
Targets: generation and verification each at most 10 s for 300 students, generation at
most 0.3 times bare openpyxl writing the same cells, verification at most 0.3 times bare
openpyxl's read-only load of the same files.  The CPU time of one
process (the least of three runs, with and without follow-through alternately) is printed
beside the wall times (per submission, and as a ratio to the read-only load's): on a
machine shared with other work it is the figure that carries.
"""

from __future__ import annotations

import argparse
import os
import shutil
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from reference import bare_write, peak_mb, write_roster  # noqa: E402

from workbook.classwork.classkey import load_key  # noqa: E402
from workbook.classwork.classroom import make_class  # noqa: E402
from workbook.classwork.rubric import DEFAULT_RUBRIC  # noqa: E402
from workbook.classwork.verify import UNTOUCHED_FLAG, verify_submissions  # noqa: E402

TARGET_S = 10.0
GENERATE_RATIO = 0.3
VERIFY_RATIO = 0.3
SCALE_TOLERANCE = 0.1
FOLLOW_RATIO = 1.2
TEMPLATE = ROOT / "templates" / "class-exercise.toml"
TRENDLINE_POINTS = next(r.points for r in DEFAULT_RUBRIC.rules if r.key == "trendline_{n}")


def _named(wb, name: str):
    import numpy as np

    sheet, ref = next(iter(wb.defined_names[name].destinations))
    return np.array([row[0].value for row in wb[sheet][ref.replace("$", "")]], dtype=float)


def _order_5(wb, expected: dict) -> dict:
    """``expected`` with Swing 24 computed from a 5th-order trendline (eq. 6.8–6.14)."""
    import numpy as np

    psi, delta = _named(wb, "psi_24"), _named(wb, "delta_24")
    c5 = np.polynomial.polynomial.polyfit(psi / 360, delta, 5) / 360.0 ** np.arange(6)
    coef = np.concatenate([[0.0], c5[::-1]])
    y = np.polyval(coef, psi)
    L = psi + delta - y
    dk = L - psi
    total_error = float((dk ** 2).mean())
    std_dev = float(np.sqrt((delta ** 2).mean()))
    efficiency = 100 * np.sqrt(total_error) / std_dev
    mine = {"coef_24": coef, "y_24": y, "L_24": L, "dk_24": dk, "dk2_24": dk ** 2,
            "total_error_24": [total_error], "efficiency_24": [efficiency],
            "efficiency_printed_24": [std_dev / total_error],
            "residual_rms_24": [np.sqrt(total_error)], "residual_max_24": [np.abs(dk).max()],
            "reduction_24": [100 - efficiency]}
    return {**expected, **{k: [float(v) for v in values] for k, values in mine.items()}}


def _fill(member, expected: dict, schema: list, target: Path, order_5: bool = False) -> None:
    import openpyxl  # imported after workbook, which chooses its XML writer (workbook/__init__.py)

    wb = openpyxl.load_workbook(member.path)
    if order_5:
        expected = _order_5(wb, expected)
    for item in schema:
        ws = wb[item["sheet"]]
        for cell, value in zip(item["cells"], expected[item["name"]], strict=True):
            ws[cell] = value
    wb.save(target)


def _verify_untouched(paths: list[Path], key, workers: int | None) -> float:
    start = time.perf_counter()
    reports = verify_submissions(paths, key, quiet=True, workers=workers)
    elapsed = time.perf_counter() - start
    assert all(r.points == 0 and UNTOUCHED_FLAG in r.flags for r in reports), "not untouched"
    return elapsed


_CLASS_IN_A_PROCESS = """
import json, resource, sys, time
sys.path.insert(0, sys.argv[1])
from workbook.classwork.classroom import make_class
roster, template, out, workers = sys.argv[2:6]
start = time.perf_counter()
make_class(roster, template, out, seed=1, quiet=True, workers=int(workers) if workers else None)
seconds = time.perf_counter() - start
# This process's own peak from /proc (ru_maxrss would start from the peak of the process
# that started it), its workers' from their rusage.
status = open("/proc/self/status").read()
own = int(status.split("VmHWM:")[1].split()[0])
peak = max(own, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss) / 1024
print(json.dumps([seconds, peak]))
"""


def _class_in_a_process(tmp: Path, m: int, workers: int | None, folder: str) -> tuple:
    """``make_class`` for ``m`` students in a fresh process: (seconds, the peak memory of
    that process or of any of its workers, MB), which no earlier work of this one inflates."""
    import json
    import subprocess

    roster = write_roster(tmp / f"roster-{folder}.csv", m)
    run = subprocess.run([sys.executable, "-c", _CLASS_IN_A_PROCESS, str(ROOT), str(roster),
                          str(TEMPLATE), str(tmp / folder), str(workers or "")],
                         check=True, capture_output=True, text=True)
    return tuple(json.loads(run.stdout.strip().splitlines()[-1]))


def _scale(tmp: Path, m: int, n: int, small, small_key, workers: int | None) -> tuple:
    """A class of ``m`` generated and its untouched exercises verified, beside the
    untouched exercises of the class of ``n`` (``small``) verified the same way:
    (generation s, its peak MB, the class of n's peak MB generated the same way,
    verification of m s, verification of n s, the key's MB held and at its peak)."""
    _, peak_small = _class_in_a_process(tmp, n, workers, "class-small")
    t_generate, peak = _class_in_a_process(tmp, m, workers, "class-large")
    large = tmp / "class-large"
    small_paths = [member.path for member in small.members]
    t_small = _verify_untouched(small_paths, small_key, workers)
    tracemalloc.start()
    large_key = load_key(large / "manifest.json")
    held, key_peak = (size / 2**20 for size in tracemalloc.get_traced_memory())
    tracemalloc.stop()
    large_paths = sorted(p for p in large.glob("*.xlsx") if p.name != "answer-key.xlsx")
    t_large = _verify_untouched(large_paths, large_key, workers)
    t_small = min(t_small, _verify_untouched(small_paths, small_key, workers))
    return t_generate, peak, peak_small, t_large, t_small, held, key_peak


def _print_scale(m: int, n: int, t_generate: float, peak: float, peak_small: float,
                 t_verify: float, t_verify_small: float, key_held: float, key_peak: float,
                 t_class_small: float) -> None:
    target = m / n

    def verdict(ratio: float) -> str:
        return "OK" if ratio <= target * (1 + SCALE_TOLERANCE) else "OVER"

    generate, verify = t_generate / t_class_small, t_verify / t_verify_small
    print(f"class of {m}: generate {t_generate:6.2f} s = {generate:.2f}× the class of {n} "
          f"(target ≤ {target:.0f}× ± {SCALE_TOLERANCE:.0%}: {verdict(generate)})   "
          f"peak memory {peak:.0f} MB (the class of {n}, in a process of its own: "
          f"{peak_small:.0f} MB)")
    print(f"  verify its {m} untouched exercises {t_verify:6.2f} s = {verify:.2f}× the "
          f"{n} of the first class ({t_verify_small:.2f} s): {verdict(verify)}")
    print(f"  its key loaded (load_key): {key_held:.0f} MB held, {key_peak:.0f} MB at the peak")


def main(argv: list[str] | None = None) -> int:
    import openpyxl

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--students", type=int, default=300)
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--large", type=int, default=0,
                        help="also a class of this many, generated and verified untouched")
    args = parser.parse_args(argv)
    n = args.students
    import json

    with tempfile.TemporaryDirectory(prefix="bench-class-") as scratch:
        tmp = Path(scratch)
        roster = write_roster(tmp / "roster.csv", n)
        start = time.perf_counter()
        result = make_class(roster, TEMPLATE, tmp / "class", seed=1, quiet=True,
                            workers=args.workers)
        t_class = time.perf_counter() - start
        peak = peak_mb()
        bare_dir = tmp / "bare"
        bare_dir.mkdir()
        t_bare_write = bare_write(result.members[0].path, bare_dir, n)
        # again, alternately, the faster of each: the machine's load changes between runs
        start = time.perf_counter()
        make_class(roster, TEMPLATE, tmp / "class-2", seed=1, quiet=True, workers=args.workers)
        t_class = min(t_class, time.perf_counter() - start)
        shutil.rmtree(tmp / "class-2")
        t_bare_write = min(t_bare_write, bare_write(result.members[0].path, bare_dir, n))

        manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
        schema = manifest["answers"]
        subs = tmp / "submissions"
        subs.mkdir()
        start = time.perf_counter()
        paths = []
        for i, (member, student) in enumerate(zip(result.members, manifest["students"],
                                                  strict=True)):
            target = subs / member.path.name
            _fill(member, student["expected"], schema, target, order_5=i % 3 == 1)
            paths.append(target)
        t_fill = time.perf_counter() - start

        key = load_key(result.manifest)
        import workbook.classwork.verify as verify_module

        # alternately without and with follow-through, the faster of two runs of each:
        # the machine's load changes between runs
        t_plain = t_verify = float("inf")
        for _ in range(2):
            verify_module.FOLLOW_THROUGH = False
            start = time.perf_counter()
            plain = verify_submissions(paths, key, quiet=True)
            t_plain = min(t_plain, time.perf_counter() - start)
            verify_module.FOLLOW_THROUGH = True
            start = time.perf_counter()
            reports = verify_submissions(paths, key, quiet=True)
            t_verify = min(t_verify, time.perf_counter() - start)
        # the same, in this one process, by its CPU time: what the other processes on a
        # shared machine change least; alternately too, the least of three runs of each
        cpu = {False: float("inf"), True: float("inf")}
        for _ in range(3):
            for flag in (False, True):
                verify_module.FOLLOW_THROUGH = flag
                start = time.process_time()
                verify_submissions(paths, key, quiet=True, workers=1)
                cpu[flag] = min(cpu[flag], time.process_time() - start)
        carried = [r for i, r in enumerate(reports) if i % 3 == 1]
        full = sum(r.points == r.max_points and r.status == "checked"
                   for i, r in enumerate(reports) if i % 3 != 1)
        fair = sum(r.points == r.max_points - TRENDLINE_POINTS and r.count("consistent") > 30
                   for r in carried)
        unfair = sum(r.points for i, r in enumerate(plain) if i % 3 == 1) / max(len(carried), 1)

        start, cpu_start = time.perf_counter(), time.process_time()
        for p in paths:
            openpyxl.load_workbook(p, read_only=True, data_only=True).close()
        t_bare_read_only = time.perf_counter() - start
        cpu_read_only = time.process_time() - cpu_start
        start = time.perf_counter()
        for p in paths:
            openpyxl.load_workbook(p, data_only=True)
        t_bare_read = time.perf_counter() - start
        start = time.perf_counter()
        verify_submissions(paths, key, quiet=True, workers=1)
        t_verify_one = time.perf_counter() - start
        scale = _scale(tmp, args.large, n, result, key, args.workers) if args.large else None

    cells = sum(len(a["cells"]) for a in schema)
    ratio = t_class / t_bare_write
    print(f"class of {n} students on {os.cpu_count()} cores, {cells} answer cells each")
    print(f"generate (make_class)          {t_class:6.2f} s   target {TARGET_S:.0f} s   "
          f"{'OK' if t_class <= TARGET_S else 'OVER'}   peak memory {peak:.0f} MB")
    print(f"  bare openpyxl, same cells    {t_bare_write:6.2f} s   (one process; ratio "
          f"{ratio:.2f}, target {GENERATE_RATIO}: {'OK' if ratio <= GENERATE_RATIO else 'OVER'})")
    print(f"verify (verify_submissions)    {t_verify:6.2f} s   target {TARGET_S:.0f} s   "
          f"{'OK' if t_verify <= TARGET_S else 'OVER'}   ({full}/{n} full marks)")
    ratio = t_verify / t_bare_read_only
    print(f"  bare openpyxl load read-only {t_bare_read_only:6.2f} s   (ratio {ratio:.2f}, "
          f"target {VERIFY_RATIO}: {'OK' if ratio <= VERIFY_RATIO else 'OVER'})")
    print(f"  without follow-through       {t_plain:6.2f} s   follow-through ratio "
          f"{t_verify / t_plain:.2f}, target {FOLLOW_RATIO:.1f}   "
          f"{'OK' if t_verify <= FOLLOW_RATIO * t_plain else 'OVER'}")
    print(f"  CPU time, one process        {cpu[True]:6.2f} s   without {cpu[False]:.2f} s, "
          f"ratio {cpu[True] / cpu[False]:.2f}, target {FOLLOW_RATIO:.1f}   "
          f"{'OK' if cpu[True] <= FOLLOW_RATIO * cpu[False] else 'OVER'}")
    print(f"    per submission             {1000 * cpu[True] / n:6.2f} ms  without "
          f"{1000 * cpu[False] / n:.2f} ms; the read-only load {1000 * cpu_read_only / n:.2f} ms "
          f"(CPU ratio {cpu[True] / cpu_read_only:.2f})")
    print(f"  order-5 trendline in Swing 24: {fair}/{len(carried)} lose only the trendline "
          f"({100 - TRENDLINE_POINTS}/100); without follow-through {unfair:.2f}/100 on average")
    print(f"  bare openpyxl load data_only {t_bare_read:6.2f} s   (ratio "
          f"{t_verify / t_bare_read:.2f})")
    print(f"  verify in one process        {t_verify_one:6.2f} s   (ratio "
          f"{t_verify_one / t_bare_read_only:.2f} to the read-only load)")
    if scale is not None:
        _print_scale(args.large, n, *scale, t_class)
    print(f"(filling the submissions with openpyxl took {t_fill:.2f} s, not timed above)")
    return 0 if full == n - len(carried) and fair == len(carried) else 1


if __name__ == "__main__":
    sys.exit(main())
