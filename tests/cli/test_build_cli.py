"""``compass-workbook build`` and ``recalc``, run in-process through workbook.cli.main."""

from __future__ import annotations

import os

import openpyxl
import pytest

from tests.conftest import THESIS_TEMPLATE
from workbook.cli import main


def test_build_without_arguments_writes_thesis_2008(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["build"]) == 0
    assert "thesis-2008.xlsx" in capsys.readouterr().out
    wb = openpyxl.load_workbook(tmp_path / "thesis-2008.xlsx")
    assert "Swing 24" in wb.sheetnames and "coef_24" in wb.defined_names


def test_build_refuses_to_overwrite_without_force(tmp_path, capsys):
    out = tmp_path / "w.xlsx"
    out.write_bytes(b"keep me")
    assert main(["build", str(THESIS_TEMPLATE), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("Error: ") and err.count("\n") == 1 and "--force" in err
    assert out.read_bytes() == b"keep me"
    assert main(["build", str(THESIS_TEMPLATE), "-o", str(out), "--force"]) == 0
    assert openpyxl.load_workbook(out)["Swing 24"]["A1"].value


def test_an_unwritable_output_folder_is_one_error_line(tmp_path, monkeypatch, capsys):
    def refuse(*args, **kwargs):  # a folder without write permission (tests may run as root)
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr("workbook.atomic.tempfile.mkstemp", refuse)
    real_open = os.open
    monkeypatch.setattr("workbook.atomic.os.open",  # the unnamed file (O_TMPFILE) is refused too
                        lambda path, flags, *a: refuse() if flags & getattr(os, "O_TMPFILE", 0)
                        else real_open(path, flags, *a))
    out = tmp_path / "w.xlsx"
    assert main(["build", str(THESIS_TEMPLATE), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("Error: ") and err.count("\n") == 1 and "Permission denied" in err
    assert list(tmp_path.iterdir()) == []


def test_bad_template_is_one_error_line(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text('[scenario]\nname = "x"\n[deviation]\nB = "four"\n', encoding="utf-8")
    assert main(["build", str(bad), "-o", str(tmp_path / "x.xlsx")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("Error: ") and err.count("\n") == 1
    assert "[deviation] B" in err
    assert not (tmp_path / "x.xlsx").exists()


def test_missing_template(tmp_path, capsys):
    assert main(["build", str(tmp_path / "none.toml"), "-o", str(tmp_path / "x.xlsx")]) == 1
    assert "template not found" in capsys.readouterr().err


def test_build_in_czech(tmp_path):
    out = tmp_path / "cs.xlsx"
    assert main(["build", "--lang", "cs", "-o", str(out)]) == 0
    assert "Kompenzace 24" in openpyxl.load_workbook(out).sheetnames


def test_unknown_language_is_an_argparse_error(tmp_path):
    with pytest.raises(SystemExit) as stop:
        main(["build", "--lang", "de", "-o", str(tmp_path / "x.xlsx")])
    assert stop.value.code == 2


@pytest.mark.libreoffice
def test_recalc_writes_values(tmp_path, libreoffice, capsys):
    src = tmp_path / "t.xlsx"
    assert main(["build", "-o", str(src)]) == 0
    out = tmp_path / "t-values.xlsx"
    assert main(["recalc", str(src), "-o", str(out)]) == 0
    assert str(out) in capsys.readouterr().out
    wb = openpyxl.load_workbook(out, data_only=True)
    sheet, ref = wb.defined_names["efficiency_24"].attr_text.split("!")
    # thesis-results.csv: efficiency_percent 7.804528417 (appendix 2)
    assert wb[sheet.strip("'")][ref.replace("$", "")].value == pytest.approx(7.804528417, rel=1e-7)


def test_recalc_of_a_missing_file_is_one_error_line(tmp_path, capsys):
    assert main(["recalc", str(tmp_path / "none.xlsx")]) == 1
    assert capsys.readouterr().err.startswith("Error: ")


def test_an_output_that_is_not_xlsx_is_refused(tmp_path, capsys):
    out = tmp_path / "thesis.txt"
    assert main(["build", "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("Error:") and ".xlsx" in err[0]
    assert not out.exists()


def test_a_class_template_builds_and_plots_its_fixed_part(tmp_path, capsys):
    # docs/teaching-guide.md calls a class template a scenario template plus two tables.
    from tests.conftest import ROOT

    template = ROOT / "templates" / "class-exercise.toml"
    assert main(["build", str(template), "-o", str(tmp_path / "c.xlsx")]) == 0
    assert main(["plot", str(template), "-o", str(tmp_path / "c.png")]) == 0
    assert (tmp_path / "c.xlsx").stat().st_size > 0 and (tmp_path / "c.png").stat().st_size > 0
