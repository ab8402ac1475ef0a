"""gearsvg.geometry.hulls: what bounds a segment before it is sampled, against the segment
sampled densely and against areas known exactly."""

from __future__ import annotations

import itertools
import math

import pytest
import shapely

from gearsvg.geometry import ORIGIN, Arc, Cubic, Line, Vec
from gearsvg.geometry.hulls import (
    bounding_disc,
    doubled_area,
    hull_points,
    length_bound,
    radius_range,
    winds_round_centre,
)
from gearsvg.geometry.segments import Segment

#: Samples per segment of the dense checks.
DENSE = 2000

SEGMENTS: dict[str, Segment] = {
    "line": Line(Vec(3.0, -1.0), Vec(1.0, 2.0)),
    "line-through-the-nearest-point": Line(Vec(2.0, -3.0), Vec(2.0, 3.0)),
    "arc-about-the-origin": Arc.between(Vec(5.0, 0.0), Vec(0.0, 5.0), ORIGIN, 5.0, ccw=True),
    "fillet-arc": Arc.between(Vec(4.0, 1.0), Vec(3.0, 2.0), Vec(3.0, 1.0), 1.0, ccw=True),
    "arc-of-three-quarters": Arc.between(Vec(1.0, 3.0), Vec(2.0, 2.0), Vec(1.0, 2.0), 1.0, ccw=True),
    "flank-cubic": Cubic(Vec(9.0, 0.5), Vec(9.6, 0.7), Vec(10.3, 1.1), Vec(11.0, 1.2)),
    "looping-cubic": Cubic(Vec(2.0, 2.0), Vec(6.0, 5.0), Vec(1.0, 6.0), Vec(5.0, 2.5)),
}


def _dense(seg: Segment) -> list[Vec]:
    return [seg.point(i / DENSE) for i in range(DENSE + 1)]


@pytest.mark.parametrize("name", list(SEGMENTS), ids=list(SEGMENTS))
def test_the_hull_holds_the_segment(name: str) -> None:
    seg = SEGMENTS[name]
    hull = shapely.MultiPoint(hull_points(seg)).convex_hull.buffer(1e-12)
    assert all(hull.contains(shapely.Point(p)) for p in _dense(seg))


@pytest.mark.parametrize("name", list(SEGMENTS), ids=list(SEGMENTS))
def test_the_radius_range_holds_the_segment_closely(name: str) -> None:
    """Within the range: exactly for lines and arcs about the origin (a gear's tip and root),
    and within the size of what bounds the others (a fillet's whole circle, a cubic's
    control points)."""
    seg = SEGMENTS[name]
    radii = [p.norm() for p in _dense(seg)]
    hull = hull_points(seg)
    lo, hi = radius_range(seg, hull)
    assert lo <= min(radii) + 1e-12 and max(radii) <= hi + 1e-12
    exact = isinstance(seg, Line) or name == "arc-about-the-origin"
    size = 2.0 * seg.radius if isinstance(seg, Arc) else max(math.dist(a, b) for a in hull for b in hull)
    slack = 1e-6 if exact else size
    assert min(radii) - lo <= slack and hi - max(radii) <= slack


@pytest.mark.parametrize("name", list(SEGMENTS), ids=list(SEGMENTS))
def test_the_bounding_disc_holds_the_segment(name: str) -> None:
    """Every point lies within ρ of the disc's centre, and ρ is no more than the hull's
    diameter (about a mean of its points, the farthest of them is at most that far)."""
    seg = SEGMENTS[name]
    cx, cy, rho = bounding_disc(seg)
    far = max(math.hypot(p.x - cx, p.y - cy) for p in _dense(seg))
    hull = hull_points(seg)
    assert far <= rho + 1e-12
    assert rho <= max(math.dist(a, b) for a in hull for b in hull) + 1e-12


def test_a_hull_about_the_origin_reaches_it() -> None:
    around = Cubic(Vec(-1.0, -1.0), Vec(3.0, -1.0), Vec(0.0, 3.0), Vec(-1.0, 0.5))
    assert radius_range(around, hull_points(around))[0] == 0.0


@pytest.mark.parametrize("name", list(SEGMENTS), ids=list(SEGMENTS))
def test_the_length_bound_is_at_least_the_length(name: str) -> None:
    seg = SEGMENTS[name]
    pts = _dense(seg)
    length = sum((b - a).norm() for a, b in itertools.pairwise(pts))
    assert length <= length_bound(seg, hull_points(seg)) + 1e-9


def test_doubled_areas_round_a_contour_are_twice_its_area() -> None:
    """A circle of two arcs (whose ends' polygon has no area at all), a quarter circle's sector,
    a square of lines, and a
    cubic closed by a line, against its dense polygon (whose chords cut 1e-6 of it off)."""
    top = Arc.between(Vec(2.0, 0.0), Vec(-2.0, 0.0), ORIGIN, 2.0, ccw=True)
    bottom = Arc.between(Vec(-2.0, 0.0), Vec(2.0, 0.0), ORIGIN, 2.0, ccw=True)
    assert doubled_area(top) + doubled_area(bottom) == pytest.approx(2.0 * math.pi * 4.0, rel=1e-14)
    quarter = SEGMENTS["arc-about-the-origin"]
    sector = [Line(ORIGIN, quarter.start), quarter, Line(quarter.end, ORIGIN)]
    assert sum(map(doubled_area, sector)) == pytest.approx(math.pi * 25.0 / 2.0, rel=1e-14)
    square = [Vec(0, 0), Vec(3, 0), Vec(3, 3), Vec(0, 3)]
    lines = [Line(a, b) for a, b in zip(square, square[1:] + square[:1], strict=True)]
    assert sum(map(doubled_area, lines)) == pytest.approx(18.0, rel=1e-15)
    assert sum(doubled_area(line.reversed()) for line in lines) == pytest.approx(-18.0, rel=1e-15)
    cubic = SEGMENTS["looping-cubic"]
    assert isinstance(cubic, Cubic)
    closing = Line(cubic.p3, cubic.p0)
    pts = _dense(cubic)
    shoelace = sum(a.x * b.y - b.x * a.y for a, b in itertools.pairwise([*pts, pts[0]]))
    assert doubled_area(cubic) + doubled_area(closing) == pytest.approx(shoelace, rel=1e-5)


def _circle(centre: Vec, radius: float, pieces: int, ccw: bool = True) -> list[Segment]:
    """A circle as ``pieces`` arcs (clockwise when not ``ccw``)."""
    turn = 2.0 * math.pi / pieces * (1.0 if ccw else -1.0)
    at = [centre + Vec(radius * math.cos(k * turn), radius * math.sin(k * turn)) for k in range(pieces)]
    return [Arc.between(at[k], at[(k + 1) % pieces], centre, radius, ccw=ccw) for k in range(pieces)]


@pytest.mark.parametrize(
    ("segments", "winds"),
    [
        (_circle(ORIGIN, 5.0, 8), True),
        (_circle(ORIGIN, 5.0, 8, ccw=False), True),
        (_circle(Vec(1.0, 0.5), 5.0, 12), True),
        (_circle(Vec(20.0, 0.0), 5.0, 8), False),
        (_circle(Vec(0.0, -30.0), 5.0, 8), False),
        # A half circle's box holds the centre: the turn along it is not known from its ends.
        (_circle(ORIGIN, 5.0, 2), False),
        (
            [
                Line(Vec(1.0, 1.0), Vec(-1.0, 1.0)),
                Line(Vec(-1.0, 1.0), Vec(-1.0, -1.0)),
                Line(Vec(-1.0, -1.0), Vec(1.0, -1.0)),
                Line(Vec(1.0, -1.0), Vec(1.0, 1.0)),
            ],
            True,
        ),
    ],
    ids=["circle", "clockwise", "off-centre-round-it", "beside-it", "below-it", "half-circles", "square"],
)
def test_a_run_winds_round_the_centre(segments: list[Segment], winds: bool) -> None:
    """Summed turns of the polar angle, end to end: a whole turn round the centre, none beside
    it; a segment whose box holds the centre says no."""
    assert winds_round_centre(segments) is winds
