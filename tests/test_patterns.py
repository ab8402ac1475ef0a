"""gearsvg.geometry.patterns and drawings: a pattern is its segments, for bounds and path data."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import ORIGIN, Arc, Contour, Drawing, Line, Vec


def test_bounds_include_arc_extremes() -> None:
    circle = Contour(
        (Arc(Vec(1, 0), Vec(-1, 0), ORIGIN, 1.0, math.pi), Arc(Vec(-1, 0), Vec(1, 0), ORIGIN, 1.0, math.pi))
    )
    assert Drawing((circle,)).bounds() == pytest.approx((-1.0, -1.0, 1.0, 1.0))


PATTERNED = [
    pytest.param(dict(module_mm=3, teeth=17, pressure_angle_deg=25), id="m3z17"),
    pytest.param(dict(module_mm=1, teeth=8), id="m1z8-undercut"),
    pytest.param(dict(module_mm=2, teeth=9, shift=0.3), id="z9-shifted"),
    pytest.param(dict(module_mm=1, teeth=360), id="z360"),
    pytest.param(dict(module_mm=0.5, teeth=101, root="arc"), id="z101-arc-root"),
    pytest.param(dict(module_mm=2, teeth=30, curves="arc", tolerance_mm=1e-4), id="z30-biarcs"),
    pytest.param(dict(module_mm=2, teeth=30, curves="line"), id="z30-chords"),
    pytest.param(dict(module_mm=1.5, teeth=50, internal=True, outer_diameter_mm=90), id="ring"),
]


@pytest.mark.parametrize("kw", PATTERNED)
@pytest.mark.parametrize("kerf", [0.0, 0.2], ids=["no-kerf", "kerf"])
def test_pattern_is_its_segments_for_bounds_and_path_data(kw: dict[str, object], kerf: float) -> None:
    """A patterned outline's fast bounds and SVG path data, which never make its segments,
    are those of the same segments held as a plain tuple."""
    from gearsvg.geometry import Drawing, Pattern
    from gearsvg.parts.gear import gear_drawing
    from gearsvg.parts.spec import GearSpec
    from gearsvg.writers.svg import path_data

    drawing = gear_drawing(GearSpec(**kw), kerf)  # type: ignore[arg-type]
    patterned = [c for c in drawing.contours if isinstance(c.segments, Pattern)]
    assert patterned or kw.get("internal"), "the outline should be a Pattern"
    plain = Drawing(tuple(Contour(tuple(c.segments), c.layer) for c in drawing.contours), drawing.marks)
    assert not any(isinstance(c.segments, Pattern) for c in plain.contours)
    assert drawing.bounds() == plain.bounds()
    for fast, slow in zip(drawing.contours, plain.contours, strict=True):
        assert fast == slow
        assert path_data(fast) == path_data(slow)


def test_pattern_bounds_find_an_arc_reaching_an_axis() -> None:
    """The bounds pass over points too near the centre, but not an arc's quadrant point: a
    square of four quarter arcs turned into a pattern has the circle's bounds exactly."""
    from gearsvg.geometry import Drawing, Pattern

    r = 2.0
    start = Vec(r * math.cos(0.3), r * math.sin(0.3))
    end = Vec(r * math.cos(0.3 + math.pi / 2), r * math.sin(0.3 + math.pi / 2))
    arc = Arc(start, end, Vec(0.0, 0.0), r, math.pi / 2)
    c = Contour.patterned([arc], 4, math.pi / 2)
    assert isinstance(c.segments, Pattern)
    x0, y0, x1, y1 = Drawing((c,), ()).bounds()
    assert (x0, y0, x1, y1) == Drawing((Contour(tuple(c.segments)),), ()).bounds()
    assert x1 == pytest.approx(r, abs=1e-12) and y0 == pytest.approx(-r, abs=1e-12)


def test_pattern_bounds_keep_a_nearer_point_that_is_an_extreme() -> None:
    """Three copies of a zigzag: the point at 0.9·R, turned to 180°, is the least x (−0.9·R),
    beyond the farthest point's copies (−R/2): it is within R·cos(60°) and must be kept."""
    from gearsvg.geometry import Drawing, Pattern

    big, small = 1.0, 0.9
    p1 = Vec(big, 0.0)
    p2 = Vec(small * math.cos(math.pi / 3), small * math.sin(math.pi / 3))
    p3 = Vec(big * math.cos(2 * math.pi / 3), big * math.sin(2 * math.pi / 3))
    c = Contour.patterned([Line(p1, p2), Line(p2, p3)], 3, 2 * math.pi / 3)
    assert isinstance(c.segments, Pattern)
    bounds = Drawing((c,), ()).bounds()
    assert bounds == Drawing((Contour(tuple(c.segments)),), ()).bounds()
    assert bounds[0] == pytest.approx(-small, abs=1e-12)


def test_a_pattern_of_half_circles_is_written_the_plain_way() -> None:
    """Two half circles as a pattern (a round bore's shape): the same path data as the tuple."""
    from gearsvg.writers.svg import path_data

    r = 3.0
    half = Arc(Vec(r, 0.0), Vec(-r, 0.0), Vec(0.0, 0.0), r, math.pi)
    c = Contour.patterned([half], 2, math.pi)
    assert path_data(c) == path_data(Contour(tuple(c.segments)))
