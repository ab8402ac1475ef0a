"""gearsvg.profiles.curves: the curve forms and the limits every tooth system's tolerance meets."""

from __future__ import annotations

import pytest

from gearsvg.profiles.curves import (
    CURVE_FORMS,
    MAX_SEGMENTS,
    check_curve_form,
    check_float_tolerance,
    check_segment_budget,
)


@pytest.mark.parametrize("curves", CURVE_FORMS, ids=list(CURVE_FORMS))
def test_each_curve_form_is_taken(curves: str) -> None:
    check_curve_form(curves)
    check_segment_budget(1e-3, 100.0, curves, 17, 4.0, 4.0)


def test_an_unknown_curve_form_is_refused_with_the_choices() -> None:
    with pytest.raises(ValueError, match=r"curves 'spline' is not one of cubic, arc, line"):
        check_curve_form("spline")


@pytest.mark.parametrize(
    ("curves", "chords"),
    [
        ("line", MAX_SEGMENTS / 1000),
        ("arc", (MAX_SEGMENTS / 1000) ** 1.5),
        ("cubic", (MAX_SEGMENTS / 1000) ** 3),
    ],
    ids=["line", "arc", "cubic"],
)
def test_the_segment_budget_counts_pieces_per_chords(curves: str, chords: float) -> None:
    """1000 teeth of one fitted curve: just within the budget, and refused a little above it."""
    check_segment_budget(1e-3, chords * 0.99, curves, 1000, 1.0, 0.0)
    with pytest.raises(ValueError, match=r"segments for 1000 teeth drawn as .*; raise tolerance"):
        check_segment_budget(1e-3, chords * 1.01, curves, 1000, 1.0, 0.0)


def test_a_tolerance_floats_cannot_draw_is_refused() -> None:
    check_float_tolerance(1e-9, 100.0, "base")
    with pytest.raises(ValueError, match=r"finer than floats can draw a tip circle of 200 mm diameter"):
        check_float_tolerance(1e-11, 100.0, "tip")
