"""tests/programs.py: a missing program skips its tests, once per program in the summary, with
the command that installs it; under CI=true it fails them.

Each scenario is one real pytest run, in its own process, of a small test file that requires
every program twice, with a PATH that holds none of them (or only a stand-in), and an empty
LOCPATH, which hides the system's installed locales.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.programs import COMMA_LOCALE, INSTALL_ALL, PACKAGES

ROOT = Path(__file__).resolve().parent.parent

#: Every requirement that a bare PATH can hide (Debian's python3 and its lxml lie outside it).
HIDDEN = [name for name in PACKAGES if name != "python3-lxml"]

USES = f"""
import pytest
from tests.programs import require

@pytest.mark.parametrize("name", {HIDDEN!r})
@pytest.mark.parametrize("k", [1, 2])
def test_uses_it(k, name):
    print("found:", name, require(name))
"""


def pytest_run(tmp_path: Path, ci: bool, stand_in: bool = False, **env: str) -> str:
    """The output of ``pytest -ra`` over USES; ``stand_in``: an rsvg-convert on the PATH."""
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "test_uses.py").write_text(USES)
    bare = tmp_path / "bin"  # a PATH without any of the programs
    bare.mkdir()
    if stand_in:
        (bare / "rsvg-convert").write_text("#!/bin/sh\n")
        (bare / "rsvg-convert").chmod(0o755)
    (tmp_path / "no-locales").mkdir()
    e = {k: v for k, v in os.environ.items() if k not in ("CI", "GEARSVG_CHROMIUM")}
    e.update(PATH=str(bare), PYTHONPATH=str(ROOT), LOCPATH=str(tmp_path / "no-locales"), **env)
    if ci:
        e["CI"] = "true"
    r = subprocess.run(
        [sys.executable, "-m", "pytest", "-ra", "-s", "-p", "no:cacheprovider", "-p", "no:xdist", folder],
        cwd=folder,
        env=e,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode in (0, 1), r.stdout + r.stderr
    return r.stdout


@pytest.fixture(scope="module")
def local(tmp_path_factory: pytest.TempPathFactory) -> str:
    return pytest_run(tmp_path_factory.mktemp("local"), ci=False)


@pytest.fixture(scope="module")
def ci(tmp_path_factory: pytest.TempPathFactory) -> str:
    return pytest_run(tmp_path_factory.mktemp("ci"), ci=True)


def summary(out: str, word: str) -> list[str]:
    return [ln for ln in out.splitlines() if ln.startswith(word + " ")]


def test_the_bare_path_hides_every_program(local: str) -> None:
    assert f"{2 * len(HIDDEN)} skipped" in local, local
    assert len(summary(local, "SKIPPED")) == len(HIDDEN), local


@pytest.mark.parametrize("name", HIDDEN)
def test_a_missing_program_skips_once_in_the_summary(name: str, local: str) -> None:
    """One summary line per program, for both of its tests, with the reason and the command."""
    install = f"; install: apt-get install {PACKAGES[name]}"
    mine = [ln for ln in summary(local, "SKIPPED") if ln.endswith(install)]
    assert len(mine) == 1, summary(local, "SKIPPED")
    what = "not installed, and no localedef on PATH" if name == COMMA_LOCALE else "not found on PATH"
    assert re.match(rf"SKIPPED \[2\] \S*programs\.py:\d+: {re.escape(name)} {what}", mine[0]), mine


@pytest.mark.parametrize("name", HIDDEN)
def test_a_missing_program_fails_under_ci(name: str, ci: str) -> None:
    assert f"{2 * len(HIDDEN)} failed" in ci, ci
    install = f"install: apt-get install {PACKAGES[name]} (CI is set: every consumer must run)"
    assert sum(install in ln for ln in summary(ci, "FAILED")) == 2, summary(ci, "FAILED")


@pytest.mark.parametrize("under_ci", [False, True], ids=["local", "ci"])
def test_a_program_on_the_path_or_in_gearsvg_chromium_is_used(under_ci: bool, tmp_path: Path) -> None:
    chromium = tmp_path / "my-chromium"
    chromium.write_text("#!/bin/sh\n")
    chromium.chmod(0o755)
    out = pytest_run(tmp_path, ci=under_ci, stand_in=True, GEARSVG_CHROMIUM=str(chromium))
    assert f"found: rsvg-convert {tmp_path / 'bin' / 'rsvg-convert'}" in out, out
    assert f"found: chromium {chromium}" in out, out
    assert "4 passed" in out, out


def test_a_gearsvg_chromium_that_cannot_run_is_missing(tmp_path: Path) -> None:
    chromium = tmp_path / "my-chromium"
    chromium.write_text("#!/bin/sh\n")  # not executable
    out = pytest_run(tmp_path, ci=False, GEARSVG_CHROMIUM=str(chromium))
    reason = f"GEARSVG_CHROMIUM={chromium} is not an executable; install: apt-get install chromium"
    assert any(ln.endswith(reason) and "SKIPPED [2]" in ln for ln in summary(out, "SKIPPED")), out


def test_the_manual_gives_the_one_install_command() -> None:
    assert INSTALL_ALL == "apt-get install librsvg2-bin inkscape librecad python3-lxml chromium locales"
    development = (ROOT / "docs" / "development.md").read_text(encoding="utf-8")
    assert INSTALL_ALL in development
