"""Property-based tests (hypothesis) of the other tooth systems: whatever valid cycloidal or
lantern gear is drawn, the part is sound.

Drawn through the real CLI (click's CliRunner): --profile cycloidal or lantern, module, teeth
and mate, role (wheel, pinion or by the counts), the wheel's addendum form, pin diameter,
backlash, kerf, tolerance, bore and the DXF flavour.  Each case is written as SVG and DXF and
read back (svgelements; ezdxf.recover with no audit error).  Then:

- every contour is closed exactly, simple, and none touches another;
- the outline has its number of teeth (or the disc its pins);
- every flank point of a wheel lies on its exact curve, computed here from its definition
  (tests/test_cli_profile.py: the epicycloid of a circle of m·z_pinion/4, or the pin path
  offset by the pin radius), offset by half the kerf, within the tolerance and the rounding.

Refused cases are filtered out with ``assume`` after checking that the refusal was clean.
Settings are in conftest.py ("profiles").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from hypothesis import example, given, note
from hypothesis import strategies as st

from tests.conftest import property_settings, run
from tests.properties_common import assume_built, check_outlines_sound, log_uniform, num, rounded
from tests.readback import dxf_outlines, svg_outlines
from tests.test_cli_profile import (
    BAND_MARGIN,
    CUBIC_PER_MODULE,
    FOOT_SLACK_MM,
    distance_to_epicycloid,
    rounding,
    tooth_frame,
)

#: Points of the read-back curves (they lie on the reader's curves; this sets how many).
SAG_MM = 1e-4

#: Biarcs and chords without --tolerance.
CHORD_DEFAULT_MM = 1e-3


@dataclass(frozen=True)
class ProfileCase:
    profile: str
    m: float
    z: int
    mate: int
    role: str | None = None
    form: str | None = None  # --addendum-form
    pin_diameter: float | None = None
    backlash: float = 0.0
    kerf: float = 0.0
    tolerance: float | None = None
    bore: float | None = None
    dxf_curves: str = "arcs"

    def argv(self) -> list[str]:
        a = [
            "gear",
            "--profile",
            self.profile,
            "-m",
            num(self.m),
            "-z",
            str(self.z),
            "--mate",
            str(self.mate),
        ]
        a += ["--backlash", num(self.backlash), "--kerf", num(self.kerf)]
        for opt, v in (
            ("--role", self.role),
            ("--addendum-form", self.form),
        ):
            if v is not None:
                a += [opt, v]
        for opt, x in (
            ("--pin-diameter", self.pin_diameter),
            ("--tolerance", self.tolerance),
            ("--bore", self.bore),
        ):
            if x is not None:
                a += [opt, num(x)]
        return a

    @property
    def is_wheel(self) -> bool:
        return self.role == "wheel" or (self.role is None and self.z >= self.mate)


@st.composite
def profile_cases(draw: st.DrawFn) -> ProfileCase:
    profile = draw(st.sampled_from(["cycloidal", "lantern"]))
    m = draw(st.one_of(log_uniform(0.2, 10), st.sampled_from([0.5, 0.8, 1.0, 2.0])))
    z = draw(st.integers(6, 150))
    mate = draw(st.integers(6, 30) if z > 30 else st.integers(z * 3, 150))
    role = draw(st.sampled_from([None, None, "wheel" if z >= mate else "pinion"]))
    form = None
    if profile == "cycloidal" and z >= mate:
        form = draw(st.sampled_from([None, "exact", "ogive"]))
    pin = None
    if profile == "lantern" and draw(st.booleans()):
        pin = round(draw(st.floats(0.5, 1.2)) * math.pi * m / 2, 4)
    backlash = draw(st.one_of(st.just(0.0), rounded(0.01, 0.2, 3).map(lambda b: round(b * m, 5))))
    kerf = draw(st.one_of(st.just(0.0), rounded(0.02, 0.2, 3).map(lambda k: round(k * m, 5))))
    tolerance = draw(st.one_of(st.none(), log_uniform(1e-6, 1e-2, 2)))
    bore = None
    if draw(st.booleans()):
        bore = round(
            draw(st.floats(0.1, 0.5)) * m * min(z, mate if profile == "lantern" and z < mate else z) / 2, 4
        )
    dxf_curves = draw(st.sampled_from(["arcs", "lines", "spline"]))
    return ProfileCase(profile, m, z, mate, role, form, pin, backlash, kerf, tolerance, bore, dxf_curves)


def check_wheel_flanks(case: ProfileCase, data: bytes, fmt: str, points: np.ndarray) -> None:
    """Every flank point on its exact curve, offset by half the kerf."""
    m, z, d = case.m, case.z, case.kerf / 2
    cubic = fmt == "svg" or case.dxf_curves == "spline"
    tol = (
        case.tolerance
        if case.tolerance is not None
        else (CUBIC_PER_MODULE * m if cubic else CHORD_DEFAULT_MM)
    )
    q, r = tooth_frame(points, z)
    big = m * z / 2
    band = (r > big + BAND_MARGIN * m) & (r < r.max() - d - BAND_MARGIN * m)
    if not band.any():
        return
    if case.profile == "cycloidal":
        tooth = math.pi / 2 * m - case.backlash / 2
        dist = distance_to_epicycloid(q[band], big, m * case.mate / 4, -tooth / (2 * big)) - d
    else:
        jt = case.backlash  # given always, 0 included: none
        pin_r = (case.pin_diameter or math.pi * m / 2) / 2
        dist = distance_to_epicycloid(q[band], big, m * case.mate / 2, -math.pi / z + jt / (2 * big)) - (
            pin_r - d
        )
    worst = float(np.max(np.abs(dist)))
    note(f"{fmt}: flank deviation {worst:.3e} mm, tolerance {tol:.3e}")
    assert worst <= tol + rounding(data, fmt) + FOOT_SLACK_MM


def check_profile_gear(case: ProfileCase) -> None:
    argv = case.argv()
    note(" ".join(argv))
    code, _, err, svg = run(*argv, "--format", "svg", "-o", "-")
    assume_built(code, err)
    code, _, err, dxf = run(*argv, "--format", "dxf", "--dxf-curves", case.dxf_curves, "-o", "-")
    assert code == 0, f"the SVG was drawn but not the DXF: {err}"
    for fmt, data in (("svg", svg), ("dxf", dxf)):
        if fmt == "dxf" and case.dxf_curves == "spline":
            continue  # LINE/ARC/SPLINE chains, not closed polylines: the SVG's own curves
        found = svg_outlines(data, SAG_MM) if fmt == "svg" else dxf_outlines(data, SAG_MM)
        check_outlines_sound(found)
        body = max(found, key=lambda o: float(np.max(np.hypot(*o.points.T)))).points
        disc = case.profile == "lantern" and not case.is_wheel
        if disc:
            # The lantern's pins: as many holes as the disc has pins, besides a bore.
            assert len(found) == case.z + 1 + (case.bore is not None)
            continue
        # One tooth per period: the radius rises through the pitch circle once per tooth.
        r = np.hypot(*body.T)
        rising = np.sum((r[:-1] < case.m * case.z / 2) & (r[1:] >= case.m * case.z / 2))
        rising += r[-1] < case.m * case.z / 2 <= r[0]
        assert rising == case.z
        if case.is_wheel and case.form != "ogive":
            check_wheel_flanks(case, data, fmt, body)


@pytest.mark.slow(30)
@property_settings("profiles")
@given(profile_cases())
@example(ProfileCase("cycloidal", 0.8, 60, 8))  # the clock pair's wheel
@example(ProfileCase("cycloidal", 0.8, 8, 60, kerf=0.1, bore=2.0))  # its pinion
@example(ProfileCase("lantern", 1.0, 40, 8, tolerance=1e-6, kerf=0.2, dxf_curves="lines"))
@example(ProfileCase("lantern", 1.0, 8, 40, bore=3.0))  # the disc
@example(ProfileCase("cycloidal", 2.0, 96, 12, form="ogive", backlash=0.2, dxf_curves="spline"))
# A 21-leaf pinion's round top with kerf: corner arcs 1e-5 mm long, whose rounded ends met
# (svgelements read a NaN); written as lines now (gearsvg.numfmt.straight_when_written).
@example(ProfileCase("cycloidal", 1.0, 21, 63, kerf=0.125))
# An 85/30 ogive leans out past the radial flank at the pitch point: with kerf, its offset
# looped back on itself (an arc about P joining offsets that cross).
@example(ProfileCase("cycloidal", 1.0, 85, 30, role="wheel", form="ogive", kerf=0.125))
# A 29-leaf pinion's round top with kerf: its tip corners round to no length; the DXF polyline
# had two neighbouring vertices on one point.
@example(ProfileCase("cycloidal", 1.0, 29, 87, kerf=0.062))
# A 10-leaf round top with kerf: its tip corners, 5 nm long, rounded to a spike.
@example(ProfileCase("cycloidal", 0.6732, 10, 30, kerf=0.02087))
def test_every_cycloidal_and_lantern_gear_is_sound(case: ProfileCase) -> None:
    check_profile_gear(case)
