"""gearsvg.writers.colours: an SVG colour, however it is spelt, as red, green and blue."""

from __future__ import annotations

import pytest
from svgelements import Color
from svgwrite.data.colors import colornames

from gearsvg.writers.colours import KEYWORDS, rgb


def test_the_keywords_are_svgwrites() -> None:
    assert set(KEYWORDS) == set(colornames)


@pytest.mark.parametrize("name", sorted(colornames))
def test_each_keyword_is_its_svg_colour(name: str) -> None:
    """svgelements' table is the independent oracle."""
    c = Color(name)
    assert rgb(name) == (c.red << 16) | (c.green << 8) | c.blue


@pytest.mark.parametrize(
    ("colour", "value"),
    [("#f00", 0xFF0000), ("#FF0000", 0xFF0000), ("Red", 0xFF0000), ("#0aF", 0x00AAFF), ("#123456", 0x123456)],
    ids=["short-hex", "long-hex", "capitals", "short-hex-mixed-case", "long-hex-digits"],
)
def test_each_spelling_gives_its_colour(colour: str, value: int) -> None:
    assert rgb(colour) == value


@pytest.mark.parametrize(
    "colour", ["#ff00", "rgb(255,0,0)", "reddish", ""], ids=["four-digits", "rgb", "name", "empty"]
)
def test_anything_else_is_no_colour(colour: str) -> None:
    assert rgb(colour) is None
