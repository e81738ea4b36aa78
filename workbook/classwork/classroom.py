"""A class of exercises: one workbook per student, an answer key and a manifest.

``make_class(roster, template, out_dir)`` reads the roster (`workbook.classwork.roster`) and the
class template (`compass.variants`), draws each student's variant from the class seed
and their id, builds their exercise workbook (answer cells empty, identity embedded),
and writes::

    DIR/<id>-<name>.xlsx   one per student (safe, collision-free names)
    DIR/answer-key.xlsx    one row per student, one column per answer cell
    DIR/manifest.json      everything ``verify --key`` needs

Nothing is overwritten without ``force`` (every output is checked before any work),
and every file appears whole or not at all (`workbook.atomic`), so a crash leaves no
half-written file.  The manifest records the SHA-256 of every exercise as written, so
that ``force`` over an earlier class (same class seed only) replaces the files that
class run wrote and are unchanged, and refuses, before any work, to touch any other
file under an exercise's name (a collected submission).
"""

from __future__ import annotations

import hashlib
import io
import json
import zlib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from compass.variants import ClassTemplate, Variant, draw_variant, load_class_template

from ..errors import (
    ChangedClassFileError,
    ClassSeedMismatchError,
    OutputExistsError,
    WorkbookError,
)
from ..reading.submission import data_fingerprint, fingerprint_of
from ..templates import DEFAULT_CLASS, shipped_path
from ..writing.ledger import Ledger
from ..writing.recording import RecordingWorkbook
from .answer_key import AnswerKey
from .roster import Student, read_roster
from .rubric import load_rubric

__all__ = [
    "MANIFEST_NAME",
    "ANSWER_KEY_NAME",
    "MANIFEST_FORMAT",
    "DEFAULT_CLASS_TEMPLATE",
    "ClassMember",
    "ClassResult",
    "AnswerKey",
    "tool_version",
    "answer_schema",
    "expected_answers",
    "make_class",
    "write_answer_key",
]

MANIFEST_NAME = "manifest.json"
ANSWER_KEY_NAME = "answer-key.xlsx"
MANIFEST_FORMAT = "compass-workbook class manifest"
DEFAULT_CLASS_TEMPLATE = shipped_path(DEFAULT_CLASS)
"""The class template shipped with the project (found from any working folder)."""
_RESERVED_STEMS = {Path(MANIFEST_NAME).stem.casefold(), Path(ANSWER_KEY_NAME).stem.casefold()}


@dataclass(frozen=True)
class ClassMember:
    """One student of a generated class."""

    student: Student
    variant: Variant
    path: Path


@dataclass(frozen=True)
class ClassResult:
    """What `make_class` wrote."""

    out_dir: Path
    members: list[ClassMember]
    answer_key: Path
    manifest: Path
    class_seed: int


def tool_version() -> str:
    """The installed compass-workbook version (``'unknown'`` when run from a bare tree)."""
    try:
        return metadata.version("compass-workbook")
    except metadata.PackageNotFoundError:
        return "unknown"


def answer_schema(ledger: Ledger) -> list[dict]:
    """The answer cells of a ledger grouped by defined name, in ledger order:
    ``[{"name", "quantity", "equation", "sheet", "indices", "cells"}, …]`` (``indices``:
    the positions inside the named range that are answers; the unused trendline powers,
    fixed at 0, are not).  Answers without a defined name cannot be found in a student's
    file whatever they moved, so they are left out."""
    schema: dict[str, dict] = {}
    for entry in ledger.answers():
        if not entry.name:
            continue
        item = schema.setdefault(entry.name, {"name": entry.name, "quantity": entry.quantity,
                                              "equation": entry.equation, "sheet": entry.sheet,
                                              "cells": {}, "formulas": {}})
        item["cells"][entry.index] = entry.cell
        item["formulas"][entry.index] = entry.formula
    out = []
    for item in schema.values():
        indices = sorted(item["cells"])
        out.append({**item, "indices": indices, "cells": [item["cells"][i] for i in indices],
                    "formulas": [item["formulas"][i] for i in indices]})
    return out


def expected_answers(ledger: Ledger, schema: Sequence[dict]) -> dict[str, list]:
    """Defined name → the expected values at the schema's indices, for every name of ``schema``."""
    out = {}
    for item in schema:
        by_index = {e.index: e.expected for e in ledger.named(item["name"]) if e.answer}
        if sorted(by_index) != item["indices"]:
            raise WorkbookError(f"ledger: the answers of {item['name']} differ from the class "
                                "layout; every variant must share one layout")
        out[item["name"]] = [_answer_value(by_index[i]) for i in item["indices"]]
    return out


class _AnswerLayout:
    """A class's answer schema (`answer_schema` of its first exercise's ledger), and the
    expected answers of another student's ledger read from it at once when their answers
    are laid out the same way (the same cells, names, indices, formulas, quantities and
    equations, in the same order): the schema is not made again for every student."""

    def __init__(self, ledger: Ledger) -> None:
        self.schema = answer_schema(ledger)
        entries = _named_answers(ledger)
        self._key = _layout_key(entries)
        position = {(e.name, e.index): k for k, e in enumerate(entries)}
        self._order = [(item["name"], [position[(item["name"], i)] for i in item["indices"]])
                       for item in self.schema]

    def read(self, ledger: Ledger) -> tuple[list[dict] | None, dict[str, list]]:
        """(None, the expected answers) for a ledger of this layout; (its own schema,
        its expected answers) for one of another (`expected_answers`)."""
        entries = _named_answers(ledger)
        if _layout_key(entries) == self._key:
            return None, {name: [_answer_value(entries[k].expected) for k in positions]
                          for name, positions in self._order}
        schema = answer_schema(ledger)
        return (None if schema == self.schema else schema), expected_answers(ledger, schema)


def _named_answers(ledger: Ledger) -> list:
    return [e for e in ledger.answers() if e.name]


def _layout_key(entries: list) -> list[tuple]:
    return [(e.sheet, e.cell, e.name, e.index, e.formula, e.quantity, e.equation)
            for e in entries]


def _answer_value(value: object) -> float | str:
    return value if isinstance(value, str) else float(value)


def _fingerprint_names(built) -> list[str]:
    """The given data the builders declared (δ of every swing, the Azimuth readings, the
    Parameters a class varies): what copy detection compares."""
    return list(built.ledger.given_names)


def _fingerprint(built) -> str:
    """The given data's fingerprint, read by defined name from the built workbook as a
    submission is read, or from the cells of the recording a stamped exercise is written
    from (which has no defined names to read)."""
    if not isinstance(built.workbook, RecordingWorkbook):
        return fingerprint_of(built.workbook, _fingerprint_names(built))
    from ..reading.cellreader import parse_destinations

    columns = []
    for name in _fingerprint_names(built):
        areas = parse_destinations(built.names[name]) or ()
        columns.append([built.workbook[sheet].cell(row=row, column=col).value
                        for sheet, (low_row, low_col, high_row, high_col) in areas
                        for row in range(low_row, high_row + 1)
                        for col in range(low_col, high_col + 1)])
    return data_fingerprint(columns)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _without_expected(obj: dict) -> dict:
    if "sha256" in obj:
        obj.pop("expected", None)
    return obj


def _earlier_manifest(path: Path) -> dict | None:
    """The manifest an earlier class run left at ``path``, or None if absent or not one."""
    try:  # only the files and digests are needed: no student's expected values are kept
        manifest = json.loads(path.read_text(encoding="utf-8"), object_hook=_without_expected)
    except (OSError, UnicodeDecodeError, ValueError):
        return None
    if (not isinstance(manifest, dict) or manifest.get("format") != MANIFEST_FORMAT
            or not isinstance(manifest.get("class_seed"), int)
            or not isinstance(manifest.get("students"), list)):
        return None
    return manifest


def _more(count: int) -> str:
    return f" and {count} more file{'s' if count > 1 else ''}" if count else ""


def _check_outputs(paths: Sequence[Path], key_path: Path, manifest_path: Path,
                   class_seed: int, force: bool) -> None:
    """Refuse, before any work, a class run that would overwrite what it must not.

    Without ``force`` no output may exist.  With ``force`` and an earlier manifest, its
    class seed must be this run's, and every existing exercise file must still have the
    SHA-256 the manifest recorded for it (the answer key and manifest are replaced).
    """
    from ..atomic import check_output_free

    outputs = [*paths, key_path, manifest_path]
    check_output_free(outputs, force=True)  # folders only: existing files are judged here
    existing = [p for p in outputs if p.exists() or p.is_symlink()]
    if not force:
        if existing:
            verb = "exists" if len(existing) == 1 else "exist"
            raise OutputExistsError(
                f"{existing[0]}{_more(len(existing) - 1)} {verb}; nothing was written: choose "
                "another folder or pass --force to regenerate the class over them")
        return
    earlier = _earlier_manifest(manifest_path)
    if earlier is None:
        return
    if earlier["class_seed"] != class_seed:
        raise ClassSeedMismatchError(
            f"{manifest_path} is for class seed {earlier['class_seed']}, this run uses "
            f"{class_seed}: pass --seed {earlier['class_seed']} to regenerate the same class, "
            "or choose another folder")
    written = {s.get("file"): s.get("sha256") for s in earlier["students"] if isinstance(s, dict)}
    refused: list[tuple[Path, bool]] = []  # (path, known to the earlier manifest)
    for path in paths:
        if not (path.exists() or path.is_symlink()):
            continue
        recorded = written.get(path.name)
        if not isinstance(recorded, str):
            refused.append((path, False))
        elif path.is_symlink() or not path.is_file() or _sha256(path) != recorded:
            refused.append((path, True))
    if refused:
        first, known = refused[0]
        many = len(refused) > 1
        more = _more(len(refused) - 1)
        if known:
            what = (f"{'have' if many else 'has'} changed since the class was generated "
                    f"({'submissions' if many else 'a submission'}?)")
        else:
            what = (f"{'are' if many else 'is'} not {'files' if many else 'a file'} the class "
                    f"of {manifest_path.name} wrote ({'submissions' if many else 'a submission'}?)")
        raise ChangedClassFileError(
            f"{first}{more} {what}; move {'them' if many else 'it'} away first")


def write_answer_key(path: Path, schema: Sequence[dict], rows: Sequence[tuple[ClassMember, dict]],
                     *, force: bool = False) -> Path:
    """Write ``answer-key.xlsx`` for ``rows`` of (member, expected answers) at once."""
    key = AnswerKey(schema)
    for member, expected in rows:
        key.add(member, expected)
    return key.save(path, force=force)


def make_class(
    roster: str | Path,
    template: str | Path,
    out_dir: str | Path,
    *,
    seed: int | None = None,
    force: bool = False,
    lang: str = "en",
    quiet: bool = False,
    build: Callable | None = None,
    write: Callable | None = None,
    workers: int | None = None,
) -> ClassResult:
    """Generate a class: every student's exercise, the answer key and the manifest.

    Parameters
    ----------
    roster : path
        The roster CSV (see `workbook.classwork.roster.read_roster`).
    template : path
        A class template (see `compass.variants`), e.g. ``templates/class-exercise.toml``.
    out_dir : path
        Created if missing (its parent must exist).
    seed : int, optional
        The class seed; the template's ``[class] seed`` when omitted.  The same roster,
        template and seed always give the same variants.
    force : bool
        Overwrite existing outputs (otherwise `OutputExistsError` before anything is
        written).  Over an earlier class (its ``manifest.json``) only with the same class
        seed (else `ClassSeedMismatchError`), and only exercise files whose bytes are still
        the SHA-256 that manifest recorded (else `ChangedClassFileError`); both checked
        before anything is written.
    lang : 'en' or 'cs'
        Language of the workbooks.
    quiet : bool
        No progress bar.
    build : callable, optional
        ``build(variant, identity, lang) -> BuiltWorkbook`` (tests and benchmarks swap it);
        defaults to `workbook.writing.build.build_workbook` in exercise mode.
    write : callable, optional
        ``write(built, path, force)``; defaults to `workbook.writing.build.write_workbook`.
        Both must be module-level functions when ``workers > 1`` (they are pickled).
    workers : int, optional
        Processes building workbooks in parallel (default: 2 on a multi-core machine for
        a class of 8 or more, else 1).  The outputs do not depend on it.

    Returns
    -------
    ClassResult

    Raises
    ------
    RosterError, TemplateError, OutputExistsError, OutputFolderError,
    ClassSeedMismatchError, ChangedClassFileError
    """
    from ..atomic import make_output_folder
    from ..parallel import long_lived_frozen, process_map
    from ..progress import Progress
    from .safe_paths import student_file_name, unique_paths

    students = read_roster(roster)
    template_path = Path(template)
    class_template: ClassTemplate = load_class_template(template_path)
    rubric = load_rubric(template_path)  # a bad [rubric] is refused before anything is written
    class_seed = class_template.seed if seed is None else int(seed)
    out = make_output_folder(out_dir)

    stems = [student_file_name(s.id, s.name, suffix="") for s in students]
    # Keep the class's own files free: a student called "manifest" gets "manifest-2".
    paths = unique_paths(out, [*(_RESERVED_STEMS), *stems])[len(_RESERVED_STEMS):]
    key_path, manifest_path = out / ANSWER_KEY_NAME, out / MANIFEST_NAME
    _check_outputs(paths, key_path, manifest_path, class_seed, force)

    jobs = [_Job(class_seed, student, path, lang, force, build, write)
            for student, path in zip(students, paths, strict=True)]
    members: list[ClassMember] = []
    answer_key: AnswerKey | None = None
    manifest_students = _StudentEntries(out)
    schema: list[dict] | None = None
    fingerprint_names: list[str] = []
    from ..writing import build as _warm  # noqa: F401  (imported before the workers fork: they start warm)

    stamp, layout = _first_exercise(class_template, class_seed, students[0], lang) \
        if students and build is None and write is None else (None, None)
    first_schema = None if layout is None else layout.schema
    try:
        # a student's build makes tens of thousands of objects that hold no cycle
        # (workbook.writing.recording): the young ones are collected less often
        with long_lived_frozen(young=10_000), \
                process_map(_make_one, jobs, workers,
                            shared=(class_template, stamp, layout)) as outcomes, \
                Progress(len(students), "students", quiet=quiet) as bar:
            for job, outcome in zip(jobs, outcomes, strict=True):
                student, path, variant = job.student, job.path, outcome.variant
                expected = outcome.expected
                own = first_schema if outcome.schema is None else outcome.schema
                if schema is None:
                    schema, fingerprint_names = own, outcome.fingerprint_names
                elif own != schema:
                    raise WorkbookError(f"{path.name}: its layout differs from the first student's; "
                                        "every variant of a class must share one layout")
                member = ClassMember(student, variant, path)
                members.append(member)
                answer_key = answer_key or AnswerKey(schema, key_path, force=force)
                answer_key.add(member, expected)
                sc = variant.scenario
                manifest_students.append({
                    "id": student.id, "name": student.name, "roster_line": student.line,
                    "file": path.name, "sha256": outcome.sha256, "variant_id": variant.variant_id,
                    "coefficients": sc.coefficients.as_dict(), "pi": sc.pi,
                    "noise_std_deg": sc.swing.noise_std_deg, "swing_seed": sc.swing.seed,
                    "fingerprint": outcome.fingerprint, "expected": expected,
                })
                bar.advance()
    except BaseException:
        if answer_key is not None:
            answer_key.discard()
        manifest_students.close()
        raise
    try:
        (answer_key or AnswerKey([], key_path, force=force)).save()
    except BaseException:
        manifest_students.close()
        raise
    del answer_key
    manifest = {
        "format": MANIFEST_FORMAT, "format_version": 1, "tool_version": tool_version(),
        "class_seed": class_seed, "lang": lang,
        "template": {"path": str(template_path), "sha256": _sha256(template_path)},
        "roster": {"path": str(roster), "sha256": _sha256(Path(roster))},
        "answer_key": ANSWER_KEY_NAME, "fingerprint_names": fingerprint_names,
        "answers": schema or [], "students": _StudentEntries.PLACE,
        "rubric": rubric.to_dict(),
    }
    manifest_students.write(manifest_path, manifest, force=force)
    return ClassResult(out, members, key_path, manifest_path, class_seed)


class _StudentEntries:
    """The students of ``manifest.json`` as the class run meets them: each entry one line
    of compact JSON, spooled at once to an unnamed file in the class's folder
    (`workbook.atomic.unnamed_file`; else deflated in memory, about 5 kB a student), so a
    class holds neither its entries as objects nor the manifest's text.  The manifest
    stays one JSON document: its other fields indented as before, one line per student."""

    PLACE = "\x00students\x00"
    """Stands for the students' list in the manifest `write` is given."""

    def __init__(self, folder: Path | None = None) -> None:
        from ..atomic import unnamed_file

        self._spool = None if folder is None else unnamed_file(folder)
        self._deflate = zlib.compressobj(1) if self._spool is None else None
        self._out = io.BytesIO() if self._spool is None else self._spool
        self.count = 0

    def append(self, entry: dict) -> None:
        line = json.dumps(entry, ensure_ascii=False, separators=(",", ":"))
        data = f"{',' if self.count else ''}\n  {line}".encode()
        self._out.write(data if self._deflate is None else self._deflate.compress(data))
        self.count += 1

    def _lines(self) -> Iterator[bytes]:
        """The entries' bytes as appended, a megabyte at a time."""
        step = 1 << 20
        if self._deflate is None:
            self._out.seek(0)
            while chunk := self._out.read(step):
                yield chunk
            return
        self._out.write(self._deflate.flush())
        compressed = self._out.getbuffer()
        inflate = zlib.decompressobj()
        try:
            for start in range(0, len(compressed), step):
                yield inflate.decompress(compressed[start:start + step])
            yield inflate.flush()
        finally:
            compressed.release()

    def write(self, path: Path, manifest: dict, *, force: bool) -> Path:
        """Write ``manifest`` (its students' list being `PLACE`) to ``path`` atomically."""
        from ..atomic import AtomicFile

        text = json.dumps(manifest, ensure_ascii=False, indent=1) + "\n"
        head, place, tail = text.partition(json.dumps(self.PLACE))
        if not place:
            raise ValueError("the manifest has no place for its students")
        out = AtomicFile(path, force=force)
        try:
            out.write(f"{head}[".encode())
            for chunk in self._lines():
                out.write(chunk)
            out.write(f"{chr(10) + ' ' if self.count else ''}]{tail}".encode())
        except BaseException:
            out.discard()
            raise
        finally:
            self.close()
        return out.publish()

    def close(self) -> None:
        """Drop the entries (a class run that failed)."""
        self._out.close()


def _identity(student: Student, variant: Variant, class_seed: int) -> dict[str, str]:
    return {"student_id": student.id, "student_name": student.name,
            "variant_id": variant.variant_id, "class_seed": str(class_seed)}


def _first_exercise(class_template: ClassTemplate, class_seed: int, student: Student,
                    lang: str) -> tuple:
    """The class's first exercise, written once by openpyxl, for the others to be stamped
    from (`workbook.writing.stamp`; None when its own cells cannot be reproduced by stamping),
    and its `_AnswerLayout`."""
    from ..writing.stamp import ExerciseStamp

    variant = draw_variant(class_template, class_seed, student.id)
    identity = _identity(student, variant, class_seed)
    first = _default_build(variant, identity, lang)
    stamp = ExerciseStamp(first.workbook, first.cached,
                          _default_build(variant, identity, lang, record=True).workbook)
    return (stamp if stamp.usable else None), _AnswerLayout(first.ledger)


@dataclass(frozen=True)
class _Job:
    """One student's exercise to make; pickled to a worker process when parallel."""

    class_seed: int
    student: Student
    path: Path
    lang: str
    force: bool
    build: Callable | None
    write: Callable | None


@dataclass(frozen=True)
class _Outcome:
    """What one exercise contributes to the answer key and the manifest."""

    variant: Variant
    schema: list[dict] | None
    """None when it is the first exercise's (most of the class: not sent back again)."""
    expected: dict[str, list]
    fingerprint: str
    fingerprint_names: list[str]
    sha256: str


def _make_one(job: _Job, shared: tuple) -> _Outcome:
    """Build and write one student's exercise (runs in a worker process when parallel)."""
    class_template, stamp, layout = shared
    variant = draw_variant(class_template, job.class_seed, job.student.id)
    identity = _identity(job.student, variant, job.class_seed)
    if stamp is not None:
        built, sha256 = _stamp_one(stamp, variant, identity, job.lang, job.path, job.force)
    else:
        built = (job.build or _default_build)(variant, identity, job.lang)
        (job.write or _default_write)(built, job.path, job.force)
        # Read back as written: --force later replaces only files still exactly these bytes.
        sha256 = _sha256(job.path)
    if layout is None:
        schema = answer_schema(built.ledger)
        expected = expected_answers(built.ledger, schema)
    else:
        schema, expected = layout.read(built.ledger)
    return _Outcome(variant, schema, expected, _fingerprint(built), _fingerprint_names(built),
                    sha256)


def _stamp_one(stamp, variant: Variant, identity: dict[str, str], lang: str, path: Path,
               force: bool) -> tuple:
    """One exercise stamped from the first one, or built directly where it differs in
    more than its values; written atomically.  Returns (built, SHA-256 of the bytes)."""
    from ..atomic import atomic_write_bytes, check_output_free
    from ..writing.reproducible import workbook_bytes

    check_output_free(path, force=force)
    built = _default_build(variant, identity, lang, record=True)
    data = stamp.stamp(built.workbook, built.cached)
    if data is None:
        built = _default_build(variant, identity, lang)
        data = workbook_bytes(built.workbook, cached=built.cached)
    atomic_write_bytes(path, data, force=force)
    return built, hashlib.sha256(data).hexdigest()


def _default_build(variant: Variant, identity: dict[str, str], lang: str, *,
                   record: bool = False):
    from ..writing.build import build_workbook

    return build_workbook(variant.scenario, lang=lang, mode="exercise", identity=identity,
                          record=record)


def _default_write(built, path: Path, force: bool) -> None:
    from ..writing.build import write_workbook

    write_workbook(built, path, force=force)
