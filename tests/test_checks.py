"""gearsvg.parts.checks: each warning about one gear, with three cases that warn and one that
must not, and the undercut rule checked against the rack's own envelope."""

from __future__ import annotations

import math

import pytest

from gearsvg.parts.checks import gear_warnings
from gearsvg.parts.hub import HubSpec, Keyway
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.rackcut import least_undercut_free_shift, rack_for

A20 = math.radians(20.0)


def kinds(spec: GearSpec) -> str:
    return "\n".join(gear_warnings(spec))


# --------------------------------------------------------------------------- undercut


@pytest.mark.parametrize(
    ("teeth", "shift"),
    [(30, -0.5), (40, -0.5), (60, -0.8), (20, 0.0)],
    ids=["z30-x-0.5", "z40-x-0.5", "z60-x-0.8", "z20-x0"],
)
def test_negative_shift_above_the_limit_is_not_undercut(teeth: int, shift: float) -> None:
    assert "undercut" not in kinds(GearSpec(module_mm=2, teeth=teeth, shift=shift))


@pytest.mark.parametrize(
    ("teeth", "shift", "least"),
    [(20, -0.2, "-0.1698"), (8, 0.0, "0.5321"), (30, -0.8, "-0.7547")],
    ids=["z20-x-0.2", "z8-x0", "z30-x-0.8"],
)
def test_undercut_names_the_real_least_shift(teeth: int, shift: float, least: str) -> None:
    text = kinds(GearSpec(module_mm=2, teeth=teeth, shift=shift))
    assert f"needs a shift of at least {least} for a rack" in text, text


@pytest.mark.parametrize("teeth", [8, 12, 17, 20, 30, 40, 60, 100], ids=lambda z: f"z{z}")
@pytest.mark.parametrize("side", [-1.0, 1.0], ids=["below", "above"])
def test_the_rule_agrees_with_the_rack_envelope(teeth: int, side: float) -> None:
    """Just below x_min the rack's straight flank cuts past the interference point (the
    envelope's own test, Rack.undercuts); just above, it does not."""
    spec = GearSpec(module_mm=1, teeth=teeth)
    x_min = least_undercut_free_shift(teeth, A20, spec.involute.ha, spec.involute.hf, spec.involute.rack_tip)
    x = x_min + side * 1e-3
    rack = rack_for(1.0, teeth, A20, x, 0.0, spec.involute.hf, spec.involute.rack_tip)
    assert rack.undercuts is (side < 0)


# --------------------------------------------------------------------------- tip land


@pytest.mark.parametrize(
    ("spec", "land"),
    [
        (GearSpec(module_mm=1, teeth=3, pressure_angle_deg=25), "0.0306"),
        (GearSpec(module_mm=1, teeth=12, shift=0.8), "0.0196"),
        (GearSpec(module_mm=2, teeth=20, shift=1.0), "0.328"),
    ],
    ids=["z3-25deg", "z12-x0.8", "z20-x1.0"],
)
def test_pointed_teeth_warn(spec: GearSpec, land: str | None) -> None:
    text = kinds(spec)
    assert "pointed teeth" in text, text
    if land is not None:
        assert f"tip land is {land} mm, under 0.2·m" in text


def test_a_standard_gear_has_a_tip_land() -> None:
    assert "pointed" not in kinds(GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25))


# --------------------------------------------------------------------------- involute start


@pytest.mark.parametrize(
    "spec",
    [
        GearSpec(module_mm=1, teeth=3),
        GearSpec(module_mm=2, teeth=4),
        GearSpec(module_mm=1, teeth=3, pressure_angle_deg=14.5),
    ],
    ids=["z3", "z4", "z3-14.5deg"],
)
def test_involute_starting_above_the_pitch_circle_warns(spec: GearSpec) -> None:
    assert "above its pitch circle" in kinds(spec)


def test_involute_starting_below_the_pitch_circle_does_not_warn() -> None:
    assert "above its pitch circle" not in kinds(GearSpec(module_mm=1, teeth=12))


# --------------------------------------------------------------------------- ring tips


@pytest.mark.parametrize("teeth", [12, 16, 19], ids=lambda z: f"ring-z{z}")
def test_ring_tips_inside_the_base_circle_warn(teeth: int) -> None:
    """A ring's tip radius r − 0.6·m is below r·cos 20° while z < 0.6·2/(1 − cos 20°) ≈ 19.9."""
    assert "inside its base circle" in kinds(GearSpec(module_mm=1, teeth=teeth, internal=True))


def test_ring_tips_outside_the_base_circle_do_not_warn() -> None:
    assert "inside its base circle" not in kinds(GearSpec(module_mm=1, teeth=20, internal=True))


# --------------------------------------------------------------------------- webs


@pytest.mark.parametrize(
    ("spec", "where"),
    [
        (GearSpec(module_mm=1, teeth=20, bore_mm=17.4), "0.05 mm of material between the bore and the root"),
        (
            GearSpec(
                module_mm=1,
                teeth=40,
                bore_mm=10,
                hub=HubSpec(holes=4, hole_diameter_mm=4, hole_circle_mm=14.1),
            ),
            "0.05 mm of material between the holes and the bore",
        ),
        (
            GearSpec(module_mm=1, teeth=20, bore_mm=10, hub=HubSpec(keyway=Keyway(3.0, 17.5 / 2 - 5 - 0.05))),
            "0.05 mm of material between the keyway's floor and the root",
        ),
        (
            GearSpec(module_mm=1, teeth=40, hub=HubSpec(holes=6, hole_diameter_mm=5, hole_circle_mm=10.1)),
            "between neighbouring holes",
        ),
    ],
    ids=["bore-root", "holes-bore", "keyway-root", "hole-hole"],
)
def test_thin_webs_warn(spec: GearSpec, where: str) -> None:
    text = kinds(spec)
    assert where in text, text


def test_a_sound_hub_does_not_warn() -> None:
    hub = HubSpec(holes=4, hole_diameter_mm=4, hole_circle_mm=40)
    assert "thin web" not in kinds(GearSpec(module_mm=2, teeth=40, bore_mm=10, hub=hub))


# --------------------------------------------------------------------------- causes


@pytest.mark.parametrize(
    ("spec", "cause"),
    [
        (GearSpec(module_mm=2, teeth=8), "undercut"),
        (GearSpec(module_mm=1, teeth=12, shift=0.8), "pointed-teeth"),
        (GearSpec(module_mm=1, teeth=20, bore_mm=17.4), "web"),
        (GearSpec(module_mm=1, teeth=12, internal=True), "ring-tips"),
    ],
    ids=["undercut", "pointed", "web", "ring-tips"],
)
def test_each_warning_carries_its_cause(spec: GearSpec, cause: str) -> None:
    """What a warning is about is data beside its text, not to be found by reading it."""
    assert cause in [w.cause for w in gear_warnings(spec)], gear_warnings(spec)
