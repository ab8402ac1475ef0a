"""The DXF writer, read back with ezdxf: audit, units, layers, polylines, bulges, chords."""

from __future__ import annotations

import math

import ezdxf
import pytest
from ezdxf.math import bulge_to_arc

from gearsvg.parts.gear import gear_drawing
from gearsvg.parts.spec import GearSpec
from gearsvg.writers.dxf import DxfOptions, flatten_cubic, to_dxf
from tests.conftest import subprocess_env
from tests.dxfio import read_dxf
from tests.oracle import ExactGear, cubic_point

#: Coordinates are written with 5 decimals: 5 nm of rounding per vertex.
ROUNDING_MM = 0.5e-5


def read(data: bytes) -> ezdxf.document.Drawing:
    return read_dxf(data)


@pytest.fixture(scope="module")
def article() -> tuple[GearSpec, bytes]:
    spec = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25, bore_mm=10)
    return spec, to_dxf(gear_drawing(spec))


def test_header_units_version_and_audit(article: tuple[GearSpec, bytes]) -> None:
    _, data = article
    doc = read(data)
    assert doc.dxfversion == "AC1015"  # R2000
    assert doc.header["$INSUNITS"] == 4
    assert doc.header["$MEASUREMENT"] == 1
    auditor = doc.audit()
    assert not auditor.has_errors, [str(e) for e in auditor.errors]


def test_one_closed_lwpolyline_per_contour_on_cut(article: tuple[GearSpec, bytes]) -> None:
    _, data = article
    msp = read(data).modelspace()
    ents = list(msp)
    assert [e.dxftype() for e in ents] == ["LWPOLYLINE", "LWPOLYLINE"]
    for e in ents:
        assert e.closed
        assert e.dxf.layer == "CUT"


def test_bore_is_two_half_circle_bulges(article: tuple[GearSpec, bytes]) -> None:
    _, data = article
    bore = next(iter(read(data).modelspace()))
    pts = list(bore.get_points("xyb"))
    assert len(pts) == 2
    for x, y, b in pts:
        assert math.hypot(x, y) == pytest.approx(5.0, abs=ROUNDING_MM)
        assert abs(b) == pytest.approx(1.0)  # tan(π/4): a half circle


def test_vertices_and_bulges_lie_on_the_exact_gear(article: tuple[GearSpec, bytes]) -> None:
    _, data = article
    exact = ExactGear(3, 17, 25)
    outline = list(read(data).modelspace())[1]
    pts = list(outline.get_points("xyb"))
    n = len(pts)
    tips = roots = fillets = 0
    for i, (x, y, b) in enumerate(pts):
        nx, ny, _ = pts[(i + 1) % n]
        r = math.hypot(x, y)
        if b == 0.0:
            if exact.rb * (1 + 1e-9) < r <= exact.ra + ROUNDING_MM:
                # A flattened flank vertex: on the involute within fit + rounding.
                assert exact.flank_distance(x, y) <= 0.05e-3 + 2 * ROUNDING_MM
            continue
        # The arc's midpoint, from the chord and the bulge (sagitta = b·c/2, to the right of
        # the chord for a CCW arc).  A short arc's radius is ill-conditioned; its points are not.
        c = math.hypot(nx - x, ny - y)
        mx = (x + nx) / 2 + b * c / 2 * (ny - y) / c
        my = (y + ny) / 2 - b * c / 2 * (nx - x) / c
        rm = math.hypot(mx, my)
        if abs(rm - exact.ra) < 10 * ROUNDING_MM:
            tips += 1
        elif abs(rm - exact.rf) < 10 * ROUNDING_MM:
            roots += 1
        else:
            center, _, _, radius = bulge_to_arc((x, y), (nx, ny), b)
            assert radius == pytest.approx(0.375 * 3, abs=1e-3)  # a fillet
            assert math.hypot(center.x, center.y) == pytest.approx(exact.rf + radius, abs=1e-3)
            fillets += 1
    assert tips == 17 and roots == 17 and fillets == 34


def test_chord_error_within_tolerance() -> None:
    """Every chord of a flattened flank stays within the tolerance of the cubic it replaces."""
    spec = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25)
    cubic = next(s for s in gear_drawing(spec).contours[0].segments if type(s).__name__ == "Cubic")
    ctrl = tuple(tuple(p) for p in (cubic.p0, cubic.p1, cubic.p2, cubic.p3))
    for tol in (1e-3, 1e-4):
        verts = [tuple(v) for v in flatten_cubic(cubic, tol)] + [tuple(cubic.p3)]
        # Distance from the curve to the polyline: sample the curve densely.
        worst = 0.0
        for i in range(2001):
            q = cubic_point(ctrl, i / 2000)
            worst = max(worst, min(_seg_dist(q, verts[k], verts[k + 1]) for k in range(len(verts) - 1)))
        assert worst <= tol
        assert worst > tol / 20  # not absurdly over-refined


def _seg_dist(p: tuple[float, float], a: tuple[float, ...], b: tuple[float, ...]) -> float:
    ax, ay = a[0], a[1]
    bx, by = b[0], b[1]
    dx, dy = bx - ax, by - ay
    t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
    return math.hypot(p[0] - ax - t * dx, p[1] - ay - t * dy)


def test_ring_dxf_has_teeth_then_rim() -> None:
    spec = GearSpec(module_mm=5, teeth=42, internal=True)
    ents = list(read(to_dxf(gear_drawing(spec))).modelspace())
    assert len(ents) == 2
    rim = ents[1]
    assert [round(math.hypot(x, y), 6) for x, y, _ in rim.get_points("xyb")] == [126.25, 126.25]


def test_same_drawing_same_bytes() -> None:
    spec = GearSpec(module_mm=1, teeth=12)
    a = to_dxf(gear_drawing(spec), DxfOptions())
    b = to_dxf(gear_drawing(spec), DxfOptions())
    assert a == b


@pytest.mark.parametrize("version", ["R12", "R2000", "R2010"])
def test_same_bytes_under_any_hash_seed(version: str, tmp_path: pytest.TempPathFactory) -> None:
    """ezdxf orders some CLASSES by set iteration; the writer pins that order (R2010 once varied)."""
    import subprocess
    import sys

    outs = set()
    for seed in ("1", "2", "3", "4"):
        env = subprocess_env(PYTHONHASHSEED=seed)
        r = subprocess.run(
            [
                sys.executable,
                "-m",
                "gearsvg",
                "gear",
                "-m",
                "3",
                "-z",
                "17",
                "--marks",
                "--dxf-version",
                version,
                "--format",
                "dxf",
            ],
            env=env,
            capture_output=True,
            timeout=60,
            check=True,
        )
        outs.add(r.stdout)
    assert len(outs) == 1


def test_a_callers_own_ezdxf_documents_keep_their_metadata(article: tuple[GearSpec, bytes]) -> None:
    """to_dxf fixes creation times and GUIDs for its own bytes only: ezdxf's process-wide
    option is as it was afterwards, and a document the caller makes then gets real ones."""
    import io

    from ezdxf import options as ezdxf_options  # type: ignore[attr-defined]

    zero = "{00000000-0000-0000-0000-000000000000}"
    assert zero in article[1].decode("ascii")
    before = ezdxf_options.write_fixed_meta_data_for_testing
    to_dxf(gear_drawing(article[0]))
    assert ezdxf_options.write_fixed_meta_data_for_testing == before
    own = ezdxf.new("R2000")
    stream = io.StringIO()
    own.write(stream)
    assert own.header["$FINGERPRINTGUID"] != zero and zero not in stream.getvalue()


def test_flattening_is_the_plain_recursive_halving() -> None:
    """The fast float flattening gives bit for bit the points of the readable Vec recursion
    (halve at t = 1/2 until the chord bound is within tolerance), on a gear's flanks and on
    random cubics of every size."""
    import random

    from gearsvg.geometry import Cubic, Vec
    from gearsvg.writers.dxf import MAX_DEPTH

    def _split(c: Cubic) -> tuple[Cubic, Cubic]:  # de Casteljau at t = 1/2, in Vec arithmetic
        p01 = (c.p0 + c.p1) * 0.5
        p12 = (c.p1 + c.p2) * 0.5
        p23 = (c.p2 + c.p3) * 0.5
        p012 = (p01 + p12) * 0.5
        p123 = (p12 + p23) * 0.5
        mid = (p012 + p123) * 0.5
        return Cubic(c.p0, p01, p012, mid), Cubic(mid, p123, p23, c.p3)

    def _chord_bound(c: Cubic) -> float:  # how far the cubic strays from its chord, at most
        d1 = c.p0 - c.p1 * 2.0 + c.p2
        d2 = c.p1 - c.p2 * 2.0 + c.p3
        return 6.0 * max(d1.norm(), d2.norm()) / 8.0

    def reference(c: Cubic, tol: float) -> list[Vec]:
        out: list[Vec] = []

        def walk(piece: Cubic, depth: int) -> None:
            if depth >= MAX_DEPTH or _chord_bound(piece) <= tol:
                out.append(piece.p0)
                return
            a, b = _split(piece)
            walk(a, depth + 1)
            walk(b, depth + 1)

        walk(c, 0)
        return out

    rnd = random.Random(5)
    spec = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25, root="generated")
    cubics = [s for s in gear_drawing(spec).contours[0].segments if isinstance(s, Cubic)][:40]
    for _ in range(200):
        scale = 10.0 ** rnd.uniform(-2, 2)
        cubics.append(Cubic(*(Vec(rnd.uniform(-1, 1) * scale, rnd.uniform(-1, 1) * scale) for _ in range(4))))
    for c in cubics:
        for tol in (1e-4, 1e-2):
            got = flatten_cubic(c, tol)
            assert got == reference(c, tol)
            assert all(type(p) is Vec for p in got)
    deep = Cubic(Vec(0.0, 0.0), Vec(300.0, 900.0), Vec(600.0, -900.0), Vec(900.0, 0.0))
    assert flatten_cubic(deep, 1e-9) == reference(deep, 1e-9)  # stops at MAX_DEPTH
    assert len(flatten_cubic(deep, 1e-9)) > 2 ** (MAX_DEPTH - 1)


@pytest.mark.parametrize("chord", [0.0, 4e-6], ids=["no-length", "under-one-unit"])
def test_no_two_neighbouring_vertices_are_the_same_point(chord: float) -> None:
    """A corner arc shorter than the rounding, between a line and an arc: its rounded ends are
    one point, so the polyline drops its vertex rather than write a segment of no length (which
    shapely reads as the ring touching itself)."""
    from gearsvg.geometry import Arc, Contour, Line, Vec
    from gearsvg.writers.dxf import DxfOptions, polyline_vertices

    a, b = Vec(1.0, 0.0), Vec(1.0 - 1e-12, chord)
    tiny = Arc.between(a, b, Vec(1.0 - 0.0625, 0.0), 0.0625, ccw=True) if chord else Line(a, b)
    contour = Contour(
        (Line(Vec(0.0, 0.0), a), tiny, Line(b, Vec(0.5, 0.5)), Line(Vec(0.5, 0.5), Vec(0.0, 0.0))), "CUT"
    )
    verts = polyline_vertices(contour, DxfOptions(precision=5))
    points = [(x, y) for x, y, _ in verts]
    assert len(set(points)) == len(points) == 3
    assert all(bulge == 0.0 for _, _, bulge in verts)
