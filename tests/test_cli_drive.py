"""``gearsvg cycloidal-drive`` and ``gearsvg info --pins``, through click's CliRunner and a real
subprocess: the parts, the layout, the preview, the report and the refusals."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from gearsvg.assembly.drive import LAYOUT_GAP_MM, drive_motion, drive_selection
from gearsvg.parts.drive import DriveSpec
from gearsvg.profiles.disc import DiscSpec
from tests.conftest import run, subprocess_env

DRIVE = ("--pins", "11", "--pin-diameter", "5", "--pin-circle", "60", "--eccentricity", "1.5")
SPEC = DriveSpec(DiscSpec(11, 5.0, 60.0, 1.5))


def test_all_parts_are_laid_out_apart_in_a_row() -> None:
    parts = drive_selection(SPEC)
    assert [p.name for p in parts] == ["disc", "ring", "output"]
    boxes = [p.bounds() for p in parts]
    # The disc's lobe tips clear the gap (its first valley, not a tip, is on +x); the round
    # plates are exactly the gap apart.
    (_, _, disc_x1, _), (ring_x0, _, ring_x1, _), (out_x0, _, _, _) = boxes
    assert ring_x0 - disc_x1 >= LAYOUT_GAP_MM
    assert out_x0 - ring_x1 == pytest.approx(LAYOUT_GAP_MM, abs=1e-6)
    assert all(abs(y0 + y1) < 1e-6 for _, y0, _, y1 in boxes[1:])


@pytest.mark.parametrize(("part", "names"), [("disc", ["disc", "disc 2"]), ("ring", ["ring"])])
def test_one_part_is_drawn_about_its_own_centre(part: str, names: list[str]) -> None:
    spec = DriveSpec(SPEC.disc, discs=2)
    parts = drive_selection(spec, part)
    assert [p.name for p in parts] == names
    x0, y0, x1, y1 = parts[0].bounds()
    assert abs(x0 + x1) < 1.0 and abs(y0 + y1) < 1.0


def test_motion_turns_the_disc_back_at_one_over_n_minus_one() -> None:
    ring, output, eccentric = drive_motion(DriveSpec(SPEC.disc, discs=2), 6.0)
    assert ring.period_s == 0.0
    assert eccentric.period_s == 10.0
    assert output.period_s == pytest.approx(-100.0)
    disc, disc2 = eccentric.children
    assert disc.center.x == 1.5 and disc2.center.x == -1.5
    # Relative to the eccentric: −θ·N/(N−1), so that its absolute turn is −θ/(N−1).
    w_abs = 1 / eccentric.period_s + 1 / disc.period_s
    assert w_abs == pytest.approx(-1 / 100.0)


@pytest.mark.parametrize("fmt", ["svg", "dxf"])
def test_cycloidal_drive_writes_the_parts(tmp_path: Path, fmt: str) -> None:
    out = tmp_path / f"drive.{fmt}"
    r = run("cycloidal-drive", *DRIVE, "--kerf", "0.1", "-o", str(out))
    assert r.code == 0, r.err
    assert out.stat().st_size > 1000


def test_the_preview_is_an_animated_svg() -> None:
    r = run("cycloidal-drive", *DRIVE, "--discs", "2", "--animate", "--rpm", "6")
    assert r.code == 0, r.err
    assert r.data.count(b"<animateTransform") == 4  # eccentric, two discs, output


def test_info_prints_the_drive_report() -> None:
    r = run("info", *DRIVE)
    assert r.code == 0, r.err
    assert "reduction (input turns per output turn)" in r.out and "10" in r.out
    assert "pressure angle, least" in r.out and "smallest radius of curvature" in r.out
    doc = json.loads(run("info", *DRIVE, "--json").out)
    assert doc["ratio"] == 10 and doc["lobes"] == 10
    assert 0 < doc["pressure_angle_min_deg"] < doc["pressure_angle_max_deg"] == 90.0
    assert doc["min_curvature_radius_mm"] > doc["disc_min_curvature_radius_mm"] > 0


@pytest.mark.parametrize(
    ("args", "code", "message"),
    [
        (("--pins", "2"), 2, "Invalid value for '--pins': 2 is out of range (allowed: 3 to 1000)"),
        (("--clearance", "11"), 2, "'--clearance': 11 is out of range (allowed: 0 to 10 mm)"),
        (("--discs", "3"), 2, "'--discs': 3 is out of range (allowed: 1 to 2)"),
        (("--part", "gear"), 2, "'--part'"),
        (("--animate", "--part", "disc"), 2, "--animate shows the whole drive turning"),
        (("--animate", "--format", "dxf"), 2, "--animate writes an SVG preview"),
        (("--pins", "25"), 1, "eccentricity 1.5 mm × 25 pins = 37.5 mm must be less than"),
        (("--pin-diameter", "18"), 1, "pins of 18 mm on a 60 mm pin circle touch each other"),
        (("--bore", "60"), 1, "bore 60 mm must be smaller than the disc's root diameter 52 mm"),
        (("--output-holes", "16"), 1, "16 output holes of 5 mm + 2 × 1.5 mm = 8 mm"),
        (("--sheet", "100x100"), 1, "does not fit on the sheet 100 × 100 mm"),
    ],
    ids=[
        "pins",
        "clearance",
        "discs",
        "part",
        "animate-part",
        "animate-dxf",
        "loop",
        "touch",
        "bore",
        "holes",
        "sheet",
    ],
)
def test_refusals_are_one_line_and_write_nothing(
    tmp_path: Path, args: tuple[str, ...], code: int, message: str
) -> None:
    # A DXF asked for goes to a .dxf name (--format dxf -o x.svg is its own usage error).
    out = tmp_path / ("drive.dxf" if "dxf" in args else "drive.svg")
    # An option given twice takes its last value: ``args`` override DRIVE's.
    r = run("cycloidal-drive", *DRIVE, *args, "-o", str(out))
    assert r.code == code, r.err
    assert message in r.err
    assert len(r.err.strip().splitlines()) == 1 and "Traceback" not in r.err
    assert not out.exists()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (("-m", "2", *DRIVE), "--module describes a gear: it does not go with --pins"),
        (("--pins", "11", "--pin-circle", "60", "--eccentricity", "1.5"), "Missing option --pin-diameter"),
        (("-m", "2", "-z", "20", "--eccentricity", "1"), "--eccentricity describes a cycloidal drive"),
        (
            (
                "-m",
                "2",
            ),
            "Missing option '-z' / '--teeth' (or --pins, for a cycloidal drive)",
        ),
    ],
    ids=["gear-option", "missing-drive-option", "drive-option", "missing-teeth"],
)
def test_info_refuses_a_mix(args: tuple[str, ...], message: str) -> None:
    r = run("info", *args)
    assert r.code == 2
    assert message in r.err


def test_a_real_subprocess(tmp_path: Path) -> None:
    def gearsvg(*args: str) -> subprocess.CompletedProcess[bytes]:
        return subprocess.run(
            [sys.executable, "-m", "gearsvg", *args],
            cwd=tmp_path,
            env=subprocess_env(),
            capture_output=True,
            timeout=60,
        )

    ok = gearsvg("cycloidal-drive", *DRIVE, "--part", "disc", "-o", "disc.dxf")
    assert ok.returncode == 0, ok.stderr
    assert b"LWPOLYLINE" in (tmp_path / "disc.dxf").read_bytes()
    bad = gearsvg("cycloidal-drive", *DRIVE, "--eccentricity", "3", "-o", "bad.svg")
    assert bad.returncode == 1
    assert bad.stderr.decode().startswith("Error: eccentricity 3 mm × 11 pins = 33 mm")
    assert "Traceback" not in bad.stderr.decode() and not (tmp_path / "bad.svg").exists()
    info = gearsvg("info", *DRIVE, "--json")
    assert info.returncode == 0 and json.loads(info.stdout)["ratio"] == 10


@pytest.mark.parametrize(
    ("args", "message"),
    [
        pytest.param(("--eccentricity", "3"), "lower eccentricity under 2.7273 mm", id="loop-eccentricity-3"),
        pytest.param(
            ("--pins", "25"), "37.5 mm must be less than the pin circle's radius 30 mm", id="loop-25-pins"
        ),
        pytest.param(
            ("--pin-circle", "33"), "16.5 mm must be less than the pin circle's radius 16.5 mm", id="cusp"
        ),
        pytest.param(
            ("--pin-diameter", "18"),
            "16.904 mm apart, which must be more than the pin diameter 18 mm",
            id="touch-18",
        ),
        pytest.param(("--pins", "40", "--eccentricity", "0.5"), "4.7075 mm apart", id="touch-40-pins"),
        pytest.param(
            ("--pin-circle", "30", "--pin-diameter", "9", "--eccentricity", "0.5"),
            "8.452 mm apart",
            id="touch-p30",
        ),
        pytest.param(("--pins", "19"), "smallest radius of curvature 2.3089 mm", id="offset-19-pins"),
        pytest.param(("--clearance", "8"), "= 10.5 mm must be less than", id="offset-clearance-8"),
        pytest.param(
            ("--eccentricity", "2.7"), "smallest radius of curvature 1.6729 mm", id="offset-near-cusp"
        ),
        pytest.param(("--output-circle", "29"), "inner edges are 21 mm across", id="holes-cut-the-bore"),
        pytest.param(("--output-circle", "44.5"), "outer edges are 52.5 mm across", id="holes-cut-the-lobes"),
        pytest.param(
            ("--output-holes", "15"),
            "7.6927 mm apart, which must be more than 8 mm",
            id="holes-cut-each-other",
        ),
    ],
)
@pytest.mark.parametrize("fmt", ["svg", "dxf"])
def test_each_drive_refusal_exits_1_with_its_limit_and_writes_nothing(
    tmp_path: Path, args: tuple[str, ...], message: str, fmt: str
) -> None:
    out = tmp_path / f"drive.{fmt}"
    r = run("cycloidal-drive", *DRIVE, *args, "--format", fmt, "-o", str(out))
    assert r.code == 1, r.err
    assert message in r.err and r.err.startswith("Error: ")
    assert len(r.err.strip().splitlines()) == 1 and "Traceback" not in r.err
    assert not out.exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize(
    "args",
    [
        pytest.param(("--eccentricity", "2.5"), id="loop-just-regular"),
        pytest.param(("--pins", "40", "--pin-circle", "70", "--eccentricity", "0.5"), id="pins-just-apart"),
        pytest.param(
            ("--eccentricity", "2.5", "--pin-diameter", "9", "--output-holes", "0"), id="offset-just-below"
        ),
        pytest.param(("--output-holes", "14"), id="holes-just-apart"),
    ],
)
def test_a_drive_just_inside_each_limit_is_written(tmp_path: Path, args: tuple[str, ...]) -> None:
    out = tmp_path / "drive.svg"
    r = run("cycloidal-drive", *DRIVE, *args, "-o", str(out))
    assert r.code == 0, r.err
    assert out.stat().st_size > 1000


# --------------------------------------------------------------------------- degenerate eccentricity


@pytest.mark.parametrize(
    ("args", "message"),
    [
        pytest.param(
            ("--eccentricity", "1e-300"),
            "eccentricity 1e-300 mm makes lobes 2e-300 mm deep, which 5 decimals cannot hold: rounding "
            "moves each point by up to 7.07e-06 mm, and the disc would be written as a circle; "
            "eccentricity must be more than 7.07e-06 mm; raise eccentricity or precision",
            id="1e-300",
        ),
        pytest.param(("--eccentricity", "1e-9"), "lobes 2e-09 mm deep, which 5 decimals", id="1e-9"),
        pytest.param(("--eccentricity", "7e-6"), "more than 7.07e-06 mm", id="just-under-the-rounding"),
        pytest.param(
            ("--eccentricity", "1e-9", "--precision", "8"), "which 8 decimals cannot hold", id="precision-8"
        ),
    ],
)
def test_an_eccentricity_the_file_cannot_hold_is_refused(
    tmp_path: Path, args: tuple[str, ...], message: str
) -> None:
    out = tmp_path / "drive.svg"
    r = run("cycloidal-drive", *DRIVE, *args, "--part", "disc", "-o", str(out))
    assert r.code == 1, r.err
    assert message in r.err and r.err.startswith("Error: ")
    assert len(r.err.strip().splitlines()) == 1
    assert not out.exists()


PRESSURE_WARNING = "the disc's least pressure angle is 83.7326°, above 70°: even its best contact turns it"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        pytest.param(("--eccentricity", "0.3"), PRESSURE_WARNING, id="e-0.3"),
        pytest.param(
            ("--eccentricity", "1e-9", "--precision", "12"),
            "the disc's least pressure angle is 90°",
            id="e-1e-9-held",
        ),
    ],
)
def test_a_drive_that_carries_little_torque_is_warned_about(
    tmp_path: Path, args: tuple[str, ...], message: str
) -> None:
    out = tmp_path / "drive.svg"
    r = run("cycloidal-drive", *DRIVE, *args, "--part", "disc", "-o", str(out))
    assert r.code == 0, r.err
    assert f"Warning: {message}" in r.err and "raise eccentricity to 0.9344 mm or more" in r.err
    assert out.stat().st_size > 1000


def test_info_warns_about_the_pressure_angle() -> None:
    r = run("info", *DRIVE, "--eccentricity", "0.3")
    assert r.code == 0 and f"Warning: {PRESSURE_WARNING}" in r.err, r.err
    doc = json.loads(run("info", *DRIVE, "--eccentricity", "0.3", "--json").out)
    assert doc["warnings"][0].startswith(PRESSURE_WARNING)
    ok = run("info", *DRIVE, "--json")
    assert ok.err == "" and json.loads(ok.out)["warnings"] == []
