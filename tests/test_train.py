"""Gear trains (gearsvg train, gearsvg.assembly.train_search): exact ratios, and the best train
in range, checked against an independent brute force over every tooth count."""

from __future__ import annotations

import itertools
import json
import math
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

from gearsvg.assembly.train_fractions import farey_between
from gearsvg.assembly.train_search import Train, TrainQuery, search_trains
from gearsvg.errors import GeometryError
from tests.conftest import run, subprocess_env

#: A sidereal day, 23 h 56 min 4.0905 s, in mean solar days: the ratio of a sidereal clock.
SIDEREAL = Fraction(86_400) / Fraction("86164.0905")


def brute_force(
    ratio: Fraction,
    stages: int,
    driver: tuple[int, int],
    driven: tuple[int, int],
    *,
    coaxial: bool = False,
    hunting: bool = False,
    top: int = 3,
) -> list[tuple[Fraction, int, int, int, tuple[tuple[int, int], ...]]]:
    """The ``top`` best trains by the documented ranking, from every tooth count in range:
    |error|, stages, total teeth, the largest gear, the sorted stages (at one module a train
    is its set of stages).  No pruning, nothing shared with the search."""
    gears = [
        (a, b)
        for a in range(driver[0], driver[1] + 1)
        for b in range(driven[0], driven[1] + 1)
        if a != b and (not hunting or math.gcd(a, b) == 1)
    ]
    seen = set()
    out = []
    for train in itertools.product(gears, repeat=stages):
        key = tuple(sorted(train))
        if key in seen:
            continue
        seen.add(key)
        if coaxial and len({a + b for a, b in train}) != 1:
            continue
        r = Fraction(math.prod(b for _, b in train), math.prod(a for a, _ in train))
        out.append((abs(r - ratio) / ratio, stages, sum(a + b for a, b in train), max(map(max, train)), key))
    out.sort()
    return out[:top]


#: Ratios within reach of two stages of 8 to 16 teeth (1/4 to 4): irrational ones as decimals,
#: rational ones with small and large factors.
RATIOS = {
    "pi": Fraction("3.14159265358979"),
    "sqrt2": Fraction("1.4142135623731"),
    "e": Fraction("2.71828182845905"),
    "year/100": Fraction("3.652422"),
    "sidereal": SIDEREAL,
    "1/sidereal": 1 / SIDEREAL,
    "phi": Fraction("1.61803398874989"),
    "sqrt3": Fraction("1.73205080756888"),
    "ln2": Fraction("0.693147180559945"),
    "1/pi": Fraction("0.318309886183791"),
    "2/3": Fraction(2, 3),
    "7/5": Fraction(7, 5),
    "3.5": Fraction(7, 2),
    "5/4": Fraction(5, 4),
    "0.3": Fraction(3, 10),
    "0.45": Fraction(9, 20),
    "2.2": Fraction(11, 5),
    "2.9": Fraction(29, 10),
    "10/3": Fraction(10, 3),
    "10/9": Fraction(10, 9),
    "0.777": Fraction(777, 1000),
    "5/9": Fraction(5, 9),
    "1.9": Fraction(19, 10),
    "2.5": Fraction(5, 2),
    "3.9": Fraction(39, 10),
    "0.27": Fraction(27, 100),
    "0.9": Fraction(9, 10),
    "1.05": Fraction(21, 20),
    "2.345": Fraction(469, 200),
    "97/31": Fraction(97, 31),
    "0.618": Fraction(309, 500),
}


def ranks(trains: tuple[Train, ...]) -> list[tuple[object, ...]]:
    return [t.rank() for t in trains]


@pytest.mark.parametrize("ratio", list(RATIOS.values()), ids=list(RATIOS))
def test_the_best_trains_are_the_brute_forces(ratio: Fraction) -> None:
    query = TrainQuery(ratio, (2,), (8, 16), (8, 16), top=3)
    assert ranks(search_trains(query).trains) == brute_force(ratio, 2, (8, 16), (8, 16))


@pytest.mark.parametrize(
    "name", ["pi", "sqrt2", "e", "sidereal", "2/3", "0.777", "10/9", "97/31"], ids=lambda n: n
)
@pytest.mark.parametrize("rule", ["coaxial", "hunting"])
def test_the_best_trains_under_a_rule_are_the_brute_forces(name: str, rule: str) -> None:
    ratio = RATIOS[name]
    flags = {rule: True}
    query = TrainQuery(ratio, (2,), (8, 16), (8, 16), top=3, **flags)
    assert ranks(search_trains(query).trains) == brute_force(ratio, 2, (8, 16), (8, 16), **flags)


@pytest.mark.parametrize(
    ("name", "ratio", "stages", "driver", "driven"),
    [
        ("pi-3", RATIOS["pi"], 3, (8, 12), (8, 12)),
        ("e-3", RATIOS["e"], 3, (8, 12), (8, 12)),
        ("year", Fraction("365.2422"), 2, (6, 9), (70, 120)),
        ("sidereal-1", SIDEREAL, 1, (20, 120), (20, 120)),
        ("60-1", Fraction(1, 60), 2, (40, 72), (6, 10)),
    ],
    ids=lambda v: v if isinstance(v, str) else None,
)
def test_other_stage_counts_and_ranges(
    name: str, ratio: Fraction, stages: int, driver: tuple[int, int], driven: tuple[int, int]
) -> None:
    query = TrainQuery(ratio, (stages,), driver, driven, top=2)
    assert ranks(search_trains(query).trains) == brute_force(ratio, stages, driver, driven, top=2)


def test_a_range_of_stage_counts_ranks_fewer_stages_first_at_equal_error() -> None:
    found = search_trains(TrainQuery(Fraction(4), (1, 2), (10, 40), (10, 40), top=3)).trains
    # One stage makes 4 exactly only as 10:40; then the two-stage trains of fewest teeth.
    assert [t.stages for t in found] == [((10, 40),), ((10, 20), (10, 20)), ((10, 16), (10, 25))]


def test_every_train_is_exactly_its_ratio_and_keeps_its_rules() -> None:
    for flags in ({}, {"hunting": True}, {"coaxial": True}):
        q = TrainQuery(Fraction("3.14159265358979"), (2, 3), (10, 40), (10, 40), top=10, **flags)
        for t in search_trains(q).trains:
            assert Fraction(math.prod(b for _, b in t.stages), math.prod(a for a, _ in t.stages)) == t.ratio
            assert t.error == (t.ratio - q.ratio) / q.ratio
            if flags.get("hunting"):
                assert all(math.gcd(a, b) == 1 for a, b in t.stages)
            if flags.get("coaxial"):
                assert len(set(t.centre_distances)) == 1


def test_coaxial_trains_at_two_modules_have_one_centre_distance_exactly() -> None:
    q = TrainQuery(
        Fraction(12), (2,), (10, 80), (10, 80), (Fraction("1"), Fraction("1.25")), coaxial=True, top=5
    )
    for t in search_trains(q).trains:
        (a1, b1), (a2, b2) = t.stages
        assert 1 * (a1 + b1) == Fraction("1.25") * (a2 + b2)


@pytest.mark.parametrize(
    ("low", "high", "max_num", "max_den"),
    [
        (Fraction(311, 99), Fraction(22, 7), 999, 299),  # ends that are fractions of the range
        (Fraction(22, 7), Fraction(22, 7), 999, 299),  # one point
        (Fraction(314159, 100000), Fraction(314160, 100000), 5000, 5000),  # narrow, around π
        (Fraction(3, 100), Fraction(1, 10), 50, 2000),  # below 1, the numerators bind
        (Fraction(7, 2), Fraction(9, 2), 400, 3000),  # above 1, the numerators bind
        (Fraction(1, 3), Fraction(1, 4), 100, 100),  # empty: low above high
        (Fraction(101, 1), Fraction(102, 1), 100, 100),  # empty: beyond every numerator
    ],
    ids=["pi-22/7", "one-point", "narrow-pi", "below-1", "above-1", "empty", "beyond"],
)
def test_the_farey_run_of_a_window_is_every_fraction_in_order(
    low: Fraction, high: Fraction, max_num: int, max_den: int
) -> None:
    expected = sorted(
        Fraction(p, q)
        for q in range(1, max_den + 1)
        for p in range(math.ceil(low * q), min(max_num, math.floor(high * q)) + 1)
        if p > 0 and math.gcd(p, q) == 1
    )
    assert [Fraction(p, q) for p, q in farey_between(low, high, max_num, max_den)] == expected


def test_a_tolerance_no_train_meets_names_the_best_there_is() -> None:
    q = TrainQuery(Fraction("3.14159265358979"), (1,), (10, 60), (10, 60), tolerance=Fraction(1, 10**6))
    with pytest.raises(GeometryError, match=r"the best is 14:44 \(22/7\), error 0\.000402"):
        search_trains(q)


# --------------------------------------------------------------------------- the command


def test_the_json_lists_exact_fractions_and_centre_distances() -> None:
    r = run(
        "train", "--ratio", "12", "--stages", "2", "--coaxial", "--teeth", "12:60", "--json", "--top", "3"
    )
    assert r.code == 0, r.err
    rows = json.loads(r.out)
    assert len(rows) == 3
    for row in rows:
        (a1, b1), (a2, b2) = row["stages"]
        ratio = Fraction(row["ratio"]["fraction"])
        assert ratio == Fraction(b1 * b2, a1 * a2)
        assert row["error"] == float((ratio - 12) / 12)
        assert row["centre_distances_mm"] == [(a1 + b1) / 2, (a2 + b2) / 2]
    assert [r["stages"] for r in rows[:2]] == [[[12, 48], [15, 45]], [[12, 54], [18, 48]]]
    assert rows[0]["error"] == rows[1]["error"] == 0


def test_per_gives_the_error_in_seconds() -> None:
    r = run("train", "--ratio", "365.2422", "--stages", "3", "--per", "year", "--top", "1", "--json")
    row = json.loads(r.out)[0]
    assert row["error_s_per_year"] == pytest.approx(row["error"] * 365.25 * 86_400)


@pytest.mark.parametrize(
    ("args", "code", "message"),
    [
        (["--ratio", "12", "--teeth", "30:20"], 2, "the range 30 to 20 is empty"),
        (["--ratio", "12", "--stages", "1"], 1, r"1 stage of these teeth span 0\.12 to 8\.33333"),
        (["--ratio", "12", "--stages", "1", "--coaxial"], 2, "one stage cannot bring the output back"),
        (["--ratio", "3.14159", "--stages", "1", "--exact"], 1, r"the best is 14:44 \(22/7\)"),
        (["--ratio", "0"], 2, "must be positive"),
        (["--ratio", "12", "--kerf", "0.1"], 2, "--kerf would do nothing"),
        (["--ratio", "12", "--exact", "--tolerance", "0.1"], 2, "not both"),
        (
            ["--ratio", "1.1", "--stages", "2", "--coaxial", "--modules", "1,0.7", "--teeth", "10:12"],
            1,
            r"run at module 1 from 10\.5 to 11\.5 mm; at module 0\.7 from 7\.35 to 8\.05 mm",
        ),
    ],
    ids=[
        "empty-range",
        "out-of-reach",
        "coaxial-one-stage",
        "no-exact",
        "zero",
        "kerf-unlisted",
        "exact-tol",
        "coaxial-impossible",
    ],
)
def test_refusals_carry_their_numbers(args: list[str], code: int, message: str) -> None:
    r = run("train", *args)
    assert r.code == code
    assert r.err.count("\n") == 1 and "Traceback" not in r.err
    assert __import__("re").search(message, r.err), r.err


def test_the_command_runs_as_a_process() -> None:
    p = subprocess.run(
        [sys.executable, "-m", "gearsvg", "train", "--ratio", "60", "--stages", "2", "--top", "1"],
        env=subprocess_env(),
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert p.returncode == 0, p.stderr
    assert p.stdout.split()[1:3] == ["12:90", "12:96"] and "ratio 60/1 = 60" in p.stdout


# --------------------------------------------------------------------------- the drawing


def test_a_drawn_coaxial_train_meshes_on_arbors_a_nanometre_apart() -> None:
    from gearsvg.assembly.pair import pair_report
    from gearsvg.assembly.train import TrainLayout, train_reports

    best = search_trains(TrainQuery(Fraction(12), (2,), (18, 81), (18, 81), coaxial=True, top=1)).trains[0]
    layout = TrainLayout.of(best, profile="involute", coaxial=True)
    c = [p.center_distance_mm for p in layout.pairs]
    assert abs(c[0] - c[1]) < 1e-6 and c[0] == pytest.approx(float(best.centre_distances[0]), abs=1e-6)
    assert layout.arbors[2].norm() < 1e-6  # the output back on the input's axis
    for pair, names in train_reports(layout):
        rep = pair_report(pair, names)
        assert rep.collision_mm == 0.0 and rep.least_gap_mm > 0.0


def test_a_laid_out_train_has_parts_apart(tmp_path: Path) -> None:
    out = tmp_path / "t.svg"
    r = run(
        "train",
        "--ratio",
        "3",
        "--stages",
        "2",
        "--teeth",
        "18:40",
        "--top",
        "1",
        "-o",
        str(out),
        "--kerf",
        "0.1",
    )
    assert r.code == 0, r.err
    from gearsvg.assembly.sheet import fitted_sheet, pack
    from gearsvg.assembly.train import TrainLayout, train_parts

    best = search_trains(TrainQuery(Fraction(3), (2,), (18, 40), (18, 40), top=1)).trains[0]
    parts = train_parts(TrainLayout.of(best, profile="involute"), 0.1, False, True)
    boxes = [p.bounds() for p in pack(parts, fitted_sheet(parts))]
    for (a0, b0, a1, b1), (c0, d0, c1, d1) in itertools.combinations(boxes, 2):
        assert a1 < c0 or c1 < a0 or b1 < d0 or d1 < b0
    assert out.read_bytes().startswith(b"<?xml")


def test_a_batch_train_table_draws_the_golden(tmp_path: Path) -> None:
    (tmp_path / "b.toml").write_text(
        '[[train]]\noutput = "mw.svg"\nratio = "12"\nstages = "2"\ncoaxial = true\n'
        'teeth = "18:100"\ntop = 1\n',
        encoding="utf-8",
    )
    r = run("batch", "b.toml", cwd=tmp_path)
    assert r.code == 0, r.err
    golden = Path(__file__).resolve().parent.parent / "samples" / "train-motion-work-12.svg"
    assert (tmp_path / "mw.svg").read_bytes() == golden.read_bytes()


def test_an_animated_train_turns_each_arbor_at_its_ratio(tmp_path: Path) -> None:
    import re

    out = tmp_path / "a.svg"
    r = run(
        "train",
        "--ratio",
        "3",
        "--stages",
        "2",
        "--teeth",
        "18:40",
        "--top",
        "1",
        "--animate",
        "-o",
        str(out),
    )
    assert r.code == 0, r.err
    # 18:27 and 18:36, drawn largest gear first: the input at 10 rpm (6 s a turn), the compound
    # arbor 36/18 times slower, the output 27/18 times slower again.
    durations = sorted(float(d) for d in re.findall(r'dur="([\d.]+)s"', out.read_text(encoding="utf-8")))
    assert durations == [6.0, 12.0, 12.0, 18.0]


def test_a_drawn_train_shows_its_stages_apart_and_its_plate_at_the_centre_distances() -> None:
    """The motion work drawn without --kerf: each stage in mesh, its arbors m·(a + b)/2 =
    49.5 mm apart; the stages and the plate the sheet's margin (5 mm) apart; the plate's two
    holes (the output back on the input's axis) 49.5 mm apart to the nanometre; arbor 1 named
    on both its gears and joined by a mark line."""
    from gearsvg.assembly.train import TrainLayout, train_parts
    from gearsvg.geometry import Contour, Drawing, MarkLine, MarkText

    best = search_trains(TrainQuery(Fraction(12), (2,), (18, 100), (18, 100), coaxial=True, top=1)).trains[0]
    assert best.stages == ((18, 81), (27, 72))
    parts = train_parts(TrainLayout.of(best, profile="involute", coaxial=True))
    assert [p.name for p in parts][-1] == "plate" and len(parts) == 5

    def centre(c: Contour) -> tuple[float, float]:
        x0, y0, x1, y1 = Drawing((c,)).bounds()
        return (x0 + x1) / 2.0, (y0 + y1) / 2.0

    # Every gear is bored for its 4 mm arbor: its first contour is the bore, round its centre.
    gears = [centre(p.contours[0]) for p in parts[:4]]
    for k in (0, 2):
        assert math.dist(gears[k], gears[k + 1]) == pytest.approx(49.5, abs=1e-6)
    boxes = [Drawing(p.contours).bounds() for p in parts]
    stage1, stage2 = ((min(b[0] for b in bs), max(b[2] for b in bs)) for bs in (boxes[:2], boxes[2:4]))
    assert stage2[0] - stage1[1] >= 5.0 - 1e-9
    assert boxes[4][0] - stage2[1] >= 5.0 - 1e-9
    holes = [centre(c) for c in parts[4].contours[:-1]]
    assert len(holes) == 2 and abs(math.dist(*holes) - 49.5) < 1e-6
    marks = [m for p in parts for m in p.marks]
    assert [m.text for m in marks if isinstance(m, MarkText)].count("arbor 1: 81 + 27") == 2
    join = [m for m in marks if isinstance(m, MarkLine) and math.dist(m.start, m.end) > 10.0]
    assert len(join) == 1
    assert {tuple(map(round, join[0].start)), tuple(map(round, join[0].end))} == {
        tuple(map(round, gears[1])),
        tuple(map(round, gears[2])),
    }
