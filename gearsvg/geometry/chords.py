"""A segment's chords and its nearest points: how far equal parameter steps' chords may stray
from it (the mesh check samples outlines so), the foot of a point's normal on it, and the
points a contour is probed at, each with the spans about it.

The mesh check (gearsvg.assembly.meshing: its OutlineIndex, and deepest) reads them.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from gearsvg.geometry.contours import Contour
from gearsvg.geometry.segments import Arc, Cubic, Line, Segment, point_function
from gearsvg.geometry.vectors import Vec

__all__ = ["FOOT_STEPS", "Probe", "chord_sag", "outline_points", "segment_foot"]


#: Newton steps for the foot of a point on a cubic, from the nearest chord's parameter: it
#: converges in 3 or 4; what is left is float noise.
FOOT_STEPS = 12


def segment_foot(seg: Segment, p: Vec, t: float) -> float:
    """The parameter of the point of ``seg`` nearest p, from a start ``t`` near it.

    A line: the projection, clamped to its ends.  An arc: the polar angle of p about its centre,
    clamped to its sweep.  A cubic B: Newton on (B − p)·B′ = 0, whose derivative is
    |B′|² + (B − p)·B″, clamped to [0, 1].
    """
    if isinstance(seg, Line):
        d = seg.end - seg.start
        ll = d.dot(d)
        return 0.0 if ll == 0.0 else min(1.0, max(0.0, (p - seg.start).dot(d) / ll))
    if isinstance(seg, Arc):
        a = (p - seg.center).angle() - seg.start_angle
        u = (a % (2.0 * math.pi)) / seg.sweep if seg.sweep > 0 else -((-a) % (2.0 * math.pi)) / seg.sweep
        if u <= 1.0:
            return u
        # Beyond the sweep: the nearer end.
        return 1.0 if (p - seg.end).norm() < (p - seg.start).norm() else 0.0
    assert isinstance(seg, Cubic)
    # Cubic.point and .derivative and the Vec arithmetic, written out on floats: the same
    # operations in the same order (so the same bits), without a Vec for each of them.
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = seg
    px, py = p
    # B′'s differences and B″'s second differences do not change with t.
    ax, ay, bx, by, cx, cy = x1 - x0, y1 - y0, x2 - x1, y2 - y1, x3 - x2, y3 - y2
    sx, sy = x2 - x1 * 2.0 + x0, y2 - y1 * 2.0 + y0
    qx, qy = x3 - x2 * 2.0 + x1, y3 - y2 * 2.0 + y1
    for _ in range(FOOT_STEPS):
        u = 1.0 - t
        if t == 0.0:
            ex, ey = x0 - px, y0 - py
        elif t == 1.0:
            ex, ey = x3 - px, y3 - py
        else:
            b0, b1, b2, b3 = u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t
            ex = (b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3) - px
            ey = (b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3) - py
        w0, w1, w2 = u * u, 2.0 * u * t, t * t
        dx, dy = (ax * w0 + bx * w1 + cx * w2) * 3.0, (ay * w0 + by * w1 + cy * w2) * 3.0
        ddx, ddy = (sx * u + qx * t) * 6.0, (sy * u + qy * t) * 6.0
        f, df = ex * dx + ey * dy, (dx * dx + dy * dy) + (ex * ddx + ey * ddy)
        if df <= 0.0:
            break
        nt = min(1.0, max(0.0, t - f / df))
        if abs(nt - t) < 1e-13:
            t = nt
            break
        t = nt
    return t


def chord_sag(seg: Segment, n: int) -> float:
    """How far ``n`` equal parameter steps' chords may stray from ``seg``.

    A line: 0.  An arc of radius r: a chord of angle δ sags r(1 − cos(δ/2)).  A cubic of
    control points Q0..Q3: a chord over a parameter step h is within h²·max|B''|/8 of it, and
    |B''| ≤ 6·max(|Q0 − 2Q1 + Q2|, |Q1 − 2Q2 + Q3|).
    """
    if isinstance(seg, Line):
        return 0.0
    if isinstance(seg, Arc):
        return seg.radius * (1.0 - math.cos(min(abs(seg.sweep) / n, math.pi) / 2.0))
    assert isinstance(seg, Cubic)
    # (Q0 − Q1·2) + Q2 and (Q1 − Q2·2) + Q3 on floats, as the Vec operations do them.
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = seg
    d1 = math.hypot((x0 - x1 * 2.0) + x2, (y0 - y1 * 2.0) + y2)
    d2 = math.hypot((x1 - x2 * 2.0) + x3, (y1 - y2 * 2.0) + y3)
    return 6.0 * max(d1, d2) / (8.0 * n * n)


class Probe(Vec):
    """A point of :func:`outline_points`, with where it was sampled: ``around`` holds the
    (segment, from, to) parameter spans between it and its neighbouring samples."""

    around: tuple[tuple[Segment, float, float], ...]


def outline_points(
    contour: Contour, per_segment: int = 12, keep: Callable[[Segment], bool] | None = None
) -> list[Vec]:
    """Points along the contour: each line's start, ``per_segment`` per curve (of the segments
    ``keep`` keeps, by default all)."""
    out: list[Vec] = []
    segs = contour.segments
    for j, seg in enumerate(segs):
        if keep is not None and not keep(seg):
            continue
        n = 1 if isinstance(seg, Line) else per_segment
        before = segs[j - 1]
        nb = 1 if isinstance(before, Line) else per_segment
        xy = point_function(seg)  # seg.point's own values, without a Vec for each
        for i in range(n):
            p = Probe(*xy(i / n))
            ahead = (seg, i / n, min(1.0, (i + 1) / n))
            p.around = ((seg, (i - 1) / n, ahead[2]),) if i else ((before, 1.0 - 1.0 / nb, 1.0), ahead)
            out.append(p)
    return out
