"""make_class: files per student, the answer key, the manifest, no clobbering, no injection."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import tempfile
from pathlib import Path

import openpyxl
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from compass.solve import solve
from compass.variants import draw_variant, load_class_template
from tests.conftest import ROOT
from tests.workbook import synthetic
from workbook.classwork.classroom import make_class
from workbook.errors import (
    ChangedClassFileError,
    ClassSeedMismatchError,
    OutputExistsError,
    RosterError,
)
from workbook.writing.textcells import clean_text

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"


def _build(variant, identity, lang):
    return synthetic.build_synthetic(variant.scenario, mode="exercise", identity=identity)


def _make(tmp_path: Path, roster_text: str, **kw):
    roster = tmp_path / "roster.csv"
    roster.write_text(roster_text, encoding="utf-8")
    return make_class(roster, CLASS_TEMPLATE, tmp_path / "out", quiet=True, build=_build,
                      write=synthetic.write_synthetic, **kw)


def test_files_manifest_and_key(tmp_path):
    result = _make(tmp_path, "id;name\n1;Jiří Nováček\n2;Jiří Nováček\n3;../../etc/passwd\n4;manifest\n",
                   seed=5)
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == ["1-Jiri-Novacek.xlsx", "2-Jiri-Novacek.xlsx", "3-etc-passwd.xlsx",
                     "4-manifest.xlsx", "answer-key.xlsx", "manifest.json"]
    manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
    assert manifest["class_seed"] == 5
    assert len(manifest["template"]["sha256"]) == 64
    s1 = manifest["students"][0]
    assert (s1["id"], s1["name"], s1["file"]) == ("1", "Jiří Nováček", "1-Jiri-Novacek.xlsx")
    # The expected answers are the core's for the student's own variant.
    variant = draw_variant(load_class_template(CLASS_TEMPLATE), 5, "1")
    assert s1["variant_id"] == variant.variant_id
    core = solve(variant.scenario)
    assert s1["expected"]["total_error_24"] == [core.swings[24].compensation.thesis.total_error]
    assert s1["expected"]["dk_8"] == core.swings[8].compensation.table.dk.tolist()
    schema = {a["name"]: a for a in manifest["answers"]}
    assert schema["K_24"]["indices"] == list(range(25)) and schema["K_24"]["sheet"] == "Swing 24"
    # The given data the (synthetic) builder declared: its swings' δ.
    assert manifest["fingerprint_names"] == ["delta_24", "delta_12", "delta_8", "delta_4"]

    key = openpyxl.load_workbook(result.answer_key)
    ws = key.active
    header = [c.value for c in ws[1]]
    assert header[:5] == ["id", "name", "file", "variant_id", "K_24[0]"]
    assert ws.max_row == 3 + 4
    row = [c.value for c in ws[4]]
    assert row[:4] == ["1", "Jiří Nováček", "1-Jiri-Novacek.xlsx", variant.variant_id]
    assert row[header.index("total_error_24")] == pytest.approx(
        core.swings[24].compensation.thesis.total_error, rel=1e-15)


def test_variants_are_reproducible_and_nothing_is_overwritten_without_force(tmp_path):
    first = _make(tmp_path, "id,name\n1,A\n2,B\n").manifest.read_text(encoding="utf-8")
    key_bytes = (tmp_path / "out" / "answer-key.xlsx").read_bytes()
    with pytest.raises(OutputExistsError, match="--force"):
        _make(tmp_path, "id,name\n1,A\n2,B\n")
    again = _make(tmp_path, "id,name\n1,A\n2,B\n", force=True)
    assert again.manifest.read_text(encoding="utf-8") == first
    assert (tmp_path / "out" / "answer-key.xlsx").read_bytes() == key_bytes
    other = tmp_path / "other"
    other.mkdir()
    other_seed = _make(other, "id,name\n1,A\n2,B\n", seed=99)
    assert json.loads(other_seed.manifest.read_text())["students"][0]["variant_id"] != \
        json.loads(first)["students"][0]["variant_id"]


def _snapshot(folder: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(folder.iterdir())}


def test_the_manifest_records_each_exercise_as_written(tmp_path):
    result = _make(tmp_path, "id,name\n1,A\n2,B\n", seed=5)
    manifest = json.loads(result.manifest.read_text(encoding="utf-8"))
    for student in manifest["students"]:
        data = (tmp_path / "out" / student["file"]).read_bytes()
        assert student["sha256"] == hashlib.sha256(data).hexdigest()


def test_the_manifest_is_one_document_with_a_line_per_student(tmp_path):
    # Written as the students arrive (one compact line each), the manifest is still the
    # one JSON document the whole dump gives: the same fields, numbers and text.
    result = _make(tmp_path, "id;name\n1;Jiří \"Nováček\"\n2;=1+1\n3;tab\there\n", seed=5)
    text = result.manifest.read_text(encoding="utf-8")
    manifest = json.loads(text)
    lines = text.splitlines()
    start = lines.index(' "students": [')
    assert lines[start + 4] == " ],"
    for n, (line, member) in enumerate(zip(lines[start + 1:start + 4], result.members,
                                           strict=True)):
        entry = json.loads(line.strip().rstrip(","))
        assert entry == manifest["students"][n] and entry["name"] == member.student.name
        variant = draw_variant(load_class_template(CLASS_TEMPLATE), 5, member.student.id)
        core = solve(variant.scenario)
        assert entry["expected"]["dk_8"] == core.swings[8].compensation.table.dk.tolist()
    whole = json.dumps(manifest, ensure_ascii=False, indent=1).splitlines()
    assert lines[:start] == whole[:start]  # the other fields as before
    assert lines[start + 5:] == whole[whole.index(" ],", start) + 1:]


def test_key_and_manifest_are_the_same_spooled_to_unnamed_files_or_held_in_memory(
        tmp_path, monkeypatch):
    # On Linux the key and the students' entries go to unnamed files in the class's folder
    # as the students arrive; elsewhere they are held in memory: the same files either way.
    roster = "id;name\n1;Jiří\n2;=1+1\n3;Eva\n"
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    spooled = _make(tmp_path / "a", roster, seed=5)
    monkeypatch.setattr("workbook.atomic.unnamed_file", lambda folder: None)
    held = _make(tmp_path / "b", roster, seed=5)
    for name in ("answer-key.xlsx", "manifest.json"):
        a, b = spooled.out_dir / name, held.out_dir / name
        if name == "manifest.json":  # its paths name the run's own folder
            a, b = (json.loads(p.read_text(encoding="utf-8"))["students"] for p in (a, b))
        else:
            a, b = a.read_bytes(), b.read_bytes()
        assert a == b, name
    assert sorted(p.name for p in spooled.out_dir.iterdir()) == \
        sorted(p.name for p in held.out_dir.iterdir())


def test_without_force_the_refusal_counts_the_existing_files(tmp_path):
    _make(tmp_path, "id,name\n1,A\n2,B\n3,C\n")
    with pytest.raises(OutputExistsError, match=r"1-A\.xlsx and 4 more files exist; .*--force"):
        _make(tmp_path, "id,name\n1,A\n2,B\n3,C\n")


def test_force_refuses_another_class_seed_before_writing_anything(tmp_path):
    # The instructor's run: a class made with --seed 2025, then --force without --seed
    # (the template's seed 2024) would have replaced the key of the handed-out exercises.
    roster = "id;name\n101;Jiří Nováček\n102;Eva\n"
    _make(tmp_path, roster, seed=2025)
    out = tmp_path / "out"
    before = _snapshot(out)
    with pytest.raises(ClassSeedMismatchError,
                       match=r"manifest\.json is for class seed 2025, this run uses 2024: "
                             r"pass --seed 2025 to regenerate the same class"):
        _make(tmp_path, roster, force=True)
    assert _snapshot(out) == before


def test_force_never_overwrites_a_changed_or_unknown_file(tmp_path):
    roster = "id;name\n101;Jiří Nováček\n102;Eva\n"
    _make(tmp_path, roster, seed=2025)
    out = tmp_path / "out"
    # A filled submission collected under the exercise's own name.
    wb = openpyxl.load_workbook(out / "101-Jiri-Novacek.xlsx")
    wb.active["A1"] = "my answer"
    wb.save(out / "101-Jiri-Novacek.xlsx")
    before = _snapshot(out)
    with pytest.raises(ChangedClassFileError,
                       match=r"101-Jiri-Novacek\.xlsx has changed since the class was generated "
                             r"\(a submission\?\); move it away first"):
        _make(tmp_path, roster, seed=2025, force=True)
    assert _snapshot(out) == before
    # A file the earlier class did not write, under a new student's name.
    (out / "101-Jiri-Novacek.xlsx").rename(tmp_path / "collected.xlsx")
    (out / "103-Ola.xlsx").write_bytes(b"handed in")
    before = _snapshot(out)
    with pytest.raises(ChangedClassFileError, match=r"103-Ola\.xlsx is not a file the class"):
        _make(tmp_path, roster + "103;Ola\n", seed=2025, force=True)
    assert _snapshot(out) == before
    # Files still exactly what the class wrote are replaced (same seed, same bytes).
    (out / "103-Ola.xlsx").unlink()
    again = _make(tmp_path, roster + "103;Ola\n", seed=2025, force=True)
    assert [m.path.name for m in again.members] == [
        "101-Jiri-Novacek.xlsx", "102-Eva.xlsx", "103-Ola.xlsx"]
    assert (out / "102-Eva.xlsx").read_bytes() == before["102-Eva.xlsx"]


def test_force_without_an_earlier_manifest_overwrites_as_before(tmp_path):
    _make(tmp_path, "id,name\n1,A\n", seed=2025)
    out = tmp_path / "out"
    (out / "manifest.json").unlink()
    (out / "1-A.xlsx").write_bytes(b"stale")
    _make(tmp_path, "id,name\n1,A\n", force=True)  # the template's seed: no manifest to object
    assert openpyxl.load_workbook(out / "1-A.xlsx").sheetnames[0] == "Start"
    assert json.loads((out / "manifest.json").read_text())["class_seed"] == 2024


def test_a_failing_build_leaves_no_half_written_file(tmp_path):
    calls = []

    def failing(variant, identity, lang):
        calls.append(identity["student_id"])
        if len(calls) == 2:
            raise RuntimeError("disk full")
        return _build(variant, identity, lang)

    roster = tmp_path / "r.csv"
    roster.write_text("id,name\n1,A\n2,B\n3,C\n", encoding="utf-8")
    with pytest.raises(RuntimeError):
        make_class(roster, CLASS_TEMPLATE, tmp_path / "out", quiet=True, build=failing,
                   write=synthetic.write_synthetic)
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["1-A.xlsx"]


def test_bad_roster_is_refused_before_anything_is_written(tmp_path):
    with pytest.raises(RosterError, match="line 3: duplicate id"):
        _make(tmp_path, "id,name\n1,A\n1,B\n")
    assert not (tmp_path / "out").exists()


_hostile = st.text(st.characters(blacklist_categories=("Cs",), blacklist_characters="\r\n\x00\""),
                   min_size=1, max_size=30).filter(str.strip)


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(names=st.lists(st.one_of(_hostile, st.sampled_from(
    ["=1+1", "+SUM(A1)", "-2", "@cmd", "=HYPERLINK(\"http://e\")", "..", "CON", "a/b\\c"])),
    min_size=1, max_size=4))
def test_roster_text_never_becomes_a_formula_or_leaves_the_folder(names):
    # Property (untrusted roster text) on what make_class writes itself: the answer key and the paths.
    with tempfile.TemporaryDirectory() as scratch:
        tmp = Path(scratch)
        buffer = io.StringIO()
        csv.writer(buffer, delimiter=";").writerows([("id", "name"), *enumerate(names, 1)])
        result = _make(tmp, buffer.getvalue())
        out = (tmp / "out").resolve()
        for member in result.members:
            assert member.path.resolve().parent == out
        ws = openpyxl.load_workbook(result.answer_key).active
        for row in ws.iter_rows(min_row=4, max_col=4):
            for cell in row:
                assert cell.data_type == "s", (cell.coordinate, cell.value)
        assert [ws.cell(r + 4, 2).value for r in range(len(names))] == \
            [clean_text(" ".join(n.split())) for n in names]
