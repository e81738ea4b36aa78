"""The Parameters sheet: every input as a plain, named cell that the formulas read.

A student who changes ``dev_B`` here sees every swing, chart and metric follow.  The
number of headings and the trendline order shape the sheets (rows, LINEST width); they
are shown for reference and take effect when the workbook is built again.

In an exercise the values are given data (blue), and what would give an answer away is
hidden: A..G (the swing was measured with them), the attitude set-points and the field
(the answers pitch, roll, heading_magnetic, inclination_level, field_total_level).
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import styles
from ..layout import BuildContext

__all__ = ["build_parameters", "Parameter", "PARAMETERS", "PARAMETER_NAMES",
           "HIDDEN_IN_EXERCISE", "VARIANT_DATA"]


@dataclass(frozen=True)
class Parameter:
    """One input of the Parameters sheet: the defined name, its label ``param.{name}``, its
    unit, number format and equation, and where a scenario template keeps it (section,
    key and, for an x/y/z triple, the axis)."""

    group: str
    name: str
    unit: str
    number_kind: str
    equation: str
    section: str
    key: str
    axis: int | None = None

    def value_in(self, scenario) -> float | int:
        """This parameter's value in ``scenario`` (a `compass.scenario.Scenario`)."""
        if self.section == "deviation":
            return scenario.pi if self.key == "pi" else float(getattr(scenario.coefficients,
                                                                      self.key))
        value = getattr(getattr(scenario, self.section), self.key)
        return value if self.axis is None else value[self.axis]


def _triple(name: str, unit: str, equation: str, key: str) -> tuple[Parameter, ...]:
    return tuple(Parameter("sensor", f"{name}_{a}", unit, "field", equation, "sensor", key, i)
                 for i, a in enumerate("xyz"))


PARAMETERS = (
    *(Parameter("deviation", f"dev_{k}", "°", "deg", "5.4", "deviation", k) for k in "ABCDEFG"),
    Parameter("deviation", "pi_used", "", "matrix", "5.4", "deviation", "pi"),
    Parameter("swing", "order", "", "int", "6.8", "swing", "order"),
    Parameter("swing", "noise_std", "°", "deg", "", "swing", "noise_std_deg"),
    Parameter("swing", "noise_seed", "", "int", "", "swing", "seed"),
    Parameter("field", "field_total", "A/m", "field", "4.3", "field", "total_A_per_m"),
    Parameter("field", "inclination", "°", "deg", "2.1", "field", "inclination_deg"),
    Parameter("field", "declination", "°", "deg", "2.1", "field", "declination_deg"),
    Parameter("sensor", "supply_V", "V", "field", "tab. 4.1", "sensor", "supply_V"),
    Parameter("sensor", "sensitivity", "(mV/V)/(kA/m)", "field", "tab. 4.1", "sensor",
              "sensitivity_mV_per_V_per_kA_per_m"),
    *_triple("offset", "mV/V", "tab. 4.1", "offsets_mV_per_V"),
    *_triple("rel_sens", "", "4.3", "relative_sensitivity"),
    Parameter("sensor", "scu_gain", "V/V", "general", "", "sensor", "scu_gain"),
    Parameter("azimuth", "az_heading_set", "°", "deg", "4.6", "azimuth", "heading_deg"),
    Parameter("azimuth", "az_pitch_set", "°", "deg", "4.9", "azimuth", "pitch_deg"),
    Parameter("azimuth", "az_roll_set", "°", "deg", "4.13", "azimuth", "roll_deg"),
    Parameter("azimuth", "gravity", "m/s²", "field", "4.8", "azimuth", "g"),
)
"""The inputs of the Parameters sheet, in sheet order, grouped under ``param.group.{group}``:
what the builder writes and `workbook.classwork.rebuild` reads back into a scenario."""

PARAMETER_NAMES = tuple(p.name for p in PARAMETERS)
"""The defined names of the Parameters sheet, in sheet order."""

HIDDEN_IN_EXERCISE = {
    **{f"dev_{k}": "param.hidden" for k in "ABCDEFG"},
    "field_total": "param.hidden_azimuth", "inclination": "param.hidden_azimuth",
    "az_heading_set": "param.hidden_azimuth", "az_pitch_set": "param.hidden_azimuth",
    "az_roll_set": "param.hidden_azimuth",
}
"""Parameters an exercise leaves empty, each with the note that says why."""

VARIANT_DATA = ("noise_std", "declination", "sensitivity", "offset_x", "offset_y", "offset_z",
                "rel_sens_y", "rel_sens_z", "scu_gain")
"""Parameters a class template varies per student and an exercise shows: given data,
fingerprinted for copy detection."""

_TOOL_ONLY = {"noise_seed"}
"""Parameters that mean something to the tool's user only, left out of an exercise."""


def _model_check_rows(ctx: BuildContext, sh, row: int, model) -> int:
    """The model's field beside the printed one, and their difference as a live erratum."""
    sh.label(f"A{row}", "param.model_check", styles.NOTE, model=model.model,
             lat=model.latitude_deg, lon=model.longitude_deg,
             date=ctx.results.scenario.field.compared_date)
    sh.merge(f"A{row}:E{row}")
    row += 1
    for key, name, value, unit in (
            ("param.model_inclination", "inclination_model", model.inclination_deg, "°"),
            ("param.model_declination", "declination_model", model.declination_deg, "°"),
            ("param.model_total", "field_total_model", model.total_A_per_m, "A/m")):
        sh.label(f"A{row}", key)
        sh.value(f"B{row}", value, styles.GIVEN, "deg")
        sh.text(f"C{row}", unit, styles.LABEL)
        sh.text(f"D{row}", name, styles.EQUATION)
        sh.text(f"E{row}", model.model, styles.EQUATION)
        ctx.define(name, sh.ws, f"B{row}")
        row += 1
    sh.label(f"A{row}", "param.inclination_error")
    sh.formula(f"B{row}", "=inclination-inclination_model",
               ctx.results.scenario.field.inclination_deg - model.inclination_deg,
               quantity="angle", equation="2.1", name="inclination_error", role="computed",
               kind="deg")
    sh.text(f"C{row}", "°", styles.LABEL)
    sh.text(f"D{row}", "inclination_error", styles.EQUATION)
    sh.text(f"E{row}", "erratum text-2.2-inclination-63", styles.EQUATION)
    ctx.define("inclination_error", sh.ws, f"B{row}")
    return row + 1


def build_parameters(ctx: BuildContext) -> None:
    sc = ctx.results.scenario
    sh = ctx.new_sheet("parameters", ctx.t("sheet.parameters"))
    ws = sh.ws
    sh.label("A1", "param.title_exercise" if ctx.exercise else "param.title", styles.TITLE)
    if ctx.exercise:
        sh.label("A2", "param.subtitle_exercise", styles.SUBTITLE)
    else:
        sh.text("A2", f"{sc.title} — {sc.name}", styles.SUBTITLE)
    sh.header(4, 1, [ctx.t("param.quantity"), ctx.t("param.value"), ctx.t("param.unit"),
                     ctx.t("param.name"), ctx.t("param.note")])
    structural = "param.structural_exercise" if ctx.exercise else "param.structural"
    groups: dict[str, list[Parameter]] = {}
    for parameter in PARAMETERS:
        groups.setdefault(parameter.group, []).append(parameter)
    field = sc.field
    row = 5
    for group, items in groups.items():
        heading = f"param.group.{group}" + ("_exercise" if group == "azimuth" and ctx.exercise
                                             else "")
        sh.label(f"A{row}", heading, styles.HEADER)
        sh.merge(f"A{row}:E{row}")
        row += 1
        for parameter in items:
            name, kind, unit, equation = (parameter.name, parameter.number_kind, parameter.unit,
                                          parameter.equation)
            if ctx.exercise and name in _TOOL_ONLY:
                continue
            value = parameter.value_in(sc)
            sh.label(f"A{row}", f"param.{name}")
            hidden = HIDDEN_IN_EXERCISE.get(name) if ctx.exercise else None
            if hidden:
                sh.ws[f"B{row}"].style = styles.GIVEN
                sh.label(f"E{row}", hidden, styles.NOTE)
            else:
                sh.value(f"B{row}", value, styles.GIVEN if ctx.exercise else styles.INPUT, kind)
                note = ctx.t(structural) if name == "order" else ""
                sh.text(f"E{row}", ctx.eq(equation) + (f" — {note}" if note else ""),
                        styles.EQUATION)
            sh.text(f"C{row}", unit, styles.LABEL)
            sh.text(f"D{row}", name, styles.EQUATION)
            ctx.define(name, ws, f"B{row}", given=name in VARIANT_DATA)
            row += 1
        if group == "field" and field.model and not ctx.exercise:
            sh.label(f"A{row}", "param.field_model", styles.NOTE, model=field.model,
                     lat=field.latitude_deg, lon=field.longitude_deg, alt=field.altitude_km,
                     date=field.date)
            sh.merge(f"A{row}:E{row}")
            row += 1
        # Not in an exercise: the printed inclination it compares is hidden there (an
        # Azimuth answer), so the difference would be computed from an empty cell.
        if group == "field" and field.compared is not None and not ctx.exercise:
            row = _model_check_rows(ctx, sh, row, field.compared)
    sh.label(f"A{row}", "param.headings")
    sh.text(f"B{row}", ", ".join(str(n) for n in sc.swing.headings), styles.GIVEN)
    sh.label(f"E{row}", structural, styles.EQUATION)
    row += 2
    sh.label(f"A{row}", "param.footer_exercise" if ctx.exercise else "param.footer", styles.NOTE)
    sh.merge(f"A{row}:E{row + 2}")
    sh.height(row, 30)
    sh.widths({"A": 46, "B": 16, "C": 15, "D": 16, "E": 44})
    sh.page(f"A1:E{row + 2}", landscape=False, freeze="A5")
