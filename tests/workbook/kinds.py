"""The five kinds of workbook the project writes, written once per test session.

The thesis workbook in English and Czech, a student's exercise, the class's answer key
(from `make_class`) and an annotated copy of a submission: the exercise filled with the
solution's formulas as a student types them, saved by LibreOffice, checked by
`verify_submission` with one spoiled answer, annotated by `annotate_submission`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from compass.scenario import load_scenario
from tests.conftest import ROOT, THESIS_TEMPLATE
from workbook.classwork.classroom import make_class
from workbook.writing.build import BuiltWorkbook, build_workbook, write_workbook

CLASS_TEMPLATE = ROOT / "templates" / "class-exercise.toml"
ROSTER = "id;jméno\n101;Jiří Nováček\n"


@dataclass
class Written:
    path: Path
    built: BuiltWorkbook | None
    """The build behind the file (its ledger), or None for the answer key."""


def write_kinds(folder: Path) -> tuple[dict[str, Written], object]:
    """Thesis (en, cs), exercise and answer key in ``folder``; and the class made."""
    scenario = load_scenario(THESIS_TEMPLATE)
    kinds = {}
    for lang in ("en", "cs"):
        built = build_workbook(scenario, lang=lang)
        kinds[f"thesis-{lang}"] = Written(write_workbook(built, folder / f"thesis-{lang}.xlsx"),
                                          built)
    roster = folder / "roster.csv"
    roster.write_text(ROSTER, encoding="utf-8")
    klass = make_class(roster, CLASS_TEMPLATE, folder / "class", seed=17, quiet=True)
    member = klass.members[0]
    identity = {"student_id": member.student.id, "student_name": member.student.name,
                "variant_id": member.variant.variant_id, "class_seed": str(klass.class_seed)}
    kinds["exercise"] = Written(member.path, build_workbook(
        member.variant.scenario, mode="exercise", identity=identity))
    kinds["answer-key"] = Written(klass.answer_key, None)
    return kinds, klass


def write_annotated(klass, folder: Path) -> Path:
    """An annotated copy of the class's first exercise, filled, saved by LibreOffice and
    checked with one answer spoiled (needs LibreOffice)."""
    from tests.workbook.test_end_to_end import fill_like_a_student
    from workbook.classwork.annotate import annotate_submission
    from workbook.classwork.classkey import load_key
    from workbook.classwork.verify import verify_submission
    from workbook.recalc import recalculate

    member = klass.members[0]
    typed = fill_like_a_student(member.path, member.variant.scenario, folder / "typed.xlsx",
                                spoil={("reduction_24", 0): 1.5})
    (folder / "handed-in").mkdir()
    saved = recalculate(typed, folder / "handed-in" / member.path.name)
    report = verify_submission(saved, load_key(klass.manifest))
    return annotate_submission(report, folder / "annotated.xlsx")
