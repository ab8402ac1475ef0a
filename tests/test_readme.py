"""The README's commands work exactly as written."""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import subprocess_env

ROOT = Path(__file__).resolve().parent.parent
README = (ROOT / "README.md").read_text(encoding="utf-8")


def shell_blocks() -> list[str]:
    return re.findall(r"```sh\n(.*?)```", README, flags=re.S)


def gearsvg_commands() -> list[str]:
    out = []
    for block in shell_blocks():
        for line in block.splitlines():
            line = line.split(" #", 1)[0].strip()
            if line.startswith("gearsvg "):
                out.append(line)
    return out


VENV = "python3 -m venv .venv && . .venv/bin/activate && "
QUICK_DRAW = VENV + "python3 -m pip install . && gearsvg gear -m 3 -z 17 -a 25 -o gear.svg"
QUICK_TEST = VENV + "python3 -m pip install '.[test]' && python3 -m pytest"

#: Debian's own Python, which PEP 668 marks as externally managed.
SYSTEM_PYTHON = Path("/usr/bin/python3")


def test_quick_start_has_exactly_the_two_commands() -> None:
    quick = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```sh\n(.*?)```", quick, flags=re.S)
    assert [b.strip() for b in blocks] == [QUICK_DRAW, QUICK_TEST]


def test_ci_runs_the_readme_test_command() -> None:
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "python3 -m pip install '.[test]'" in ci


@pytest.mark.parametrize("command", gearsvg_commands())
def test_readme_command_runs(command: str, tmp_path: Path) -> None:
    args = shlex.split(command.split(" > ", 1)[0])
    # Files that a command reads (samples/batch.toml) are the repository's, as when it is run
    # from the repository's root; what it writes goes to the empty folder.
    for arg in args[1:]:
        source = ROOT / arg
        if not arg.startswith("-") and not Path(arg).is_absolute() and source.is_file():
            (tmp_path / arg).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, tmp_path / arg)
    r = subprocess.run(
        [sys.executable, "-m", "gearsvg", *args[1:]],
        cwd=tmp_path,
        env=subprocess_env(),
        capture_output=True,
        timeout=120,
    )
    assert r.returncode == 0, r.stderr.decode()


def prose_commands() -> list[str]:
    """The ``gearsvg …`` code spans of the README's prose, outside its shell blocks, that are
    whole commands: no placeholder (FILE.toml, N, COMMAND), no redirection, and none of the
    Performance table's 1000 to 10000 teeth (the benchmark draws those)."""
    prose = re.sub(r"```.*?```", "", README, flags=re.S)
    out = []
    for span in re.findall(r"`(gearsvg [^`\n]+)`", prose):
        if re.search(r"\b[A-Z]+\b|>|\[", span) or re.search(r"-z (1000|3000|10000) ", span):
            continue
        if span not in out:
            out.append(span)
    return out


@pytest.mark.parametrize("command", prose_commands())
def test_readme_prose_command_gives_a_clean_answer(command: str, tmp_path: Path) -> None:
    """Each command quoted in the prose runs to a clean end: it draws, prints, or refuses in one
    line (some are quoted as refusals, some as fragments of a command); none crashes.  `gear
    --profile cycloidal` once failed with an internal error that no shell block ran into."""
    from tests.conftest import run

    r = run(*shlex.split(command)[1:], cwd=tmp_path)
    assert r.code in (0, 1, 2), r.err
    assert "internal error" not in r.err and "Traceback" not in r.err
    if r.code:
        assert len(r.err.strip().splitlines()) == 1, r.err


def test_readme_pictures_exist_and_their_commands_are_cases() -> None:
    cases = (ROOT / "samples" / "cases.txt").read_text(encoding="utf-8")
    pictures = re.findall(r"!\[[^]]*\]\(samples/([\w-]+)\.svg\) \| `gearsvg ([^`]*)`", README)
    assert len(pictures) >= 10
    for name, cmd in pictures:
        assert (ROOT / "samples" / f"{name}.svg").exists()
        args = cmd.rsplit(" -o ", 1)[0]
        assert re.search(rf"^{re.escape(name)}\s+\S+\s+{re.escape(args)}\s*$", cases, flags=re.M), name


# --------------------------------------------------------------------------- the commands' docs


def command_sections() -> dict[str, str]:
    """The README's "### `name`" sections, by command: those under "## Commands", and a
    command's own in a top-level section of its own ("## Cycloidal drives"); each runs to the
    next heading of its level or above."""
    out: dict[str, str] = {}
    for top in re.split(r"^## ", README, flags=re.M)[1:]:
        parts = re.split(r"^### `([\w-]+)`.*$", top, flags=re.M)
        for name, text in zip(parts[1::2], parts[2::2], strict=True):
            out[name] = re.split(r"^#{1,3} ", text, flags=re.M)[0]
    return out


def documents(section: str, option: str) -> bool:
    """Whether the section's prose or tables (not its example commands) name the option in
    code, as in `--mate Z2` or `--holes N --hole-diameter D`."""
    prose = re.sub(r"```.*?```", "", section, flags=re.S)
    spans = re.findall(r"`([^`\n]+)`", prose)
    return any(re.search(rf"(?<![\w-]){re.escape(option)}(?![\w-])", s) for s in spans)


def walk_commands() -> list[tuple[str, list[str]]]:
    import click

    from gearsvg.cli import cli

    out = []
    for name, command in sorted(cli.commands.items()):
        longs = [
            next(o for o in p.opts if o.startswith("--"))
            for p in command.params
            if isinstance(p, click.Option) and any(o.startswith("--") for o in p.opts)
        ]
        out.append((name, [o for o in longs if o != "--help"]))
    return out


def test_every_command_has_a_section() -> None:
    sections = command_sections()
    for name, _ in walk_commands():
        assert name in sections, name


@pytest.mark.parametrize(("command", "longs"), walk_commands(), ids=[c for c, _ in walk_commands()])
def test_every_option_is_documented(command: str, longs: list[str]) -> None:
    """Each option's long name is in its command's section, or in gear's where gear has it too
    (the options that every drawing command shares are documented once, there)."""
    sections = command_sections()
    gear = dict(walk_commands())["gear"]
    missing = [
        o
        for o in longs
        if not documents(sections[command], o) and not (o in gear and documents(sections["gear"], o))
    ]
    assert not missing, f"{command}: {missing}"


def test_quick_start_works_where_pip_refuses_to_install(tmp_path: Path) -> None:
    """On a Python marked externally managed (PEP 668), plain `pip install .` stops;
    the Quick start's first command, run as written in a fresh copy of the tree, draws the gear."""
    if not (
        SYSTEM_PYTHON.exists() and list(SYSTEM_PYTHON.parent.parent.glob("lib/python3*/EXTERNALLY-MANAGED"))
    ):
        pytest.skip("no externally managed /usr/bin/python3 here (Debian's python3)")
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    tree = tmp_path / "gearsvg"
    for name in files.split():
        (tree / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(ROOT / name, tree / name)
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "python3").symlink_to(SYSTEM_PYTHON)
    # Nothing of this run's environment: no PYTHONPATH to the tree, no active venv.
    env = {k: v for k, v in os.environ.items() if not k.startswith(("VIRTUAL_ENV", "PYTHON", "PIP_"))}
    env["PATH"] = f"{bin_dir}:/usr/bin:/bin"
    refused = subprocess.run(
        ["bash", "-c", "python3 -m pip install --dry-run ."],
        cwd=tree,
        env=env,
        capture_output=True,
        text=True,
    )
    assert refused.returncode != 0 and "externally-managed-environment" in refused.stderr
    done = subprocess.run(["bash", "-c", QUICK_DRAW], cwd=tree, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr[-2000:]
    assert (tree / "gear.svg").read_bytes().startswith(b"<?xml")
