"""Rewrite the golden files of tests/golden/ (``python tools/golden.py``, ``make golden``).

A golden file is a part of a generated workbook in a form a person can review: the XML
of ``xl/workbook.xml`` (sheets, defined names), of the chart and drawing parts and of
``docProps/core.xml`` (the fixed timestamps), each normalised — attributes sorted,
whitespace between elements dropped, one element per line — and, as JSON with one
entry per line, the ledger of the thesis workbook, and the manifest of the class.  Two
cases: the thesis workbook in English, and the exercise of one student of the class
template (fixed roster, class seed and language).

``tests/test_golden.py`` rebuilds both and fails on any difference with a unified diff
of the first differing file, so an openpyxl upgrade or an edited formula or chart is
seen and reviewed, even where LibreOffice is absent.  After an intended change, run
``make golden`` and commit the rewritten files with the change.

With ``--check`` nothing is written; the exit status is 1 and the first difference is
printed when a golden file is stale.
"""

from __future__ import annotations

import contextlib
import difflib
import fnmatch
import io
import json
import os
import sys
import tempfile
import zipfile
from collections.abc import Callable, Iterator
from pathlib import Path
from xml.dom import minidom

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from compass.variants import load_template  # noqa: E402
from workbook.classwork.classroom import make_class  # noqa: E402
from workbook.templates import DEFAULT_CLASS, DEFAULT_SCENARIO, shipped_path  # noqa: E402
from workbook.writing.build import build_workbook  # noqa: E402
from workbook.writing.ledger import ENGINE_ABS_TOL  # noqa: E402
from workbook.writing.reproducible import DEFAULT_TIMESTAMP, workbook_bytes  # noqa: E402

GOLDEN = ROOT / "tests" / "golden"
PARTS = ("xl/workbook.xml", "xl/charts/*.xml", "xl/drawings/*.xml", "docProps/core.xml")
"""The parts of a workbook kept as golden files (glob patterns on the zip's member names)."""

SIGNIFICANT_DIGITS = 10
"""Digits of a number kept in the JSON files: what the engine check's 1e-9 relative
agreement can see, and few enough that a last-bit difference between two machines'
floating point does not show as a change."""

EXERCISE_ROSTER = "id,name\ns01,Jana Nováková\n"
EXERCISE_SEED = 2026


def _normalise(element: minidom.Element) -> None:
    for child in list(element.childNodes):
        if child.nodeType == child.TEXT_NODE and not child.data.strip():
            element.removeChild(child)
        elif child.nodeType == child.ELEMENT_NODE:
            _normalise(child)
    attributes = sorted(element.attributes.items())
    for name, _ in attributes:
        element.removeAttribute(name)
    for name, value in attributes:
        element.setAttribute(name, value)


def normalised_xml(data: bytes) -> str:
    """``data`` with every element's attributes (namespace declarations included) sorted
    by name, whitespace-only text dropped, one element per line indented by two spaces;
    prefixes, texts and values as written."""
    document = minidom.parseString(data)
    _normalise(document.documentElement)
    return document.documentElement.toprettyxml(indent="  ")


def _number(value):
    """Round floats to `SIGNIFICANT_DIGITS`; below the ledger's zero (ENGINE_ABS_TOL), 0."""
    if isinstance(value, float):
        return 0.0 if abs(value) < ENGINE_ABS_TOL else float(f"{value:.{SIGNIFICANT_DIGITS}g}")
    if isinstance(value, list):
        return [_number(item) for item in value]
    if isinstance(value, dict):
        return {key: _number(item) for key, item in value.items()}
    return value


def json_lines(items: list) -> str:
    """A JSON array with one item per line, so a changed entry is one changed line."""
    body = ",\n".join(json.dumps(_number(item), ensure_ascii=False) for item in items)
    return f"[\n{body}\n]\n"


def workbook_parts(data: bytes) -> dict[str, str]:
    """The golden parts of an .xlsx, member name → normalised XML."""
    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        names = [n for n in archive.namelist() if any(fnmatch.fnmatch(n, p) for p in PARTS)]
        return {name: normalised_xml(archive.read(name)) for name in sorted(names)}


def thesis_workbook() -> dict[str, str]:
    """The thesis workbook as `compass-workbook build` writes it, in English."""
    built = build_workbook(load_template(shipped_path(DEFAULT_SCENARIO)), lang="en")
    files = workbook_parts(workbook_bytes(built.workbook, timestamp=DEFAULT_TIMESTAMP,
                                          cached=built.cached))
    files["ledger.json"] = json_lines([vars(entry) for entry in built.ledger])
    return files


@contextlib.contextmanager
def _default_timestamp() -> Iterator[None]:
    """Without SOURCE_DATE_EPOCH, so that the class is stamped with DEFAULT_TIMESTAMP."""
    saved = os.environ.pop("SOURCE_DATE_EPOCH", None)
    try:
        yield
    finally:
        if saved is not None:
            os.environ["SOURCE_DATE_EPOCH"] = saved


def class_exercise() -> dict[str, str]:
    """One student's exercise as `compass-workbook class` writes it, and the manifest."""
    with tempfile.TemporaryDirectory() as scratch, _default_timestamp():
        folder = Path(scratch)
        roster = folder / "roster.csv"
        roster.write_text(EXERCISE_ROSTER, encoding="utf-8")
        result = make_class(roster, shipped_path(DEFAULT_CLASS), folder / "class",
                            seed=EXERCISE_SEED, quiet=True, workers=1)
        files = workbook_parts(result.members[0].path.read_bytes())
        manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
    # What depends on the machine or the release, not on the class: kept out.
    manifest["tool_version"] = "(version)"
    manifest["template"]["path"] = DEFAULT_CLASS
    manifest["roster"]["path"] = roster.name
    for student in manifest["students"]:
        student["sha256"] = "(SHA-256 of the exercise: depends on the zlib that compressed it)"
    files["manifest.json"] = json.dumps(_number(manifest), ensure_ascii=False, indent=1) + "\n"
    return files


CASES: dict[str, Callable[[], dict[str, str]]] = {
    "thesis-2008-en": thesis_workbook,
    "class-exercise-s01": class_exercise,
}


def on_disk(case: str) -> dict[str, str]:
    folder = GOLDEN / case
    return {path.relative_to(folder).as_posix(): path.read_text(encoding="utf-8")
            for path in sorted(folder.rglob("*")) if path.is_file()}


def first_difference(case: str, made: dict[str, str], kept: dict[str, str]) -> str | None:
    """A readable account of the first file that differs, or None when all agree."""
    for name in sorted(made.keys() | kept.keys()):
        where = f"tests/golden/{case}/{name}"
        if name not in kept:
            return f"{where}: made but not in tests/golden/"
        if name not in made:
            return f"{where}: in tests/golden/ but no longer made"
        if made[name] != kept[name]:
            diff = difflib.unified_diff(kept[name].splitlines(), made[name].splitlines(),
                                        f"{where} (committed)", f"{where} (built now)",
                                        lineterm="", n=2)
            lines = list(diff)
            shown = "\n".join(lines[:80]) + (f"\n… {len(lines) - 80} more lines" if len(lines) > 80 else "")
            return f"{where} differs:\n{shown}"
    return None


def write(case: str, files: dict[str, str]) -> None:
    folder = GOLDEN / case
    for stale in set(on_disk(case)) - set(files):
        (folder / stale).unlink()
    for name, text in files.items():
        target = folder / name
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(text, encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    status = 0
    for case, make in CASES.items():
        files = make()
        if "--check" in args:
            difference = first_difference(case, files, on_disk(case))
            if difference:
                print(f"{difference}\nrun `make golden` and review the diff", file=sys.stderr)
                status = 1
        else:
            write(case, files)
            print(f"wrote tests/golden/{case}/ ({len(files)} files)")
    return status


if __name__ == "__main__":
    raise SystemExit(main())
