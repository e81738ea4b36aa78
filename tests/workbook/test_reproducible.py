"""Reproducible workbooks: same content → same bytes; SOURCE_DATE_EPOCH honoured."""

from __future__ import annotations

import csv
import datetime as dt
import io
import re
import time
import zipfile
from pathlib import Path

import openpyxl
import pytest
from openpyxl.chart import Reference, ScatterChart, Series
from openpyxl.workbook.defined_name import DefinedName

from workbook.errors import OutputExistsError, SourceDateEpochError
from workbook.recalc import convert
from workbook.writing.reproducible import (
    DEFAULT_TIMESTAMP,
    reproducible_timestamp,
    save_workbook_reproducibly,
    workbook_bytes,
)

# `date -u -d @1700000000` (GNU coreutils) prints Tue Nov 14 22:13:20 UTC 2023.
EPOCH = "1700000000"
EPOCH_W3CDTF = "2023-11-14T22:13:20Z"
EPOCH_ZIP = (2023, 11, 14, 22, 13, 20)


def build() -> openpyxl.Workbook:
    """A small workbook with the features the real ones use: formulas, names, a chart."""
    wb = openpyxl.Workbook()
    ws = wb.active
    ws.title = "Swing"
    ws.append(["psi", "delta", "twice"])
    for i in range(5):
        ws.append([i * 90, (-1) ** i * 1.25, f"=B{i + 2}*2"])
    wb.defined_names["delta_4"] = DefinedName("delta_4", attr_text="Swing!$B$2:$B$6")
    chart = ScatterChart()
    chart.series.append(Series(Reference(ws, min_col=2, min_row=2, max_row=6),
                               Reference(ws, min_col=1, min_row=2, max_row=6)))
    ws.add_chart(chart, "E2")
    wb.properties.title = "Deviation"
    return wb


def core_xml(data: bytes) -> str:
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        return zf.read("docProps/core.xml").decode("utf-8")


def test_two_builds_are_byte_identical(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    plain_first = io.BytesIO()
    build().save(plain_first)
    first = save_workbook_reproducibly(build(), tmp_path / "a.xlsx")
    time.sleep(2.1)  # zip times have a 2 s resolution: make sure the clock moved on
    plain_second = io.BytesIO()
    build().save(plain_second)
    second = save_workbook_reproducibly(build(), tmp_path / "b.xlsx")
    # Plain openpyxl saves differ (the test could fail); ours do not.
    assert plain_first.getvalue() != plain_second.getvalue()
    assert first.read_bytes() == second.read_bytes()


def test_default_timestamp_is_the_thesis_date(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("SOURCE_DATE_EPOCH", raising=False)
    assert reproducible_timestamp() == dt.datetime(2008, 6, 6, tzinfo=dt.UTC) == DEFAULT_TIMESTAMP
    data = workbook_bytes(build())
    # openpyxl serialises with or without lxml: the namespace declarations move, not the date.
    assert re.search(r"<dcterms:created [^>]*>2008-06-06T00:00:00Z<", core_xml(data))
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        assert {info.date_time for info in zf.infolist()} == {(2008, 6, 6, 0, 0, 0)}
        assert {info.external_attr >> 16 for info in zf.infolist()} == {0o100644}


def test_source_date_epoch_sets_both_stamps(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", EPOCH)
    data = workbook_bytes(build())
    assert core_xml(data).count(EPOCH_W3CDTF) == 2  # created and modified
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        assert {info.date_time for info in zf.infolist()} == {EPOCH_ZIP}
    monkeypatch.delenv("SOURCE_DATE_EPOCH")
    assert workbook_bytes(build()) != data


def test_dates_before_1980_are_clamped_in_the_zip_only(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "0")
    data = workbook_bytes(build())
    assert "1970-01-01T00:00:00Z" in core_xml(data)
    with zipfile.ZipFile(io.BytesIO(data)) as zf:
        assert {info.date_time for info in zf.infolist()} == {(1980, 1, 1, 0, 0, 0)}


@pytest.mark.parametrize("bad", ["abc", "-5", "1.5", "99999999999999999999"])
def test_a_malformed_source_date_epoch_is_refused(bad: str) -> None:
    with pytest.raises(SourceDateEpochError, match="SOURCE_DATE_EPOCH"):
        reproducible_timestamp({"SOURCE_DATE_EPOCH": bad})


def test_the_file_still_opens_in_openpyxl(tmp_path: Path) -> None:
    path = save_workbook_reproducibly(build(), tmp_path / "w.xlsx",
                                      timestamp=dt.datetime(2020, 2, 2, tzinfo=dt.UTC))
    wb = openpyxl.load_workbook(path)
    assert wb["Swing"]["C3"].value == "=B3*2"
    assert wb.defined_names["delta_4"].attr_text == "Swing!$B$2:$B$6"
    assert wb.properties.created == dt.datetime(2020, 2, 2)
    assert wb.properties.title == "Deviation"
    with zipfile.ZipFile(path) as zf:
        assert zf.testzip() is None


def test_an_existing_file_is_not_overwritten(tmp_path: Path) -> None:
    path = tmp_path / "w.xlsx"
    path.write_bytes(b"keep")
    with pytest.raises(OutputExistsError):
        save_workbook_reproducibly(build(), path)
    assert path.read_bytes() == b"keep"
    save_workbook_reproducibly(build(), path, force=True)
    assert path.read_bytes()[:2] == b"PK"


@pytest.mark.libreoffice
def test_libreoffice_reads_and_recalculates_it(tmp_path: Path, libreoffice: None) -> None:
    path = save_workbook_reproducibly(build(), tmp_path / "w.xlsx")
    with open(convert(path, "csv", tmp_path / "csv"), newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    # Second engine: LibreOffice evaluates =B*2 on the values written by build().
    assert rows[0] == ["psi", "delta", "twice"]
    assert [float(r[2]) for r in rows[1:6]] == [2.5, -2.5, 2.5, -2.5, 2.5]


def test_worksheets_are_serialised_in_memory_as_openpyxl_would_write_them(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # openpyxl itself writes each worksheet to a scratch file in the temporary folder,
    # which a killed process leaves behind; workbook_bytes must write none, and every
    # part must be byte for byte what openpyxl's own file-based writer produces.
    import tempfile

    from openpyxl.writer.excel import ExcelWriter

    from workbook.writing import reproducible

    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    stamp = dt.datetime(2010, 1, 2, tzinfo=dt.UTC)
    ours = workbook_bytes(build(), timestamp=stamp)
    assert list(scratch.iterdir()) == []
    wb = build()
    wb.properties.created = wb.properties.modified = stamp.replace(tzinfo=None)
    out = io.BytesIO()
    ExcelWriter(wb, reproducible._FixedTimeZip(out, reproducible._zip_date_time(stamp))).save()
    with zipfile.ZipFile(io.BytesIO(ours)) as a, zipfile.ZipFile(out) as b:
        assert a.namelist() == b.namelist()
        for name in a.namelist():
            assert a.read(name) == b.read(name), name


def test_a_write_only_sheet_streams_into_memory_not_into_the_temporary_folder(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    # The class's answer key is written row by row in openpyxl's write-only mode; its
    # rows (expected values) must never sit in a scratch file a killed run leaves behind.
    import tempfile

    from workbook.writing.reproducible import in_memory_rows

    scratch = tmp_path / "tmp"
    scratch.mkdir()
    monkeypatch.setattr(tempfile, "tempdir", str(scratch))
    wb = openpyxl.Workbook(write_only=True)
    ws = wb.create_sheet("Answer key")
    in_memory_rows(ws)
    for i in range(100):
        ws.append([i, f"student {i}", 0.5 * i])
    data = workbook_bytes(wb)
    assert list(scratch.iterdir()) == []
    back = openpyxl.load_workbook(io.BytesIO(data))["Answer key"]
    assert back.max_row == 100 and back["C100"].value == 49.5
