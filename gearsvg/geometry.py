"""Plane geometry values: points, segments (line, arc, cubic Bézier) and closed contours.

Every value is immutable; every transform returns a new value.  Coordinates are in
millimetres, y up, angles in radians, counter-clockwise positive.

A contour is a closed chain of segments in which each segment's end point *is* the
next segment's start point (the same float values), so that writers can emit shared
vertices once and readers see an exactly closed outline.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator, Sequence
from itertools import repeat
from operator import itemgetter
from typing import Any, NamedTuple, Union, overload

__all__ = [
    "STITCH_TOLERANCE",
    "Arc",
    "Contour",
    "Cubic",
    "Drawing",
    "Line",
    "Mark",
    "MarkCircle",
    "MarkLine",
    "MarkText",
    "Part",
    "Pattern",
    "Segment",
    "Vec",
    "cross",
    "mirror_x",
    "polar",
    "rotate",
    "translate",
]

#: Largest gap, relative to the contour's size, that :func:`Contour.closed` closes by
#: snapping an end point onto the next start point.  Pieces built from the same formulas but
#: turned by different angles agree to about 1e-15 of their radius, and dropped degenerate
#: pieces are under 1e-9 of a module; a gap larger than this is a construction bug.
STITCH_TOLERANCE = 1e-9


class Vec(NamedTuple):
    """A point or vector in the plane (mm)."""

    x: float
    y: float

    def __add__(self, other: Vec) -> Vec:  # type: ignore[override]
        return Vec(self.x + other.x, self.y + other.y)

    def __sub__(self, other: Vec) -> Vec:
        return Vec(self.x - other.x, self.y - other.y)

    def __mul__(self, k: float) -> Vec:  # type: ignore[override]
        return Vec(self.x * k, self.y * k)

    def __rmul__(self, k: float) -> Vec:  # type: ignore[override]
        return Vec(self.x * k, self.y * k)

    def __neg__(self) -> Vec:
        return Vec(-self.x, -self.y)

    def dot(self, other: Vec) -> float:
        return self.x * other.x + self.y * other.y

    def cross(self, other: Vec) -> float:
        return self.x * other.y - self.y * other.x

    def norm(self) -> float:
        return math.hypot(self.x, self.y)

    def angle(self) -> float:
        return math.atan2(self.y, self.x)

    def unit(self) -> Vec:
        n = math.hypot(self.x, self.y)
        return Vec(self.x / n, self.y / n)


PointMap = Callable[[Vec], Vec]


def polar(radius: float, angle: float) -> Vec:
    """Point at ``radius`` and polar ``angle`` (radians) about the origin."""
    return Vec(radius * math.cos(angle), radius * math.sin(angle))


def rotation(angle: float) -> PointMap:
    """The map that turns points by ``angle`` (radians, CCW) about the origin."""
    c, s = math.cos(angle), math.sin(angle)

    def apply(p: Vec) -> Vec:
        return Vec(p.x * c - p.y * s, p.x * s + p.y * c)

    return apply


class Line(NamedTuple):
    """A straight segment."""

    start: Vec
    end: Vec

    def reversed(self) -> Line:
        return Line(self.end, self.start)

    def mapped(self, f: PointMap, flips: bool = False) -> Line:
        return Line(f(self.start), f(self.end))

    def point(self, t: float) -> Vec:
        return self.start + (self.end - self.start) * t

    def tangent(self, t: float) -> Vec:
        return (self.end - self.start).unit()

    def with_ends(self, start: Vec, end: Vec) -> Line:
        return Line(start, end)

    def length(self) -> float:
        return (self.end - self.start).norm()


class Arc(NamedTuple):
    """A circular arc from ``start`` to ``end`` about ``center``.

    ``sweep`` is the signed angle swept (radians, CCW positive, |sweep| < 2π).  The end
    points are stored, not recomputed, so that neighbours share them exactly.
    """

    start: Vec
    end: Vec
    center: Vec
    radius: float
    sweep: float

    @staticmethod
    def between(start: Vec, end: Vec, center: Vec, radius: float, ccw: bool) -> Arc:
        """The arc about ``center`` from ``start`` to ``end`` turning CCW or CW."""
        a0 = (start - center).angle()
        a1 = (end - center).angle()
        sweep = a1 - a0
        if ccw:
            while sweep <= 0.0:
                sweep += 2.0 * math.pi
        else:
            while sweep >= 0.0:
                sweep -= 2.0 * math.pi
        return Arc(start, end, center, radius, sweep)

    def reversed(self) -> Arc:
        return Arc(self.end, self.start, self.center, self.radius, -self.sweep)

    def mapped(self, f: PointMap, flips: bool = False) -> Arc:
        sweep = -self.sweep if flips else self.sweep
        return Arc(f(self.start), f(self.end), f(self.center), self.radius, sweep)

    @property
    def start_angle(self) -> float:
        return (self.start - self.center).angle()

    def point(self, t: float) -> Vec:
        if t == 0.0:
            return self.start
        if t == 1.0:
            return self.end
        return self.center + polar(self.radius, self.start_angle + self.sweep * t)

    def tangent(self, t: float) -> Vec:
        a = self.start_angle + self.sweep * t
        s = 1.0 if self.sweep > 0 else -1.0
        return Vec(-math.sin(a) * s, math.cos(a) * s)

    def with_ends(self, start: Vec, end: Vec) -> Arc:
        return Arc(start, end, self.center, self.radius, self.sweep)

    def length(self) -> float:
        return abs(self.sweep) * self.radius


class Cubic(NamedTuple):
    """A cubic Bézier segment with control points ``p0 .. p3``."""

    p0: Vec
    p1: Vec
    p2: Vec
    p3: Vec

    @property
    def start(self) -> Vec:
        return self.p0

    @property
    def end(self) -> Vec:
        return self.p3

    def reversed(self) -> Cubic:
        return Cubic(self.p3, self.p2, self.p1, self.p0)

    def mapped(self, f: PointMap, flips: bool = False) -> Cubic:
        return Cubic(f(self.p0), f(self.p1), f(self.p2), f(self.p3))

    def point(self, t: float) -> Vec:
        """B(t) = (1-t)³P0 + 3(1-t)²t P1 + 3(1-t)t² P2 + t³P3."""
        if t == 0.0:
            return self.p0
        if t == 1.0:
            return self.p3
        u = 1.0 - t
        b0, b1, b2, b3 = u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t
        return Vec(
            b0 * self.p0.x + b1 * self.p1.x + b2 * self.p2.x + b3 * self.p3.x,
            b0 * self.p0.y + b1 * self.p1.y + b2 * self.p2.y + b3 * self.p3.y,
        )

    def derivative(self, t: float) -> Vec:
        """B'(t) = 3[(1-t)²(P1-P0) + 2(1-t)t(P2-P1) + t²(P3-P2)]."""
        u = 1.0 - t
        d0, d1, d2 = self.p1 - self.p0, self.p2 - self.p1, self.p3 - self.p2
        return (d0 * (u * u) + d1 * (2.0 * u * t) + d2 * (t * t)) * 3.0

    def tangent(self, t: float) -> Vec:
        d = self.derivative(t)
        if d.norm() == 0.0:  # coincident control points: use the next one along
            d = (self.p2 - self.p0) if t < 0.5 else (self.p3 - self.p1)
        return d.unit()

    def with_ends(self, start: Vec, end: Vec) -> Cubic:
        return Cubic(start, self.p1, self.p2, end)

    def length(self, steps: int = 64) -> float:
        pts = [self.point(i / steps) for i in range(steps + 1)]
        return sum((pts[i + 1] - pts[i]).norm() for i in range(steps))


Segment = Union[Line, Arc, Cubic]  # noqa: UP007 (a runtime alias, on Python 3.10 too)


def rotate(seg: Segment, angle: float) -> Segment:
    """``seg`` turned by ``angle`` radians about the origin."""
    return seg.mapped(rotation(angle))


def mirror_x(seg: Segment) -> Segment:
    """``seg`` mirrored in the x axis (y → −y)."""
    return seg.mapped(lambda p: Vec(p.x, -p.y), flips=True)


def translate(seg: Segment, dx: float, dy: float) -> Segment:
    """``seg`` moved by (dx, dy)."""
    return seg.mapped(lambda p: Vec(p.x + dx, p.y + dy))


class Pattern(Sequence[Segment]):
    """The segments of ``copies`` copies of a chained period, copy k turned by k·``pitch``.

    A sequence equal to the tuple of its segments, made when first asked for.  Writers that
    know it read each copy's turned points (:meth:`turned_xy`) instead, without making the
    segments: a 10000-tooth gear is then 28 segments and 10000 rotations, not 280000 objects.

    Copy k's points are turned as :func:`rotation` turns them, (x·c − y·s, x·s + y·c) with
    c, s = cos, sin of k·pitch, and each segment ends where the next begins (copy ``copies``
    is copy 0: the chain closes exactly).
    """

    __slots__ = (
        "_builders",
        "_consts",
        "_neg_ys",
        "_pairs",
        "_points",
        "_segments",
        "_xs",
        "_ys",
        "copies",
        "period",
        "pitch",
        "starts",
    )

    def __init__(self, period: tuple[Segment, ...], copies: int, pitch: float) -> None:
        self.period, self.copies, self.pitch = period, copies, pitch
        # Per segment, the points that turn with it: its start, and a cubic's inner control
        # points or an arc's centre.  Its end is the next segment's start: in a copy's list
        # of points, after which come the next copy's first point and the arcs' radii and
        # sweeps.  Each segment is then picked from that list by one itemgetter.
        points: list[Vec] = []
        starts: list[int] = []
        for seg in period:
            starts.append(len(points))
            if isinstance(seg, Cubic):
                points += (seg.p0, seg.p1, seg.p2)
            elif isinstance(seg, Arc):
                points += (seg.start, seg.center)
            else:
                points.append(seg.start)
        after = len(points)
        consts: list[float] = []
        builders: list[tuple[type, Callable[[list[Any]], tuple[Any, ...]]]] = []
        for i, seg in enumerate(period):
            j = starts[i]
            end = starts[i + 1] if i + 1 < len(period) else after
            if isinstance(seg, Cubic):
                builders.append((Cubic, itemgetter(j, j + 1, j + 2, end)))
            elif isinstance(seg, Arc):
                r = after + 1 + len(consts)
                consts += (seg.radius, seg.sweep)
                builders.append((Arc, itemgetter(j, end, j + 1, r, r + 1)))
            else:
                builders.append((Line, itemgetter(j, end)))
        self._points, self._consts, self._builders = points, consts, builders
        #: Where each segment's start is among a copy's points (an arc's centre follows it, a
        #: cubic's inner control points too); the last segment ends at the next copy's first.
        self.starts = tuple(starts)
        self._xs = [p.x for p in points]
        self._ys = [p.y for p in points]
        self._neg_ys = [-y for y in self._ys]
        self._pairs = list(zip(self._xs, self._ys, strict=True))
        self._segments: tuple[Segment, ...] | None = None

    def turned_xy(
        self, k: int, flip_y: bool = False, only: Sequence[int] | None = None
    ) -> tuple[list[float], list[float]]:
        """x and y of copy k's points (each segment's start, then a cubic's inner control points
        or an arc's centre: see :attr:`starts`), as :func:`rotation` turns them; with ``flip_y``,
        x and −y (an SVG's y-down coordinates; negation is exact); with ``only``, just those
        points, in that order."""
        if k in (0, self.copies):
            xs, ys = self._xs, (self._neg_ys if flip_y else self._ys)
            if only is None:
                return xs, ys
            return [xs[n] for n in only], [ys[n] for n in only]
        c, s = math.cos(k * self.pitch), math.sin(k * self.pitch)
        pairs = self._pairs if only is None else [self._pairs[n] for n in only]
        if flip_y:
            return [x * c - y * s for x, y in pairs], [-(x * s + y * c) for x, y in pairs]
        return [x * c - y * s for x, y in pairs], [x * s + y * c for x, y in pairs]

    def segments(self) -> tuple[Segment, ...]:
        """Every copy's segments, chained, as a tuple (made once)."""
        if self._segments is None:
            new = tuple.__new__  # Vec(x, y) etc. without the NamedTuple constructor's Python frame
            vecs = repeat(Vec)
            consts = self._consts
            builders = self._builders
            out: list[Segment] = []
            pts = self._points
            for k in range(self.copies):
                if k + 1 == self.copies:
                    following = self._points
                else:
                    tx, ty = self.turned_xy(k + 1)
                    following = list(map(new, vecs, zip(tx, ty, strict=True)))
                ext = [*pts, following[0], *consts]
                out += [new(cls, pick(ext)) for cls, pick in builders]
                pts = following
            self._segments = tuple(out)
        return self._segments

    def __len__(self) -> int:
        return len(self.period) * self.copies

    @overload
    def __getitem__(self, i: int) -> Segment: ...

    @overload
    def __getitem__(self, i: slice) -> tuple[Segment, ...]: ...

    def __getitem__(self, i: int | slice) -> Segment | tuple[Segment, ...]:
        return self.segments()[i]

    def __iter__(self) -> Iterator[Segment]:
        return iter(self.segments())

    def __reversed__(self) -> Iterator[Segment]:
        return reversed(self.segments())

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Pattern):
            other = other.segments()
        return self.segments() == other

    def __hash__(self) -> int:
        return hash(self.segments())

    def __repr__(self) -> str:
        return f"Pattern({self.copies} copies of {len(self.period)} segments, pitch {self.pitch!r})"


class Contour(NamedTuple):
    """A closed chain of segments on a layer (``CUT`` unless said otherwise)."""

    #: A tuple, or a :class:`Pattern` (which equals the tuple of its segments).
    segments: Sequence[Segment]
    layer: str = "CUT"

    @staticmethod
    def closed(segments: Iterable[Segment], layer: str = "CUT") -> Contour:
        """Chain ``segments`` into a closed contour, sharing every joint exactly.

        Each segment's end is replaced by the next one's start.  Joints further apart than
        :data:`STITCH_TOLERANCE` of the contour's size mean the pieces were not built to
        meet: ValueError.
        """
        segs = list(segments)
        if not segs:
            raise ValueError("a contour needs at least one segment")
        size = max(max(abs(s.start.x), abs(s.start.y)) for s in segs)
        tolerance = STITCH_TOLERANCE * max(size, 1.0)
        out: list[Segment] = []
        n = len(segs)
        for i, seg in enumerate(segs):
            nxt = segs[(i + 1) % n].start
            gap = (seg.end - nxt).norm()
            if gap > tolerance:
                raise ValueError(f"contour pieces {i} and {(i + 1) % n} are {gap:.3g} mm apart")
            out.append(seg.with_ends(seg.start, nxt))
        return Contour(tuple(out), layer)

    @staticmethod
    def patterned(period: Sequence[Segment], count: int, pitch: float, layer: str = "CUT") -> Contour:
        """``count`` copies of ``period``, copy k turned by k·``pitch`` about the origin, chained.

        Bit for bit ``Contour.closed`` of ``period`` followed by ``s.mapped(rotation(k·pitch))``
        for each copy k ≥ 1; its segments are a :class:`Pattern`, made when first asked for.
        Turning keeps distances, so the joints are checked on the first copy only (within it,
        and into the second).
        """
        segs = list(period)
        if count <= 1 or not segs:
            return Contour.closed(segs * count, layer)
        # What closed() checks, on the first copy and its joint into the second.
        size = max(max(abs(s.start.x), abs(s.start.y)) for s in segs)
        tolerance = STITCH_TOLERANCE * max(size, 1.0)
        for i, seg in enumerate(segs):
            nxt = segs[i + 1].start if i + 1 < len(segs) else rotation(pitch)(segs[0].start)
            gap = (seg.end - nxt).norm()
            if gap > tolerance:
                raise ValueError(f"contour pieces {i} and {i + 1} are {gap:.3g} mm apart")
        return Contour(Pattern(tuple(segs), count, pitch), layer)

    def mapped(self, f: PointMap, flips: bool = False) -> Contour:
        return Contour(tuple(s.mapped(f, flips) for s in self.segments), self.layer)

    def rotated(self, angle: float) -> Contour:
        return self.mapped(rotation(angle))

    def translated(self, dx: float, dy: float) -> Contour:
        return self.mapped(lambda p: Vec(p.x + dx, p.y + dy))

    def reversed(self) -> Contour:
        return Contour(tuple(s.reversed() for s in reversed(self.segments)), self.layer)

    def __iter__(self) -> Iterator[Segment]:  # type: ignore[override]
        return iter(self.segments)

    def signed_area(self, steps: int = 16) -> float:
        """Signed area (mm², CCW positive) by the shoelace formula on sampled points."""
        area = 0.0
        for seg in self.segments:
            n = 1 if isinstance(seg, Line) else steps
            prev = seg.start
            for i in range(1, n + 1):
                p = seg.point(i / n)
                area += prev.cross(p)
                prev = p
        return area / 2.0


class MarkLine(NamedTuple):
    """A line that is drawn but never cut (layer ``MARK``)."""

    start: Vec
    end: Vec


class MarkCircle(NamedTuple):
    """A circle that is drawn but never cut (layer ``MARK``)."""

    center: Vec
    radius: float


class MarkText(NamedTuple):
    """A label that is drawn but never cut (layer ``MARK``), ``height`` in mm, left-aligned."""

    position: Vec
    text: str
    height: float


Mark = Union[MarkLine, MarkCircle, MarkText]  # noqa: UP007 (a runtime alias, on Python 3.10 too)


def cross(center: Vec, arm: float) -> tuple[MarkLine, MarkLine]:
    """An axle or centre mark: two lines of half-length ``arm`` through ``center``."""
    return (
        MarkLine(Vec(center.x - arm, center.y), Vec(center.x + arm, center.y)),
        MarkLine(Vec(center.x, center.y - arm), Vec(center.x, center.y + arm)),
    )


class Part(NamedTuple):
    """One piece to cut: its contours (holes first, its outline last) and its marks."""

    name: str
    contours: tuple[Contour, ...]
    marks: tuple[Mark, ...] = ()

    def translated(self, dx: float, dy: float) -> Part:
        return Part(self.name, tuple(c.translated(dx, dy) for c in self.contours), _moved(self.marks, dx, dy))

    def bounds(self) -> tuple[float, float, float, float]:
        return Drawing(self.contours, self.marks).bounds()


def _moved(marks: tuple[Mark, ...], dx: float, dy: float) -> tuple[Mark, ...]:
    out: list[Mark] = []
    d = Vec(dx, dy)
    for mk in marks:
        if isinstance(mk, MarkLine):
            out.append(MarkLine(mk.start + d, mk.end + d))
        elif isinstance(mk, MarkCircle):
            out.append(MarkCircle(mk.center + d, mk.radius))
        else:
            out.append(MarkText(mk.position + d, mk.text, mk.height))
    return tuple(out)


class Drawing(NamedTuple):
    """What a writer draws: cut contours (inner ones first) and marks that are not cut."""

    contours: tuple[Contour, ...]
    marks: tuple[Mark, ...] = ()

    @staticmethod
    def of_parts(parts: Iterable[Part]) -> Drawing:
        """Every part's holes first, then every outline, so that holes are cut before parts fall."""
        parts = list(parts)
        holes = [c for p in parts for c in p.contours[:-1]]
        outlines = [p.contours[-1] for p in parts if p.contours]
        return Drawing(tuple(holes + outlines), tuple(m for p in parts for m in p.marks))

    def bounds(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of every contour and mark, in mm (text by its anchor)."""
        # The extent points of every segment, in order: a cubic's or a line's own points are
        # the segment itself (a tuple of Vecs), so they are taken in bulk.
        points: list[Vec] = []
        more_x: list[float] = []
        more_y: list[float] = []
        for c in self.contours:
            if isinstance(c.segments, Pattern):
                px, py = _pattern_extent_xy(c.segments)
                more_x += px
                more_y += py
                continue
            for seg in c.segments:
                kind = type(seg)
                if kind is Cubic or kind is Line:
                    points += seg  # type: ignore[arg-type]
                else:
                    points += _extent_points(seg)
        xs: list[float] = [p[0] for p in points] + more_x
        ys: list[float] = [p[1] for p in points] + more_y
        for mk in self.marks:
            if isinstance(mk, MarkLine):
                xs += [mk.start.x, mk.end.x]
                ys += [mk.start.y, mk.end.y]
            elif isinstance(mk, MarkCircle):
                xs += [mk.center.x - mk.radius, mk.center.x + mk.radius]
                ys += [mk.center.y - mk.radius, mk.center.y + mk.radius]
            else:
                xs.append(mk.position.x)
                ys.append(mk.position.y)
        return min(xs), min(ys), max(xs), max(ys)


#: Relative margin by which a point must fall short of the pattern's guaranteed extent to be
#: passed over by :func:`_pattern_extent_xy`: far above the few ulps of rounding in a turned
#: point or in its radius.
PATTERN_EXTENT_MARGIN = 1e-9


def _pattern_extent_xy(pattern: Pattern) -> tuple[list[float], list[float]]:
    """x and y of the extent points of a pattern's segments that can be its extremes.

    The same values as :func:`_extent_points` of its segments (every start, which is also a
    segment's end; a cubic's inner control points; an arc's quadrant points), less those
    that cannot decide the bounds.  With R the largest radius of a point, some copy of that
    point lies within half a pitch of each axis direction, so each extreme is at least
    L = R·cos(pitch/2) from the centre; a point nearer the centre than L (an arc, whose
    points are no farther than |centre| + radius) can be passed over.  Of the rest, each
    copy's points are turned as :meth:`Pattern.turned_xy` turns them, and an arc's quadrant
    points come from the arc as its copy turns it, where it reaches an axis.
    """
    period, pitch, starts = pattern.period, pattern.pitch, pattern.starts
    xs0, ys0 = pattern.turned_xy(0)
    centres = {starts[i] + 1 for i, seg in enumerate(period) if isinstance(seg, Arc)}
    radius_of = {n: math.hypot(xs0[n], ys0[n]) for n in range(len(xs0)) if n not in centres}
    reach = max(radius_of.values())
    half = min(abs(pitch), math.pi) / 2.0
    least = reach * math.cos(half) * (1.0 - PATTERN_EXTENT_MARGIN)
    near = [n for n, r in radius_of.items() if r >= least]
    # (start, centre and end point indices, end None for the next copy's first point; radius,
    # sweep, start angle in copy 0) of each arc that can reach beyond ``least``.
    arcs: list[tuple[int, int, int | None, float, float, float]] = []
    for i, seg in enumerate(period):
        if isinstance(seg, Arc) and seg.center.norm() + seg.radius >= least:
            end = starts[i + 1] if i + 1 < len(period) else None
            arcs.append((starts[i], starts[i] + 1, end, seg.radius, seg.sweep, seg.start_angle))
    quarter = math.pi / 2.0
    xs: list[float] = []
    ys: list[float] = []
    for k in range(pattern.copies):
        tx, ty = pattern.turned_xy(k, only=near)
        xs += tx
        ys += ty
        for j, m, e, radius, sweep, a0 in arcs:
            lo = (a0 + k * pitch + min(sweep, 0.0)) / quarter - PATTERN_EXTENT_MARGIN
            hi = (a0 + k * pitch + max(sweep, 0.0)) / quarter + PATTERN_EXTENT_MARGIN
            if math.floor(hi) < math.ceil(lo):
                continue  # it reaches no axis direction: its ends, among the vertices, are its extent
            (sx, cx), (sy, cy) = pattern.turned_xy(k, only=(j, m))
            ex, ey = pattern.turned_xy(k + 1, only=(0,)) if e is None else pattern.turned_xy(k, only=(e,))
            arc = Arc(Vec(sx, sy), Vec(ex[0], ey[0]), Vec(cx, cy), radius, sweep)
            for p in _extent_points(arc)[2:]:
                xs.append(p.x)
                ys.append(p.y)
    return xs, ys


def _extent_points(seg: Segment) -> list[Vec]:
    """Points whose bounding box contains ``seg``: control points, or arc extremes."""
    if isinstance(seg, Cubic):
        return [seg.p0, seg.p1, seg.p2, seg.p3]
    if isinstance(seg, Line):
        return [seg.start, seg.end]
    pts = [seg.start, seg.end]
    a0 = seg.start_angle
    lo, hi = (a0, a0 + seg.sweep) if seg.sweep > 0 else (a0 + seg.sweep, a0)
    k = math.ceil(lo / (math.pi / 2))
    while k * math.pi / 2 < hi:
        pts.append(seg.center + polar(seg.radius, k * math.pi / 2))
        k += 1
    return pts
