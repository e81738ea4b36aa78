"""Every template shipped in templates/ loads and builds (a template is data, not code)."""

from __future__ import annotations

import pytest

from compass.variants import load_template
from tests.conftest import ROOT
from workbook.writing.build import build_workbook

TEMPLATES = sorted((ROOT / "templates").glob("*.toml"))


@pytest.mark.parametrize("path", TEMPLATES, ids=lambda p: p.name)
def test_template_builds(path):
    scenario = load_template(path)
    built = build_workbook(scenario)
    assert len(built.ledger) > 500
    assert scenario.name in built.workbook.properties.keywords


def test_the_shipped_templates_are_the_documented_ones():
    assert {p.name for p in TEMPLATES} == {"thesis-2008.toml", "class-exercise.toml",
                                           "brno-2026.toml"}
