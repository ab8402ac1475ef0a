"""gearsvg.geometry.contours: closed chains whose joints are shared exactly, and patterned ones."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import Contour, Drawing, Line, Vec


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


def _closed_copies(period: tuple, count: int, pitch: float) -> Contour:  # type: ignore[type-arg]
    """The readable pattern: the period, then each copy turned by k·pitch, chained by closed();
    where the copies fall in 4 (or 2) blocks of b, copy k = m·b + j is copy j turned m times
    by an exact quarter (or half) turn, (x, y) → (−y, x) (or (−x, −y)) for a positive pitch."""
    from gearsvg.geometry import rotation

    blocks = next((n for n in (4, 2) if count % n == 0), 1)
    block = count // blocks
    sense = 1.0 if pitch > 0 else -1.0

    def quarter(p: Vec) -> Vec:
        return Vec(-sense * p.y, sense * p.x) if blocks == 4 else Vec(-p.x, -p.y)

    segs = list(period)
    for k in range(1, count):
        m, j = divmod(k, block)
        turn = rotation(j * pitch)

        def turned(p: Vec, turn=turn, m=m) -> Vec:  # type: ignore[no-untyped-def]
            p = turn(p)
            for _ in range(m):
                p = quarter(p)
            return p

        segs.extend(s.mapped(turned) for s in period)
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
    from gearsvg.parts.spec import GearSpec
    from gearsvg.profiles.involute_tooth import tooth_period

    spec = GearSpec(**kw)
    period = tooth_period(spec.tooth, offset)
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


def _chains_exactly(segs: tuple, pitch: float) -> bool:  # type: ignore[type-arg]
    """Each end is the next start, the same floats; the last end is the first start turned."""
    from gearsvg.geometry import rotation

    ends = [s.end for s in segs]
    starts = [s.start for s in segs[1:]] + [rotation(pitch)(segs[0].start)]
    return all(repr(e) == repr(s) for e, s in zip(ends, starts, strict=True))


@pytest.mark.parametrize(
    ("start_turn", "tip_y", "gap_radius", "count"),
    [
        pytest.param(0.05, -0.2, 1.5, 4, id="tip-arc-and-root-arc"),
        pytest.param(0.0, -1e-17, None, 2, id="meets-on-the-axis"),
        pytest.param(0.0, -0.2, None, 3, id="tip-arc-no-root-arc"),
    ],
)
def test_mirrored_period_is_h_an_arc_and_u(
    start_turn: float, tip_y: float, gap_radius: float | None, count: int
) -> None:
    """H, the middle arc (where H ends off the axis), U = H mirrored and reversed, the gap arc
    (where asked for and needed); every joint the same floats, the last end H's start turned."""
    from gearsvg.geometry import Arc, mirror_x, mirrored_period, polar

    pitch = 2 * math.pi / 10
    half = (Line(polar(1.5, -pitch / 2 + start_turn), Vec(2.0, tip_y)),)
    segs, upper = mirrored_period(half, pitch, 2.0, gap_radius, 1e-9)
    assert len(segs) == count
    assert segs[0] == half[0]
    if tip_y < -1e-9:
        assert isinstance(segs[1], Arc) and segs[1].radius == 2.0 and segs[1].sweep > 0
    assert upper == tuple(segs[-len(upper) :]) if gap_radius is None else upper == tuple(segs[-2:-1])
    mirrored = mirror_x(half[0]).reversed()
    assert upper[0].start == (half[0].end if tip_y > -1e-9 else mirrored.start)
    assert isinstance(segs[-1], Arc) == (gap_radius is not None)
    assert _chains_exactly(segs, pitch)


@pytest.mark.parametrize(
    ("kw", "offset"),
    [
        pytest.param(
            {"module_mm": 2, "teeth": 6, "pressure_angle_deg": 25, "root": "generated"}, 0.0, id="generated"
        ),
        pytest.param({"module_mm": 1, "teeth": 8}, 0.1, id="generated-kerfed"),
        pytest.param(
            {"module_mm": 2, "teeth": 6, "internal": True, "pressure_angle_deg": 14.5}, 0.0, id="ring"
        ),
        pytest.param({"module_mm": 3, "teeth": 17, "root": "arc"}, 0.05, id="arc-root-kerfed"),
    ],
)
def test_tooth_periods_chain_exactly(kw: dict, offset: float) -> None:  # type: ignore[type-arg]
    """An involute period keeps the Period promise (gearsvg.profiles.period): each segment's end
    is the next one's start and the last end the first start turned, as the same floats."""
    from gearsvg.parts.spec import GearSpec
    from gearsvg.profiles.involute_tooth import tooth_period

    period = tooth_period(GearSpec(**kw).tooth, offset)
    assert _chains_exactly(period.segments, period.pitch_angle)


def _square_contours() -> list[Contour]:
    from gearsvg.geometry import Arc

    a, b, c = Vec(0.0, 0.0), Vec(1.0, 0.0), Vec(1.0, 1.0)
    plain = Contour.closed(
        [Line(a, b), Line(b, c), Arc.between(c, a, Vec(0.5, 0.5), 0.5**0.5, ccw=True)], "MARK"
    )
    patterned = Contour.patterned((Line(Vec(1.0, 0.0), Vec(0.0, 1.0)),), 4, math.pi / 2)
    return [plain, patterned]


@pytest.mark.parametrize("k", [0, 1], ids=["tuple", "pattern"])
def test_contour_is_a_value_that_copies_and_pickles_whole(k: int) -> None:
    """Replacing, copying and pickling keep segments and layer (a NamedTuple whose __iter__
    gave the segments made copy.copy and pickle build a contour of its first segment)."""
    import copy
    import dataclasses
    import pickle

    c = _square_contours()[k]
    for twin in (copy.copy(c), copy.deepcopy(c), pickle.loads(pickle.dumps(c))):
        assert twin == c and hash(twin) == hash(c)
        assert twin.layer == c.layer and tuple(twin.segments) == tuple(c.segments)
    moved = dataclasses.replace(c, layer="CUT2")
    assert moved.layer == "CUT2" and moved.segments is c.segments and moved != c
    assert list(c) == list(c.segments)
    with pytest.raises(dataclasses.FrozenInstanceError):
        c.layer = "X"  # type: ignore[misc]
