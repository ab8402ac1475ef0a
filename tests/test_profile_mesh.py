"""Proof by rotation for cycloidal and lantern pairs, as tests/test_involute_mesh.py does for involutes.

The drawn outlines (shapely polygons, tests/meshcheck.py) are set as ``pair`` draws them; the
driving wheel turns through a whole pitch and the driven gear follows at the exact ratio.  At
each step the outlines must not overlap, and the driven gear's free turn either way (times its
pitch radius) is the backlash.  For a lantern the driven body is its pins (the circles of the
disc's holes), which is what meshes.
"""

from __future__ import annotations

import math

import pytest
from shapely.geometry import Polygon
from shapely.ops import unary_union

from gearsvg.assembly.pair import build_profile_pair, pair_report
from gearsvg.parts.gear import gear_part
from tests.conftest import run
from tests.meshcheck import Gear, as_gear, contour_points, free_play


def driven_gear(spec) -> Gear:  # type: ignore[no-untyped-def]
    """The driven gear's meshing body: its outline, or a lantern's pins."""
    if spec.profile == "lantern":
        holes = gear_part(spec).contours[:-1]
        pins = unary_union([Polygon(contour_points(h)) for h in holes])
        return Gear(pins, spec.teeth, spec.pitch_radius_mm, False)
    return as_gear(spec)


def play(pair, steps: int = 24):  # type: ignore[no-untyped-def]
    wheel, mate = as_gear(pair.pinion), driven_gear(pair.mate)
    phase = math.pi - math.pi / pair.mate.teeth
    return free_play(wheel, mate, (0.0, 0.0), (pair.center_distance_mm, 0.0), phase, steps)


PAIRS = {
    "clock-60-8": ("cycloidal", 0.8, 60, 8, {}),
    "cycloid-96-12": ("cycloidal", 0.8, 96, 12, {}),
    "lantern-40-8": ("lantern", 1.0, 40, 8, {}),
    # The standard's ogive in place of the exact epicycloid (--addendum-form ogive).
    "clock-60-8-ogive": ("cycloidal", 0.8, 60, 8, {"addendum_form": "ogive"}),
}


@pytest.mark.parametrize("name", list(PAIRS))
def test_pair_turns_through_a_pitch_without_overlap(name: str) -> None:
    profile, m, z1, z2, kw = PAIRS[name]
    pair = build_profile_pair(profile, m, z1, z2, **kw)
    p = play(pair)
    print(name, "backlash min", min(p.backlash), "max", max(p.backlash))
    if profile == "cycloidal":
        assert not any(p.overlap_at_steps)
        # The standard's backlash on the pitch circle, pi·m − s_wheel − s_pinion: the least
        # free play through the cycle is close to it (at the pitch point) and never below it
        # by more than the drawing's tolerance.
        assert min(p.backlash) > 0.0
        assert min(p.backlash) <= pair.backlash_mm * 1.05
    else:
        # Both flanks of a space are the conjugate ones turned jt/(2R) apart about the wheel's
        # centre (the default jt = 0.04·m), so the free play is jt at every step, within the
        # fit's tolerance (0.05 µm per mm of module, both flanks).
        tol = 5e-5 * m
        assert pair.backlash_mm == pytest.approx(0.04 * m)
        assert min(p.backlash) > pair.backlash_mm - 2.0 * tol
        assert max(p.backlash) < pair.backlash_mm + 2.0 * tol
    rep = pair_report(pair)
    assert rep.collides_at_rest_mm == 0.0
    assert not any("collide" in w for w in rep.warnings)


def test_pinion_driving_warns(tmp_path) -> None:  # type: ignore[no-untyped-def]
    r = run(
        "pair",
        "--profile",
        "cycloidal",
        "-m",
        "0.8",
        "-z",
        "8",
        "--mate",
        "60",
        "-o",
        str(tmp_path / "x.svg"),
    )
    assert r.code == 0, r.err
    assert "pinion drives" in r.err


@pytest.mark.parametrize(
    ("args", "flag"),
    [
        (["gear", "--profile", "cycloidal", "-m", "1", "-z", "60"], "--mate"),
        (
            ["gear", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8", "-a", "25"],
            "--pressure-angle",
        ),
        (["gear", "-m", "1", "-z", "60", "--pin-diameter", "1"], "--pin-diameter"),
        (
            ["pair", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8", "--plates", "2"],
            "--plates",
        ),
        (["gear", "-m", "1", "-z", "60", "--mate", "8"], "--mate"),
    ],
)
def test_bad_profile_options_are_usage_errors(tmp_path, args: list[str], flag: str) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "x.svg"
    r = run(*args, "-o", str(out))
    assert r.code == 2, r.err
    assert flag in r.err and len(r.err.strip().splitlines()[-1]) > 0
    assert not out.exists()


#: Arc-seconds in a radian.
ARCSEC = 180 * 3600 / math.pi


@pytest.mark.parametrize("name", list(PAIRS))
def test_transmission_error_through_a_pitch(name: str) -> None:
    """The driver turns through a whole pitch in 120 steps; at each the driven gear is turned
    back against the exact ratio until it touches on the driving side (bisection, as free_play
    does).  The transmission error is that driven angle less the exact ratio's, here as its
    spread through the pitch (its mean is the driving side's share of the backlash): on the
    driven pitch circle in µm, and in arc-seconds of the driven gear.

    While the wheel's exact epicycloid (or the lantern flank, the pins' exact envelope) drives,
    the pair is conjugate and the error is the fit's (±0.05 µm per mm of module, both flanks,
    and the polygons' sampling): under 0.5 µm (measured 0.08 µm for 96/12, 0.11 µm for the
    lantern).  60/8 has a contact ratio of 0.81: for a fifth of each pitch the wheel's radial
    flank drives the pinion's ogival tip in approach, which is not conjugate, near the pitch
    point: measured 0.90 µm, bound 2 µm (0.5 µm fails it).  The ogive is not conjugate to the
    pinion's radial flank anywhere: measured −7.9 to +13.9 µm (−509″ to +895″), 24 times the
    exact wheel's, held between 10 and 30 µm.
    """
    profile, m, z1, z2, kw = PAIRS[name]
    pair = build_profile_pair(profile, m, z1, z2, **kw)
    p = play(pair, steps=120)
    r2 = pair.mate.pitch_radius_mm
    te = [-drive for drive, _ in p.sides]
    mean = sum(te) / len(te)
    lo, hi = (min(te) - mean) * r2 * 1000, (max(te) - mean) * r2 * 1000
    print(
        f"{name}: transmission error {lo:+.3f} to {hi:+.3f} µm on the pitch circle, "
        f"{(min(te) - mean) * ARCSEC:+.2f} to {(max(te) - mean) * ARCSEC:+.2f} arcsec; "
        f"driving-side share of the backlash {-mean * r2:.4f} mm"
    )
    spread = (max(te) - min(te)) * r2
    if name == "clock-60-8-ogive":
        assert 10e-3 < spread < 30e-3
        return
    bound = 2e-3 if name == "clock-60-8" else 0.5e-3
    assert spread < bound


@pytest.mark.parametrize("name", list(PAIRS))
def test_the_points_probed_are_every_point_that_can_reach_the_mate(name: str) -> None:
    """Each body probes only the segments whose bounding disc can hold a point that comes
    within reach: its points are those of the whole outlines' probes that do, to the bit, in
    the same order (with the spans about each)."""
    from gearsvg.assembly import profile_mesh
    from gearsvg.assembly.meshing import outline_points
    from gearsvg.parts.gear import toothed_contour
    from gearsvg.profiles.registry import profile_holes

    profile, m, z, mate, kw = PAIRS[name]
    pair = build_profile_pair(profile, m, z, mate, **kw)
    meshed = profile_mesh._Pair(pair)
    # The driver's centre in the driven gear's frame, as drawn (turned by its turn at rest).
    a, u0 = pair.center_distance_mm, meshed.mate_turn(0.0)
    driver_c = (-a * math.cos(u0), a * math.sin(u0))
    for spec, body, near, mate_tip, teeth in (
        (pair.pinion, meshed.driver, tuple(meshed.mate_c), pair.mate.tip_radius_mm, pair.pinion.teeth),
        (pair.mate, meshed.driven, driver_c, pair.pinion.tip_radius_mm, pair.mate.teeth),
    ):
        reach, turn = mate_tip + 2.0 * pair.pinion.module_mm, 2.0 * math.pi / teeth
        contours = profile_holes(spec.tooth) or (toothed_contour(spec),)
        every = [
            q
            for c in contours
            for q in outline_points(c, 16)
            if math.hypot(q[0] - near[0], q[1] - near[1]) <= reach + math.hypot(q[0], q[1]) * turn
        ]
        assert 0 < len(body.points) == len(every)
        assert [(tuple(q), q.around) for q in body.points] == [(tuple(q), q.around) for q in every]


@pytest.mark.parametrize("name", list(PAIRS))
@pytest.mark.slow(8)
def test_the_sweep_looks_at_every_point_that_can_reach_the_mate(
    name: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The sweep keeps only the points that can come near the other gear as they turn, and skips
    those whose depth bound (or window bound) cannot raise the worst: the same answer, to the
    bit, as looking at every point of both outlines, all of them looked up.  (The driven gear's
    points were once chosen near the driver's centre as if the driven gear were not turned as
    it is drawn, on its far side: the 60/8 pinion's roots were never looked at, and the least
    gap read 0.318 mm where it is 0.270 mm.)"""
    from gearsvg.assembly import profile_mesh
    from gearsvg.assembly.meshing import OutlineIndex

    profile, m, z, mate, kw = PAIRS[name]
    pair = build_profile_pair(profile, m, z, mate, **kw)
    quick = profile_mesh.rotation_overlap(pair)
    whole = profile_mesh._Body.__init__

    def every_point(self, spec, near, reach, turn):  # type: ignore[no-untyped-def]
        whole(self, spec, near, math.inf, turn)

    monkeypatch.setattr(profile_mesh._Body, "__init__", every_point)
    # No point skipped by its depth bound either, in an outline or in pins.
    monkeypatch.setattr(OutlineIndex, "depth_bound", lambda self, r, internal: math.inf)
    monkeypatch.setattr(OutlineIndex, "window_bound", lambda self, x, y, r, internal, worst: math.inf)
    monkeypatch.setattr(profile_mesh._Pins, "depth_bound", lambda self, r, internal: math.inf)
    profile_mesh.rotation_overlap.cache_clear()  # measured afresh: the sweep is cached
    assert profile_mesh.rotation_overlap(pair) == quick
