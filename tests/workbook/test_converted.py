""".ods and .xls hand-ins: converted by LibreOffice only when name and content agree, held to
the archive limits before LibreOffice reads them, and the .xlsx it writes checked like any."""

from __future__ import annotations

import shutil
import zipfile
from pathlib import Path

import pytest

from tests.workbook import hostile
from workbook.classwork.verify import verify_submission, verify_submissions
from workbook.errors import ArchiveLimitError
from workbook.reading import converted
from workbook.reading.converted import convert_to_xlsx, convertible_kind
from workbook.reading.untrusted import ZipLimits


def _ods(folder: Path, name: str = "calc.ods", payload: bytes = b"") -> Path:
    """An OpenDocument zip: its mimetype first and stored, then ``content.xml``."""
    path = folder / name
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        zf.writestr("mimetype", "application/vnd.oasis.opendocument.spreadsheet",
                    compress_type=zipfile.ZIP_STORED)
        zf.writestr("content.xml", payload or b"<office:document-content/>")
    return path


def test_without_libreoffice_an_ods_or_xls_is_refused_as_before(tmp_path, monkeypatch):
    monkeypatch.setattr(converted, "find_soffice", lambda: None)
    ods = _ods(tmp_path)
    xls = hostile.make_ole2_xls(tmp_path).rename(tmp_path / "old.xls")
    assert convertible_kind(ods) == "" and convertible_kind(xls) == ""
    report = verify_submission(ods)
    assert report.status == "error"
    assert "calc.ods: an OpenDocument spreadsheet" in report.error
    assert "save it as Excel 2007-365 (.xlsx)" in report.error
    report = verify_submission(xls)
    assert report.status == "error" and "Excel 97-2003 file (.xls)" in report.error


def test_only_a_file_whose_name_and_content_agree_is_converted(tmp_path, monkeypatch):
    monkeypatch.setattr(converted, "find_soffice", lambda: "soffice")
    assert convertible_kind(_ods(tmp_path)) == "ods"
    assert convertible_kind(hostile.make_ole2_xls(tmp_path).rename(tmp_path / "o.xls")) == "xls"
    # an .xlsx named .ods, an .ods named .xlsx, a text file named .xls: the .xlsx path
    assert convertible_kind(shutil.copy(hostile.make_good_xlsx(tmp_path), tmp_path / "g.ods")) == ""
    assert convertible_kind(hostile.make_ods_renamed(tmp_path)) == ""
    (tmp_path / "t.xls").write_text("id;name\n", encoding="utf-8")
    assert convertible_kind(tmp_path / "t.xls") == ""


def test_an_ods_zip_bomb_is_refused_before_libreoffice_reads_it(tmp_path, monkeypatch):
    def never(*_args, **_kwargs):
        raise AssertionError("LibreOffice was started on a file over the limits")

    monkeypatch.setattr(converted, "convert", never)
    # 20 MiB of zeros deflate about 1000-fold (ZipLimits.max_ratio is 200)
    bomb = _ods(tmp_path, "bomb.ods", b"\0" * (20 * 1024 * 1024))
    with pytest.raises(ArchiveLimitError, match=r"^bomb\.ods: .*zip bomb"):
        convert_to_xlsx(bomb, tmp_path / "scratch")
    with pytest.raises(ArchiveLimitError, match="refused unread"):
        convert_to_xlsx(_ods(tmp_path), tmp_path / "scratch", limits=ZipLimits(max_file_bytes=10))
    assert not (tmp_path / "scratch").exists()


def test_the_converted_file_goes_through_the_untrusted_checks(tmp_path, monkeypatch):
    # What LibreOffice writes is read like a student's .xlsx: a hostile one is refused.
    laughs = hostile.make_billion_laughs_xlsx(tmp_path)
    monkeypatch.setattr(converted, "find_soffice", lambda: "soffice")
    monkeypatch.setattr(converted, "convert", lambda *_a, **_k: laughs)
    report = verify_submission(_ods(tmp_path))
    assert report.status == "error" and report.read_from == ""
    assert report.error.startswith("calc.ods (converted from .ods): xl/worksheets/sheet1.xml "
                                   "declares a DTD or entities"), report.error
    assert "\n" not in report.error


@pytest.mark.libreoffice
def test_a_damaged_ods_is_one_line_and_the_batch_goes_on(libreoffice, tmp_path):
    broken = _ods(tmp_path, "101-broken.ods", b"<not xml")
    good = hostile.make_good_xlsx(tmp_path)
    reports = verify_submissions([broken, good], quiet=True)
    assert reports[0].status == "error" and reports[0].error.startswith("101-broken.ods: ")
    assert "\n" not in reports[0].error
    assert reports[1].path == str(good)
