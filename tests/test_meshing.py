"""The outline index of every mesh check (gearsvg.assembly.meshing.OutlineIndex): made a block
of segments at a time, as look-ups need them, and giving the same answers as an index made
whole, in any order of look-ups."""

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
