"""The pair, planetary and info --mate commands, through CliRunner and a real process."""

from __future__ import annotations

import io
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import ezdxf
import pytest

from tests.conftest import run
from tests.dxfio import read_dxf
from tests.test_cli import subprocess_run

SVG = "{http://www.w3.org/2000/svg}"


def test_pair_svg_has_two_gears_plate_and_marks() -> None:
    r = run("pair", "-m", "5", "-z", "24", "--mate", "52", "--plate")
    assert r.code == 0, r.err
    assert r.err == ""
    root = ET.fromstring(r.data)
    cut = [p for p in root.findall(f"{SVG}path") if p.get("id", "").startswith("cut")]
    # Inner first: the plate's two holes; then both gears and the plate outline.
    assert len(cut) == 5
    assert all(p.get("stroke") == "black" for p in cut)
    marks = root.find(f"{SVG}g[@id='marks']")
    assert marks is not None and marks.get("stroke") == "blue"
    d = marks.find(f"{SVG}path").get("d")  # type: ignore[union-attr]
    assert d.count("M") == 8  # a cross (two lines) at each of four axle centres


def test_pair_dxf_marks_on_their_own_layer(tmp_path: Path) -> None:
    out = tmp_path / "p.dxf"
    r = run("pair", "-m", "5", "-z", "22", "--mate", "42", "--internal", "--plate", "-o", str(out))
    assert r.code == 0, r.err
    doc = ezdxf.read(io.StringIO(out.read_text()))
    assert not doc.audit().has_errors
    layers = {e.dxf.layer for e in doc.modelspace()}
    assert layers == {"CUT", "MARK"}
    assert all(e.dxftype() == "LWPOLYLINE" for e in doc.modelspace() if e.dxf.layer == "CUT")
    assert all(e.dxftype() == "LINE" for e in doc.modelspace() if e.dxf.layer == "MARK")
    assert doc.layers.get("MARK").dxf.color != doc.layers.get("CUT").dxf.color


def test_plate_holes_at_the_working_centre_distance() -> None:
    r = run("info", "-m", "5", "-z", "24", "--mate", "52", "--backlash", "0.2", "--json")
    a = json.loads(r.out)["mesh"]["center_distance_mm"]
    r = run("pair", "-m", "5", "-z", "24", "--mate", "52", "--backlash", "0.2", "--plate", "--format", "dxf")
    doc = read_dxf(r.data)
    holes = [e for e in doc.modelspace() if e.dxftype() == "LWPOLYLINE" and len(e) == 2]
    xs = sorted(sum(p[0] for p in e.get_points("xy")) / 2 for e in holes)
    assert len(xs) == 2
    assert xs[1] - xs[0] == pytest.approx(a, abs=1e-5)


def test_pair_warns_on_stderr_but_writes(tmp_path: Path) -> None:
    out = tmp_path / "p.svg"
    r = run("pair", "-m", "2", "-z", "8", "--mate", "40", "-o", str(out))
    assert r.code == 0
    assert out.exists()
    lines = r.err.strip().splitlines()
    assert lines and all(line.startswith("Warning: ") for line in lines)
    assert any("undercut" in line for line in lines)


def test_pair_that_cannot_turn_fails_and_writes_nothing(tmp_path: Path) -> None:
    out = tmp_path / "p.svg"
    r = run("pair", "-m", "5", "-z", "30", "--mate", "36", "--internal", "-o", str(out))
    assert r.code == 1
    assert r.err.strip().splitlines() == [r.err.strip().splitlines()[-1]]  # one line, no warnings
    # The depth along the outlines' normal (it was 0.0835 mm along the radius).
    assert r.err.startswith("Error: the drawn gears collide: their outlines overlap by 0.0384 mm as laid out")
    assert not out.exists()


COLLISIONS = [
    pytest.param(
        ["-m", "1", "-z", "24", "--mate", "36", "--internal", "-a", "14.5"],
        # Depths along the outlines' normal (along the radius: 0.0679, 0.3751 and 0.0835 mm).
        "by up to 0.0188 mm as they turn (involute interference: the ring's tip reaches past",
        id="ring-24-36-14.5deg",
    ),
    pytest.param(
        ["-m", "1", "-z", "12", "--mate", "20", "--internal", "-a", "14.5"],
        "by up to 0.1125 mm as they turn (involute interference",
        id="ring-12-20-14.5deg",
    ),
    pytest.param(
        ["-m", "5", "-z", "30", "--mate", "36", "--internal"],
        "overlap by 0.0384 mm as laid out",
        id="ring-30-36",
    ),
]


@pytest.mark.parametrize(("args", "text"), COLLISIONS)
def test_a_collision_is_refused_and_named(args: list[str], text: str, tmp_path: Path) -> None:
    """One rule.  Gears whose drawn outlines collide, at rest or as they turn, are
    refused (exit 1, nothing written), with the collision named, not a contact ratio or an
    undercut; --allow-collision writes them anyway, with the warnings."""
    out = tmp_path / "p.svg"
    r = run("pair", *args, "-o", str(out))
    assert r.code == 1 and not out.exists()
    assert r.err.startswith("Error: the drawn gears collide") and text in r.err, r.err
    assert "contact ratio" not in r.err and "undercut" not in r.err
    assert r.err.rstrip().endswith("give --allow-collision to draw them anyway")
    r = run("pair", *args, "--allow-collision", "-o", str(out))
    assert r.code == 0 and out.exists()
    assert "the drawn outlines collide by up to" in r.err


def test_gears_that_clear_each_other_are_drawn(tmp_path: Path) -> None:
    """Interference the drawn outlines clear (6 in 86 at 14.5°) is warned about, not refused."""
    out = tmp_path / "p.svg"
    r = run(
        "pair",
        "-m",
        "1",
        "-z",
        "6",
        "--mate",
        "86",
        "--internal",
        "-a",
        "14.5",
        "--backlash",
        "0.0356",
        "-o",
        str(out),
    )
    assert r.code == 0 and out.exists(), r.err
    assert "involute interference" in r.err and "collide" not in r.err


def test_planetary_takes_the_same_rule(tmp_path: Path) -> None:
    """planetary checks each mesh with the same report_mesh as pair (its sets thin their teeth
    for backlash, so the usual ones clear): a sound set is drawn, with or without the flag."""
    out = tmp_path / "p.svg"
    args = ["planetary", "-m", "2", "--sun", "18", "--ring", "54", "--planets", "3", "-o", str(out)]
    r = run(*args)
    assert r.code == 0 and "collide" not in r.err, r.err
    assert run(*args, "--allow-collision").code == 0


@pytest.mark.parametrize(
    ("args", "code", "message"),
    [
        pytest.param(
            ["--mate", "20", "--internal", "-z", "24"], 2, "a ring must have more teeth", id="ring-smaller"
        ),
        pytest.param(
            ["--mate", "52", "-z", "24", "--animate", "--format", "dxf"],
            2,
            "never animates",
            id="animate-dxf",
        ),
        pytest.param(
            ["--mate", "52", "-z", "24", "--outer-diameter", "300"], 2, "applies to a ring mate", id="rim"
        ),
        pytest.param(["--mate", "52", "-z", "24", "--backlash-by", "hub"], 2, "'--backlash-by'", id="method"),
        pytest.param(["--mate", "0", "-z", "24"], 2, "'--mate': 0 is out of range", id="mate-0"),
    ],
)
def test_pair_bad_input(args: list[str], code: int, message: str) -> None:
    r = run("pair", "-m", "5", *args)
    assert r.code == code
    assert len(r.err.strip().splitlines()) == 1
    assert message in r.err


def test_planetary(tmp_path: Path) -> None:
    out = tmp_path / "p.svg"
    r = run("planetary", "-m", "2", "--sun", "18", "--ring", "54", "--planets", "3", "-o", str(out))
    assert r.code == 0, r.err
    root = ET.fromstring(out.read_bytes())
    cut = [p for p in root.findall(f"{SVG}path") if p.get("id", "").startswith("cut")]
    assert len(cut) == 1 + 3 + 2  # sun, planets, ring teeth and rim
    d = root.find(f"{SVG}g[@id='marks']").find(f"{SVG}path").get("d")  # type: ignore[union-attr]
    assert d.count("M") == 2 * 4  # the sun's axle and three planet pins


@pytest.mark.parametrize(
    ("args", "message"),
    [
        pytest.param(["--sun", "12", "--ring", "37", "--planets", "3"], "ring − sun must be even", id="odd"),
        pytest.param(["--sun", "12", "--ring", "36", "--planets", "5"], "cannot be assembled", id="assembly"),
        pytest.param(["--sun", "10", "--ring", "50", "--planets", "6"], "planets collide", id="collide"),
    ],
)
def test_planetary_refusals(args: list[str], message: str, tmp_path: Path) -> None:
    r = run("planetary", "-m", "2", *args, "-o", str(tmp_path / "p.svg"))
    assert r.code == 1
    assert message in r.err.strip().splitlines()[-1]
    assert list(tmp_path.iterdir()) == []


def test_info_mate_table_and_json() -> None:
    r = run("info", "-m", "5", "-z", "24", "--mate", "52", "--backlash", "0.2")
    assert r.code == 0
    assert re.search(r"^centre distance +190\.2733 mm$", r.out, flags=re.M)
    assert "contact ratio" in r.out and "working pressure angle" in r.out
    r = run("info", "-m", "5", "-z", "22", "--mate", "42", "--internal", "--json")
    doc = json.loads(r.out)
    assert doc["mesh"]["center_distance_mm"] < 50.0
    assert doc["mate"]["kind"] == "internal (ring)"
    assert doc["warnings"] == []
    r = run("info", "-m", "2", "-z", "8", "--mate", "40", "--json")
    assert any("undercut" in w for w in json.loads(r.out)["warnings"])


def test_animated_preview_structure() -> None:
    r = run("pair", "-m", "5", "-z", "24", "--mate", "52", "--animate", "--rpm", "6")
    assert r.code == 0, r.err
    root = ET.fromstring(r.data)
    anims = {g.get("id"): g.find(f"{SVG}animateTransform") for g in root.findall(f"{SVG}g")}
    pin, mate = anims["pinion"], anims["mate"]
    assert pin is not None and mate is not None
    assert pin.get("dur") == "10s" and pin.get("to", "").startswith("-360")
    # The mate turns the other way, z2/z1 times slower.
    assert float(mate.get("dur", "")[:-1]) == pytest.approx(10 * 52 / 24, rel=1e-6)
    assert mate.get("to", "").startswith("360")


def test_planetary_preview_carries_the_planets() -> None:
    r = run("planetary", "-m", "2", "--sun", "18", "--ring", "54", "--planets", "3", "--animate")
    root = ET.fromstring(r.data)
    carrier = root.find(f"{SVG}g[@id='carrier']")
    assert carrier is not None
    planets = carrier.findall(f"{SVG}g")
    assert len(planets) == 3 and all(p.find(f"{SVG}animateTransform") is not None for p in planets)
    ring = root.find(f"{SVG}g[@id='ring']")
    assert ring is not None and ring.find(f"{SVG}animateTransform") is None  # the ring is held


def test_pair_in_a_real_process(tmp_path: Path) -> None:
    r = subprocess_run(["pair", "-m", "5", "-z", "24", "--mate", "52", "-o", "p.dxf"], tmp_path)
    assert r.returncode == 0 and r.stderr == b""
    assert (tmp_path / "p.dxf").read_bytes().count(b"LWPOLYLINE") == 2


# A geometry error names the gear of an assembly, and advises only options
# that the command has (pair has no --addendum; its mate's shift is --mate-shift, and with
# --center-distance both shifts are the distance's).
ADVICE = [
    pytest.param(
        ["pair", "-m", "2", "-z", "10", "--mate", "30", "--center-distance", "43"],
        "Error: pinion: teeth come to a point at diameter 27.5613 mm, below the tip diameter 28.4094 mm; "
        "lower center-distance",
        id="pair-center-distance",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "10", "--mate", "30", "--shift", "1.5"],
        "Error: pinion: teeth come to a point at diameter 28.2968 mm, below the tip diameter 30 mm; "
        "lower shift",
        id="pair-shift",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "10", "--mate", "12", "--mate-shift", "1.5"],
        "Error: mate: teeth come to a point at diameter 32.5946 mm, below the tip diameter 34 mm; "
        "lower mate-shift",
        id="pair-mate-shift",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "10", "--mate", "12", "--rack", "-a", "35", "--backlash", "0"],
        "Error: pinion: teeth come to a point at diameter 23.8954 mm, below the tip diameter 24 mm",
        id="rack-pair-no-addendum",
    ),
    pytest.param(
        ["planetary", "-m", "1", "--sun", "6", "--ring", "12", "--planets", "3", "--kerf", "0.4"],
        "Error: ring: kerf 0.4 mm: the ring's tips (diameter 10.8 mm) are too close to its base circle "
        "(11.2763 mm) for an exact offset; lower kerf or raise ring",
        id="planetary-ring-kerf",
    ),
    pytest.param(
        ["info", "-m", "2", "-z", "10", "--mate", "12", "--addendum", "1.4"],
        "Error: pinion: teeth come to a point at diameter 25.4189 mm, below the tip diameter 25.6 mm; "
        "lower addendum",
        id="info-mate-keeps-addendum",
    ),
    # Counter-case: a single gear's command has every option its advice names.
    pytest.param(
        ["gear", "-m", "2", "-z", "10", "--shift", "1.5"],
        "Error: teeth come to a point at diameter 28.2968 mm, below the tip diameter 30 mm; "
        "lower addendum or shift",
        id="gear-keeps-all",
    ),
]


@pytest.mark.parametrize(("args", "message"), ADVICE)
def test_advice_names_the_gear_and_only_options_the_command_has(
    tmp_path: Path, args: list[str], message: str
) -> None:
    from gearsvg.cli import cli
    from gearsvg.cli.batch import option_keys

    if args[0] != "info":
        args = [*args, "-o", "out.svg"]
    code, _, err, _ = run(*args, cwd=tmp_path)
    assert code == 1
    errors = [ln for ln in err.splitlines() if ln.startswith("Error: ")]
    assert errors == [message]
    assert list(tmp_path.iterdir()) == []
    keys = option_keys(cli.commands[args[0]])
    _, _, advice = message.partition("; ")
    for words in advice.split(" or ") if advice else []:
        assert words.split()[-1] in keys, words


def test_a_batch_entry_names_the_gear_with_the_pair_s_advice(tmp_path: Path) -> None:
    (tmp_path / "parts.toml").write_text(
        '[[pair]]\nmodule = 2\nteeth = 10\nmate = 30\ncenter-distance = 43\noutput = "p.svg"\n'
    )
    code, _, err, _ = run("batch", "parts.toml", cwd=tmp_path)
    assert code == 1
    assert err.splitlines()[0] == (
        "Error: parts.toml: pair[1]: pinion: teeth come to a point at diameter 27.5613 mm, below the tip "
        "diameter 28.4094 mm; lower center-distance"
    )


def test_a_collision_with_no_tooth_form_at_fault_gives_its_fix_first(tmp_path: Path) -> None:
    """The 60/8 pair with the ogive addendum and 0.04 mm backlash clashes as it turns (by 3.5 µm
    along the normal): the refusal says to raise the backlash before it offers
    --allow-collision, and that backlash draws.  (Two equal 12-tooth wheels with no backlash,
    once this case, only touch: their depth along the normal is under the tolerance.)"""
    out = tmp_path / "p.svg"
    args = ["pair", "--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"]
    args += ["--addendum-form", "ogive"]
    r = run(*args, "--backlash", "0.04", "-o", str(out))
    assert r.code == 1 and not out.exists()
    assert r.err.rstrip().endswith("; raise --backlash, or give --allow-collision to draw them anyway"), r.err
    r = run(*args, "--backlash", "0.1", "-o", str(out))
    assert r.code == 0 and out.exists(), r.err


@pytest.mark.parametrize(
    ("suffix", "code"),
    [(".svg", 0), (".dxf", 1)],
    ids=["svg-cubics-within-the-rule", "dxf-biarcs-overlap"],
)
def test_a_lantern_pair_without_backlash_is_judged_as_every_pair_laid_apart(
    suffix: str, code: int, tmp_path: Path
) -> None:
    """No backlash: the pins touch both flanks; the collision rule judges the file's own curves
    (as the README says), as it does an involute pair laid out on a sheet."""
    out = tmp_path / f"l{suffix}"
    r = run(
        "pair",
        "--profile",
        "lantern",
        "-m",
        "1",
        "-z",
        "40",
        "--mate",
        "8",
        "--backlash",
        "0",
        "-o",
        str(out),
    )
    assert r.code == code, r.err
    assert out.exists() == (code == 0)
    if code:
        assert "collide" in r.err and "--backlash" in r.err
