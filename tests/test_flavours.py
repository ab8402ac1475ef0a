"""Marks, DXF flavours (R12, R2010, splines), inch-sized SVG and sheet layouts."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import ezdxf
import pytest
import shapely
from click.testing import CliRunner
from shapely.geometry import Polygon

from gearsvg.assembly.involute_mesh import make_pair
from gearsvg.assembly.pair import pair_parts
from gearsvg.assembly.sheet import Sheet, pack
from gearsvg.cli import cli
from gearsvg.parts.gear import gear_part
from gearsvg.parts.spec import GearSpec, GeometryError
from tests.conftest import cli_bytes
from tests.dxfio import read_dxf
from tests.meshcheck import contour_points
from tests.oracle import ExactGear

SVG = "{http://www.w3.org/2000/svg}"
#: Spline-mode ARCs are solved through their written end points (gearsvg.writers.dxf).
CHAIN_TOL_MM = 1e-8


def dxf(*args: str) -> ezdxf.document.Drawing:
    doc = read_dxf(cli_bytes(*args, "--format", "dxf"))
    assert not doc.audit().has_errors
    return doc


ARTICLE = ("gear", "-m", "3", "-z", "17", "-a", "25")


# ------------------------------------------------------------------ marks


def test_dxf_marks_on_their_own_layer_never_cut() -> None:
    doc = dxf(*ARTICLE, "--bore", "10", "--marks")
    by_layer: dict[str, list[str]] = {}
    for e in doc.modelspace():
        by_layer.setdefault(e.dxf.layer, []).append(e.dxftype())
    assert sorted(by_layer["CUT"]) == ["LWPOLYLINE", "LWPOLYLINE"]
    assert sorted(by_layer["MARK"]) == ["CIRCLE", "LINE", "LINE", "TEXT"]
    circle = next(e for e in doc.modelspace() if e.dxftype() == "CIRCLE")
    assert circle.dxf.radius == pytest.approx(25.5)  # the pitch circle
    text = next(e for e in doc.modelspace() if e.dxftype() == "TEXT")
    assert text.dxf.text == "z=17 m=3 25deg"
    assert doc.layers.get("MARK").dxf.color != doc.layers.get("CUT").dxf.color


def test_svg_marks_in_their_own_colour() -> None:
    root = ET.fromstring(cli_bytes(*ARTICLE, "--marks", "--mark-color", "#0000ff", "--stroke", "red"))
    cut = [p for p in root.findall(f"{SVG}path")]
    assert cut and all(p.get("stroke") == "red" for p in cut)
    marks = root.find(f"{SVG}g[@id='marks']")
    assert marks is not None and marks.get("stroke") == "#0000ff"
    circle = marks.find(f"{SVG}circle")
    assert circle is not None and float(circle.get("r", "")) == 25.5
    text = marks.find(f"{SVG}text")
    assert text is not None and text.text == "z=17 m=3 25deg" and text.get("fill") == "#0000ff"


# ------------------------------------------------------------------ DXF versions


def test_r12_is_closed_polylines_with_the_same_vertices() -> None:
    r12 = dxf(*ARTICLE, "--bore", "10", "--dxf-version", "R12")
    r2000 = dxf(*ARTICLE, "--bore", "10")
    assert r12.dxfversion == "AC1009"
    # Not R12 variables, added by hand so that readers take the file for mm (README, "DXF flavours").
    assert (r12.header["$INSUNITS"], r12.header["$MEASUREMENT"]) == (4, 1)
    polys = list(r12.modelspace())
    assert [e.dxftype() for e in polys] == ["POLYLINE", "POLYLINE"]
    lw = list(r2000.modelspace())
    for p, q in zip(polys, lw, strict=True):
        assert p.is_closed
        v12 = [(v.dxf.location.x, v.dxf.location.y, v.dxf.bulge) for v in p.vertices]
        v2000 = [tuple(x) for x in q.get_points("xyb")]
        assert v12 == v2000  # the same rounded numbers


def test_r2010() -> None:
    doc = dxf(*ARTICLE, "--dxf-version", "R2010")
    assert doc.dxfversion == "AC1024"
    assert doc.header["$INSUNITS"] == 4
    assert [e.dxftype() for e in doc.modelspace()] == ["LWPOLYLINE"]


@pytest.mark.parametrize("version", ["R2000", "R2010"])
def test_spline_flavour_is_exact_and_chained(version: str) -> None:
    doc = dxf(*ARTICLE, "--dxf-curves", "spline", "--dxf-version", version)
    ents = list(doc.modelspace())
    assert {e.dxftype() for e in ents} == {"LINE", "ARC", "SPLINE"}
    exact = ExactGear(3, 17, 25)
    splines = [e for e in ents if e.dxftype() == "SPLINE"]
    assert len(splines) == 2 * 17  # one per flank
    for sp in splines:
        assert sp.dxf.degree == 3
        assert sp.fit_point_count() == 0
        assert sp.control_point_count() == 7  # two Béziers sharing an end point
        assert list(sp.knots) == [0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2]
        worst = max(exact.flank_distance(p.x, p.y) for p in sp.construction_tool().approximate(400))
        assert worst <= 0.05e-3 + 1e-5  # the fit, plus the 5-decimal rounding
    # End to end: each entity starts where the one before it ends (ARCs run CCW either way).
    ends: list[tuple[tuple[float, float], tuple[float, float]]] = []
    for e in ents:
        if e.dxftype() == "LINE":
            a, b = e.dxf.start, e.dxf.end
        elif e.dxftype() == "ARC":
            a, b = e.start_point, e.end_point
        else:
            a, b = e.control_points[0], e.control_points[-1]
        ends.append(((float(a[0]), float(a[1])), (float(b[0]), float(b[1]))))
    for (a0, a1), (b0, b1) in zip(ends, ends[1:] + ends[:1], strict=True):
        gap = min(math.dist(p, q) for p in (a0, a1) for q in (b0, b1))
        assert gap <= CHAIN_TOL_MM


def test_spline_needs_r2000() -> None:
    r = CliRunner().invoke(
        cli, [*ARTICLE, "--dxf-curves", "spline", "--dxf-version", "R12", "--format", "dxf"]
    )
    assert r.exit_code == 2
    assert "R12 has no SPLINE" in r.stderr


# ------------------------------------------------------------------ SVG units and sheets


def test_inch_document_keeps_mm_geometry() -> None:
    mm = ET.fromstring(cli_bytes(*ARTICLE))
    inch = ET.fromstring(cli_bytes(*ARTICLE, "--units", "in"))
    assert inch.get("viewBox") == mm.get("viewBox")
    w_mm = float(mm.get("width", "")[:-2])  # written to 3 decimals of a mm
    assert inch.get("width", "").endswith("in")
    assert float(inch.get("width", "")[:-2]) == pytest.approx(w_mm / 25.4, abs=0.0005 / 25.4 + 5e-6)
    assert [p.get("d") for p in inch.iter(f"{SVG}path")] == [p.get("d") for p in mm.iter(f"{SVG}path")]


def test_sheet_layout_keeps_parts_apart_and_inside() -> None:
    pr = make_pair(GearSpec(module_mm=2, teeth=16), 40)
    from gearsvg.assembly.plate import PlateSpec

    parts = pack(pair_parts(pr, PlateSpec()), Sheet(300, 200, 5))
    outlines = [Polygon(contour_points(p.contours[-1])) for p in parts]
    for i, a in enumerate(outlines):
        x0, y0, x1, y1 = a.bounds
        assert x0 >= 5 - 1e-9 and y0 >= 5 - 1e-9 and x1 <= 295 + 1e-9 and y1 <= 195 + 1e-9
        shapely.prepare(a)  # an indexed test, where a.distance(b) compares every pair of edges
        for b in outlines[i + 1 :]:
            assert not shapely.dwithin(a, b, 5 - 1e-6), f"parts {a.distance(b):.6f} mm apart"


def test_sheet_page_is_the_sheet() -> None:
    root = ET.fromstring(cli_bytes("pair", "-m", "2", "-z", "16", "--mate", "40", "--sheet", "300x200"))
    assert (root.get("width"), root.get("height"), root.get("viewBox")) == (
        "300mm",
        "200mm",
        "0 -200 300 200",
    )
    root = ET.fromstring(cli_bytes(*ARTICLE, "--units", "in", "--sheet", "4x3", "--margin", "0.25"))
    assert (root.get("width"), root.get("height")) == ("4in", "3in")
    assert root.get("viewBox") == "0 -76.2 101.6 76.2"


def test_sheet_too_small_fails() -> None:
    with pytest.raises(
        GeometryError, match=r"the gear \(5[0-9.]+ × 5[0-9.]+ mm\) does not fit on the sheet 50 × 50 mm"
    ):
        pack([gear_part(GearSpec(module_mm=3, teeth=17))], Sheet(50, 50, 5))
    r = CliRunner().invoke(
        cli, ["pair", "-m", "2", "-z", "16", "--mate", "40", "--sheet", "100x100", "--format", "dxf"]
    )
    assert r.exit_code == 1
    assert (
        "do not all fit on the sheet 100 × 100 mm with a margin of 5 mm: the pinion is left over" in r.stderr
    )


def test_sheet_bad_size_is_a_usage_error() -> None:
    r = CliRunner().invoke(cli, [*ARTICLE, "--sheet", "300by200"])
    assert r.exit_code == 2
    assert "'--sheet': '300by200' is not WxH" in r.stderr
    r = CliRunner().invoke(cli, [*ARTICLE, "--margin", "3"])
    assert r.exit_code == 2 and "give --sheet too" in r.stderr


def test_sheet_does_not_change_the_parts() -> None:
    """Moved, not redrawn: every part's outline is its unmoved outline translated."""
    part = gear_part(GearSpec(module_mm=3, teeth=17))
    (moved,) = pack([part], Sheet(100, 100, 5))
    a, b = contour_points(part.contours[0]), contour_points(moved.contours[0])
    dx, dy = b[0][0] - a[0][0], b[0][1] - a[0][1]
    assert all(
        math.isclose(q[0] - p[0], dx, abs_tol=1e-9) and math.isclose(q[1] - p[1], dy, abs_tol=1e-9)
        for p, q in zip(a, b, strict=True)
    )
