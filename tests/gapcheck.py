"""True gaps and depths between the gears of a written pair file, with shapely.

The file is read back as a reader reads it (tests/readback.py); its cut outlines are sorted
to their gear by where their centroid lies, each gear's centre found from its own outlines (a
toothed outline's centroid, or the mean of a disc's pin circles).  The gears are set at their
centre distance as the file draws them (the driver at the origin), turned through one pitch
of the driver, and at each step shapely measures the least distance between them, or, where
they overlap, the deepest point of either boundary inside the other gear's material.
Nothing here reads gearsvg's gaps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LinearRing, Polygon

from tests.readback import svg_outlines

#: Read-back flattening (mm): far under the 1 µm to which gaps are compared.
SAG_MM = 2e-5


@dataclass
class Body:
    """One gear as read back, in its own frame: its material's boundary rings and polygon."""

    rings: list[np.ndarray]
    material: shapely.Geometry


def _centroid(points: np.ndarray) -> np.ndarray:
    c = Polygon(points).centroid
    return np.array([c.x, c.y])


def bodies(data: bytes, driver_teeth: int, pins: int) -> tuple[Body, Body]:
    """The driver and the driven gear of a pair file, each centred on its own axle.

    The driver is the toothed outline of ``driver_teeth`` teeth, the driven gear that of
    ``pins`` teeth; a driven gear drawn as a disc of pin holes is its ``pins`` circles about
    their mean.
    """
    outs = [o.points for o in svg_outlines(data, SAG_MM)]
    # The largest outline of each tooth count (a small circle's count is noise).
    outs.sort(key=lambda p: -float(np.ptp(p[:, 0])))
    driver = next(p for p in outs if _teeth(p) == driver_teeth)
    others = [p for p in outs if p is not driver and _teeth(p) == pins and not _circle(p)]
    small = [p for p in outs if p is not driver]
    c1 = _centroid(driver)
    d = Body([driver - c1], Polygon(driver - c1))
    if others:
        c2 = _centroid(others[0])
        driven = Body([others[0] - c2], Polygon(others[0] - c2))
    else:
        # A lantern's pins: ``pins`` circles of one size (not the disc's rim or bore), about
        # their mean.
        size = [round(float(np.ptp(p[:, 0])), 4) for p in small]
        ring_pins = [p for p, w in zip(small, size, strict=True) if size.count(w) >= pins][:pins]
        c2 = np.mean([_centroid(p) for p in ring_pins], axis=0)
        rings = [p - c2 for p in ring_pins]
        driven = Body(rings, shapely.union_all([Polygon(r) for r in rings]))
    return d, driven


def _circle(points: np.ndarray) -> bool:
    """Whether the outline is a circle (its radius from its centroid varies by under 0.1 %)."""
    r = np.hypot(*(points - _centroid(points)).T)
    return bool(np.ptp(r) < 1e-3 * r.mean())


def _teeth(points: np.ndarray) -> int:
    """How many times the outline's radius from its centroid rises through its mean."""
    c = _centroid(points)
    r = np.hypot(*(points - c).T)
    above = r > (r.max() + r.min()) / 2.0
    return int(np.count_nonzero(above & ~np.roll(above, 1)))


def _turned(points: np.ndarray, angle: float, center: tuple[float, float]) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return points @ np.array([[c, s], [-s, c]]) + np.array(center)


def signed_gap(a: Body, b: Body, ta: float, tb: float, distance: float) -> float:
    """The least distance between body a (turned by ta at the origin) and body b (turned by tb
    at (distance, 0)), or minus the deepest point of either boundary in the other's material."""
    ra = [_turned(r, ta, (0.0, 0.0)) for r in a.rings]
    rb = [_turned(r, tb, (distance, 0.0)) for r in b.rings]
    ma = shapely.union_all([Polygon(r) for r in ra])
    mb = shapely.union_all([Polygon(r) for r in rb])
    # Only what lies near the other gear can matter.
    zone = ma.buffer(0).envelope.intersection(mb.envelope).buffer(2.0)
    la = shapely.union_all([LinearRing(r) for r in ra]).intersection(zone)
    lb = shapely.union_all([LinearRing(r) for r in rb]).intersection(zone)
    if not ma.intersects(mb):
        return float(la.distance(lb))
    deepest = 0.0
    for pts, ring, other in ((ra, lb, mb), (rb, la, ma)):
        p = np.concatenate(pts)
        p = p[shapely.contains_xy(zone, p[:, 0], p[:, 1])]
        inside = shapely.contains_xy(other, p[:, 0], p[:, 1])
        if inside.any():
            deepest = max(deepest, float(shapely.distance(shapely.points(p[inside]), ring).max()))
    return -deepest


def sweep(a: Body, b: Body, z1: int, z2: int, distance: float, steps: int, phase: float = 0.0) -> list[float]:
    """signed_gap at each of ``steps`` positions through one pitch of the driver a; b is as the
    file draws it (in mesh, already turned to its place), turned on by ``phase``."""
    out = []
    for k in range(steps):
        t = 2.0 * math.pi / z1 * k / steps
        out.append(signed_gap(a, b, t, phase - t * z1 / z2, distance))
    return out
