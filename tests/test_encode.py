"""writers/encode.py: one dispatch from a drawing, a format and options to the file's bytes."""

from __future__ import annotations

from pathlib import Path

import pytest

from gearsvg.parts.gear import gear_drawing
from gearsvg.parts.spec import GearSpec
from gearsvg.writers.dxf import DxfOptions, to_dxf
from gearsvg.writers.encode import EncodeOptions, encode, is_colour
from gearsvg.writers.svg import SvgOptions, to_svg
from tests.conftest import run


def drawing():  # type: ignore[no-untyped-def]
    return gear_drawing(GearSpec(module_mm=2, teeth=12))


def test_svg_is_the_svg_writers() -> None:
    opts = EncodeOptions(stroke="red", precision=6, units="in")
    assert encode(drawing(), "svg", opts) == to_svg(
        drawing(), SvgOptions(stroke="red", precision=6, units="in")
    )


def test_dxf_is_the_dxf_writers() -> None:
    opts = EncodeOptions(dxf_version="R12", dxf_curves="lines", tolerance_mm=1e-4)
    assert encode(drawing(), "dxf", opts) == to_dxf(
        drawing(), DxfOptions(chord_tolerance_mm=1e-4, version="R12", curves="lines")
    )
    assert encode(drawing(), "dxf") == to_dxf(drawing(), DxfOptions())


def test_unknown_format_is_refused() -> None:
    with pytest.raises(ValueError, match="format 'png'"):
        encode(drawing(), "png")


@pytest.mark.parametrize(
    ("colour", "ok"), [("#abc", True), ("#A0B1C2", True), ("Red", True), ("reddish", False), ("#abcd", False)]
)
def test_is_colour(colour: str, ok: bool) -> None:
    assert is_colour(colour) is ok


@pytest.mark.parametrize(
    "args",
    [
        pytest.param(["gear", "-m", "2", "-z", "20", "--bore", "1e-6"], id="gear-bore-svg"),
        pytest.param(
            ["gear", "-m", "2", "-z", "20", "--bore", "1e-6", "--format", "dxf"], id="gear-bore-dxf"
        ),
        pytest.param(["pair", "-m", "2", "-z", "20", "--mate", "40", "--bore", "1e-6"], id="pair-bore"),
        pytest.param(
            [
                *("cycloidal-drive", "--pins", "11", "--pin-diameter", "1e-6"),
                *("--pin-circle", "60", "--eccentricity", "1.5"),
            ],
            id="drive-pin-diameter",
        ),
    ],
)
def test_a_hole_smaller_than_the_written_precision_is_refused(args: list[str], tmp_path: Path) -> None:
    """A 1 nm hole at 5 decimals was written as "M 0 0 L 0 0 L 0 0 Z" (or a one-point polyline),
    with exit 0: every command refuses it, naming the size, the precision and what to raise."""
    out = tmp_path / ("out.dxf" if "dxf" in args else "out.svg")
    r = run(*args, "-o", str(out))
    assert r.code == 1 and not out.exists(), r.err
    assert "a cut contour 1e-06 mm across is smaller than 10 steps (0.0001 mm)" in r.err
    assert "of the written precision (5 decimals)" in r.err and "raise --precision to 7" in r.err
