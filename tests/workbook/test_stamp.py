"""Stamped exercises are the bytes the direct path writes (workbook.writing.stamp, workbook.writing.recording).

The independent source is openpyxl itself: every stamped file is compared byte for byte
with the same student's workbook built into an openpyxl Workbook and saved by
`workbook.writing.reproducible.workbook_bytes`.
"""

from __future__ import annotations

import dataclasses
import json
import zipfile
from pathlib import Path

import pytest

from compass.variants import draw_variant, load_class_template
from workbook.classwork.classroom import _AnswerLayout, answer_schema, expected_answers, make_class
from workbook.reading.submission import fingerprint_of
from workbook.writing.build import build_workbook
from workbook.writing.ledger import Ledger
from workbook.writing.reproducible import workbook_bytes
from workbook.writing.stamp import ExerciseStamp

ROOT = Path(__file__).resolve().parents[2]
TEMPLATE = ROOT / "templates" / "class-exercise.toml"
NAMES = ["Jiří Nováček", "Eva Dvořáková", "  leading and trailing  ", "Zoë <&> \"q\" 'a'",
         "Ž" * 400, "tab\there", "bell\x07\x1b", "123"]
DIRECT_NAMES = ["=HYPERLINK(\"x\")", "@sum", ""]
"""Names whose cell differs in more than its value (a quote prefix, no text at all): these
students are built the direct way."""


def _exercise(template, seed: int, sid: str, name: str, lang: str, *, record: bool = False):
    variant = draw_variant(template, seed, sid)
    identity = {"student_id": sid, "student_name": name, "variant_id": variant.variant_id,
                "class_seed": str(seed)}
    return build_workbook(variant.scenario, lang=lang, mode="exercise", identity=identity,
                          record=record)


@pytest.fixture(scope="module")
def template():
    return load_class_template(TEMPLATE)


@pytest.mark.parametrize("lang", ["en", "cs"])
def test_stamped_exercises_are_the_direct_bytes(template, lang):
    first = _exercise(template, 7, "100", "První Student", lang)
    stamp = ExerciseStamp(first.workbook, first.cached,
                          _exercise(template, 7, "100", "První Student", lang, record=True).workbook)
    assert stamp.usable, stamp.reason
    for number, name in enumerate(NAMES + DIRECT_NAMES, start=101):
        sid = str(number)
        built = _exercise(template, 7, sid, name, lang)
        direct = workbook_bytes(built.workbook, cached=built.cached)
        recorded = _exercise(template, 7, sid, name, lang, record=True)
        data = stamp.stamp(recorded.workbook, recorded.cached)
        if name in DIRECT_NAMES:
            assert data is None, f"{name!r} changes a style: it must be built directly"
        else:
            assert data == direct, f"student {sid} ({name[:20]!r}): stamped bytes differ"


def test_recording_keeps_the_ledger(template):
    direct = _exercise(template, 3, "5", "Eva", "en")
    recorded = _exercise(template, 3, "5", "Eva", "en", record=True)
    assert recorded.ledger.to_json() == direct.ledger.to_json()
    assert recorded.names == direct.names


def test_another_layout_is_not_stamped(template):
    first = _exercise(template, 7, "100", "A", "en")
    stamp = ExerciseStamp(first.workbook, first.cached,
                          _exercise(template, 7, "100", "A", "en", record=True).workbook)
    other = _exercise(template, 7, "101", "B", "en", record=True)
    other.workbook.worksheets[1].cell(row=900, column=3).value = 1.5  # a cell the first lacks
    assert stamp.stamp(other.workbook, other.cached) is None
    moved = _exercise(template, 7, "102", "C", "en", record=True)
    moved.workbook.worksheets[2].row_dimensions[3].height = 99  # a layout call the first lacks
    assert stamp.stamp(moved.workbook, moved.cached) is None
    english = _exercise(template, 7, "103", "D", "cs", record=True)
    assert stamp.stamp(english.workbook, english.cached) is None


def test_a_cell_that_differs_in_more_than_its_value_is_not_stamped(template):
    # The stamp compares the cells' looks in bulk: each way a cell can differ apart from
    # its value must still send the student to the direct path.
    first = _exercise(template, 7, "100", "A", "en")
    stamp = ExerciseStamp(first.workbook, first.cached,
                          _exercise(template, 7, "100", "A", "en", record=True).workbook)
    same = _exercise(template, 7, "104", "E", "en", record=True)
    assert stamp.stamp(same.workbook, same.cached) is not None

    def numbers(ws):
        return [c for c in ws.cells.values() if type(c.value) is float and c.data_type == "n"]

    def emptied(cell):
        cell.value = None  # the same look (type "n"), but an empty cell writes no <v>

    def restyled(cell):
        cell.number_format = "0.000000"

    def aligned(cell):
        cell.alignment = "centre"  # another attribute set on the cell

    for change in (emptied, restyled, aligned):
        other = _exercise(template, 7, "104", "E", "en", record=True)
        change(numbers(other.workbook.worksheets[1])[0])
        assert stamp.stamp(other.workbook, other.cached) is None, change.__name__


def test_a_first_exercise_that_cannot_be_reproduced_is_refused(template):
    recording = _exercise(template, 7, "100", "A", "en", record=True).workbook
    other = _exercise(template, 7, "100", "B", "en")
    stamp = ExerciseStamp(other.workbook, other.cached, recording)  # another student's
    assert not stamp.usable
    assert stamp.reason


def test_class_run_writes_the_direct_bytes(tmp_path, monkeypatch):
    roster = tmp_path / "roster.csv"
    roster.write_text("id;name\n" + "".join(f"{i};{n}\n" for i, n in
                                            enumerate(["Jiří", "=cmd", "Eva", "Ondřej"], 1)),
                      encoding="utf-8")
    stamped = []
    real_stamp = ExerciseStamp.stamp
    monkeypatch.setattr(ExerciseStamp, "stamp",
                        lambda self, rec, cached: stamped.append(real_stamp(self, rec, cached))
                        or stamped[-1])
    result = make_class(roster, TEMPLATE, tmp_path / "class", seed=11, quiet=True, workers=1)
    assert [data is None for data in stamped] == [False, True, False, False]  # "=cmd": direct
    template = load_class_template(TEMPLATE)
    manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
    for member, listed in zip(result.members, manifest["students"], strict=True):
        built = _exercise(template, 11, member.student.id, member.student.name, "en")
        assert member.path.read_bytes() == workbook_bytes(built.workbook, cached=built.cached), \
            member.path.name
        # Copy detection: the fingerprint of the stamped student is the one their file gives.
        assert listed["fingerprint"] == fingerprint_of(built.workbook, manifest["fingerprint_names"])
        assert listed["fingerprint"] != ""
        with zipfile.ZipFile(member.path) as archive:
            assert archive.testzip() is None


@pytest.mark.parametrize("mode", ["exercise", "solution"])
def test_recorded_charts_are_the_parts_openpyxl_writes(template, mode):
    """A recording writes its charts' points as text and each chart's structure once per
    process (the axis bounds, which differ from student to student, written into it): the
    parts are still openpyxl's own, for students whose bounds repeat and whose do not."""
    for sid in map(str, range(300, 312)):
        variant = draw_variant(template, 5, sid)
        built = build_workbook(variant.scenario, mode=mode, lang="cs" if sid[-1] in "13" else "en")
        raw: dict[str, bytes] = {}
        workbook_bytes(built.workbook, cached=built.cached, raw=raw)
        recorded = build_workbook(variant.scenario, mode=mode, record=True,
                                  lang="cs" if sid[-1] in "13" else "en")
        charts = [xml for ws in recorded.workbook.worksheets for xml in ws.charts]
        direct = [raw[f"xl/charts/chart{k}.xml"] for k in range(1, len(charts) + 1)]
        assert len(direct) == len(charts) and f"xl/charts/chart{len(charts) + 1}.xml" not in raw
        assert charts == direct, f"student {sid} ({mode}): recorded chart parts differ"


def test_pending_points_are_written_as_openpyxl_writes_points():
    """`PendingPoints` writes a cache's points as text; openpyxl's own serialisation of the
    same points (NumVal objects) is the reference, for values whose text is tricky."""
    from openpyxl.chart import Reference, ScatterChart, Series
    from openpyxl.chart.data_source import NumData, NumVal
    from openpyxl.workbook import Workbook
    from openpyxl.xml.functions import tostring

    from workbook.writing.recording import PendingPoints, _chart_xml

    values = [0.0, -0.0, 1e-7, -2.5e-300, 1e16, 123456789.123456789, 1 / 3, 360.0, -45.0]
    ws = Workbook().active

    def chart(x_cache, y_cache):
        made = ScatterChart()
        series = Series(Reference(ws, min_col=2, min_row=1, max_row=len(values)),
                        Reference(ws, min_col=1, min_row=1, max_row=len(values)), title="s")
        series.xVal.numRef.numCache, series.yVal.numRef.numCache = x_cache(), y_cache()
        made.series.append(series)
        return made

    def real():
        return NumData(formatCode="General", ptCount=len(values),
                       pt=[NumVal(idx=i, v=repr(v)) for i, v in enumerate(values)])

    direct = tostring(chart(real, real)._write())
    assert _chart_xml(chart(lambda: PendingPoints(values), lambda: PendingPoints(values))) == direct
    # A chart that also holds an openpyxl cache gets every point as openpyxl's objects.
    assert _chart_xml(chart(lambda: PendingPoints(values), real)) == direct


def test_answer_layout_reads_what_the_schema_reads(template):
    # The class reads a stamped student's expected answers through the first one's layout;
    # they must be what the schema made from the student's own ledger gives.
    layout = _AnswerLayout(_exercise(template, 7, "100", "A", "en", record=True).ledger)
    for sid in ("101", "102"):
        ledger = _exercise(template, 7, sid, "B", "en", record=True).ledger
        own = answer_schema(ledger)
        assert own == layout.schema
        assert layout.read(ledger) == (None, expected_answers(ledger, own))
    # An answer in another cell: the student's own schema is made and sent back.
    entries = list(ledger)
    at = next(i for i, e in enumerate(entries) if e.answer and e.name)
    entries[at] = dataclasses.replace(entries[at], cell="Z999")
    moved = Ledger(entries)
    schema, expected = layout.read(moved)
    assert schema == answer_schema(moved) != layout.schema
    assert expected == expected_answers(moved, schema)
