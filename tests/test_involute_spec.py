"""gearsvg.profiles.involute_spec: profile shift moves the teeth as the textbook says (tests/oracle.py)."""

from __future__ import annotations

import math

import pytest

from gearsvg.parts.gear import toothed_contour
from gearsvg.parts.spec import GearSpec
from tests.oracle import (
    Piece,
    pieces_of,
    radius_crossing,
)

ALPHA20 = math.radians(20)


def pitch_thickness(pieces: list[Piece], rp: float) -> float:
    """Arc length, on the pitch circle, of the tooth that straddles the +x axis: between the
    last flank crossing below 2π and the first above 0, where the drawn cubics cross r_p."""
    crossings = sorted(
        math.atan2(q[1], q[0]) % (2 * math.pi)
        for p in pieces
        if p.kind == "cubic"
        for q in [radius_crossing(p, rp)]
        if q is not None and abs(math.hypot(*q) - rp) < 1e-9
    )
    return (crossings[0] + 2 * math.pi - crossings[-1]) * rp


@pytest.mark.parametrize(
    ("z", "x"),
    [pytest.param(20, 0.5, id="z20"), pytest.param(12, 0.4, id="z12"), pytest.param(40, -0.3, id="z40-neg")],
)
def test_shifted_thickness_and_radii(z: int, x: float) -> None:
    """On the drawn curves: s = m(π/2 + 2x·tan φ) at the pitch circle; tip and root move by x·m."""
    m = 1.0
    spec = GearSpec(module_mm=m, teeth=z, shift=x)
    pieces = pieces_of(toothed_contour(spec))
    rp = m * z / 2
    tooth = pitch_thickness(pieces, rp)
    # The flank's own error (≤ 0.03 µm per mm) moves each crossing by at most that / cos φ.
    assert tooth == pytest.approx(
        m * (math.pi / 2 + 2 * x * math.tan(ALPHA20)), abs=2 * 0.03e-3 * m / math.cos(ALPHA20)
    )
    radii = [math.hypot(*q) for p in pieces for q in p.samples(4)]
    assert max(radii) == pytest.approx(rp + (1 + x) * m, abs=1e-9)
    assert min(radii) == pytest.approx(rp - (1.25 - x) * m, abs=1e-9)


@pytest.mark.parametrize(
    ("z", "x"),
    [pytest.param(20, 0.5, id="z20"), pytest.param(12, 0.4, id="z12"), pytest.param(40, -0.3, id="z40-neg")],
)
def test_shifted_thickness_within_0_01_um_at_a_tolerance(z: int, x: float) -> None:
    """The thickness within 0.01 µm: --tolerance 0.004 µm gets it everywhere."""
    m, t = 1.0, 4e-6
    spec = GearSpec(module_mm=m, teeth=z, shift=x, tolerance_mm=t)
    pieces = pieces_of(toothed_contour(spec))
    rp = m * z / 2
    tooth = pitch_thickness(pieces, rp)
    want = m * (math.pi / 2 + 2 * x * math.tan(ALPHA20))
    # Each flank is within t along its normal, so each crossing within t/cos φ along the circle.
    assert abs(tooth - want) <= 2 * t / math.cos(ALPHA20) <= 0.01e-3


def test_ring_shift() -> None:
    """A ring's shift widens its spaces like an external tooth's: e = m(π/2 + 2x·tan φ)."""
    spec = GearSpec(module_mm=2, teeth=60, internal=True, shift=0.3)
    assert spec.involute.space_width_mm == pytest.approx(2 * (math.pi / 2 + 0.6 * math.tan(ALPHA20)))
    assert spec.tip_radius_mm == pytest.approx(60 - (0.6 - 0.3) * 2)
    assert spec.root_radius_mm == pytest.approx(60 + (1.25 + 0.3) * 2)
