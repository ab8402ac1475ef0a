"""GearSpec: defaults, derived radii, and refusals with their exact messages."""

from __future__ import annotations

import math

import pytest

from gearsvg.parts.gear import gear_drawing
from gearsvg.parts.spec import GearSpec, GeometryError


def test_external_defaults_and_radii() -> None:
    s = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25)
    assert (s.involute.ha, s.involute.hf, s.involute.rho_f) == (1.0, 1.25, 0.375)
    assert s.pitch_diameter_mm == 51.0
    assert s.involute.base_diameter_mm == pytest.approx(51.0 * math.cos(math.radians(25)), rel=1e-15)
    assert s.tip_diameter_mm == 57.0
    assert s.root_diameter_mm == 43.5
    assert s.circular_pitch_mm == pytest.approx(3 * math.pi)
    assert s.involute.tooth_thickness_mm == pytest.approx(1.5 * math.pi)
    assert not s.involute.fillet_reduced


def test_internal_defaults_and_rim() -> None:
    s = GearSpec(module_mm=5, teeth=42, internal=True)
    assert (s.involute.ha, s.involute.hf, s.involute.rho_f) == (0.6, 1.25, 0.375)
    assert s.tip_diameter_mm == 204.0
    assert s.root_diameter_mm == 222.5
    assert s.rim_diameter_mm == 222.5 + 30.0
    assert GearSpec(module_mm=5, teeth=42, internal=True, outer_diameter_mm=300).rim_diameter_mm == 300


def test_overrides() -> None:
    s = GearSpec(module_mm=2, teeth=30, addendum_coef=0.8, dedendum_coef=1.4, fillet_coef=0.2)
    assert s.tip_radius_mm == 30 + 1.6
    assert s.root_radius_mm == 30 - 2.8
    assert s.involute.fillet_radius_mm == pytest.approx(0.4)


def test_default_fillet_shrinks_to_fit_a_narrow_ring_space() -> None:
    s = GearSpec(module_mm=1, teeth=42, pressure_angle_deg=25, internal=True)
    assert s.involute.fillet_reduced
    assert 0.2 < s.involute.rho_f < 0.375
    gear_drawing(s)  # builds


def test_explicit_fillet_is_never_shrunk() -> None:
    with pytest.raises(
        GeometryError,
        match=r"fillet 0\.375·m = 0\.375 mm is too big for the ring's tooth space: "
        r"at most 0\.2453·m = 0\.2453 mm fits",
    ):
        gear_drawing(GearSpec(module_mm=1, teeth=42, pressure_angle_deg=25, internal=True, fillet_coef=0.375))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        pytest.param(
            dict(module_mm=0), "module 0 is outside the allowed range 0.01 to 1000 mm", id="module-zero"
        ),
        pytest.param(dict(module_mm=math.nan), "module nan is outside", id="module-nan"),
        pytest.param(dict(teeth=2), "teeth 2 is outside the allowed range 3 to 20000", id="teeth-few"),
        pytest.param(dict(teeth=17.5), "teeth must be a whole number", id="teeth-fraction"),
        pytest.param(
            dict(pressure_angle_deg=40),
            "pressure-angle 40 is outside the allowed range 10 to 35 degrees",
            id="angle",
        ),
        pytest.param(
            dict(addendum_coef=0), "addendum 0 is outside the allowed range more than 0", id="addendum"
        ),
        pytest.param(dict(fit="bezier"), "fit 'bezier' is not one of minimax, higuchi", id="fit"),
        pytest.param(dict(internal=True, bore_mm=5), "bore applies to external gears", id="bore-on-ring"),
        pytest.param(dict(outer_diameter_mm=90), "outer-diameter applies to internal", id="rim-on-external"),
    ],
)
def test_invalid_values(kwargs: dict[str, object], message: str) -> None:
    args: dict[str, object] = dict(module_mm=3, teeth=17)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message) as info:
        GearSpec(**args)  # type: ignore[arg-type]
    assert not isinstance(info.value, GeometryError)


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        pytest.param(
            dict(module_mm=3, teeth=17, bore_mm=50),
            "bore 50 mm must be smaller than the root diameter 43.5 mm",
            id="bore",
        ),
        pytest.param(
            dict(module_mm=5, teeth=42, internal=True, outer_diameter_mm=200),
            "outer-diameter 200 mm must be larger than the ring's root diameter 222.5 mm",
            id="rim",
        ),
        pytest.param(
            dict(module_mm=1, teeth=3, dedendum_coef=2),
            "dedendum 2·m = 2 mm is deeper than the pitch radius 1.5 mm",
            id="root-vanishes",
        ),
    ],
)
def test_spec_geometry_errors(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(GeometryError, match=message):
        GearSpec(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        pytest.param(
            dict(module_mm=3, teeth=17, fillet_coef=1.0),
            r"fillet 1·m = 3 mm is too big for the tooth space: at most 0\.6084·m = 1\.8251 mm fits",
            id="fillet",
        ),
        pytest.param(
            dict(module_mm=3, teeth=17, addendum_coef=2.0),
            "teeth come to a point at diameter 59.9697 mm, below the tip diameter 63 mm",
            id="pointed",
        ),
        pytest.param(
            dict(module_mm=1, teeth=6, internal=True),
            "the ring's tooth spaces close to a point at diameter 8.4553 mm, inside its root diameter 8.5 mm",
            id="ring-few-teeth",
        ),
        pytest.param(
            dict(module_mm=1, teeth=40, pressure_angle_deg=35),
            "neighbouring teeth meet above the root diameter 37.5 mm",
            id="teeth-overlap-at-root",
        ),
    ],
)
def test_unbuildable_geometry(kwargs: dict[str, object], message: str) -> None:
    with pytest.raises(GeometryError, match=message):
        gear_drawing(GearSpec(**kwargs))  # type: ignore[arg-type]


def test_spec_is_frozen() -> None:
    s = GearSpec(module_mm=1, teeth=20)
    with pytest.raises(AttributeError):
        s.teeth = 21  # type: ignore[misc]
