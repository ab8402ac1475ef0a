"""cli/options.py: every option declared once, and --help that a newcomer can read."""

from __future__ import annotations

import re
from pathlib import Path

import click
import pytest

from gearsvg.cli import cli
from gearsvg.cli.options import OPTIONS
from gearsvg.cli.types import Bounded, Pair2, Shift
from gearsvg.limits import LIMITS

ROOT = Path(__file__).resolve().parent.parent
COMMANDS = sorted(cli.commands)


def options_of(name: str) -> list[click.Option]:
    return [p for p in cli.commands[name].params if isinstance(p, click.Option)]


def help_of(name: str, param: click.Option) -> str:
    ctx = click.Context(cli.commands[name], info_name=name)
    record = param.get_help_record(ctx)
    assert record is not None
    return " ".join(record[1].split())


def long_name(param: click.Option) -> str:
    return next(o for o in param.opts if o.startswith("--"))


def test_no_option_is_declared_outside_options_py() -> None:
    """Every option is an Opt of options.py's OPTIONS table; the one click.option call that
    makes them all is Opt.decorator, in types.py with the other click machinery."""
    for path in (ROOT / "gearsvg" / "cli").glob("*.py"):
        text = path.read_text(encoding="utf-8")
        if path.name == "types.py":
            assert text.count("click.option(") == 1
        else:
            assert "click.option(" not in text, path.name
    assert (
        "Opt("
        not in (ROOT / "gearsvg" / "cli" / "types.py").read_text(encoding="utf-8").split("class Opt")[0]
    )


@pytest.mark.parametrize("command", COMMANDS)
def test_every_option_comes_from_the_table(command: str) -> None:
    for param in options_of(command):
        if long_name(param) in ("--help", "--version"):
            continue
        assert long_name(param)[2:] in OPTIONS, long_name(param)


@pytest.mark.parametrize("command", COMMANDS)
def test_every_numeric_option_shows_its_range_from_limits(command: str) -> None:
    checked = 0
    for param in options_of(command):
        t = param.type
        if isinstance(t, (Bounded, Pair2)):
            key = t.key
        elif isinstance(t, Shift):
            key = "shift"
        else:
            continue
        assert f"allowed: {LIMITS[key].describe()}" in help_of(command, param) or (
            f"allowed: each {LIMITS[key].describe()}" in help_of(command, param)
        ), long_name(param)
        checked += 1
    assert checked or command == "batch"


def test_gear_help_starts_with_the_required_module_and_teeth() -> None:
    from click.testing import CliRunner

    out = CliRunner().invoke(cli, ["gear", "--help"], terminal_width=100).output
    # The options' list starts at its first heading ("Required:", gearsvg.cli.helpfmt).
    listed = re.split(r"^(?:Options|Required):$", out, maxsplit=1, flags=re.M)[1]
    opts = re.findall(r"^  (-\w, --[\w-]+|--[\w-]+)", listed, flags=re.M)
    assert opts[:2] == ["-m, --module", "-z, --teeth"]


@pytest.mark.parametrize(
    ("command", "first"),
    [
        ("pair", ["--module", "--teeth", "--mate"]),
        ("planetary", ["--module", "--sun", "--ring", "--planets"]),
        ("rack", ["--module", "--teeth"]),
        ("info", ["--module", "--teeth"]),
        ("accuracy", ["--module", "--teeth"]),
    ],
)
def test_every_command_starts_with_what_it_needs(command: str, first: list[str]) -> None:
    assert [long_name(p) for p in options_of(command)][: len(first)] == first


@pytest.mark.parametrize("command", ["gear", "pair", "info", "accuracy"])
def test_root_explains_each_form(command: str) -> None:
    (root,) = [p for p in options_of(command) if long_name(p) == "--root"]
    text = help_of(command, root)
    for form in ("arc:", "generated:", "auto:"):
        assert form in text


def test_chord_tolerance_is_another_name_for_tolerance() -> None:
    (param,) = [p for p in options_of("gear") if long_name(p) == "--chord-tolerance"]
    text = help_of("gear", param)
    assert "first version" not in text
    assert "another name for --tolerance" in text


@pytest.mark.parametrize("command", ["gear", "pair", "planetary", "rack"])
@pytest.mark.parametrize("name", ["--stroke", "--mark-color"])
def test_colours_show_a_colour_metavar(command: str, name: str) -> None:
    (param,) = [p for p in options_of(command) if long_name(p) == name]
    ctx = click.Context(cli.commands[command], info_name=command)
    record = param.get_help_record(ctx)
    assert record is not None and record[0] == f"{name} COLOUR"


def test_defaults_in_help_come_from_the_named_constants() -> None:
    from gearsvg.limits import DEFAULT_BACKLASH_PER_MODULE, ISO53_DEDENDUM, ISO53_RACK_TIP, STANDARD_FILLET

    by_name = {long_name(p): p for p in options_of("pair")}
    assert f"default: {DEFAULT_BACKLASH_PER_MODULE}·m" in help_of("pair", by_name["--backlash"])
    assert f"default: {ISO53_RACK_TIP}," in help_of("pair", by_name["--rack-tip-radius"])
    by_name = {long_name(p): p for p in options_of("gear")}
    assert f"default: {ISO53_DEDENDUM};" in help_of("gear", by_name["--dedendum"])
    assert f"default: {STANDARD_FILLET}," in help_of("gear", by_name["--fillet"])


@pytest.mark.parametrize(
    ("args", "missing"),
    [
        (["gear", "-m", "1"], "'-z' / '--teeth'"),
        (["pair", "-m", "1", "-z", "12"], "'--mate'"),
        (["planetary", "-m", "1"], "'--sun'"),
    ],
)
def test_a_required_option_left_out_is_a_usage_error(args: list[str], missing: str) -> None:
    from tests.conftest import run

    r = run(*args)
    assert r.code == 2
    assert f"Missing option {missing}" in r.err
