"""The involute's pair through the tooth-system contract (gearsvg.profiles.involute_pair and
the involute system's ``pair`` and ``contact_ratio``): the centre distance and the contact
ratio against the textbook formulas, computed here."""

from __future__ import annotations

import math

import pytest

from gearsvg.assembly.involute_mesh import make_pair, mesh_report
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles import registry
from gearsvg.profiles.involute_spec import InvoluteSpec
from gearsvg.profiles.system import Mesh

INVOLUTE = registry.get("involute")


def inv(a: float) -> float:
    return math.tan(a) - a


def inv_inverse(value: float) -> float:
    """α with inv α = value, by bisection (independent of the library's Newton)."""
    lo, hi = 0.0, 1.5
    for _ in range(200):
        mid = (lo + hi) / 2.0
        lo, hi = (mid, hi) if inv(mid) < value else (lo, mid)
    return (lo + hi) / 2.0


@pytest.mark.parametrize(
    ("m", "z1", "z2", "angle", "x1", "x2"),
    [
        (2.0, 12, 30, 20.0, 0.0, 0.0),
        (3.0, 17, 40, 25.0, 0.0, 0.0),
        (2.0, 12, 30, 20.0, 0.4, 0.2),
        (1.5, 10, 23, 20.0, 0.5, -0.1),
    ],
    ids=["standard-20", "standard-25", "shifted", "shifted-negative-mate"],
)
def test_the_involute_pair_has_the_textbook_centre_distance(
    m: float, z1: int, z2: int, angle: float, x1: float, x2: float
) -> None:
    """No backlash: inv α' = inv α + 2·tan α·(x1 + x2)/(z1 + z2), a' = m(z1 + z2)/2 · cos α / cos α'."""
    mesh = INVOLUTE.pair(
        module_mm=m,
        teeth=z1,
        mate_teeth=z2,
        backlash_mm=0.0,
        pressure_angle_deg=angle,
        shift=x1,
        mate_shift=x2,
    )
    alpha = math.radians(angle)
    alpha_w = inv_inverse(inv(alpha) + 2.0 * math.tan(alpha) * (x1 + x2) / (z1 + z2))
    a = m * (z1 + z2) / 2.0 * math.cos(alpha) / math.cos(alpha_w)
    assert mesh.center_distance_mm == pytest.approx(a, rel=1e-12)
    assert mesh.working_pressure_angle == pytest.approx(alpha_w, rel=1e-12)
    assert (mesh.driver.teeth, mesh.driven.teeth) == (z1, z2)
    assert mesh.driven.shift == x2 and mesh.driver.shift == x1
    assert mesh.names == ("pinion", "mate")


@pytest.mark.parametrize(
    ("internal", "expect"),
    [(False, lambda m, z1, z2: m * (z1 + z2) / 2), (True, lambda m, z1, z2: m * (z2 - z1) / 2)],
    ids=["external", "ring"],
)
def test_backlash_by_thinner_teeth_keeps_the_standard_distance(internal: bool, expect: object) -> None:
    mesh = INVOLUTE.pair(
        module_mm=5.0, teeth=22, mate_teeth=42, backlash_mm=0.2, backlash_by="teeth", internal=internal
    )
    assert callable(expect)
    assert mesh.center_distance_mm == pytest.approx(expect(5.0, 22, 42), rel=1e-12)
    assert mesh.backlash_by == "teeth" and mesh.backlash_mm == 0.2
    assert mesh.driven.internal is internal
    # Each gear is jt/2 thinner.
    assert mesh.driver.tooth_thickness_mm == pytest.approx(5.0 * math.pi / 2 - 0.1, rel=1e-12)


def test_backlash_by_the_centres_moves_them_apart_to_first_order() -> None:
    """a' − a ≈ jt/(2·tan α) for a small jt."""
    jt = 0.01
    mesh = INVOLUTE.pair(module_mm=2.0, teeth=20, mate_teeth=40, backlash_mm=jt)
    assert mesh.backlash_by == "center"
    assert mesh.center_distance_mm - 60.0 == pytest.approx(jt / (2.0 * math.tan(math.radians(20))), rel=1e-3)


def test_a_centre_distance_chooses_the_shifts() -> None:
    mesh = INVOLUTE.pair(module_mm=2.0, teeth=10, mate_teeth=30, backlash_mm=0.08, center_distance_mm=41.0)
    assert mesh.center_distance_mm == pytest.approx(41.0, rel=1e-12)
    assert mesh.driver.shift > 0.0


def test_the_pair_is_the_one_the_assembly_builds() -> None:
    """The contract's pair and gearsvg.assembly's make_pair are one design."""
    mesh = INVOLUTE.pair(module_mm=2.0, teeth=12, mate_teeth=30, backlash_mm=0.08, shift=0.4, mate_shift=0.2)
    pr = make_pair(GearSpec(module_mm=2, teeth=12, shift=0.4), 30, 0.08, "center", {"shift": 0.2})
    assert pr.mesh == mesh


def ring_or_external_ratio(m: float, z1: int, z2: int, angle: float, internal: bool) -> float:
    """ε = (√(ra1² − rb1²) ± √(ra2² − rb2²) ∓ a·sin α)/(π·m·cos α), standard proportions
    (external: ha = 1; a ring's inner tip r2 − 0.6·m), no shift, no backlash."""
    alpha = math.radians(angle)
    r1, r2 = m * z1 / 2, m * z2 / 2
    rb1, rb2 = r1 * math.cos(alpha), r2 * math.cos(alpha)
    pb = math.pi * m * math.cos(alpha)
    g1 = math.sqrt((r1 + m) ** 2 - rb1**2)
    if internal:
        a = r2 - r1
        return (g1 - math.sqrt((r2 - 0.6 * m) ** 2 - rb2**2) + a * math.sin(alpha)) / pb
    a = r1 + r2
    return (g1 + math.sqrt((r2 + m) ** 2 - rb2**2) - a * math.sin(alpha)) / pb


@pytest.mark.parametrize(
    ("m", "z1", "z2", "angle", "internal"),
    [
        (5.0, 24, 52, 20.0, False),
        (3.0, 30, 45, 25.0, False),
        (2.0, 40, 40, 20.0, False),
        (5.0, 22, 42, 20.0, True),
    ],
    ids=["24-52", "30-45-at-25", "equal", "ring-22-42"],
)
def test_the_involute_contact_ratio_is_the_textbook_one(
    m: float, z1: int, z2: int, angle: float, internal: bool
) -> None:
    mesh = INVOLUTE.pair(
        module_mm=m,
        teeth=z1,
        mate_teeth=z2,
        backlash_mm=0.0,
        backlash_by="teeth",
        pressure_angle_deg=angle,
        internal=internal,
    )
    expect = ring_or_external_ratio(m, z1, z2, angle, internal)
    assert INVOLUTE.contact_ratio(mesh) == pytest.approx(expect, rel=1e-12)


def test_the_contract_ratio_is_the_one_the_report_gives() -> None:
    pr = make_pair(GearSpec(module_mm=2, teeth=10, root="arc"), 25, 0.08)
    assert INVOLUTE.contact_ratio(pr.mesh) == mesh_report(pr).contact_ratio


def test_teeth_that_never_meet_are_refused() -> None:
    """Far apart (the centre distance of the pair plus a module), no contact is left."""
    mesh = INVOLUTE.pair(module_mm=2.0, teeth=20, mate_teeth=40, backlash_mm=0.0)
    apart = Mesh(*mesh[:4], mesh.center_distance_mm + 4.0, mesh.backlash_by, math.radians(30))
    with pytest.raises(ValueError, match=r"the gears do not mesh"):
        INVOLUTE.contact_ratio(apart)


def test_the_pinion_of_a_pair_is_an_involute_spec() -> None:
    mesh = INVOLUTE.pair(module_mm=2.0, teeth=12, mate_teeth=30, shift="auto", mate_shift="auto")
    assert isinstance(mesh.driver, InvoluteSpec) and isinstance(mesh.driven, InvoluteSpec)
    assert mesh.driver.shift > 0.0 and mesh.driven.shift == 0.0
