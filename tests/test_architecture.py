"""docs/architecture.md tells the tree as it is, and the workbook layer's sub-packages form layers.

Every module of compass/ and workbook/ is a row of the table under its package's heading in
docs/architecture.md, and every row names a module that exists there (``sheets/*`` and
``commands/*`` stand for a sub-package's modules).  The imports (read with ``ast``) go one
way: the shared modules at the top of workbook/ import no sub-package but ``commands``'s
callers; ``writing`` and ``reading`` import neither each other nor ``classwork``.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DOC = ROOT / "docs" / "architecture.md"
PACKAGES = ["compass", "workbook", "workbook/writing", "workbook/reading", "workbook/classwork"]
HEADING = re.compile(r"^#{2,3} `(?P<package>[\w/]+)/`", re.M)
ROW_NAMES = re.compile(r"`([\w/*]+)`")


def documented() -> dict[str, set[str]]:
    """The names in the first column of each package's table(s)."""
    text = DOC.read_text(encoding="utf-8")
    sections: dict[str, set[str]] = {}
    marks = list(HEADING.finditer(text))
    for mark, following in zip(marks, marks[1:] + [None], strict=True):
        body = text[mark.end(): following.start() if following else len(text)]
        names = sections.setdefault(mark["package"], set())
        for line in body.splitlines():
            if line.startswith("| `"):
                names.update(ROW_NAMES.findall(line.split("|")[1]))
    return sections


def present(package: str) -> set[str]:
    folder = ROOT / package
    names = {p.stem for p in folder.glob("*.py") if p.stem != "__init__"}
    for sub in folder.iterdir():
        if (sub / "__init__.py").exists() and f"{package}/{sub.name}" not in PACKAGES:
            names.add(f"{sub.name}/*")
    return names


@pytest.mark.parametrize("package", PACKAGES)
def test_every_module_has_its_row_and_every_row_its_module(package):
    rows = documented().get(package)
    assert rows is not None, f"docs/architecture.md has no section for {package}/"
    modules = present(package)
    assert modules - rows == set(), f"{package}/: not in docs/architecture.md"
    assert rows - modules == set(), f"{package}/: in docs/architecture.md but not in the tree"


def _sub_packages_imported(path: Path, source: str | None = None) -> set[str]:
    """The workbook sub-packages (``writing``, ``reading``, ``classwork``) a module imports."""
    parts = path.relative_to(ROOT).with_suffix("").parts
    package = list(parts[:-1])
    found = set()
    source = path.read_text(encoding="utf-8") if source is None else source
    for node in ast.walk(ast.parse(source)):
        if not isinstance(node, ast.ImportFrom):
            continue
        if node.level:
            base = package[: len(package) - node.level + 1]
            target = base + (node.module.split(".") if node.module else [])
            candidates = [target] if node.module else [target + [a.name] for a in node.names]
        else:
            candidates = [(node.module or "").split(".")]
        for target in candidates:
            if target[:1] == ["workbook"] and len(target) > 1:
                found.add(target[1])
    return found


LAYERS = {  # what each part of workbook/ may import of the sub-packages
    "writing": {"writing"},
    "reading": {"reading"},
    "classwork": {"classwork", "writing", "reading"},
    "shared": set(),
}
SHARED = {"errors", "atomic", "recalc", "templates", "parallel", "progress", "figures"}


def _layer(path: Path) -> str | None:
    parts = path.relative_to(ROOT / "workbook").parts
    if parts[0] in LAYERS:
        return parts[0]
    return "shared" if path.stem in SHARED and len(parts) == 1 else None


def test_sub_packages_form_layers():
    wrong = []
    for path in sorted((ROOT / "workbook").rglob("*.py")):
        layer = _layer(path)
        if layer is None:
            continue
        imported = _sub_packages_imported(path) & {"writing", "reading", "classwork"}
        for name in sorted(imported - LAYERS[layer]):
            wrong.append(f"{path.relative_to(ROOT)} ({layer}) imports workbook.{name}")
    assert wrong == []


@pytest.mark.parametrize("source, expected", [
    ("from ..classwork.grading import grade_value\n", {"classwork"}),
    ("from .. import classwork\n", {"classwork"}),
    ("from workbook.reading.untrusted import one_line\n", {"reading"}),
    ("from .ledger import Ledger\n", {"writing"}),
])
def test_the_layer_check_sees_each_kind_of_import(source, expected):
    """The import reader finds an import into a sub-package in each spelling (so the check can fail)."""
    module = ROOT / "workbook" / "writing" / "probe.py"
    assert _sub_packages_imported(module, source) == expected
