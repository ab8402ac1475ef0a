"""What every pair of gears has: its spec and its report, and the sweep that measures how
deep two drawn outlines overlap (or how far apart they stand) as they turn.

A point p is inside an outline when a ray from it, straight away from the gear's centre,
crosses the outline an odd number of times; its depth (or, outside, its gap) is its Euclidean
distance to the outline, along the outline's normal.  The involute's pairs
(gearsvg.assembly.involute_mesh) and the pairs of the other tooth systems
(gearsvg.assembly.profile_mesh) are both judged by it.
"""

from __future__ import annotations

import math
from operator import itemgetter
from typing import Protocol

from gearsvg.errors import Notice
from gearsvg.geometry import Arc, Contour, Line, Segment, Vec
from gearsvg.geometry.chords import Probe, chord_sag, outline_points, segment_foot
from gearsvg.geometry.hulls import doubled_area, hull_points, length_bound, radius_range, winds_round_centre
from gearsvg.geometry.patterns import Pattern
from gearsvg.geometry.search import golden_section_min
from gearsvg.geometry.segments import point_function
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.system import Mesh
from gearsvg.records import frozen

__all__ = [
    "OVERLAP_TOLERANCE_PER_MODULE",
    "Material",
    "MeshReport",
    "OutlineIndex",
    "PairSpec",
    "deepest",
    "outline_points",
]


#: Overlap of drawn outlines (mm, per mm of module) below which two outlines count as
#: touching, not colliding: sampling the outlines at 1/200 of a flank leaves this much noise.
OVERLAP_TOLERANCE_PER_MODULE = 2e-4

#: Grid cells across an outline's depth (tip to root) in which its chords are looked up.
CELLS_PER_DEPTH = 8

#: Segments per block of an outline that is not a pattern of copies (a pattern's block is a
#: copy): the chords are made a block at a time, when a look-up first needs them.
BLOCK_SEGMENTS = 8

#: Buckets beyond the angles of a block's box that its chords may be filed in: a chord is
#: filed one bucket past its span, and the buckets of a box's corners and of a chord's ends
#: may each round the other way.
BUCKET_MARGIN = 3

#: Relative (and absolute, mm) widening of the hulls' radii and boxes: the chords' sample
#: points are computed, and may stray from the exact hull by a few units in the last place.
RADIUS_NOISE = 1e-12

#: Angular buckets each side of a point, at most, whose chords' radii bound its depth
#: (:meth:`OutlineIndex.window_bound`): wider windows cost more to scan than the look-ups
#: they save.
WINDOW_BUCKETS = 16

#: Golden-section steps that search a sampled curve between its samples for the deepest point
#: (or the least gap): 0.618^16 narrows a sample step to 5e-4 of it, and the depth near its
#: extreme varies with the square of the parameter.
REFINE_STEPS = 16


@frozen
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


#: A chord in a grid cell: (x0, y0, dx, dy, |d|², segment, t0, t1).
_CellChord = tuple[float, float, float, float, float, int, float, float]


class OutlineIndex:
    """A toothed contour, split into chords and indexed, for the signed distance of a point to
    it: how far inside (positive) or outside (negative) the outline it lies.

    Inside or outside: a ray from the point, straight away from the gear's centre, crosses the
    outline an odd number of times when it is inside.  Only the chords whose angular span
    holds the point's polar angle can cross that ray, so they are kept in angular buckets.
    Outlines with undercut are not star-shaped (their polar angle turns back along the flank),
    which this handles.

    How far: the Euclidean distance to the outline, along its normal (not along the ray, which
    on a nearly radial flank is many times longer).  The chords also lie in a square grid of
    cells; the chords of the point's own angular bucket give an upper bound d of the distance,
    and only the cells within d of the point can hold a nearer chord.  A chord is within
    ``sag`` of its segment, so the nearest point of the outline lies on a segment whose chord
    is within 2·sag of the nearest chord: on each such segment the foot of the normal is
    found (:func:`segment_foot`), and the nearest foot is the distance.  Near the outline (as
    near as the chords stray from it) the side is the foot's, left of the outline's direction
    inside a counter-clockwise outline, not the chords'.

    The chords are made and filed a block of segments at a time (a tooth of a patterned
    outline), when a look-up first comes within reach of the block: a mesh looks up points
    near the line of centres only, a few teeth of a wheel's hundred.  A block's segments lie
    in the convex hull of their control points (an arc's: of its tangent polygon), so the
    angular buckets a block's chords can reach are known before its chords are made; a
    look-up makes every block that reaches its own bucket, and every block that reaches the
    angles of the disc about the point that it searches.  The chords, their buckets and their
    cells are the same whenever they are made, and no look-up depends on the order of the
    chords in a bucket or a cell (crossings are counted, distances minimised, candidates
    sorted): a look-up gives the same answer whatever was looked up before it.

    The outline lies between ``r_min`` and ``r_max`` from the centre (the least and the
    greatest distance of its segments' hulls, widened by float noise), which bounds the
    distance of a point outside that annulus without looking at a chord
    (:meth:`depth_bound`); each bucket's greatest and least chord radii bound it closer, about
    the point's own angle (:meth:`window_bound`).
    """

    def __init__(self, contour: Contour, per_segment: int = 24, buckets: int = 4096) -> None:
        segs = self.segments = contour.segments
        self.per_segment = per_segment
        self.n = buckets
        count = len(segs)
        size = len(segs.period) if isinstance(segs, Pattern) else BLOCK_SEGMENTS
        self._blocks = [(j0, min(j0 + size, count)) for j0 in range(0, count, size)]
        #: Per angular bucket, the blocks not yet made whose chords can reach it, and 1 while it
        #: has any.  () until it has one: 4,096 empty lists an index cost more than its filing.
        self._pending: list[list[int] | tuple[()]] = [()] * buckets
        self._waiting = bytearray(buckets)
        self._made = [False] * len(self._blocks)
        self._unmade = len(self._blocks)
        self.sag = 0.0
        # The farthest point of each segment's hull, and the nearest of its points (for the
        # cells' size only: r_min, a bound, is made when a ring first asks for it).
        far, near = 0.0, math.inf
        length, samples = 0.0, 0
        hypot = math.hypot
        for b, (j0, j1) in enumerate(self._blocks):
            xs: list[float] = []
            ys: list[float] = []
            for j in range(j0, j1):
                seg = segs[j]
                n = 1 if isinstance(seg, Line) else per_segment
                samples += n
                self.sag = max(self.sag, chord_sag(seg, n))
                hull = hull_points(seg)
                xs += [x for x, _ in hull]
                ys += [y for _, y in hull]
                radii = [hypot(x, y) for x, y in hull]
                near = min(near, *radii)
                far = max(far, radius_range(seg, hull)[1] if isinstance(seg, Arc) else max(radii))
                length += length_bound(seg, hull)
            self._file(b, min(xs), min(ys), max(xs), max(ys))
        self.r_max = far * (1.0 + RADIUS_NOISE) + RADIUS_NOISE
        self._r_min: float | None = None
        self._turn: float | None = None
        # An eighth of the outline's depth, or twice its mean chord: a cell holds a few chords
        # of each curve through it, and a gap of a tooth's depth spans a few cells.
        self.cell = max(2.0 * length / samples, (self.r_max - near) / CELLS_PER_DEPTH, 1e-9)
        #: Per angular bucket, its chords as (x0, y0, dx, dy, |d|²) (() until one is filed).
        self.bins: list[list[tuple[float, float, float, float, float]] | tuple[()]] = [()] * buckets
        #: Per grid cell, its chords as (x0, y0, dx, dy, |d|², segment, t0, t1).
        self.cells: dict[tuple[int, int], list[_CellChord]] = {}
        #: Per angular bucket, the greatest distance of an end of its chords from the centre,
        #: and the least distance of a chord (filed with the chords).
        self._far = [-math.inf] * buckets
        self._near = [math.inf] * buckets
        self._encloses: bool | None = None
        self._bucket_angle = 2.0 * math.pi / buckets
        # Nearer the centre than this, a chord point may lie in another bucket than the outline
        # point within sag of it.
        self._sag_radius = self.sag / math.sin(self._bucket_angle) + self.sag

    @property
    def r_min(self) -> float:
        """At most the least distance of the outline from the centre: the segments' hulls',
        widened by float noise (made when first asked for)."""
        if self._r_min is None:
            lo = min(radius_range(seg, hull_points(seg))[0] for seg in self.segments)
            self._r_min = max(0.0, lo * (1.0 - RADIUS_NOISE) - RADIUS_NOISE)
        return self._r_min

    @property
    def turn(self) -> float:
        """+1: the outline runs counter-clockwise (its inside on the left), −1 clockwise: the
        sign of its area (made when first asked for)."""
        if self._turn is None:
            self._turn = 1.0 if sum(map(doubled_area, self.segments)) > 0.0 else -1.0
        return self._turn

    @property
    def encloses_centre(self) -> bool:
        """Whether the outline winds round its centre (gearsvg.geometry.hulls.winds_round_centre;
        made when first asked for)."""
        if self._encloses is None:
            self._encloses = winds_round_centre(self.segments)
        return self._encloses

    def _file(self, b: int, x0: float, y0: float, x1: float, y1: float) -> None:
        """Note block b in the pending list of every bucket its chords can reach: those of the
        angles of its hull's box (x0, y0)–(x1, y1), and BUCKET_MARGIN more each side."""
        n = self.n
        noise = RADIUS_NOISE * (1.0 + max(abs(x0), abs(y0), abs(x1), abs(y1)))
        x0, y0, x1, y1 = x0 - noise, y0 - noise, x1 + noise, y1 + noise
        if x0 <= 0.0 <= x1 and y0 <= 0.0 <= y1:
            first, last = 0, n - 1  # about the centre: every angle
        else:
            # A box clear of the centre spans under half a turn: its corners' angles from its
            # middle's give its extent.
            mid = math.atan2((y0 + y1) / 2.0, (x0 + x1) / 2.0)
            turns = [
                (math.atan2(y, x) - mid + math.pi) % (2.0 * math.pi) - math.pi
                for x, y in ((x0, y0), (x1, y0), (x0, y1), (x1, y1))
            ]
            first = math.floor((mid + min(turns)) / (2.0 * math.pi) * n) - BUCKET_MARGIN
            last = math.floor((mid + max(turns)) / (2.0 * math.pi) * n) + BUCKET_MARGIN
            if last - first >= n - 1:
                first, last = 0, n - 1
        pending, waiting = self._pending, self._waiting
        for k in range(first, last + 1):
            kk = k % n
            blocks = pending[kk]
            if blocks:
                blocks.append(b)
            else:
                pending[kk], waiting[kk] = [b], 1

    def _need(self, first: int, last: int) -> None:
        """Make every block whose chords can reach buckets first..last (taken round the turn)."""
        n = self.n
        if last - first >= n - 1:
            first, last = 0, n - 1
        first %= n
        last %= n
        waiting = self._waiting
        if first <= last:
            if waiting.find(1, first, last + 1) < 0:
                return
            spans = [(first, last)]
        else:
            if waiting.find(1, first) < 0 and waiting.find(1, 0, last + 1) < 0:
                return
            spans = [(first, n - 1), (0, last)]
        pending, made = self._pending, self._made
        for lo, hi in spans:
            for k in range(lo, hi + 1):
                if waiting[k]:
                    for b in pending[k]:
                        if not made[b]:
                            self._make(b)
                    pending[k] = ()
                    waiting[k] = 0

    def _make(self, b: int) -> None:
        """Make block b's chords and file them in their buckets and cells.

        Its samples are ``per_segment`` equal parameter steps of each curve (a line's start),
        its last chord ending at the next segment's start: the chords of the whole outline's
        samples taken in order, closed.
        """
        self._made[b] = True
        self._unmade -= 1
        j0, j1 = self._blocks[b]
        segs = self.segments
        per_segment = self.per_segment
        pts: list[tuple[float, float]] = []
        params: list[tuple[int, float, float]] = []
        for j in range(j0, j1):
            seg = segs[j]
            n = 1 if isinstance(seg, Line) else per_segment
            xy = point_function(seg)  # seg.point's own values, without a Vec for each
            pts += [xy(i / n) for i in range(n)]
            params += [(j, i / n, (i + 1) / n) for i in range(n)]
        pts.append(point_function(segs[j1 % len(segs)])(0.0))
        buckets = self.n
        two_pi = 2.0 * math.pi
        pi = math.pi
        bins, cells, c = self.bins, self.cells, self.cell
        far, near = self._far, self._near
        floor = math.floor
        hypot = math.hypot
        angles = [math.atan2(y, x) for x, y in pts]
        radii = [hypot(x, y) for x, y in pts]
        for i in range(len(params)):
            i1 = i + 1
            (x0, y0), (x1, y1) = pts[i], pts[i1]
            a0, a1 = angles[i], angles[i1]
            span = (a1 - a0 + pi) % two_pi - pi
            lo = a0 if span >= 0 else a0 + span
            k0 = floor((lo % two_pi) / two_pi * buckets)
            k1 = k0 + math.ceil(abs(span) / two_pi * buckets) + 1
            dx, dy = x1 - x0, y1 - y0
            ll = dx * dx + dy * dy
            bucketed = (x0, y0, dx, dy, ll)
            r0, r1 = radii[i], radii[i1]
            out = r0 if r0 > r1 else r1
            # The centre's distance to the chord (geometry.hulls.origin_distance), from the ends'
            # radii already made: calling it costs 1 % of a pair's whole command.
            s = 0.0 if ll == 0.0 else -(x0 * dx + y0 * dy) / ll
            inn = r0 if s <= 0.0 else r1 if s >= 1.0 else hypot(x0 + s * dx, y0 + s * dy)
            for k in range(k0, k1 + 1):
                kk = k % buckets
                if filed := bins[kk]:
                    filed.append(bucketed)
                else:
                    bins[kk] = [bucketed]
                if out > far[kk]:
                    far[kk] = out
                if inn < near[kk]:
                    near[kk] = inn
            j, ta, tb = params[i]
            chord = (x0, y0, dx, dy, ll, j, ta, tb)
            gx0, gx1 = floor(x0 / c), floor(x1 / c)
            if gx1 < gx0:
                gx0, gx1 = gx1, gx0
            gy0, gy1 = floor(y0 / c), floor(y1 / c)
            if gy1 < gy0:
                gy0, gy1 = gy1, gy0
            for gx in range(gx0, gx1 + 1):
                for gy in range(gy0, gy1 + 1):
                    key = (gx, gy)
                    held = cells.get(key)
                    if held is None:
                        cells[key] = [chord]
                    else:
                        held.append(chord)

    def depth_bound(self, r: float, internal: bool) -> float:
        """An upper bound of the material's depth (:meth:`material_depth`) at a point r from the
        centre.

        Outside the annulus r_min..r_max the outline is at least the distance to it away:
        beyond r_max an external gear's point is outside by r − r_max or more; within r_min a
        ring's point is in its bore, out of its material, by r_min − r or more.
        """
        if internal:
            return r - self.r_min if r < self.r_min else math.inf
        return self.r_max - r if r > self.r_max else math.inf

    def window_bound(self, px: float, py: float, r: float, internal: bool, worst: float) -> float:
        """An upper bound of :meth:`material_depth` at p = (px, py), r = |p|, that is no deeper
        than ``worst`` wherever the radii of the chords about p's angle show p that far out of
        the material; else inf.

        Let c = max(−worst, 0) and take the m buckets each side of p's bucket k, with
        r·sin(m·w) ≥ c for buckets of angle w (sin x ≥ 2x/π).  An outline point q of those
        buckets lies within ``sag`` of a chord point q′ of buckets k − m − 1..k + m + 1 (|q′|
        ≥ sag/sin w puts q′ within a bucket of q), so |q| ≤ R, the greatest chord end there
        plus sag; any other outline point lies at least m·w from p's angle, at least r·sin(m·w)
        ≥ c from p.  So beyond R, p is outside the outline (its ray crosses nothing) by at
        least min(r − R, c).  A ring's outline, winding round its centre and clear of it by
        more than sag/sin w + sag, lies at least ρ (the least chord distance there, less sag)
        from the centre in those buckets: within ρ, p is on the centre's side, inside the
        outline, out of the ring's material, by at least min(ρ − r, c).  Either margin is
        also at least 3·sag, where the chords' crossings (not the foot's side) decide.
        """
        if r == 0.0:
            return math.inf
        cap = -worst if worst < 0.0 else 0.0
        n = self.n
        turn = cap * (math.pi / 2.0) / (r * self._bucket_angle) * (1.0 + 1e-9)
        if turn >= WINDOW_BUCKETS:
            return math.inf
        # The property's cache read by hand: its call, once per point looked at, costs 0.4 % of
        # a pair's whole command.
        enclosed = self._encloses
        if enclosed is None:
            enclosed = self.encloses_centre
        if not enclosed or (internal and self.r_min <= self._sag_radius):
            return math.inf
        m = math.ceil(turn) + 1
        if m * self._bucket_angle > math.pi / 2.0:
            return math.inf  # sin x ≥ 2x/π holds up to a quarter turn
        k = int((math.atan2(py, px) % (2.0 * math.pi)) / (2.0 * math.pi) * n) % n
        lo, hi = k - m - 1, k + m + 2
        if lo < 0 or hi > n or self._waiting.find(1, lo, hi) >= 0:
            self._need(lo, hi - 1)
        radii = self._near if internal else self._far
        if lo < 0:
            window = radii[lo % n :] + radii[:hi]
        elif hi > n:
            window = radii[lo:] + radii[: hi - n]
        else:
            window = radii[lo:hi]
        sag = self.sag
        least = max(cap, 3.0 * sag)
        if internal:
            rho = (min(window) - sag) * (1.0 - RADIUS_NOISE) - RADIUS_NOISE
            return -cap if rho - r >= least else math.inf
        big = (max(max(window), self._sag_radius) + sag) * (1.0 + RADIUS_NOISE) + RADIUS_NOISE
        return -cap if r - big >= least else math.inf

    def _scan(self, px: float, py: float) -> tuple[bool, float, float, int]:
        """(whether (px, py) is inside, an upper bound of its distance to the chords, its distance
        from the centre, its angular bucket): its radial ray's crossings beyond it, and the
        nearest chord of its own bucket."""
        r = math.hypot(px, py)
        if r == 0.0:
            return True, math.inf, r, 0
        ux, uy = px / r, py / r
        k = int((math.atan2(py, px) % (2.0 * math.pi)) / (2.0 * math.pi) * self.n) % self.n
        if self._waiting[k]:
            self._need(k, k)
        crossings = 0
        bound = math.inf
        hypot = math.hypot
        for x0, y0, dx, dy, ll in self.bins[k]:
            ex, ey = px - x0, py - y0
            # s = min(1, max(0, projection)), written out: the same value, without two calls.
            if ll == 0.0:
                s = 0.0
            else:
                s = (ex * dx + ey * dy) / ll
                if s <= 0.0:
                    s = 0.0
                elif s >= 1.0:
                    s = 1.0
            d = hypot(ex - s * dx, ey - s * dy)
            if d < bound:
                bound = d
            # Where the chord meets the line through the centre along u: solve t·u = a + s·(b − a).
            den = ux * dy - uy * dx
            if den == 0.0:
                continue
            s_ = (ux * y0 - uy * x0) / den * -1.0
            if not (0.0 <= s_ < 1.0):
                continue
            if (x0 + s_ * dx) * ux + (y0 + s_ * dy) * uy > r:
                crossings += 1
        return crossings % 2 == 1, bound, r, k

    def depth(self, p: Vec, inside_within: float = math.inf, outside_within: float = math.inf) -> float:
        """The signed distance of p to the outline: positive inside, negative outside.

        Exact when it is under ``inside_within`` inside or ``outside_within`` outside; beyond
        that, any value at least that far, on the right side.
        """
        px, py = p.x, p.y
        inside, bound, r, k = self._scan(px, py)
        if bound == math.inf:
            return math.inf
        sag = self.sag
        # Within 3·sag of the nearer of the bound and what is asked for: every chord that can
        # hold the nearest point, and every chord within 2·sag of the nearest of them.
        reach = min(bound + sag, inside_within if inside else outside_within) + 3.0 * sag
        if self._unmade:
            # Every block that can come within reach: a point within reach lies within
            # asin(reach/|p|) ≤ (π/2)·reach/|p| of p's polar angle.
            n = self.n
            if reach >= r:
                self._need(0, n - 1)
            else:
                m = math.ceil(reach / r * n / 4.0) + BUCKET_MARGIN
                lo, hi = k - m, k + m
                if lo < 0 or hi >= n or self._waiting.find(1, lo, hi + 1) >= 0:
                    self._need(lo, hi)
        # Every chord that can hold the nearest point: within reach of p, in the cells there.
        c = self.cell
        near = math.inf
        keep = math.inf
        cells = self.cells
        found: list[tuple[float, int, float]] = []
        hypot = math.hypot
        gy0, gy1 = math.floor((py - reach) / c), math.floor((py + reach) / c) + 1
        for gx in range(math.floor((px - reach) / c), math.floor((px + reach) / c) + 1):
            for gy in range(gy0, gy1):
                held = cells.get((gx, gy))
                if held is None:
                    continue
                for x0, y0, dx, dy, ll, j, ta, tb in held:
                    ex, ey = px - x0, py - y0
                    # s = min(1, max(0, projection)), written out (as in _scan).
                    if ll == 0.0:
                        s = 0.0
                    else:
                        s = (ex * dx + ey * dy) / ll
                        if s <= 0.0:
                            s = 0.0
                        elif s >= 1.0:
                            s = 1.0
                    d = hypot(ex - s * dx, ey - s * dy)
                    if d <= reach and d <= keep:
                        found.append((d, j, ta + s * (tb - ta)))
                        if d < near:
                            near, keep = d, d + 2.0 * sag
        cap = inside_within if inside else outside_within
        if near - sag >= cap:
            # No nearer than asked for: at least that far, on its side.
            d = max(cap, near - sag)
            return d if inside else -d
        best, best_j, best_t = math.inf, 0, 0.0
        seen: set[int] = set()
        for d, j, t in sorted(found):
            if d > near + 2.0 * sag:
                break
            if j in seen:
                continue
            seen.add(j)
            seg = self.segments[j]
            t = segment_foot(seg, p, t)
            q = seg.point(t)
            e = math.hypot(px - q.x, py - q.y)
            if e < best:
                best, best_j, best_t = e, j, t
        if best <= 2.0 * sag:
            # As near as the chords stray from the outline their crossings may err: the side
            # of the outline at the foot decides.
            inside = self._left_of(best_j, best_t, p)
        return best if inside else -best

    def _left_of(self, j: int, t: float, p: Vec) -> bool:
        """Whether p, whose foot on the outline is segment j at t, lies on the outline's inside.

        Inside a counter-clockwise outline is on the left of its direction.  At a corner (a
        foot at a segment's end) p is inside a convex corner when it is left of both
        segments' directions there, and inside a reflex one when it is left of either.
        """
        segs = self.segments
        seg = segs[j]
        if 0.0 < t < 1.0:
            q, d = seg.point(t), seg.tangent(t)
            return self.turn * d.cross(p - q) > 0.0
        if t <= 0.0:
            q, t_in, t_out = seg.start, segs[j - 1].tangent(1.0), seg.tangent(0.0)
        else:
            q, t_in, t_out = seg.end, seg.tangent(1.0), segs[(j + 1) % len(segs)].tangent(0.0)
        left_in = self.turn * t_in.cross(p - q) > 0.0
        left_out = self.turn * t_out.cross(p - q) > 0.0
        if self.turn * t_in.cross(t_out) >= 0.0:
            return left_in and left_out
        return left_in or left_out

    def material_depth(self, p: Vec, internal: bool, floor: float) -> float:
        """How far p lies inside the gear's material (negative: outside): an external gear's
        material is inside its toothed outline, a ring's outside it.  Exact where it is above
        ``floor``; at or below it, any value at or below it."""
        cap = max(-floor, 0.0)
        if internal:
            return -self.depth(p, cap, math.inf)
        return self.depth(p, math.inf, cap)


class Material(Protocol):
    """What :func:`deepest` looks a point up in: an :class:`OutlineIndex`, or a gear's pins
    (gearsvg.assembly.profile_mesh)."""

    def material_depth(self, p: Vec, internal: bool, floor: float) -> float: ...

    def depth_bound(self, r: float, internal: bool) -> float: ...

    def window_bound(self, px: float, py: float, r: float, internal: bool, worst: float) -> float: ...


def deepest(
    points: list[Vec],
    place: tuple[float, float, Vec, Vec, float, float],
    index: Material,
    internal: bool,
    worst: float,
) -> float:
    """max(worst, the deepest of ``points`` in the material of ``index``), each point p placed
    as turn₂(turn₁(p) + a − b): place = (cos₁, sin₁, a, b, cos₂, sin₂).  The depth is the
    signed Euclidean distance to the material's boundary (negative: the gap to it).

    A point whose ``depth_bound`` (its radius alone) or ``window_bound`` (the chords about its
    angle) is no deeper than ``worst`` cannot raise it and is not looked up: the result is the
    same as looking up every point.  Where the deepest is one of
    :func:`outline_points`, the curve it was sampled from is searched about it by golden
    section: between samples two curves come closer than at them.
    """
    c1, s1, a, b, c2, s2 = place

    def placed(p: Vec) -> Vec:
        # turn₂(turn₁(p) + a − b), each turn (x·c − y·s, x·s + y·c), in the order written.
        x = (p.x * c1 - p.y * s1 + a.x) - b.x
        y = (p.x * s1 + p.y * c1 + a.y) - b.y
        return Vec(x * c2 - y * s2, x * s2 + y * c2)

    ax, ay, bx, by = a.x, a.y, b.x, b.y
    bound = index.depth_bound
    hypot = math.hypot
    #: (sort key, depth bound, point, placed x, placed y)
    near: list[tuple[float, float, Vec, float, float, float]] = []
    for p in points:
        px, py = p
        # turn₂(turn₁(p) + a − b), each turn (x·c − y·s, x·s + y·c), in the order written.
        x = (px * c1 - py * s1 + ax) - bx
        y = (px * s1 + py * c1 + ay) - by
        wx, wy = x * c2 - y * s2, x * s2 + y * c2
        r = hypot(wx, wy)
        most = bound(r, internal)
        if most > worst:
            near.append((-r if internal else r, most, p, wx, wy, r))
    # The points nearest the material's centre first (a ring's: farthest), likeliest the
    # deepest: the others are then looked up only as far as they could still be deeper.
    near.sort(key=itemgetter(0))
    best: Vec | None = None
    lookup = index.material_depth
    window = index.window_bound
    new = tuple.__new__  # Vec(wx, wy) without the NamedTuple constructor's Python frame
    for _, most, p, wx, wy, r in near:
        if most <= worst or window(wx, wy, r, internal, worst) <= worst:
            continue
        d = lookup(new(Vec, (wx, wy)), internal, worst)
        if d > worst:
            worst, best = d, p
    if isinstance(best, Probe):
        for seg, lo, hi in best.around:
            # The depth changes no faster than the point moves, so over the span it stays above
            # this floor, and is looked up exactly throughout.
            floor = worst - 2.0 * max((seg.point(lo) - best).norm(), (seg.point(hi) - best).norm()) - 1e-9

            def shallowness(t: float, seg: Segment = seg, floor: float = floor) -> float:
                return -index.material_depth(placed(seg.point(t)), internal, floor)

            found = golden_section_min(shallowness, lo, hi, REFINE_STEPS)
            worst = max(worst, -found.fx)
    return worst


@frozen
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
    #: The least clearance of the drawn outlines through a pitch (the Euclidean distance
    #: between them, at the sampled positions): for conjugate flanks the same as laid out.
    least_gap_mm: float = math.inf
