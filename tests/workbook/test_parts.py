"""Repairs of openpyxl's chart and drawing parts (workbook.writing.parts).

The expected texts are written out by hand from the OOXML schema's shape (ISO/IEC
29500-4:2016, CT_Trendline: the name is the first child element) and from the XML
namespaces recommendation (a declaration on the root covers every descendant).
"""

from __future__ import annotations

from workbook.writing.parts import fix_chart_part, hoist_namespaces


def test_a_trendline_name_becomes_its_first_child_element():
    xml = (b'<c:chartSpace xmlns:c="urn:c"><c:trendline name="fit &amp; a">'
           b'<c:trendlineType val="poly"/></c:trendline><trendline name="">'
           b'<a:trendline name="x"></a:trendline></c:chartSpace>')
    assert fix_chart_part(xml) == (
        b'<c:chartSpace xmlns:c="urn:c"><c:trendline><c:name>fit &amp; a</c:name>'
        b'<c:trendlineType val="poly"/></c:trendline><trendline><name></name>'
        b'<a:trendline><a:name>x</a:name></a:trendline></c:chartSpace>')


def test_a_chart_without_a_named_trendline_only_gets_its_namespaces_hoisted():
    xml = (b'<c:chartSpace xmlns:c="urn:c"><c:v>trendline name=</c:v>'
           b'<c:spPr><a:ln xmlns:a="urn:a"/></c:spPr><c:trendline/></c:chartSpace>')
    assert fix_chart_part(xml) == (
        b'<c:chartSpace xmlns:c="urn:c" xmlns:a="urn:a"><c:v>trendline name=</c:v>'
        b'<c:spPr><a:ln/></c:spPr><c:trendline/></c:chartSpace>')


def test_namespaces_are_hoisted_to_the_root_unless_a_prefix_means_two():
    xml = (b'<?xml version="1.0"?><root><a:x xmlns:a="urn:a"><r:y xmlns:r="urn:r" '
           b'r:id="1"/></a:x><a:z xmlns:a="urn:a"/></root>')
    assert hoist_namespaces(xml) == (b'<?xml version="1.0"?><root xmlns:a="urn:a" '
                                     b'xmlns:r="urn:r"><a:x><r:y r:id="1"/></a:x><a:z/></root>')
    clash = b'<root><a:x xmlns:a="urn:a"/><a:y xmlns:a="urn:other"/></root>'
    assert hoist_namespaces(clash) == clash
    assert hoist_namespaces(b"<root><x/></root>") == b"<root><x/></root>"


def test_text_beyond_ascii_is_kept_byte_for_byte():
    xml = ('<c:chartSpace xmlns:c="urn:c"><c:trendline name="Žluťoučký kůň — ψ">'
           '<c:tx xmlns:a="urn:á">Δψ</c:tx></c:trendline></c:chartSpace>').encode()
    assert fix_chart_part(xml).decode() == (
        '<c:chartSpace xmlns:c="urn:c" xmlns:a="urn:á"><c:trendline><c:name>Žluťoučký kůň — ψ'
        '</c:name><c:tx>Δψ</c:tx></c:trendline></c:chartSpace>')
