"""gearsvg.assembly.pair and mesh: shifted pairs at their working centre distance, proved by rotation."""

from __future__ import annotations

import math

import pytest

from gearsvg.assembly.involute_mesh import make_pair, shifts_for_distance
from gearsvg.parts.spec import GearSpec
from tests.meshcheck import rotate
from tests.oracle import (
    inv,
)

ALPHA20 = math.radians(20)


def test_working_pressure_angle_of_a_shifted_pair() -> None:
    """inv α_w = inv α + 2·tan α·(x1 + x2)/(z1 + z2) (teeth thinned for the backlash)."""
    pr = make_pair(GearSpec(module_mm=2, teeth=12, shift=0.4), 30, 0.08, "teeth", {"shift": 0.2})
    expect = inv(ALPHA20) + 2 * math.tan(ALPHA20) * 0.6 / 42
    assert inv(pr.working_pressure_angle) == pytest.approx(expect, rel=1e-12)
    assert pr.center_distance_mm == pytest.approx(
        42 * math.cos(ALPHA20) / math.cos(pr.working_pressure_angle)
    )
    play = rotate(pr)
    assert not any(play.overlap_at_steps)
    assert all(b == pytest.approx(0.08, rel=0.02) for b in play.backlash) and play.spread < 1e-3


@pytest.mark.parametrize(
    ("z1", "z2", "distance", "internal"),
    [pytest.param(12, 30, 43.0, False, id="external"), pytest.param(14, 40, 27.5, True, id="ring")],
)
def test_centre_distance_solves_the_shifts(z1: int, z2: int, distance: float, internal: bool) -> None:
    pin = GearSpec(module_mm=2, teeth=z1)
    x1, x2 = shifts_for_distance(pin, z2, distance, 0.08, "center", internal)
    # The README's split: the pinion's undercut-free shift first (x = 1 − z·sin²φ/2), an
    # external mate's own next, the rest shared equally; a ring takes the rest.
    x1_min = max(0.0, 1 - z1 * math.sin(ALPHA20) ** 2 / 2)
    if internal:
        assert x1 == pytest.approx(x1_min, abs=1e-12)
    else:
        x2_min = max(0.0, 1 - z2 * math.sin(ALPHA20) ** 2 / 2)
        assert x1 - x1_min == pytest.approx(x2 - x2_min, abs=1e-12)
    pr = make_pair(
        GearSpec(module_mm=2, teeth=z1, shift=x1), z2, 0.08, "center", {"shift": x2, "internal": internal}
    )
    assert pr.center_distance_mm == pytest.approx(distance, abs=1e-9)
    play = rotate(pr)
    assert not any(play.overlap_at_steps)
    assert all(b == pytest.approx(0.08, rel=0.02) for b in play.backlash) and play.spread < 1e-3
