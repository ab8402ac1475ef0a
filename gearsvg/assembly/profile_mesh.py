"""The rotation mesh check (a tooth system's ``mesh_check`` "rotation": the cycloidal's, the
lantern's, and any system's of its own): the drawn outlines turned through a pitch.

Simpler than the involute's (gearsvg.assembly.involute_mesh.mesh_report, which has a line of action):
the pair is set as drawn (gearsvg.assembly.pair.pair_placement), the driver turns through one
of its pitches in steps and the driven gear by the exact ratio, and at each step the deepest
penetration of either drawn outline into the other is measured, as the involute's sweep does.
A gear whose tooth system has holes of its own (a lantern's disc) meshes with what fills them,
its pins: their circles are its material in the mesh, not the disc.
"""

from __future__ import annotations

import math
from functools import lru_cache

from gearsvg.assembly.meshing import (
    OVERLAP_TOLERANCE_PER_MODULE,
    RADIUS_NOISE,
    Material,
    MeshReport,
    OutlineIndex,
    PairSpec,
    deepest,
    outline_points,
)
from gearsvg.errors import Notice
from gearsvg.geometry import Arc, Contour, Segment, Vec
from gearsvg.geometry.hulls import bounding_disc
from gearsvg.numfmt import fmt_mm
from gearsvg.parts.gear import toothed_contour
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.registry import profile_holes, warnings_of
from gearsvg.profiles.system import Value

__all__ = ["contact_ratio_of", "profile_mesh_dimensions", "profile_mesh_report", "rotation_overlap"]


class _Pins:
    """A gear's pins (the circles of its tooth system's holes, a lantern's), as material that
    gearsvg.assembly.involute_mesh.deepest looks points up in."""

    def __init__(self, holes: tuple[Contour, ...]) -> None:
        self.pins: list[tuple[Vec, float]] = []
        for h in holes:
            arc = h.segments[0]
            assert isinstance(arc, Arc)
            self.pins.append((arc.center, arc.radius))
        # The pins' centres all lie on one circle (a lantern's pitch circle), and their radii
        # are one radius: a point's depth in any pin is at most rp − | |p| − rc |.
        self.circle = self.pins[0][0].norm()
        self.radius = max(r for _, r in self.pins)

    def depth(self, p: Vec) -> float:
        """How far p lies inside the nearest pin (negative: outside them all)."""
        return max(r - (p - c).norm() for c, r in self.pins)

    def material_depth(self, p: Vec, internal: bool, floor: float) -> float:
        """:meth:`depth`, exact at every point (a pin is a circle: no search)."""
        return self.depth(p)

    def depth_bound(self, r: float, internal: bool) -> float:
        return self.radius - abs(r - self.circle)

    def window_bound(self, px: float, py: float, r: float, internal: bool, worst: float) -> float:
        """No bound: a pin's depth is exact, and as cheap to measure."""
        return math.inf


class _Body:
    """A gear's meshing material in its own frame: an indexed toothed outline, or pins (the
    circles of its tooth system's holes), and the points of its boundary that can come within
    ``reach`` of ``near`` while the gear turns by up to ``turn``: a point p moves |p|·turn along
    its arc at most, so its distance to ``near`` changes by no more than that."""

    def __init__(self, spec: GearSpec, near: Vec, reach: float, turn: float) -> None:
        holes = profile_holes(spec.tooth)
        contours = holes or (toothed_contour(spec),)
        self.material: Material = _Pins(holes) if holes else OutlineIndex(contours[0])
        # (p − near).norm() and p.norm(), on floats in the same order: the same bits.
        nx, ny = near
        hypot = math.hypot

        # Whether the point (x, y) can come within reach or, given ρ, any point of the disc of
        # radius ρ about it (as the involute pair's, gearsvg.assembly.involute_mesh): only
        # segments whose bounding disc can reach are probed.
        def reaches(x: float, y: float, rho: float = 0.0) -> bool:
            d = hypot(x - nx, y - ny)
            if rho:
                d -= rho + RADIUS_NOISE * (1.0 + d)
            return d <= reach + (hypot(x, y) + rho) * turn

        def keep(seg: Segment) -> bool:
            return reaches(*bounding_disc(seg))

        self.points = [p for c in contours for p in outline_points(c, 16, keep) if reaches(*p)]

    def deepest(
        self, points: list[Vec], place: tuple[float, float, Vec, Vec, float, float], worst: float
    ) -> float:
        """max(worst, the deepest of ``points`` placed as gearsvg.assembly.involute_mesh.deepest does)."""
        return deepest(points, place, self.material, False, worst)


class _Pair:
    def __init__(self, pair: PairSpec) -> None:
        self.pair = pair
        a = pair.center_distance_mm
        self.mate_c = Vec(a, 0.0)
        d1, d2 = pair.pinion, pair.mate
        # Points of one gear that can reach the other: within the other's tip circle (+ margin).
        m = d1.module_mm
        # The driver turns through one of its pitches, the driven gear through one of its own.
        # In the driven gear's own frame, set at rest as drawn (turned by mate_turn(0)), the
        # driver's centre is (−a, 0) turned back by that angle.
        u0 = self.mate_turn(0.0)
        driver_c = Vec(-a * math.cos(u0), a * math.sin(u0))
        self.driver = _Body(d1, self.mate_c, d2.tip_radius_mm + 2.0 * m, 2.0 * math.pi / d1.teeth)
        self.driven = _Body(d2, driver_c, d1.tip_radius_mm + 2.0 * m, 2.0 * math.pi / d2.teeth)

    def mate_turn(self, t: float) -> float:
        pair = self.pair
        return math.pi - math.pi / pair.mate.teeth - t * pair.pinion.teeth / pair.mate.teeth

    def overlap(self, t: float, extra: float = 0.0) -> float:
        """Deepest penetration (mm) of either body into the other, the driver turned by t and
        the driven gear by the exact ratio plus ``extra``."""
        u = self.mate_turn(t) + extra
        ct, st, cu, su = math.cos(t), math.sin(t), math.cos(u), math.sin(u)
        origin = Vec(0.0, 0.0)
        # Driver points into the driven gear's frame, then the driven gear's into the driver's.
        worst = self.driven.deepest(self.driver.points, (ct, st, origin, self.mate_c, cu, -su), -math.inf)
        return self.driver.deepest(self.driven.points, (cu, su, self.mate_c, origin, ct, -st), worst)


@lru_cache(maxsize=16)
def rotation_overlap(pair: PairSpec, steps: int = 40) -> tuple[float, float]:
    """(at rest, worst through one pitch of the driver): the deepest penetration in mm.

    A function of the pair alone, its outlines as drawn (cached, as the involute's sweep is: a
    command or a batch that measures one pair twice measures it once; a DXF's arcs are another
    pair's outlines than an SVG's cubics)."""
    mesh = _Pair(pair)
    pitch = 2.0 * math.pi / pair.pinion.teeth
    at_rest = mesh.overlap(0.0)
    return at_rest, max(at_rest, *(mesh.overlap(pitch * k / steps) for k in range(1, steps)))


def profile_mesh_report(
    pair: PairSpec, names: tuple[str, str] | None = None, sweep_steps_per_pitch: int = 40
) -> MeshReport:
    """Centre distance, backlash and warnings of a pair, checked by rotation."""
    names = names or pair.names
    # A pair's ratio and leaves warnings are the same for both gears: say them once, named
    # after the first gear that has them.
    seen: set[str] = set()
    unique: list[Notice] = []
    for name, g, driving in zip(names, (pair.pinion, pair.mate), (True, False), strict=True):
        for w in warnings_of(g.tooth, driving):
            if w not in seen:
                seen.add(w)
                unique.append(Notice.of(w).prefixed(f"{name}: "))
    tol = OVERLAP_TOLERANCE_PER_MODULE * pair.pinion.module_mm
    at_rest, sweep = rotation_overlap(pair, sweep_steps_per_pitch)
    if sweep > tol:
        unique.append(
            Notice("collision", f"the drawn outlines collide by up to {fmt_mm(sweep)} mm as they turn")
        )
    # No line of action: the contact ratio is the arc of action (recess, along the generating
    # circle or the pin path) over the circular pitch (gearsvg.parts.system_dimensions).
    a = pair.center_distance_mm
    return MeshReport(
        a,
        a,
        0.0,
        contact_ratio_of(pair),
        pair.backlash_mm,
        pair.backlash_by,
        tuple(unique),
        at_rest if at_rest > tol else 0.0,
        sweep if sweep > tol else 0.0,
        None,
        -sweep,
    )


def contact_ratio_of(pair: PairSpec) -> float:
    """A pair's contact ratio, as its tooth system gives it (ToothSystem.contact_ratio; for a
    cycloidal or lantern pair the wheel's arc of action, recess only, over the circular pitch)."""
    return pair.pinion.system.contact_ratio(pair.mesh)


def profile_mesh_dimensions(pair: PairSpec, rep: MeshReport) -> dict[str, Value]:
    """The mesh data ``gearsvg info --mate`` prints of a pair checked by rotation."""
    return {
        "mate_teeth": pair.mate.teeth,
        "center_distance_mm": rep.center_distance_mm,
        "contact_ratio": rep.contact_ratio,
        "backlash_mm": rep.backlash_mm,
        "backlash_by": "thinner teeth",
        "least_gap_mm": rep.least_gap_mm,
    }
