"""File names from roster text: never outside the folder, reserved, empty or colliding."""

from __future__ import annotations

import os
import re
import tempfile
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from workbook.classwork.safe_paths import (
    FALLBACK_STEM,
    MAX_STEM_LENGTH,
    WINDOWS_RESERVED,
    path_inside,
    safe_stem,
    student_file_name,
    unique_paths,
)
from workbook.errors import UnsafePathError

SAFE = re.compile(r"[A-Za-z0-9_](?:[A-Za-z0-9_-]*[A-Za-z0-9_])?")

# Expected stems: Unicode NFKD decomposes Czech letters into base letter + combining mark
# (ř = r + U+030C, á = a + U+0301, ů = u + U+030A), and the marks are dropped.
EXAMPLES = [
    ("Jiří Nováček", "Jiri-Novacek"),
    ("Šťastná, Růžena", "Stastna-Ruzena"),
    ("../../etc/passwd", "etc-passwd"),
    ("C:\\Windows\\system32", "C-Windows-system32"),
    ("..", FALLBACK_STEM),
    ("", FALLBACK_STEM),
    ("   ", FALLBACK_STEM),
    ("张伟", FALLBACK_STEM),
    ("con", "con_"),
    ("LPT9", "LPT9_"),
    ("COM¹", "COM1_"),  # NFKD maps the superscript to "1": Windows reserves COM¹ too
    ("CONSOLE", "CONSOLE"),
    ("name.", "name"),
    ("a\x00b\nc", "a-b-c"),
    ("=HYPERLINK(\"x\")", "HYPERLINK-x"),
]


@pytest.mark.parametrize(("text", "stem"), EXAMPLES)
def test_safe_stem_examples(text: str, stem: str) -> None:
    assert safe_stem(text) == stem


def test_long_names_are_cut() -> None:
    assert safe_stem("x" * 500) == "x" * MAX_STEM_LENGTH
    assert len(safe_stem("ab-" * 100)) <= MAX_STEM_LENGTH


def test_student_file_name() -> None:
    assert student_file_name(17, "Eva Dvořáková") == "17-Eva-Dvorakova.xlsx"
    assert student_file_name("../1", "", suffix=".json") == "1.json"
    with pytest.raises(UnsafePathError):
        student_file_name(1, "x", suffix="/../../x")


def test_unique_paths_resolve_collisions_in_order(tmp_path: Path) -> None:
    names = [p.name for p in unique_paths(tmp_path, ["Novák", "Novak", "NOVAK", "novak-2", "con"])]
    assert names == ["Novak.xlsx", "Novak-2.xlsx", "NOVAK-3.xlsx", "novak-2-2.xlsx", "con_.xlsx"]


@pytest.mark.parametrize("name", ["../x", "/etc/passwd", "a/../../x", ".", "", "..\\x", "a\0b"])
def test_path_inside_refuses_escapes(tmp_path: Path, name: str) -> None:
    with pytest.raises(UnsafePathError):
        path_inside(tmp_path / "out", name)


def test_path_inside_refuses_a_symlink_that_leads_out(tmp_path: Path) -> None:
    out = tmp_path / "out"
    out.mkdir()
    (out / "link").symlink_to(tmp_path)
    with pytest.raises(UnsafePathError):
        path_inside(out, "link/secret.xlsx")
    assert path_inside(out, "ok.xlsx") == out / "ok.xlsx"


@settings(max_examples=300, deadline=None)
@given(st.text())
def test_safe_stem_properties(text: str) -> None:
    stem = safe_stem(text)
    assert SAFE.fullmatch(stem)
    assert 0 < len(stem) <= MAX_STEM_LENGTH
    assert stem.upper() not in WINDOWS_RESERVED
    assert safe_stem(stem) == stem


@settings(max_examples=150, deadline=None)
@given(st.lists(st.text(), max_size=12))
def test_arbitrary_names_stay_inside_and_never_collide(names: list[str]) -> None:
    with tempfile.TemporaryDirectory() as folder:
        out = Path(folder) / "class"
        out.mkdir()
        paths = unique_paths(out, names)
        assert len({p.name.casefold() for p in paths}) == len(names)
        for path in paths:
            assert path.resolve().parent == out.resolve()
            # Create every file for real: exclusive creation fails on any collision.
            with open(path, "x", encoding="utf-8") as handle:
                handle.write("x")
        assert sorted(os.listdir(out)) == sorted(p.name for p in paths)
        assert os.listdir(folder) == ["class"]


@settings(max_examples=200, deadline=None)
@given(st.text(), st.text())
def test_student_file_names_stay_inside(student_id: str, name: str) -> None:
    with tempfile.TemporaryDirectory() as folder:
        path = path_inside(folder, student_file_name(student_id, name))
        assert path.resolve().parent == Path(folder).resolve()
        assert path.suffix == ".xlsx" and path.stem.upper() not in WINDOWS_RESERVED
