"""The SCU sheet: the KMZ51 of table 4.1, the worked example of section 4.2.2, and the
three channels through the signal conditioning unit (offset removal, sensitivity
equalisation of eq. 4.3–4.4 in the correct form beside the printed one, amplification).

The field on each axis is the Azimuth sheet's body-frame reading, so the chain ends
where the DDU begins.
"""

from __future__ import annotations

from compass.sensor import KMZ51
from compass.solve import SCU_EXAMPLE_FIELD_A_PER_M, SCU_EXAMPLE_TARGET_MV

from .. import styles
from ..layout import BuildContext

__all__ = ["build_scu"]


def build_scu(ctx: BuildContext) -> None:
    scu = ctx.results.scu
    sh = ctx.new_sheet("scu", ctx.t("sheet.scu"))
    ws = sh.ws
    sh.label("A1", "scu.title", styles.TITLE)
    sh.label("A2", "scu.subtitle", styles.SUBTITLE)
    kmz = KMZ51()
    row = 4
    sh.header(row, 1, [ctx.t("scu.table41"), ctx.t("param.value"), ctx.t("param.unit")])
    row += 1
    table = [
        ("scu.axes", kmz.axes, ""),
        ("scu.package", kmz.package, ""),
        ("scu.supply", kmz.supply_V, "V"),
        ("scu.sensitivity", kmz.sensitivity_mV_per_V_per_kA_per_m, "(mV/V)/(kA/m)"),
        ("scu.offset", ctx.t("scu.offset_value", low=kmz.offset_min_mV_per_V,
                             high=kmz.offset_max_mV_per_V), "mV/V"),
        ("scu.range", ctx.t("scu.range_value", value=kmz.range_kA_per_m), "kA/m"),
        ("scu.coils", ctx.t("scu.yes"), ""),
    ]
    for key, value, unit in table:
        sh.label(f"A{row}", key)
        if isinstance(value, str):
            sh.text(f"B{row}", value, styles.GIVEN)
        else:
            sh.value(f"B{row}", value, styles.GIVEN, "general")
        sh.text(f"C{row}", unit, styles.LABEL)
        row += 1
    row += 1

    sh.label(f"A{row}", "scu.example", styles.HEADER)
    sh.merge(f"A{row}:F{row}")
    row += 1
    sh.label(f"A{row}", "scu.example_field")
    example_style = styles.GIVEN if ctx.exercise else styles.INPUT
    sh.value(f"B{row}", SCU_EXAMPLE_FIELD_A_PER_M, example_style, "field")
    sh.text(f"C{row}", "A/m", styles.LABEL)
    field_cell = f"B{row}"
    row += 1
    sh.label(f"A{row}", "scu.example_target")
    sh.value(f"B{row}", SCU_EXAMPLE_TARGET_MV, example_style, "field")
    sh.text(f"C{row}", "mV", styles.LABEL)
    target_cell = f"B{row}"
    row += 1
    examples = [
        ("scu.s_vcc", "scu_s_vcc", "=sensitivity*supply_V", scu.sensitivity_at_supply,
         "mV/(kA/m)", "tab. 4.1"),
        ("scu.amplitude", "scu_amplitude", f"=scu_s_vcc*{field_cell}/1000",
         scu.example_amplitude_mV, "mV", "4.2.2"),
        ("scu.gain_needed", "scu_gain_needed", f"={target_cell}/scu_amplitude",
         scu.example_gain, "V/V", "4.2.2"),
    ]
    for key, name, formula, expected, unit, where in examples:
        sh.label(f"A{row}", key)
        sh.formula(f"B{row}", formula, expected, quantity="voltage", equation=where, name=name,
                   kind="mV")
        sh.text(f"C{row}", unit, styles.LABEL)
        sh.text(f"D{row}", f"{ctx.eq(where)}  {name}", styles.EQUATION)
        ctx.define(name, ws, f"B{row}")
        row += 1
    row += 1

    sh.label(f"A{row}", "scu.chain", styles.HEADER)
    sh.merge(f"A{row}:F{row}")
    row += 1
    sh.header(row, 1, [ctx.t("az.quantity"), "x", "y", "z", ctx.t("param.unit"),
                       ctx.t("metric.equation")])
    row += 1
    cols = "BCD"

    def chain_row(key: str, name: str, formulas: list[str], expected, unit: str, equation: str,
                  quantity: str, kind: str = "mV", roles: tuple[str, ...] = ("answer",) * 3) -> None:
        nonlocal row
        sh.label(f"A{row}", key)
        for j in range(3):
            sh.formula(f"{cols[j]}{row}", formulas[j], expected[j], quantity=quantity,
                       equation=equation, name=name, index=j, kind=kind, role=roles[j])
        sh.text(f"E{row}", unit, styles.LABEL)
        sh.text(f"F{row}", f"{ctx.eq(equation)}  {name}", styles.EQUATION)
        ctx.define(name, ws, f"B{row}:D{row}")
        row += 1

    axes = "xyz"
    chain_row("scu.field", "scu_field", [f"=INDEX(field_body,1,{j + 1})" for j in range(3)],
              scu.field_A_per_m, "A/m", "4.18", "field", kind="field", roles=("computed",) * 3)
    # Channel x is the reference (relative sensitivity 1): its S_x would only repeat the
    # given S, so it is shown, not asked.
    chain_row("scu.channel_s", "scu_sensitivity",
              [f"=sensitivity*rel_sens_{a}" for a in axes], scu.sensitivity, "(mV/V)/(kA/m)",
              "4.3", "sensitivity", kind="field", roles=("computed", "answer", "answer"))
    chain_row("scu.offset_mV", "scu_offset", [f"=offset_{a}*supply_V" for a in axes],
              scu.offset_mV, "mV", "tab. 4.1", "voltage")
    chain_row("scu.bridge", "scu_bridge",
              [f"=INDEX(scu_sensitivity,1,{j + 1})*supply_V*INDEX(scu_field,1,{j + 1})/1000"
               f"+INDEX(scu_offset,1,{j + 1})" for j in range(3)],
              scu.bridge_mV, "mV", "tab. 4.1", "voltage")
    chain_row("scu.removed", "scu_removed",
              [f"=INDEX(scu_bridge,1,{j + 1})-INDEX(scu_offset,1,{j + 1})" for j in range(3)],
              scu.offset_removed_mV, "mV", "4.2.2", "voltage")
    chain_row("scu.equalised", "scu_equalised",
              [f"=INDEX(scu_removed,1,{j + 1})*INDEX(scu_sensitivity,1,1)"
               f"/INDEX(scu_sensitivity,1,{j + 1})" for j in range(3)],
              scu.equalised_mV, "mV", "4.4 (corr.)", "voltage")
    chain_row("scu.printed", "scu_printed",
              [f"=INDEX(scu_removed,1,{j + 1})*INDEX(scu_removed,1,1)"
               f"/INDEX(scu_removed,1,{j + 1})" for j in range(3)],
              scu.equalised_as_printed_mV, "mV", "4.4 (printed)", "voltage")
    chain_row("scu.amplified", "scu_amplified",
              [f"=scu_gain*INDEX(scu_equalised,1,{j + 1})" for j in range(3)],
              scu.amplified_mV, "mV", "4.2.2", "voltage")
    recovered = [f"INDEX(scu_amplified,1,{j + 1})/(scu_gain*INDEX(scu_sensitivity,1,1)"
                 f"*supply_V/1000)" for j in range(3)]
    # In an exercise the check stays empty until the amplified channels are filled in.
    chain_row("scu.recovered", "scu_recovered",
              [f'=IF(COUNT(scu_amplified)<3,"",{f})' if ctx.exercise else f"={f}"
               for f in recovered],
              scu.recovered_A_per_m, "A/m", "4.2.2", "field", kind="field",
              roles=("computed",) * 3)  # the given field b again: a check, not an answer
    row += 1
    sh.label(f"A{row}", "scu.note", styles.NOTE)
    sh.merge(f"A{row}:F{row + 2}")
    sh.height(row, 40)
    row += 3
    sh.widths({"A": 50, "B": 17, "C": 17, "D": 17, "E": 15, "F": 34})
    sh.page(f"A1:F{row}", landscape=False)
