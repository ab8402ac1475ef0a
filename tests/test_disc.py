"""The cycloidal drive's disc (gearsvg.profiles.disc): its equation, its exact curves, its drawn
lobe against them, and its refusals.

The drawn outline is measured here by a distance of its own: the exact outline D(t) sampled
densely, the nearest sample refined by golden-section search on |D(t) − q|², the sign taken
from the normal.  It uses only D's points, not the curve's ``error`` (the fit's objective),
which is itself checked against it.
"""

from __future__ import annotations

import itertools
import math

import pytest

from gearsvg.errors import GeometryError
from gearsvg.geometry import Contour, Segment, Vec, rotation
from gearsvg.geometry.search import golden_section_min
from gearsvg.profiles.disc import (
    DISC_TOLERANCE_PER_MM,
    PRESSURE_ANGLE_WARN_DEG,
    DiscOutline,
    DiscSpec,
    Epitrochoid,
    design_notes_point,
    disc_period,
    drive_report,
    eccentricity_refusal,
    inflection,
    max_curvature,
    pressure_angle,
    pressure_angle_warning,
)

#: The two drives of the proof: 1:10 (11 pins of 5 mm on 60 mm, E = 1.5 mm) and 1:20 (21 pins of
#: 5 mm on 80 mm, E = 1 mm).
DRIVES = {
    "1to10": dict(pins=11, pin_diameter_mm=5.0, pin_circle_mm=60.0, eccentricity_mm=1.5),
    "1to20": dict(pins=21, pin_diameter_mm=5.0, pin_circle_mm=80.0, eccentricity_mm=1.0),
}


def spec_of(name: str, **kw: object) -> DiscSpec:
    return DiscSpec(**{**DRIVES[name], **kw})  # type: ignore[arg-type]


# --------------------------------------------------------------------------- the oracle


def exact_distance(
    curve: DiscOutline, q: Vec, ts: list[float], pts: list[Vec], hint: int
) -> tuple[float, int]:
    """Signed distance of q from the exact curve (positive outwards) and the nearest sample's index.

    The nearest of the samples ``pts`` (at ``ts``) is looked for around ``hint``, then refined
    by golden-section search on |D(t) − q|² between its neighbours.
    """
    n = len(pts)

    def d2(i: int) -> float:
        p = pts[i]
        return (p.x - q.x) ** 2 + (p.y - q.y) ** 2

    i = min(max(hint, 0), n - 1)
    # Walk downhill from the hint: the samples along one segment move along the curve.
    while True:
        here = d2(i)
        if i + 1 < n and d2(i + 1) < here:
            i += 1
        elif i > 0 and d2(i - 1) < here:
            i -= 1
        else:
            break
    lo, hi = ts[max(i - 1, 0)], ts[min(i + 1, n - 1)]

    def f(t: float) -> float:
        p = curve.point(t)
        return (p.x - q.x) ** 2 + (p.y - q.y) ** 2

    t = golden_section_min(f, lo, hi, 80).middle
    p = curve.point(t)
    nrm = curve.normal(t)
    return (q.x - p.x) * nrm.x + (q.y - p.y) * nrm.y, i


def deviation(curve: DiscOutline, segments: tuple[Segment, ...], t0: float, t1: float) -> float:
    """Largest |distance| of the segments' points (64 per segment) from the exact curve on [t0, t1]."""
    m = 4000
    ts = [t0 + (t1 - t0) * k / m for k in range(m + 1)]
    pts = [curve.point(t) for t in ts]
    worst, hint = 0.0, 0
    for seg in segments:
        for k in range(65):
            e, hint = exact_distance(curve, seg.point(k / 64), ts, pts, hint)
            worst = max(worst, abs(e))
    return worst


# --------------------------------------------------------------------------- the equation


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_design_notes_formula_is_the_parallel_curve(name: str) -> None:
    """The design notes' x, y (with ψ) is D(−t), the parallel of P at Rr: the same outline."""
    s = spec_of(name)
    curve = s.outline
    worst = 0.0
    for k in range(2001):
        t = 2.0 * math.pi * k / 2000
        a = design_notes_point(s.radius_mm, s.pin_radius_mm, s.eccentricity_mm, s.pins, t)
        b = curve.point(-t)
        worst = max(worst, (a - b).norm())
        # ψ is the normal's angle less t.
        n = s.pin_path.normal(t)
        assert abs(math.remainder(n.angle() - (t + s.pin_path.psi(t)), 2 * math.pi)) < 1e-12
    assert worst < 1e-12


def test_design_notes_checked_case() -> None:
    """The notes' own case, N = 11, R = 30, Rr = 2.5, E = 1.5: its outline, and a wrong pin radius
    that is seen to differ (the comparison can fail)."""
    s = DiscSpec(11, 5.0, 60.0, 1.5)
    t = 0.3
    right = design_notes_point(30.0, 2.5, 1.5, 11, t)
    wrong = design_notes_point(30.0, 2.6, 1.5, 11, t)
    assert (right - s.outline.point(-t)).norm() < 1e-12
    assert (wrong - s.outline.point(-t)).norm() > 0.09


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_pin_centres_trace_the_epitrochoid(name: str) -> None:
    """Placed as the drive moves them (disc at E·u(θ), turned by −θ/(N−1)), every pin's centre,
    seen from the disc, is on P, at t = θ/(N−1) + 2πk/N."""
    s = spec_of(name)
    n, r, e = s.pins, s.radius_mm, s.eccentricity_mm
    path = s.pin_path
    for step in range(97):
        theta = 2.0 * math.pi * step / 97 * 1.37
        centre = Vec(e * math.cos(theta), e * math.sin(theta))
        back = rotation(theta / (n - 1))
        for k in range(n):
            pin = Vec(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n))
            q = back(pin - centre)
            t = theta / (n - 1) + 2.0 * math.pi * k / n
            assert (q - path.point(t)).norm() < 1e-12


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_derivatives_and_curvature(name: str) -> None:
    """P′, P″ against central differences; κ against P′ × P″/|P′|³; the closed-form extremes of κ
    against a dense sampling; the inflection where κ = 0."""
    s = spec_of(name)
    path = s.pin_path
    h = 1e-5
    for k in range(50):
        t = 0.123 + k * 0.1
        _, _, d1x, d1y, d2x, d2y = path.derivatives(t)
        a, b = path.point(t - h), path.point(t + h)
        assert abs((b.x - a.x) / (2 * h) - d1x) < 1e-6 * s.radius_mm
        assert abs((b.y - a.y) / (2 * h) - d1y) < 1e-6 * s.radius_mm
        _, _, ax, ay, _, _ = path.derivatives(t - h)
        _, _, bx, by, _, _ = path.derivatives(t + h)
        assert abs((bx - ax) / (2 * h) - d2x) < 1e-5 * s.radius_mm
        assert abs((by - ay) / (2 * h) - d2y) < 1e-5 * s.radius_mm
        kappa = (d1x * d2y - d1y * d2x) / math.hypot(d1x, d1y) ** 3
        assert abs(kappa - path.curvature(t)) < 1e-12
        assert abs(math.hypot(d1x, d1y) - path.speed(t)) < 1e-9
    k_max, k_min = max_curvature(s.radius_mm, s.eccentricity_mm, s.pins)
    beta = math.pi / s.lobes
    ks = [path.curvature(beta * i / 20000) for i in range(20001)]
    assert max(ks) <= k_max * (1 + 1e-12)
    assert max(ks) > k_max * (1 - 1e-6)
    assert min(ks) >= k_min * (1 + 1e-12) if k_min < 0 else min(ks) >= k_min * (1 - 1e-12)
    assert min(ks) < k_min + 1e-6 * abs(k_min)
    t_i = inflection(path)
    assert t_i is not None and 0.0 < t_i < beta
    assert abs(path.curvature(t_i)) < 1e-12


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_normals_pass_through_the_pitch_point(name: str) -> None:
    """The law of gearing: the normal at P(t) passes through I = E(N−1)·u(N t)."""
    s = spec_of(name)
    path = s.pin_path
    e, n = s.eccentricity_mm, s.pins
    for k in range(100):
        t = 0.05 * k
        pitch = Vec(e * (n - 1) * math.cos(n * t), e * (n - 1) * math.sin(n * t))
        assert abs((path.point(t) - pitch).cross(path.normal(t))) < 1e-12 * s.radius_mm


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_error_is_the_distance(name: str) -> None:
    """DiscOutline.error (the fit's objective: a foot on P by Newton) is the direct distance."""
    s = spec_of(name)
    curve = s.outline
    beta = math.pi / s.lobes
    m = 4000
    ts = [2 * beta * k / m for k in range(m + 1)]
    pts = [curve.point(t) for t in ts]
    for k in range(1, 40):
        t = 2 * beta * k / 40
        for off in (-0.02, -1e-4, 0.0, 3e-6, 0.05):
            q = curve.point(t) + curve.normal(t) * off + curve.tangent(t) * 0.01
            direct, _ = exact_distance(curve, q, ts, pts, int(k * m / 40))
            assert abs(curve.error(q, t + 1e-3) - direct) < 1e-11
            assert abs(direct - off) < 1e-4  # the step along the tangent bends away by ~0.01²·κ/2


# --------------------------------------------------------------------------- the drawn lobe


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_period_closes(name: str) -> None:
    """A lobe, valley to valley, CCW, symmetric in its tip's line; N−1 of them close exactly."""
    s = spec_of(name)
    period = disc_period(s)
    segs = period.segments
    assert period.pitch_angle == pytest.approx(2 * math.pi / s.lobes)
    for a, b in itertools.pairwise(segs):
        assert a.end == b.start
    assert segs[0].start == Vec(s.root_radius_mm, 0.0)
    assert segs[-1].end == rotation(period.pitch_angle)(segs[0].start)
    contour = Contour.patterned(segs, s.lobes, period.pitch_angle)
    whole = list(contour.segments)
    assert len(whole) == s.lobes * len(segs)
    for i, seg in enumerate(whole):
        assert seg.end == whole[(i + 1) % len(whole)].start
    # CCW, and its area between the root and tip circles' areas.
    area = contour.signed_area()
    assert math.pi * s.root_radius_mm**2 < area < math.pi * s.tip_radius_mm**2
    # The tip is half way; the two halves are mirror images.
    half = len(segs) // 2
    tip = segs[half - 1].end
    assert abs(tip.norm() - s.tip_radius_mm) < 1e-12 * s.radius_mm
    assert abs(tip.angle() - math.pi / s.lobes) < 1e-12


@pytest.mark.parametrize(
    ("name", "curves", "tolerance"),
    [
        ("1to10", "cubic", None),
        ("1to10", "cubic", 1e-6),
        ("1to20", "cubic", None),
        ("1to20", "cubic", 1e-6),
        ("1to10", "arc", None),
        ("1to10", "arc", 1e-6),
        ("1to20", "arc", None),
        ("1to10", "line", None),
        ("1to20", "line", 1e-4),
    ],
    ids=lambda v: str(v),
)
def test_drawn_lobe_lies_on_the_exact_outline(name: str, curves: str, tolerance: float | None) -> None:
    """Every sampled point of the drawn lobe is within the tolerance of the exact outline (and the
    fit uses its budget: the worst point is more than a tenth of it)."""
    s = spec_of(name, curves=curves, tolerance_mm=tolerance)
    tol = s.tolerance
    if tolerance is None:
        assert tol == pytest.approx(DISC_TOLERANCE_PER_MM * s.pin_circle_mm)
    period = disc_period(s)
    for piece in period.pieces:
        worst = deviation(s.outline, piece.segments, piece.t0, piece.t1)
        assert worst <= tol * (1 + 1e-6) + 1e-12, (piece.name, worst, tol)
        assert worst > 0.1 * tol


def test_the_oracle_sees_a_wrong_disc() -> None:
    """The measure can fail: a disc drawn for 5.01 mm pins is 5 µm off the 5 mm pins' outline."""
    s = spec_of("1to10", tolerance_mm=1e-6)
    wrong = disc_period(spec_of("1to10", pin_diameter_mm=5.01, tolerance_mm=1e-6))
    piece = wrong.pieces[0]
    worst = deviation(s.outline, piece.segments, piece.t0, piece.t1)
    assert worst == pytest.approx(0.005, rel=1e-3)
    assert worst > s.tolerance


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_kerf_offset_is_exact(name: str) -> None:
    """Half the kerf, k, moves the drawn outline k outwards: within the tolerance of the exact
    outline moved by k."""
    s = spec_of(name, tolerance_mm=1e-6)
    k = 0.1
    period = disc_period(s, k)
    moved = DiscOutline(s.pin_path, s.offset_distance_mm - k)
    piece = period.pieces[0]
    assert deviation(moved, piece.segments, piece.t0, piece.t1) <= 1e-6 * (1 + 1e-6)
    assert period.segments[0].start == Vec(s.root_radius_mm + k, 0.0)
    # Measured against the nominal outline, the cut edge is k outside it.
    p = period.segments[1].point(0.5)
    assert s.outline.error(p, 0.05) == pytest.approx(k, abs=2e-6)


# --------------------------------------------------------------------------- refusals


@pytest.mark.parametrize(
    ("kw", "message"),
    [
        (
            dict(pins=11, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=3),
            "eccentricity 3 mm × 11 pins = 33 mm must be less than the pin circle's radius 30 mm",
        ),
        (
            dict(pins=11, pin_diameter_mm=17, pin_circle_mm=60, eccentricity_mm=0.5),
            "11 pins of 17 mm on a 60 mm pin circle touch each other: their centres are 16.904 mm "
            "apart, which must be more than the pin diameter 17 mm",
        ),
        (
            dict(pins=11, pin_diameter_mm=10, pin_circle_mm=60, eccentricity_mm=2.5),
            "pin radius 5 mm + clearance 0 mm = 5 mm must be less than the pin path's smallest "
            "radius of curvature 4.7393 mm",
        ),
        (
            dict(pins=11, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=1.5, clearance_mm=7.5),
            "pin radius 2.5 mm + clearance 7.5 mm = 10 mm must be less than",
        ),
        (dict(pins=2, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=1), "pins 2 is outside"),
        (dict(pins=11.0, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=1), "whole number"),
        (dict(pins=11, pin_diameter_mm=0, pin_circle_mm=60, eccentricity_mm=1), "pin-diameter 0 is outside"),
        (dict(pins=11, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=-1), "eccentricity -1 is"),
        (
            dict(pins=11, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=1, tolerance_mm=1e-7),
            "tolerance 1e-07 is outside the allowed range",
        ),
        (dict(pins=11, pin_diameter_mm=5, pin_circle_mm=60, eccentricity_mm=1, curves="spline"), "curves"),
    ],
    ids=[
        "loops",
        "pins-touch",
        "curvature",
        "curvature-clearance",
        "pins",
        "pins-int",
        "pin-diameter",
        "eccentricity",
        "tolerance",
        "curves",
    ],
)
def test_refusals_give_the_numbers(kw: dict[str, object], message: str) -> None:
    with pytest.raises(ValueError) as info:
        DiscSpec(**kw)  # type: ignore[arg-type]
    assert message in str(info.value)


def test_geometry_refusals_are_geometry_errors() -> None:
    with pytest.raises(GeometryError):
        DiscSpec(11, 5, 60, 3)


def test_the_limits_are_where_they_say() -> None:
    """Just inside each geometric limit the spec is accepted (the checks are not too strict)."""
    # E·N just below R does not loop, but its valleys all but cusp: ρ_min falls to nothing.
    with pytest.raises(GeometryError, match=r"radius of curvature 0\.000"):
        DiscSpec(11, 5, 60, 30 / 11 * (1 - 1e-9))
    DiscSpec(11, 1e-6, 60, 30 / 11 * (1 - 1e-5))
    rho = DiscSpec(11, 5, 60, 2.5).min_curvature_radius_mm
    DiscSpec(11, 2 * rho * (1 - 1e-9), 60, 2.5)
    with pytest.raises(GeometryError, match="radius of curvature"):
        DiscSpec(11, 2 * rho * (1 + 1e-9), 60, 2.5)
    spacing = 60 * math.sin(math.pi / 11)
    with pytest.raises(GeometryError, match="touch"):
        DiscSpec(11, spacing, 60, 0.1)


def test_outward_kerf_beyond_the_valleys_is_refused() -> None:
    s = DiscSpec(21, 1.0, 80, 1.0)
    r = drive_report(s)
    assert r.disc_min_concave_radius_mm is not None
    concave = r.disc_min_concave_radius_mm - s.offset_distance_mm  # the pin path's own
    with pytest.raises(GeometryError, match="valleys"):
        disc_period(s, s.offset_distance_mm + concave + 0.01)


# --------------------------------------------------------------------------- report


@pytest.mark.parametrize("name", sorted(DRIVES))
def test_report(name: str) -> None:
    """Ratio and lobes; the pressure angle against its closed form, 90° at tip and valley; the
    radii of curvature against sampling."""
    s = spec_of(name)
    r = drive_report(s)
    assert r.ratio == s.pins - 1 == r.lobes
    assert r.pressure_angle_max_deg == pytest.approx(90.0)
    # cos α = |P × n| / |X| = E R (N−1)|sin s| / (|P′|·|X|), X = P − Rr·n, s = (N−1)t.
    e, rr, n, pr = s.eccentricity_mm, s.pin_radius_mm, s.pins, s.radius_mm
    beta = math.pi / s.lobes
    least = 90.0
    for k in range(1, 5000):
        t = beta * k / 5000
        x = s.pin_path.point(t) - s.pin_path.normal(t) * rr
        c = e * pr * (n - 1) * abs(math.sin((n - 1) * t)) / (s.pin_path.speed(t) * x.norm())
        alpha = math.degrees(math.acos(c))
        assert alpha == pytest.approx(math.degrees(pressure_angle(s, t)), abs=1e-9)
        least = min(least, alpha)
    assert r.pressure_angle_min_deg <= least + 1e-9
    assert r.pressure_angle_min_deg > least - 1e-4
    assert 0.0 < r.pressure_angle_min_at_deg < 180.0 / s.lobes
    rho = min(
        1.0 / s.pin_path.curvature(beta * k / 20000)
        for k in range(20001)
        if s.pin_path.curvature(beta * k / 20000) > 0
    )
    assert r.min_curvature_radius_mm == pytest.approx(rho, rel=1e-6)
    assert r.disc_min_curvature_radius_mm == pytest.approx(rho - rr, rel=1e-6)
    assert r.root_diameter_mm == pytest.approx(2 * (pr - e - rr))
    assert r.tip_diameter_mm == pytest.approx(2 * (pr + e - rr))


def test_report_values_1to10() -> None:
    """The 1:10 drive's numbers (as info prints them)."""
    r = drive_report(spec_of("1to10"))
    assert r.pressure_angle_min_deg == pytest.approx(56.335, abs=1e-3)
    assert r.min_curvature_radius_mm == pytest.approx(9.9038, abs=1e-4)
    assert r.disc_min_concave_radius_mm == pytest.approx(3.7030, abs=1e-4)


def test_epitrochoid_is_a_curve() -> None:
    """Epitrochoid is an ExactCurve too: its own error is 0 on it and the offset outwards."""
    path = Epitrochoid(30.0, 1.5, 11)
    for t in (0.0, 0.1, 0.2):
        p = path.point(t) + path.normal(t) * 0.01
        assert path.error(p, t) == pytest.approx(0.01, abs=1e-13)


# --------------------------------------------------------------------------- degenerate eccentricity


@pytest.mark.parametrize(
    ("eccentricity", "decimals", "refused"),
    [(1e-300, 5, True), (7.07e-6, 5, True), (7.08e-6, 5, False), (1e-9, 12, False), (1e-9, 8, True)],
    ids=["1e-300", "under-5-decimals", "over-5-decimals", "12-decimals", "8-decimals"],
)
def test_an_eccentricity_under_the_rounding_is_refused(
    eccentricity: float, decimals: int, refused: bool
) -> None:
    """The lobes are 2E deep; rounding moves each point by (√2/2)·10⁻ᵈ (7.07e-6 mm at 5)."""
    why = eccentricity_refusal(spec_of("1to10", eccentricity_mm=eccentricity), decimals)
    assert (why is not None) == refused
    if why is not None:
        assert why.cause == "eccentricity" and f"which {decimals} decimals cannot hold" in str(why)


@pytest.mark.parametrize("name", list(DRIVES), ids=list(DRIVES))
def test_the_proof_drives_carry_torque(name: str) -> None:
    assert pressure_angle_warning(spec_of(name)) == []


def test_a_low_eccentricity_is_warned_about_with_the_one_that_reaches_the_bound() -> None:
    (w,) = pressure_angle_warning(spec_of("1to10", eccentricity_mm=0.3))
    assert w.cause == "pressure-angle" and "least pressure angle is 83.7326°, above 70°" in w
    need = float(w.rsplit("raise eccentricity to ", 1)[1].split(" mm")[0])
    assert (
        drive_report(spec_of("1to10", eccentricity_mm=need)).pressure_angle_min_deg <= PRESSURE_ANGLE_WARN_DEG
    )
    assert (
        drive_report(spec_of("1to10", eccentricity_mm=need - 1e-3)).pressure_angle_min_deg
        > PRESSURE_ANGLE_WARN_DEG
    )
