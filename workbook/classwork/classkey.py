"""The class key (``manifest.json``) and matching a submission to its student.

`load_key` reads the manifest `workbook.classwork.classroom` wrote: every student's expected
answers and identity.  `match_student` tells whose submission a file is (its identity
cells, its file name) and whose data it holds (the digest of its given data: δ, sensor readings, parameters), and
flags a submission holding another student's data ("data of student Y").
"""

from __future__ import annotations

import json
import math
import re
import unicodedata
from array import array
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import NoReturn

from openpyxl.workbook.workbook import Workbook

from ..errors import ForeignClassError, KeyFileError, UnmatchedSubmissionError
from ..reading.submission import IDENTITY_NAMES, fingerprint_of
from ..reading.untrusted import one_line
from ..writing.i18n import LANGUAGES
from .classroom import MANIFEST_FORMAT, MANIFEST_NAME
from .grading import Expectation
from .messages import message
from .rubric import DEFAULT_RUBRIC, Rubric

__all__ = [
    "StudentKey",
    "ClassKey",
    "load_key",
    "match_student",
    "student_for_file",
]


@dataclass(frozen=True)
class StudentKey:
    """One student of a class key.

    Held compactly: the expected values alone (an array of doubles when all are numbers),
    beside the answer cells every student of the class shares; a class of 3 000 keeps
    about 4 kB a student instead of some 500 objects.
    """

    id: str
    name: str
    file: str
    variant_id: str
    fingerprint: str
    values: Sequence[float | str]
    """The expected answers, in the order of ``cells``."""
    cells: tuple[Expectation, ...] = field(repr=False, compare=False)
    """The class's answer cells (their values unused): one tuple shared by every student."""

    @property
    def expected(self) -> tuple[Expectation, ...]:
        """Every answer cell with this student's expected value (made when asked)."""
        return tuple(c.with_value(value)
                     for c, value in zip(self.cells, self.values, strict=True))


@dataclass
class ClassKey:
    """A class's manifest: every student's expected answers and identity."""

    path: str
    class_seed: int
    fingerprint_names: tuple[str, ...]
    students: list[StudentKey]
    answer_key: str = ""
    """The answer key's file name beside the manifest ('' when the manifest names none)."""
    lang: str = "en"
    """The language the class was generated in (``class --lang``); verify speaks it."""
    rubric: Rubric = DEFAULT_RUBRIC
    """The points per block the class is graded by (the template's ``[rubric]``)."""
    by_id: dict[str, StudentKey] = field(default_factory=dict)
    by_file: dict[str, StudentKey] = field(default_factory=dict)
    by_fingerprint: dict[str, StudentKey] = field(default_factory=dict)
    by_variant: dict[str, StudentKey] = field(default_factory=dict)

    @property
    def graded_names(self) -> frozenset[str]:
        """The defined names verification reads: the answers, the identity and the
        given data the fingerprint covers."""
        names = {c.name for s in self.students[:1] for c in s.cells}
        return frozenset(names | set(IDENTITY_NAMES) | set(self.fingerprint_names))

    def __post_init__(self) -> None:
        for s in self.students:
            self.by_id[id_key(s.id)] = s
            self.by_file[Path(s.file).stem.casefold()] = s
            self.by_fingerprint.setdefault(s.fingerprint, s)
            self.by_variant.setdefault(s.variant_id, s)


def load_key(path: str | Path) -> ClassKey:
    """Read a class key (``manifest.json`` written by ``compass-workbook class``).

    Raises
    ------
    KeyFileError
    """
    path = Path(path)
    if path.is_dir():
        path = path / MANIFEST_NAME
    try:
        data = _read_manifest(path)
    except FileNotFoundError:
        raise KeyFileError(f"{path}: class key not found; give DIR/manifest.json") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise KeyFileError(f"{path}: not a readable class key ({one_line(exc)[:160]})") from None
    _validate_manifest(data, path)
    cells = []
    for a in data["answers"]:
        count = len(a["cells"])
        indices = a.get("indices") or range(count)
        formulas = a.get("formulas") or [""] * count
        cells.extend(Expectation(a["name"], int(i), a.get("quantity", ""), 0.0,
                                 a.get("sheet", ""), cell, a.get("equation", ""), str(formula))
                     for i, cell, formula in zip(indices, a["cells"], formulas, strict=True))
    shared = tuple(cells)
    names = [a["name"] for a in data["answers"]]
    students = []
    for s in data.pop("students"):
        values = [s["expected"][name] for name in names]
        if all(isinstance(v, array) for v in values):
            flat = array("d")
            for v in values:
                flat.extend(v)
        else:
            flat = tuple(x for v in values for x in v)
        students.append(StudentKey(str(s["id"]), str(s["name"]), str(s["file"]),
                                   str(s["variant_id"]), str(s.get("fingerprint", "")),
                                   flat, shared))
    lang = data.get("lang", "en")
    rubric = Rubric.from_dict(data["rubric"]) if "rubric" in data else DEFAULT_RUBRIC
    return ClassKey(str(path), int(data["class_seed"]),
                    tuple(data.get("fingerprint_names", ())), students,
                    str(data.get("answer_key", "")),
                    lang if lang in LANGUAGES else "en", rubric)


_STUDENTS_LINE = ' "students": [\n'


def _read_manifest(path: Path) -> object:
    """The parsed manifest: line by line where it is laid out as class runs write it (its
    students' list opened on a line of its own, one student a line), so a large class is
    never held as one text; any other layout (an earlier run's, a hand edit) whole."""
    with open(path, encoding="utf-8") as handle:
        head = []
        for line in handle:
            head.append(line)
            if line == _STUDENTS_LINE:
                break
        else:
            return json.loads("".join(head), object_hook=_compact_expected)
        students, more, rest = [], True, ""
        for line in handle:
            if line.startswith(" ]"):
                rest = line + handle.read()
                break
            entry = line.strip()
            if not (more and entry.startswith("{")):
                break
            more = entry.endswith(",")
            try:
                students.append(json.loads(entry.removesuffix(","),
                                           object_hook=_compact_expected))
            except json.JSONDecodeError:
                break
        if rest and not more:
            data = json.loads("".join(head) + rest, object_hook=_compact_expected)
            if isinstance(data, dict) and data.get("students") == []:
                data["students"] = students
                return data
    return json.loads(path.read_text(encoding="utf-8"), object_hook=_compact_expected)


def _compact_expected(obj: dict) -> dict:
    """While the manifest is parsed: a student's expected values that are all finite
    floats become an array of doubles at once, so a class's key never holds them all as
    objects (anything else is left as read, for the validation to judge)."""
    expected = obj.get("expected")
    if isinstance(expected, dict) and "id" in obj:
        for name, values in expected.items():
            if isinstance(values, list) and all(type(v) is float and math.isfinite(v)
                                                for v in values):
                expected[name] = array("d", values)
    return obj


_SHA256 = re.compile(r"[0-9a-f]{64}")
_CELL = re.compile(r"[A-Z]{1,3}[1-9][0-9]{0,6}")


def _plain_file_name(value: object) -> bool:
    """A file name inside the class folder: no folder part, no '..', no control character."""
    return (isinstance(value, str) and value not in ("", ".", "..") and "/" not in value
            and "\\" not in value and ":" not in value and value == one_line(value))


def _validate_manifest(data: object, path: Path) -> None:
    """Refuse, with one line, a manifest that is not what ``compass-workbook class`` writes:
    wrong types, a path outside the class folder, a malformed hash, expected values that
    are not finite numbers or text, a student's file named as the answer key, two ids
    equal after NFC normalisation.  Fields it does not know are allowed."""

    def refuse(where: str, what: str) -> NoReturn:
        raise KeyFileError(f"{path}: not a class key written by compass-workbook ({where}: "
                           f"{one_line(what)[:120]}); give the manifest.json the class run "
                           "wrote, or generate the class again")

    def is_text(value: object) -> bool:
        return isinstance(value, str)

    if not isinstance(data, dict) or data.get("format") != MANIFEST_FORMAT:
        refuse("format", "not the class manifest format")
    seed = data.get("class_seed")
    if not isinstance(seed, int) or isinstance(seed, bool):
        refuse("class_seed", "not a whole number")
    answer_key = data.get("answer_key", "")
    if answer_key != "" and not _plain_file_name(answer_key):
        refuse("answer_key", "not a file name inside the class folder")
    names = data.get("fingerprint_names", [])
    if not isinstance(names, list) or not all(is_text(n) for n in names):
        refuse("fingerprint_names", "not a list of defined names")
    schema = data.get("answers")
    if not isinstance(schema, list):
        refuse("answers", "not a list")
    lengths: dict[str, int] = {}
    for n, a in enumerate(schema):
        where = f"answers[{n}]"
        if not isinstance(a, dict) or not is_text(a.get("name")) or not a["name"]:
            refuse(where, "no defined name")
        for field_name in ("sheet", "quantity", "equation"):
            if not is_text(a.get(field_name, "")):
                refuse(f"{where}.{field_name}", "not text")
        cells, indices = a.get("cells"), a.get("indices")
        if not isinstance(cells, list) or not all(is_text(c) and _CELL.fullmatch(c) for c in cells):
            refuse(f"{where}.cells", "not a list of cell references")
        if indices is not None and (
                not isinstance(indices, list) or len(indices) != len(cells)
                or not all(isinstance(i, int) and not isinstance(i, bool) and i >= 0
                           for i in indices)):
            refuse(f"{where}.indices", "not one index per cell")
        formulas = a.get("formulas")
        if formulas is not None and (not isinstance(formulas, list) or len(formulas) != len(cells)
                                     or not all(is_text(f) for f in formulas)):
            refuse(f"{where}.formulas", "not one formula text per cell")
        lengths[a["name"]] = len(cells)
    if "rubric" in data:
        _validate_rubric(data["rubric"], refuse)
    students = data.get("students")
    if not isinstance(students, list) or not students:
        refuse("students", "no students")
    seen_ids: dict[str, int] = {}
    files: set[str] = set()
    for n, st in enumerate(students):
        where = f"students[{n}]"
        if not isinstance(st, dict):
            refuse(where, "not an object")
        for field_name in ("id", "name", "file", "variant_id"):
            if not is_text(st.get(field_name)) or not st[field_name]:
                refuse(f"{where}.{field_name}", "missing or not text")
        if not _plain_file_name(st["file"]) or not st["file"].lower().endswith(".xlsx"):
            refuse(f"{where}.file", "not an .xlsx file name inside the class folder")
        if st["file"].casefold() == str(answer_key).casefold():
            refuse(f"{where}.file", "the same file as the answer key")
        files.add(st["file"].casefold())
        if "sha256" in st and not (is_text(st["sha256"]) and _SHA256.fullmatch(st["sha256"])):
            refuse(f"{where}.sha256", "not a SHA-256 digest")
        if not is_text(st.get("fingerprint", "")):
            refuse(f"{where}.fingerprint", "not text")
        key = id_key(st["id"])
        if key in seen_ids:
            refuse(f"{where}.id", f"the same id as students[{seen_ids[key]}]")
        seen_ids[key] = n
        expected = st.get("expected")
        if not isinstance(expected, dict):
            refuse(f"{where}.expected", "not an object")
        for name, count in lengths.items():
            values = expected.get(name)
            if not isinstance(values, list | array) or len(values) != count:
                refuse(f"{where}.expected.{name}", f"not {count} values")
            for value in values:
                number = isinstance(value, int | float) and not isinstance(value, bool) \
                    and math.isfinite(value)
                if not (number or is_text(value)):
                    refuse(f"{where}.expected.{name}", f"{value!r} is not a finite number")


def _finite_points(value: object) -> bool:
    return (isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value) and value >= 0)


def _validate_rubric(rubric: object, refuse: Callable[[str, str], NoReturn]) -> None:
    """The rubric as the class run writes it: blocks of a key, defined names and points."""
    if not isinstance(rubric, dict) or not isinstance(rubric.get("blocks"), list):
        refuse("rubric", "not a table of blocks")
    if "other" in rubric and not _finite_points(rubric["other"]):
        refuse("rubric.other", "not a number of points >= 0")
    for n, block in enumerate(rubric["blocks"]):
        where = f"rubric.blocks[{n}]"
        if not isinstance(block, dict) or not isinstance(block.get("key"), str):
            refuse(where, "no block key")
        names = block.get("names")
        if not isinstance(names, list) or not all(isinstance(x, str) for x in names):
            refuse(f"{where}.names", "not a list of defined names")
        if not _finite_points(block.get("points")):
            refuse(f"{where}.points", "not a number of points >= 0")


def id_key(student_id: str) -> str:
    """How two student ids are compared: after NFC normalisation, without case."""
    return unicodedata.normalize("NFC", student_id).casefold()


def student_for_file(key: ClassKey, path: str | Path) -> StudentKey | None:
    """The student a file's name names (``101-Jiri-Novacek.ods``, ``101_…``), or None."""
    return _student_by_file_name(key, Path(path))


def _student_by_file_name(key: ClassKey, path: Path) -> StudentKey | None:
    stem = path.stem.casefold()
    for suffix in ("-checked", "-recalculated"):
        if stem.endswith(suffix):
            stem = stem[: -len(suffix)]
    if stem in key.by_file:
        return key.by_file[stem]
    from .safe_paths import safe_stem

    # A file renamed by a learning-management system keeps the id first ("17-…", "17_…").
    best = None
    for s in key.students:
        prefix = safe_stem(s.id).casefold()
        if stem == prefix or stem.startswith((prefix + "-", prefix + "_", prefix + " ")):
            if best is None or len(prefix) > len(safe_stem(best.id)):
                best = s
    return best


def match_student(key: ClassKey, path: Path, wb: Workbook,
                  identity: dict[str, str]) -> tuple[StudentKey, StudentKey, list[str]]:
    """(whose submission it is, whose data it holds, flags).

    ``identity`` is what `workbook.reading.submission.read_identity` found in ``wb``.

    Raises
    ------
    UnmatchedSubmissionError
        If neither the identity, the file name nor the swing data belong to a student.
    ForeignClassError
        If the identity's ``class_seed`` is not the key's, or if neither the swing data
        nor the variant id belong to a student (a workbook of another class: the ids of
        one roster are the same in every class, so an id or a file name proves nothing
        about the data).
    """
    _check_class_seed(key, path, identity)
    by_identity = key.by_id.get(id_key(identity.get("student_id", "")))
    by_file = _student_by_file_name(key, path)
    fingerprint = fingerprint_of(wb, key.fingerprint_names) if key.fingerprint_names else ""
    by_data = key.by_fingerprint.get(fingerprint) if fingerprint else None
    by_variant = key.by_variant.get(identity.get("variant_id", ""))
    owner = by_data or by_identity or by_variant or by_file
    submitter = by_file or by_identity or owner
    if submitter is None or owner is None:
        raise UnmatchedSubmissionError(
            f"{path.name}: cannot tell whose submission this is (no identity cell, file name "
            "or given data of this class); check the key, or rename the file <id>-<name>.xlsx"
        )
    if key.fingerprint_names and by_data is None and by_variant is None:
        raise ForeignClassError(
            f"{path.name}: matches no student of this class key (class seed "
            f"{key.class_seed}): neither its given data (δ, sensor readings) nor its variant id belong "
            "to a student; check it with the manifest.json of the class it came from"
        )
    flags = []
    if owner.id != submitter.id:
        flags.append(f"data of student {owner.id} ({owner.name})")
    if by_identity is not None and by_identity.id not in (submitter.id, owner.id):
        flags.append(f"identity cell says student {by_identity.id} ({by_identity.name})")
    if by_variant is not None and by_variant.id != owner.id:
        flags.append(f"variant id {by_variant.variant_id} is that of student {by_variant.id}")
    if "property_mismatch" in identity:
        flags.append(f"document property {identity['property_mismatch']} disagrees with its cell")
    if key.fingerprint_names and not fingerprint:
        flags.append(message("flag.data_changed", "en"))
    elif key.fingerprint_names and by_data is None:
        flags.append(message("flag.data_nobody", "en"))
    return submitter, owner, flags


def _check_class_seed(key: ClassKey, path: Path, identity: dict[str, str]) -> None:
    """Refuse a workbook whose ``class_seed`` cell names another class than the key's."""
    seed = identity.get("class_seed", "")
    if not seed:
        return
    try:  # a spreadsheet may save the seed 7 as "7.0"
        number = float(seed)
        same = math.isfinite(number) and number == key.class_seed
        if same or (math.isfinite(number) and number.is_integer()):
            seed = str(int(number))
    except (ValueError, OverflowError):
        same = False
    if not same:
        raise ForeignClassError(
            f"{path.name}: this workbook is from class seed {seed} but the key is for seed "
            f"{key.class_seed}; use that class's manifest.json"
        )
