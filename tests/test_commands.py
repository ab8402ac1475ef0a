"""The commands of gearsvg.cli declare what they take: no callback takes ``**kwargs``, and no
module of gearsvg.cli pops values from a keyword dict."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

from gearsvg.cli import cli

CLI = Path(__file__).resolve().parent.parent / "gearsvg" / "cli"


@pytest.mark.parametrize("name", sorted(cli.commands), ids=str)
def test_a_command_s_callback_names_its_parameters(name: str) -> None:
    callback = cli.commands[name].callback
    assert callback is not None
    kinds = {p.kind for p in inspect.signature(callback).parameters.values()}
    assert inspect.Parameter.VAR_KEYWORD not in kinds
    assert inspect.Parameter.VAR_POSITIONAL not in kinds


def pops(path: Path) -> list[int]:
    """The lines of ``path`` that call ``kw.pop(...)`` on a dict called kw or kwargs."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return [
        node.lineno
        for node in ast.walk(tree)
        if isinstance(node, ast.Call)
        and isinstance(node.func, ast.Attribute)
        and node.func.attr == "pop"
        and isinstance(node.func.value, ast.Name)
        and node.func.value.id in ("kw", "kwargs")
    ]


@pytest.mark.parametrize("path", sorted(CLI.glob("*.py")), ids=lambda p: p.name)
def test_no_command_pops_its_options_from_a_dict(path: Path) -> None:
    assert pops(path) == []
