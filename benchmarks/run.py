"""Where gearsvg's time goes, measured on whole processes (standard library only).

    python3 benchmarks/run.py            # 15 runs of each start-up measurement
    python3 benchmarks/run.py --runs 31  # more runs, steadier medians
    python3 benchmarks/run.py --quick    # a smoke test: 1 run, small sizes
    python3 benchmarks/run.py --startup  # only the start-up measurements
    python3 benchmarks/run.py --startup --baseline ../old  # and another checkout's, beside them

Every measurement is the wall time of a fresh ``python -m gearsvg ...`` process (this
checkout's gearsvg, first on PYTHONPATH), the median of several runs.  Each start-up time
stands beside its floor, measured in the same rounds (the runs interleave, so that a busy
machine slows both alike): the time of ``python -c "import click, svgwrite"`` or
``python -c "import click, ezdxf"``, the libraries' own start-up.  (A DXF run can beat its
floor: gearsvg pauses the garbage collector while it works and freezes it before the exit, so
that neither walks every object that importing ezdxf made.)  A warm-up run first writes the
bytecode caches, as installing the package does (not in ``--quick``, a smoke test that checks
no timing).

It prints a Markdown table, with PASS or MISS against each target, and the machine:

* the SVG and the DXF of a 17-tooth gear, against their floors (targets: the SVG at most 1.1 ×
  its floor, the DXF at most 0.8 × its floor), and the same ratios in CPU time, which a busy
  machine disturbs less;
* the least that a run importing the same libraries can take: each floor again with the
  collector paused and frozen, as gearsvg runs (for a DXF run ezdxf alone sets it, near 0.8 ×
  its floor: importing any part of ezdxf runs its ``__init__``, which loads all of it and numpy);
* gearsvg's own import time in those two runs: the self times that ``python -X importtime``
  reports for the ``gearsvg`` modules, summed (median of interleaved runs), and their count;
* the marginal time of one more 17-tooth gear in a ``batch`` of 100, written as SVG and as DXF
  (target: at most 2.5 times an empty ezdxf document written to memory, measured in the same
  run: the median of each round's own ratio, its document timed in-process in that round),
  and the SVG half (target: 6 ms) and DXF half of it, and where it goes in-process;
* the time against tooth count (10 to 10000), the marginal time per tooth, and whether it
  grows linearly (targets: the 10000-tooth SVG in at most 5 times ``import click, svgwrite``,
  and the DXF's time per tooth from 3000 to 10000 at most 1.15 times that from 1000 to 3000,
  from rounds of those three sizes alone, twice as many as the start-up's, the median of the
  rounds' own ratios);
* a cycloidal wheel, a lantern pair and a cycloidal drive's disc beside the involute gear;
* the peak memory (maximum resident set) of the 10000-tooth gear;
* the train searches (``gearsvg train``'s listing, in-process): the goldens' and a four-stage
  π search, each median of the runs' wall and CPU times (targets: a golden's within a CPU
  second, the four-stage π search within ten).

Beside each batch and size target stands its CPU time (user and system time of the child
processes, from the same runs), which a machine shared with other work disturbs far less
than wall time; and each writer's growth is also measured in-process, in CPU time.

With ``--baseline`` every row is measured for the other checkout too, in the same interleaved
rounds, so that a change's before and after come from one run (and the peak memory's target
is the other checkout's).

Timed targets belong here and not in the test suite, which only runs ``--quick``.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

#: Start-up targets, as a run's median over its floor's: an SVG run adds at most a tenth to
#: importing click and svgwrite; a DXF run stays under importing click and ezdxf (it needs only
#: part of ezdxf, and skips the collector's walks of what the import made).
STARTUP_RATIO = {"svg": 1.1, "dxf": 0.8}
BIG_TEETH = 10000


def child_env(root: Path = ROOT) -> dict[str, str]:
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(root), *filter(None, [env.get("PYTHONPATH")])])
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # as installed: compiled once, then cached
    return env


ENV = child_env()


def gearsvg(*args: str) -> list[str]:
    return [sys.executable, "-m", "gearsvg", *args]


def run_once(cmd: Sequence[str], cwd: Path, env: dict[str, str] = ENV) -> tuple[float, int, float]:
    """(wall seconds, peak resident set in KiB, CPU seconds) of one process, which must succeed."""
    start = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    assert proc.stderr is not None
    err = proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - start
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise SystemExit(f"benchmark command failed ({proc.returncode}): {' '.join(cmd)}\n{err.decode()}")
    # ru_maxrss is in KiB on Linux, in bytes on macOS.
    rss = usage.ru_maxrss // 1024 if sys.platform == "darwin" else usage.ru_maxrss
    return wall, rss, usage.ru_utime + usage.ru_stime


def import_time(
    cmd: Sequence[str], cwd: Path, package: str = "gearsvg", env: dict[str, str] = ENV
) -> tuple[float, int]:
    """(seconds, modules) that ``package``'s own modules took to import in one run of ``cmd``
    under ``python -X importtime``: the sum of their self times (imports inside functions
    included, since each is reported when it happens)."""
    proc = subprocess.run(
        [cmd[0], "-X", "importtime", *cmd[1:]], cwd=cwd, env=env, capture_output=True, text=True
    )
    if proc.returncode != 0:
        raise SystemExit(f"benchmark command failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr}")
    total_us, count = 0, 0
    for line in proc.stderr.splitlines():
        # "import time:       412 |        958 |   gearsvg.cli"
        if not line.startswith("import time:") or "|" not in line:
            continue
        self_us, _, name = (field.strip() for field in line[len("import time:") :].split("|"))
        if self_us.isdigit() and (name == package or name.startswith(package + ".")):
            total_us += int(self_us)
            count += 1
    return total_us / 1e6, count


def medians(cmds: dict[str, Sequence[str]], runs: int, cwd: Path, warm: bool = True) -> dict[str, float]:
    """Median wall time of each command, the runs of all commands interleaved."""
    return timed(cmds, runs, cwd, warm)[0]


def timed(
    cmds: dict[str, Sequence[str]],
    runs: int,
    cwd: Path,
    warm: bool = True,
    envs: dict[str, dict[str, str]] | None = None,
) -> tuple[dict[str, float], dict[str, float]]:
    """Median wall and CPU times of each command, the runs of all commands interleaved (each
    command in the environment ``envs`` gives it, else this checkout's)."""
    wall, cpu = rounds(cmds, runs, cwd, warm, envs)
    return (
        {k: statistics.median(v) for k, v in wall.items()},
        {k: statistics.median(v) for k, v in cpu.items()},
    )


def rounds(
    cmds: dict[str, Sequence[str]],
    runs: int,
    cwd: Path,
    warm: bool = True,
    envs: dict[str, dict[str, str]] | None = None,
) -> tuple[dict[str, list[float]], dict[str, list[float]]]:
    """Each run's wall and CPU time of each command, round by round: in each round every
    command runs once, one after another."""
    envs = envs or {}
    wall: dict[str, list[float]] = {k: [] for k in cmds}
    cpu: dict[str, list[float]] = {k: [] for k in cmds}
    for k, c in cmds.items() if warm else ():  # warm-up: bytecode caches, file system caches
        run_once(c, cwd, envs.get(k, ENV))
    for _ in range(runs):
        for k, c in cmds.items():
            w, _, u = run_once(c, cwd, envs.get(k, ENV))
            wall[k].append(w)
            cpu[k].append(u)
    return wall, cpu


def steps(lo: tuple[int, float], mid: tuple[int, float], hi: tuple[int, float]) -> tuple[float, float]:
    """The time per tooth from ``lo`` to ``mid`` and from ``mid`` to ``hi``, each a (teeth,
    seconds)."""
    return (mid[1] - lo[1]) / (mid[0] - lo[0]), (hi[1] - mid[1]) / (hi[0] - mid[0])


def growth(lo: tuple[int, float], mid: tuple[int, float], hi: tuple[int, float]) -> float | None:
    """The second of :func:`steps` over the first; None where either step is not positive,
    which is noise and no ratio."""
    first, second = steps(lo, mid, hi)
    return second / first if first > 0 and second > 0 else None


def median_growth(counts: Sequence[int], times: Sequence[Sequence[float]]) -> float | None:
    """The median of each round's own :func:`growth` (``times[i][r]``: round r's time at
    ``counts[i]``); None when most rounds' are noise.

    This machine changes pace now and then (a run of a thousand teeth takes 39 ms for a
    while, then 63 ms), and a ratio of medians whose sizes fell on different paces means
    nothing; the three runs of a round come within a second of each other, on one pace.
    """
    found = [growth(*zip(counts, r, strict=True)) for r in zip(*times, strict=True)]
    kept = [g for g in found if g is not None]
    return statistics.median(kept) if 2 * len(kept) > len(found) else None


#: What each floor imports, and the same imports as gearsvg makes them: with the collector
#: paused, and what they made frozen, so that no collection walks it (gearsvg.__main__).
FLOOR_LIBRARY = {"svg": "svgwrite", "dxf": "ezdxf"}
PAUSED = "import gc; gc.disable(); import click, {}; gc.freeze()"


def batch_file(path: Path, gears: int, formats: Sequence[str]) -> Path:
    """A batch of ``gears`` different 17-tooth gears (modules 1.00, 1.01, ...), each
    written in every one of ``formats``."""
    lines = []
    for i in range(gears):
        for fmt in formats:
            lines.append(f'[[gear]]\noutput = "g{i}.{fmt}"\nmodule = {1 + i / 100:.2f}\nteeth = 17\n')
    path.write_text("\n".join(lines), encoding="utf-8")
    return path


#: Run in a child process: where one batch gear's time goes, in-process, per gear (medians
#: over gears of different modules, so that nothing is reused from the gear before).
PROBE = r"""
import io, json, os, statistics, sys, tempfile, time
from gearsvg.fileio import write_atomic
try:
    from gearsvg.fileio import AtomicBatch  # a checkout before it writes each file with an fsync
except ImportError:
    AtomicBatch = None
from gearsvg.parts.gear import gear_part
from gearsvg.geometry import Drawing
from gearsvg.parts.spec import GearSpec
from gearsvg.writers.dxf import DxfOptions, polyline_vertices, to_dxf
from gearsvg.writers.svg import to_svg
from ezdxf.document import Drawing as DxfDocument

keys = ("geometry", "arcs", "svg", "dxf", "dxf vertices", "ezdxf empty", "write")
out = {k: [] for k in keys}
cpu = {k: [] for k in keys}
folder = tempfile.mkdtemp()
svgs = []
n = int(sys.argv[1])
for i in range(n):
    m = 1 + i / 100
    now = lambda: (time.perf_counter(), time.process_time())
    T = [now()]
    d = Drawing.of_parts([gear_part(GearSpec(module_mm=m, teeth=17))]); T.append(now())
    a = Drawing.of_parts([gear_part(GearSpec(module_mm=m, teeth=17, curves="arc"))]); T.append(now())
    svg = to_svg(d); T.append(now())
    dxf = to_dxf(a); T.append(now())
    polyline_vertices(a.contours[0], DxfOptions()); T.append(now())
    DxfDocument.new("R2000").write(io.StringIO()); T.append(now())
    write_atomic(os.path.join(folder, "g.svg"), svg); T.append(now())
    svgs.append(svg)
    for k, (t0, t1) in zip(keys, zip(T, T[1:])):
        out[k].append(t1[0] - t0[0])
        cpu[k].append(t1[1] - t0[1])
batch = {}
if AtomicBatch is not None:
    w0, c0 = time.perf_counter(), time.process_time()
    with AtomicBatch() as files:
        for i, svg in enumerate(svgs):
            files.write(os.path.join(folder, f"b{i}.svg"), svg)
        assert files.commit() == []
    batch = {"batch write": (time.perf_counter() - w0) / n, "batch write cpu": (time.process_time() - c0) / n}
print(json.dumps({**{k: statistics.median(v) for k, v in out.items()},
                  **{k + " cpu": statistics.median(v) for k, v in cpu.items()}, **batch}))
"""

#: Run in a child process: the CPU time of drawing and encoding a gear of each tooth count
#: given, in-process (the least of three), without the start-up whose noise swamps the
#: differences between whole processes on a busy machine.
SIZE_PROBE = r"""
import json, sys, time
from gearsvg.geometry import Drawing
from gearsvg.parts.gear import gear_part
from gearsvg.parts.spec import GearSpec
from gearsvg.writers.encode import encode

fmt, counts = sys.argv[1], [int(z) for z in sys.argv[3:]]
curves = "arc" if fmt == "dxf" else "cubic"
out = {z: [] for z in counts}
for r in range(-1, int(sys.argv[2])):  # round -1: a warm-up
    for z in counts:
        t = time.process_time()
        encode(Drawing.of_parts([gear_part(GearSpec(module_mm=1, teeth=z, curves=curves))]), fmt)
        if r >= 0:
            out[z].append(time.process_time() - t)
print(json.dumps(out))
"""
#: Rounds of :data:`SIZE_PROBE`: each draws and encodes the three sizes once.
SIZE_PROBE_ROUNDS = 5


#: The train searches timed: the goldens' (samples/cases.txt) and a four-stage π search,
#: each as ``gearsvg train`` runs it (its query, the clearance rule), the listing alone.
TRAIN_SEARCHES = {
    "motion work 12, 2 coaxial stages": ("12", "2", "18:100", None, "involute", True, 1),
    "going train 1/60, 3 cycloidal stages": ("1/60", "3", None, "8:12", "cycloidal", False, 1),
    "π, 2 stages": ("3.14159265358979", "2", "12:100", None, "involute", False, 1),
    "π, 4 stages": ("3.14159265358979", "4", "12:100", None, "involute", False, 10),
}
#: In --quick, the four-stage search on a narrower range, so that the smoke test stays cheap.
QUICK_TEETH = {"π, 4 stages": "12:40"}
#: Targets, CPU seconds (steadier than wall time on a shared machine): each golden's search
#: within a second, the four-stage π search within ten.
TRAIN_TARGET_S = {"π, 4 stages": 10.0}
TRAIN_GOLDEN_S = 1.0

TRAIN_PROBE = r"""
import json, statistics, sys, time
from dataclasses import replace
from fractions import Fraction
from gearsvg.assembly.train import train_clears
from gearsvg.assembly.train_search import search_trains
from gearsvg.cli.train import build_query
from gearsvg.profiles.registry import get

ratio, stages, teeth, pinion, profile, coaxial, top = json.loads(sys.argv[1])
system = get(profile)
wall, cpu = [], []
for _ in range(int(sys.argv[2])):
    q = build_query(ratio=ratio, stages=stages, teeth=teeth, pinion=pinion, wheel=None,
                    modules=(Fraction(1),), train_ranges=getattr(system, "train_ranges", None),
                    coaxial=coaxial, hunting=False, exact=False, tolerance=None, top=top)
    q = replace(q, clears=train_clears(system.name, coaxial, 4.0))
    t0, c0 = time.perf_counter(), time.process_time()
    r = search_trains(q)
    wall.append(time.perf_counter() - t0)
    cpu.append(time.process_time() - c0)
best = r.trains[0]
print(json.dumps({"wall": statistics.median(wall), "cpu": statistics.median(cpu),
                  "best": " ".join(f"{a}:{b}" for a, b in best.stages),
                  "fraction": f"{best.ratio.numerator}/{best.ratio.denominator}",
                  "error": float(best.error), "looked_at": r.looked_at, "blocked": r.blocked}))
"""


def train_rows(row: Row, cwd: Path, runs: int, quick: bool) -> None:
    """The train searches, in-process (one process each, ``runs`` searches, medians)."""
    for what, (ratio, stages, teeth, pinion, profile, coaxial, top) in TRAIN_SEARCHES.items():
        if quick:
            teeth = QUICK_TEETH.get(what, teeth)
        spec = json.dumps([ratio, stages, teeth, pinion, profile, coaxial, top])
        probe = subprocess.run(
            [sys.executable, "-c", TRAIN_PROBE, spec, str(runs)],
            cwd=cwd,
            env=ENV,
            capture_output=True,
            text=True,
        )
        if probe.returncode != 0:
            raise SystemExit(f"train probe failed:\n{probe.stderr}")
        p = json.loads(probe.stdout)
        command = f"--ratio {ratio} --stages {stages}" + (f" --teeth {teeth}" if teeth else "")
        command += (f" --profile {profile}" if profile != "involute" else "") + (
            f" --pinion {pinion}" if pinion else ""
        )
        command += (" --coaxial" if coaxial else "") + f" --top {top}"
        limit = TRAIN_TARGET_S.get(what, TRAIN_GOLDEN_S)
        row(
            f"train search, {what}: `gearsvg train {command}`",
            ms(p["wall"]),
            f"CPU {ms(p['cpu'])}; best {p['best']} = {p['fraction']}, error {p['error']:+.2e}; "
            f"{p['looked_at']} fractions and partial trains looked at, "
            f"{p['blocked']} passed over for clearance",
            f"CPU ≤ {limit:g} s",
            verdict(p["cpu"] <= limit),
        )


def ms(seconds: float) -> str:
    return f"{seconds * 1000:.1f} ms"


def verdict(ok: bool) -> str:
    return "PASS" if ok else "MISS"


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as fh:
            for line in fh:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = ""
    if hasattr(os, "getloadavg"):
        load = f", load average {os.getloadavg()[0]:.2f}"
    return (
        f"{cpu}, {os.cpu_count()} CPUs{load}; Python {platform.python_version()} "
        f"({platform.python_implementation()}); {platform.system()} {platform.release()}"
    )


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=15, help="runs of each start-up measurement (default 15)")
    parser.add_argument("--quick", action="store_true", help="a smoke test: 1 run and small sizes")
    parser.add_argument(
        "--startup", action="store_true", help="only the start-up measurements and gearsvg's own imports"
    )
    parser.add_argument(
        "--batch", action="store_true", help="only the batch measurements (with --runs N: N runs of each)"
    )
    parser.add_argument(
        "--baseline",
        type=Path,
        metavar="CHECKOUT",
        help="also time another checkout of gearsvg (before a change) in the same start-up rounds",
    )
    args = parser.parse_args(argv)
    runs = 1 if args.quick else max(1, args.runs)
    heavy_runs = 1 if args.quick else max(3, runs // 3)
    gears = 3 if args.quick else 100
    teeth_counts = (10, 30, 100) if args.quick else (10, 100, 1000, 3000, BIG_TEETH)
    rows: list[tuple[str, str, str, str, str]] = []

    def row(what: str, value: str, reference: str = "", target: str = "", result: str = "") -> None:
        rows.append((what, value, reference, target, result))

    with tempfile.TemporaryDirectory(prefix="gearsvg-bench-") as tmp:
        cwd = Path(tmp)
        print(f"benchmarking {ROOT} ({runs} runs) ...", file=sys.stderr)
        if args.batch:
            envs_of = {"": ENV}
            if args.baseline is not None:
                envs_of[str(args.baseline)] = child_env(args.baseline.resolve())
            batch_rows(row, cwd, envs_of, gears, runs, warm=not args.quick)
            print_table(rows)
            print(f"\nMachine: {machine()}. Medians of {runs} runs.")
            return 0

        # Start-up: the CLI beside its floor, interleaved.
        startup: dict[str, Sequence[str]] = {}
        for fmt, lib in FLOOR_LIBRARY.items():
            startup[f"floor {fmt}"] = [sys.executable, "-c", f"import click, {lib}"]
            startup[fmt] = gearsvg("gear", "-m", "3", "-z", "17", "-o", f"g.{fmt}")
            startup[f"least {fmt}"] = [sys.executable, "-c", PAUSED.format(lib)]
        startup["version"] = gearsvg("--version")
        envs: dict[str, dict[str, str]] = {}
        if args.baseline is not None:
            for fmt in FLOOR_LIBRARY:
                startup[f"baseline {fmt}"] = startup[fmt]
                envs[f"baseline {fmt}"] = child_env(args.baseline.resolve())
        t, cpu = timed(startup, runs, cwd, warm=not args.quick, envs=envs)
        for fmt, lib in FLOOR_LIBRARY.items():
            ratio = t[fmt] / t[f"floor {fmt}"]
            row(
                f"`gearsvg gear -m 3 -z 17 -o g.{fmt}`",
                ms(t[fmt]),
                f"{ms(t[f'floor {fmt}'])} (`import click, {lib}`): {ratio:.2f} × "
                f"(CPU time: {cpu[fmt] / cpu[f'floor {fmt}']:.2f} ×)",
                f"≤ {STARTUP_RATIO[fmt]} × floor",
                verdict(ratio <= STARTUP_RATIO[fmt]),
            )
            if args.baseline is not None:
                row(
                    f"  the same at {args.baseline}",
                    ms(t[f"baseline {fmt}"]),
                    f"{t[f'baseline {fmt}'] / t[f'floor {fmt}']:.2f} × its floor "
                    f"(CPU time: {cpu[f'baseline {fmt}'] / cpu[f'floor {fmt}']:.2f} ×)",
                )
            least = t[f"least {fmt}"] / t[f"floor {fmt}"]
            row(
                f"  the least a run importing {lib} takes: its floor with the collector paused and frozen",
                ms(t[f"least {fmt}"]),
                f"{least:.2f} × its floor (CPU time: {cpu[f'least {fmt}'] / cpu[f'floor {fmt}']:.2f} ×): "
                f"{STARTUP_RATIO[fmt] - least:+.2f} × left for gearsvg within the target",
            )
        row("`gearsvg --version`", ms(t["version"]), f"{t['version'] / t['floor svg']:.2f} × the SVG floor")

        # gearsvg's own imports in those runs, interleaved.
        imports: dict[str, list[float]] = {"svg": [], "dxf": []}
        if args.baseline is not None:
            imports.update({"baseline svg": [], "baseline dxf": []})
        counts: dict[str, int] = {}
        for _ in range(runs):
            for key in imports:
                fmt = key.split()[-1]
                seconds, counts[key] = import_time(
                    gearsvg("gear", "-m", "3", "-z", "17", "-o", f"g.{fmt}"), cwd, env=envs.get(key, ENV)
                )
                imports[key].append(seconds)
        for key, times in imports.items():
            fmt = key.split()[-1]
            row(
                f"gearsvg's own imports, `gear … -o g.{fmt}`"
                + (f" at {args.baseline}" if key.startswith("baseline") else ""),
                ms(statistics.median(times)),
                f"{counts[key]} gearsvg modules (`-X importtime`, self times summed)",
            )

        if args.startup:
            print_table(rows)
            print(f"\nMachine: {machine()}. Medians of {runs} runs.")
            return 0

        envs_of = {"": ENV}
        if args.baseline is not None:
            envs_of[str(args.baseline)] = child_env(args.baseline.resolve())
        growth_rounds = GROWTH_ROUNDS * runs
        work_rows(row, cwd, envs_of, gears, teeth_counts, heavy_runs, not args.quick, growth_rounds)
        train_rows(row, cwd, heavy_runs, args.quick)

    print_table(rows)
    print(
        f"\nMachine: {machine()}. Medians of {runs} runs "
        f"({heavy_runs} for batches and sizes; {GROWTH_ROUNDS * runs} rounds for the DXF's growth)."
    )
    return 0


# ------------------------------------------------------------------ batches, sizes, systems

#: Batch targets: one more 17-tooth gear as SVG and DXF in at most this many times an empty
#: ezdxf document written to memory (measured in the same run), and as SVG alone in 6 ms.
BATCH_FLOOR_TIMES = 2.5
BATCH_SVG_S = 0.006
#: The 10000-tooth SVG in at most this many times ``import click, svgwrite``.
BIG_SVG_FLOOR_TIMES = 5.0
#: Rounds of the DXF's growth of its own, per start-up run: each round's ratio scatters by
#: about a quarter (its first step, 1000 to 3000 teeth, is some 70 ms of two whole processes
#: that scatter by 10 ms or more each), so that the median of 15 rounds scatters by some 8 %
#: and that of 30 by some 6 %, against a target 15 % above linear.
GROWTH_ROUNDS = 2

#: Growth counts as linear while the time per tooth from 3000 to 10000 teeth is at most this
#: many times that from 1000 to 3000 (the DXF's target; the SVG's is shown beside it).
LINEAR_SLACK = 1.15

#: The tooth systems beside the involute gear: a command each, drawn as SVG and as DXF.
SYSTEMS = {
    "involute gear": ("gear", "-m", "3", "-z", "17"),
    "cycloidal wheel": ("gear", "--profile", "cycloidal", "-m", "0.8", "-z", "60", "--mate", "8"),
    "lantern pair": ("pair", "--profile", "lantern", "-m", "1", "-z", "40", "--mate", "8", "--plates", "2"),
    "drive disc": (
        "cycloidal-drive",
        *("--pins", "11", "--pin-diameter", "5", "--pin-circle", "60", "--eccentricity", "1.5"),
    ),
}

Row = Callable[..., None]


def key(*parts: object) -> str:
    """A command's key among those timed in one round: its checkout's name and what it draws."""
    return "|".join(map(str, parts))


def at(name: str) -> str:
    """A measurement's label for the checkout named ``name`` ("" for this one)."""
    return f" at {name}" if name else ""


def work_rows(
    row: Row,
    cwd: Path,
    envs: dict[str, dict[str, str]],
    gears: int,
    teeth_counts: Sequence[int],
    runs: int,
    warm: bool,
    growth_runs: int,
) -> None:
    """The rows of batches, large gears, the tooth systems and peak memory, for this checkout
    and, in the same interleaved rounds, each other one in ``envs`` (name: environment); the
    DXF's growth from ``growth_runs`` rounds of its own."""
    batch_rows(row, cwd, envs, gears, runs, warm)
    size_rows(row, cwd, envs, teeth_counts, runs, warm)
    growth_rows(row, cwd, envs, teeth_counts[-3:], growth_runs, warm)
    in_process_growth_rows(row, cwd, envs, teeth_counts)
    system_rows(row, cwd, envs, runs, warm)
    memory_rows(row, cwd, envs, teeth_counts[-1])


def batch_rows(
    row: Row, cwd: Path, envs: dict[str, dict[str, str]], gears: int, runs: int, warm: bool
) -> None:
    """The marginal time of one more 17-tooth gear in a ``batch``, and where it goes in-process."""
    files = {
        "one": batch_file(cwd / "one.toml", 1, ("svg", "dxf")),
        "many": batch_file(cwd / "many.toml", gears, ("svg", "dxf")),
        "svg": batch_file(cwd / "svg.toml", gears, ("svg",)),
        "one svg": batch_file(cwd / "one-svg.toml", 1, ("svg",)),
        "dxf": batch_file(cwd / "dxf.toml", gears, ("dxf",)),
        "one dxf": batch_file(cwd / "one-dxf.toml", 1, ("dxf",)),
    }
    cmds = {key(name, k): gearsvg("batch", str(p)) for name in envs for k, p in files.items()}
    cmd_envs = {key(name, k): envs[name] for name in envs for k in files}
    # Round by round: the batches once each, then the in-process probe in each checkout, whose
    # empty ezdxf document is the target's divisor, measured on the pace of the same round.
    walls: dict[str, list[float]] = {k: [] for k in cmds}
    cpus: dict[str, list[float]] = {k: [] for k in cmds}
    probe_rounds: dict[str, list[dict[str, float]]] = {name: [] for name in envs}
    for r in range(runs):
        w, u = rounds(cmds, 1, cwd, warm and r == 0, cmd_envs)
        for k in cmds:
            walls[k] += w[k]
            cpus[k] += u[k]
        for name, env in envs.items():
            probe = subprocess.run(
                [sys.executable, "-c", PROBE, str(gears)], cwd=cwd, env=env, capture_output=True, text=True
            )
            if probe.returncode != 0:
                raise SystemExit(f"probe failed:\n{probe.stderr}")
            probe_rounds[name].append(json.loads(probe.stdout))
    t = {k: statistics.median(v) for k, v in walls.items()}
    c = {k: statistics.median(v) for k, v in cpus.items()}
    probes = {
        name: {k: statistics.median(p[k] for p in got) for k in got[0]} for name, got in probe_rounds.items()
    }

    def per_gear(times: dict[str, float], name: str, many: str, one: str) -> float:
        return (times[key(name, many)] - times[key(name, one)]) / (gears - 1)

    def times_over_empty(of: dict[str, list[float]], name: str, empty_key: str) -> float:
        """The median of each round's own ratio of one more gear (SVG + DXF) to its document."""
        return statistics.median(
            (of[key(name, "many")][r] - of[key(name, "one")][r])
            / (gears - 1)
            / probe_rounds[""][r][empty_key]
            for r in range(runs)
        )

    empty, empty_cpu = probes[""]["ezdxf empty"], probes[""]["ezdxf empty cpu"]
    for name in envs:
        both, both_cpu = per_gear(t, name, "many", "one"), per_gear(c, name, "many", "one")
        ratio, ratio_cpu = (
            times_over_empty(walls, name, "ezdxf empty"),
            times_over_empty(cpus, name, "ezdxf empty cpu"),
        )
        row(
            f"`batch`: each more 17-tooth gear, SVG + DXF ({gears} gears){at(name)}",
            ms(both),
            f"{ms(t[key(name, 'one')])} for one gear, {ms(t[key(name, 'many')])} for {gears}; "
            f"{ratio:.1f} × an empty ezdxf document written to memory ({ms(empty)}), the median of "
            f"the rounds' own ratios; CPU time: {ms(both_cpu)}, {ratio_cpu:.1f} × the document's "
            f"({ms(empty_cpu)})",
            f"≤ {BATCH_FLOOR_TIMES} × that",
            verdict(ratio <= BATCH_FLOOR_TIMES),
        )
        svg, svg_cpu = per_gear(t, name, "svg", "one svg"), per_gear(c, name, "svg", "one svg")
        row(
            f"  SVG only{at(name)}",
            ms(svg),
            f"CPU time: {ms(svg_cpu)} ({verdict(svg_cpu <= BATCH_SVG_S)} in CPU time)",
            f"≤ {ms(BATCH_SVG_S)}",
            verdict(svg <= BATCH_SVG_S),
        )
        dxf, dxf_cpu = per_gear(t, name, "dxf", "one dxf"), per_gear(c, name, "dxf", "one dxf")
        row(f"  DXF only{at(name)}", ms(dxf), f"CPU time: {ms(dxf_cpu)}")
    for name, p in probes.items():

        def both_times(k: str, p: dict[str, float] = p) -> str:
            return f"{ms(p[k])} (CPU time {ms(p[k + ' cpu'])})"

        row(f"  in-process, per gear: SVG's geometry (cubics){at(name)}", both_times("geometry"))
        row(f"  in-process, per gear: DXF's geometry, after the SVG's (biarcs){at(name)}", both_times("arcs"))
        row(f"  in-process, per gear: SVG writer{at(name)}", both_times("svg"))
        row(
            f"  in-process, per gear: DXF writer{at(name)}",
            both_times("dxf"),
            f"its vertices {ms(p['dxf vertices'])}; "
            f"an empty ezdxf document alone {both_times('ezdxf empty')}",
        )
        row(f"  in-process, per file: atomic write (fsync, rename){at(name)}", both_times("write"))
        if "batch write" in p:
            row(
                f"  in-process, per file: a batch's atomic write (a syncfs per group, renames){at(name)}",
                both_times("batch write"),
            )


def size_rows(
    row: Row, cwd: Path, envs: dict[str, dict[str, str]], teeth_counts: Sequence[int], runs: int, warm: bool
) -> None:
    """Whole-process time against the tooth count, the time per tooth, and its growth."""
    cmds: dict[str, Sequence[str]] = {"floor": [sys.executable, "-c", "import click, svgwrite"]}
    cmd_envs: dict[str, dict[str, str]] = {}
    for name in envs:
        for z in teeth_counts:
            for fmt in ("svg", "dxf"):
                cmds[key(name, fmt, z)] = gearsvg("gear", "-m", "1", "-z", str(z), "-o", f"big.{fmt}")
                cmd_envs[key(name, fmt, z)] = envs[name]
    times, cpus = timed(cmds, runs, cwd, warm, cmd_envs)
    floor, floor_cpu = times["floor"], cpus["floor"]

    def s(name: str, fmt: str, z: int, of: dict[str, float] = times) -> float:
        return of[key(name, fmt, z)]

    for name in envs:
        for fmt in ("svg", "dxf"):
            per: dict[int, float] = {}
            per_cpu: dict[int, float] = {}
            for lo, hi in itertools.pairwise(teeth_counts):
                per[hi] = (s(name, fmt, hi) - s(name, fmt, lo)) / (hi - lo)
                per_cpu[hi] = (s(name, fmt, hi, cpus) - s(name, fmt, lo, cpus)) / (hi - lo)
            for z in teeth_counts:
                note = f"CPU time {ms(s(name, fmt, z, cpus))}"
                if z in per:
                    note += (
                        f"; {per[z] * 1e6:.0f} µs per tooth from {teeth_counts[teeth_counts.index(z) - 1]}"
                        f" (CPU time {per_cpu[z] * 1e6:.0f} µs)"
                    )
                target = result = ""
                if fmt == "svg" and z == teeth_counts[-1]:
                    ratio = s(name, fmt, z) / floor
                    ratio_cpu = s(name, fmt, z, cpus) / floor_cpu
                    note += (
                        f"; {ratio:.1f} × `import click, svgwrite` ({ms(floor)}); CPU time: "
                        f"{ratio_cpu:.1f} × its ({ms(floor_cpu)}), "
                        f"{verdict(ratio_cpu <= BIG_SVG_FLOOR_TIMES)}"
                    )
                    target, result = (
                        f"≤ {BIG_SVG_FLOOR_TIMES:g} × that",
                        verdict(ratio <= BIG_SVG_FLOOR_TIMES),
                    )
                row(
                    f"`gearsvg gear -m 1 -z {z} -o big.{fmt}`{at(name)}",
                    ms(s(name, fmt, z)),
                    note,
                    target,
                    result,
                )
            if fmt == "dxf":
                continue  # its growth has rounds of its own (growth_rows)
            last, before = teeth_counts[-1], teeth_counts[-2]
            lo = teeth_counts[-3]
            g, g_cpu = (
                growth(*((z, s(name, fmt, z, of)) for z in teeth_counts[-3:])) for of in (times, cpus)
            )
            row(
                f"{fmt.upper()} growth: per tooth from {before} to {last} ÷ from {lo} to {before}{at(name)}",
                "noise" if g is None else f"{g:.2f}",
                f"1 is linear; CPU time: {'noise' if g_cpu is None else f'{g_cpu:.2f}'}",
            )


def growth_rows(
    row: Row, cwd: Path, envs: dict[str, dict[str, str]], counts: Sequence[int], runs: int, warm: bool
) -> None:
    """The DXF's growth in whole processes, from rounds of its three sizes alone: the median
    of each round's own growth (:func:`median_growth`).

    From 1000 to 3000 teeth a process takes some 50 ms more, which the scatter of a start-up
    (a few ms to tens of ms) unsettles in the few rounds the sizes table runs, so this ratio
    has rounds of its own, twice as many as the start-up's (:data:`GROWTH_ROUNDS`).
    """
    lo, before, last = counts
    cmds: dict[str, Sequence[str]] = {}
    cmd_envs: dict[str, dict[str, str]] = {}
    for name in envs:
        for z in counts:
            cmds[key(name, z)] = gearsvg("gear", "-m", "1", "-z", str(z), "-o", "big.dxf")
            cmd_envs[key(name, z)] = envs[name]
    walls, cpus = rounds(cmds, runs, cwd, warm, cmd_envs)
    for name in envs:
        wall = [walls[key(name, z)] for z in counts]
        cpu = [cpus[key(name, z)] for z in counts]
        g, g_cpu = median_growth(counts, wall), median_growth(counts, cpu)

        # The steps per tooth (µs) of the medians, beside the ratio.
        w1, w2, c1, c2 = (
            us * 1e6
            for of in (wall, cpu)
            for us in steps(*((z, statistics.median(ts)) for z, ts in zip(counts, of, strict=True)))
        )
        per_tooth = f"{w1:.0f} then {w2:.0f} µs per tooth ({c1:.0f} then {c2:.0f} in CPU time)"
        cpu_note = "noise" if g_cpu is None else f"{g_cpu:.2f}, {verdict(g_cpu <= LINEAR_SLACK)}"
        row(
            f"DXF growth: per tooth from {before} to {last} ÷ from {lo} to {before}, "
            f"{runs} rounds of its own{at(name)}",
            "noise" if g is None else f"{g:.2f}",
            f"1 is linear; the median of the rounds' own; medians {per_tooth}; CPU time: {cpu_note}",
            f"≤ {LINEAR_SLACK}",
            verdict(g is not None and g <= LINEAR_SLACK),
        )


def in_process_growth_rows(
    row: Row, cwd: Path, envs: dict[str, dict[str, str]], teeth_counts: Sequence[int]
) -> None:
    """Each writer's growth in CPU time in-process (:data:`SIZE_PROBE`): the steadiest
    evidence of how it scales, where whole processes add their start-up's noise; the median
    of each round's own growth (:func:`median_growth`)."""
    counts = teeth_counts[-3:]
    lo, before, last = counts
    for name, env in envs.items():
        for fmt in ("svg", "dxf"):
            cmd = [sys.executable, "-c", SIZE_PROBE, fmt, str(SIZE_PROBE_ROUNDS), *map(str, counts)]
            probe = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
            if probe.returncode != 0:
                raise SystemExit(f"probe failed:\n{probe.stderr}")
            runs = {int(k): v for k, v in json.loads(probe.stdout).items()}
            t = {z: statistics.median(runs[z]) for z in counts}
            a, b = steps(*((z, t[z]) for z in counts))
            g = median_growth(counts, [runs[z] for z in counts])
            row(
                f"  in-process, CPU time: {fmt.upper()} drawn and encoded, "
                f"{lo} / {before} / {last} teeth{at(name)}",
                " / ".join(ms(t[z]) for z in counts),
                f"medians of {SIZE_PROBE_ROUNDS} rounds, {a * 1e6:.0f} then {b * 1e6:.0f} µs per tooth; "
                "growth, the median of the rounds' own: " + ("noise" if g is None else f"{g:.2f}"),
                f"≤ {LINEAR_SLACK}" if fmt == "dxf" else "",
                verdict(g is not None and g <= LINEAR_SLACK) if fmt == "dxf" else "",
            )


def system_rows(row: Row, cwd: Path, envs: dict[str, dict[str, str]], runs: int, warm: bool) -> None:
    """Each tooth system's drawing as SVG and as DXF, beside the involute gear's."""
    cmds = {
        key(name, what, fmt): gearsvg(*args, "-o", f"system.{fmt}")
        for name in envs
        for what, args in SYSTEMS.items()
        for fmt in ("svg", "dxf")
    }
    cmd_envs = {
        key(name, what, fmt): envs[name] for name in envs for what in SYSTEMS for fmt in ("svg", "dxf")
    }
    times = timed(cmds, runs, cwd, warm, cmd_envs)[0]

    def t(name: str, what: str, fmt: str) -> float:
        return times[key(name, what, fmt)]

    for name in envs:
        for what, args in SYSTEMS.items():
            for fmt in ("svg", "dxf"):
                ratio = t(name, what, fmt) / t(name, "involute gear", fmt)
                row(
                    f"{what}: `gearsvg {' '.join(args)} -o s.{fmt}`{at(name)}",
                    ms(t(name, what, fmt)),
                    "" if what == "involute gear" else f"{ratio:.2f} × the involute gear's",
                )


def memory_rows(row: Row, cwd: Path, envs: dict[str, dict[str, str]], z: int) -> None:
    """Peak resident memory of the largest gear (target: no more than another checkout's)."""
    _, floor_rss, _ = run_once([sys.executable, "-c", "import click, svgwrite"], cwd)
    for fmt in ("svg", "dxf"):
        rss = {
            name: run_once(gearsvg("gear", "-m", "1", "-z", str(z), "-o", f"big.{fmt}"), cwd, env)[1]
            for name, env in envs.items()
        }
        for name, kib in rss.items():
            others = [v for k, v in rss.items() if k != name]
            target = result = ""
            if not name and others:
                # Resident sets move by a few pages from run to run.
                target, result = "≤ the other checkout's (+1 MiB)", verdict(kib <= min(others) + 1024)
            row(
                f"peak memory, {z} teeth, {fmt.upper()}{at(name)}",
                f"{kib / 1024:.0f} MiB",
                f"`import click, svgwrite`: {floor_rss / 1024:.0f} MiB",
                target,
                result,
            )


def print_table(rows: list[tuple[str, str, str, str, str]], out: Callable[[str], None] = print) -> None:
    head = ("measurement", "median", "beside it", "target", "")
    out("| " + " | ".join(head) + " |")
    out("|" + "|".join(["---", "---:", "---", "---", "---"]) + "|")
    for r in rows:
        out("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    sys.exit(main())
