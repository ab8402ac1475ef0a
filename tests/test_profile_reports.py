"""info and accuracy for cycloidal and lantern gears: the tooth system's dimensions,
the mesh, and the drawn curves' deviation from the exact ones."""

from __future__ import annotations

import json
import math
import re

import pytest

from gearsvg.assembly.pair import build_profile_pair, pair_report
from gearsvg.parts.profile_accuracy import profile_deviation
from gearsvg.profiles.lantern import LanternSpec
from tests.conftest import run
from tests.test_lantern import flank_deviation


def test_info_cycloidal_prints_the_standards_numbers() -> None:
    r = run("info", "--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8", "--json")
    assert r.code == 0, r.err
    doc = json.loads(r.out)
    wheel, pinion, mesh = doc["wheel"], doc["pinion"], doc["mesh"]
    # BS 978-2 (bs978.scad's tables): 8 leaves, ratio 7.5: f 1.471, fr 2.168.
    assert wheel["addendum_factor"] == pytest.approx(1.4714, abs=1e-3)
    assert wheel["ogive_radius_factor"] == pytest.approx(2.1683, abs=1e-3)
    assert wheel["addendum_form"] == "exact"
    assert wheel["pitch_diameter_mm"] == pytest.approx(48.0)
    assert pinion["pinion_profile"] == "B (ogival)"
    assert pinion["leaf_thickness_mm"] == pytest.approx(1.05 * 0.8)
    assert mesh["center_distance_mm"] == pytest.approx(27.2)
    assert mesh["backlash_mm"] == pytest.approx((math.pi / 2 - 1.05) * 0.8, abs=1e-6)
    assert doc["warnings"] == []


@pytest.mark.parametrize(
    ("profile", "z", "mate", "expected"),
    [
        pytest.param("cycloidal", 60, 8, 0.8104, id="60-8"),
        pytest.param("cycloidal", 96, 12, 1.0539, id="96-12"),
        pytest.param("lantern", 40, 8, 1.0648, id="lantern-40-8"),
    ],
)
def test_contact_ratio_is_a_number(profile: str, z: int, mate: int, expected: float) -> None:
    """The arc of action over the pitch; checked here by the generating circle's roll from an
    independent formula: |E(t)|² = (R+ρ)² + ρ² − 2ρ(R+ρ)cos(R·t/ρ) = r_a² (cycloidal)."""
    m = 0.8 if profile == "cycloidal" else 1.0
    pair = build_profile_pair(profile, m, z, mate)
    cr = pair_report(pair).contact_ratio
    assert math.isfinite(cr) and cr == pytest.approx(expected, abs=1e-4)
    if profile == "cycloidal":
        big, rho, ra = pair.pinion.pitch_radius_mm, m * mate / 4, pair.pinion.tip_radius_mm
        k = big + rho
        t = rho / big * math.acos((k * k + rho * rho - ra * ra) / (2 * rho * k))
        assert cr == pytest.approx(big * t / (math.pi * m), rel=1e-9)
    r = run("info", "--profile", profile, "-m", str(m), "-z", str(z), "--mate", str(mate))
    assert r.code == 0 and "nan" not in r.out.lower(), r.out
    assert "contact ratio" in r.out


def test_info_lantern_prints_the_pins() -> None:
    r = run("info", "--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8")
    assert r.code == 0, r.err
    assert "pin diameter" in r.out and "1.5708 mm" in r.out
    assert re.search(r"^backlash +0\.04 mm$", r.out, re.M)


def test_info_needs_mate() -> None:
    r = run("info", "--profile", "cycloidal", "-m", "1", "-z", "60")
    assert r.code == 2 and "--mate" in r.err


@pytest.mark.parametrize(
    ("kw", "d"),
    [
        pytest.param(dict(teeth=40, pins=8), 0.0, id="default"),
        pytest.param(dict(teeth=40, pins=8, tolerance_mm=1e-6), 0.1, id="1nm-kerf"),
        pytest.param(dict(teeth=40, pins=8, curves="arc"), 0.0, id="biarcs"),
    ],
)
def test_accuracy_agrees_with_an_independent_measure(kw: dict[str, object], d: float) -> None:
    """The library's deviation (the exact curve's error function) against test_lantern's
    (distance to a dense sampling of the pin path, refined by golden section)."""
    from gearsvg.parts.spec import GearSpec

    spec = LanternSpec(1.0, **kw)  # type: ignore[arg-type]
    mine = max(p.max_mm for p in profile_deviation(GearSpec.of(spec), d))
    theirs = flank_deviation(spec, d)
    tol = spec.curve_tolerance_mm
    assert mine <= tol * (1 + 1e-6) and mine > 0.2 * tol
    assert mine == pytest.approx(theirs, rel=0.02)


@pytest.mark.parametrize(
    ("args", "tol"),
    [
        pytest.param(
            ["--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"], 4e-5, id="cycloidal"
        ),
        pytest.param(
            ["--profile", "cycloidal", "-m", "0.8", "-z", "96", "--mate", "12", "--tolerance", "1e-6"],
            1e-6,
            id="cycloidal-1nm",
        ),
        pytest.param(["--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8"], 5e-5, id="lantern"),
    ],
)
def test_accuracy_command(args: list[str], tol: float) -> None:
    r = run("accuracy", *args, "--json")
    assert r.code == 0, r.err
    doc = json.loads(r.out)
    assert [p["curve"] for p in doc["pieces"]] == ["lower flank", "upper flank"]
    assert 0.2 * tol < doc["max_error_mm"] <= tol * 1.001


def test_accuracy_of_a_pinion_has_no_fitted_curves() -> None:
    r = run("accuracy", "--profile", "cycloidal", "-m", "0.8", "-z", "8", "--mate", "60")
    assert r.code == 0, r.err
    assert "no fitted curves" in r.out
