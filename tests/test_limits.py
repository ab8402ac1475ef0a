"""gearsvg.limits: one table of allowed ranges, which the checks and the help both read."""

from __future__ import annotations

import math

import pytest

from gearsvg.cli.options import OPTIONS
from gearsvg.limits import LIMITS, Limit, check_range


@pytest.mark.parametrize(
    ("limit", "x", "inside"),
    [
        (Limit(1, 5), 1.0, True),
        (Limit(1, 5), 5.0, True),
        (Limit(1, 5), 5.0000001, False),
        (Limit(0, 5, low_open=True), 0.0, False),
        (Limit(0, 5, low_open=True), 1e-300, True),
        (Limit(1, 5), math.nan, False),
        (Limit(1, 5), math.inf, False),
    ],
    ids=["low", "high", "above", "open-low", "just-above-open-low", "nan", "inf"],
)
def test_contains(limit: Limit, x: float, inside: bool) -> None:
    assert limit.contains(x) is inside


def test_describe_says_the_range_and_unit() -> None:
    assert LIMITS["module"].describe() == "0.01 to 1000 mm"
    assert LIMITS["axle"].describe().startswith("more than 0 and at most")


def test_check_range_names_the_parameter_and_the_range() -> None:
    with pytest.raises(ValueError, match=r"^module 0 is outside the allowed range 0.01 to 1000 mm"):
        check_range("module", 0.0)
    check_range("module", 3.0)


def test_every_option_with_a_range_has_its_limit() -> None:
    """The help shows each option's range from the same entry its check uses."""
    for opt in OPTIONS.values() if isinstance(OPTIONS, dict) else OPTIONS:
        if opt.limit is not None:
            assert opt.limit in LIMITS, opt.name


def test_a_shift_is_a_coefficient_without_a_unit() -> None:
    from click.testing import CliRunner

    from gearsvg.cli import cli

    result = CliRunner().invoke(cli, ["info", "-m", "2", "-z", "20", "--shift", "1.6"])
    assert result.exit_code == 2
    assert "1.6 is out of range (allowed: -1.5 to 1.5)" in result.output
    assert "module" not in result.output
