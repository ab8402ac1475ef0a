"""gearsvg.cli.info: a gear's dimensions, or a pair's mesh, as a table or JSON."""

from __future__ import annotations

import json

import pytest

from tests.conftest import run
from tests.oracle import working_center_distance


def test_the_table_names_each_dimension_with_its_unit() -> None:
    r = run("info", "-m", "3", "-z", "17", "-a", "25")
    assert r.code == 0, r.err
    assert "pitch diameter" in r.out and "51 mm" in r.out and "pressure angle" in r.out and "25°" in r.out


@pytest.mark.parametrize(
    ("args", "key", "value"),
    [
        (["-m", "3", "-z", "17"], "pitch_diameter_mm", 51.0),
        (["-m", "5", "-z", "42", "--internal"], "kind", "internal (ring)"),
        (["-m", "2", "-z", "30"], "tip_diameter_mm", 64.0),
    ],
    ids=["pitch", "ring", "tip"],
)
def test_json(args: list[str], key: str, value: object) -> None:
    r = run("info", *args, "--json")
    assert r.code == 0, r.err
    assert json.loads(r.out)[key] == value


def test_a_pair_prints_its_mesh() -> None:
    r = run("info", "-m", "5", "-z", "24", "--mate", "52", "--json")
    doc = json.loads(r.out)
    assert set(doc) == {"pinion", "mate", "mesh", "warnings"}
    # The exact backlash equation (tests/oracle.py), not the first-order 190 + jt/(2·tan φ).
    a = working_center_distance(5.0, 24, 52, 20.0, jt=0.2)
    assert doc["mesh"]["center_distance_mm"] == pytest.approx(a, abs=1e-6)


@pytest.mark.parametrize(
    ("args", "text"),
    [
        (
            ["-m", "1", "-z", "24", "--mate", "36", "--internal", "-a", "14.5"],
            "involute interference: the ring's",
        ),
        (
            ["--profile", "lantern", "-m", "1", "-z", "30", "--mate", "6", "--backlash", "0"],
            "wheel: contact ratio",
        ),
        (["-m", "1", "-z", "6"], "undercut: the gear (6 teeth"),
    ],
    ids=["involute-mate", "lantern-mate", "alone"],
)
def test_warnings_go_to_standard_error_as_every_command_gives_them(args: list[str], text: str) -> None:
    """``Warning: ...`` lines on standard error, the table alone on standard output."""
    r = run("info", *args)
    assert r.code == 0, r.err
    lines = r.err.strip().splitlines()
    assert lines and all(line.startswith("Warning: ") for line in lines), r.err
    assert any(text in line for line in lines), r.err
    assert "arning" not in r.out


@pytest.mark.parametrize(
    ("teeth", "mate", "headings"),
    [
        ("12", "12", ["wheel (drives)", "driven wheel"]),
        ("60", "8", ["wheel (drives)", "pinion"]),
    ],
    ids=["equal-counts", "wheel-and-pinion"],
)
def test_a_cycloidal_pairs_headings_are_its_gears_kinds(teeth: str, mate: str, headings: list[str]) -> None:
    """Each gear is headed by what it is: two gears of one count are both wheels."""
    r = run("info", "--profile", "cycloidal", "-m", "0.5", "-z", teeth, "--mate", mate)
    assert r.code == 0, r.err
    blocks = [b.splitlines() for b in r.out.strip().split("\n\n")]
    assert [b[0] for b in blocks[:2]] == headings
    for block, heading in zip(blocks, headings, strict=False):
        role = heading.removesuffix(" (drives)").split()[-1]
        kind = next(line for line in block if line.startswith("kind"))
        assert kind.endswith(f"cycloidal {role}"), (heading, kind)


@pytest.mark.parametrize(
    ("args", "backlash"),
    [
        (["--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8", "--backlash", "0"], "0 mm"),
        (["--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"], "0.4166 mm"),
    ],
    ids=["zero-is-zero", "none-is-the-standards"],
)
def test_info_reports_the_backlash_that_pair_draws(args: list[str], backlash: str) -> None:
    """--backlash 0 is no backlash, as pair draws it (and warns of the collision), not the default."""
    r = run("info", *args)
    assert r.code == 0, r.err
    row = next(line for line in r.out.splitlines() if line.startswith("backlash "))
    assert row.split(None, 1)[1].strip() == backlash


def test_infos_backlash_default_says_what_a_gear_alone_gets() -> None:
    r = run("info", "--help")
    assert "0 alone, as gear draws it; with --mate 0.04·m" in " ".join(r.out.split())


@pytest.mark.parametrize(
    ("command", "extra"),
    [("info", []), ("pair", ["--backlash", "0.1", "-o", "-"])],
    ids=["info", "pair"],
)
def test_a_wheel_driven_by_an_equal_wheel_is_not_said_to_be_driven_by_a_pinion(
    command: str, extra: list[str]
) -> None:
    """Two cycloidal wheels of one count: the driver is named a wheel in the warning too."""
    r = run(command, "--profile", "cycloidal", "-m", "0.5", "-z", "12", "--mate", "12", *extra)
    driven = [line for line in r.err.splitlines() if "wheel is driven by" in line]
    assert driven, r.err
    assert all("pinion" not in line.split("driven by", 1)[1].split(":")[0] for line in driven), driven
    assert any("driven by an equal 12-tooth wheel" in line for line in driven), driven
