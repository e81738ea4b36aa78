"""The streamed answer key against openpyxl's own writer, and what it keeps in memory.

The reference is the key as openpyxl's write-only writer makes it from the same rows
(header texts bold, roster text through `workbook.writing.textcells.write_text`, the panes frozen
at E4): `AnswerKey` must give the same bytes, for hostile roster text too.
"""

from __future__ import annotations

import random
import tempfile
import tracemalloc
from pathlib import Path
from types import SimpleNamespace

import openpyxl
import pytest

from workbook.classwork.answer_key import COLUMN_WIDTHS, FROZEN_AT, SHEET_TITLE, AnswerKey
from workbook.writing.reproducible import in_memory_rows, workbook_bytes
from workbook.writing.textcells import write_text

SCHEMA = [
    {"name": "K_24", "quantity": "heading", "sheet": "Swing 24", "indices": [0, 1, 2],
     "cells": ["C5", "C6", "C7"]},
    {"name": "total_error_24", "quantity": "error", "sheet": "Swing 24", "indices": [0],
     "cells": ["K40"]},
    {"name": "note", "quantity": "text", "sheet": "Results", "indices": [0], "cells": ["B2"]},
]
HOSTILE = ["Jiří Nováček", "=HYPERLINK(\"http://e\",\"x\")", "  padded  ", "a & <b> > c",
           "bell\x07", "-2", "+SUM(A1)", "@cmd", "tab\there", "line\r\nbreak", "#N/A", "😀",
           "\ufffe", "'quoted'", " ", "\"double\""]


def _member(i: int, name: str):
    return SimpleNamespace(student=SimpleNamespace(id=str(100 + i), name=name),
                           path=Path(f"{100 + i}-x.xlsx"),
                           variant=SimpleNamespace(variant_id=f"v{i:08x}"))


def _expected(rng: random.Random, i: int) -> dict:
    return {"K_24": [rng.uniform(-400, 400), float(i), -0.0],
            "total_error_24": [rng.choice([1e-300, 1e300, 2.5e-7, 123456789.125, 1 / 3])],
            "note": [HOSTILE[i % len(HOSTILE)]]}


def _openpyxl_key(rows) -> bytes:
    """The key as openpyxl's write-only writer serialises it (independent of AnswerKey)."""
    from openpyxl.cell import WriteOnlyCell
    from openpyxl.styles import Font

    wb = openpyxl.Workbook(write_only=True)
    ws = wb.create_sheet(SHEET_TITLE)
    ws.freeze_panes = FROZEN_AT
    for column, width in COLUMN_WIDTHS.items():
        ws.column_dimensions[column].width = width
    in_memory_rows(ws)

    def text(value, bold=False):
        cell = write_text(WriteOnlyCell(ws), value)
        if bold:
            cell.font = Font(bold=True)
        return cell

    heads = ["K_24[0]", "K_24[1]", "K_24[2]", "total_error_24", "note"]
    ws.append([text(h, True) for h in ("id", "name", "file", "variant_id", *heads)])
    ws.append([text("")] * 3 + [text("cell")] + [text(c) for c in (
        "Swing 24!C5", "Swing 24!C6", "Swing 24!C7", "Swing 24!K40", "Results!B2")])
    ws.append([text("")] * 3 + [text("quantity")] + [text(q) for q in (
        "heading", "heading", "heading", "error", "text")])
    for member, expected in rows:
        ws.append([text(member.student.id), text(member.student.name), text(member.path.name),
                   text(member.variant.variant_id), *expected["K_24"],
                   *expected["total_error_24"], text(expected["note"][0])])
    return workbook_bytes(wb)


def _rows(count: int):
    rng = random.Random(7)
    return [(_member(i, HOSTILE[i % len(HOSTILE)]), _expected(rng, i)) for i in range(count)]


@pytest.mark.parametrize("count", [0, 1, 40])
@pytest.mark.parametrize("streamed", [False, True])
def test_the_streamed_key_is_byte_for_byte_openpyxls(tmp_path, count, streamed):
    # In memory, or (given its destination) to an unnamed file named when saved.
    rows = _rows(count)
    path = tmp_path / "answer-key.xlsx"
    key = AnswerKey(SCHEMA, path) if streamed else AnswerKey(SCHEMA)
    for member, expected in rows:
        key.add(member, expected)
    assert key.save() == path if streamed else key.save(path) == path
    assert path.read_bytes() == _openpyxl_key(rows)


def test_the_key_reads_back_with_its_values_text_and_frozen_panes(tmp_path):
    rows = _rows(20)
    key = AnswerKey(SCHEMA)
    for member, expected in rows:
        key.add(member, expected)
    ws = openpyxl.load_workbook(key.save(tmp_path / "k.xlsx"))[SHEET_TITLE]
    assert ws.freeze_panes == "E4"
    assert {c: ws.column_dimensions[c].width for c in "ABCD"} == {"A": 10, "B": 26, "C": 30, "D": 18}
    assert [c.value for c in ws[1]][:5] == ["id", "name", "file", "variant_id", "K_24[0]"]
    assert ws["A1"].font.b and not ws["A4"].font.b
    for r, (member, expected) in enumerate(rows, 4):
        assert ws.cell(r, 1).value == member.student.id
        assert ws.cell(r, 2).data_type == "s"  # '=HYPERLINK(…)' stays text
        assert ws.cell(r, 5).value == pytest.approx(expected["K_24"][0], rel=1e-15)  # 16 digits
        assert ws.cell(r, 8).value == pytest.approx(expected["total_error_24"][0], rel=1e-15)
    assert ws["B5"].value == "=HYPERLINK(\"http://e\",\"x\")" and ws["B5"].quotePrefix


def test_nothing_reaches_the_disk_before_the_key_is_saved(tmp_path, monkeypatch):
    # kill -9 at any moment before save leaves neither a partial key nor a scratch file.
    scratch = tmp_path / "tmp"
    scratch.mkdir()
    out = tmp_path / "out"
    out.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    key = AnswerKey(SCHEMA)
    for member, expected in _rows(30):
        key.add(member, expected)
    assert list(scratch.iterdir()) == [] and list(out.iterdir()) == []
    key.save(out / "answer-key.xlsx")
    assert [p.name for p in out.iterdir()] == ["answer-key.xlsx"]
    assert list(scratch.iterdir()) == []
    discarded = AnswerKey(SCHEMA)
    discarded.add(*_rows(1)[0])
    discarded.discard()
    assert [p.name for p in out.iterdir()] == ["answer-key.xlsx"]
    streamed = AnswerKey(SCHEMA, out / "streamed.xlsx")
    for member, expected in _rows(30):
        streamed.add(member, expected)
    assert [p.name for p in out.iterdir()] == ["answer-key.xlsx"]
    assert list(scratch.iterdir()) == []
    streamed.discard()
    assert [p.name for p in out.iterdir()] == ["answer-key.xlsx"]


def test_a_row_costs_its_compressed_bytes_not_its_xml():
    # 533 answer cells a student, as the class exercise has: the XML of a row is about
    # 24 kB; held as deflated bytes (16 random digits a number) it is well under half.
    schema = [{"name": f"q{n}", "quantity": "x", "sheet": "S", "indices": list(range(13)),
               "cells": [f"A{i + 1}" for i in range(13)]} for n in range(41)]
    rng = random.Random(1)
    key = AnswerKey(schema)
    student = _member(0, "Student")
    rows = [{f"q{n}": [rng.uniform(-360, 360) for _ in range(13)] for n in range(41)}
            for _ in range(50)]
    key.add(student, rows[0])
    tracemalloc.start()
    before = tracemalloc.get_traced_memory()[0]
    for _ in range(8):
        for expected in rows:
            key.add(student, expected)
    grown = tracemalloc.get_traced_memory()[0] - before
    tracemalloc.stop()
    key.discard()
    assert grown / 400 < 10_000, f"{grown / 400:.0f} bytes a student"
