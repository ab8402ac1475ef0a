"""A written file is always cuttable: no two cut paths cross or touch.

Every file is read back as a reader reads it (tests/readback.py: svgelements, flattened finely)
and its cut paths are checked pairwise with shapely: they must not intersect, and must lie
apart by more than TOUCH_MM.
"""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import pytest
from shapely.geometry import LinearRing

from tests.conftest import run
from tests.readback import svg_outlines

#: Closer than this the beam would cut two paths as one: well under any kerf (0.1–0.3 mm),
#: well over the readers' flattening (1 µm here).
TOUCH_MM = 0.005


def box_gap(p: tuple[float, ...], q: tuple[float, ...]) -> float:
    """The distance between two bounding boxes (x0, y0, x1, y1): no more than the distance
    between anything inside them, and 0 where they overlap."""
    return math.hypot(max(p[0] - q[2], q[0] - p[2], 0.0), max(p[1] - q[3], q[1] - p[3], 0.0))


def least_gap_mm(data: bytes) -> float:
    """The least distance between two of the file's cut paths (shapely's), after asserting
    that no two cross or touch.  Paths whose boxes lie apart cannot meet, and are measured
    only while their boxes' gap is under the least so far: the same least, about a third of
    the time on a train's tens of paths."""
    rings = [LinearRing(o.points) for o in svg_outlines(data, 1e-4)]
    boxes = [ring.bounds for ring in rings]
    pairs = sorted(
        (box_gap(boxes[i], boxes[j]), i, j) for i in range(len(rings)) for j in range(i + 1, len(rings))
    )
    for gap, i, j in pairs:
        assert gap > 0.0 or not rings[i].intersects(rings[j]), "two cut paths cross or touch"
    least = math.inf
    for gap, i, j in pairs:
        if gap >= least:
            break
        least = min(least, rings[i].distance(rings[j]))
    return least


def circles_svg(*circles: tuple[float, float, float]) -> bytes:
    """An SVG of cut circles (x, y, r), each a path of two half arcs."""
    paths = "".join(
        f'<path id="cut{i}" d="M {x - r} {y} A {r} {r} 0 1 0 {x + r} {y} A {r} {r} 0 1 0 {x - r} {y} Z"'
        ' fill="none" stroke="black"/>'
        for i, (x, y, r) in enumerate(circles)
    )
    return (
        '<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">'
        f"{paths}</svg>"
    ).encode()


GAPS = {
    # (circles, the least gap between them, or None where two cross or touch)
    "apart": ([(20, 20, 5), (40, 20, 5), (80, 80, 3)], 10.0),
    "nested": ([(50, 50, 20), (50, 50, 5), (80, 80, 3)], 15.0),
    "nested-off-centre": ([(50, 50, 20), (60, 50, 5)], 5.0),
    "far-box-first": ([(10, 10, 2), (90, 90, 2), (50, 50, 30), (50, 50, 29)], 1.0),
    # The nested pair's boxes overlap (gap 0, distance 15); the small pair's lie 14 apart.
    "nearer-pair-later": ([(50, 50, 20), (50, 50, 5), (5, 90, 2), (23, 90, 2)], 14.0),
    "crossing": ([(20, 20, 5), (28, 20, 5)], None),
    "touching": ([(20, 20, 5), (30, 20, 5)], None),
}


@pytest.mark.parametrize(("circles", "gap"), GAPS.values(), ids=GAPS.keys())
def test_least_gap_is_the_least_over_every_pair(
    circles: list[tuple[float, float, float]], gap: float | None
) -> None:
    """least_gap_mm skips pairs by their boxes: it still finds the least of shapely's distances
    over all pairs, and still refuses two paths that cross or touch."""
    data = circles_svg(*circles)
    if gap is None:
        with pytest.raises(AssertionError, match="two cut paths cross or touch"):
            least_gap_mm(data)
        return
    rings = [LinearRing(o.points) for o in svg_outlines(data, 1e-4)]
    every = min(a.distance(b) for a, b in itertools.combinations(rings, 2))
    assert least_gap_mm(data) == every == pytest.approx(gap, abs=1e-3)


CUT = [
    pytest.param(["pair", "-m", "2", "-z", "18", "--mate", "40", "--kerf", "0.15"], id="pair-kerf-0.15"),
    pytest.param(
        ["pair", "-m", "2", "-z", "18", "--mate", "40", "--internal", "--kerf", "0.15"], id="ring-kerf-0.15"
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "18", "--mate", "40", "--plate", "--kerf", "0.3"], id="plate-kerf-0.3"
    ),
    pytest.param(
        ["planetary", "-m", "1", "--sun", "20", "--ring", "60", "--planets", "4", "--kerf", "0.1"],
        id="planetary-kerf-0.1",
    ),
    pytest.param(
        ["pair", "-m", "2", "-z", "10", "--mate", "12", "--rack", "--kerf", "0.2"], id="rack-pair-kerf-0.2"
    ),
]


@pytest.mark.parametrize("args", CUT)
def test_kerfed_assemblies_are_laid_out_apart(args: list[str]) -> None:
    """With --kerf the parts lie apart (on a sheet sized to fit): each kerfed outline grows by
    K/2 into its mate's, which crossed it by 0.48 mm² on the pair before."""
    r = run(*args, "--format", "svg", "-o", "-")
    assert r.code == 0, r.err
    assert least_gap_mm(r.data) > TOUCH_MM


def test_an_assembly_view_keeps_its_backlash_between_the_parts() -> None:
    """Without kerf the pair stays in mesh, an assembly view, its backlash (0.08 mm) apart."""
    r = run("pair", "-m", "2", "-z", "18", "--mate", "40", "--format", "svg", "-o", "-")
    assert r.code == 0, r.err
    assert 0.02 < least_gap_mm(r.data) < 0.1


@pytest.mark.parametrize(
    "args",
    [
        pytest.param(["pair", "-m", "2", "-z", "18", "--mate", "40", "--backlash", "0"], id="pair"),
        pytest.param(
            ["pair", "-m", "5", "-z", "22", "--mate", "42", "--internal", "--backlash", "0"], id="ring"
        ),
        pytest.param(["pair", "-m", "2", "-z", "10", "--mate", "20", "--rack", "--backlash", "0"], id="rack"),
    ],
)
def test_parts_that_touch_in_mesh_are_refused(args: list[str], tmp_path: Path) -> None:
    out = tmp_path / "p.svg"
    r = run(*args, "-o", str(out))
    assert r.code == 1 and not out.exists()
    assert "apart as laid out, under the" in r.err and "(0.005·m) a cut needs between them" in r.err
    assert "give --sheet to lay them out apart" in r.err


def test_parts_that_touch_in_mesh_can_be_cut_from_a_sheet() -> None:
    r = run(
        "pair",
        "-m",
        "2",
        "-z",
        "18",
        "--mate",
        "40",
        "--backlash",
        "0",
        "--sheet",
        "300x200",
        "--format",
        "svg",
        "-o",
        "-",
    )
    assert r.code == 0, r.err
    assert least_gap_mm(r.data) > TOUCH_MM


#: The goldens' trains (samples/cases.txt), and one on a triangle of arbors.
TRAINS = {
    "motion-work-12": ["--ratio", "12", "--stages", "2", "--coaxial", "--teeth", "18:100"],
    "going-60-cycloidal": ["--ratio", "1/60", "--stages", "3", "--profile", "cycloidal", "--pinion", "8:12"],
    "pi-2": ["--ratio", "3.14159265358979", "--stages", "2"],
    # Three coaxial stages, their arbors on a triangle.
    "coaxial-3": ["--ratio", "12", "--stages", "3", "--coaxial", "--teeth", "12:40"],
}


@pytest.mark.parametrize(
    "extra",
    [
        pytest.param([], id="default"),
        pytest.param(["--kerf", "0.1"], id="kerf-0.1"),
        pytest.param(["--sheet", "600x400"], id="sheet"),
    ],
)
@pytest.mark.parametrize("train", list(TRAINS.values()), ids=list(TRAINS))
def test_a_drawn_train_is_cuttable(train: list[str], extra: list[str]) -> None:
    """A train's stages (each pair in mesh) and its plate lie apart: the 72- and 81-tooth
    wheels of the motion work, drawn on their arbors, crossed each other."""
    r = run("train", *train, "--top", "1", *extra, "--format", "svg", "-o", "-")
    assert r.code == 0, r.err
    assert least_gap_mm(r.data) > TOUCH_MM
