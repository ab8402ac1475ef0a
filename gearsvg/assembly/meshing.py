"""What every pair of gears has: its spec and its report, and the sweep that measures how
deep two drawn outlines overlap (or how far apart they stand) as they turn.

A point p is inside an outline when a ray from it, straight away from the gear's centre,
crosses the outline an odd number of times; its depth is the distance along that ray to the
nearest crossing.  The involute's pairs (gearsvg.assembly.involute_mesh) and the pairs of the
other tooth systems (gearsvg.assembly.profile_mesh) are both judged by it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

from gearsvg.errors import Notice
from gearsvg.geometry import Contour, Line, Vec
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.system import Mesh

__all__ = [
    "OVERLAP_TOLERANCE_PER_MODULE",
    "Material",
    "MeshReport",
    "OutlineIndex",
    "PairSpec",
    "deepest",
    "outline_points",
    "rotated",
]


#: Overlap of drawn outlines (mm, per mm of module) below which two outlines count as
#: touching, not colliding: sampling the outlines at 1/200 of a flank leaves this much noise.
OVERLAP_TOLERANCE_PER_MODULE = 2e-4


@dataclass(frozen=True)
class PairSpec:
    """A pinion and its mate (an external gear, or the ring), set in mesh."""

    pinion: GearSpec
    mate: GearSpec
    backlash_mm: float
    backlash_by: str
    center_distance_mm: float
    working_pressure_angle: float
    #: What the two gears are called in parts and messages: the driver (at the origin) first.
    names: tuple[str, str] = ("pinion", "mate")

    @property
    def internal(self) -> bool:
        return self.mate.internal

    @property
    def nominal_center_distance_mm(self) -> float:
        m = self.pinion.module_mm
        z1, z2 = self.pinion.teeth, self.mate.teeth
        return m * (z2 - z1) / 2.0 if self.internal else m * (z1 + z2) / 2.0

    @property
    def ratio(self) -> float:
        """Mate turns per pinion turn: z1/z2 (opposite sense for an external pair)."""
        return self.pinion.teeth / self.mate.teeth

    @property
    def mesh(self) -> Mesh:
        """The pair's teeth as their tooth system's contract has them (its ``contact_ratio``
        reads this)."""
        return Mesh(
            self.pinion.tooth,
            self.mate.tooth,
            self.names,
            self.backlash_mm,
            self.center_distance_mm,
            self.backlash_by,
            self.working_pressure_angle,
        )


class OutlineIndex:
    """A toothed contour, sampled into chords and indexed by polar angle, for inside tests.

    A point is inside the outline when a ray from it, straight away from the gear's centre,
    crosses the outline an odd number of times.  Only the chords whose angular span holds the
    point's polar angle can cross that ray, so they are kept in angular buckets.  Outlines
    with undercut are not star-shaped (their polar angle turns back along the flank), which
    this handles.  ``depth`` is how far along the ray the nearest crossing is, positive inside.

    Every crossing lies between ``r_min`` (the chords' least distance from the centre) and
    ``r_max`` (their farthest end), which bounds the depth of a point outside that annulus
    without looking at a chord (:meth:`depth_bound`).
    """

    def __init__(self, contour: Contour, per_segment: int = 24, buckets: int = 4096) -> None:
        pts: list[tuple[float, float]] = []
        for seg in contour.segments:
            n = 1 if isinstance(seg, Line) else per_segment
            pts += [(q.x, q.y) for q in (seg.point(i / n) for i in range(n))]
        self.n = buckets
        self.bins: list[list[tuple[float, float, float, float]]] = [[] for _ in range(buckets)]
        self.r_max = max(math.hypot(x, y) for x, y in pts)
        self.r_min = min(_chord_distance(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts)))
        two_pi = 2.0 * math.pi
        for i in range(len(pts)):
            (x0, y0), (x1, y1) = pts[i], pts[(i + 1) % len(pts)]
            a0, a1 = math.atan2(y0, x0), math.atan2(y1, x1)
            span = (a1 - a0 + math.pi) % two_pi - math.pi
            lo = a0 if span >= 0 else a0 + span
            k0 = math.floor((lo % two_pi) / two_pi * buckets)
            k1 = k0 + math.ceil(abs(span) / two_pi * buckets) + 1
            for k in range(k0, k1 + 1):
                self.bins[k % buckets].append((x0, y0, x1, y1))

    def depth_bound(self, r: float, internal: bool) -> float:
        """An upper bound of the material's depth (:func:`_depth`) at a point r from the centre.

        Outside the annulus r_min..r_max the nearest crossing is at least the distance to it:
        beyond r_max an external gear's point is outside by r − r_max or more; within r_min a
        ring's point is in its bore, out of its material, by r_min − r or more.
        """
        if internal:
            return r - self.r_min if r < self.r_min else math.inf
        return self.r_max - r if r > self.r_max else math.inf

    def depth(self, p: Vec) -> float:
        """How far inside the outline p lies, along its radial ray (negative: outside)."""
        r = math.hypot(p.x, p.y)
        if r == 0.0:
            return math.inf
        ux, uy = p.x / r, p.y / r
        k = int(((math.atan2(p.y, p.x)) % (2.0 * math.pi)) / (2.0 * math.pi) * self.n) % self.n
        crossings = 0
        nearest = math.inf
        for x0, y0, x1, y1 in self.bins[k]:
            # Where the chord meets the line through the centre along u: solve o + t·u = a + s·(b − a).
            dx, dy = x1 - x0, y1 - y0
            den = ux * dy - uy * dx
            if den == 0.0:
                continue
            s_ = (ux * y0 - uy * x0) / den * -1.0
            if not (0.0 <= s_ < 1.0):
                continue
            t = (x0 + s_ * dx) * ux + (y0 + s_ * dy) * uy
            if t <= 0.0:
                continue
            if t > r:
                crossings += 1
            nearest = min(nearest, abs(t - r))
        return nearest if crossings % 2 == 1 else -nearest


def _chord_distance(a: tuple[float, float], b: tuple[float, float]) -> float:
    """The least distance from the centre to the chord ab."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    ll = dx * dx + dy * dy
    s = 0.0 if ll == 0.0 else min(1.0, max(0.0, -(a[0] * dx + a[1] * dy) / ll))
    return math.hypot(a[0] + s * dx, a[1] + s * dy)


class Material(Protocol):
    """What :func:`deepest` looks a point up in: an :class:`OutlineIndex`, or a gear's pins
    (gearsvg.assembly.profile_mesh)."""

    def depth(self, p: Vec) -> float: ...

    def depth_bound(self, r: float, internal: bool) -> float: ...


def deepest(
    points: list[Vec],
    place: tuple[float, float, Vec, Vec, float, float],
    index: Material,
    internal: bool,
    worst: float,
) -> float:
    """max(worst, the deepest of ``points`` in the material of ``index``), each point p placed
    as turn₂(turn₁(p) + a − b): place = (cos₁, sin₁, a, b, cos₂, sin₂).

    A point whose ``depth_bound`` is no deeper than ``worst`` cannot raise it and is not looked
    up: the result is the same as looking up every point.
    """
    c1, s1, a, b, c2, s2 = place
    for p in points:
        # The same operations, in the same order, as rotated(rotated(p, c1, s1) + a - b, c2, s2).
        x = (p.x * c1 - p.y * s1 + a.x) - b.x
        y = (p.x * s1 + p.y * c1 + a.y) - b.y
        w = Vec(x * c2 - y * s2, x * s2 + y * c2)
        if index.depth_bound(math.hypot(w.x, w.y), internal) <= worst:
            continue
        worst = max(worst, _depth(index, internal, w))
    return worst


def _depth(index: Material, internal: bool, p: Vec) -> float:
    """How far p lies inside the gear's material (negative: outside).

    An external gear's material is inside its toothed outline; a ring's, outside it.
    """
    d = index.depth(p)
    return -d if internal else d


def rotated(p: Vec, c: float, s: float) -> Vec:
    """p turned about the origin by the angle whose cosine and sine are c and s."""
    return Vec(p.x * c - p.y * s, p.x * s + p.y * c)


def outline_points(contour: Contour, per_segment: int = 12) -> list[Vec]:
    """Points along the contour: each line's start, ``per_segment`` per curve."""
    out: list[Vec] = []
    for seg in contour.segments:
        n = 1 if isinstance(seg, Line) else per_segment
        out.extend(seg.point(i / n) for i in range(n))
    return out


@dataclass(frozen=True)
class MeshReport:
    """What ``info --mate`` prints and ``pair`` warns about."""

    center_distance_mm: float
    nominal_center_distance_mm: float
    working_pressure_angle_deg: float
    contact_ratio: float
    backlash_mm: float
    backlash_by: str
    warnings: tuple[Notice, ...]
    collides_at_rest_mm: float  # > 0: the drawn parts overlap as laid out
    #: The deepest overlap of the drawn outlines through a pitch, at rest or turning (0: none).
    collision_mm: float = 0.0
    #: What makes them collide, where a warning says it (its cause "tip-interference",
    #: "involute-interference" or "collision"), in the words a refusal quotes; None: no collision.
    collision_cause: Notice | None = None
    #: The least clearance of the drawn outlines through a pitch (radially, at the sampled
    #: points and positions): for conjugate flanks the same as laid out, and finer sampled.
    least_gap_mm: float = math.inf
