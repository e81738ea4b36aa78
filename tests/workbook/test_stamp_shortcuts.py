"""The stamp's shortcuts (workbook.writing.stamp) give openpyxl's own bytes or step aside.

A document properties part is written from the first exercise's bytes with the student's
texts; the reference is openpyxl's serialisation of the same properties.  A recorded
cell's look is one tuple compared whole; each way a cell can change apart from its value
must still send the student to the direct path.
"""

from __future__ import annotations

import pytest
from openpyxl.packaging.custom import IntProperty, StringProperty

from compass.variants import load_class_template
from workbook.writing import stamp
from workbook.writing.cached import cached_float_texts, cached_form
from workbook.writing.reproducible import clean_properties, stamp_properties

from .test_stamp import NAMES, TEMPLATE, _exercise


@pytest.fixture(scope="module")
def template():
    return load_class_template(TEMPLATE)


@pytest.fixture(scope="module")
def first(template):
    built = _exercise(template, 7, "100", "A", "en")
    return stamp.ExerciseStamp(built.workbook, built.cached,
                               _exercise(template, 7, "100", "A", "en", record=True).workbook)


def _properties(recording):
    stamp_properties(recording.properties)
    clean_properties(recording)
    return {name: stamp._property_items(recording, name) for name in (stamp._CORE, stamp._CUSTOM)}


def test_property_parts_are_written_from_the_first_exercise_bytes(template, first):
    assert first._templates.keys() == {stamp._CORE, stamp._CUSTOM}
    for number, name in enumerate([*NAMES, "x" * 40_000, "a\r\nb\rc", "  ", "]]>"], start=200):
        recording = _exercise(template, 7, str(number), name, "cs", record=True).workbook
        for part, items in _properties(recording).items():
            written = first._templates[part].written(items)
            assert written is not None, (part, name[:20])
            assert written == stamp._written_property_part(part, items), (part, name[:20])


def test_properties_that_differ_in_more_than_texts_are_written_by_openpyxl(template, first):
    def extra_property(recording):
        recording.custom_doc_props.append(IntProperty(name="extra", value=3))

    def renamed(recording):
        recording.custom_doc_props.props[0] = StringProperty(name="other", value="1")

    def described(recording):
        recording.properties.description = "a field the first leaves out"

    def emptied(recording):
        recording.properties.title = ""

    for change in (extra_property, renamed, described, emptied):
        recording = _exercise(template, 7, "101", "B", "en", record=True).workbook
        change(recording)
        parts = _properties(recording)
        assert any(first._templates[part].written(items) is None
                   for part, items in parts.items()), change.__name__
        documents = stamp._document_parts(recording, first._templates)
        for part, items in parts.items():
            assert documents[part] == stamp._written_property_part(part, items), change.__name__


def test_a_cell_whose_look_changes_is_not_stamped(template, first):
    def texts(ws):
        return [c for c in ws.cells.values() if type(c.value) is str and c.data_type == "s"]

    def quoted(cell):
        cell.quotePrefix = True

    def restyled(cell):
        cell.style = "Note"

    def retyped(cell):
        cell.data_type = "f"

    def restyled_whole(cell):
        cell._style = (cell.style, "0.00", cell.quotePrefix, ())

    same = _exercise(template, 7, "105", "F", "en", record=True)
    assert first.stamp(same.workbook, same.cached) is not None
    for change in (quoted, restyled, retyped, restyled_whole):
        other = _exercise(template, 7, "105", "F", "en", record=True)
        change(texts(other.workbook.worksheets[0])[0])
        assert first.stamp(other.workbook, other.cached) is None, change.__name__


def test_cached_floats_are_written_together_as_one_by_one():
    # The shortest text that reads back as the same double, but a whole number as Excel
    # writes it ("25", not "25.0") up to 1e15: cached_form one value at a time.
    values = [0.1, -0.0, 0.0, 25.0, -3.0, 1e15 - 1, 1e15, 1e16, 2.5e-300, 1 / 3, 123456.75, -1e-7]
    expected = [b"0.1", b"0", b"0", b"25", b"-3", b"999999999999999", b"1000000000000000.0",
                b"1e+16", b"2.5e-300", b"0.3333333333333333", b"123456.75", b"-1e-07"]
    assert cached_float_texts(values) == expected
    assert expected == [cached_form(v)[1].encode() for v in values]
    assert cached_float_texts([]) == []


def test_a_record_keeps_a_cells_other_attributes_and_refuses_unknown_ones():
    from openpyxl.styles import Alignment

    from workbook.writing import styles
    from workbook.writing.recording import CellRecord, RecordingWorkbook

    record = CellRecord(1.5, "n", styles.LABEL, "0.00")
    probe = RecordingWorkbook.style_probe(styles.LABEL, "0.00")  # a real cell in that look
    assert repr(record.alignment) == repr(probe.alignment) and record._extra() == ()
    plain = record.signature()
    record.alignment = Alignment(horizontal="center")
    assert record.alignment.horizontal == "center"
    assert record.signature()[:4] == plain[:4] and record.signature() != plain
    with pytest.raises(AttributeError):
        record.colour = "red"  # no attribute of a cell: not silently recorded


def test_pending_points_are_the_empty_point_cache_openpyxl_makes():
    from openpyxl.chart.data_source import NumData

    from workbook.writing.recording import PendingPoints

    for values in ([], [1.5, -0.0, 2.0], [1, 2.5]):
        pending = vars(PendingPoints(values)).copy()
        assert pending.pop("values") is values and isinstance(pending.pop("points"), bytes)
        assert pending == vars(NumData(formatCode="General", ptCount=len(values)))


def test_a_cell_whose_other_attributes_change_is_not_stamped(template, first):
    from openpyxl.styles import Alignment

    def aligned(ws):
        return [c for c in ws.cells.values() if c._extra()]

    same = _exercise(template, 7, "106", "G", "en", record=True)
    sheets = [ws for ws in same.workbook.worksheets if aligned(ws)]
    assert sheets, "the exercise has cells with an alignment of their own"
    other = _exercise(template, 7, "106", "G", "en", record=True)
    cell = aligned(other.workbook[sheets[0].title])[0]
    cell.alignment = Alignment(horizontal="right", vertical=cell.alignment.vertical)
    assert first.stamp(other.workbook, other.cached) is None
    assert first.stamp(same.workbook, same.cached) is not None
