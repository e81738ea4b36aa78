"""What the class benchmarks share: a roster of n students, bare openpyxl writing the
same cells as an exercise (the reference their targets are stated against), and the
peak memory of a run."""

from __future__ import annotations

import resource
import time
from pathlib import Path

__all__ = ["write_roster", "bare_write", "peak_mb"]


def write_roster(path: Path, n: int) -> Path:
    """A Czech roster of ``n`` students (ids 1000…) at ``path``."""
    lines = ["číslo;jméno"] + [f"{1000 + i};Student Nováček {i}" for i in range(n)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def bare_write(source: Path, out_dir: Path, n: int) -> float:
    """Bare openpyxl: the same cells' values (no styles, names, charts) into n workbooks;
    the seconds it took."""
    import openpyxl

    wb = openpyxl.load_workbook(source)
    sheets = [(ws.title, [(c.coordinate, c.value) for row in ws.iter_rows() for c in row
                          if c.value is not None]) for ws in wb.worksheets]
    start = time.perf_counter()
    for i in range(n):
        out = openpyxl.Workbook()
        out.remove(out.active)
        for title, cells in sheets:
            ws = out.create_sheet(title)
            for coordinate, value in cells:
                ws[coordinate] = value
        out.save(out_dir / f"bare-{i}.xlsx")
    return time.perf_counter() - start


def peak_mb() -> float:
    """The peak resident memory of this process or of any of its finished workers, MB."""
    own = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    children = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return max(own, children) / 1024  # kB on Linux
