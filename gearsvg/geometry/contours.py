"""Closed contours: chains of segments in which each end *is* the next start (the same floats),
so that writers emit shared vertices once and readers see an exactly closed outline.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence

from gearsvg.geometry.patterns import Pattern
from gearsvg.geometry.segments import Arc, Line, Segment, mirror_x
from gearsvg.geometry.vectors import ORIGIN, PointMap, Vec, rotation
from gearsvg.records import frozen

#: Largest gap, relative to the contour's size, that :func:`Contour.closed` closes by
#: snapping an end point onto the next start point.  Pieces built from the same formulas but
#: turned by different angles agree to about 1e-15 of their radius, and dropped degenerate
#: pieces are under 1e-9 of a module; a gap larger than this is a construction bug.
STITCH_TOLERANCE = 1e-9


@frozen
class Contour:
    """A closed chain of segments on a layer (``CUT`` unless said otherwise).

    A value: equal when its segments and layer are, hashable, copied and pickled as one.
    Iterating it gives its segments.
    """

    #: A tuple, or a :class:`Pattern` (which equals the tuple of its segments).
    segments: Sequence[Segment]
    layer: str = "CUT"

    def __reduce__(self) -> tuple[type[Contour], tuple[Sequence[Segment], str]]:
        # Pickled and copied by its fields through the constructor, whatever the Python
        # version's default for frozen slotted classes.
        return (Contour, (self.segments, self.layer))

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
        for each copy k ≥ 1, where copies in 4 (or 2) equal blocks are the first block's turned
        by exact quarter (or half) turns (:meth:`Pattern.turn`); its segments are a
        :class:`Pattern`, made when first asked for.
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

    def __iter__(self) -> Iterator[Segment]:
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


def mirrored_period(
    half: Sequence[Segment], pitch_angle: float, middle_radius: float, gap_radius: float | None, tiny: float
) -> tuple[tuple[Segment, ...], tuple[Segment, ...]]:
    """(period, U): one period symmetric in the x axis, made from H, its half below the axis.

    H runs CCW up to the axis; U is H mirrored in the axis (y → −y) and reversed.  The period
    is H, an arc about the origin of ``middle_radius`` from H's end to U's start (where they
    are more than ``tiny`` apart), U, and an arc of ``gap_radius`` from U's end to H's start
    turned by ``pitch_angle`` (where those are more than ``tiny`` apart, and ``gap_radius`` is
    not None).  Ends closer than ``tiny`` are made the same floats: U's start is H's end, U's
    last end is H's start turned.
    """
    upper = [mirror_x(s).reversed() for s in reversed(half)]
    segs: list[Segment] = list(half)
    if (upper[0].start - half[-1].end).norm() > tiny:
        segs.append(Arc.between(half[-1].end, upper[0].start, ORIGIN, middle_radius, ccw=True))
    else:
        upper[0] = upper[0].with_ends(half[-1].end, upper[0].end)
    segs.extend(upper)
    next_start = rotation(pitch_angle)(half[0].start)
    if gap_radius is not None and (next_start - upper[-1].end).norm() > tiny:
        segs.append(Arc.between(upper[-1].end, next_start, ORIGIN, gap_radius, ccw=True))
    else:
        segs[-1] = segs[-1].with_ends(segs[-1].start, next_start)
        upper[-1] = segs[-1]
    return tuple(segs), tuple(upper)
