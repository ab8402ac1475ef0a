"""gearsvg.geometry.patterns and drawings: a pattern is its segments, for bounds and path data."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import ORIGIN, Arc, Contour, Cubic, Drawing, Line, Vec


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


def _random_period(seed: int) -> tuple[list[object], int, float]:
    """A chained period of a gear-like outline, drawn from ``seed``: a line, an arc about the
    centre (a tip), a line, an arc about a nearer centre that bulges beyond its ends, a line
    into the next copy; its start turned anywhere."""
    import random

    rnd = random.Random(seed)
    copies = rnd.choice([12, 24, 37, 50, 101, 360, 1000])
    pitch = 2 * math.pi / copies
    a = rnd.uniform(0.0, 2 * math.pi)
    t = sorted(rnd.uniform(0.02, 0.98) * pitch for _ in range(4))
    r0, r1, r3 = (rnd.uniform(0.8, 1.0) for _ in range(3))

    def at(r: float, angle: float) -> Vec:
        return Vec(r * math.cos(a + angle), r * math.sin(a + angle))

    p0, p1, p2, p3, p4 = at(r0, 0.0), at(r1, t[0]), at(r1, t[1]), at(r3, t[2]), at(r3, t[3])
    centre = (p3 + p4) * 0.5 * rnd.uniform(0.3, 0.9)
    period = [
        Line(p0, p1),
        Arc.between(p1, p2, Vec(0.0, 0.0), r1, ccw=True),
        Line(p2, p3),
        Arc.between(p3, p4, centre, (p3 - centre).norm(), ccw=True),
        Line(p4, at(r0, pitch)),
    ]
    return period, copies, pitch


@pytest.mark.parametrize("seed", range(12), ids=[f"seed{s}" for s in range(12)])
def test_pattern_bounds_of_many_copies_are_the_plain_bounds(seed: int) -> None:
    """The bounds look only at the copies that a point or an arc turns near an axis
    direction; they are those of every segment, whichever point or arc holds each extreme."""
    from gearsvg.geometry import Drawing, Pattern

    period, copies, pitch = _random_period(seed)
    c = Contour.patterned(period, copies, pitch)  # type: ignore[arg-type]
    assert isinstance(c.segments, Pattern)
    assert Drawing((c,), ()).bounds() == Drawing((Contour(tuple(c.segments)),), ()).bounds()


def test_pattern_bounds_keep_a_nearer_point_turned_onto_an_axis() -> None:
    """40 copies: the farthest point (R = 1) sits half a pitch off each axis (x ≤ cos 4.5° =
    0.99692), a nearer one (0.998) on it; the nearer one holds every extreme."""
    from gearsvg.geometry import Drawing

    pitch = 2 * math.pi / 40
    far = Vec(math.cos(pitch / 2), math.sin(pitch / 2))
    near = Vec(0.998, 0.0)
    turned = Vec(0.998 * math.cos(pitch), 0.998 * math.sin(pitch))
    c = Contour.patterned([Line(near, far), Line(far, turned)], 40, pitch)
    bounds = Drawing((c,), ()).bounds()
    assert bounds == Drawing((Contour(tuple(c.segments)),), ()).bounds()
    assert bounds == pytest.approx((-0.998, -0.998, 0.998, 0.998), abs=1e-12)


def _written_plain(contour: Contour, precision: int) -> str:
    """A contour's path data with one fmt() per number, from its segments (the writer's rules:
    y flipped, an arc under one unit of the last decimal written as a line)."""
    from gearsvg.numfmt import fmt, straight_when_written

    def xy(p: Vec) -> str:
        return f"{fmt(p.x, precision)} {fmt(-p.y, precision)}"

    segs = tuple(contour.segments)
    parts = [f"M {xy(segs[0].start)}"]
    for seg in segs:
        if isinstance(seg, Cubic):
            parts.append(f"C {xy(seg.p1)} {xy(seg.p2)} {xy(seg.p3)}")
        elif isinstance(seg, Line) or straight_when_written((seg.end - seg.start).norm(), precision):
            parts.append(f"L {xy(seg.end)}")
        else:
            r = fmt(seg.radius, precision)
            parts.append(f"A {r} {r} 0 {int(abs(seg.sweep) > math.pi)} {int(seg.sweep <= 0)} {xy(seg.end)}")
    return " ".join([*parts, "Z"])


def _zeros_and_carries() -> Contour:
    """A pattern whose written numbers hold negative zeros (points on the axes, turned by
    quarter turns: cos(π/2) ≈ 6e-17), carries (9.999995, 0.9999996) and every kind of segment."""
    p0 = Vec(9.999995, 0.0)
    p1 = Vec(9.999995, 0.9999996)
    p2 = Vec(9.9999996 * math.cos(0.6), 9.9999996 * math.sin(0.6))
    p3 = Vec(-0.0000004 + 10.0 * math.cos(math.pi / 2), 10.0)
    q = Vec(-p0.y, p0.x)  # p0 turned a quarter
    period = [
        Line(p0, p1),
        Cubic(p1, Vec(9.5, 2.0), Vec(9.0, 4.0000004), p2),
        Arc.between(p2, p3, Vec(0.0, 0.0), 9.9999996, ccw=True),
        Cubic(p3, Vec(-0.0, 10.0), Vec(-0.000001, 9.9999996), q),
    ]
    return Contour.patterned(period, 4, math.pi / 2)


@pytest.mark.parametrize("precision", range(13))
def test_patterned_path_data_is_fmt_per_number(precision: int) -> None:
    """The fast path (the period's template filled a chunk of copies at a time) writes what one
    fmt() per number of the segments writes, at every precision the command line allows: for
    a pattern of negative zeros and carries, and for gears of cubics, arcs and lines."""
    from gearsvg.geometry import Pattern
    from gearsvg.parts.gear import gear_drawing
    from gearsvg.parts.spec import GearSpec
    from gearsvg.writers.svg import path_data

    contours = [_zeros_and_carries()]
    for kw in (
        dict(module_mm=1, teeth=301, root="arc"),
        dict(module_mm=2, teeth=30, curves="arc", tolerance_mm=1e-4),
        dict(module_mm=0.5, teeth=40, curves="line"),
    ):
        contours += [c for c in gear_drawing(GearSpec(**kw), 0.1).contours if isinstance(c.segments, Pattern)]  # type: ignore[arg-type]
    for contour in contours:
        assert isinstance(contour.segments, Pattern)
        assert path_data(contour, precision) == _written_plain(contour, precision)


@pytest.mark.parametrize(
    ("first", "last", "closing"),
    [(-3, 0, True), (0, 1, True), (0, 0, True), (1, -2, True), (2, 3, True), (0, 0, False), (1, 3, False)],
    ids=["end", "first-copy", "all", "middle", "one-copy", "all-open", "middle-open"],
)
@pytest.mark.parametrize("flip_y", [False, True], ids=["y-up", "y-flipped"])
def test_flat_xy_is_turned_xy(flip_y: bool, first: int, last: int, closing: bool) -> None:
    """Pattern.flat_xy's numbers, copy after copy and across the closing copy, are turned_xy's
    (bit for bit; flipped, equal as floats: only a zero's sign may differ), for any run of
    copies (``last`` ≤ 0 counts back from the number of copies)."""
    from gearsvg.geometry import Pattern

    period, copies, pitch = _random_period(3)
    pattern = Contour.patterned(period, copies, pitch).segments  # type: ignore[arg-type]
    assert isinstance(pattern, Pattern)
    after = len(pattern.turned_xy(0)[0])
    picks = [2, 0, 3, after] if closing else [2, 0, 3]
    start, stop = first % copies, last if last > 0 else copies + last
    got = pattern.flat_xy(picks, start, stop, flip_y)
    want: list[float] = []
    for k in range(start, stop):
        xs, ys = pattern.turned_xy(k, flip_y)
        nx, ny = pattern.turned_xy(k + 1, flip_y)
        for n in picks:
            want += (nx[0], ny[0]) if n == after else (xs[n], ys[n])
    assert got == want
    if not flip_y:
        assert [math.copysign(1.0, v) for v in got] == [math.copysign(1.0, v) for v in want]


def _chain(seed: int, copies: int, sense: int) -> tuple[list[object], float]:
    """(period, pitch): a random period for ``copies`` copies turning ``sense`` (1 CCW, −1 CW:
    mirrored in the x axis), its last segment ending at its start turned by the pitch."""
    from gearsvg.geometry import mirror_x, rotation

    period, _, _ = _random_period(seed)
    pitch = sense * 2 * math.pi / copies
    chain = period if sense > 0 else [mirror_x(s) for s in period]  # type: ignore[arg-type]
    last = chain[-1]
    chain[-1] = Line(last.start, rotation(pitch)(chain[0].start))  # type: ignore[attr-defined]
    return chain, pitch


@pytest.mark.parametrize(
    ("copies", "blocks"),
    [(4, 4), (12, 4), (1000, 4), (30, 2), (50, 2), (37, 1), (101, 1)],
    ids=["4-quarters", "12-quarters", "1000-quarters", "30-halves", "50-halves", "37-odd", "101-odd"],
)
@pytest.mark.parametrize("sense", [1, -1], ids=["ccw", "cw"])
def test_later_blocks_are_the_first_turned_exactly(copies: int, blocks: int, sense: int) -> None:
    """Copies a quarter (or half) turn apart are each other's points swapped and negated bit for
    bit, and the turns that make a quarter, half and whole turn are exactly 0 and ±1, as they
    are in truth (cos(π/2) = 0, where math.cos(π/2) is 6e-17)."""
    from gearsvg.geometry import Pattern

    chain, pitch = _chain(5, copies, sense)
    pattern = Contour.patterned(chain, copies, pitch).segments  # type: ignore[arg-type]
    assert isinstance(pattern, Pattern)
    assert (pattern.blocks, pattern.block) == (blocks, copies // blocks)
    if blocks == 1:
        return
    whole = {4: [(1.0, 0.0), (0.0, sense), (-1.0, 0.0), (0.0, -sense)], 2: [(1.0, 0.0), (-1.0, 0.0)]}[blocks]
    for m, want in enumerate(whole):
        assert pattern.turn(m * pattern.block) == want, m
    step = {4: lambda x, y: (-sense * y, sense * x), 2: lambda x, y: (-x, -y)}[blocks]
    for k in range(pattern.block):
        for m in range(1, blocks):
            xs, ys = pattern.turned_xy(k + (m - 1) * pattern.block)
            turned = pattern.turned_xy(k + m * pattern.block)
            want_xy = [step(x, y) for x, y in zip(xs, ys, strict=True)]
            assert list(zip(*turned, strict=True)) == want_xy, (k, m)
    # Each turn is the angle's own cosine and sine, to float noise.
    for k in range(0, copies, max(1, copies // 97)):
        c, s = pattern.turn(k)
        noise = 4e-16 * max(1, k)  # k·pitch carries k roundings of the pitch
        assert abs(c - math.cos(k * pitch)) <= noise and abs(s - math.sin(k * pitch)) <= noise


@pytest.mark.parametrize("copies", [8, 12, 30, 37], ids=["8", "12", "30", "37"])
@pytest.mark.parametrize("sense", [1, -1], ids=["ccw", "cw"])
def test_turned_blocks_write_what_fmt_writes(copies: int, sense: int) -> None:
    """The later blocks' path data, made from the first block's words swapped and negated, is
    one fmt() per number of the segments, whichever way the copies turn, at 1 and 5 decimals
    (at 1, many numbers round to 0, and none may be written "-0")."""
    from gearsvg.writers.svg import path_data

    chain, pitch = _chain(7, copies, sense)
    contour = Contour.patterned(chain, copies, pitch)  # type: ignore[arg-type]
    for precision in (1, 5):
        assert path_data(contour, precision) == _written_plain(contour, precision)
