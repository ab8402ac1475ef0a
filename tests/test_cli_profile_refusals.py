"""gearsvg.cli.profile: what each tooth system refuses, and every role ending cleanly.

Each refusal is exit 2 with one line naming the option, and writes nothing; every role of
every count of teeth draws, reports or refuses in one line, never with an internal error.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.conftest import run

REFUSALS = [
    pytest.param(
        ["gear", "-m", "1", "-z", "40", "--addendum-form", "ogive"],
        "--addendum-form applies to --profile cycloidal",
        id="form-involute",
    ),
    pytest.param(
        ["gear", "--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8", "--addendum-form", "exact"],
        "--addendum-form applies to --profile cycloidal",
        id="form-lantern",
    ),
    pytest.param(
        ["gear", "--profile", "cycloidal", "-m", "1", "-z", "8", "--mate", "60", "--addendum-form", "ogive"],
        "addendum-form applies to a cycloidal wheel: the 8-leaf pinion's addendum is its BS 978-2 profile's",
        id="form-pinion",
    ),
    pytest.param(
        ["info", "-m", "1", "-z", "20", "--addendum-form", "exact"],
        "--addendum-form applies to --profile cycloidal",
        id="form-info-involute",
    ),
    pytest.param(
        ["gear", "-m", "1", "-z", "20", "--role", "wheel"],
        "--role applies to --profile cycloidal or lantern",
        id="role-involute",
    ),
    pytest.param(
        ["gear", "--profile", "cycloidal", "-m", "1", "-z", "20", "--mate", "8", "--pin-diameter", "1"],
        "--pin-diameter applies to --profile lantern",
        id="pins-cycloidal",
    ),
    pytest.param(
        ["pair", "--profile", "cycloidal", "-m", "1", "-z", "20", "--mate", "8", "--plates", "2"],
        "--plates applies to --profile lantern",
        id="plates-cycloidal",
    ),
    pytest.param(
        ["gear", "--profile", "cycloidal", "-m", "1", "-z", "20", "--mate", "8", "-a", "25"],
        "--pressure-angle applies to involute gears, not to --profile cycloidal",
        id="pressure-angle-cycloidal",
    ),
    pytest.param(
        ["gear", "--profile", "lantern", "-m", "1", "-z", "20"],
        "--profile lantern needs --mate",
        id="no-mate",
    ),
    pytest.param(
        ["gear", "-m", "1", "-z", "20", "--mate", "8"],
        "--mate applies to --profile cycloidal or lantern",
        id="mate-involute",
    ),
    pytest.param(
        ["info", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8", "--role", "wheel"],
        "--role applies to `gear`; info --mate reports both gears",
        id="role-info",
    ),
    pytest.param(
        ["accuracy", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8", "--plot", "x.svg"],
        "--plot draws the involute's deviation; give --profile involute",
        id="plot-cycloidal",
    ),
    pytest.param(
        ["accuracy", "-m", "1", "-z", "60", "--mate", "8"],
        "--mate applies to --profile cycloidal or lantern",
        id="accuracy-mate-involute",
    ),
]


REFUSALS += [
    pytest.param(
        ["gear", "--profile", "cycloidal", "-m", "1", "-z", "8", "--mate", "60", "--role", "wheel"],
        "role wheel: the wheel of 8 teeth is smaller than its pinion of 60 leaves (ratio 0.1333)",
        id="wheel-smaller-than-its-pinion",
    ),
]


@pytest.mark.parametrize(("args", "message"), REFUSALS)
def test_options_of_another_system_are_refused(tmp_path: Path, args: list[str], message: str) -> None:
    """Exit 2, one line naming the option, and no file."""
    r = run(*args, "-o", "x.svg", cwd=tmp_path) if args[0] in ("gear", "pair") else run(*args, cwd=tmp_path)
    assert r.code == 2
    assert message in r.err
    assert len(r.err.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


EVERY_ROLE = [
    ["gear", "--profile", "cycloidal", "-m", "0.8", "-z", "8", "--mate", "60", "--role", "pinion"],
    ["gear", "--profile", "cycloidal", "-m", "1", "-z", "20", "--mate", "20"],
    ["gear", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8", "--role", "pinion"],
    ["gear", "--profile", "lantern", "-m", "1", "-z", "8", "--mate", "40", "--role", "wheel"],
    ["gear", "--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8", "--role", "pinion"],
    ["pair", "--profile", "cycloidal", "-m", "0.8", "-z", "8", "--mate", "60"],
    ["pair", "--profile", "cycloidal", "-m", "1", "-z", "20", "--mate", "20"],
    ["pair", "--profile", "lantern", "-m", "1", "-z", "8", "--mate", "40"],
    ["info", "--profile", "lantern", "-m", "1", "-z", "8", "--mate", "40"],
    ["info", "--profile", "cycloidal", "-m", "1", "-z", "8", "--mate", "60", "--json"],
    ["accuracy", "--profile", "lantern", "-m", "1", "-z", "8", "--mate", "40"],
    ["accuracy", "--profile", "cycloidal", "-m", "1", "-z", "8", "--mate", "60", "--json"],
]


@pytest.mark.parametrize(
    "args", EVERY_ROLE, ids=lambda a: "-".join([a[0], a[2], a[6], a[8], *a[10:]]).replace("--", "")
)
def test_every_role_ends_cleanly(tmp_path: Path, args: list[str]) -> None:
    """Any role for any counts (a pinion with more leaves than its wheel, a lantern disc in
    accuracy): a drawing, a report or a one-line refusal, never an internal error (an 8-tooth
    wheel for 60 leaves once failed an assertion, a lantern disc's accuracy an attribute)."""
    out = ["-o", "x.svg"] if args[0] in ("gear", "pair") else []
    r = run(*args, *out, cwd=tmp_path)
    assert r.code in (0, 1, 2)
    assert "internal error" not in r.err and "Traceback" not in r.err
    if r.code:
        assert len(r.err.strip().splitlines()) == 1


CYCLOIDAL_WHEEL = ["gear", "--profile", "cycloidal", "-m", "1", "-z", "60", "--mate", "8"]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            [*CYCLOIDAL_WHEEL, "--fit", "minimax"],
            "--fit applies to involute gears, not to --profile cycloidal",
        ),
        (
            [*CYCLOIDAL_WHEEL, "-a", "20"],
            "--pressure-angle applies to involute gears, not to --profile cycloidal",
        ),
        (
            [*CYCLOIDAL_WHEEL, "--root", "auto"],
            "--root applies to involute gears, not to --profile cycloidal",
        ),
        (["gear", "-m", "1", "-z", "20", "--plates", "1"], "--plates applies to --profile lantern"),
        (
            ["pair", "-m", "1", "-z", "20", "--mate", "30", "--plates", "1"],
            "--plates applies to --profile lantern",
        ),
    ],
    ids=[
        "fit-cycloidal",
        "pressure-angle-cycloidal",
        "root-cycloidal",
        "plates-involute-gear",
        "plates-involute-pair",
    ],
)
def test_another_systems_option_at_its_default_value_is_refused_too(
    tmp_path: Path, args: list[str], message: str
) -> None:
    """Given is given, whatever its value: it would do nothing all the same."""
    r = run(*args, "-o", "x.svg", cwd=tmp_path)
    assert r.code == 2, r.err
    assert message in r.err and len(r.err.strip().splitlines()) == 1
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize(
    ("keys", "message"),
    [
        (
            'profile = "cycloidal"\nteeth = 60\nmate = 8\nfit = "minimax"\n',
            "--fit applies to involute gears, not to --profile cycloidal",
        ),
        ("teeth = 20\nplates = 1\n", "--plates applies to --profile lantern"),
    ],
    ids=["fit-cycloidal", "plates-involute"],
)
def test_a_batch_key_of_another_system_at_its_default_value_is_refused(
    tmp_path: Path, keys: str, message: str
) -> None:
    """A key the table holds is given, whatever its value (messages name keys, not options)."""
    (tmp_path / "parts.toml").write_text(f'[[gear]]\noutput = "g.svg"\nmodule = 1\n{keys}', encoding="utf-8")
    r = run("batch", "parts.toml", cwd=tmp_path)
    assert r.code == 2, r.err
    assert f"gear[1]: {message.replace('--', '')}" in r.err, r.err
    assert not (tmp_path / "g.svg").exists()
