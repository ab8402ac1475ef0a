"""Geometric truth of the drawn outline, checked against the exact formulas in tests/oracle.py.

The drawn curves are sampled from the contour's own segments (control points, arc ends and
radii).  The exact flank is the textbook involute of the gear: nothing here reuses the
package's involute, fit or tooth code.
"""

from __future__ import annotations

import math

import pytest

from gearsvg.parts.gear import toothed_contour
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.involute_tooth import tooth_period
from tests.oracle import ExactGear, Piece, angle_between_deg, joints, pieces_of, radius_crossing

#: Required accuracy, per mm of module, over the grid.
MINIMAX_UM_PER_MM = 0.03
HIGUCHI_UM_PER_MM = 0.1
#: Samples per cubic: the error has at most three humps per cubic, each much wider than 1/200.
SAMPLES = 200
#: Joints other than the tip corners must be tangent within this.
TANGENT_BREAK_DEG = 0.01
#: Radii of arcs and end points are built from exact formulas: agreement to float rounding.
RADIUS_RTOL = 1e-12

EXTERNAL_TEETH = (8, 12, 17, 30, 60, 100, 200)
INTERNAL_TEETH = (24, 42, 60, 100, 200)
ANGLES = (14.5, 20.0, 25.0)
MODULES = (0.5, 3.0, 10.0)

GRID = [
    pytest.param(m, z, a, False, id=f"ext-m{m:g}-z{z}-a{a:g}")
    for m in MODULES
    for z in EXTERNAL_TEETH
    for a in ANGLES
] + [
    pytest.param(m, z, a, True, id=f"int-m{m:g}-z{z}-a{a:g}")
    for m in MODULES
    for z in INTERNAL_TEETH
    for a in ANGLES
]


def sampled_teeth(z: int) -> set[int]:
    return {0, 1, z // 2, z - 1}


def drawn(m: float, z: int, a: float, internal: bool, fit: str = "minimax") -> tuple[ExactGear, list[Piece]]:
    """The article's form (arc root); tests/test_generate.py checks the rack-cut root."""
    spec = GearSpec(module_mm=m, teeth=z, pressure_angle_deg=a, internal=internal, fit=fit, root="arc")
    exact = ExactGear(m, z, a, internal, rho=spec.involute.rho_f)
    return exact, pieces_of(toothed_contour(spec))


def max_flank_deviation_um(exact: ExactGear, pieces: list[Piece], teeth: set[int] | None = None) -> float:
    """Largest distance (µm) of any sampled cubic point from the nearest exact flank."""
    per_tooth = len(pieces) // exact.z
    worst = 0.0
    for i, p in enumerate(pieces):
        if p.kind != "cubic" or (teeth is not None and i // per_tooth not in teeth):
            continue
        for x, y in p.samples(SAMPLES):
            worst = max(worst, exact.flank_distance(x, y))
    return worst * 1000.0


@pytest.mark.parametrize(
    ("fit", "limit_um"),
    [pytest.param("minimax", 0.05, id="minimax"), pytest.param("higuchi", 0.2, id="higuchi")],
)
def test_article_gear_flank_accuracy(fit: str, limit_um: float) -> None:
    exact, pieces = drawn(3.0, 17, 25.0, False, fit)
    dev = max_flank_deviation_um(exact, pieces)
    assert dev <= limit_um
    # Not vacuous: a perfect fit would be suspicious; both fits have a real, known error.
    assert dev > limit_um / 10


@pytest.mark.parametrize(("m", "z", "a", "internal"), GRID)
def test_minimax_accuracy_grid(m: float, z: int, a: float, internal: bool) -> None:
    exact, pieces = drawn(m, z, a, internal)
    assert max_flank_deviation_um(exact, pieces, sampled_teeth(z)) <= MINIMAX_UM_PER_MM * m


#: The one grid corner where snapped Higuchi exceeds 0.1 µm/mm (see the README): z = 8 at 25°,
#: whose flank runs from the base circle over the longest roll angle of the grid.  The
#: unsnapped series stays at 0.078 µm/mm there; snapping its ends onto the involute, as the
#: method requires, adds the end error back as a bump and measures 0.1126 µm/mm.
HIGUCHI_Z8_25_UM_PER_MM = 0.115
HIGUCHI_CASES = [p for p in GRID if p.values[0] == 3.0 and p.values[1:3] != (8, 25.0)]


@pytest.mark.parametrize(("m", "z", "a", "internal"), HIGUCHI_CASES)
def test_higuchi_accuracy_grid(m: float, z: int, a: float, internal: bool) -> None:
    exact, pieces = drawn(m, z, a, internal, "higuchi")
    assert max_flank_deviation_um(exact, pieces, sampled_teeth(z)) <= HIGUCHI_UM_PER_MM * m


@pytest.mark.parametrize("m", [pytest.param(m, id=f"m{m:g}") for m in MODULES])
def test_higuchi_z8_25_corner(m: float) -> None:
    exact, pieces = drawn(m, 8, 25.0, False, "higuchi")
    dev = max_flank_deviation_um(exact, pieces, {0}) / m
    assert HIGUCHI_UM_PER_MM < dev <= HIGUCHI_Z8_25_UM_PER_MM


def test_deviation_oracle_detects_a_wrong_gear() -> None:
    """The oracle must fail a flank that is not the gear's: the same drawing, judged as z+1."""
    exact, pieces = drawn(3.0, 17, 25.0, False)
    wrong = ExactGear(3.0, 18, 25.0)
    assert max_flank_deviation_um(wrong, pieces, {0}) > 100 * 0.05
    thin = ExactGear(3.0, 17, 25.5)  # half a degree off in pressure angle
    assert max_flank_deviation_um(thin, pieces, {0}) > 0.05
    assert max_flank_deviation_um(exact, pieces, {0}) <= 0.05


@pytest.mark.parametrize(("m", "z", "a", "internal"), GRID[::7])
def test_tip_and_root_radii(m: float, z: int, a: float, internal: bool) -> None:
    exact, pieces = drawn(m, z, a, internal)
    radii = [math.hypot(x, y) for p in pieces for x, y in p.samples(8)]
    assert max(radii) == pytest.approx(exact.rf if internal else exact.ra, rel=1e-9)
    assert min(radii) == pytest.approx(exact.ra if internal else exact.rf, rel=1e-9)
    # Flank ends lie exactly on the tip circle: every cubic end next to a tip arc.
    tip = exact.ra
    for a_, b_ in joints(pieces):
        if a_.kind == "cubic" and b_.kind == "arc" and b_.radius == pytest.approx(tip, rel=1e-9):
            assert math.hypot(*a_.end) == pytest.approx(tip, rel=RADIUS_RTOL)


@pytest.mark.parametrize(("m", "z", "a", "internal"), GRID[::5])
def test_tooth_thickness_on_pitch_circle(m: float, z: int, a: float, internal: bool) -> None:
    """Arc thickness on the pitch circle is πm/2, for teeth and (rings) for spaces."""
    exact, pieces = drawn(m, z, a, internal)
    crossings = []
    for p in pieces:
        if p.kind == "cubic":
            q = radius_crossing(p, exact.rp)
            if q is not None:
                crossings.append(math.atan2(q[1], q[0]) % (2 * math.pi))
    crossings.sort()
    assert len(crossings) == 2 * z
    widths = [
        (crossings[(i + 1) % len(crossings)] - crossings[i]) % (2 * math.pi) * exact.rp
        for i in range(len(crossings))
    ]
    # Alternating tooth and space; both are half the circular pitch.  A normal error d moves a
    # crossing along the pitch circle by d / cos α (the profile meets it at 90° − α).
    tol = 2 * MINIMAX_UM_PER_MM * m * 1e-3 / math.cos(exact.alpha)
    for w in widths:
        assert w == pytest.approx(math.pi * m / 2, abs=tol)


@pytest.mark.parametrize(("m", "z", "a", "internal"), GRID[::3])
def test_closed_and_tangent_continuous(m: float, z: int, a: float, internal: bool) -> None:
    exact, pieces = drawn(m, z, a, internal)
    corners = 0
    for a_, b_ in joints(pieces):
        assert a_.end == b_.start  # shared end points: the same floats
        brk = angle_between_deg(a_.tangent(1.0), b_.tangent(0.0))
        if math.hypot(*a_.end) == pytest.approx(exact.ra, rel=1e-9):
            corners += 1  # flank meets tip arc (or a ring's radial tip line)
            continue
        assert brk < TANGENT_BREAK_DEG, (a_.kind, b_.kind, brk)
    assert corners == 2 * z


def test_tangent_check_can_fail() -> None:
    """The tangent test rejects a real kink: the article's line from the fillet to the 1% point."""
    u = (1.0, 0.0)
    theta = math.sqrt(0.01) * 0.7216  # roll angle at 1% of the m3 z17 25° profile
    v = (math.cos(theta), math.sin(theta))
    assert angle_between_deg(u, v) > TANGENT_BREAK_DEG


@pytest.mark.parametrize(("m", "z", "a", "internal"), GRID[::4])
def test_fillets_touch_root_circle_tangentially(m: float, z: int, a: float, internal: bool) -> None:
    exact, pieces = drawn(m, z, a, internal)
    for p in pieces:
        if p.kind == "arc" and abs(math.hypot(*p.center)) > 1e-9:
            # The fillet circle is tangent to the root circle: its centre is at Rf ± ρ.
            expect = exact.rf - p.radius if internal else exact.rf + p.radius
            assert math.hypot(*p.center) == pytest.approx(expect, rel=1e-12)
            assert p.radius == pytest.approx(exact.rho * m, rel=1e-12)
            # The drawn arc passes through its end points at that radius.
            for q in (p.start, p.end):
                assert math.dist(q, p.center) == pytest.approx(p.radius, rel=1e-9)


@pytest.mark.parametrize(
    ("z", "internal"), [pytest.param(17, False, id="external"), pytest.param(42, True, id="ring")]
)
def test_tooth_count(z: int, internal: bool) -> None:
    exact, pieces = drawn(2.0, z, 20.0, internal)
    tips = [p for p in pieces if p.kind == "arc" and p.radius == pytest.approx(exact.ra, rel=1e-12)]
    assert len(tips) == z


@pytest.mark.parametrize("angle", [10.0, 11.0, 12.0], ids=lambda a: f"z3-{a:g}deg")
def test_auto_root_refuses_where_the_rack_leaves_no_involute(angle: float) -> None:
    """Where the rack cuts away the whole involute, auto must not hand back the
    arc root, which keeps material the rack removes; it refuses and says why."""
    from gearsvg.profiles.involute_tooth import NoInvoluteLeft, root_form

    with pytest.raises(NoInvoluteLeft, match=r"root auto: .*no involute left.*root arc draws it anyway"):
        root_form(GearSpec(module_mm=1, teeth=3, pressure_angle_deg=angle).tooth)


def test_auto_root_keeps_the_generated_root_where_it_exists() -> None:
    from gearsvg.profiles.involute_tooth import root_form

    assert root_form(GearSpec(module_mm=1, teeth=3, pressure_angle_deg=14.5).tooth) == "generated"


def test_an_arc_root_asked_for_is_still_drawn() -> None:
    period = tooth_period(GearSpec(module_mm=1, teeth=3, pressure_angle_deg=10, root="arc").tooth)
    assert period.segments
