"""gearsvg.profiles.period: every tooth system hands on a period that the pattern code closes.

One pitch of segments, each ending where the next starts (the same floats), the last ending
where the first starts turned by the pitch: for the involute, the cycloidal wheel and pinion,
the lantern wheel and the cycloidal-drive disc alike, with and without a kerf offset.
"""

from __future__ import annotations

import itertools
import math

import pytest

from gearsvg.geometry import Contour
from gearsvg.geometry.vectors import rotation
from gearsvg.profiles.cycloid import CycloidalSpec, cycloid_period
from gearsvg.profiles.disc import DiscSpec, disc_period
from gearsvg.profiles.involute_spec import InvoluteSpec
from gearsvg.profiles.involute_tooth import tooth_period
from gearsvg.profiles.lantern import LanternSpec, lantern_wheel_period

PERIODS = [
    pytest.param(
        lambda d: tooth_period(InvoluteSpec(module_mm=3, teeth=17, pressure_angle_deg=25), d),
        17,
        id="involute",
    ),
    pytest.param(
        lambda d: cycloid_period(CycloidalSpec(module_mm=0.8, teeth=60, mate_teeth=8), d),
        60,
        id="cycloid-wheel",
    ),
    pytest.param(
        lambda d: cycloid_period(CycloidalSpec(module_mm=0.8, teeth=8, mate_teeth=60, role="pinion"), d),
        8,
        id="cycloid-pinion",
    ),
    pytest.param(
        lambda d: lantern_wheel_period(LanternSpec(module_mm=2, teeth=30, pins=8), d), 30, id="lantern-wheel"
    ),
    pytest.param(lambda d: disc_period(DiscSpec(11, 5.0, 60.0, 1.5), d), 10, id="drive-disc"),
]


@pytest.mark.parametrize("offset", [0.0, 0.05], ids=["no-kerf", "kerf-0.1"])
@pytest.mark.parametrize(("make", "copies"), PERIODS)
def test_every_period_chains_and_closes(make, copies: int, offset: float) -> None:  # type: ignore[no-untyped-def]
    period = make(offset)
    segs = period.segments
    assert period.pitch_angle == pytest.approx(2 * math.pi / copies, rel=1e-15)
    assert all(a.end == b.start for a, b in itertools.pairwise(segs))
    turned = rotation(period.pitch_angle)(segs[0].start)
    assert (segs[-1].end - turned).norm() < 1e-9
    contour = Contour.patterned(segs, copies, period.pitch_angle)
    assert len(contour.segments) == copies * len(segs)
