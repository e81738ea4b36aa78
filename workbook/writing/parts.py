"""Repairs to XML parts openpyxl writes, for the OOXML schema and for other readers.

* openpyxl models a chart's trendline name as an attribute, ``<c:trendline name="…">``;
  the schema (ISO/IEC 29500-4:2016, CT_Trendline) has it as the first child element,
  ``<c:trendline><c:name>…</c:name>``.  `fix_chart_part` moves it there.
* openpyxl declares the DrawingML namespaces (``xmlns:a``, ``xmlns:c``, ``xmlns:r``) on
  each element that uses them, deep inside the drawing and chart parts.  That is valid
  XML, but Gnumeric's reader only knows prefixes declared on the root element and drops
  every chart ("Unexpected element 'a:graphic'").  `hoist_namespaces` declares them
  once, on the root; the documents are the same XML.

The other chart errors openpyxl would write are avoided where the chart is made
(`workbook.writing.sheets.charts`).
"""

from __future__ import annotations

import re

__all__ = ["CHART_PART", "DRAWING_PART", "fix_chart_part", "fix_drawing_part",
           "hoist_namespaces"]

CHART_PART = re.compile(r"xl/charts/chart[0-9]+\.xml")
"""The zip member name of a chart part."""

DRAWING_PART = re.compile(r"xl/drawings/drawing[0-9]+\.xml")
"""The zip member name of a drawing part (the anchors of a sheet's charts)."""

_NAMED_TRENDLINE = re.compile(rb'<((?:[A-Za-z0-9_]+:)?)trendline name="([^"]*)">')
_PREFIX_DECLARATION = re.compile(rb' xmlns:([A-Za-z0-9_]+)="([^"]*)"')
_ROOT_NAME = re.compile(rb"<(?![?!])[^\s>/]+")
"""The parts are UTF-8 bytes; every byte these patterns name is ASCII, which no byte of a
longer UTF-8 sequence is."""


def hoist_namespaces(xml: bytes) -> bytes:
    """``xml`` with every prefixed namespace declaration moved to the root element.

    Left as it is when one prefix stands for two namespaces (hoisting would change it).
    """
    pieces = _PREFIX_DECLARATION.split(xml)  # text, prefix, URI, text, prefix, URI, …, text
    declared: dict[bytes, bytes] = {}
    for prefix, uri in zip(pieces[1::3], pieces[2::3], strict=True):
        if declared.setdefault(prefix, uri) != uri:
            return xml
    if not declared:
        return xml
    body = b"".join(pieces[::3])
    root = _ROOT_NAME.search(body)
    if root is None:
        return xml
    declarations = b"".join(b' xmlns:%s="%s"' % item for item in declared.items())
    return body[:root.end()] + declarations + body[root.end():]


def _named(found: re.Match) -> bytes:
    prefix, name = found.groups()
    return b"<%strendline><%sname>%s</%sname>" % (prefix, prefix, name, prefix)


def fix_chart_part(xml: bytes) -> bytes:
    """The chart part ``xml`` with each trendline's name as the schema's element and its
    namespaces declared on the root."""
    if b'trendline name="' in xml:  # the search below tries every "<": slow, so only then
        xml = _NAMED_TRENDLINE.sub(_named, xml)
    return hoist_namespaces(xml)


def fix_drawing_part(xml: bytes) -> bytes:
    """The drawing part ``xml`` with its namespaces declared on the root."""
    return hoist_namespaces(xml)
