"""What the core expects of a workbook checked without a class key.

With its Parameters sheet (dev_A … dev_G, pi_used, …, read by defined name as
`workbook.writing.sheets.parameters.PARAMETERS` lists them) the scenario is rebuilt
(`scenario_from_parameters`) and built again, and the ledger of that build gives the
answers.  An exercise hides its deviation coefficients, so its
answers are recomputed by the core from the file's own ψ and δ columns, named and
graded as `workbook.writing.sheets.swing`'s spec (`TABLE`, `COEFFICIENTS`, `METRICS`) says.
"""

from __future__ import annotations

from pathlib import Path

from openpyxl.workbook.workbook import Workbook

from ..errors import SubmissionError
from ..reading.submission import named_cells, named_value
from ..writing.quantities import TRENDLINE_DEGREE
from .grading import Expectation

__all__ = [
    "scenario_from_parameters",
    "expectations_from_workbook",
]


_INTEGER_KEYS = {"order", "seed"}
_MAX_HEADINGS = 360


def _swing_counts(wb: Workbook) -> list[int]:
    counts = []
    for name in wb.defined_names:
        if name.startswith("psi_") and name[4:].isdigit():
            counts.append(int(name[4:]))
    return sorted((n for n in counts if 0 < n <= _MAX_HEADINGS), reverse=True)


def scenario_from_parameters(wb: Workbook, path: Path):
    """The `Scenario` a workbook's Parameters sheet describes, read by defined name.

    Returns None when the deviation coefficients are not there (an exercise hides them).

    Raises
    ------
    SubmissionError
        If a parameter holds something that is not a valid number for the core.
    """
    from compass.errors import CompassError
    from compass.scenario import parse_scenario

    from ..writing.sheets.parameters import PARAMETERS

    values = {p.name: named_value(wb, p.name) for p in PARAMETERS}
    if any(not isinstance(values[f"dev_{k}"], int | float) or isinstance(values[f"dev_{k}"], bool)
           for k in "ABCDEFG"):
        return None
    data: dict[str, dict] = {"scenario": {"name": path.stem or "submission"}}
    triples: dict[str, list] = {}
    for parameter in PARAMETERS:
        value = values[parameter.name]
        if parameter.axis is not None:
            triples.setdefault(parameter.key, []).append(value)
            continue
        if value is None:
            continue
        if parameter.key in _INTEGER_KEYS and isinstance(value, float) and value.is_integer():
            value = int(value)
        data.setdefault(parameter.section, {})[parameter.key] = value
    for key, triple in triples.items():
        if all(v is not None for v in triple):
            data.setdefault("sensor", {})[key] = triple
    counts = _swing_counts(wb)
    if counts:
        data.setdefault("swing", {})["headings"] = counts
    try:
        return parse_scenario(data, source=str(path))
    except CompassError as exc:
        raise SubmissionError(f"{path.name}: the Parameters sheet cannot be used ({exc}); "
                              "correct the parameter named there") from None


def _expectations_from_data(wb: Workbook, path: Path) -> list[Expectation]:
    """Expected answers recomputed by the core from the file's own ψ and δ columns
    (an exercise, whose coefficients are hidden): eq. 6.8–6.14 per swing."""
    from compass.compensation import compensate
    from compass.errors import CompassError

    from ..writing.sheets.swing import COEFFICIENTS, METRICS, TABLE, THESIS_METRICS

    order_value = named_value(wb, "order")
    order = int(order_value) if isinstance(order_value, int | float) else 6
    out: list[Expectation] = []
    for n in _swing_counts(wb):
        psi_cells, delta_cells = named_cells(wb, f"psi_{n}"), named_cells(wb, f"delta_{n}")
        if psi_cells is None or delta_cells is None:
            continue
        psi = [c.value for _, _, c in psi_cells]
        delta = [c.value for _, _, c in delta_cells]
        if any(isinstance(v, bool) or not isinstance(v, int | float) for v in psi + delta):
            raise SubmissionError(f"{path.name}: the given ψ or δ of the {n}-heading swing are "
                                  "not all numbers; restore them from the original exercise")
        try:
            comp = compensate(psi, delta, order, reduce_order=True)
        except CompassError as exc:
            raise SubmissionError(f"{path.name}: the {n}-heading swing cannot be "
                                  f"compensated ({exc})") from None
        for column in TABLE:
            if column.role != "answer":
                continue
            for i, value in enumerate(comp.table.column(column.stem)):
                out.append(Expectation(f"{column.stem}_{n}", i, column.quantity, float(value)))
        padded = comp.coefficients_x6_first()
        for i in range(TRENDLINE_DEGREE - comp.order_used, TRENDLINE_DEGREE + 1):
            out.append(Expectation(f"{COEFFICIENTS.stem}_{n}", i, COEFFICIENTS.quantity,
                                   float(padded[i])))
        for metric in METRICS:
            if metric.stem in THESIS_METRICS:
                out.append(Expectation(f"{metric.stem}_{n}", 0, metric.quantity,
                                       metric.value(comp)))
    if not out:
        raise SubmissionError(f"{path.name}: no swing (defined names psi_N, delta_N) to check; "
                              "is it a compass-workbook workbook?")
    return out


def expectations_from_workbook(wb: Workbook, path: Path) -> tuple[list[Expectation], str]:
    """What the core expects in a workbook checked without a key, and against what.

    With its Parameters (dev_A … dev_G, pi_used, …) the scenario is rebuilt and built
    again, and every named cell of that build's ledger is expected ('core from the
    Parameters').  Without them (an exercise) the answers are recomputed from the
    file's own ψ and δ ('core from the swing data').
    """
    scenario = scenario_from_parameters(wb, path)
    if scenario is None:
        return _expectations_from_data(wb, path), "core from the swing data"
    from ..writing.build import build_workbook
    from ..writing.sheets.parameters import PARAMETER_NAMES

    built = build_workbook(scenario, mode="solution")
    parameters = set(PARAMETER_NAMES)
    out = [Expectation(e.name, e.index, e.quantity, e.expected, e.sheet, e.cell, e.equation,
                       e.formula)
           for e in built.ledger
           if e.name and e.name not in parameters and not isinstance(e.expected, str)]
    return out, "core from the Parameters"
