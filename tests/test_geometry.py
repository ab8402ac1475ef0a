"""Segments, transforms and contours."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import Arc, Contour, Cubic, Drawing, Line, Vec, mirror_x, rotate, translate

ORIGIN = Vec(0.0, 0.0)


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


def test_closed_contour_shares_joints_exactly() -> None:
    a = Line(Vec(0, 0), Vec(1, 0))
    b = Line(Vec(1, 1e-12), Vec(1, 1))
    c = Line(Vec(1, 1), Vec(0, 0))
    contour = Contour.closed([a, b, c])
    segs = contour.segments
    assert all(segs[i].end == segs[(i + 1) % 3].start for i in range(3))
    assert contour.signed_area() == pytest.approx(0.5)
    assert contour.reversed().signed_area() == pytest.approx(-0.5)


def test_closed_contour_refuses_a_gap() -> None:
    with pytest.raises(ValueError, match="apart"):
        Contour.closed([Line(Vec(0, 0), Vec(1, 0)), Line(Vec(1, 0.1), Vec(0, 0))])


def test_bounds_include_arc_extremes() -> None:
    circle = Contour(
        (Arc(Vec(1, 0), Vec(-1, 0), ORIGIN, 1.0, math.pi), Arc(Vec(-1, 0), Vec(1, 0), ORIGIN, 1.0, math.pi))
    )
    assert Drawing((circle,)).bounds() == pytest.approx((-1.0, -1.0, 1.0, 1.0))


def _closed_copies(period: tuple, count: int, pitch: float) -> Contour:  # type: ignore[type-arg]
    """The readable pattern: the period, then each copy turned by k·pitch, chained by closed()."""
    from gearsvg.geometry import rotation

    segs = list(period)
    for k in range(1, count):
        turn = rotation(k * pitch)
        segs.extend(s.mapped(turn) for s in period)
    return Contour.closed(segs)


@pytest.mark.parametrize(
    ("kw", "offset"),
    [
        pytest.param({"module_mm": 3, "teeth": 17, "pressure_angle_deg": 25}, 0.0, id="article"),
        pytest.param({"module_mm": 1, "teeth": 8}, 0.1, id="generated-kerfed"),
        pytest.param({"module_mm": 5, "teeth": 42, "internal": True}, 0.15, id="ring"),
        pytest.param({"module_mm": 1, "teeth": 501, "root": "arc"}, 0.0, id="many-teeth"),
        pytest.param({"module_mm": 2, "teeth": 3, "addendum_coef": 0.5}, 0.0, id="three-teeth"),
    ],
)
def test_patterned_is_closed_of_the_turned_copies(kw: dict, offset: float) -> None:  # type: ignore[type-arg]
    """Contour.patterned gives bit for bit what closed() makes of the turned copies."""
    from gearsvg.spec import GearSpec
    from gearsvg.tooth import tooth_period

    spec = GearSpec(**kw)
    period = tooth_period(spec, offset)
    fast = Contour.patterned(period.segments, spec.teeth, period.pitch_angle)
    plain = _closed_copies(period.segments, spec.teeth, period.pitch_angle)
    assert fast == plain
    assert [type(s) for s in fast.segments] == [type(s) for s in plain.segments]
    assert all(type(p) is Vec for s in fast.segments for p in s if isinstance(p, tuple))
    assert Drawing((fast,)).bounds() == Drawing((plain,)).bounds()


def test_patterned_refuses_pieces_that_do_not_meet() -> None:
    a, b, c = Vec(1.0, 0.0), Vec(0.0, 1.0), Vec(-1.0, 0.5)
    with pytest.raises(ValueError, match=r"contour pieces 0 and 1 are 1\.12 mm apart"):
        Contour.patterned((Line(a, b), Line(c, a)), 4, math.pi / 2)
