"""Build the thesis workbook: `build_workbook(scenario) -> BuiltWorkbook`, `write_workbook`.

The sheets are made by the builders of `SHEETS`, in order; each receives the
`BuildContext` (workbook, ledger, the core's results) and writes its cells through
`workbook.writing.layout`, registering every formula with its expected value.  `SHEETS` is a
tuple that nothing changes; a workbook with another sheet is built from a new one::

    build_workbook(scenario, sheets=with_sheet(build_extra, after=build_comparison))

``mode='exercise'`` leaves every answer cell empty and marked for the student (their
defined names stay), writes the measured swing as plain values, hides A..G, leaves out
the sheets of `SOLUTION_ONLY` and puts the instructions on the first sheet.  ``identity`` (student id, variant id, …) is
written as custom document properties and as named text cells on the first sheet.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path

from openpyxl import Workbook
from openpyxl.packaging.custom import StringProperty

from compass.scenario import Scenario
from compass.solve import Results, solve
from compass.variants import load_template

from ..atomic import check_output_free
from ..errors import WorkbookError
from ..templates import DEFAULT_SCENARIO, shipped_path
from . import styles
from .i18n import LANGUAGES
from .layout import MODES, BuildContext
from .ledger import Ledger
from .recording import RecordingWorkbook
from .reproducible import save_workbook_reproducibly
from .sheets.azimuth import build_azimuth
from .sheets.calibration import build_calibration
from .sheets.comparison import build_comparison
from .sheets.errata import build_errata
from .sheets.methods import build_methods
from .sheets.parameters import build_parameters
from .sheets.readme import build_readme
from .sheets.scu import build_scu
from .sheets.swing import build_swing_sheets
from .sheets.turn import build_turn

__all__ = [
    "SheetBuilder",
    "SHEETS",
    "SOLUTION_ONLY",
    "with_sheet",
    "BuiltWorkbook",
    "build_workbook",
    "write_workbook",
    "build_file",
    "DEFAULT_TEMPLATE",
]

SheetBuilder = Callable[[BuildContext], None]

SHEETS: tuple[SheetBuilder, ...] = (
    build_readme,
    build_parameters,
    build_swing_sheets,
    build_comparison,
    build_methods,
    build_calibration,
    build_azimuth,
    build_scu,
    build_turn,
    build_errata,
)
"""The sheet builders, in the order of the sheets they make."""

SOLUTION_ONLY: set[SheetBuilder] = {build_methods}
"""Builders left out of an exercise: the Methods sheet judges every fit against the true
model (dev_A…dev_G), which an exercise hides, and its harmonic LINEST would print the
coefficients the student is to find."""

DEFAULT_TEMPLATE = shipped_path(DEFAULT_SCENARIO)


def with_sheet(builder: SheetBuilder, *, after: SheetBuilder | None = None,
               sheets: Sequence[SheetBuilder] = SHEETS) -> tuple[SheetBuilder, ...]:
    """``sheets`` with ``builder`` after ``after`` (default: at the end); ``sheets`` itself
    is left as it is.  ``builder`` already there: ``sheets`` unchanged."""
    if builder in sheets:
        return tuple(sheets)
    sheets = tuple(sheets)
    at = sheets.index(after) + 1 if after in sheets else len(sheets)
    return (*sheets[:at], builder, *sheets[at:])


@dataclass
class BuiltWorkbook:
    """A built workbook: the openpyxl object, its ledger and the core's results."""

    workbook: Workbook | RecordingWorkbook
    ledger: Ledger
    results: Results
    names: dict[str, str]
    """Every defined name → its reference, in creation order."""
    mode: str = "solution"
    lang: str = "en"
    cached: dict[str, dict[str, object]] | None = None
    """Sheet title → cell → the cached value of its formula (`BuildContext.cached`)."""


def build_workbook(scenario: Scenario, *, lang: str = "en", mode: str = "solution",
                   identity: Mapping[str, str] | None = None,
                   record: bool = False,
                   sheets: Sequence[SheetBuilder] = SHEETS) -> BuiltWorkbook:
    """Build the workbook of ``scenario``: every computed cell a formula, all in the ledger.

    Parameters
    ----------
    scenario : Scenario
        From `compass.scenario.load_scenario`.
    lang : {'en', 'cs'}
        Language of the labels.
    mode : {'solution', 'exercise'}
        'exercise' leaves the answer cells (ledger entries with ``answer=True``) empty.
    identity : mapping of str to str, optional
        Written as custom document properties and as defined-name text cells.
    record : bool
        Build into a `workbook.writing.recording.RecordingWorkbook` instead of an openpyxl
        workbook: the same ledger and cells, nothing to serialise (`workbook.writing.stamp`).
    sheets : sequence of builders
        `SHEETS` by default; `with_sheet` makes another.

    Raises
    ------
    WorkbookError
        For an unknown language or mode, or an identity key that is not a valid name.
    """
    if lang not in LANGUAGES:
        raise WorkbookError(f"language {lang!r} is not available; choose one of {', '.join(LANGUAGES)}")
    if mode not in MODES:
        raise WorkbookError(f"mode {mode!r} is unknown; choose one of {', '.join(MODES)}")
    results = solve(scenario, methods=mode != "exercise")  # exercises lack the Methods sheet
    if record:
        wb = RecordingWorkbook()
        wb.log.extend(_registered_styles())
    else:
        wb = Workbook()
        styles.register_styles(wb)
    ctx = BuildContext(wb, Ledger(), results, lang=lang, mode=mode,
                       identity=dict(identity) if identity else None)
    for builder in sheets:
        if not (ctx.exercise and builder in SOLUTION_ONLY):
            builder(ctx)
    wb.active = 0
    wb.properties.title = scenario.title
    wb.properties.creator = "compass-workbook"
    wb.properties.subject = "Compass compensation (P. Blahák, VUT FEKT Brno, 2008)"
    wb.properties.keywords = f"{scenario.name}; {mode}"
    for key, value in (ctx.identity or {}).items():
        wb.custom_doc_props.append(StringProperty(name=key, value=str(value)))
    # Recalculate on open all the same: the cached values are the core's, the engine's own
    # replace them (Excel's Protected View, which does not calculate, shows the cached ones).
    wb.calculation.fullCalcOnLoad = True
    return BuiltWorkbook(wb, ctx.ledger, results, ctx.names, mode, lang, ctx.cached)


@cache
def _registered_styles() -> tuple:
    """What `styles.register_styles` logs on a recording: the same for every build."""
    probe = RecordingWorkbook()
    styles.register_styles(probe)
    return tuple(probe.log)


def write_workbook(built: BuiltWorkbook, path: str | Path, *, force: bool = False) -> Path:
    """Save ``built`` to ``path`` reproducibly and atomically.

    Raises
    ------
    OutputExistsError
        If ``path`` exists and ``force`` is False (nothing is written).
    """
    return save_workbook_reproducibly(built.workbook, path, force=force, cached=built.cached)


def build_file(template: str | Path | None = None, output: str | Path | None = None, *,
               lang: str = "en", force: bool = False) -> tuple[Path, BuiltWorkbook]:
    """Load ``template`` (default `DEFAULT_TEMPLATE`), build it and write it.

    ``output`` defaults to ``./<scenario name>.xlsx``.  An existing output is refused
    before any work unless ``force``.

    Raises
    ------
    TemplateError
        If the template is missing or invalid (the message names the key).
    OutputExistsError
        If the output exists and ``force`` is False.
    """
    scenario = load_template(template if template is not None else DEFAULT_TEMPLATE)
    path = Path(output) if output is not None else Path(f"{scenario.name}.xlsx")
    if path.suffix.lower() != ".xlsx":
        raise WorkbookError(f"{path}: the workbook is an .xlsx file; give an output name "
                            "ending in .xlsx")
    check_output_free(path, force=force)
    built = build_workbook(scenario, lang=lang)
    return write_workbook(built, path, force=force), built
