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


def test_quick_start_has_exactly_the_two_commands() -> None:
    quick = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```sh\n(.*?)```", quick, flags=re.S)
    assert [b.strip() for b in blocks] == [
        "python3 -m pip install . && gearsvg gear -m 3 -z 17 -a 25 -o gear.svg",
        "python3 -m pip install '.[test]' && python3 -m pytest",
    ]


def test_ci_runs_the_readme_test_command() -> None:
    ci = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    assert "python3 -m pip install '.[test]'" in ci


@pytest.mark.parametrize("command", gearsvg_commands())
def test_readme_command_runs(command: str, tmp_path: Path) -> None:
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    args = shlex.split(command.split(" > ", 1)[0])
    # Files that a command reads (samples/batch.toml) are the repository's, as when it is run
    # from the repository's root; what it writes goes to the empty folder.
    for arg in args[1:]:
        source = ROOT / arg
        if not arg.startswith("-") and not Path(arg).is_absolute() and source.is_file():
            (tmp_path / arg).parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(source, tmp_path / arg)
    r = subprocess.run(
        [sys.executable, "-m", "gearsvg", *args[1:]], cwd=tmp_path, env=env, capture_output=True, timeout=120
    )
    assert r.returncode == 0, r.stderr.decode()


def test_readme_pictures_exist_and_their_commands_are_cases() -> None:
    cases = (ROOT / "samples" / "cases.txt").read_text(encoding="utf-8")
    pictures = re.findall(r"!\[[^]]*\]\(samples/([\w-]+)\.svg\) \| `gearsvg ([^`]*)`", README)
    assert len(pictures) >= 10
    for name, cmd in pictures:
        assert (ROOT / "samples" / f"{name}.svg").exists()
        args = cmd.rsplit(" -o ", 1)[0]
        assert re.search(rf"^{re.escape(name)}\s+\S+\s+{re.escape(args)}\s*$", cases, flags=re.M), name
