"""gearsvg.geometry.segments: lines, arcs and cubics, immutable, with exact transforms."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import ORIGIN, Arc, Cubic, Line, Vec, mirror_x, rotate, translate


def test_arc_between_picks_the_asked_direction() -> None:
    a, b = Vec(1.0, 0.0), Vec(0.0, 1.0)
    assert Arc.between(a, b, ORIGIN, 1.0, ccw=True).sweep == pytest.approx(math.pi / 2)
    assert Arc.between(a, b, ORIGIN, 1.0, ccw=False).sweep == pytest.approx(-3 * math.pi / 2)


def test_arc_points_and_tangents() -> None:
    arc = Arc.between(Vec(1.0, 0.0), Vec(-1.0, 0.0), ORIGIN, 1.0, ccw=True)
    assert arc.point(0.5) == pytest.approx((0.0, 1.0))
    assert arc.tangent(0.0) == pytest.approx((0.0, 1.0))
    assert arc.reversed().tangent(0.0) == pytest.approx((0.0, 1.0), abs=1e-15)
    assert arc.length() == pytest.approx(math.pi)


def test_mirror_flips_arc_sweep() -> None:
    arc = Arc.between(Vec(1.0, 0.0), Vec(0.0, 1.0), ORIGIN, 1.0, ccw=True)
    m = mirror_x(arc)
    assert isinstance(m, Arc)
    assert m.end == (0.0, -1.0)
    assert m.sweep == pytest.approx(-math.pi / 2)
    assert m.point(0.5) == pytest.approx((math.sqrt(0.5), -math.sqrt(0.5)))


def test_transforms_return_new_values() -> None:
    c = Cubic(Vec(0, 0), Vec(1, 0), Vec(2, 1), Vec(3, 1))
    r = rotate(c, math.pi / 2)
    assert r.p3 == pytest.approx((-1.0, 3.0))
    assert c.p3 == (3, 1)  # unchanged
    assert translate(Line(Vec(0, 0), Vec(1, 1)), 2, 3) == Line(Vec(2, 3), Vec(3, 4))
    assert c.reversed().p0 == c.p3


def test_cubic_derivative_matches_finite_difference() -> None:
    c = Cubic(Vec(0, 0), Vec(1, 2), Vec(3, -1), Vec(4, 0))
    h = 1e-6
    for t in (0.1, 0.5, 0.9):
        fd = (c.point(t + h) - c.point(t - h)) * (1 / (2 * h))
        assert c.derivative(t) == pytest.approx(fd, rel=1e-6)
