"""gearsvg.parts.rack: the rack part's root fillets fit its spaces at every pressure angle."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry import Arc
from gearsvg.parts.rack import RackSpec, rack_contour
from gearsvg.parts.spec import GeometryError


def largest_fillet(alpha_deg: float, backlash_per_module: float = 0.0) -> float:
    """Independently: the rack's space is π/4 + jt/(4m) − 1.25·tan φ modules half wide on its
    root line, and a circle tangent to the root line and a flank at φ fits while ρ ≤ that ×
    cos φ/(1 − sin φ)."""
    a = math.radians(alpha_deg)
    half = math.pi / 4 + backlash_per_module / 4 - 1.25 * math.tan(a)
    return half * math.cos(a) / (1 - math.sin(a))


def fillet_radii(spec: RackSpec) -> set[float]:
    return {round(s.radius, 9) for s in rack_contour(spec).segments if isinstance(s, Arc)}


@pytest.mark.parametrize("angle", [24.0, 25.0, 28.0], ids=lambda a: f"{a:g}deg")
def test_steep_racks_shrink_their_fillets_to_fit(angle: float) -> None:
    """`rack -m 2 --teeth 10 -a 25` failed; the fillet now shrinks to fit, as a
    gear's cutting rack does (0.318·m at 25°)."""
    spec = RackSpec(2.0, 10, angle)
    want = 2.0 * min(0.38, largest_fillet(angle))
    assert spec.fillet_radius_mm == pytest.approx(want, rel=1e-8)
    assert fillet_radii(spec) == {round(spec.fillet_radius_mm, 9)}


def test_the_25_degree_fillet_is_0_318_m() -> None:
    assert RackSpec(1.0, 10, 25.0).fillet_radius_mm == pytest.approx(0.3179, abs=5e-5)


def test_a_20_degree_rack_keeps_iso_53s_fillet() -> None:
    assert fillet_radii(RackSpec(2.0, 10, 20.0)) == {0.76}


@pytest.mark.parametrize(
    ("angle", "coef", "most"),
    [(25.0, 0.38, "0.3179"), (28.0, 0.3, "0.201"), (30.0, 0.2, "0.1103")],
    ids=["25deg-0.38", "28deg-0.3", "30deg-0.2"],
)
def test_a_fillet_that_does_not_fit_is_refused_with_advice_that_works(
    angle: float, coef: float, most: str
) -> None:
    with pytest.raises(GeometryError) as err:
        RackSpec(2.0, 10, angle, fillet_coef=coef)
    text = str(err.value)
    assert f"take at most {most}·m; lower fillet or raise backlash" in text
    assert "shift" not in text  # a shift only moves a rack's profile: it cannot help


def test_a_fillet_that_fits_is_drawn_as_given() -> None:
    assert fillet_radii(RackSpec(2.0, 10, 25.0, fillet_coef=0.2)) == {0.4}


@pytest.mark.parametrize("angle", [33.0, 35.0], ids=lambda a: f"{a:g}deg")
def test_spaces_that_close_above_the_root_line_are_refused(angle: float) -> None:
    assert largest_fillet(angle) < 0
    with pytest.raises(GeometryError, match="spaces close above its root line"):
        rack_contour(RackSpec(2.0, 10, angle))


@pytest.mark.parametrize(
    ("args", "code", "text"),
    [
        (["-a", "25"], 0, ""),
        (["-a", "24"], 0, ""),
        (["-a", "25", "--fillet", "0.2"], 0, ""),
        (["-a", "25", "--fillet", "0.38"], 1, "take at most 0.3179·m; lower fillet or raise backlash"),
    ],
    ids=["25deg", "24deg", "25deg-fillet-0.2", "25deg-fillet-0.38-refused"],
)
def test_the_rack_command_draws_steep_racks_and_takes_a_fillet(
    args: list[str], code: int, text: str, tmp_path
) -> None:  # type: ignore[no-untyped-def]
    """Through the command: `rack -m 2 --teeth 10 -a 25` is drawn; --fillet sets it."""
    from tests.conftest import run

    out = tmp_path / "r.svg"
    r = run("rack", "-m", "2", "--teeth", "10", *args, "-o", str(out))
    assert r.code == code, r.err
    assert text in r.err and out.exists() == (code == 0)
