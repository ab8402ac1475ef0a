"""BS 978-2 cycloidal wheels and pinions (gearsvg.profiles.cycloid): the standard's numbers, and
drawn flanks measured against the exact epicycloid computed here, independently."""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable

import numpy as np
import pytest
from shapely.affinity import rotate as shp_rotate
from shapely.affinity import translate as shp_translate
from shapely.geometry import Polygon

from gearsvg.errors import GeometryError
from gearsvg.geometry import Arc, Line, Vec, rotation
from gearsvg.geometry.search import golden_section_min, newton_root
from gearsvg.profiles.cycloid import (
    NEGLIGIBLE_CORNER,
    CycloidalSpec,
    addendum_factor,
    cycloid_pair,
    cycloid_period,
    cycloid_warnings,
    pair_backlash_mm,
    pointed_addendum_factor,
)
from gearsvg.profiles.epicycloid import EPICYCLOID_STEP_TOLERANCE, Epicycloid, _foot_function

# --------------------------------------------------------------------------- the standard's tables

#: BS 978-2's f and fr, as bs978.scad (Michael Robinson, 2016) transcribes them: by pinion
#: leaves (columns of the standard), at these ratios.
RATIOS = (3, 4, 5, 6, 6.5, 7, 7.5, 8, 8.5, 9, 9.5, 10, 11, 12)
TABLE_F = {
    6: (1.259, 1.280, 1.293, 1.303, 1.307, 1.310, 1.313, 1.315, 1.318, 1.320, 1.321, 1.322, 1.326, 1.328),
    7: (1.335, 1.359, 1.374, 1.385, 1.389, 1.393, 1.396, 1.399, 1.402, 1.404, 1.406, 1.408, 1.411, 1.414),
    8: (1.403, 1.430, 1.447, 1.459, 1.464, 1.468, 1.471, 1.475, 1.478, 1.480, 1.482, 1.484, 1.488, 1.491),
    9: (1.465, 1.494, 1.513, 1.526, 1.531, 1.536, 1.540, 1.543, 1.547, 1.549, 1.552, 1.554, 1.558, 1.561),
    10: (1.523, 1.554, 1.574, 1.588, 1.594, 1.599, 1.603, 1.607, 1.610, 1.613, 1.616, 1.618, 1.623, 1.626),
    12: (1.626, 1.661, 1.684, 1.700, 1.707, 1.712, 1.717, 1.721, 1.725, 1.728, 1.731, 1.734, 1.739, 1.743),
    14: (1.718, 1.756, 1.782, 1.799, 1.807, 1.812, 1.818, 1.822, 1.827, 1.830, 1.834, 1.837, 1.842, 1.847),
    15: (1.760, 1.801, 1.827, 1.845, 1.853, 1.859, 1.864, 1.869, 1.874, 1.878, 1.881, 1.884, 1.890, 1.895),
    16: (1.801, 1.843, 1.870, 1.889, 1.897, 1.903, 1.909, 1.914, 1.919, 1.923, 1.926, 1.929, 1.935, 1.940),
}
TABLE_FR = {
    6: (1.855, 1.886, 1.906, 1.920, 1.926, 1.930, 1.934, 1.938, 1.942, 1.944, 1.947, 1.949, 1.954, 1.957),
    7: (1.968, 2.003, 2.025, 2.041, 2.048, 2.053, 2.058, 2.062, 2.066, 2.069, 2.072, 2.080, 2.080, 2.084),
    8: (2.068, 2.107, 2.132, 2.150, 2.157, 2.163, 2.169, 2.173, 2.177, 2.181, 2.184, 2.187, 2.193, 2.197),
    9: (2.160, 2.202, 2.230, 2.249, 2.257, 2.263, 2.269, 2.274, 2.279, 2.283, 2.287, 2.290, 2.296, 2.301),
    10: (2.244, 2.290, 2.320, 2.341, 2.349, 2.356, 2.363, 2.368, 2.373, 2.377, 2.381, 2.385, 2.391, 2.397),
    12: (2.396, 2.448, 2.482, 2.505, 2.516, 2.523, 2.530, 2.536, 2.542, 2.547, 2.552, 2.556, 2.563, 2.569),
    14: (2.532, 2.589, 2.626, 2.652, 2.662, 2.671, 2.679, 2.686, 2.692, 2.697, 2.703, 2.707, 2.715, 2.722),
    15: (2.594, 2.654, 2.692, 2.719, 2.730, 2.739, 2.748, 2.755, 2.761, 2.767, 2.773, 2.777, 2.785, 2.792),
    16: (2.654, 2.715, 2.756, 2.784, 2.795, 2.804, 2.813, 2.820, 2.827, 2.833, 2.839, 2.844, 2.852, 2.859),
}

#: Entries of bs978.scad's fr table that Sparks's fr = 1.4·af misses by more than 0.001: (computed,
#: tabulated).  7 leaves at ratio 10 repeats the ratio-11 value (2.080), a transcription slip.
FR_OUTLIERS = {(7, 10): (2.0748, 2.080), (12, 6.5): (2.5147, 2.516)}

TABLE_CASES = [
    pytest.param(leaves, ratio, TABLE_F[leaves][i], TABLE_FR[leaves][i], id=f"{leaves}-leaves-ratio-{ratio}")
    for leaves in TABLE_F
    for i, ratio in enumerate(RATIOS)
]


def sparks_af(leaves: float, ratio: float) -> float:
    """Sparks's calculator, as Hessmer ports it: the fixed point θ = π/t + 2R·β(θ)."""
    theta = 0.0
    for _ in range(10000):
        beta = math.atan2(math.sin(theta), 1.0 + 2.0 * ratio - math.cos(theta))
        new = math.pi / leaves + 2.0 * ratio * beta
        if abs(new - theta) < 1e-15:
            break
        theta = new
    k = 1.0 + 2.0 * ratio
    return leaves / 4.0 * (1.0 - k + math.sqrt(1.0 + k * k - 2.0 * k * math.cos(theta)))


@pytest.mark.parametrize(("leaves", "ratio", "f", "fr"), TABLE_CASES)
def test_addendum_factors_match_the_standard(leaves: int, ratio: float, f: float, fr: float) -> None:
    cf, cfr = addendum_factor(leaves, ratio)
    assert abs(cf - f) < 1e-3, (cf, f)
    if (leaves, ratio) in FR_OUTLIERS:
        computed, tabulated = FR_OUTLIERS[(leaves, ratio)]
        assert round(cfr, 4) == computed and tabulated == fr
    else:
        assert abs(cfr - fr) < 1e-3, (cfr, fr)


@pytest.mark.parametrize(
    ("leaves", "ratio", "f", "fr"),
    [
        pytest.param(8, 7.5, 1.471, 2.169, id="8-leaves-7.5"),
        pytest.param(12, 8, 1.721, 2.536, id="12-leaves-8"),
    ],
)
def test_design_note_factors(leaves: int, ratio: float, f: float, fr: float) -> None:
    cf, cfr = addendum_factor(leaves, ratio)
    assert abs(cf - f) < 1e-3 and abs(cfr - fr) < 1e-3


@pytest.mark.parametrize(
    ("leaves", "ratio"),
    [pytest.param(t, r, id=f"{t}-{r}") for t in (6, 8, 12, 16, 30) for r in (2, 3, 7.5, 12, 20)],
)
def test_pointed_height_is_sparks_fixed_point(leaves: int, ratio: float) -> None:
    """The meeting height found on the curve equals Sparks's iteration, and f = 0.95 of it."""
    af = pointed_addendum_factor(leaves, ratio)
    assert af == pytest.approx(sparks_af(leaves, ratio), abs=1e-12)
    assert addendum_factor(leaves, ratio) == pytest.approx((0.95 * af, 1.4 * af), abs=1e-15)


def test_meeting_height_is_above_f_for_60_8() -> None:
    """The issue's check: the exact epicycloids meet at 1.549, 5 % above the tabulated 1.471."""
    assert round(pointed_addendum_factor(8, 7.5), 3) == 1.549
    assert round(addendum_factor(8, 7.5)[0], 3) == 1.471


# --------------------------------------------------------------------------- dimensions

#: (leaves, profile, form, leaf thickness, addendum, tip radius), × m: bs978.scad's
#: bs978_driven_pinion and Sparks's profile tables (via Hessmer's GearBuilder).
PINIONS = [
    (6, "C", "ogival", 1.05, 0.855, 1.05),
    (7, "C", "ogival", 1.05, 0.855, 1.05),
    (8, "B", "ogival", 1.05, 0.67, 0.70),
    (9, "B", "ogival", 1.05, 0.67, 0.70),
    (10, "A", "round", 1.05, 0.525, 0.525),
    (12, "A", "round", 1.25, 0.625, 0.625),
    (16, "A", "round", 1.25, 0.625, 0.625),
]


@pytest.mark.parametrize(
    ("leaves", "name", "form", "leaf", "addendum", "tip"),
    [pytest.param(*p, id=f"{p[0]}-leaves") for p in PINIONS],
)
def test_pinion_dimensions_follow_the_standard(
    leaves: int, name: str, form: str, leaf: float, addendum: float, tip: float
) -> None:
    m = 0.5
    wheel = leaves * 8
    p = CycloidalSpec(m, leaves, wheel, role="pinion")
    assert (p.profile.name, p.profile.form) == (name, form)
    assert p.addendum_form == "ogive"
    assert p.tooth_thickness_mm == pytest.approx(leaf * m, abs=1e-15)
    assert p.addendum_mm == pytest.approx(addendum * m, abs=1e-15)
    assert p.tip_arc_radius_mm == pytest.approx(tip * m, abs=1e-15)
    f = addendum_factor(leaves, 8)[0]
    assert p.dedendum_mm == pytest.approx((f + 0.4) * m, abs=1e-15)
    assert p.tip_diameter_mm == pytest.approx(m * (leaves + 2 * addendum), abs=1e-12)
    assert p.root_diameter_mm == pytest.approx(m * (leaves - 2 * (f + 0.4)), abs=1e-12)


@pytest.mark.parametrize(
    ("teeth", "leaves"), [pytest.param(60, 8, id="60-8"), pytest.param(96, 12, id="96-12")]
)
def test_wheel_dimensions(teeth: int, leaves: int) -> None:
    m = 0.8
    w = CycloidalSpec(m, teeth, leaves)
    f, fr = addendum_factor(leaves, teeth / leaves)
    assert w.addendum_form == "exact"
    assert w.tooth_thickness_mm == pytest.approx(math.pi / 2 * m)
    assert w.tip_radius_mm == pytest.approx(m * teeth / 2 + f * m)
    assert w.root_radius_mm == pytest.approx(m * teeth / 2 - math.pi / 2 * m)
    assert w.tip_arc_radius_mm == pytest.approx(fr * m)
    assert w.generating_radius_mm == pytest.approx(m * leaves / 4)
    # The root round touches both radial flanks and the root circle.
    c, rho = w.root_centre, w.root_round_radius_mm
    for angle in (-w.half_angle, w.half_angle - 2 * math.pi / teeth):
        u = Vec(math.cos(angle), math.sin(angle))
        assert abs(u.cross(c)) == pytest.approx(rho, rel=1e-12)
    assert c.norm() - rho == pytest.approx(w.root_radius_mm, rel=1e-12)


def test_pair_and_backlash() -> None:
    wheel, pinion, a = cycloid_pair(1.0, 60, 8)
    assert a == pytest.approx(34.0)
    assert pair_backlash_mm(wheel, pinion) == pytest.approx(math.pi / 2 - 1.05)
    w2, p2, _ = cycloid_pair(1.0, 60, 8, backlash_mm=0.1)
    assert pair_backlash_mm(w2, p2) == pytest.approx(0.1)
    # A thicker leaf keeps its profile's shape, scaled.
    assert p2.addendum_mm / p2.tooth_thickness_mm == pytest.approx(0.67 / 1.05)


# --------------------------------------------------------------------------- the exact curve, independently


def epicycloid_xy(big: float, rho: float, origin: float, t: float) -> tuple[float, float]:
    """x = (R+ρ)cos t − ρ cos((R+ρ)t/ρ), y = (R+ρ)sin t − ρ sin((R+ρ)t/ρ), turned by origin."""
    k = big + rho
    x = k * math.cos(t) - rho * math.cos(k * t / rho)
    y = k * math.sin(t) - rho * math.sin(k * t / rho)
    c, s = math.cos(origin), math.sin(origin)
    return x * c - y * s, x * s + y * c


def distance_to_epicycloid(
    p: Vec,
    big: float,
    rho: float,
    origin: float,
    t0: float,
    t1: float,
    samples: list[tuple[float, float, float]],
    xy: np.ndarray | None = None,
) -> tuple[float, float]:
    """(distance, foot t) from p to the arc t ∈ [t0, t1]: nearest of a dense sampling, then
    golden-section search on the distance around it.  ``xy``: the samples' points as an array,
    made once by a caller that measures many points."""
    if xy is None:
        xy = np.array([(x, y) for _, x, y in samples])
    j = int(np.argmin((xy[:, 0] - p.x) ** 2 + (xy[:, 1] - p.y) ** 2))  # the first nearest
    lo = samples[max(j - 1, 0)][0]
    hi = samples[min(j + 1, len(samples) - 1)][0]

    def dist2(t: float) -> float:
        x, y = epicycloid_xy(big, rho, origin, t)
        return (x - p.x) ** 2 + (y - p.y) ** 2

    t = min(max(golden_section_min(dist2, lo, hi, 200, rel_width=1e-15).middle, t0), t1)
    return math.sqrt(dist2(t)), t


def flank_deviation(spec: CycloidalSpec, d: float, per_segment: int = 24) -> tuple[float, float]:
    """(largest | |p − E| − d |, smallest signed side) over sampled points of the drawn lower and
    upper flanks; the side is (p − E)·N, N the outward normal, and must be ≥ 0 for d > 0."""
    period = cycloid_period(spec, d)
    big, rho, beta = spec.pitch_radius_mm, spec.generating_radius_mm, spec.half_angle
    t1 = period.pieces[0].t1
    n = 4000
    samples = [(t1 * i / n, *epicycloid_xy(big, rho, -beta, t1 * i / n)) for i in range(n + 1)]
    xy = np.array([(x, y) for _, x, y in samples])
    worst, side = 0.0, math.inf
    for piece, flip in zip(period.pieces, (1.0, -1.0), strict=True):
        for seg in piece.segments:
            for i in range(per_segment + 1):
                q = seg.point(i / per_segment)
                p = Vec(q.x, flip * q.y)  # the upper flank mirrored onto the lower
                dist, t = distance_to_epicycloid(p, big, rho, -beta, 0.0, t1, samples, xy)
                worst = max(worst, abs(dist - d))
                if d > 0.0 and t > 1e-3 * t1:
                    # The outward normal: the tangent direction (q+1)t/2 − β turned by −90°.
                    phi = -beta + (big + 2 * rho) / (2 * rho) * t
                    ex, ey = epicycloid_xy(big, rho, -beta, t)
                    side = min(side, (p.x - ex) * math.sin(phi) - (p.y - ey) * math.cos(phi))
    return worst, side


ACCURACY = [
    pytest.param(dict(teeth=60, mate_teeth=8), 0.0, id="60-8-default"),
    pytest.param(dict(teeth=60, mate_teeth=8, module_mm=2.5), 0.0, id="60-8-m2.5-default"),
    pytest.param(dict(teeth=96, mate_teeth=12, tolerance_mm=1e-6), 0.0, id="96-12-1nm"),
    pytest.param(dict(teeth=60, mate_teeth=8, tolerance_mm=1e-6), 0.1, id="60-8-1nm-kerf"),
    pytest.param(dict(teeth=60, mate_teeth=8, curves="arc"), 0.0, id="60-8-biarcs"),
    pytest.param(dict(teeth=60, mate_teeth=8, curves="arc", tolerance_mm=1e-5), 0.05, id="60-8-biarcs-kerf"),
    pytest.param(dict(teeth=60, mate_teeth=8, curves="line"), 0.0, id="60-8-chords"),
    pytest.param(
        dict(teeth=8, mate_teeth=60, role="pinion", addendum_form="exact"), 0.0, id="pinion-8-exact"
    ),
]


@pytest.mark.parametrize(("kw", "d"), ACCURACY)
def test_drawn_flanks_lie_on_the_exact_epicycloid(kw: dict[str, object], d: float) -> None:
    kw.setdefault("module_mm", 1.0)
    spec = CycloidalSpec(**kw)  # type: ignore[arg-type]
    worst, side = flank_deviation(spec, d)
    tol = spec.curve_tolerance_mm
    assert worst <= tol * (1 + 1e-6) + 1e-12, (worst, tol)
    assert worst > 0.2 * tol  # the fit uses its tolerance: the measurement sees the deviation
    if d > 0.0:
        assert side > 0.0  # outwards, into the waste


def test_default_tolerance_is_per_module() -> None:
    assert CycloidalSpec(2.0, 60, 8).curve_tolerance_mm == pytest.approx(1e-4)
    assert CycloidalSpec(2.0, 60, 8, curves="line").curve_tolerance_mm == pytest.approx(1e-3)


# --------------------------------------------------------------------------- the period


SPECS = [
    pytest.param(dict(teeth=60, mate_teeth=8), id="wheel-exact"),
    pytest.param(dict(teeth=60, mate_teeth=8, addendum_form="ogive"), id="wheel-ogive"),
    pytest.param(dict(teeth=36, mate_teeth=6, curves="line"), id="wheel-36-6-lines"),
    pytest.param(dict(teeth=8, mate_teeth=60, role="pinion"), id="pinion-8"),
    pytest.param(dict(teeth=6, mate_teeth=36, role="pinion"), id="pinion-6"),
    pytest.param(dict(teeth=10, mate_teeth=80, role="pinion"), id="pinion-10"),
    pytest.param(dict(teeth=12, mate_teeth=96, role="pinion", pinion_profile="C"), id="pinion-12-C"),
]


def radii(segments: tuple[object, ...]) -> tuple[float, float]:
    rs = [seg.point(i / 32).norm() for seg in segments for i in range(33)]  # type: ignore[attr-defined]
    return min(rs), max(rs)


@pytest.mark.parametrize("kw", SPECS)
@pytest.mark.parametrize("d", [0.0, 0.05], ids=["no-kerf", "kerf"])
def test_period_closes_and_spans_root_to_tip(kw: dict[str, object], d: float) -> None:
    spec = CycloidalSpec(1.0, **kw)  # type: ignore[arg-type]
    period = cycloid_period(spec, d)
    segs = period.segments
    assert period.pitch_angle == pytest.approx(2 * math.pi / spec.teeth)
    for a, b in itertools.pairwise(segs):
        assert a.end == b.start
    assert segs[-1].end == rotation(period.pitch_angle)(segs[0].start)
    assert segs[-1].end.norm() == pytest.approx(segs[0].start.norm(), rel=1e-15)
    lo, hi = radii(segs)
    assert lo == pytest.approx(spec.root_radius_mm + d, abs=1e-9)
    # A kerf corner whose arc would stand off less than NEGLIGIBLE_CORNER of the tolerance is
    # left out, the offsets meeting: a round top's tip then lies that much farther out at most.
    corner = NEGLIGIBLE_CORNER * spec.curve_tolerance_mm if d else 0.0
    assert spec.tip_radius_mm + d - 1e-9 <= hi <= spec.tip_radius_mm + d + corner + 1e-9
    # CCW: the polar angle never runs backwards by more than a hair along the period.
    angles = [math.atan2(s.point(i / 8).y, s.point(i / 8).x) for s in segs for i in range(9)]
    assert min(b - a for a, b in itertools.pairwise(angles)) > -0.2


@pytest.mark.parametrize("d", [0.0, 0.03], ids=["no-kerf", "kerf"])
def test_ogive_is_the_standards_arc(d: float) -> None:
    spec = CycloidalSpec(1.0, 60, 8, addendum_form="ogive")
    arcs = [
        s for s in cycloid_period(spec, d).segments if isinstance(s, Arc) and s.center == spec.ogive_centre
    ]
    assert len(arcs) == 1
    assert arcs[0].radius == pytest.approx(spec.fr + d)
    c = spec.ogive_centre
    assert (Vec(spec.tip_radius_mm, 0.0) - c).norm() == pytest.approx(spec.fr, rel=1e-12)
    assert (spec.pitch_point - c).norm() == pytest.approx(spec.fr, rel=1e-12)


@pytest.mark.parametrize("form", ["exact", "ogive"])
def test_kerf_moves_radial_flanks_and_root_by_d(form: str) -> None:
    spec = CycloidalSpec(1.0, 60, 8, addendum_form=form)
    d = 0.07
    segs = cycloid_period(spec, d).segments
    line = next(s for s in segs if isinstance(s, Line))
    u = Vec(math.cos(-spec.half_angle), math.sin(-spec.half_angle))
    for q in (line.start, line.end):
        assert -u.cross(q) == pytest.approx(d, rel=1e-12)  # d beyond the radial line, into the space
    root = segs[0]
    assert isinstance(root, Arc) and root.center == spec.root_centre
    assert root.radius == pytest.approx(spec.root_round_radius_mm - d)


def mesh_overlap(form: str, backlash_mm: float | None, teeth: int = 60, leaves: int = 8) -> float:
    """Largest overlap area (mm²) of wheel and pinion at m(z1 + z2)/2, turned together through
    a wheel pitch, a pinion space facing the wheel's tooth on the line of centres at the start."""
    wheel, pinion, a = cycloid_pair(1.0, teeth, leaves, addendum_form=form, backlash_mm=backlash_mm)

    def polygon(spec: CycloidalSpec) -> Polygon:
        period = cycloid_period(spec)
        pts = []
        for k in range(spec.teeth):
            turn = rotation(k * period.pitch_angle)
            pts += [turn(s.point(i / 64)) for s in period.segments for i in range(64)]
        return Polygon(pts)

    gw, gp = polygon(wheel), polygon(pinion)
    base = math.degrees(math.pi - math.pi / pinion.teeth)
    worst = 0.0
    for step in range(24):
        w = step / 24 * (360 / wheel.teeth)
        placed_w = shp_rotate(gw, w, origin=(0, 0))
        placed_p = shp_translate(shp_rotate(gp, base - w * wheel.teeth / pinion.teeth, origin=(0, 0)), a, 0)
        worst = max(worst, placed_w.intersection(placed_p).area)
    return worst


@pytest.mark.parametrize(
    ("form", "backlash"),
    [
        pytest.param("exact", None, id="exact-standard-backlash"),
        pytest.param("ogive", None, id="ogive-standard-backlash"),
        pytest.param("exact", 0.0, id="exact-no-backlash"),
        pytest.param("exact", 0.05, id="exact-0.05"),
    ],
)
def test_pair_does_not_overlap_in_mesh(form: str, backlash: float | None) -> None:
    """The exact epicycloid is conjugate to the pinion's radial flank: even without backlash the
    pair never overlaps (beyond the 64-gon sampling's 1e-6 mm²)."""
    assert mesh_overlap(form, backlash) < 1e-5


def test_ogive_needs_backlash() -> None:
    """The standard's ogive stands up to 0.05·m off the epicycloid: without the standard's
    backlash it cuts into the pinion (one reason the exact form is the default).  Turned
    through a pitch, 60/8 overlaps up to 0.062·m of backlash and clears from 0.0625·m; 96/12
    from 0.113·m (the README's figures)."""
    assert mesh_overlap("ogive", 0.05) > 1e-4
    assert mesh_overlap("ogive", 0.062) > 0.0 == mesh_overlap("ogive", 0.0625)
    assert mesh_overlap("ogive", 0.112, 96, 12) > 0.0 == mesh_overlap("ogive", 0.1135, 96, 12)


# --------------------------------------------------------------------------- warnings and refusals


def test_warnings() -> None:
    assert cycloid_warnings(CycloidalSpec(1.0, 60, 8)) == ()
    pinion = CycloidalSpec(1.0, 8, 60, role="pinion")
    assert cycloid_warnings(pinion) == ()
    (w,) = cycloid_warnings(pinion, driving=True)
    assert "8-leaf pinion drives" in w
    (w,) = cycloid_warnings(CycloidalSpec(1.0, 20, 8))
    assert "ratio 2.5 (20/8) is outside BS 978-2's 3 to 12" in w
    (w,) = cycloid_warnings(CycloidalSpec(1.0, 100, 20))
    assert "20 leaves is outside BS 978-2's 6 to 16" in w
    assert len(cycloid_warnings(CycloidalSpec(1.0, 5, 4), driving=False)) == 3


@pytest.mark.parametrize(
    ("kw", "error", "message"),
    [
        pytest.param(dict(role="idler"), ValueError, "role 'idler' is not one of wheel, pinion", id="role"),
        pytest.param(
            dict(addendum_form="gothic"), ValueError, "addendum form 'gothic' is not one of", id="form"
        ),
        pytest.param(
            dict(pinion_profile="A"), ValueError, "pinion profile 'A' is for a pinion", id="profile"
        ),
        pytest.param(dict(curves="spline"), ValueError, "curves 'spline' is not one of", id="curves"),
        pytest.param(dict(tolerance_mm=1e-7), ValueError, "tolerance 1e-07 is outside", id="tolerance"),
        pytest.param(dict(mate_teeth=2), ValueError, "mate-teeth 2 is outside the allowed range", id="mate"),
        pytest.param(
            dict(backlash_mm=2.0), GeometryError, "exact flanks meet at diameter", id="backlash-exact"
        ),
        pytest.param(dict(backlash_mm=3.5), GeometryError, "backlash 3.5 mm leaves no tooth", id="backlash"),
    ],
)
def test_refusals(kw: dict[str, object], error: type[Exception], message: str) -> None:
    args: dict[str, object] = dict(module_mm=1.0, teeth=60, mate_teeth=8)
    args.update(kw)
    with pytest.raises(error, match=message):
        CycloidalSpec(**args)  # type: ignore[arg-type]


def test_kerf_larger_than_the_root_round_is_refused() -> None:
    spec = CycloidalSpec(1.0, 60, 8)
    with pytest.raises(GeometryError, match=r"kerf 1\.6 mm needs root rounds larger than half of it"):
        cycloid_period(spec, 0.8)


@pytest.mark.parametrize("d", [0.025, 0.0625], ids=["kerf-0.05", "kerf-0.125"])
def test_an_ogive_leaning_out_at_the_pitch_point_is_offset_without_a_loop(d: float) -> None:
    """85/30 as an ogive: the arc of radius fr·m through P and the tip leaves P leaning out past
    the radial flank (a concave corner), so the offset line and the offset ogive cross; they
    end where they meet, instead of being joined by an arc about P that turns back on itself
    (found by tests/test_properties_profiles.py)."""
    from shapely.geometry import LineString

    spec = CycloidalSpec(1.0, 85, 30, "wheel", "ogive")
    p, oc, rho = spec.pitch_point, spec.ogive_centre, spec.tip_arc_radius_mm
    u = Vec(p.x, p.y) * (1.0 / p.norm())
    assert u.cross(Vec(oc.y - p.y, p.x - oc.x)) < 0.0  # the ogive leans out: a concave corner
    period = cycloid_period(spec, d)
    pts = [seg.point(i / 32) for seg in period.segments for i in range(32)] + [period.segments[-1].end]
    assert LineString([(q.x, q.y) for q in pts]).is_simple
    # The radial line, moved d into the space, ends on the ogive's offset circle, which the
    # next arc follows from there.
    line = next(s for s in period.segments if isinstance(s, Line) and s.start.norm() < p.norm())
    arc = period.segments[period.segments.index(line) + 1]
    assert isinstance(arc, Arc)
    assert (arc.center - oc).norm() < 1e-12 and arc.radius == pytest.approx(rho + d, abs=1e-12)
    assert (line.end - oc).norm() == pytest.approx(rho + d, abs=1e-9)
    beta = spec.half_angle
    assert line.end.x * math.sin(beta) + line.end.y * math.cos(beta) == pytest.approx(-d, abs=1e-12)


@pytest.mark.parametrize(
    ("m", "leaves", "wheel", "d"),
    [(0.6732, 10, 30, 0.010435), (1.0, 21, 63, 0.0625), (1.0, 29, 87, 0.031)],
    ids=["10-leaves", "21-leaves", "29-leaves"],
)
def test_a_round_top_with_kerf_has_no_corner_shorter_than_the_rounding(
    m: float, leaves: int, wheel: int, d: float
) -> None:
    """A round top (profile A) meets its mirror image at the tip, and the radial flank at P,
    almost tangentially: the arcs of radius d that would join the offsets there are a few
    nanometres to micrometres long, and rounded they made spikes and points of no length (found
    by tests/test_properties_profiles.py).  There the offsets meet instead: no segment is under
    1e-4·m, and the top ends on the axis on the offset circle."""
    spec = CycloidalSpec(m, leaves, wheel, "pinion")
    assert spec.profile.form == "round"
    period = cycloid_period(spec, d)
    assert min((s.end - s.start).norm() for s in period.segments) > 1e-4 * m
    oc, rho = spec.ogive_centre, spec.tip_arc_radius_mm
    tip = max((s.end for s in period.segments), key=lambda q: q.norm())
    assert tip.y == 0.0
    assert (tip - oc).norm() == pytest.approx(rho + d, abs=1e-12)


# --------------------------------------------------------------------------- the foot's Newton loop

#: Points near the 60/8 clock wheel's flank and the hint each fit sought its foot from, where
#: the iteration, at a tolerance below the float steps (FINER_STOP), ends each way it can: a
#: step under the tolerance, all FOOT_ITERATIONS steps wandering by ulps, or cycling with
#: period 2, 3 or 9.  At the drawn tolerance every one of them converges.
FOOT_CASES = {
    "converges": ("0x1.8170c47c7baeep+4", "-0x1.405248fbcc100p-1", "0x1.a1259cc408133p-8"),
    "wanders": ("0x1.8064f295118d5p+4", "-0x1.41cd5c7fa4ae9p-1", "0x1.1619132d5ab77p-9"),
    "cycle-2": ("0x1.80eb1aad757e3p+4", "-0x1.415989fa42b6ep-1", "0x1.1619132d5ab77p-8"),
    "cycle-3": ("0x1.8013f968f3672p+4", "-0x1.41bea2962c80fp-1", "0x1.1619132d5ab77p-9"),
    "cycle-9": ("0x1.80eb1ab23ebe4p+4", "-0x1.415989fe45698p-1", "0x1.1619132d5ab77p-8"),
}

#: A step tolerance below the float spacing of t, at which the cases above wander and cycle.
FINER_STOP = 1e-16

#: Newton steps a foot from a fit's own hint needs at the drawn tolerance: quadratic
#: convergence from within the piece takes 3 to 7 (a wandering one ran all 40).
CONVERGED_STEPS = 10

FOOT_TOLERANCES = {"drawn": EPICYCLOID_STEP_TOLERANCE, "finer": FINER_STOP}


def foot_residual(curve: Epicycloid, p: Vec, calls: list[int]) -> Callable[[float], tuple[float, float]]:
    """h(t) = (E(t) − p)·u(φ(t)), h′(t) = v(t) + φ′·(E − p)·u(φ + π/2), from the curve's own
    E, v and u(φ), counting its calls in ``calls``."""

    def residual(t: float) -> tuple[float, float]:
        calls.append(1)
        e, u = curve.base_point(t), curve.tangent(t)
        dx, dy = e.x - p.x, e.y - p.y
        return dx * u.x + dy * u.y, curve.speed(t) + curve.turn_rate * (-dx * u.y + dy * u.x)

    return residual


@pytest.mark.parametrize("tolerance", FOOT_TOLERANCES.values(), ids=FOOT_TOLERANCES.keys())
@pytest.mark.parametrize("px, py, hint", FOOT_CASES.values(), ids=FOOT_CASES.keys())
def test_foot_is_newton_root_on_its_residual_bit_for_bit(
    px: str, py: str, hint: str, tolerance: float
) -> None:
    """Epicycloid.foot's loop is gearsvg.geometry.search.newton_root on the residual: the same
    float, at the drawn tolerance and at one where the iteration wanders and cycles."""
    curve = Epicycloid(24.0, 1.6, -math.pi / 120)
    p = Vec(float.fromhex(px), float.fromhex(py))
    want = newton_root(foot_residual(curve, p, []), float.fromhex(hint), tolerance)
    assert _foot_function(curve)(p.x, p.y, float.fromhex(hint), tol=tolerance).hex() == want.hex()
    if tolerance == EPICYCLOID_STEP_TOLERANCE:
        assert curve.foot(p, float.fromhex(hint)).hex() == want.hex()


@pytest.mark.parametrize("px, py, hint", FOOT_CASES.values(), ids=FOOT_CASES.keys())
def test_foot_converges_at_the_drawn_tolerance(px: str, py: str, hint: str) -> None:
    """At EPICYCLOID_STEP_TOLERANCE the points that wander or cycle below the float spacing
    stop within CONVERGED_STEPS steps, at the point the finer stop finds, to float noise."""
    curve = Epicycloid(24.0, 1.6, -math.pi / 120)
    p = Vec(float.fromhex(px), float.fromhex(py))
    calls: list[int] = []
    t = newton_root(foot_residual(curve, p, calls), float.fromhex(hint), EPICYCLOID_STEP_TOLERANCE)
    assert len(calls) <= CONVERGED_STEPS
    # The foot as the finer stop finds it is the same point, to float noise of the radius 24.
    finer = newton_root(foot_residual(curve, p, []), float.fromhex(hint), FINER_STOP)
    assert (curve.base_point(t) - curve.base_point(finer)).norm() < 1e-13
