"""``[Content_Types].xml`` is read by one expat pass; what it reads is what ElementTree
(through defusedxml, the independent reading here) reads from the root's children, and
whatever expat refuses or a DTD is left to defusedxml, which says why."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.workbook import hostile
from workbook import errors
from workbook.reading import untrusted
from workbook.reading.untrusted import _content_types, _content_types_defused

NS = "http://schemas.openxmlformats.org/package/2006/content-types"
SHEET = "application/vnd.openxmlformats-officedocument.spreadsheetml.sheet.main+xml"
BODY = (f'<Default Extension="xml" ContentType="application/xml"/>'
        f'<Override PartName="/xl/workbook.xml" ContentType="{SHEET}"/>'
        '<Override PartName="/xl/a.xml" ContentType="first"/>'
        '<Override PartName="/xl/a.xml" ContentType="second"/>')

DOCUMENTS = {
    "plain": f'<?xml version="1.0" encoding="UTF-8"?><Types xmlns="{NS}">{BODY}</Types>',
    "prefixed": f'<ct:Types xmlns:ct="{NS}">' + BODY.replace("<Default", "<ct:Default")
    .replace("<Override", "<ct:Override") + "</ct:Types>",
    "other_namespace": f'<Types xmlns="{NS}"><o:Override xmlns:o="urn:other" PartName="/x" '
    'ContentType="o"/>' + BODY + "</Types>",
    "nested": f'<Types xmlns="{NS}"><Group><Override PartName="/deep" ContentType="d"/>'
    '</Group>' + BODY + "</Types>",
    "namespaced_attribute": f'<Types xmlns="{NS}" xmlns:q="urn:q"><Override q:PartName="/q" '
    'ContentType="q"/><Default q:ContentType="qq"/>' + BODY + "</Types>",
    "comments_and_whitespace": f'<!-- c --><Types xmlns="{NS}">\n  <!-- <Override '
    'PartName="/c"/> -->\n  ' + BODY.replace("/>", "/>\n  ") + "</Types>\n",
    "entities": f'<Types xmlns="{NS}"><Override PartName="/a&amp;b.xml" '
    'ContentType="x&#47;y"/>' + BODY + "</Types>",
    "no_namespace": "<Types>" + BODY + "</Types>",
    "empty_root": f'<Types xmlns="{NS}"/>',
    "utf16": f'<?xml version="1.0" encoding="UTF-16"?><Types xmlns="{NS}">{BODY}</Types>',
}


@pytest.mark.parametrize("name", sorted(DOCUMENTS))
def test_content_types_read_as_elementtree_reads_them(name):
    text = DOCUMENTS[name]
    raw = text.encode("utf-16") if name == "utf16" else text.encode()
    assert _content_types(raw) == _content_types_defused(Path("x.xlsx"), raw)


def test_the_content_types_read_hold_what_the_document_says():
    types, defaults = _content_types(DOCUMENTS["plain"].encode())
    assert types == {"xl/workbook.xml": SHEET, "xl/a.xml": "first"}  # the first one counts
    assert defaults == {"application/xml"}


@pytest.mark.parametrize("raw", [b"", b"<Types>", b"<Types></Typo>", b"\xff<Types/>",
                                 b'<Types><Override PartName="1" PartName="2"/></Types>',
                                 b"<Types>&undefined;</Types>",
                                 b'<!DOCTYPE Types [<!ENTITY a "b">]><Types>&a;</Types>',
                                 b"<!DOCTYPE Types><Types/>"])
def test_what_expat_refuses_or_a_dtd_is_left_to_defusedxml(raw):
    assert _content_types(raw) is None


def test_a_dtd_in_the_content_types_is_named_by_defusedxml_without_the_byte_scan(
        tmp_path, monkeypatch):
    case = hostile.make_dtd_content_types(tmp_path)
    monkeypatch.setattr(untrusted, "_refuse_dtd", lambda *args: None)
    with pytest.raises(errors.XmlAttackError, match="EntitiesForbidden"):
        untrusted.check_untrusted_package(case, scan=False)


def test_malformed_content_types_are_refused_as_before(tmp_path):
    good = hostile.make_good_xlsx(tmp_path)
    case = hostile.rewrite_member(good, tmp_path / "bad.xlsx", "[Content_Types].xml",
                                  lambda xml: xml[:-5])
    with pytest.raises(errors.NotAnXlsxError, match=r"\[Content_Types\]\.xml is unreadable "
                                                    r"\(unclosed token: line 1"):
        untrusted.check_untrusted_package(case)


def test_content_types_remembered_are_those_read_and_the_callers_own():
    raw = DOCUMENTS["plain"].encode()
    first = untrusted._remembered_content_types(raw)
    first[0]["changed"] = "by a caller"
    assert untrusted._remembered_content_types(raw) == _content_types(raw)
    assert untrusted._remembered_content_types(b"<Types>") is None
