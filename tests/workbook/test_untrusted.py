"""Hostile and broken submissions: each is refused with its exact error class, one line."""

from __future__ import annotations

import struct
import zipfile
from pathlib import Path

import openpyxl
import openpyxl.xml
import pytest

from tests.workbook import hostile
from workbook import errors
from workbook.reading import untrusted
from workbook.reading.untrusted import ZipLimits, iter_open, open_untrusted_workbook

# The good workbook's A1, written by hostile.make_good_xlsx.
GOOD_VALUE = 42.0


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """Every hostile file generated once (the 300 MiB bomb takes a second to write)."""
    folder = tmp_path_factory.mktemp("hostile")
    return {name: make(folder) for name, (make, _cls) in hostile.CASES.items()}


def _assert_one_line_naming(exc: errors.SubmissionError, path: Path) -> None:
    message = str(exc)
    assert "\n" not in message and "\r" not in message
    assert message.startswith(f"{path}: ")
    assert "; " in message  # fault; what to do
    assert exc.path == path


@pytest.mark.parametrize("name", sorted(hostile.CASES))
def test_each_hostile_file_gives_its_exact_error(corpus: dict[str, Path], name: str) -> None:
    expected = hostile.CASES[name][1]
    path = corpus[name]
    with pytest.raises(errors.SubmissionError) as info:
        open_untrusted_workbook(path)
    assert type(info.value) is expected, str(info.value)
    _assert_one_line_naming(info.value, path)


def test_a_good_workbook_opens_with_values_and_names(tmp_path: Path) -> None:
    wb = open_untrusted_workbook(hostile.make_good_xlsx(tmp_path))
    assert wb["Data"]["A1"].value == GOOD_VALUE
    assert "answer" in wb.defined_names


def test_batch_carries_on_after_bad_files(corpus: dict[str, Path], tmp_path: Path) -> None:
    first = hostile.make_good_xlsx(tmp_path, "first.xlsx", 1.0)
    last = hostile.make_good_xlsx(tmp_path, "last.xlsx", 2.0)
    bad = [corpus[name] for name in sorted(corpus)]
    results = list(iter_open([first, *bad, last]))
    assert [path for path, _ in results] == [first, *bad, last]
    assert results[0][1]["Data"]["A1"].value == 1.0
    assert results[-1][1]["Data"]["A1"].value == 2.0
    for (path, outcome), name in zip(results[1:-1], sorted(corpus), strict=True):
        assert type(outcome) is hostile.CASES[name][1], (path, outcome)


@pytest.mark.parametrize("name", ["laughs", "xxe", "ctypes_dtd"])
def test_defusedxml_refuses_entities_even_without_the_byte_scan(
    corpus: dict[str, Path], name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    # Second layer: with the DTD pre-scan switched off, openpyxl's defusedxml parser
    # still refuses the entity declarations (defusedxml.EntitiesForbidden).
    monkeypatch.setattr(untrusted, "_refuse_dtd", lambda *args: None)
    with pytest.raises(errors.XmlAttackError, match="EntitiesForbidden"):
        open_untrusted_workbook(corpus[name])


def test_refuses_to_run_without_defusedxml(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    good = hostile.make_good_xlsx(tmp_path)
    monkeypatch.setattr(openpyxl.xml, "DEFUSEDXML", False)
    with pytest.raises(errors.UnsafeXmlParserError):
        open_untrusted_workbook(good)
    with pytest.raises(errors.UnsafeXmlParserError):
        list(iter_open([good]))


def test_bomb_is_refused_from_the_central_directory_before_inflating(
    corpus: dict[str, Path], monkeypatch: pytest.MonkeyPatch
) -> None:
    def must_not_inflate(*args: object) -> None:
        raise AssertionError("the bomb was inflated")

    monkeypatch.setattr(untrusted, "_scan_members", must_not_inflate)
    with pytest.raises(errors.ArchiveLimitError, match="inflates 1[0-9]{3}-fold"):
        open_untrusted_workbook(corpus["bomb"])


def test_total_size_limit_alone_refuses_the_bomb(corpus: dict[str, Path]) -> None:
    # hostile.make_zip_bomb writes 300 MiB of zeros plus a small xlsx skeleton.
    limits = ZipLimits(max_ratio=1e9)
    with pytest.raises(errors.ArchiveLimitError, match=r"inflates to 300 MiB \(limit 200 MiB\)"):
        open_untrusted_workbook(corpus["bomb"], limits=limits)


def test_limits_are_configurable(tmp_path: Path) -> None:
    good = hostile.make_good_xlsx(tmp_path)
    with zipfile.ZipFile(good) as zf:
        members = len(zf.infolist())
    open_untrusted_workbook(good, limits=ZipLimits(max_members=members))
    with pytest.raises(errors.ArchiveLimitError, match=f"has {members} members"):
        open_untrusted_workbook(good, limits=ZipLimits(max_members=members - 1))
    with pytest.raises(errors.ArchiveLimitError, match="larger than"):
        open_untrusted_workbook(good, limits=ZipLimits(max_file_bytes=100))


def test_a_central_directory_that_lies_about_the_size_is_caught_while_reading(
    tmp_path: Path,
) -> None:
    path = tmp_path / "liar.xlsx"
    declared = 1000
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as zf:
        hostile._xlsx_skeleton(zf)
        zf.writestr("xl/media/zeros.bin", bytes(20 * hostile.MiB))
    data = bytearray(path.read_bytes())
    # Central directory header (PKWARE APPNOTE 4.3.12): uncompressed size at offset 24.
    name = b"xl/media/zeros.bin"
    entry = data.find(b"PK\x01\x02")
    while data[entry + 46: entry + 46 + len(name)] != name:
        entry = data.find(b"PK\x01\x02", entry + 4)
    struct.pack_into("<I", data, entry + 24, declared)
    path.write_bytes(bytes(data))
    with pytest.raises(errors.CorruptArchiveError, match="zeros.bin"):
        open_untrusted_workbook(path)


def test_unreadable_paths(tmp_path: Path) -> None:
    with pytest.raises(errors.UnreadableFileError, match="no such file"):
        open_untrusted_workbook(tmp_path / "missing.xlsx")
    with pytest.raises(errors.UnreadableFileError, match="folder"):
        open_untrusted_workbook(tmp_path)


def test_a_file_name_with_a_newline_still_gives_one_line(tmp_path: Path) -> None:
    path = tmp_path / "evil\nname.xlsx"
    path.write_bytes(b"")
    with pytest.raises(errors.EmptyFileError) as info:
        open_untrusted_workbook(path)
    assert "\n" not in str(info.value)


def test_formulas_are_read_when_asked(tmp_path: Path) -> None:
    wb = openpyxl.Workbook()
    wb.active["A1"] = 2
    wb.active["A2"] = "=A1*3"
    path = tmp_path / "formula.xlsx"
    wb.save(path)
    assert open_untrusted_workbook(path, data_only=False).active["A2"].value == "=A1*3"
    # Written by a program, never calculated: no cached value to read.
    assert open_untrusted_workbook(path).active["A2"].value is None


def test_read_only_mode_is_checked_too(corpus: dict[str, Path]) -> None:
    with pytest.raises(errors.XmlAttackError):
        open_untrusted_workbook(corpus["laughs"], read_only=True)


def test_a_pdf_and_a_genuine_ods_are_named_for_what_they_are(tmp_path):
    # Students hand in the printout, or save in LibreOffice's own format.
    from workbook.errors import NotAZipError, OpenDocumentError
    from workbook.reading.untrusted import open_untrusted_workbook

    pdf = tmp_path / "ukol.pdf"
    pdf.write_bytes(b"%PDF-1.7\n%\xe2\xe3\xcf\xd3\n1 0 obj\n<<>>\nendobj\n")
    with pytest.raises(NotAZipError, match="a PDF document.*hand in the .xlsx"):
        open_untrusted_workbook(pdf)
    import zipfile

    ods = tmp_path / "ukol.ods"
    with zipfile.ZipFile(ods, "w") as z:
        z.writestr("mimetype", "application/vnd.oasis.opendocument.spreadsheet")
        z.writestr("content.xml", "<office:document-content/>")
    with pytest.raises(OpenDocumentError) as caught:
        open_untrusted_workbook(ods)
    assert "named like" not in str(caught.value) and "not an .xlsx" in str(caught.value)


_PROBE = """
import sys
{first}
from workbook.reading import untrusted
from workbook.errors import UnsafeXmlParserError, XmlAttackError
import openpyxl.xml
untrusted._refuse_dtd = lambda *args: None  # the byte scan off: openpyxl's parser alone
try:
    untrusted.open_untrusted_workbook(sys.argv[1])
except UnsafeXmlParserError:
    print("refused", openpyxl.xml.LXML)
except XmlAttackError as exc:
    print("entities forbidden" if "EntitiesForbidden" in str(exc) else "other", openpyxl.xml.LXML)
else:
    print("opened", openpyxl.xml.LXML)
"""


def _probe(path: Path, first: str) -> str:
    import os
    import subprocess
    import sys

    env = dict(os.environ, OPENPYXL_LXML="True")  # what openpyxl does when lxml is installed
    done = subprocess.run([sys.executable, "-c", _PROBE.format(first=first), str(path)],
                          capture_output=True, text=True, env=env, timeout=60, check=True)
    return done.stdout.strip()


def test_with_lxml_installed_untrusted_parts_still_go_through_defusedxml(tmp_path: Path) -> None:
    pytest.importorskip("lxml")
    # Entity declarations in xl/workbook.xml, a part openpyxl parses with `fromstring`
    # (lxml's, with lxml, where defusedxml's is not used; the sheets use defusedxml's
    # iterparse either way).
    good = hostile.make_good_xlsx(tmp_path, "_base.xlsx")
    laughs = hostile.rewrite_member(good, tmp_path / "laughs-in-workbook.xlsx", "xl/workbook.xml",
                                    hostile._inject_after_declaration(hostile._LAUGHS, ""))
    # The package sets openpyxl to the standard library whatever the environment says ...
    assert _probe(laughs, "") == "entities forbidden False"
    # ... a program that imported openpyxl first (through lxml) is refused, never served ...
    assert _probe(laughs, "import openpyxl") == "refused True"
    # ... and the control: through lxml, without that refusal, defusedxml is bypassed.
    bypass = "import openpyxl\nimport workbook.reading.untrusted as u\nu.require_defused_xml = lambda: None"
    assert _probe(laughs, bypass) == "opened True"
