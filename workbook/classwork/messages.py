"""What ``verify`` says, in English and Czech: the terminal report, the Checked sheet, comments.

Texts are data (`MESSAGES`: key → (English, Czech), `PLURALS`: the forms of a counted
word); `message(key, lang, **values)` formats one, `count(n, word, lang)` says "25 cells" /
"25 buněk", and `number(x, lang)` writes a number for prose (a decimal comma in Czech).
The JSON report and the gradebook's columns keep their English keys whatever the language.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence

from ..writing.i18n import LABELS

__all__ = ["MESSAGES", "PLURALS", "message", "count", "number", "percent", "reason_text",
           "flag_text", "skip_text", "error_text", "equation_text", "workbook_language", "consistent_reason"]

MESSAGES: dict[str, tuple[str, str]] = {
    # the terminal report
    "report.head": ("{file}: {student}: {points}/{max} points ({percent} %), {right} right, "
                    "{wrong} wrong, {missing} missing",
                    "{file}: {student}: {points}/{max} bodů ({percent} %), správně {right}, "
                    "chybně {wrong}, chybí {missing}"),
    "report.head_consistent": (", {consistent} consistent", ", konzistentně {consistent}"),
    "report.error": ("{file}: ERROR {error}", "{file}: CHYBA {error}"),
    "report.recalculated": ("recalculated in LibreOffice", "přepočteno v LibreOffice"),
    "report.read_from": ("read from .{kind}", "načteno z .{kind}"),
    "report.flag": ("  FLAG {flag}", "  POZOR {flag}"),
    "report.withheld": ("  points withheld (flagged): would be {points}/{max}; pass "
                        "--accept-flagged to count them",
                        "  body zadrženy, protože je soubor označen (jinak {points}/{max}); "
                        "započítáte je volbou --accept-flagged"),
    "report.no_identity": ("(no student identity)", "(bez identity studenta)"),
    "status.wrong": ("wrong", "chybně"),
    "status.missing": ("missing", "chybí"),
    "status.right": ("right", "správně"),
    "status.consistent": ("consistent", "konzistentní"),
    "report.cell_wrong": ("expected {expected}, found {found}",
                          "očekáváno {expected}, nalezeno {found}"),
    "report.largest_error": ("largest error {error}", "největší odchylka {error}"),
    "report.empty": ("empty", "nevyplněno"),
    "report.block_points": ("{points}/{max} points", "{points}/{max} bodů"),
    # follow-through (workbook.classwork.followthrough): "consistent with your …" names what an error
    # was carried forward from; the Czech phrase is in the instrumental case
    "consistent.with": ("consistent with your {what}", "shodné s {what}"),
    "consistent.own": ("consistent with your own values", "shodné s vašimi hodnotami"),
    "consistent.and": (" and ", " a "),
    "your.coef": ("coefficients", "vašimi koeficienty"),
    "your.K": ("K column", "vaším sloupcem K"),
    "your.y": ("y column", "vaším sloupcem y"),
    "your.L": ("L column", "vaším sloupcem L"),
    "your.dk": ("δk column", "vaším sloupcem δk"),
    "your.dk2": ("δk² column", "vaším sloupcem δk²"),
    "your.total_error": ("total error δc", "vaší celkovou chybou δc"),
    "your.variance": ("variance", "vaším rozptylem"),
    "your.std_dev": ("standard deviation σ", "vaší směrodatnou odchylkou σ"),
    "your.efficiency": ("efficiency η", "vaší účinností η"),
    "your.angles": ("angles", "vašimi úhly"),
    "your.matrices": ("matrices", "vašimi maticemi"),
    "your.h": ("h vector", "vaším vektorem h"),
    "your.heading": ("heading", "vaším kurzem"),
    "your.scu": ("SCU values", "vašimi hodnotami SCU"),
    "your.name": ("{name}", "vaší hodnotou {name}"),
    # the flags, as classkey and verify write them (English) and in Czech
    "flag.data_of": ("data of student {id} ({name})", "data studenta {id} ({name})"),
    "flag.identity_says": ("identity cell says student {id} ({name})",
                           "buňka s identitou uvádí studenta {id} ({name})"),
    "flag.variant_of": ("variant id {variant} is that of student {id}",
                        "varianta {variant} patří studentovi {id}"),
    "flag.property": ("document property {key} disagrees with its cell",
                      "vlastnost dokumentu {key} nesouhlasí s buňkou"),
    "flag.data_changed": ("the given data (δ, sensor readings) were changed or removed",
                          "zadaná data (δ, údaje senzorů) byla změněna nebo odstraněna"),
    "flag.data_nobody": ("the given data (δ, sensor readings) match no student of the class",
                         "zadaná data (δ, údaje senzorů) nepatří žádnému studentovi třídy"),
    "flag.several_files": ("several files for student {id}: {files}",
                           "více souborů studenta {id}: {files}"),
    "flag.untouched": ("no answers filled in", "nevyplněna žádná odpověď"),
    "flag.handed_in_by": ("their data were handed in by student {id} ({name}) in {file}",
                          "jeho data odevzdal i student {id} ({name}) v souboru {file}"),
    # why a file could not be checked, as the reader and verify write it (English), the
    # common faults in Czech ("{detail}" stays as the file or the library said it)
    "error.damaged": ("the zip archive is damaged or truncated ({detail}); save the workbook "
                      "again and resubmit the complete file",
                      "archiv zip je poškozený nebo neúplný ({detail}); uložte sešit znovu a "
                      "odevzdejte celý soubor"),
    "error.empty": ("the file is empty (0 bytes); save the workbook again in Excel or "
                    "LibreOffice and resubmit it",
                    "soubor je prázdný (0 bajtů); uložte sešit znovu v Excelu nebo LibreOffice "
                    "a odevzdejte ho znovu"),
    "error.no_file": ("no such file; check the path", "soubor neexistuje; zkontrolujte cestu"),
    "error.text": ("not an Excel workbook (a text file); open it in Excel or LibreOffice and "
                   "save it as Excel Workbook (.xlsx)",
                   "není to sešit Excelu (je to textový soubor); otevřete ho v Excelu nebo "
                   "LibreOffice a uložte jako sešit Excelu (.xlsx)"),
    "error.not_zip": ("not an Excel workbook (not a zip archive); open it in Excel or "
                      "LibreOffice and save it as Excel Workbook (.xlsx)",
                      "není to sešit Excelu (není to archiv zip); otevřete ho v Excelu nebo "
                      "LibreOffice a uložte jako sešit Excelu (.xlsx)"),
    "error.pdf": ("a PDF document, not an Excel workbook; hand in the .xlsx workbook itself, "
                  "not a printout of it",
                  "dokument PDF, ne sešit Excelu; odevzdejte samotný sešit .xlsx, ne jeho tisk"),
    "error.xls": ("an old Excel 97-2003 file (.xls), not an .xlsx; open it and save it as "
                  "Excel Workbook (.xlsx)",
                  "starý soubor Excelu 97-2003 (.xls), ne .xlsx; otevřete ho a uložte jako "
                  "sešit Excelu (.xlsx)"),
    "error.password": ("the workbook is password-protected (encrypted); open it, remove the "
                       "password (File > Info > Protect Workbook) and save again",
                       "sešit je chráněný heslem (zašifrovaný); otevřete ho, odstraňte heslo "
                       "(Soubor > Informace > Zamknout sešit) a uložte ho znovu"),
    "error.ods": ("an OpenDocument spreadsheet ({kind}) named like an .xlsx, not an .xlsx; "
                  "open it in LibreOffice and save it as Excel 2007-365 (.xlsx)",
                  "tabulka OpenDocument ({kind}) pojmenovaná jako .xlsx, ne .xlsx; otevřete ji "
                  "v LibreOffice a uložte jako Excel 2007-365 (.xlsx)"),
    "error.not_workbook": ("a zip archive but not an Excel workbook (no [Content_Types].xml); "
                           "open the original in a spreadsheet and save it as .xlsx",
                           "archiv zip, ale ne sešit Excelu (chybí [Content_Types].xml); "
                           "otevřete originál v tabulkovém procesoru a uložte ho jako .xlsx"),
    "error.no_workbook": ("a zip archive without the workbook ({part} is missing); open the "
                          "original in a spreadsheet and save it as .xlsx",
                          "archiv zip bez sešitu (chybí {part}); otevřete originál v tabulkovém "
                          "procesoru a uložte ho jako .xlsx"),
    "error.malformed": ("malformed XML in {part} ({detail}); open it in Excel or LibreOffice "
                        "and save it again",
                        "poškozené XML v části {part} ({detail}); otevřete sešit v Excelu nebo "
                        "LibreOffice a uložte ho znovu"),
    "error.uncalculated": ("formulas without computed values (saved by a program, never by a "
                           "spreadsheet); open it in Excel or LibreOffice, save it and check it "
                           "again, or install LibreOffice (libreoffice-calc-nogui) to "
                           "recalculate it",
                           "vzorce bez vypočtených hodnot (soubor uložil program, nikdy "
                           "tabulkový procesor); otevřete ho v Excelu nebo LibreOffice, uložte "
                           "a zkontrolujte znovu, nebo nainstalujte LibreOffice "
                           "(libreoffice-calc-nogui), které ho přepočte"),
    "error.unmatched": ("cannot tell whose submission this is (no identity cell, file name or "
                        "given data of this class); check the key, or rename the file "
                        "<id>-<name>.xlsx",
                        "nelze určit, čí je to odevzdání (žádná buňka s identitou, jméno "
                        "souboru ani zadaná data této třídy); zkontrolujte klíč, nebo soubor "
                        "přejmenujte na <id>-<jméno>.xlsx"),
    "error.other_seed": ("this workbook is from class seed {seed} but the key is for seed "
                         "{key_seed}; use that class's manifest.json",
                         "sešit je ze třídy se semínkem {seed}, ale klíč patří semínku "
                         "{key_seed}; použijte manifest.json té třídy"),
    "error.other_class": ("matches no student of this class key (class seed {seed}): neither "
                          "its given data (δ, sensor readings) nor its variant id belong to a "
                          "student; check it with the manifest.json of the class it came from",
                          "nepatří žádnému studentovi tohoto klíče (semínko třídy {seed}): ani "
                          "jeho zadaná data (δ, údaje senzorů), ani varianta nepatří žádnému "
                          "studentovi; zkontrolujte ho s manifest.json třídy, ze které pochází"),
    "error.time": ("checking it took more than {seconds} s and was stopped; an exercise is "
                   "checked in milliseconds, so hand in a fresh copy",
                   "kontrola trvala déle než {seconds} s a byla zastavena; cvičení se "
                   "kontroluje v milisekundách, odevzdejte proto novou kopii"),
    "error.memory": ("checking it needed more than {megabytes} MB and was stopped; an "
                     "exercise needs a few MB, so hand in a fresh copy",
                     "kontrola potřebovala víc než {megabytes} MB a byla zastavena; cvičení "
                     "potřebuje několik MB, odevzdejte proto novou kopii"),
    "error.unexpected": ("could not be checked ({detail}); open it in Excel or LibreOffice, "
                         "save it and hand it in again",
                         "nelze zkontrolovat ({detail}); otevřete ho v Excelu nebo LibreOffice, "
                         "uložte a odevzdejte znovu"),
    # the class summary at the end of a run
    "summary.title": ("Summary", "Přehled"),
    "summary.student": ("student", "student"),
    "summary.points": ("points", "body"),
    "summary.status": ("status", "stav"),
    # (Czech with a colon: "ze 2", "z 5" and the plural forms need no care then)
    "summary.files": ("{checked} of {total} files checked",
                      "zkontrolováno souborů: {checked}/{total}"),
    "summary.flagged": ("{count} flagged", "označeno: {count}"),
    "summary.no_submission": ("{count} without a submission", "bez odevzdání: {count}"),
    "summary.gradebook": ("gradebook {path}", "hodnocení: {path}"),
    "summary.moodle": ("Moodle import {path}", "import do Moodlu: {path}"),
    "summary.annotated": ("{count} annotated copies (*-checked.xlsx)",
                          "opravené kopie (*-checked.xlsx): {count}"),
    "summary.skipped": ("{file}: skipped, {why}", "{file}: přeskočeno, {why}"),
    "skip.annotated": ("an annotated copy written by verify --annotate",
                       "opravená kopie zapsaná příkazem verify --annotate"),
    "skip.answer_key": ("the class's answer key", "klíč správných odpovědí třídy"),
    "grade.ok": ("ok", "v pořádku"),
    "grade.no_submission": ("no submission", "neodevzdáno"),
    "grade.flagged": ("flagged", "označeno"),
    "grade.withheld": ("points withheld, would be {points}/{max}",
                       "body zadrženy, jinak {points}/{max}"),
    "grade.error": ("error", "chyba"),
    # the comments on the cells of the annotated copy
    "comment.wrong_text": ("Wrong: not the expected text{equation}.",
                           "Chybně: není to očekávaný text{equation}."),
    "comment.wrong_relative": ("Wrong: not within {rel} % of the expected value{equation}.",
                               "Chybně: hodnota neleží v rozmezí {rel} % očekávané "
                               "hodnoty{equation}."),
    "comment.wrong_relative_floor": ("Wrong: neither within {rel} % of the expected value nor "
                                     "within ±{abs} of it{equation}.",
                                     "Chybně: hodnota neleží ani v rozmezí {rel} % očekávané "
                                     "hodnoty, ani v rozmezí ±{abs} od ní{equation}."),
    "comment.wrong_absolute": ("Wrong: not within ±{abs} of the expected value{equation}.",
                               "Chybně: hodnota neleží v rozmezí ±{abs} od očekávané "
                               "hodnoty{equation}."),
    "comment.equation": (" ({equation})", " ({equation})"),
    "eq.plain": ("eq. {n}", "rov. {n}"),
    "eq.printed": ("eq. {n} as printed", "rov. {n} ve vytištěném tvaru"),
    "eq.corrected": ("eq. {n} corrected", "opravená rov. {n}"),
    "eq.section": ("section {n}", "kap. {n}"),
    "eq.step": ("{text}, step {step}", "{text}, krok {step}"),
    "comment.consistent": ("Not the key's value, but {reason}: full points{equation}.",
                           "Číslo se liší od klíče, ale je {reason}: plný počet bodů{equation}."),
    "comment.missing": ("Missing: {why}{equation}.", "Chybí: {why}{equation}."),
    "comment.empty": ("the cell is empty", "buňka je prázdná"),
    "comment.holds": ("the cell holds {what}", "buňka obsahuje {what}"),
    "comment.number_expected": ("; a number is expected", "; očekává se číslo"),
    # why a cell is missing: as a report says it, and as "the cell holds …" (Czech accusative)
    "reason.error_value": ("error value {value}", "chybová hodnota {value}"),
    "holds.error_value": ("error value {value}", "chybovou hodnotu {value}"),
    "reason.text": ("text {text}, not a number", "text {text}, ne číslo"),
    "holds.text": ("text {text}, not a number", "text {text}, ne číslo"),
    "reason.logical": ("a logical value ({value}), not a number",
                       "logická hodnota ({value}), ne číslo"),
    "holds.logical": ("a logical value ({value}), not a number",
                      "logickou hodnotu ({value}), ne číslo"),
    "reason.not_finite": ("not a finite number ({value})",
                          "nekonečná nebo neplatná hodnota ({value})"),
    "reason.not_number": ("not a number ({kind})", "není číslo ({kind})"),
    "reason.name_not_found": ("defined name {name} not found",
                              "definovaný název {name} v sešitu chybí"),
    "reason.outside": ("outside the range of {name}", "mimo oblast názvu {name}"),
    # the Checked sheet
    "sheet.checked": ("Checked", "Kontrola"),
    "checked.title": ("Checked by compass-workbook verify", "Zkontrolováno programem compass-workbook verify"),
    "checked.file": ("File", "Soubor"),
    "checked.student": ("Student", "Student"),
    "checked.score": ("Score", "Výsledek"),
    "checked.score_text": ("{points}/{max} points ({percent} %)", "{points}/{max} bodů ({percent} %)"),
    "checked.read_from": ("Read from", "Načteno z"),
    "checked.colours": ("Colours", "Barvy"),
    "checked.red": ("red", "červená"),
    "checked.red_means": ("wrong: outside the tolerance", "chybně: mimo povolenou odchylku"),
    "checked.yellow": ("yellow", "žlutá"),
    "checked.no_colour": ("no colour", "bez barvy"),
    "checked.consistent_means": ("consistent: computed right from your own values, full points",
                                 "konzistentní: správně spočteno z vašich hodnot, plný počet "
                                 "bodů"),
    "checked.yellow_means": ("missing: empty, text or an error value",
                             "chybí: prázdná buňka, text nebo chybová hodnota"),
    "checked.comments": ("Each marked cell has a comment saying why.",
                         "U každé označené buňky je komentář s vysvětlením."),
    "checked.name": ("Defined name", "Definovaný název"),
    "checked.block": ("Block", "Blok"),
    "checked.range": ("Cells", "Buňky"),
    "checked.max_points": ("of", "z"),
}
"""Message key → (English, Czech), formatted with ``str.format``."""

PLURALS: dict[str, tuple[tuple[str, str], tuple[str, str, str]]] = {
    "cell": (("cell", "cells"), ("buňka", "buňky", "buněk")),
    "file": (("file", "files"), ("soubor", "soubory", "souborů")),
    "wrong": (("wrong", "wrong"), ("chybná", "chybné", "chybných")),
    "missing": (("missing", "missing"), ("chybějící", "chybějící", "chybějících")),
    "right": (("right", "right"), ("správná", "správné", "správných")),
    "consistent": (("consistent", "consistent"),
                   ("konzistentní", "konzistentní", "konzistentních")),
}
"""A counted word: (English singular, plural), (Czech 1, 2–4, 5 and more)."""


def message(key: str, lang: str = "en", **values: object) -> str:
    """The message ``key`` in ``lang``, formatted with ``values``."""
    en, cs = MESSAGES[key]
    text = cs if lang == "cs" and cs else en
    return text.format(**values) if values else text


def count(n: int, word: str, lang: str = "en") -> str:
    """'1 cell', '25 cells'; '1 buňka', '3 buňky', '25 buněk'."""
    en, cs = PLURALS[word]
    if lang == "cs":
        form = cs[0] if n == 1 else cs[1] if 2 <= n <= 4 else cs[2]
    else:
        form = en[0] if n == 1 else en[1]
    return f"{n} {form}"


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def number(value: float, lang: str = "en", digits: int = 10) -> str:
    """A number for prose: ``digits`` significant digits, 1·10⁻⁹ for the very small or
    large, a decimal comma in Czech."""
    if not isinstance(value, int | float) or isinstance(value, bool) or not math.isfinite(value):
        return str(value)
    text = f"{value:.{digits}g}"
    if "e" in text:
        mantissa, exponent = text.split("e")
        text = f"{mantissa}·10{str(int(exponent)).translate(_SUPERSCRIPT)}"
    return text.replace(".", ",") if lang == "cs" else text


def percent_value(value: float) -> float:
    """A percentage to one decimal, where only full marks are 100 (99.96 is 99.9, not a
    rounded-up 100.0): the gradebook's column and the report's text alike."""
    shown = round(value, 1)
    return 99.9 if shown == 100.0 and value < 100.0 else shown


def percent(value: float, lang: str = "en") -> str:
    """`percent_value` as text: '99.5' / '99,5'."""
    text = f"{percent_value(value):.1f}"
    return text.replace(".", ",") if lang == "cs" else text


_CZECH_SHEETS = {LABELS[key][1] for key in ("sheet.parameters", "sheet.comparison",
                                             "sheet.azimuth")}
_ENGLISH_SHEETS = {LABELS[key][0] for key in ("sheet.parameters", "sheet.comparison",
                                               "sheet.azimuth")}


def workbook_language(sheetnames: list[str]) -> str:
    """The language a workbook was built in, told by its sheet titles; '' when unknown."""
    names = set(sheetnames)
    if names & _CZECH_SHEETS:
        return "cs"
    if names & _ENGLISH_SHEETS:
        return "en"
    return ""



_REASONS = (
    (re.compile(r"error value (?P<value>.+)"), "error_value"),
    (re.compile(r"text (?P<text>.+), not a number"), "text"),
    (re.compile(r"a logical value \((?P<value>.+)\), not a number"), "logical"),
    (re.compile(r"not a finite number \((?P<value>.+)\)"), "not_finite"),
    (re.compile(r"not a number \((?P<kind>.+)\)"), "not_number"),
    (re.compile(r"defined name (?P<name>\S+) not found"), "name_not_found"),
    (re.compile(r"outside the range of (?P<name>\S+)"), "outside"),
)
_FLAGS = (
    (re.compile(r"data of student (?P<id>.+?) \((?P<name>.*)\)"), "data_of"),
    (re.compile(r"identity cell says student (?P<id>.+?) \((?P<name>.*)\)"), "identity_says"),
    (re.compile(r"variant id (?P<variant>\S+) is that of student (?P<id>.+)"), "variant_of"),
    (re.compile(r"document property (?P<key>\S+) disagrees with its cell"), "property"),
    (re.compile(re.escape(MESSAGES["flag.data_changed"][0])), "data_changed"),
    (re.compile(re.escape(MESSAGES["flag.data_nobody"][0])), "data_nobody"),
    (re.compile(r"\S+ files for student (?P<id>.+?): (?P<files>.+)"), "several_files"),
    (re.compile(r"no answers filled in"), "untouched"),
    (re.compile(r"their data were handed in by student (?P<id>.+?) \((?P<name>.*)\) in "
                r"(?P<file>.+)"), "handed_in_by"),
)


def _translated(text: str, lang: str, patterns, prefix: str) -> str | None:
    for pattern, key in patterns:
        found = pattern.fullmatch(text)
        if found and f"{prefix}.{key}" in MESSAGES:
            return message(f"{prefix}.{key}", lang, **found.groupdict())
    return None


def _pattern_of(english: str) -> re.Pattern[str]:
    """The English text of a message, its ``{fields}`` as named groups."""
    parts = re.split(r"\{(\w+)\}", english)
    return re.compile("".join(re.escape(part) if i % 2 == 0 else f"(?P<{part}>.+?)"
                              for i, part in enumerate(parts)))


_ERRORS = tuple((_pattern_of(en), key) for key, (en, _) in MESSAGES.items()
                if key.startswith("error."))


def error_text(error: str, lang: str = "en") -> str:
    """Why a file could not be checked (the English one-line error, its file name first)
    in ``lang``: each fault `MESSAGES` knows (``error.*``) said in that language, the file
    name and any other text left as they are."""
    if lang == "en":
        return error
    for pattern, key in _ERRORS:
        error = pattern.sub(lambda found, key=key: message(key, lang, **found.groupdict()),
                            error)
    return error


def reason_text(reason: str, lang: str = "en", *, held: bool = False) -> str:
    """Why a cell is missing (`workbook.classwork.grading`'s English reason) in ``lang``; with
    ``held`` as the object of "the cell holds …" ('' when the reason is not of that kind)."""
    if reason == "empty":
        return "" if held else message("report.empty", lang)
    found = _translated(reason, lang, _REASONS, "holds" if held else "reason")
    return found if found is not None else ("" if held else reason)


_SKIPS = (
    (re.compile(r"an annotated copy written by verify --annotate"), "annotated"),
    (re.compile(r"the class's answer key"), "answer_key"),
)


def skip_text(why: str, lang: str = "en") -> str:
    """Why verify skipped a file (`workbook.classwork.verify`'s English reason) in ``lang``."""
    found = _translated(why, lang, _SKIPS, "skip") if lang != "en" else None
    return found if found is not None else why


def flag_text(flag: str, lang: str = "en") -> str:
    """A flag (English, as the JSON report keeps it) in ``lang``."""
    if lang == "en":
        return flag
    found = _translated(flag, lang, _FLAGS, "flag")
    return found if found is not None else flag


_EQUATION = re.compile(r"(?P<n>\d+(?:\.\d+)*(?:–\d+(?:\.\d+)*)?)(?: step (?P<step>\d+))?"
                       r"(?: \((?P<how>printed|corr\.)\))?")


def equation_text(equation: str, lang: str = "en") -> str:
    """A ledger's equation reference for prose: '6.14 (printed)' → 'eq. 6.14 as printed' /
    'rov. 6.14 ve vytištěném tvaru'; '4.2.2' → 'section 4.2.2'; 'tab. 4.1' as it is."""
    out = []
    for part in equation.split(", "):
        found = _EQUATION.fullmatch(part)
        if found is None:
            out.append(part)
            continue
        n, step, how = found["n"], found["step"], found["how"]
        if how is not None:
            text = message("eq.printed" if how == "printed" else "eq.corrected", lang, n=n)
        elif n.count(".") >= 2 and "–" not in n:
            text = message("eq.section", lang, n=n)
        else:
            text = message("eq.plain", lang, n=n)
        out.append(message("eq.step", lang, text=text, step=step) if step else text)
    return ", ".join(out)


_WORD_BY_NAME = {
    "coef": "coef", "K": "K", "y": "y", "L": "L", "dk": "dk", "dk2": "dk2",
    "total_error": "total_error", "variance": "variance", "std_dev": "std_dev",
    "efficiency": "efficiency", "pitch": "angles", "roll": "angles", "roll_level": "angles",
    "A_pitch": "matrices", "A_roll": "matrices", "A_matrix": "matrices",
    "C_matrix": "matrices", "CA_check": "matrices", "field_level": "h",
    "heading_magnetic": "heading",
}


def consistent_reason(upstream: Sequence[str], lang: str = "en") -> str:
    """'consistent with your coefficients' (Czech: 'shodné s vašimi koeficienty') for
    the defined names an error was carried forward from."""
    words: list[str] = []
    for name in upstream:
        stem, _, tail = name.rpartition("_")
        prefix = stem if tail.isdigit() and stem else name
        key = _WORD_BY_NAME.get(prefix) or ("scu" if prefix.startswith("scu_") else "")
        word = (message(f"your.{key}", lang) if key
                else message("your.name", lang, name=name))
        if word not in words:
            words.append(word)
    if not words:
        return message("consistent.own", lang)
    return message("consistent.with", lang, what=message("consistent.and", lang).join(words))
