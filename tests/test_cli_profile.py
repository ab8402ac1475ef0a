"""gearsvg.cli.profile: cycloidal and lantern gears through the command line, with every option
that changes their cut (kerf, bore, holes, spokes, tolerance down to 1 nm, DXF biarcs, the
ogive, marks, --sheet, --animate), read back from the written file.

Each file is written by ``gearsvg`` (click's CliRunner; one case also as a real subprocess) and
read back by svgelements or ezdxf (tests/readback.py).  The flank points are compared with the
exact curves, computed here from their definitions:

* a BS 978-2 wheel's addendum: the epicycloid of a circle of radius ρ = m·z_pinion/4 rolling on
  the pitch circle R = m·z/2, from the pitch point at polar angle −π/(2z) (the tooth π/2·m);
* a lantern wheel's flank: the pin centre's epicycloid (ρ = m·pins/2, its cusp on the space's
  axis −π/z, turned on by jt/(2R), jt = 0.04·m), offset by the pin radius;
* a pinion's dedendum flanks: radial lines at ±s/(2r), s the standard's leaf;

and the standard's own numbers (f, fr and the pinion's addendum, from BS 978-2's tables as
bs978.scad transcribes them).  Kerf moves every cut by half of it into the waste.
"""

from __future__ import annotations

import math
import re
import shlex
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import shapely

from tests.conftest import cli_bytes, run, subprocess_env
from tests.dxfio import read_dxf
from tests.readback import SVG_NS, Outline, dxf_outlines, rounding_mm, svg_outlines

#: Points of the read-back curves: they lie on the reader's curves, so this only sets how many.
SAG_MM = 1e-5

#: The default cubic flank tolerance, per mm of module (the issue's 0.05 µm/mm).
CUBIC_PER_MODULE = 0.05e-3

#: DXF biarcs and chords: 1 µm unless --tolerance.
ARC_TOLERANCE_MM = 1e-3

#: Newton on the foot's parameter converges to ~1e-16 mm in a few steps; this bounds the rest.
FOOT_SLACK_MM = 1e-9

#: Where the flank is measured: this × m inside its ends (the cusp, the tip and its kerf
#: corner, whose round about the tip corner is at distance d from a point, not from the curve).
BAND_MARGIN = 0.02

#: BS 978-2's numbers for a 60-tooth wheel and its 8-leaf pinion (bs978.scad's tables): the
#: addendum factor f, the ogive radius factor fr, profile B's addendum and leaf, in modules.
F_60_8, FR_60_8 = 1.471, 2.169
PINION_B_ADDENDUM, PINION_B_LEAF = 0.67, 1.05
TABLE_PRECISION = 0.001  # × m: the tables' three decimals


# --------------------------------------------------------------------------- the file, read back


def write(*args: str, fmt: str = "svg") -> bytes:
    return cli_bytes(*args, "-o", "-", "--format", fmt)


def outlines(data: bytes, fmt: str) -> list[Outline]:
    return svg_outlines(data, SAG_MM) if fmt == "svg" else dxf_outlines(data, SAG_MM)


def rounding(data: bytes, fmt: str) -> float:
    """How far the file's rounding can move a point: from the most decimals its coordinates have
    (SVG path data; DXF group codes 10 and 20)."""
    if fmt == "svg":
        text = " ".join(el.get("d", "") for el in ET.fromstring(data).iter(f"{SVG_NS}path"))
    else:
        lines = data.decode().splitlines()
        text = " ".join(v for c, v in zip(lines[::2], lines[1::2], strict=False) if c.strip() in ("10", "20"))
    decimals = max(len(m) for m in re.findall(r"\d\.(\d+)", text))
    return rounding_mm(decimals)


def outer(data: bytes, fmt: str) -> np.ndarray:
    """The toothed outline: the contour reaching farthest from the centre."""
    return max(outlines(data, fmt), key=lambda o: float(np.max(np.hypot(*o.points.T)))).points


def densified(points: np.ndarray, step: float) -> np.ndarray:
    """The closed outline with points every ``step`` along each chord: a line is read back as
    its ends alone, and its inside points lie on the chord."""
    ends = np.roll(points, -1, axis=0)
    n = np.maximum(1, np.ceil(np.hypot(*(ends - points).T) / step).astype(int))
    return np.concatenate(
        [p + (e - p) * (np.arange(k) / k)[:, None] for p, e, k in zip(points, ends, n, strict=True)]
    )


def tooth_frame(points: np.ndarray, z: int) -> tuple[np.ndarray, np.ndarray]:
    """Every point turned onto tooth 0 (centred on +x) and mirrored onto its lower flank (y ≤ 0);
    and the points' radii."""
    phi = np.arctan2(points[:, 1], points[:, 0])
    r = np.hypot(points[:, 0], points[:, 1])
    a = phi - np.round(phi / (2 * math.pi / z)) * (2 * math.pi / z)
    return np.column_stack([r * np.cos(a), -np.abs(r * np.sin(a))]), r


# --------------------------------------------------------------------------- the exact curves


def epicycloid(big: float, rho: float, origin: float, t: np.ndarray) -> tuple[np.ndarray, ...]:
    """E(t), E′(t), E″(t) of the epicycloid of a circle ρ rolling on R, cusp at polar angle origin:
    x = (R+ρ)cos t − ρ cos((R+ρ)t/ρ), y = (R+ρ)sin t − ρ sin((R+ρ)t/ρ), turned by origin."""
    k, w = big + rho, (big + rho) / rho
    c, s = math.cos(origin), math.sin(origin)

    def turned(x: np.ndarray, y: np.ndarray) -> np.ndarray:
        return np.column_stack([x * c - y * s, x * s + y * c])

    return (
        turned(k * np.cos(t) - rho * np.cos(w * t), k * np.sin(t) - rho * np.sin(w * t)),
        turned(-k * np.sin(t) + k * np.sin(w * t), k * np.cos(t) - k * np.cos(w * t)),
        turned(-k * np.cos(t) + k * w * np.cos(w * t), -k * np.sin(t) + k * w * np.sin(w * t)),
    )


#: Samples of the arch that each point's Newton search starts from, the nearest of them (by
#: brute force, in blocks of NEAREST_BLOCK points).  101 give the same distances as 20001 to
#: 3e-14 mm on every point these tests check, 51 do not (1 µm off): 401 keep a margin of four.
ARCH_SAMPLES = 401
NEAREST_BLOCK = 4096


def distance_to_epicycloid(points: np.ndarray, big: float, rho: float, origin: float) -> np.ndarray:
    """Each point's distance to the epicycloid's first arch, t ∈ [0, πρ/R]: the nearest of
    ARCH_SAMPLES samples, then Newton on (E(t) − p)·E′(t) = 0."""
    t_hi = math.pi * rho / big
    t = np.linspace(0.0, t_hi, ARCH_SAMPLES)
    e = epicycloid(big, rho, origin, t)[0]
    tt = np.empty(len(points))
    for i in range(0, len(points), NEAREST_BLOCK):
        p = points[i : i + NEAREST_BLOCK]
        d2 = (p[:, None, 0] - e[None, :, 0]) ** 2 + (p[:, None, 1] - e[None, :, 1]) ** 2
        tt[i : i + NEAREST_BLOCK] = t[np.argmin(d2, axis=1)]
    for _ in range(8):
        e, e1, e2 = epicycloid(big, rho, origin, tt)
        diff = e - points
        f = np.sum(diff * e1, axis=1)
        fp = np.sum(e1 * e1, axis=1) + np.sum(diff * e2, axis=1)
        tt = np.clip(tt - f / fp, 0.0, t_hi)
    return np.hypot(*(epicycloid(big, rho, origin, tt)[0] - points).T)


# --------------------------------------------------------------------------- flanks on the exact curves

FLANKS = [
    # (profile, m, z, mate, extra args, format, half kerf d, fit tolerance)
    pytest.param("cycloidal", 0.8, 60, 8, [], "svg", 0.0, CUBIC_PER_MODULE * 0.8, id="clock-60-8"),
    pytest.param("cycloidal", 0.8, 96, 12, [], "svg", 0.0, CUBIC_PER_MODULE * 0.8, id="clock-96-12"),
    pytest.param(
        "cycloidal", 0.8, 60, 8, ["--kerf", "0.1"], "svg", 0.05, CUBIC_PER_MODULE * 0.8, id="clock-kerf"
    ),
    pytest.param("cycloidal", 0.8, 60, 8, ["--tolerance", "1e-6"], "svg", 0.0, 1e-6, id="clock-1nm"),
    pytest.param("cycloidal", 0.8, 60, 8, [], "dxf", 0.0, ARC_TOLERANCE_MM, id="clock-dxf-biarcs"),
    pytest.param(
        "cycloidal",
        0.8,
        60,
        8,
        ["--kerf", "0.1", "--tolerance", "1e-6"],
        "dxf",
        0.05,
        1e-6,
        id="clock-dxf-biarcs-kerf-1nm",
    ),
    pytest.param(
        "cycloidal", 2, 30, 7, ["--dxf-curves", "lines"], "dxf", 0.0, ARC_TOLERANCE_MM, id="clock-dxf-lines"
    ),
    pytest.param("lantern", 1, 40, 8, [], "svg", 0.0, CUBIC_PER_MODULE, id="lantern-40-8"),
    pytest.param("lantern", 1, 40, 8, ["--kerf", "0.2"], "svg", 0.1, CUBIC_PER_MODULE, id="lantern-kerf"),
    pytest.param("lantern", 1, 40, 8, ["--tolerance", "1e-6"], "dxf", 0.0, 1e-6, id="lantern-dxf-biarcs-1nm"),
    pytest.param(
        "lantern",
        2,
        60,
        10,
        ["--pin-diameter", "2"],
        "svg",
        0.0,
        CUBIC_PER_MODULE * 2,
        id="lantern-thin-pins",
    ),
]


@pytest.mark.parametrize(("profile", "m", "z", "mate", "extra", "fmt", "d", "tol"), FLANKS)
def test_flanks_lie_on_the_exact_curve(
    profile: str, m: float, z: int, mate: int, extra: list[str], fmt: str, d: float, tol: float
) -> None:
    """Every read-back point of the wheel's flanks, on every tooth, lies on the exact curve (its
    offset by half the kerf) within the tolerance and the file's rounding."""
    data = write(
        "gear", "--profile", profile, "-m", str(m), "-z", str(z), "--mate", str(mate), *extra, fmt=fmt
    )
    q, r = tooth_frame(outer(data, fmt), z)
    big = m * z / 2
    band = (r > big + BAND_MARGIN * m) & (r < r.max() - d - BAND_MARGIN * m)
    assert band.sum() > 10 * z, "too few flank points read back"
    if profile == "cycloidal":
        dist = distance_to_epicycloid(q[band], big, m * mate / 4, -math.pi / (2 * z)) - d
    else:
        pin_radius = (
            float(extra[extra.index("--pin-diameter") + 1]) / 2
            if "--pin-diameter" in extra
            else math.pi * m / 4
        )
        origin = -math.pi / z + 0.04 * m / (2 * big)
        dist = distance_to_epicycloid(q[band], big, m * mate / 2, origin) - (pin_radius - d)
    allowed = tol + rounding(data, fmt) + FOOT_SLACK_MM
    assert float(np.max(np.abs(dist))) <= allowed
    if profile == "cycloidal" and (mate, z) == (8, 60):
        # The tip: the standard's addendum f·m, plus half the kerf.
        assert r.max() == pytest.approx(big + F_60_8 * m + d, abs=TABLE_PRECISION * m)


@pytest.mark.parametrize("d", [0.0, 0.05], ids=["plain", "kerf-0.1"])
def test_ogive_is_the_standards_arc(d: float) -> None:
    """--addendum-form ogive: the addendum is an arc of radius fr·m (+ d) through the pitch point
    (offset by d), on every tooth; the tip stays at f·m."""
    m, z = 0.8, 60
    data = write(
        *shlex.split("gear --profile cycloidal -m 0.8 -z 60 --mate 8 --addendum-form ogive"),
        "--kerf",
        str(2 * d),
    )
    q, r = tooth_frame(outer(data, "svg"), z)
    big = m * z / 2
    pts = q[(r > big + BAND_MARGIN * m) & (r < r.max() - d - BAND_MARGIN * m)]
    # The circle x² + y² + Dx + Ey + F = 0 through the points, by least squares.
    a = np.column_stack([pts[:, 0], pts[:, 1], np.ones(len(pts))])
    (cd, ce, cf), *_ = np.linalg.lstsq(a, -(pts**2).sum(axis=1), rcond=None)
    centre = np.array([-cd / 2, -ce / 2])
    radius = math.sqrt(centre @ centre - cf)
    assert radius == pytest.approx(FR_60_8 * m + d, abs=TABLE_PRECISION * m)
    assert float(np.max(np.abs(np.hypot(*(pts - centre).T) - radius))) <= rounding(data, "svg") + 1e-7
    beta = math.pi / (2 * z)
    pitch_point = big * np.array([math.cos(beta), -math.sin(beta)])
    assert float(np.hypot(*(pitch_point - centre))) == pytest.approx(radius - d, abs=1e-4)
    assert r.max() == pytest.approx(big + F_60_8 * m + d, abs=TABLE_PRECISION * m)


def test_the_exact_addendum_is_the_default() -> None:
    args = ("gear", "--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8")
    assert (
        write(*args) == write(*args, "--addendum-form", "exact") != write(*args, "--addendum-form", "ogive")
    )


@pytest.mark.parametrize("d", [0.0, 0.05], ids=["plain", "kerf-0.1"])
def test_pinion_flanks_are_radial_and_its_tip_the_standards(d: float) -> None:
    """An 8-leaf pinion (profile B): its dedendum flanks are radial lines at ±s/(2r) moved d into
    the space, s = 1.05·m; its tip is r + 0.67·m (+ d)."""
    m, z = 0.8, 8
    data = write(
        "gear", "--profile", "cycloidal", "-m", "0.8", "-z", "8", "--mate", "60", "--kerf", str(2 * d)
    )
    q, r = tooth_frame(densified(outer(data, "svg"), 0.01), z)
    big = m * z / 2
    beta = PINION_B_LEAF * m / (2 * big)
    rf = big - (F_60_8 + 0.4) * m  # the pinion's dedendum (f + 0.4)·m
    beta_s = math.pi / z - beta
    tangent = rf / (1 - math.sin(beta_s)) * math.cos(beta_s)  # where the root round meets the flank
    flank = q[(r > tangent + BAND_MARGIN * m) & (r < big - BAND_MARGIN * m)]
    assert len(flank) > 2 * z
    off_line = -(flank[:, 0] * math.sin(beta) + flank[:, 1] * math.cos(beta))
    assert float(np.max(np.abs(off_line - d))) <= rounding(data, "svg") + FOOT_SLACK_MM
    assert r.max() == pytest.approx(big + PINION_B_ADDENDUM * m + d, abs=TABLE_PRECISION * m)
    assert r.min() == pytest.approx(rf + d, abs=TABLE_PRECISION * m)


@pytest.mark.parametrize(("d", "fmt"), [(0.0, "svg"), (0.05, "dxf")], ids=["plain-svg", "kerf-0.1-dxf"])
def test_lantern_disc_has_its_pin_holes(d: float, fmt: str) -> None:
    """`gear --profile lantern --role pinion`: a disc of radius r_L + D (+ d) with 8 holes of the
    pin diameter D = π·m/2 (− 2d) on its pitch circle r_L = m·8/2, the first on +x."""
    m, pins = 1.0, 8
    data = write(
        "gear", "--profile", "lantern", "-m", "1", "-z", "8", "--mate", "40", "--kerf", str(2 * d), fmt=fmt
    )
    found = outlines(data, fmt)
    pin_r, pitch_r = math.pi * m / 4, m * pins / 2
    tol = rounding(data, fmt) + SAG_MM
    rim = [o for o in found if abs(np.hypot(*o.points.T).mean() - (pitch_r + 2 * pin_r + d)) < tol]
    assert len(rim) == 1
    holes = sorted(
        (o.points for o in found if o is not rim[0]),
        key=lambda p: math.atan2(p[:, 1].mean(), p[:, 0].mean()) % (2 * math.pi),
    )
    assert len(holes) == pins
    for k, h in enumerate(holes):
        centre = pitch_r * np.array([math.cos(2 * math.pi * k / pins), math.sin(2 * math.pi * k / pins)])
        assert float(np.max(np.abs(np.hypot(*(h - centre).T) - (pin_r - d)))) <= tol


BORES = [
    pytest.param(["--profile", "cycloidal", "-m", "1", "-z", "40", "--mate", "8"], "svg", id="cycloid-wheel"),
    pytest.param(
        ["--profile", "cycloidal", "-m", "1", "-z", "12", "--mate", "40", "--kerf", "0.2"],
        "dxf",
        id="cycloid-pinion-kerf",
    ),
    pytest.param(
        ["--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8", "--kerf", "0.2"],
        "svg",
        id="lantern-wheel-kerf",
    ),
    pytest.param(["--profile", "lantern", "-m", "2", "-z", "10", "--mate", "40"], "dxf", id="lantern-disc"),
]


@pytest.mark.parametrize(("args", "fmt"), BORES)
def test_bore_is_cut(args: list[str], fmt: str) -> None:
    """--bore 3: a circle of radius 1.5 mm less half the kerf, about the centre."""
    d = float(args[args.index("--kerf") + 1]) / 2 if "--kerf" in args else 0.0
    data = write("gear", *args, "--bore", "3", fmt=fmt)
    radii = [np.hypot(*o.points.T) for o in outlines(data, fmt)]
    tol = rounding(data, fmt) + SAG_MM
    assert sum(float(np.max(np.abs(rr - (1.5 - d)))) <= tol for rr in radii) == 1


MARKS = [
    pytest.param(
        ["-z", "60", "--mate", "8", "--profile", "cycloidal", "-m", "0.8"],
        "z=60 m=0.8 cycloidal",
        id="cycloid",
    ),
    pytest.param(
        ["-z", "40", "--mate", "8", "--profile", "lantern", "-m", "1"], "z=40 m=1 lantern", id="lantern"
    ),
]


@pytest.mark.parametrize(("args", "label"), MARKS)
def test_marks_name_the_tooth_system_in_ascii(args: list[str], label: str) -> None:
    """--marks: the pitch circle and a label naming the tooth system, in ASCII, in SVG and DXF."""
    svg = ET.fromstring(write("gear", *args, "--marks"))
    texts = [t.text for t in svg.iter(f"{SVG_NS}text")]
    assert texts == [label]
    assert label.isascii()
    doc = read_dxf(write("gear", *args, "--marks", fmt="dxf"))
    assert [e.dxf.text for e in doc.modelspace().query("TEXT")] == [label]
    m, z = float(args[args.index("-m") + 1]), int(args[args.index("-z") + 1])
    circles = [e.dxf.radius for e in doc.modelspace().query("CIRCLE") if e.dxf.layer == "MARK"]
    assert circles == [pytest.approx(m * z / 2)]


# --------------------------------------------------------------------------- pairs: --sheet and --animate

PAIRS = [
    pytest.param(["--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"], 2, id="clock-60-8"),
    pytest.param(
        ["--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8", "--plates", "2"],
        3,
        id="lantern-2-plates",
    ),
]


@pytest.mark.parametrize(("args", "parts"), PAIRS)
@pytest.mark.parametrize("fmt", ["svg", "dxf"])
def test_sheet_lays_the_parts_apart(args: list[str], parts: int, fmt: str) -> None:
    """--sheet 150x100: every part inside the sheet, no two touching."""
    data = write("pair", *args, "--sheet", "150x100", "--kerf", "0.1", fmt=fmt)
    polys = [shapely.Polygon(o.points) for o in outlines(data, fmt)]
    bodies = [p for p in polys if not any(q is not p and q.contains(p) for q in polys)]
    assert len(bodies) == parts
    x0, y0, x1, y1 = shapely.total_bounds(polys)
    assert x1 - x0 <= 150 and y1 - y0 <= 100
    for i, p in enumerate(bodies):
        for q in bodies[i + 1 :]:
            assert p.distance(q) > 0.1


def animated_parts(svg: bytes) -> dict[str, tuple[list[np.ndarray], float, tuple[float, float]]]:
    """Each turning group of an animated SVG: its cut contours' points (y up), its angular
    speed (rad/s, counter-clockwise positive, y up) and its centre."""
    out = {}
    for g in ET.fromstring(svg).iter(f"{SVG_NS}g"):
        spin = g.find(f"{SVG_NS}animateTransform")
        paths = [p for p in g.iter(f"{SVG_NS}path") if "-cut" in p.get("id", "")]
        if spin is None or not paths:
            continue
        turn = float(spin.get("to", "").split()[0]) - float(spin.get("from", "").split()[0])
        _, cx, cy = map(float, spin.get("from", "").split())
        speed = -math.radians(turn) / float(spin.get("dur", "").rstrip("s"))  # SVG turns clockwise
        contours = []
        for p in paths:
            # Read back as a plain drawing's cut path would be (tests/readback.py): y up.
            alone = f'<svg xmlns="http://www.w3.org/2000/svg"><path id="cut0" d="{p.get("d")}"/></svg>'
            contours.append(svg_outlines(alone.encode(), 1e-4)[0].points)
        out[g.get("id", "")] = (contours, speed, (cx, -cy))
    return out


@pytest.mark.parametrize(
    ("args", "ratio"),
    [
        pytest.param(
            ["--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"], 60 / 8, id="clock-60-8"
        ),
        pytest.param(
            ["--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8"], 40 / 8, id="lantern-40-8"
        ),
    ],
)
def test_animation_turns_in_mesh(args: list[str], ratio: float) -> None:
    """--animate: the two gears turn the opposite ways about their centres, m·(z1 + z2)/2 apart,
    at the exact ratio; turned as the SVG turns them, at 12 times through a pitch of the driver,
    their outlines never overlap (a lantern's meshing material is its pins, which fill its
    disc's holes)."""
    lantern = "lantern" in args
    parts = animated_parts(write("pair", *args, "--animate"))
    assert len(parts) == 2
    (c1, w1, o1), (c2, w2, o2) = parts.values()
    m, z, mate = (
        float(args[args.index("-m") + 1]),
        int(args[args.index("-z") + 1]),
        int(args[args.index("--mate") + 1]),
    )
    assert math.dist(o1, o2) == pytest.approx(m * (z + mate) / 2, abs=1e-9)
    assert w2 / w1 == pytest.approx(-ratio, rel=1e-9)

    def body(contours: list[np.ndarray], angle: float, centre: tuple[float, float]) -> shapely.Geometry:
        c, s = math.cos(angle), math.sin(angle)
        polys = []
        for pts in contours:
            x, y = pts[:, 0] - centre[0], pts[:, 1] - centre[1]
            polys.append(
                shapely.Polygon(np.column_stack([x * c - y * s + centre[0], x * s + y * c + centre[1]]))
            )
        outer_poly = max(polys, key=lambda p: p.area)
        holes = [p for p in polys if p is not outer_poly]
        if lantern and centre == o2:
            return shapely.union_all(holes)
        return outer_poly.difference(shapely.union_all(holes)) if holes else outer_poly

    period = 2 * math.pi / z / abs(w1)
    for k in range(12):
        t = period * k / 12
        overlap = body(c1, w1 * t, o1).intersection(body(c2, w2 * t, o2)).area
        assert overlap <= 1e-9, f"overlap {overlap} mm² at t = {t:.4f} s"


# --------------------------------------------------------------------------- one real process


def test_one_real_process_writes_what_the_library_does(tmp_path: Path) -> None:
    """`python -m gearsvg` with kerf, bore, marks, 1 nm and DXF biarcs writes the same bytes as
    CliRunner, and exits 0."""
    args = shlex.split(
        "gear --profile cycloidal -m 0.8 -z 60 --mate 8 --kerf 0.1 --bore 4 --marks --tolerance 1e-6"
        " --format dxf"
    )
    done = subprocess.run(
        [__import__("sys").executable, "-m", "gearsvg", *args, "-o", "w.dxf"],
        cwd=tmp_path,
        env=subprocess_env(),
        capture_output=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr
    assert done.stderr == b""
    assert (tmp_path / "w.dxf").read_bytes() == cli_bytes(*args, "-o", "-")


HUBS = [
    pytest.param(
        shlex.split("--profile cycloidal -m 1 -z 60 --mate 8 --holes 4 --hole-diameter 3 --hole-circle 20"),
        4 + 2,
        id="cycloid-holes",
    ),
    pytest.param(
        shlex.split("--profile cycloidal -m 1 -z 60 --mate 8 --spokes 5 --hub 14 --rim 6"),
        5 + 2,
        id="cycloid-spokes",
    ),
    pytest.param(
        shlex.split("--profile lantern -m 1 -z 40 --mate 8 --spokes 4 --hub 12 --rim 5 --kerf 0.2"),
        4 + 2,
        id="lantern-spokes-kerf",
    ),
    pytest.param(
        shlex.split("--profile lantern -m 2 -z 12 --mate 40 --holes 3 --hole-diameter 2 --hole-circle 8"),
        12 + 3 + 2,
        id="lantern-disc-holes",
    ),
]


@pytest.mark.parametrize("fmt", ["svg", "dxf"])
@pytest.mark.parametrize(("args", "contours"), HUBS)
def test_holes_and_spokes_are_cut(args: list[str], contours: int, fmt: str) -> None:
    """--holes and --spokes (with --bore 5): every contour is there, each cut inside the toothed
    outline (or the disc), none touching another."""
    data = write("gear", *args, "--bore", "5", fmt=fmt)
    polys = [shapely.Polygon(o.points) for o in outlines(data, fmt)]
    assert len(polys) == contours
    assert all(p.is_valid for p in polys)
    body = max(polys, key=lambda p: p.area)
    for i, p in enumerate(polys):
        if p is not body:
            assert body.contains(p)
        for q in polys[i + 1 :]:
            if body not in (p, q):
                assert p.distance(q) > 0.1


@pytest.mark.parametrize(
    "gear",
    [
        ["--profile", "cycloidal", "-m", "0.8", "-z", "8", "--mate", "60"],
        ["--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8"],
    ],
    ids=["cycloidal-pinion", "lantern-wheel"],
)
def test_gears_backlash_0_is_none_as_pairs_and_infos_is(gear: list[str]) -> None:
    """Backlash means one thing everywhere: gear's default is the system's own (the standard's,
    as pair and info draw it), and --backlash 0 is no backlash, as pair and info have it (a
    cycloidal wheel is π/2·m thick either way: the standard's backlash is its pinion's)."""
    default = run("gear", *gear)
    none = run("gear", *gear, "--backlash", "0")
    assert default.code == 0 and none.code == 0, (default.err, none.err)
    assert none.data != default.data
    help_text = " ".join(run("gear", "--help").out.split())
    assert (
        "default: 0; another tooth system's own (BS 978-2's thin leaves, a lantern wheel's 0.04·m)"
        in help_text
    )
