"""Gears in mesh: centre distance, the proof by rotation (shapely), warnings, planetary sets."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import pytest

from gearsvg.assembly.involute_mesh import make_pair, mesh_report, overlap_depth, shifts_for_distance
from gearsvg.assembly.pair import pair_placement
from gearsvg.assembly.planetary import make_planetary, planetary_placement
from gearsvg.parts.spec import GearSpec, GeometryError
from tests.meshcheck import as_gear, free_play
from tests.oracle import inv, working_center_distance

#: The rotation test's bounds: backlash within ±2% of the asked, varying by < 1 µm.
BACKLASH_RTOL = 0.02
SPREAD_MM = 1e-3


def pair_of(
    m: float,
    z1: int,
    z2: int,
    a: float = 20.0,
    internal: bool = False,
    jt: float | None = None,
    by: str = "center",
):  # type: ignore[no-untyped-def]
    return make_pair(
        GearSpec(module_mm=m, teeth=z1, pressure_angle_deg=a), z2, jt, by, {"internal": internal}
    )


def rotate_pair(pair, steps: int = 12):  # type: ignore[no-untyped-def]
    pin, mate = pair_placement(pair)
    return free_play(
        as_gear(pin.spec), as_gear(mate.spec), tuple(pin.center), tuple(mate.center), mate.turn, steps
    )


# ------------------------------------------------------------------ centre distance


def test_article_centre_distance() -> None:
    """0.2 mm of backlash at 20° needs about 0.275 mm more centre distance (the article)."""
    pr = pair_of(5, 24, 52, jt=0.2)
    assert pr.nominal_center_distance_mm == 190.0
    delta = pr.center_distance_mm - 190.0
    assert delta == pytest.approx(0.2 / (2 * math.tan(math.radians(20))), rel=0.01)
    # The exact involute relation, computed here independently: jt = 2a(inv α' − inv α).
    alpha_w = math.acos(190.0 * math.cos(math.radians(20)) / pr.center_distance_mm)
    assert 2 * 190.0 * (inv(alpha_w) - inv(math.radians(20))) == pytest.approx(0.2, rel=1e-9)


def test_ring_backlash_brings_the_pinion_closer() -> None:
    pr = pair_of(5, 22, 42, internal=True, jt=0.2)
    assert pr.nominal_center_distance_mm == 50.0
    assert pr.center_distance_mm < 50.0
    alpha_w = math.acos(50.0 * math.cos(math.radians(20)) / pr.center_distance_mm)
    assert 2 * 50.0 * (inv(math.radians(20)) - inv(alpha_w)) == pytest.approx(0.2, rel=1e-9)


def test_backlash_by_teeth_keeps_the_nominal_distance() -> None:
    pr = pair_of(5, 24, 52, jt=0.2, by="teeth")
    assert pr.center_distance_mm == 190.0
    assert pr.pinion.involute.tooth_thickness_mm == pytest.approx(5 * math.pi / 2 - 0.1)
    assert pr.mate.involute.tooth_thickness_mm == pytest.approx(5 * math.pi / 2 - 0.1)


def test_default_backlash_is_four_hundredths_of_a_module() -> None:
    assert pair_of(2.5, 20, 30).backlash_mm == pytest.approx(0.1)


# ------------------------------------------------------------------ proof by rotation

ROTATION_CASES = [
    pytest.param(5, 24, 52, 20.0, False, 0.2, id="article-24-52"),
    pytest.param(5, 22, 42, 20.0, True, 0.2, id="article-ring-22-42"),
    pytest.param(2, 18, 19, 20.0, False, None, id="ratio-near-1"),
    pytest.param(1, 18, 120, 20.0, False, None, id="large-ratio"),
    pytest.param(1.5, 34, 60, 14.5, False, None, id="14.5deg"),
    pytest.param(1, 14, 40, 25.0, False, None, id="25deg"),
    pytest.param(2, 20, 64, 20.0, True, None, id="ring-20-64"),
    pytest.param(1, 16, 40, 25.0, True, None, id="ring-25deg"),
    pytest.param(1, 40, 90, 14.5, True, None, id="ring-14.5deg"),
]


@pytest.mark.parametrize("by", ["center", "teeth"])
@pytest.mark.parametrize(("m", "z1", "z2", "a", "internal", "jt"), ROTATION_CASES)
def test_proof_by_rotation(
    m: float, z1: int, z2: int, a: float, internal: bool, jt: float | None, by: str
) -> None:
    pr = pair_of(m, z1, z2, a, internal, jt, by)
    asked = pr.backlash_mm
    play = rotate_pair(pr, 12)
    assert not any(play.overlap_at_steps)
    for b in play.backlash:
        assert b == pytest.approx(asked, rel=BACKLASH_RTOL)
    assert play.spread < SPREAD_MM
    # The report agrees: these pairs turn freely.
    assert not [w for w in mesh_report(pr).warnings if "collide" in w]


def test_rotation_test_fails_on_the_articles_ring_sign() -> None:
    """The article increased the ring pair's centre distance too: that makes the teeth jam, by
    0.098 mm along the outlines' normal (shapely's distance on the drawn outlines agrees)."""
    pr = pair_of(5, 22, 42, internal=True, jt=0.2)
    wrong = replace(pr, center_distance_mm=50.0 + (50.0 - pr.center_distance_mm))
    play_ok = rotate_pair(pr, 2)
    assert not any(play_ok.overlap_at_steps)
    pin, mate = pair_placement(wrong)
    with pytest.raises(AssertionError):
        # Either the outlines overlap at once, or there is no play to find.
        p = free_play(
            as_gear(pin.spec), as_gear(mate.spec), tuple(pin.center), tuple(mate.center), mate.turn, 2
        )
        assert not any(p.overlap_at_steps)
    assert overlap_depth(wrong, 0.0) > 0.09


def test_rotation_test_sees_a_wrong_backlash() -> None:
    """Built for 0.2 mm but judged against 0.25 mm, the test must fail."""
    play = rotate_pair(pair_of(5, 24, 52, jt=0.2), 3)
    assert not all(b == pytest.approx(0.25, rel=BACKLASH_RTOL) for b in play.backlash)


# ------------------------------------------------------------------ warnings


def test_contact_ratio_formula() -> None:
    pr = pair_of(5, 24, 52, jt=0.0)
    rb1, rb2 = 60 * math.cos(math.radians(20)), 130 * math.cos(math.radians(20))
    expect = (math.sqrt(65**2 - rb1**2) + math.sqrt(135**2 - rb2**2) - 190 * math.sin(math.radians(20))) / (
        5 * math.pi * math.cos(math.radians(20))
    )
    assert mesh_report(pr).contact_ratio == pytest.approx(expect, rel=1e-12)


def test_clean_pair_has_no_warnings() -> None:
    assert mesh_report(pair_of(5, 24, 52)).warnings == ()
    assert mesh_report(pair_of(5, 22, 42, internal=True)).warnings == ()


@pytest.mark.slow(9)
def test_small_pinion_with_arc_root_warns_and_the_rotation_shows_it() -> None:
    pr = make_pair(GearSpec(module_mm=2, teeth=8, root="arc"), 40)
    rep = mesh_report(pr)
    kinds = " | ".join(rep.warnings)
    assert "undercut: the pinion (8 teeth, shift 0) needs a shift of at least 0.5321" in kinds
    assert "tip interference: the mate's tip reaches" in kinds
    assert "collide" in kinds
    assert rep.collides_at_rest_mm == 0.0  # still drawable: they jam only as they turn
    # Truth: turned through a pitch, the drawn outlines overlap somewhere.
    assert max(overlap_depth(pr, 2 * math.pi / 8 * k / 40) for k in range(40)) > 0.01


def test_low_contact_ratio_warns() -> None:
    pr = make_pair(
        GearSpec(module_mm=1, teeth=20, addendum_coef=0.5), 20, None, "center", {"addendum_coef": 0.5}
    )
    assert any("contact ratio" in w and "below 1.2" in w for w in mesh_report(pr).warnings)


def test_ring_with_too_few_extra_teeth() -> None:
    """z2 − z1 = 6: the tips collide as they turn, radial assembly fails, and they overlap at rest."""
    pr = pair_of(5, 30, 36, internal=True)
    rep = mesh_report(pr)
    text = " | ".join(rep.warnings)
    assert "tips interfere" in text
    assert "trimming interference" in text
    assert rep.collides_at_rest_mm > 0.0


def test_ring_involute_interference() -> None:
    rep = mesh_report(pair_of(2, 10, 40, internal=True))
    assert any(w.startswith("involute interference") for w in rep.warnings)


# ------------------------------------------------------------------ planetary


def test_planetary_refusals() -> None:
    with pytest.raises(GeometryError, match="ring − sun must be even"):
        make_planetary(2, 12, 37, 3)
    with pytest.raises(GeometryError, match=r"\(12 \+ 36\)/5 = 9\.6 is not a whole number"):
        make_planetary(2, 12, 36, 5)
    with pytest.raises(GeometryError, match="6 planets collide: their centres are 30 mm apart"):
        make_planetary(2, 10, 50, 6)
    with pytest.raises(ValueError, match="more teeth than the sun"):
        make_planetary(2, 30, 20, 2)


@pytest.mark.parametrize(
    ("zs", "zr", "n"),
    [
        pytest.param(18, 54, 3, id="18-54-3"),
        pytest.param(20, 64, 4, id="20-64-4"),
        pytest.param(17, 61, 2, id="odd-planet-22"),
    ],
)
def test_planetary_meshes_at_every_planet(zs: int, zr: int, n: int) -> None:
    ps = make_planetary(1.5, zs, zr, n)
    jt = ps.sun.involute.backlash_mm
    gears = planetary_placement(ps)
    sun, planets, ring = gears[0], gears[1:-1], gears[-1]
    g_sun, g_planet, g_ring = as_gear(sun.spec), as_gear(ps.planet), as_gear(ring.spec)
    ratio = ps.planet.teeth / ps.ring.teeth
    for p in planets:
        a = free_play(g_sun, g_planet, (0.0, 0.0), tuple(p.center), p.turn, 2)
        assert not any(a.overlap_at_steps)
        assert all(b == pytest.approx(jt, rel=BACKLASH_RTOL) for b in a.backlash)
        b = free_play(
            g_planet, g_ring, tuple(p.center), (0.0, 0.0), ring.turn - p.turn * ratio, 2, start=p.turn
        )
        assert not any(b.overlap_at_steps)
        assert all(x == pytest.approx(jt, rel=BACKLASH_RTOL) for x in b.backlash)


# ------------------------------------------------------- centre distances out of reach


def _least_shift(z: int) -> float:
    """Textbook undercut-free shift at 20° for ISO 53, at least 0: 1 − z·sin²20°/2."""
    return max(0.0, 1.0 - z * math.sin(math.radians(20.0)) ** 2 / 2.0)


@pytest.mark.parametrize(
    ("z1", "z2", "internal", "distance"),
    [(10, 30, False, 50.0), (10, 30, False, 44.2), (12, 40, False, 70.0), (10, 30, True, 30.0)],
    ids=["10-30-far", "10-30-just-past", "12-40-far", "ring-10-30-far"],
)
def test_unreachable_centre_distance_names_the_range(
    z1: int, z2: int, internal: bool, distance: float
) -> None:
    """The refusal names the centre distance and the range shifts of ±1.5 reach, as the
    textbook backlash equation (tests/oracle.py) gives it, not a shift nobody asked for."""
    m, jt = 2.0, 0.08
    x1 = _least_shift(z1)
    if internal:
        ends = [working_center_distance(m, z1, z2, 20.0, x1, x2, jt, internal=True) for x2 in (-1.5, 1.5)]
    else:
        x2_min = _least_shift(z2)
        top = 3.0 - abs(x1 - x2_min)
        hi_x1 = x1 + (top - x1 - x2_min) / 2.0
        ends = [
            working_center_distance(m, z1, z2, 20.0, x1, -1.5, jt),
            working_center_distance(m, z1, z2, 20.0, hi_x1, top - hi_x1, jt),
        ]
    lo, hi = sorted(ends)
    with pytest.raises(GeometryError) as err:
        shifts_for_distance(GearSpec(module_mm=m, teeth=z1), z2, distance, jt, "center", internal)
    text = str(err.value)
    assert f"center-distance {distance:g} mm is out of reach for {z1} and {z2} teeth" in text
    numbers = re.search(r"reach (\S+) to (\S+) mm", text)
    assert numbers is not None, text
    lo_shown, hi_shown = float(numbers.group(1)), float(numbers.group(2))
    # The low end of an external pair is the base circles' distance, where α′ reaches 0.
    base = m * (z1 + z2) / 2 * math.cos(math.radians(20.0))
    assert lo_shown == pytest.approx(base if not internal else lo, abs=1e-4)
    assert hi_shown == pytest.approx(hi, abs=1e-4)
    assert "shift" not in text.split(":")[0]  # it names the distance, not a shift


def test_reachable_centre_distance_solves() -> None:
    x1, x2 = shifts_for_distance(GearSpec(module_mm=2, teeth=10), 30, 43.9, 0.08, "center", False)
    assert -1.5 <= x1 <= 1.5 and -1.5 <= x2 <= 1.5
    assert working_center_distance(2.0, 10, 30, 20.0, x1, x2, 0.08) == pytest.approx(43.9, abs=1e-6)


@pytest.mark.parametrize(
    ("zs", "zr", "zp"),
    [(54, 58, 2), (20, 22, 1), (30, 34, 2)],
    ids=["54-58", "20-22", "30-34"],
)
def test_planets_with_too_few_teeth_are_named(zs: int, zr: int, zp: int) -> None:
    with pytest.raises(
        GeometryError, match=rf"the planets would have .* = {zp} teeth, outside the allowed 3 to"
    ):
        make_planetary(2, zs, zr, 2)


def test_planets_with_three_teeth_are_built() -> None:
    assert make_planetary(1, 20, 26, 2).planet.teeth == 3


@pytest.mark.parametrize("root", ["arc", "generated"])
def test_sampled_outline_is_the_oracles_points(root: str) -> None:
    """meshcheck's numpy sampling gives the points of tests/oracle.py's Piece.point, bit for bit:
    the proof by rotation turns the outlines the oracle describes."""
    from gearsvg.parts.gear import gear_drawing
    from tests.meshcheck import ARC_SAGITTA_MM, CUBIC_SAMPLES, contour_points
    from tests.oracle import pieces_of

    contour = gear_drawing(GearSpec(module_mm=2, teeth=9, root=root)).contours[-1]
    expected = []
    for piece in pieces_of(contour):
        if piece.kind == "line":
            n = 1
        elif piece.kind == "arc":
            step = 2 * math.acos(max(-1.0, 1 - ARC_SAGITTA_MM / piece.radius))
            n = max(2, math.ceil(abs(piece.sweep) / step))
        else:
            n = CUBIC_SAMPLES
        expected.extend(piece.point(i / n) for i in range(n))
    got = contour_points(contour)
    assert got.shape == (len(expected), 2)
    assert [tuple(p) for p in got.tolist()] == expected


#: (pinion teeth, mate teeth, ring, turn in pinion pitches, shift in modules) of the motions
#: whose reachable points are compared: a sweep's, a ring's radial assembly, overlap_depth's.
REACHABLE = {
    "24-52-sweep": (24, 52, False, 1.0, 0.0),
    "10-30-sweep": (10, 30, False, 1.0, 0.0),
    "ring-22-42-sweep": (22, 42, True, 1.0, 0.0),
    "ring-22-42-pushed-in": (22, 42, True, 0.0, 3.2),
    "ring-12-48-turned-and-shifted": (12, 48, True, 2.5, 0.7),
    "6-40-turned-far": (6, 40, False, 3.0, 1.0),
}


@pytest.mark.parametrize(
    ("teeth", "mate", "internal", "pitches", "shift"), REACHABLE.values(), ids=REACHABLE.keys()
)
def test_the_points_probed_are_every_point_that_can_reach_the_mate(
    teeth: int, mate: int, internal: bool, pitches: float, shift: float
) -> None:
    """Only segments whose bounding disc can hold a reachable point are probed: the points
    kept are those of the whole outline's probes that can come within reach over the motion."""
    from gearsvg.assembly.involute_mesh import _as_drawn_by_default, _mate_turn, _Mesh
    from gearsvg.assembly.meshing import outline_points

    pair = _as_drawn_by_default(
        make_pair(GearSpec(module_mm=2, teeth=teeth), mate, 0.08, "center", {"internal": internal})
    )
    turn, shift_mm = pitches * 2 * math.pi / teeth, shift * 2
    mesh = _Mesh(pair, turn, shift_mm)
    (pcx, pcy), (mcx, mcy) = mesh.pin_c, mesh.mate_c
    lo2, hi2 = sorted((pair.mate.tip_radius_mm, pair.mate.root_radius_mm))
    # Each point's own test, as _Mesh writes it (its radius, its distance from the other centre).
    pins = [
        q
        for q in outline_points(mesh.pin_contour)
        if lo2 - (math.hypot(*q) * turn + shift_mm)
        <= math.hypot((q.x + pcx) - mcx, (q.y + pcy) - mcy)
        <= hi2 + (math.hypot(*q) * turn + shift_mm)
    ]
    c0, s0 = math.cos(_mate_turn(pair, 0.0)), math.sin(_mate_turn(pair, 0.0))
    mates = [
        q
        for q in outline_points(mesh.mate_contour)
        if math.hypot(((q.x * c0 - q.y * s0) + mcx) - pcx, ((q.x * s0 + q.y * c0) + mcy) - pcy)
        <= pair.pinion.tip_radius_mm + math.hypot(*q) * (turn * pair.ratio) + shift_mm
    ]
    assert 0 < len(mesh.pin_points) == len(pins) and 0 < len(mesh.mate_points) == len(mates)
    # The same points, to the bit, in the same order (every probe's spans too).
    assert [(tuple(q), q.around) for q in mesh.pin_points] == [(tuple(q), q.around) for q in pins]
    assert [(tuple(q), q.around) for q in mesh.mate_points] == [(tuple(q), q.around) for q in mates]


@pytest.mark.parametrize(
    ("teeth", "mate", "internal"),
    [(24, 52, False), (6, 40, False), (22, 42, True)],
    ids=["24-52", "6-40-undercut", "ring-22-42"],
)
@pytest.mark.slow(4)
def test_skipping_points_by_their_depth_bound_changes_nothing(
    teeth: int, mate: int, internal: bool, monkeypatch: pytest.MonkeyPatch
) -> None:
    """mesh_report's sweep skips a point whose radius alone shows it cannot be deeper than the
    worst found so far (OutlineIndex.depth_bound), or the radii of the chords about its angle
    (OutlineIndex.window_bound); looking every point up gives the same report, to the bit
    (measured afresh: the sweep and the drawn outlines are cached)."""
    from gearsvg.assembly import involute_mesh
    from gearsvg.assembly.involute_mesh import make_pair, mesh_report
    from gearsvg.assembly.meshing import OutlineIndex
    from gearsvg.parts.spec import GearSpec

    pair = make_pair(GearSpec(module_mm=2, teeth=teeth), mate, 0.08, "center", {"internal": internal})
    quick = mesh_report(pair)
    involute_mesh._turned.cache_clear()
    involute_mesh._drawn.cache_clear()
    monkeypatch.setattr(OutlineIndex, "depth_bound", lambda self, r, internal: math.inf)
    monkeypatch.setattr(OutlineIndex, "window_bound", lambda self, x, y, r, internal, worst: math.inf)
    assert mesh_report(pair) == quick


@pytest.mark.parametrize(
    ("pair", "cause", "text"),
    [
        (
            lambda: make_pair(GearSpec(module_mm=2, teeth=8, root="arc"), 40),
            "tip-interference",
            "tip interference: ",
        ),
        (lambda: pair_of(5, 30, 36, internal=True), "collision", "the drawn outlines collide by up to"),
        (
            lambda: pair_of(1, 24, 36, a=14.5, internal=True),
            "involute-interference",
            "involute interference: ",
        ),
    ],
    ids=["tip", "tips-interfere", "involute"],
)
def test_the_collision_cause_is_the_warning_it_was_built_from(pair, cause: str, text: str) -> None:  # type: ignore[no-untyped-def]
    """The cause a refusal quotes is data (its code and words), chosen when the warning is made."""
    rep = mesh_report(pair())
    assert rep.collision_mm > 0.0
    assert rep.collision_cause is not None and rep.collision_cause.cause == cause
    assert rep.collision_cause.startswith(text) and ", and the drawn" not in rep.collision_cause
    assert any(w.cause == cause and w.startswith(rep.collision_cause) for w in rep.warnings)


def test_a_pair_that_clears_has_no_collision_cause() -> None:
    rep = mesh_report(pair_of(5, 24, 52))
    assert rep.collision_mm == 0.0 and rep.collision_cause is None
