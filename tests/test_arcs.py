"""Arcs and full circles as readers get them back: centre and radius from the exact geometry.

Every written file is read back by third-party readers (svgelements; ezdxf, whose
``bulge_to_arc`` gives a polyline vertex's arc) and each arc's centre and radius, as the
reader finds them, is compared with the textbook: the bore, hole and rim circles and a
ring's tip and root circles.  The radii are chosen to round badly at 5 decimals (7.123448,
4.123457, a diametral pitch of 32), where a centre solved from the rounded end points of a
half circle moves by about √(2·r·δ): 5.3 µm for the 7.123448 mm bore.

Nothing here reads gearsvg's own numbers, only the files and the formulas.
"""

from __future__ import annotations

import io
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import pytest
from click.testing import CliRunner

from gearsvg.cli import cli
from tests.dxfio import read_dxf
from tests.oracle import ExactGear

SVG_NS = "{http://www.w3.org/2000/svg}"

#: Largest distance allowed between an arc's centre, as read back, and the exact centre:
#: 0.1 µm.  The coordinates' own rounding (5 decimals) moves a point by 0.007 µm.
CENTRE_TOL_MM = 1e-4
#: Largest error allowed on a radius read back: one coordinate's rounding at 5 decimals.
RADIUS_TOL_MM = 0.5e-5
#: How close an arc read back must be to a circle to be taken for one of its pieces (to find
#: them, not to judge them: the bug being tested moved centres by 12 µm).
MATCH_MM = 0.05
#: Spline-flavour entities meet end to end within this (tests/test_flavours.py).
CHAIN_TOL_MM = 1e-8


@dataclass(frozen=True)
class Circle:
    """A circle the drawing must hold, from the textbook: centre (x, y) and radius, mm."""

    cx: float
    cy: float
    r: float


@dataclass(frozen=True)
class Case:
    argv: tuple[str, ...]
    #: Full circles (bores, holes, rims), each drawn whole.
    circles: tuple[Circle, ...]
    #: Circles about the origin that a ring's tooth arcs (tips, roots) lie on, with how many
    #: arcs each: concentric arcs, compared where the file writes their centres (DXF ARCs).
    concentric: tuple[tuple[float, int], ...] = ()


def _ring(m: float, z: int, angle: float = 20.0, dedendum: float = 1.25) -> tuple[float, float, float]:
    """(tip, root, rim) radii of a standard ring: rim = root + 3·m (README, the default rim)."""
    g = ExactGear(m, z, angle, internal=True, hf=dedendum)
    return g.ra, g.rf, g.rf + 3.0 * m


DP32 = 25.4 / 32.0
_TIP32, _ROOT32, _RIM32 = _ring(DP32, 61)
_TIP5, _ROOT5, _RIM5 = _ring(1.155, 5, 14.5, 0.055)


def _holes(d: float, circle: float, n: int) -> tuple[Circle, ...]:
    """Bolt holes: hole k centred at polar(circle/2, π/2 + 2πk/n) (README, --holes)."""
    out = []
    for k in range(n):
        a = math.pi / 2.0 + 2.0 * math.pi * k / n
        out.append(Circle(circle / 2.0 * math.cos(a), circle / 2.0 * math.sin(a), d / 2.0))
    return tuple(out)


HOLES = ("--holes", "3", "--hole-diameter", "4.123457", "--hole-circle", "40.000013")

CASES = {
    # The spline DXF's bore halves centred at (0, ±0.0053).
    "bore-7.123448": Case(("gear", "-m", "2", "-z", "30", "--bore", "7.123448"), (Circle(0, 0, 3.561724),)),
    # Before: ±11.7 µm on the rim; its tip and root arcs too.
    "ring-dp32-z61": Case(
        ("gear", "--diametral-pitch", "32", "-z", "61", "--internal"),
        (Circle(0, 0, _RIM32),),
        ((_TIP32, 61), (_ROOT32, 61)),
    ),
    # Found by tests/test_properties.py: SVG and spline DXF 8 µm apart.
    "ring-m1.155-z5": Case(
        ("gear", "-m", "1.155", "-z", "5", "-a", "14.5", "--dedendum", "0.055", "--internal"),
        (Circle(0, 0, _RIM5),),
        ((_TIP5, 5),),
    ),
    # Holes off the centre, on a bolt circle, and a bore: every radius rounds at 5 decimals.
    "holes-4.123457": Case(
        ("gear", "-m", "2", "-z", "40", "--bore", "10.000007", *HOLES),
        (Circle(0, 0, 5.0000035), *_holes(4.123457, 40.000013, 3)),
    ),
}

FLAVOURS = {
    "svg": ("--format", "svg"),
    "dxf-arcs-R12": ("--format", "dxf", "--dxf-curves", "arcs", "--dxf-version", "R12"),
    "dxf-arcs-R2000": ("--format", "dxf", "--dxf-curves", "arcs", "--dxf-version", "R2000"),
    "dxf-arcs-R2010": ("--format", "dxf", "--dxf-curves", "arcs", "--dxf-version", "R2010"),
    "dxf-lines-R12": ("--format", "dxf", "--dxf-curves", "lines", "--dxf-version", "R12"),
    "dxf-lines-R2000": ("--format", "dxf", "--dxf-curves", "lines", "--dxf-version", "R2000"),
    "dxf-spline-R2000": ("--format", "dxf", "--dxf-curves", "spline", "--dxf-version", "R2000"),
    "dxf-spline-R2010": ("--format", "dxf", "--dxf-curves", "spline", "--dxf-version", "R2010"),
}

MATRIX = [pytest.param(case, flavour, id=f"{case}-{flavour}") for case in CASES for flavour in FLAVOURS]


@dataclass(frozen=True)
class ReadArc:
    """An arc as a reader reconstructs it: centre, radius, |sweep| (radians)."""

    cx: float
    cy: float
    r: float
    sweep: float


def write(case: str, flavour: str) -> bytes:
    r = CliRunner().invoke(cli, [*CASES[case].argv, *FLAVOURS[flavour], "-o", "-"])
    assert r.exit_code == 0, r.stderr
    return r.stdout_bytes


def svg_arcs(data: bytes) -> list[ReadArc]:
    """Every arc of the cut paths, as svgelements solves it from its end points and radius
    (SVG 1.1, F.6.5 and F.6.6), y turned up."""
    import svgelements

    out = []
    for el in ET.parse(io.BytesIO(data)).getroot().iter(f"{SVG_NS}path"):
        if not el.get("id", "").startswith("cut"):
            continue
        for seg in svgelements.Path(el.get("d", "")):
            if isinstance(seg, svgelements.Arc):
                rx, ry = float(seg.rx), float(seg.ry)
                assert rx == pytest.approx(ry, rel=1e-12), "an SVG arc that is not circular"
                out.append(ReadArc(seg.center.x, -seg.center.y, rx, abs(float(seg.sweep))))
    return out


def dxf_arcs(data: bytes) -> list[ReadArc]:
    """Every arc on layer CUT as ezdxf gives it: ARC and CIRCLE entities, and each polyline
    vertex's bulge arc (ezdxf.math.bulge_to_arc), R12's POLYLINE included."""
    from ezdxf.math import bulge_to_arc

    out = []
    for e in read_dxf(data).modelspace():
        if e.dxf.layer != "CUT":
            continue
        kind = e.dxftype()
        if kind == "CIRCLE":
            out.append(ReadArc(e.dxf.center.x, e.dxf.center.y, e.dxf.radius, 2.0 * math.pi))
        elif kind == "ARC":
            sweep = math.radians((e.dxf.end_angle - e.dxf.start_angle) % 360.0)
            out.append(ReadArc(e.dxf.center.x, e.dxf.center.y, e.dxf.radius, sweep))
        elif kind in ("LWPOLYLINE", "POLYLINE"):
            if kind == "LWPOLYLINE":
                verts = [(x, y, b) for x, y, b in e.get_points("xyb")]
            else:
                verts = [(v.dxf.location.x, v.dxf.location.y, v.dxf.bulge) for v in e.vertices]
            for i, (x0, y0, b) in enumerate(verts):
                if b:
                    x1, y1, _ = verts[(i + 1) % len(verts)]
                    c, _, _, r = bulge_to_arc((x0, y0), (x1, y1), b)
                    out.append(ReadArc(c.x, c.y, r, abs(4.0 * math.atan(b))))
    return out


def arcs_of(data: bytes, flavour: str) -> list[ReadArc]:
    return svg_arcs(data) if flavour == "svg" else dxf_arcs(data)


def pieces(arcs: list[ReadArc], cx: float, cy: float, r: float) -> list[ReadArc]:
    """The arcs read back that belong to the circle (cx, cy, r)."""
    return [a for a in arcs if abs(a.r - r) < MATCH_MM and math.hypot(a.cx - cx, a.cy - cy) < MATCH_MM]


@pytest.mark.parametrize(("case", "flavour"), MATRIX)
def test_full_circles_keep_their_centre(case: str, flavour: str) -> None:
    """Each full circle comes back whole, every piece centred within 0.1 µm of the exact
    centre and of the exact radius within the rounding."""
    arcs = arcs_of(write(case, flavour), flavour)
    for c in CASES[case].circles:
        found = pieces(arcs, c.cx, c.cy, c.r)
        assert sum(a.sweep for a in found) == pytest.approx(2.0 * math.pi, abs=1e-9), (c, found)
        for a in found:
            off = math.hypot(a.cx - c.cx, a.cy - c.cy)
            assert off <= CENTRE_TOL_MM, f"circle {c}: a piece centred {off * 1e3:.4g} µm off"
            assert abs(a.r - c.r) <= RADIUS_TOL_MM, f"circle {c}: radius {a.r}"


@pytest.mark.parametrize(
    ("case", "flavour"),
    [
        pytest.param(case, flavour, id=f"{case}-{flavour}")
        for case in CASES
        if CASES[case].concentric
        for flavour in FLAVOURS
        if "spline" in flavour
    ],
)
def test_spline_arcs_are_concentric(case: str, flavour: str) -> None:
    """A ring's tip and root ARCs are written about the exact centre, within 0.1 µm, with the
    exact radius: a DXF ARC states its centre and radius, so nothing is left to its ends."""
    arcs = dxf_arcs(write(case, flavour))
    for radius, count in CASES[case].concentric:
        found = pieces(arcs, 0.0, 0.0, radius)
        assert len(found) == count
        worst = max(math.hypot(a.cx, a.cy) for a in found)
        assert worst <= CENTRE_TOL_MM, f"arcs of radius {radius}: centred up to {worst * 1e3:.4g} µm off"
        assert max(abs(a.r - radius) for a in found) <= RADIUS_TOL_MM


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("version", ["R2000", "R2010"])
def test_spline_chain_meets_end_to_end(case: str, version: str) -> None:
    """With centres and radii exact, every ARC still starts where the entity before it ends
    (their shared points are written finely enough), and a full circle is one CIRCLE."""
    doc = read_dxf(write(case, f"dxf-spline-{version}"))
    ents = [e for e in doc.modelspace() if e.dxf.layer == "CUT"]
    assert sum(e.dxftype() == "CIRCLE" for e in ents) == len(CASES[case].circles)
    chain = [e for e in ents if e.dxftype() != "CIRCLE"]
    ends = []
    for e in chain:
        if e.dxftype() == "LINE":
            a, b = e.dxf.start, e.dxf.end
        elif e.dxftype() == "ARC":
            a, b = e.start_point, e.end_point
        else:
            a, b = e.control_points[0], e.control_points[-1]
        ends.append(((float(a[0]), float(a[1])), (float(b[0]), float(b[1]))))
    assert ends
    for (a0, a1), (b0, b1) in zip(ends, ends[1:] + ends[:1], strict=True):
        assert min(math.dist(p, q) for p in (a0, a1) for q in (b0, b1)) <= CHAIN_TOL_MM


#: An SVG arc command: A rx ry rotation large sweep x y.
ARC_COMMAND = re.compile(r"A (\S+) (\S+) 0 [01] [01] (\S+) (\S+)")


@pytest.mark.parametrize("case", list(CASES))
def test_svg_full_circle_is_written_from_its_centre_and_radius(case: str) -> None:
    """A full circle's two halves: radius the exact radius rounded, end points the rounded
    centre ± that radius, so a reader's centre is the rounded centre, whatever it computes."""
    data = write(case, "svg").decode()
    commands = [tuple(map(float, m.groups())) for m in ARC_COMMAND.finditer(data)]
    for c in CASES[case].circles:
        r = round(c.r, 5)
        halves = [
            (rx, x, y)
            for rx, _, x, y in commands
            if abs(rx - c.r) < MATCH_MM and math.hypot(x - c.cx, -y - c.cy) < c.r + MATCH_MM
        ]
        assert len(halves) == 2, halves
        for rx, x, y in halves:
            assert rx == r
            assert abs(abs(x - round(c.cx, 5)) - r) <= 1e-9 and y == round(-c.cy, 5) + 0.0, (rx, x, y, c)
