"""`CellResult.of` makes the very result its constructor makes.

Verification makes one result per answer cell (160 000 for a class of 300) with
`CellResult.of`, which skips the frozen dataclass's per-field ``object.__setattr__``;
the reports, the gradebook and the annotated copies must not tell the two apart.
"""

from __future__ import annotations

from dataclasses import FrozenInstanceError, fields

import pytest

from workbook.classwork.report import CellResult

ARGS = ("K_24", 3, "heading", "Swing 24", "C8", 12.5, 12.75, "wrong", "off by +0.25", "6.2",
        ("coef_24",))


def test_of_equals_the_constructor_field_by_field():
    made, built = CellResult.of(*ARGS), CellResult(*ARGS)
    assert made == built and hash(made) == hash(built)
    assert vars(made) == {f.name: getattr(built, f.name) for f in fields(CellResult)}


def test_of_fills_the_defaults_and_stays_frozen():
    made = CellResult.of(*ARGS[:8])
    assert made == CellResult(*ARGS[:8])
    assert (made.reason, made.equation, made.upstream) == ("", "", ())
    with pytest.raises(FrozenInstanceError):
        made.status = "right"
