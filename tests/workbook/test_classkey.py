"""load_key: the class key read compactly, from the manifest as written now and before."""

from __future__ import annotations

import json
from array import array

import pytest

from compass.solve import solve
from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT
from tests.workbook import synthetic
from workbook.classwork.classkey import load_key
from workbook.classwork.classroom import make_class
from workbook.errors import KeyFileError

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"


def _build(variant, identity, lang):
    return synthetic.build_synthetic(variant.scenario, mode="exercise", identity=identity)


@pytest.fixture(scope="module")
def klass(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("class")
    roster = tmp / "roster.csv"
    roster.write_text("id;name\n1;Jiří Nováček\n2;Eva\n3;Ola\n", encoding="utf-8")
    return make_class(roster, CLASS_TEMPLATE, tmp / "out", quiet=True, seed=5, build=_build,
                      write=synthetic.write_synthetic)


def test_the_key_holds_the_core_values_as_doubles_and_shares_the_cells(klass):
    key = load_key(klass.manifest)
    first, second = key.students[0], key.students[1]
    assert isinstance(first.values, array) and first.values.typecode == "d"
    assert first.cells is second.cells  # one tuple of answer cells for the class
    core = solve(draw_variant(load_class_template(CLASS_TEMPLATE), 5, "1").scenario)
    dk_8 = [e for e in first.expected if e.name == "dk_8"]
    assert [e.value for e in dk_8] == core.swings[8].compensation.table.dk.tolist()
    assert [e.index for e in dk_8] == list(range(len(dk_8)))
    total = next(e for e in first.expected if e.name == "total_error_24")
    assert total.value == core.swings[24].compensation.thesis.total_error
    assert total.sheet == "Swing 24" and total.cell and total.quantity


def test_a_manifest_laid_out_as_before_gives_the_same_key(klass, tmp_path):
    # Earlier class runs wrote the whole manifest indented, every value on its own line.
    data = json.loads(klass.manifest.read_text(encoding="utf-8"))
    before = tmp_path / "manifest.json"
    before.write_text(json.dumps(data, ensure_ascii=False, indent=1) + "\n", encoding="utf-8")
    now, then = load_key(klass.manifest), load_key(before)
    assert [s.expected for s in now.students] == [s.expected for s in then.students]
    assert [(s.id, s.name, s.file, s.fingerprint) for s in now.students] == \
        [(s.id, s.name, s.file, s.fingerprint) for s in then.students]


@pytest.mark.parametrize("bad", [float("inf"), True, "text", None])
def test_an_expected_value_that_is_no_finite_number_is_still_refused(klass, tmp_path, bad):
    data = json.loads(klass.manifest.read_text(encoding="utf-8"))
    data["students"][1]["expected"]["dk_8"][2] = bad
    edited = tmp_path / "manifest.json"
    edited.write_text(json.dumps(data), encoding="utf-8")
    if isinstance(bad, str):  # a text answer is allowed, and kept as text
        key = load_key(edited)
        assert [e.value for e in key.students[1].expected if e.name == "dk_8"][2] == "text"
        return
    with pytest.raises(KeyFileError, match=r"students\[1\]\.expected\.dk_8"):
        load_key(edited)


def test_a_manifest_read_line_by_line_is_still_held_to_json(klass, tmp_path):
    # The students are read a line at a time; the document must still be valid JSON.
    lines = klass.manifest.read_text(encoding="utf-8").splitlines(keepends=True)
    first = lines.index(' "students": [\n') + 1
    assert lines[first].startswith('  {"id":"1"') and lines[first].endswith("},\n")
    no_comma = tmp_path / "no-comma.json"
    no_comma.write_text("".join(lines[:first] + [lines[first].replace("},\n", "}\n")]
                                + lines[first + 1:]), encoding="utf-8")
    with pytest.raises(KeyFileError, match="not a readable class key"):
        load_key(no_comma)
    # One student over two lines, and a students' list given twice: read whole, as JSON says.
    split = tmp_path / "split.json"
    split.write_text("".join(lines[:first] + [lines[first].replace('"name"', '\n"name"')]
                             + lines[first + 1:]), encoding="utf-8")
    assert [s.id for s in load_key(split).students] == ["1", "2", "3"]
    twice = tmp_path / "twice.json"
    text = klass.manifest.read_text(encoding="utf-8")
    last = json.dumps([json.loads(text)["students"][2]], separators=(",", ":"))
    twice.write_text(text.rstrip().removesuffix("}") + f',"students":{last}}}\n', encoding="utf-8")
    assert [s.id for s in load_key(twice).students] == ["3"]
