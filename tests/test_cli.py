"""The command line, through click's CliRunner and through real subprocesses."""

from __future__ import annotations

import json
import math
import re
import subprocess
import sys
from pathlib import Path

import pytest
from click.testing import CliRunner

from gearsvg import __version__
from gearsvg.cli import cli
from tests.conftest import run, subprocess_env

ROOT = Path(__file__).resolve().parent.parent
COMMANDS = sorted(cli.commands)


def subprocess_run(args: list[str], cwd: Path, **kw: object) -> subprocess.CompletedProcess[bytes]:
    return subprocess.run(  # type: ignore[call-overload, no-any-return]
        [sys.executable, "-m", "gearsvg", *args],
        cwd=cwd,
        env=subprocess_env(),
        capture_output=True,
        timeout=60,
        **kw,
    )


# ------------------------------------------------------------------------- help and version


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_help_with_an_example(command: str) -> None:
    code, out, _, _ = run(command, "--help")
    assert code == 0
    assert "Examples:" in out
    assert f"gearsvg {command} " in out


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_is_in_the_readme(command: str) -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert f"gearsvg {command}" in readme
    assert f"`{command}`" in readme  # named in the command reference


def test_version() -> None:
    code, out, _, _ = run("--version")
    assert code == 0 and out.strip() == f"gearsvg, version {__version__}"


# ------------------------------------------------------------------------- drawing


def test_gear_writes_svg_and_dxf_by_extension(tmp_path: Path) -> None:
    svg, dxf = tmp_path / "g.svg", tmp_path / "g.dxf"
    assert run("gear", "-m", "3", "-z", "17", "-a", "25", "-o", str(svg))[0] == 0
    assert run("gear", "-m", "3", "-z", "17", "-a", "25", "-o", str(dxf))[0] == 0
    assert svg.read_bytes().startswith(b"<?xml")
    assert b"AC1015" in dxf.read_bytes()


def test_format_option_wins_over_extension(tmp_path: Path) -> None:
    out = tmp_path / "gear.txt"
    assert run("gear", "-m", "1", "-z", "12", "--format", "dxf", "-o", str(out))[0] == 0
    assert b"LWPOLYLINE" in out.read_bytes()


@pytest.mark.parametrize("dash", [pytest.param([], id="no-o"), pytest.param(["-o", "-"], id="dash")])
def test_standard_output(dash: list[str]) -> None:
    code, _, _, data = run("gear", "-m", "1", "-z", "12", *dash)
    assert code == 0
    assert data.startswith(b"<?xml") and data.rstrip().endswith(b"</svg>")


def test_info_table_and_json() -> None:
    code, out, _, _ = run("info", "-m", "3", "-z", "17", "-a", "25")
    assert code == 0
    assert re.search(r"^pitch diameter +51 mm$", out, flags=re.M)
    assert re.search(r"^tip diameter +57 mm$", out, flags=re.M)
    assert re.search(r"^diametral pitch \(teeth per inch\) +8\.4667$", out, flags=re.M)
    code, out, _, _ = run("info", "-m", "3", "-z", "17", "-a", "25", "--json")
    doc = json.loads(out)
    assert doc["base_diameter_mm"] == pytest.approx(51 * math.cos(math.radians(25)), abs=1e-6)
    assert doc["root_diameter_mm"] == 43.5
    assert doc["tooth_thickness_mm"] == pytest.approx(1.5 * math.pi, abs=1e-6)
    assert doc["circular_pitch_mm"] == pytest.approx(3 * math.pi, abs=1e-6)


def test_info_reports_a_shrunk_default_fillet() -> None:
    code, out, _, _ = run("info", "-m", "1", "-z", "42", "-a", "25", "--internal")
    assert code == 0
    assert "largest that fits" in out


def test_accuracy_table() -> None:
    code, out, _, _ = run("accuracy", "-m", "3", "-z", "17", "-a", "25", "--fit", "higuchi")
    assert code == 0
    lines = out.splitlines()
    assert lines[1].split()[0] == "fraction"
    assert [ln.split()[0] for ln in lines[2:12]] == [
        "0.01",
        "0.05",
        "0.11",
        "0.20",
        "0.31",
        "0.44",
        "0.60",
        "0.79",
        "1.00",
        "max",
    ]
    assert "0.00107" in lines[11]  # the article's maximum, from its published code
    code, out, _, _ = run("accuracy", "-m", "3", "-z", "17", "-a", "25", "--json")
    assert json.loads(out)["max_error_mm"] <= 0.00005


@pytest.mark.parametrize(
    ("fmt", "extra"),
    [("svg", []), ("dxf", []), ("dxf", ["--dxf-curves", "lines"]), ("dxf", ["--dxf-curves", "spline"])],
    ids=["svg", "dxf-arcs", "dxf-lines", "dxf-spline"],
)
def test_accuracy_counts_the_bytes_gear_writes(fmt: str, extra: list[str]) -> None:
    args = ["-m", "3", "-z", "17", "-a", "25", "--tolerance", "0.0001", "--format", fmt, *extra]
    code, out, _, _ = run("accuracy", *args, "--json")
    assert code == 0
    rep = json.loads(out)
    _, _, _, data = run("gear", *args, "-o", "-")
    assert rep["output_bytes"] == len(data)
    kind = (
        {"svg": "cubic", "dxf": "arc"}[fmt] if not extra else {"lines": "line", "spline": "cubic"}[extra[1]]
    )
    assert list(rep["kinds"]) == [kind]
    assert rep["kinds"][kind]["max_error_mm"] <= 0.0001
    assert rep["kinds"][kind]["written_mm"] <= 0.0001 * 1.25


def test_accuracy_plot(tmp_path: Path) -> None:
    """An SVG chart: one curve per kind of segment, the band, labelled axes."""
    import xml.etree.ElementTree as ET

    plot = tmp_path / "acc.svg"
    code, _, _, _ = run(
        "accuracy", "-m", "3", "-z", "17", "-a", "25", "--tolerance", "0.001", "--plot", str(plot)
    )
    assert code == 0
    root = ET.parse(plot).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    curves = root.findall(f".//{ns}polyline")
    assert len(curves) == 4
    texts = ["".join(t.itertext()) for t in root.iter(f"{ns}text")]
    assert "signed deviation from the involute (µm)" in texts
    assert any(t.startswith("tolerance ±1 µm") for t in texts)
    assert any(t.startswith("biarcs: 6 per flank") for t in texts)
    assert any(t.startswith("minimax cubics: 1 per flank") for t in texts)
    code, _, err, _ = run("accuracy", "-m", "3", "-z", "17", "--plot", str(tmp_path / "a.png"))
    assert code == 2 and "'a.png' is not an .svg file" in err.replace(str(tmp_path) + "/", "")


@pytest.mark.parametrize(
    "command",
    [
        ["gear", "-m", "2", "-z", "20"],
        ["pair", "-m", "2", "-z", "12", "--mate", "30"],
        ["pair", "-m", "2", "-z", "20", "--mate", "40", "--internal"],
        ["pair", "-m", "2", "-z", "10", "--mate", "8", "--rack"],
        ["planetary", "-m", "1", "--sun", "18", "--ring", "54", "--planets", "3"],
        ["rack", "-m", "2", "--teeth", "6"],
    ],
    ids=["gear", "pair", "ring-pair", "rack-pair", "planetary", "rack"],
)
def test_every_drawing_command_takes_a_tolerance(command: list[str]) -> None:
    """--tolerance changes the flanks' segments (a rack has only lines and exact arcs)."""
    _, _, _, coarse = run(*command, "--tolerance", "0.01", "--format", "dxf", "-o", "-")
    code, _, _, fine = run(*command, "--tolerance", "0.00001", "--format", "dxf", "-o", "-")
    assert code == 0
    if command[0] == "rack":  # the same vertices, written with more decimals
        assert fine != coarse and fine.count(b"\n 10\n") == coarse.count(b"\n 10\n")
    else:
        assert fine.count(b"\n 42\n") > coarse.count(b"\n 42\n")  # more bulge arcs


def test_chord_tolerance_is_the_first_name_of_tolerance() -> None:
    args = ["gear", "-m", "3", "-z", "17", "--format", "dxf", "--dxf-curves", "lines", "-o", "-"]
    _, _, _, old = run(*args, "--chord-tolerance", "0.0001")
    _, _, _, new = run(*args, "--tolerance", "0.0001")
    _, _, _, default = run(*args)
    assert old == new != default


def test_svg_decimals_follow_the_tolerance() -> None:
    _, _, _, data = run("gear", "-m", "3", "-z", "17", "--tolerance", "1e-6", "-o", "-")
    d = data.decode().split(' d="', 2)[1].split('"', 1)[0]
    decimals = {len(tok.split(".")[1]) for tok in d.split() if "." in tok}
    assert max(decimals) == 9  # (√2/2)·10⁻⁹ ≤ 1e-6/1024 < (√2/2)·10⁻⁸


# ------------------------------------------------------------------------- bad input

BAD = [
    pytest.param(
        ["-m", "0", "-z", "17"], 2, "'--module': 0 is out of range (allowed: 0.01 to 1000 mm)", id="module-0"
    ),
    pytest.param(["-m", "-3", "-z", "17"], 2, "'--module': -3 is out of range", id="module-negative"),
    pytest.param(["-m", "abc", "-z", "17"], 2, "'--module': 'abc' is not a number", id="module-text"),
    pytest.param(["-m", "nan", "-z", "17"], 2, "'--module': nan is not a finite number", id="module-nan"),
    pytest.param(["-m", "inf", "-z", "17"], 2, "'--module': inf is not a finite number", id="module-inf"),
    pytest.param(
        ["-m", "3", "-z", "2"], 2, "'--teeth': 2 is out of range (allowed: 3 to 20000)", id="teeth-2"
    ),
    pytest.param(["-m", "3", "-z", "17.5"], 2, "'--teeth': 17.5 is not a whole number", id="teeth-fraction"),
    pytest.param(["-m", "3", "-z", "10000000"], 2, "'--teeth': 10000000 is out of range", id="teeth-huge"),
    pytest.param(
        ["-m", "3", "-z", "17", "-a", "45"],
        2,
        "'--pressure-angle': 45 is out of range (allowed: 10 to 35 degrees)",
        id="angle",
    ),
    pytest.param(["-m", "3", "-z", "17", "--fit", "spline"], 2, "'--fit'", id="fit"),
    pytest.param(
        ["-m", "3", "-z", "17", "--precision", "0"],
        2,
        "'--precision': 0 is out of range (allowed: 1 to 12 decimals)",
        id="precision",
    ),
    pytest.param(["-m", "3", "-z", "17", "--stroke", "blak"], 2, "'blak' is not a colour", id="colour"),
    pytest.param(
        ["-m", "3", "-z", "17", "--internal", "--bore", "5"],
        2,
        "bore applies to external gears",
        id="bore-ring",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--outer-diameter", "90"],
        2,
        "outer-diameter applies to internal",
        id="rim-external",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "-o", "{tmp}/g.png"], 2, "cannot tell the format of", id="extension"
    ),
    pytest.param(
        ["-z", "17"],
        2,
        "give the size once: one of --module, --diametral-pitch and --circular-pitch",
        id="missing-module",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--bore", "50"],
        1,
        "bore 50 mm must be smaller than the root diameter 43.5 mm",
        id="bore-too-big",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--fillet", "1"],
        1,
        "fillet 1·m = 3 mm is too big for the tooth space",
        id="fillet",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--addendum", "2"],
        1,
        "teeth come to a point at diameter 59.9697 mm",
        id="pointed",
    ),
    pytest.param(
        ["-m", "1", "-z", "6", "--internal"],
        1,
        "the ring's tooth spaces close to a point",
        id="ring-few-teeth",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--tolerance", "1e-7"],
        2,
        "'--tolerance': 1e-07 is out of range (allowed: 1e-06 to 0.1 mm)",
        id="tolerance-too-fine",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--tolerance", "1e-6", "--precision", "5"],
        2,
        "--precision 5 rounds points by up to 7.07e-06 mm, more than 1/1024 of --tolerance 1e-06 mm: "
        "give at least 9",
        id="precision-too-coarse",
    ),
    pytest.param(
        ["-m", "20", "-z", "20000", "--tolerance", "1e-6", "--dxf-curves", "lines", "-o", "{tmp}/g.dxf"],
        2,
        "segments for 20000 teeth drawn as lines, more than the 2000000 allowed; raise tolerance",
        id="tolerance-too-many-segments",
    ),
    pytest.param(
        ["-m", "1000", "-z", "20000", "--tolerance", "1e-6"],
        2,
        "tolerance 1e-06 mm is finer than floats can draw a base circle of 18793852.4157 mm",
        id="tolerance-below-float",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--chord-tolerance", "0.001", "--format", "svg"],
        2,
        "--chord-tolerance applies to DXF arcs and lines; use --tolerance",
        id="chord-tolerance-svg",
    ),
    pytest.param(
        ["-m", "3", "-z", "17", "--chord-tolerance", "0.001", "--tolerance", "0.01", "-o", "{tmp}/g.dxf"],
        2,
        "--chord-tolerance is another name for --tolerance: give one of them",
        id="chord-tolerance-twice",
    ),
    pytest.param(["-m", "3", "-z", "17", "-o", "{tmp}/missing/g.svg"], 1, "cannot write", id="no-folder"),
    pytest.param(
        ["-m", "3", "-z", "17", "--format", "svg", "-o", "{tmp}"], 1, "cannot write", id="output-is-folder"
    ),
]


@pytest.mark.parametrize(("args", "code", "message"), BAD)
def test_bad_input_one_line_no_file(tmp_path: Path, args: list[str], code: int, message: str) -> None:
    target = tmp_path / "keep.svg"
    target.write_bytes(b"old contents")
    args = [a.replace("{tmp}", str(tmp_path)) for a in args]
    if "-o" not in args:
        args += ["-o", str(target)]
    got, out, err, _ = run("gear", *args)
    assert got == code
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("Error: ")
    assert message in lines[0]
    assert "Traceback" not in err
    assert target.read_bytes() == b"old contents"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["keep.svg"]


@pytest.mark.parametrize(
    ("args", "code"),
    [
        pytest.param(["-m", "0", "-z", "17"], 2, id="usage"),
        pytest.param(["-m", "3", "-z", "17", "--bore", "50"], 1, id="geometry"),
    ],
)
def test_bad_input_in_a_real_process(tmp_path: Path, args: list[str], code: int) -> None:
    r = subprocess_run(["gear", *args, "-o", "g.svg"], tmp_path)
    assert r.returncode == code
    assert r.stdout == b""
    assert len(r.stderr.decode().strip().splitlines()) == 1
    assert b"Traceback" not in r.stderr
    assert list(tmp_path.iterdir()) == []


def test_real_process_writes_the_same_bytes_as_in_process(tmp_path: Path) -> None:
    r = subprocess_run(["gear", "-m", "3", "-z", "17", "-a", "25", "-o", "g.svg"], tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout == b"" and r.stderr == b""
    assert (tmp_path / "g.svg").read_bytes() == run("gear", "-m", "3", "-z", "17", "-a", "25")[3]


def test_console_script_is_installed(tmp_path: Path) -> None:
    script = Path(sys.executable).parent / "gearsvg"
    assert script.exists(), "install the package (pip install '.[test]') so that `gearsvg` exists"
    r = subprocess.run(
        [str(script), "info", "-m", "1", "-z", "20", "--json"], capture_output=True, timeout=60
    )
    assert r.returncode == 0
    assert json.loads(r.stdout)["pitch_diameter_mm"] == 20.0


# ------------------------------------------------------------------ single gears warn

SINGLE_WARNINGS = [
    pytest.param(["-m", "1", "-z", "3"], "above its pitch circle", id="involute-above-pitch"),
    pytest.param(["-m", "1", "-z", "3", "-a", "25"], "tip land is 0.0306 mm", id="z3-25deg-tip-land"),
    pytest.param(["-m", "1", "-z", "12", "--shift", "0.8"], "tip land is 0.0196 mm", id="z12-x0.8-tip-land"),
    pytest.param(
        ["-m", "1", "-z", "18", "--internal"], "the ring's tips (16.8 mm) lie inside", id="ring-tips"
    ),
    pytest.param(
        ["-m", "1", "-z", "20", "--bore", "17.4"], "0.05 mm of material between the bore", id="thin-bore-web"
    ),
]


@pytest.mark.parametrize(("args", "text"), SINGLE_WARNINGS)
@pytest.mark.parametrize("command", ["gear", "info"])
def test_single_gears_warn(command: str, args: list[str], text: str, tmp_path: Path) -> None:
    """gear and info print gearsvg.parts.checks.gear_warnings, the same lines pair prints."""
    out = ["-o", str(tmp_path / "g.svg")] if command == "gear" else []
    r = run(command, *args, *out)
    assert r.code == 0, r.err
    assert "Warning: " in r.err and text in r.err, r.err


@pytest.mark.parametrize("command", ["gear", "info"])
def test_a_sound_gear_does_not_warn(command: str, tmp_path: Path) -> None:
    out = ["-o", str(tmp_path / "g.svg")] if command == "gear" else []
    r = run(command, "-m", "3", "-z", "30", "--bore", "10", *out)
    assert r.code == 0 and "Warning" not in r.err, r.err


def test_info_json_lists_the_warnings() -> None:
    r = run("info", "-m", "1", "-z", "3", "-a", "25", "--json")
    assert r.code == 0
    doc = json.loads(r.out)
    assert any("tip land is 0.0306 mm" in w for w in doc["warnings"])


# An option that would do nothing is a usage error (exit 2), naming it,
# and nothing is written; the counter-cases use the same options where they do something.
DOES_NOTHING = [
    pytest.param(
        ["gear", "-z", "20", "--internal", "--root", "generated"], "root generated", id="ring-generated"
    ),
    pytest.param(
        ["info", "-z", "40", "--internal", "--root", "generated"], "root generated", id="info-ring-generated"
    ),
    pytest.param(
        ["gear", "-z", "20", "--fillet", "0.3", "--root", "generated"], "fillet", id="fillet-generated"
    ),
    pytest.param(
        ["info", "-z", "20", "--fillet", "0.2", "--root", "generated"], "fillet", id="info-fillet-generated"
    ),
    pytest.param(
        ["gear", "-z", "20", "--rack-tip-radius", "0.3", "--root", "arc"], "rack-tip-radius", id="tip-arc"
    ),
    pytest.param(
        ["pair", "-z", "20", "--mate", "40", "--rack-tip-radius", "0.2", "--root", "arc"],
        "rack-tip-radius",
        id="pair-tip-arc",
    ),
    pytest.param(
        ["gear", "-z", "60", "--hub", "20"], "hub applies to spokes: give spokes too", id="hub-no-spokes"
    ),
    pytest.param(["gear", "-z", "60", "--rim", "5"], "rim applies to spokes", id="rim-no-spokes"),
    pytest.param(
        ["gear", "-z", "60", "--spoke-width", "4"], "spoke-width applies to spokes", id="width-no-spokes"
    ),
    pytest.param(
        ["gear", "-z", "60", "--corner-radius", "1"], "corner-radius applies to spokes", id="corner-no-spokes"
    ),
    pytest.param(
        ["gear", "-z", "60", "--hole-diameter", "4"], "hole-diameter applies to holes", id="diameter-no-holes"
    ),
    pytest.param(
        ["gear", "-z", "60", "--hole-circle", "40"], "hole-circle applies to holes", id="circle-no-holes"
    ),
    pytest.param(
        ["gear", "-z", "20", "--format", "dxf", "-o", "x.svg"],
        "--format dxf would write DXF",
        id="dxf-in-svg",
    ),
    pytest.param(
        ["gear", "-z", "20", "--format", "svg", "-o", "x.DXF"],
        "--format svg would write SVG",
        id="svg-in-dxf",
    ),
    pytest.param(
        ["pair", "-z", "20", "--mate", "30", "--format", "dxf", "-o", "x.svg"],
        "--format dxf",
        id="pair-dxf-in-svg",
    ),
    pytest.param(
        ["rack", "--teeth", "9", "--format", "svg", "-o", "x.dxf"], "--format svg", id="rack-svg-in-dxf"
    ),
    pytest.param(
        ["gear", "-z", "60", "--spokes", "1", "--hub", "20", "--rim", "5"],
        "a single spoke cannot hold the hub",
        id="one-spoke",
    ),
]


@pytest.mark.parametrize(("args", "message"), DOES_NOTHING)
def test_an_option_that_does_nothing_is_a_usage_error(tmp_path: Path, args: list[str], message: str) -> None:
    if "-o" not in args and args[0] != "info":
        args = [*args, "-o", "out.svg"]
    code, out, err, _ = run(args[0], "-m", "2", *args[1:], cwd=tmp_path)
    assert code == 2, err
    assert out == ""
    (line,) = err.strip().splitlines()
    assert line.startswith("Error: ") and message in line, line
    assert list(tmp_path.iterdir()) == []


DOES_SOMETHING = [
    pytest.param(["gear", "-z", "20", "--fillet", "0.3"], id="fillet-auto-root"),
    pytest.param(["gear", "-z", "20", "--fillet", "0.3", "--root", "arc"], id="fillet-arc"),
    pytest.param(["gear", "-z", "20", "--rack-tip-radius", "0.3", "--root", "generated"], id="tip-generated"),
    pytest.param(["gear", "-z", "20", "--rack-tip-radius", "0.3"], id="tip-auto-root"),
    pytest.param(
        ["pair", "-z", "20", "--mate", "40", "--internal", "--root", "generated"], id="pair-ring-generated"
    ),
    pytest.param(["gear", "-z", "60", "--spokes", "2", "--hub", "20", "--rim", "5"], id="two-spokes"),
    pytest.param(
        ["gear", "-z", "60", "--holes", "3", "--hole-diameter", "4", "--hole-circle", "40"], id="holes"
    ),
    pytest.param(["gear", "-z", "20", "--format", "dxf", "-o", "x.txt"], id="dxf-in-txt"),
    pytest.param(["gear", "-z", "20", "--format", "dxf", "-o", "x.dxf"], id="dxf-in-dxf"),
]


@pytest.mark.parametrize("args", DOES_SOMETHING)
def test_the_same_options_where_they_do_something(tmp_path: Path, args: list[str]) -> None:
    if "-o" not in args:
        args = [*args, "-o", "out.svg"]
    code, _, err, _ = run(args[0], "-m", "2", *args[1:], cwd=tmp_path)
    assert code == 0, err
    assert len(list(tmp_path.iterdir())) == 1


@pytest.mark.parametrize(
    "teeth",
    [["-z", "20"], ["--teeth", "20"]],
    ids=["short", "long"],
)
def test_rack_takes_its_tooth_count_as_every_command_does(teeth: list[str]) -> None:
    """-z/--teeth, as gear, pair, info and accuracy take it; the two give the same bytes."""
    runner = CliRunner()
    result = runner.invoke(cli, ["rack", "-m", "2", *teeth, "-o", "-"])
    assert result.exit_code == 0, result.output
    long = runner.invoke(cli, ["rack", "-m", "2", "--teeth", "20", "-o", "-"])
    assert result.stdout_bytes == long.stdout_bytes
