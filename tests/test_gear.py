"""gearsvg.parts.gear: a gear as a part, and its marks' label on solid material."""

from __future__ import annotations

import pytest
import shapely
from shapely.geometry import Polygon, box

from gearsvg.geometry import MarkText
from gearsvg.parts.gear import gear_part
from gearsvg.parts.hub import HubSpec
from gearsvg.parts.spec import GearSpec


def polygon(contour) -> Polygon:  # type: ignore[no-untyped-def]
    return Polygon([s.point(k / 32) for s in contour.segments for k in range(32)])


def label_of(spec: GearSpec) -> MarkText | None:
    texts = [m for m in gear_part(spec, marks=True).marks if isinstance(m, MarkText)]
    assert len(texts) <= 1
    return texts[0] if texts else None


def on_material(spec: GearSpec, text: MarkText) -> bool:
    """Independently of the placement: the label's generous box (one em per character, one em
    up, centred on its baseline) lies inside the outline, off every hole and cut-out."""
    part = gear_part(spec)
    *holes, outline = part.contours
    solid = polygon(outline)
    for h in holes:
        solid = solid.difference(polygon(h))
    w = text.height * len(text.text)
    x, y = text.position
    return bool(solid.contains(box(x - w / 2, y, x + w / 2, y + text.height)))


CASES = [
    pytest.param(
        GearSpec(module_mm=2, teeth=60, bore_mm=8, hub=HubSpec(spokes=5, hub_mm=24, rim_mm=8)),
        id="spoked-m2z60",
    ),
    pytest.param(
        GearSpec(
            module_mm=2, teeth=40, bore_mm=10, hub=HubSpec(holes=6, hole_diameter_mm=6, hole_circle_mm=44)
        ),
        id="bolt-holes-m2z40",
    ),
    pytest.param(GearSpec(module_mm=1, teeth=30, bore_mm=12), id="bore-12-m1z30"),
    pytest.param(GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25), id="plain-m3z17"),
    pytest.param(GearSpec(module_mm=5, teeth=42, internal=True), id="ring-m5z42"),
]


@pytest.mark.parametrize("spec", CASES)
def test_the_label_lies_on_solid_material(spec: GearSpec) -> None:
    text = label_of(spec)
    assert text is not None
    if spec.internal:
        # A ring's material is its rim, between the root and rim circles.
        rim = spec.rim_diameter_mm
        assert rim is not None
        w = text.height * len(text.text)
        corners = [
            (text.position.x + dx, text.position.y + dy) for dx in (-w / 2, w / 2) for dy in (0, text.height)
        ]
        assert all(
            spec.root_radius_mm < shapely.Point(c).distance(shapely.Point(0, 0)) < rim / 2 for c in corners
        )
    else:
        assert on_material(spec, text)


def test_a_plain_gear_keeps_its_label_below_the_cross_at_full_height() -> None:
    spec = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25)
    text = label_of(spec)
    assert text is not None and text.height == pytest.approx(min(6.0, max(1.5, 25.5 / 12)))
    assert text.position.y < 0 and text.text == "z=17 m=3 25deg"


def test_the_old_placement_would_cross_the_spokes() -> None:
    """The check itself can fail: the label where it used to be, under the cross at 5 mm, cuts
    the spoked sample's cut-outs."""
    spec = CASES[0].values[0]
    old = MarkText(label_of(spec).position._replace(x=0.0, y=-1.0 - 7.5), "z=60 m=2 20deg", 5.0)  # type: ignore[union-attr]
    assert not on_material(spec, old)


def test_a_label_that_fits_nowhere_is_left_out() -> None:
    spec = GearSpec(module_mm=0.5, teeth=12, bore_mm=3.0)
    assert label_of(spec) is None
