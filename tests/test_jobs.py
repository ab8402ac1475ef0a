"""gearsvg.cli.jobs: output options checked before any work, and files written atomically."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import run


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--margin", "3"], "--margin is the margin on a --sheet: give --sheet too"),
        (["--format", "dxf", "--dxf-version", "R12", "--dxf-curves", "spline"], "R12 has no SPLINE"),
        (["--tolerance", "1e-6", "--precision", "5"], "give at least 9"),
    ],
    ids=["margin-without-sheet", "r12-spline", "precision-too-coarse"],
)
def test_output_options_are_checked_before_any_work(args: list[str], message: str, tmp_path: Path) -> None:
    out = tmp_path / ("g.dxf" if "dxf" in args else "g.svg")
    r = run("gear", "-m", "2", "-z", "20", *args, "-o", str(out))
    assert r.code == 2 and message in r.err and not out.exists()


def test_a_written_file_replaces_the_old_one_whole(tmp_path: Path) -> None:
    out = tmp_path / "g.svg"
    out.write_text("old")
    assert run("gear", "-m", "2", "-z", "20", "-o", str(out)).code == 0
    assert out.read_bytes().startswith(b"<?xml") and not list(tmp_path.glob("*.tmp*"))


# --------------------------------------------------------------------------- messages


def test_render_names_the_options_of_the_command_with_dashes() -> None:
    from gearsvg.cli.jobs import render
    from gearsvg.errors import GeometryError, Notice, Opt

    n = Notice("touching", "give ", Opt("sheet"), " or ", Opt("backlash"))
    assert render(n) == "give --sheet or --backlash"
    assert render(n, frozenset({"sheet"})) == "give --sheet or backlash"
    e = GeometryError(n, (("lower", "module"), ("raise", "teeth")))
    assert render(e, frozenset({"sheet", "teeth"})) == "give --sheet or backlash; raise teeth"
    assert render(ValueError(n)) == "give --sheet or --backlash"
    assert render(ValueError("plain")) == "plain"


def test_no_hidden_state_in_the_jobs() -> None:
    """The command's options and batch's warning prefix are passed, not held in ContextVars."""
    from contextvars import ContextVar

    import gearsvg.cli.jobs as jobs

    assert not [name for name, v in vars(jobs).items() if isinstance(v, ContextVar)]


def _command_options(name: str) -> set[str]:
    import click

    from gearsvg.cli import cli

    command = cli.get_command(click.Context(cli), name)
    assert command is not None
    return {o[2:] for p in command.params for o in p.opts if o.startswith("--")}


#: Runs whose warnings or refusals name options, with the option each must name.
MESSAGES = [
    pytest.param(
        ["pair", "-m", "2", "-z", "8", "--mate", "40", "--root", "arc"],
        "allow-collision",
        id="pair-collision",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "8", "--mate", "10", "--rack", "--root", "arc"],
        "allow-collision",
        id="rack-collision",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "12", "--mate", "10", "--rack", "--backlash", "0"],
        "sheet",
        id="rack-touching",
    ),
    pytest.param(
        ["pair", "-m", "1", "-z", "10", "--mate", "12", "--plate", "--axle", "12"], "axle", id="plate-axle"
    ),
    pytest.param(
        ["gear", "-m", "2", "-z", "200", "--bore", "300", "--keyway", "auto"], "keyway", id="keyway-auto"
    ),
    pytest.param(
        ["gear", "-m", "1", "-z", "20", "--tolerance", "1e-6", "--precision", "5"],
        "precision",
        id="precision",
    ),
    pytest.param(
        ["info", "-m", "1", "-z", "24", "--mate", "36", "--internal", "-a", "14.5"], None, id="info-mate"
    ),
]


@pytest.mark.parametrize(("argv", "named"), MESSAGES)
def test_every_option_a_message_names_is_one_the_command_has(
    argv: list[str], named: str | None, tmp_path: Path
) -> None:
    """Warnings and refusals go to standard error (``Warning:``/``Error:`` lines), and every
    ``--option`` they name is an option of the command that printed them."""
    import re

    r = run(*argv, "-o", str(tmp_path / "x.svg")) if argv[0] != "info" else run(*argv)
    lines = r.err.strip().splitlines()
    assert lines and all(line.startswith(("Warning: ", "Error: ", "Usage: ", "Try ")) for line in lines), (
        r.err
    )
    assert "warning:" not in r.out
    said = set(
        re.findall(
            r"(?<![\w-])--([a-z][a-z0-9-]*)",
            "\n".join(line for line in lines if line.startswith(("Warning", "Error"))),
        )
    )
    assert said <= _command_options(argv[0]), said
    if named is not None:
        assert named in said, r.err


DRIVE = [
    "cycloidal-drive",
    "--pins",
    "11",
    "--pin-diameter",
    "5",
    "--pin-circle",
    "60",
    "--eccentricity",
    "1.5",
]


@pytest.mark.parametrize(
    ("command", "colours"),
    [
        (["gear", "-m", "2", "-z", "20", "--marks"], ["--stroke", "red", "--mark-color", "red"]),
        (["gear", "-m", "2", "-z", "20", "--marks"], ["--stroke", "red", "--mark-color", "#f00"]),
        (["gear", "-m", "2", "-z", "20", "--marks"], ["--stroke", "#FF0000", "--mark-color", "Red"]),
        (["gear", "-m", "2", "-z", "20", "--marks"], ["--stroke", "blue"]),
        (["pair", "-m", "2", "-z", "20", "--mate", "40"], ["--stroke", "red", "--mark-color", "#ff0000"]),
        (["pair", "-m", "2", "-z", "20", "--mate", "40", "--animate"], ["--stroke", "#00f"]),
        (["planetary", "-m", "1", "--sun", "20", "--ring", "60", "--planets", "4"], ["--stroke", "blue"]),
        (["rack", "-m", "2", "--teeth", "5", "--marks"], ["--stroke", "grey", "--mark-color", "gray"]),
        ([*DRIVE, "--marks"], ["--stroke", "aqua", "--mark-color", "cyan"]),
    ],
    ids=[
        "gear-same-name",
        "gear-short-hex",
        "gear-long-hex-and-capitals",
        "gear-the-default-mark-colour",
        "pair-axle-crosses",
        "pair-preview",
        "planetary-carrier-marks",
        "rack-grey-gray",
        "drive-aqua-cyan",
    ],
)
def test_marks_in_the_cut_colour_are_refused(command: list[str], colours: list[str], tmp_path: Path) -> None:
    """A laser that sorts by colour would cut the marks: refused, however the colours are spelt."""
    out = tmp_path / "x.svg"
    r = run(*command, *colours, "-o", str(out))
    assert r.code == 2, r.err
    (line,) = r.err.strip().splitlines()
    assert line.startswith("Error: --mark-color ") and "is the colour of what is cut (--stroke " in line
    assert not out.exists()


@pytest.mark.parametrize(
    "args",
    [
        ["gear", "-m", "2", "-z", "20", "--stroke", "blue"],
        ["gear", "-m", "2", "-z", "20", "--marks", "--stroke", "red", "--mark-color", "#f01"],
    ],
    ids=["no-marks-drawn", "another-colour"],
)
def test_a_stroke_apart_from_the_marks_is_taken(args: list[str]) -> None:
    r = run(*args, "-o", "-")
    assert r.code == 0, r.err


def test_a_batch_entry_with_marks_in_the_cut_colour_is_refused(tmp_path: Path) -> None:
    (tmp_path / "parts.toml").write_text(
        '[[gear]]\noutput = "g.svg"\nmodule = 2\nteeth = 20\nmarks = true\n'
        'stroke = "red"\nmark-color = "#F00"\n',
        encoding="utf-8",
    )
    r = run("batch", "parts.toml", cwd=tmp_path)
    assert r.code == 2, r.err
    assert "gear[1]: mark-color #F00 is the colour of what is cut (stroke red)" in r.err, r.err
    assert not (tmp_path / "g.svg").exists()
