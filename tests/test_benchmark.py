"""benchmarks/run.py runs: a smoke test of its quick mode, which checks no timing."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def benchmark(*args: str) -> list[str]:
    """The lines benchmarks/run.py prints with ``args``, once it has exited 0."""
    r = subprocess.run(
        [sys.executable, str(ROOT / "benchmarks" / "run.py"), *args],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    return r.stdout.splitlines()


@pytest.mark.slow(20)
def test_quick_benchmark_prints_its_table() -> None:
    lines = benchmark("--quick")
    assert lines[0] == "| measurement | median | beside it | target |  |"
    for needle in ("-o g.svg`", "-o g.dxf`", "`import click, svgwrite`", "`import click, ezdxf`", "`batch`"):
        assert any(needle in line for line in lines), needle
    assert any(line.startswith("| peak memory, 100 teeth, SVG |") for line in lines)
    # The train searches: the goldens' and a four-stage π search, each beside its target.
    for what in ("motion work 12", "going train 1/60", "π, 2 stages", "π, 4 stages"):
        found = [line for line in lines if line.startswith(f"| train search, {what}")]
        assert len(found) == 1 and "| CPU ≤ " in found[0], what
    # Each start-up beside its own target, and gearsvg's own import time in both runs.
    assert any("-o g.svg` |" in line and "| ≤ 1.1 × floor |" in line for line in lines)
    assert any("-o g.dxf` |" in line and "| ≤ 0.8 × floor |" in line for line in lines)
    for fmt in ("svg", "dxf"):
        own = [line for line in lines if line.startswith(f"| gearsvg's own imports, `gear … -o g.{fmt}` |")]
        assert len(own) == 1, fmt
        assert re.search(r"\| \d+\.\d ms \| \d+ gearsvg modules", own[0]), own[0]
    assert lines[-1].startswith("Machine: ")
    # Beside each work target, its measurement in CPU time too, from the same runs.
    batch = next(line for line in lines if line.startswith("| `batch`: each more"))
    assert re.search(r"CPU time: -?\d+\.\d ms, -?\d+\.\d × the document's", batch), batch
    # Its ratio from each round's own document, measured on the pace of the same round.
    assert "the median of the rounds' own ratios" in batch, batch
    svg_only = next(line for line in lines if line.startswith("|   SVG only |"))
    assert re.search(r"\| CPU time: -?\d+\.\d ms \((PASS|MISS) in CPU time\)", svg_only), svg_only
    big = next(line for line in lines if line.startswith("| `gearsvg gear -m 1 -z 100 -o big.svg` |"))
    assert re.search(r"CPU time: \d+\.\d × its \(", big), big
    growth = next(line for line in lines if line.startswith("| DXF growth:"))
    assert "CPU time: " in growth, growth
    # The DXF's growth from rounds of its own three sizes, each step per tooth beside it.
    assert ", 2 rounds of its own |" in growth, growth
    assert re.search(r"-?\d+ then -?\d+ µs per tooth \(-?\d+ then -?\d+ in CPU time\)", growth), growth
    assert sum(line.startswith("| DXF growth:") for line in lines) == 1
    assert any("a batch's atomic write" in line for line in lines)
    # Beside each target, the least that a run importing its library can take.
    for lib in ("svgwrite", "ezdxf"):
        assert any(line.startswith(f"|   the least a run importing {lib} takes:") for line in lines), lib


@pytest.mark.slow(12)
def test_startup_only_and_a_baseline_beside_it() -> None:
    lines = benchmark("--quick", "--startup", f"--baseline={ROOT}")
    assert not any("`batch`" in line or "peak memory" in line for line in lines)
    for fmt in ("svg", "dxf"):
        assert any(f"-o g.{fmt}` |" in line for line in lines), fmt
        own = f"| gearsvg's own imports, `gear … -o g.{fmt}` at {ROOT} |"
        assert any(line.startswith(own) for line in lines), fmt
    assert sum(line.startswith(f"|   the same at {ROOT} |") for line in lines) == 2
    assert lines[-1].startswith("Machine: ")


@pytest.mark.slow(10)
def test_batch_only_and_a_baseline_beside_it() -> None:
    lines = benchmark("--quick", "--batch", f"--baseline={ROOT}")
    assert not any("-o g.svg`" in line or "peak memory" in line or "train search" in line for line in lines)
    each = [line for line in lines if line.startswith("| `batch`: each more 17-tooth gear, SVG + DXF")]
    assert len(each) == 2 and each[1].startswith(
        f"| `batch`: each more 17-tooth gear, SVG + DXF (3 gears) at {ROOT} |"
    )
    assert all("× an empty ezdxf document written to memory" in line for line in each)
    assert lines[-1].startswith("Machine: ")


def _run_module():  # type: ignore[no-untyped-def]
    """benchmarks/run.py as a module (benchmarks/ is no package)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("benchmark_run", ROOT / "benchmarks" / "run.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


#: Times (s) of 1000, 3000 and 10000 teeth: a machine's two paces (a fast one, and one 1.6 ×
#: slower) and a linear cost of 39 µs a tooth (fast) above a fixed 0.2 s start.
FAST = (0.239, 0.317, 0.590)
SLOW = (0.382, 0.507, 0.944)


@pytest.mark.parametrize(
    ("rounds", "expected"),
    [
        ([FAST] * 5, 1.0),
        ([FAST, SLOW, FAST, SLOW, FAST], 1.0),
        # The medians of the sizes are 0.382, 0.317 and 0.944 s: their first step is negative,
        # no ratio at all.
        ([FAST, SLOW, FAST, SLOW, (SLOW[0], FAST[1], SLOW[2])], 1.0),
        ([(0.3, 0.3, 0.6)] * 3 + [FAST] * 2, None),  # most rounds' first step is no step at all
        ([(0.2, 0.3, 0.9)] * 5, (0.6 / 7000) / (0.1 / 2000)),
    ],
    ids=["one-pace", "alternating", "pace-changes-within-a-round", "noise", "slower-second-step"],
)
def test_growth_is_the_median_of_each_rounds_own(
    rounds: list[tuple[float, ...]], expected: float | None
) -> None:
    """The growth target's ratio: each round's own (1000, 3000 and 10000 teeth run within a
    second), then their median, so that a change of the machine's pace between rounds does not
    make a ratio of times measured at different paces."""
    run = _run_module()
    times = [list(col) for col in zip(*rounds, strict=True)]
    got = run.median_growth((1000, 3000, 10000), times)
    if expected is None:
        assert got is None
    else:
        assert got == pytest.approx(expected, abs=0.02)
