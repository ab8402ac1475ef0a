"""gearsvg.assembly.rack_pair: a pinion and its rack in mesh, turned by rotation (tests/meshcheck.py)."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from click.testing import CliRunner

from gearsvg.assembly import rack_pair
from gearsvg.assembly.involute_mesh import make_pair, mesh_report
from gearsvg.assembly.meshing import OutlineIndex
from gearsvg.assembly.rack_pair import make_rack_pair, rack_pair_parts, rack_report
from gearsvg.cli import cli
from gearsvg.parts.spec import GearSpec
from tests.conftest import run
from tests.meshcheck import rack_play, rotate

SMALL = [pytest.param(z, id=f"z{z}") for z in (6, 7, 8, 9, 10, 11, 12)]


@pytest.mark.parametrize("z", SMALL)
def test_generated_pinion_turns_freely_with_a_wheel_and_a_rack(z: int) -> None:
    pin = GearSpec(module_mm=2, teeth=z, root="generated")
    # Overlaps only (measure=False): the backlash's bisection would not change them.
    assert not any(rotate(make_pair(pin, 40, 0.08), measure=False).overlap_at_steps)
    assert not any(rack_play(make_rack_pair(pin, 12, 0.08), measure=False).overlap_at_steps)


@pytest.mark.parametrize("z", SMALL)
def test_arc_pinion_interferes_exactly_when_the_warning_says(z: int) -> None:
    """With the arc root, the rotation shows the interference the warning predicts, and only it."""
    pin = GearSpec(module_mm=2, teeth=z, root="arc")
    pair, rack = make_pair(pin, 40, 0.08), make_rack_pair(pin, 12, 0.08)
    for report, play in (
        (mesh_report(pair).warnings, lambda: rotate(pair, measure=False)),
        (rack_report(rack).warnings, lambda: rack_play(rack, measure=False)),
    ):
        predicted = any(w.startswith("tip interference") for w in report)
        assert predicted or any(w.startswith("contact off the involute") for w in report)
        try:
            overlaps = any(play().overlap_at_steps)
        except AssertionError:  # no free play to find: the outlines are locked together
            overlaps = True
        assert overlaps == predicted


@pytest.mark.parametrize("by", ["center", "teeth"])
def test_rack_pair_keeps_its_backlash(by: str) -> None:
    rk = make_rack_pair(GearSpec(module_mm=2, teeth=24), 12, 0.1, by)
    play = rack_play(rk)
    assert not any(play.overlap_at_steps)
    assert all(b == pytest.approx(0.1, rel=0.02) for b in play.backlash)
    assert play.spread < 1e-3


def test_pair_rack_cli() -> None:
    r = CliRunner().invoke(cli, ["pair", "-m", "2", "-z", "18", "--mate", "10", "--rack", "--format", "dxf"])
    assert r.exit_code == 0, r.stderr
    assert r.stdout_bytes.count(b"LWPOLYLINE") == 2
    _ = rack_pair_parts


def test_a_rack_pair_laid_out_touching_is_refused_by_the_layout_rule(tmp_path: Path) -> None:
    """No backlash: the pinion and rack touch as laid out, and the one layout rule
    (gearsvg.assembly.pair.touching_refusal) refuses them, in its own words for a rack."""
    r = run(
        "pair",
        "-m",
        "2",
        "-z",
        "12",
        "--mate",
        "10",
        "--rack",
        "--backlash",
        "0",
        "-o",
        "r.svg",
        cwd=tmp_path,
    )
    assert r.code == 1
    assert r.err.strip() == (
        "Error: the drawn pinion and rack lie 0 mm apart as laid out, under the 0.01 mm (0.005·m) a cut "
        "needs between them: give --sheet to lay them out apart, or more backlash"
    )
    assert list(tmp_path.iterdir()) == []


def test_the_rack_collision_cause_is_data() -> None:
    from gearsvg.assembly.rack_pair import rack_collision_refusal

    rep = rack_report(make_rack_pair(GearSpec(module_mm=2, teeth=8, root="arc"), 10, 0.08))
    assert rep.collision_cause is not None and rep.collision_cause.cause == "tip-interference"
    refusal = rack_collision_refusal(rep)
    assert refusal is not None and refusal.cause == "collision" and refusal.options == ("allow-collision",)
    assert f"({rep.collision_cause})" in refusal


@pytest.mark.parametrize("z", [6, 18], ids=["z6-undercut", "z18"])
def test_skipping_points_by_their_bounds_changes_nothing(z: int, monkeypatch: pytest.MonkeyPatch) -> None:
    """The rack's sweep skips points by their radius and by the chords about their angle (the
    pinion's index winds round its axle; the rack's does not, and is never window-bounded):
    looking every point up gives the same overlap, to the bit."""
    pair = make_rack_pair(GearSpec(module_mm=2, teeth=z), 12, 0.08)
    quick = rack_pair._rack_overlap(pair)
    monkeypatch.setattr(OutlineIndex, "depth_bound", lambda self, r, internal: math.inf)
    monkeypatch.setattr(OutlineIndex, "window_bound", lambda self, x, y, r, internal, worst: math.inf)
    assert rack_pair._rack_overlap(pair) == quick
