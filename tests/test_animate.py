"""gearsvg.writers.animate: each part turns at its own rate about its own centre."""

from __future__ import annotations

import re

import pytest

from gearsvg.assembly.involute_mesh import make_pair
from gearsvg.assembly.pair import pair_motion
from gearsvg.parts.spec import GearSpec
from gearsvg.writers.animate import to_animated_svg
from gearsvg.writers.svg import SvgOptions


@pytest.mark.parametrize("rpm", [6.0, 20.0], ids=["6rpm", "20rpm"])
def test_a_pair_turns_at_the_exact_ratio(rpm: float) -> None:
    pair = make_pair(GearSpec(module_mm=5, teeth=24), 52, 0.2, "center")
    svg = to_animated_svg(pair_motion(pair, rpm), SvgOptions()).decode()
    durations = [float(d) for d in re.findall(r'dur="([0-9.]+)s"', svg)]
    assert sorted(durations) == pytest.approx(sorted([60 / rpm, 60 / rpm * 52 / 24]), rel=1e-4)
    assert svg.count("<animateTransform") == 2
