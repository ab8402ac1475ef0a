"""What bounds a segment before it is sampled: points whose convex hull holds it, the least
and the greatest distance of its points from the origin, a bound of its length, and the
integral of x dy − y dx along it (Green: summed round a closed contour, twice its area), and
whether a closed run of segments winds round the centre.

The mesh check's outline index (gearsvg.assembly.meshing.OutlineIndex) reads them to file a
block of segments before making its chords.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

from gearsvg.geometry.segments import Arc, Cubic, Line, Segment


def hull_points(seg: Segment) -> list[tuple[float, float]]:
    """Points whose convex hull holds ``seg``: a line's ends, a cubic's control points, and an
    arc's ends with the corners of its tangent polygon (pieces of at most a quarter turn,
    each within the triangle of its chord and its end tangents, whose apex lies r/cos(h/2)
    from the centre for a piece of angle h)."""
    if isinstance(seg, Line):
        return [seg.start, seg.end]
    if isinstance(seg, Cubic):
        return list(seg)
    assert isinstance(seg, Arc)
    (cx, cy), a0, r = seg.center, seg.start_angle, seg.radius
    pieces = max(1, math.ceil(abs(seg.sweep) / (math.pi / 2.0)))
    h = seg.sweep / pieces
    apex = r / math.cos(h / 2.0)
    out: list[tuple[float, float]] = [seg.start, seg.end]
    for i in range(pieces):
        a = a0 + h * (i + 0.5)
        out.append((cx + apex * math.cos(a), cy + apex * math.sin(a)))
        b = a0 + h * (i + 1)
        out.append((cx + r * math.cos(b), cy + r * math.sin(b)))
    return out


def bounding_disc(seg: Segment) -> tuple[float, float, float]:
    """(cx, cy, ρ): a disc holding ``seg``, about the mean of its :func:`hull_points`, to the
    farthest of them (the hull, and so the segment, lies within it)."""
    hull = hull_points(seg)
    cx = sum(x for x, _ in hull) / len(hull)
    cy = sum(y for _, y in hull) / len(hull)
    return cx, cy, max(math.hypot(x - cx, y - cy) for x, y in hull)


def radius_range(seg: Segment, hull: list[tuple[float, float]]) -> tuple[float, float]:
    """(at most the least, at least the greatest) distance from the centre of a point of ``seg``.

    A line: its distance and its farther end.  An arc of centre c and radius r: | |c| − r | and
    |c| + r.  A cubic: the distance of its control points' hull (0 when it holds the centre;
    else its nearest edge, one of the six pairs of points) and its farthest control point.
    """
    if isinstance(seg, Arc):
        c = math.hypot(*seg.center)
        return abs(c - seg.radius), c + seg.radius
    far = max(math.hypot(x, y) for x, y in hull)
    if isinstance(seg, Line):
        return origin_distance(hull[0], hull[1]), far
    if _holds_centre(hull):
        return 0.0, far
    return min(origin_distance(a, b) for i, a in enumerate(hull) for b in hull[i + 1 :]), far


def _holds_centre(quad: list[tuple[float, float]]) -> bool:
    """Whether the centre lies in the convex hull of four points: in one of their triangles."""
    for i in range(4):
        (ax, ay), (bx, by), (cx, cy) = (quad[j] for j in range(4) if j != i)
        d1 = ax * by - ay * bx
        d2 = bx * cy - by * cx
        d3 = cx * ay - cy * ax
        if (d1 >= 0.0 and d2 >= 0.0 and d3 >= 0.0) or (d1 <= 0.0 and d2 <= 0.0 and d3 <= 0.0):
            return True
    return False


def length_bound(seg: Segment, hull: list[tuple[float, float]]) -> float:
    """At least the length of ``seg``: a line's, an arc's r·|sweep|, a cubic's control polygon."""
    if isinstance(seg, Arc):
        return seg.radius * abs(seg.sweep)
    return sum(math.dist(hull[i], hull[i + 1]) for i in range(len(hull) - 1))


#: Gauss–Legendre nodes and weights on [0, 1], three points: exact for a cubic's x·y′ − y·x′,
#: a polynomial of degree 5.
_GAUSS3 = (
    (0.5 - math.sqrt(0.15), 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.5 + math.sqrt(0.15), 5.0 / 18.0),
)


def doubled_area(seg: Segment) -> float:
    """∫ x dy − y dx along ``seg``: summed round a contour, twice its signed area (Green).

    A line: x0·y1 − x1·y0.  An arc of radius r and sweep θ: its chord's, plus r²(θ − sin θ)
    (twice the circular segment between them).  A cubic: three-point Gauss–Legendre, exact.
    """
    if not isinstance(seg, Cubic):
        (x0, y0), (x1, y1) = seg.start, seg.end
        chord = x0 * y1 - x1 * y0
        if isinstance(seg, Line):
            return chord
        return chord + seg.radius * seg.radius * (seg.sweep - math.sin(seg.sweep))
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = seg
    total = 0.0
    for t, w in _GAUSS3:
        u = 1.0 - t
        b0, b1, b2, b3 = u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t
        d0, d1, d2 = 3.0 * u * u, 6.0 * u * t, 3.0 * t * t
        x, y = b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3, b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3
        dx = d0 * (x1 - x0) + d1 * (x2 - x1) + d2 * (x3 - x2)
        dy = d0 * (y1 - y0) + d1 * (y2 - y1) + d2 * (y3 - y2)
        total += w * (x * dy - y * dx)
    return total


def origin_distance(a: tuple[float, float], b: tuple[float, float]) -> float:
    """The least distance from the centre to the chord ab."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    ll = dx * dx + dy * dy
    s = 0.0 if ll == 0.0 else min(1.0, max(0.0, -(a[0] * dx + a[1] * dy) / ll))
    return math.hypot(a[0] + s * dx, a[1] + s * dy)


def winds_round_centre(segments: Sequence[Segment]) -> bool:
    """Whether a closed run of segments winds round the centre: the polar angle's turn along
    each segment, from its start to its end, summed, is a whole turn.  Each segment's hull's
    box must be clear of the centre (a box clear of it spans under half a turn, so the turn is
    the difference of the end angles taken within ±π); False where one holds the centre."""
    total = 0.0
    for seg in segments:
        hull = hull_points(seg)
        xs, ys = [x for x, _ in hull], [y for _, y in hull]
        if min(xs) <= 0.0 <= max(xs) and min(ys) <= 0.0 <= max(ys):
            return False
        (x0, y0), (x1, y1) = seg.start, seg.end
        total += (math.atan2(y1, x1) - math.atan2(y0, x0) + math.pi) % (2.0 * math.pi) - math.pi
    return abs(total) > math.pi
