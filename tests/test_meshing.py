"""The outline index of every mesh check (gearsvg.assembly.meshing.OutlineIndex): made a block
of segments at a time, as look-ups need them, and giving the same answers as an index made
whole, in any order of look-ups; and its window bound, which skips no point that the exact
outline puts deeper than the worst so far."""

from __future__ import annotations

import math
import random

import pytest

from gearsvg.assembly import involute_mesh, meshing
from gearsvg.assembly.involute_mesh import make_pair, mesh_report
from gearsvg.assembly.meshing import OutlineIndex, outline_points
from gearsvg.geometry import Contour, Vec
from gearsvg.parts.gear import toothed_contour
from gearsvg.parts.spec import GearSpec

#: The outlines indexed, and their blocks' sizes when they are plain tuples: a wheel (a
#: pattern of 81 teeth), a ring's 48, a pinion of 9 with undercut, the wheel's segments as a
#: plain tuple (blocks of eight segments, not teeth), and the pinion's and the ring's a
#: segment a block (a look-up then needs blocks beyond its own angle's: a flank across a
#: tooth space, a root arc round a corner).
OUTLINES = {
    "wheel-81": (lambda: toothed_contour(GearSpec(module_mm=2, teeth=81)), None),
    "ring-48": (lambda: toothed_contour(GearSpec(module_mm=1, teeth=48, internal=True)), None),
    "pinion-9": (lambda: toothed_contour(GearSpec(module_mm=3, teeth=9)), None),
    "wheel-81-tuple": (lambda: Contour(tuple(toothed_contour(GearSpec(module_mm=2, teeth=81)).segments)), 8),
    "pinion-9-by-segment": (
        lambda: Contour(tuple(toothed_contour(GearSpec(module_mm=3, teeth=9)).segments)),
        1,
    ),
    "ring-48-by-segment": (
        lambda: Contour(tuple(toothed_contour(GearSpec(module_mm=1, teeth=48, internal=True)).segments)),
        1,
    ),
}


def _outline(name: str, monkeypatch: pytest.MonkeyPatch) -> Contour:
    make, block = OUTLINES[name]
    if block is not None:
        monkeypatch.setattr(meshing, "BLOCK_SEGMENTS", block)
    return make()


def _probes(contour: Contour, count: int) -> list[Vec]:
    """Points on, just off and well off the outline, and anywhere in and about its annulus,
    in a fixed shuffled order."""
    rng = random.Random(20261225)
    on = outline_points(contour)
    radii = [math.hypot(p.x, p.y) for p in on]
    lo, hi = min(radii), max(radii)
    out: list[Vec] = []
    for _ in range(count):
        p = on[rng.randrange(len(on))]
        r = math.hypot(p.x, p.y)
        off = rng.choice([0.0, 1e-6, -1e-6, 1e-3, -1e-3, 0.05, -0.05, 0.5, -0.5])
        out.append(Vec(p.x * (1.0 + off / r), p.y * (1.0 + off / r)))
        a, s = rng.uniform(0.0, 2.0 * math.pi), rng.uniform(0.5 * lo, hi + (hi - lo))
        out.append(Vec(s * math.cos(a), s * math.sin(a)))
    rng.shuffle(out)
    return out


def _answers(index: OutlineIndex, probes: list[Vec]) -> list[tuple[float, float, float]]:
    """Each probe's depth, uncapped and capped both ways (a mesh check's floors)."""
    return [
        (index.depth(p), index.depth(p, inside_within=0.01), index.depth(p, outside_within=0.01))
        for p in probes
    ]


def _made_whole(contour: Contour) -> OutlineIndex:
    index = OutlineIndex(contour)
    index._need(0, index.n - 1)
    return index


@pytest.mark.parametrize("name", list(OUTLINES), ids=list(OUTLINES))
def test_a_lazy_index_answers_as_one_made_whole_in_any_order(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Each look-up of a fresh index makes only the blocks within its reach; its answers, in
    one order and in the reverse order, are the bits of an index made whole first."""
    contour = _outline(name, monkeypatch)
    probes = _probes(contour, 150)
    whole = _answers(_made_whole(contour), probes)
    forward = _answers(OutlineIndex(contour), probes)
    backward = _answers(OutlineIndex(contour), probes[::-1])[::-1]
    assert forward == whole
    assert backward == whole


@pytest.mark.parametrize("name", list(OUTLINES), ids=list(OUTLINES))
def test_the_outline_lies_in_the_annulus(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """r_min and r_max, from the segments' hulls, hold the outline (every segment sampled at
    400 points), and lie within a thousandth of a module of its own extremes (a looser
    annulus would only look more points up)."""
    contour = _outline(name, monkeypatch)
    index = OutlineIndex(contour)
    radii = [math.hypot(*seg.point(i / 400)) for seg in contour.segments for i in range(401)]
    assert index.r_min <= min(radii) <= index.r_min + 1e-3
    assert index.r_max - 1e-3 <= max(radii) <= index.r_max


def test_a_mesh_makes_only_the_teeth_near_it() -> None:
    """An 81-tooth wheel's mesh with an 18-tooth pinion makes the chords of a few of its teeth,
    not of all 81: the look-ups fall near the line of centres."""
    involute_mesh._drawn.cache_clear()
    involute_mesh._turned.cache_clear()
    pair = make_pair(GearSpec(module_mm=2, teeth=18), 81, 0.08, "center", {})
    mesh_report(pair)
    wheel = involute_mesh._drawn(GearSpec(tooth=pair.mate.tooth))[1]
    made = sum(wheel._made)
    assert len(wheel._made) == 81
    assert 1 <= made <= 8


#: Worst depths found so far (mm; negative: a gap) that the bound is asked against.
WORSTS = [-0.5, -0.05, -0.01, 0.0, 0.02]

#: Points of the truth polygon per run of it indexed for the nearest look-up.
TRUTH_RUN = 16


def _truth(contour: Contour, internal: bool, probes: list[Vec]) -> tuple[list[float], float]:
    """(each probe's material depth, how far the truth may err): from the oracle's polygon of
    the outline (tests.meshcheck.contour_points: not the index's chords, buckets or feet) by
    shapely, inside an external gear's outline, outside a ring's.  The error is twice the
    polygon's sag: its arcs' chords' (ARC_SAGITTA_MM), and its cubics' over 1/CUBIC_SAMPLES of
    the parameter, h²·max|B″|/8 with |B″| ≤ 6·max|Q0 − 2Q1 + Q2|, |Q1 − 2Q2 + Q3|."""
    import numpy as np
    import shapely

    from tests.meshcheck import ARC_SAGITTA_MM, CUBIC_SAMPLES, contour_points
    from tests.oracle import pieces_of

    sag = ARC_SAGITTA_MM
    for piece in pieces_of(contour):
        if piece.kind == "cubic":
            (x0, y0), (x1, y1), (x2, y2), (x3, y3) = piece.pts
            bend = max(
                math.hypot(x0 - 2 * x1 + x2, y0 - 2 * y1 + y2), math.hypot(x1 - 2 * x2 + x3, y1 - 2 * y2 + y3)
            )
            sag = max(sag, 6.0 * bend / (8.0 * CUBIC_SAMPLES**2))
    ring = contour_points(contour)
    polygon = shapely.Polygon(ring)
    closed = np.vstack([ring, ring[:1]])
    lines = np.array(
        [shapely.LineString(closed[i : i + TRUTH_RUN + 1]) for i in range(0, len(ring), TRUTH_RUN)]
    )
    tree = shapely.STRtree(lines)
    xy = np.array([(p.x, p.y) for p in probes], dtype=float).reshape(-1, 2)
    points = shapely.points(xy)
    which, nearest = tree.query_nearest(points)
    distance = np.full(len(probes), np.inf)
    np.minimum.at(distance, which, shapely.distance(points[which], lines[nearest]))
    inside = shapely.contains_xy(polygon, xy[:, 0], xy[:, 1])
    signed = np.where(inside, distance, -distance)
    return [float(d) for d in (-signed if internal else signed)], 2.0 * sag + 1e-9


#: The outlines the window bound is tried on (the wheel's blocks of eight add nothing to the
#: pinion's of one segment).
WINDOWED = [name for name in OUTLINES if name != "wheel-81-tuple"]


@pytest.mark.parametrize("name", WINDOWED, ids=WINDOWED)
def test_the_window_bound_skips_no_point_that_could_be_deeper(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Wherever ``window_bound`` says a point is no deeper than the worst so far, the exact
    outline agrees: its depth is at most that worst (against five worsts, at 300 points on,
    near, off and about the outline, a ring's material outside its outline); and the bound
    does skip points: with a gap of 0.05 mm the worst, half or more of those 0.1 mm or more out
    of the material, and more of them than their radius alone (``depth_bound``) skips."""
    contour = _outline(name, monkeypatch)
    internal = name.startswith("ring")
    index = OutlineIndex(contour)
    assert index.encloses_centre
    # And rings of points a tenth of a millimetre apart (at most 2,400 round), across tooth
    # spaces and teeth and just beyond the tips (a ring's: within its tips), whose nearest
    # outline may lie a few buckets away: a window too narrow would skip some of them.
    lo, hi = index.r_min, index.r_max
    middle = lo + 0.5 * (hi - lo)
    radii = (lo - 0.3, lo - 0.1, middle) if internal else (middle, hi + 0.1, hi + 0.3)
    count = min(2400, math.ceil(2.0 * math.pi * hi / 0.1))
    across = [
        Vec(s * math.cos(a), s * math.sin(a))
        for i in range(count)
        for s in radii
        for a in [2.0 * math.pi * (i + 0.37) / count]
    ]
    probes = _probes(contour, 150)
    everywhere = probes + across
    skipped = [
        (p, worst)
        for p in everywhere
        for worst in WORSTS
        if index.window_bound(p.x, p.y, math.hypot(p.x, p.y), internal, worst) <= worst
    ]
    depths, slack = _truth(contour, internal, [p for p, _ in skipped] + probes)
    assert slack < 1e-3
    wrong = [(p, worst, d) for (p, worst), d in zip(skipped, depths, strict=False) if d > worst + slack]
    assert wrong == []
    out = by_window = by_radius = 0
    for p, depth in zip(probes, depths[len(skipped) :], strict=True):
        r = math.hypot(p.x, p.y)
        if depth <= -0.1:
            out += 1
            by_window += index.window_bound(p.x, p.y, r, internal, -0.05) <= -0.05
            by_radius += index.depth_bound(r, internal) <= -0.05
    assert by_window >= out / 2
    assert by_window > by_radius


def test_an_outline_off_its_centre_is_never_bounded_by_its_window() -> None:
    """An outline that does not wind round its centre (a gear moved off it, as a rack's lies
    off the pinion's axle) may leave buckets without chords: no window bounds it."""
    contour = toothed_contour(GearSpec(module_mm=2, teeth=12)).translated(40.0, 0.0)
    index = OutlineIndex(contour)
    assert not index.encloses_centre
    far = [Vec(40.0 + 30.0 * math.cos(a / 10), 30.0 * math.sin(a / 10)) for a in range(63)]
    assert all(index.window_bound(p.x, p.y, math.hypot(p.x, p.y), False, -0.1) == math.inf for p in far)
