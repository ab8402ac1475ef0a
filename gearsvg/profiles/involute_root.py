"""The proof, from the exact curves at module 1, that ``--root auto`` may keep the article's arc
root (gearsvg.profiles.involute_tooth.choose_root): its profile never stands on the space side
of the rack-cut (generated) one by more than ROOT_CHOICE_TOLERANCE_PER_MODULE, which every
standard mate then clears (docs/gears.md, "Tooth forms").
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Callable
from functools import lru_cache

from gearsvg.errors import GeometryError
from gearsvg.geometry import (
    Arc,
    Line,
    Vec,
    polar,
)
from gearsvg.profiles import fillet
from gearsvg.profiles.involute import (
    Flank,
    polar_angle,
    roll_angle,
)
from gearsvg.profiles.involute_spec import InvoluteSpec
from gearsvg.profiles.rackcut import (
    FILLET_TOLERANCE_PER_MODULE,
    _crossing,
    envelope,
    rack_for,
)

__all__ = [
    "DRAWN_POINT_ERROR_PER_MODULE",
    "ROOT_CHOICE_TOLERANCE_PER_MODULE",
    "arc_clears",
    "arc_fillet_top",
    "polar_profile",
    "profile_interpolator",
    "root_parameters",
]

#: How far (mm per mm of module) the arc root may stand proud of the generated one and still
#: count as clear: the two drawings' own fit errors (0.03 µm/mm each) and no more.
ROOT_CHOICE_TOLERANCE_PER_MODULE = 1e-4

#: How far (mm per mm of module) a point that the comparison samples from either default
#: drawing may lie from its exact curve: the generated fillet's cubics are fitted within
#: FILLET_TOLERANCE_PER_MODULE, checked at the very points sampled, and the flanks' cubics lie
#: far closer (0.03 µm/mm).  The proof that the arc root clears allows for it.
DRAWN_POINT_ERROR_PER_MODULE = FILLET_TOLERANCE_PER_MODULE

#: Pieces of the generated root the proof starts from, the most pieces it may split them into
#: (beyond that the gear is left to the full comparison), and the factor by which it allows
#: for a piece's curve being longer than its chord and for its gradient bound.
PROOF_PIECES = 32
PROOF_MAX_PIECES = 4096
PROOF_SAFETY = 1.5


def root_parameters(spec: InvoluteSpec) -> tuple[int, float, float, float, float, float, float, float]:
    """What the root choice depends on, all dimensionless: teeth, pressure angle (rad), shift,
    backlash per mm of module, addendum, dedendum and fillet (× m), and the rack's tip (× m)."""
    return (
        spec.teeth,
        spec.pressure_angle,
        spec.shift,
        spec.backlash_mm / spec.module_mm,
        spec.ha,
        spec.hf,
        spec.rho_f,
        spec.rack_tip,
    )


def arc_fillet_top(
    nominal: Flank, theta_s: float, on_involute: bool, rf: float, rho: float, beta_b: float
) -> tuple[Vec, Vec]:
    """The arc root's fillet top and its centre: on the involute at roll angle θs (the centre
    ρ along its normal), or, below the base circle, on the radial line at polar angle −β_b,
    the fillet of radius ρ tangent to the root circle rf: top at √((rf + ρ)² − ρ²)."""
    if on_involute:
        top = nominal.point(theta_s)
        return top, top + nominal.normal(theta_s) * rho
    top = polar(math.sqrt((rf + rho) ** 2 - rho * rho), -beta_b)
    return top, polar(rf + rho, -beta_b - math.asin(rho / (rf + rho)))


@lru_cache(maxsize=256)
def arc_clears(
    teeth: int,
    alpha: float,
    shift: float,
    backlash: float,
    ha: float,
    hf: float,
    rho: float,
    rack_tip: float,
) -> bool:
    """Whether :func:`compared_root` finds the arc root clear, shown from the exact curves at
    module 1 (the arguments are :func:`root_parameters`); False where this cannot tell.

    The comparison measures a point q of the generated root's drawing by g(q) = (∠q − A(|q|))·|q|,
    A the arc root's polar angle, linear in r between its drawing's sampled points, and finds the
    arc clear while g ≤ ε·m (ROOT_CHOICE_TOLERANCE_PER_MODULE).  Below the arc's involute A is
    exactly that (its fillet arc and radial line are exact); on the involute, whose polar angle
    is convex in r, A lies above the exact angle less e/Rb, e = DRAWN_POINT_ERROR_PER_MODULE.
    Each drawn point q lies within e of the exact generated root, so g(q) ≤ g(p) + |∇g|·e for
    the exact point p, with |∇g| ≤ 1 + |∠p − A| + r·|dA/dr|.

    - Where the arc is on the involute, a generated fillet without undercut is on the space's
      side of it (else the rack would cut the tooth: undercut), and g ≤ the drawings' errors.
    - Elsewhere (the rack's fillet, and any involute below the arc's), the exact curve is cut
      into PROOF_PIECES pieces, each halved (up to PROOF_MAX_PIECES halvings in all) until g at
      its ends and middle, plus the drawing's error, plus twice its middle's bow from its ends
      (what a smooth g can exceed its samples by, to second order), stays below ε.

    A point where g plus the drawing's error reaches ε ends it: then the comparison decides.
    """
    eps = ROOT_CHOICE_TOLERANCE_PER_MODULE
    err = DRAWN_POINT_ERROR_PER_MODULE
    try:
        r = teeth / 2.0
        rb = r * math.cos(alpha)
        ra, rf = r + ha + shift, r - hf + shift
        thickness = math.pi / 2.0 + 2.0 * shift * math.tan(alpha) - backlash / 2.0
        beta_b = thickness / (2.0 * r) + math.tan(alpha) - alpha
        theta_a = roll_angle(rb, ra)
        if rf <= 0.0 or beta_b - polar_angle(rb, ra) <= 0.0:
            return False
        if not all(fillet.fits(False, rb, rf, size, beta_b, teeth) for size in (0.0, rho)):
            return False
        rack = rack_for(1.0, teeth, alpha, shift, backlash, hf, rack_tip)
    except (GeometryError, ValueError, ZeroDivisionError):
        return False
    lo, hi = rack.phi_form, rack.phi_root
    if hi - lo <= 0.0:
        return False
    if rack.undercuts:
        try:
            lo = _crossing(rack, lo, hi, 0.0, rb, -beta_b)
        except GeometryError:
            return False
    j = envelope(rack, lo)
    theta_j = math.sqrt(max(j.x * j.x + j.y * j.y - rb * rb, 0.0)) / rb
    if theta_j >= theta_a * (1.0 - 1e-6):
        return False  # the rack leaves (almost) no involute: the comparison says what happens

    # The arc root's lower half below its involute, as its drawing builds it.
    theta_f = fillet.external_theta(rb, rf, rho)
    on_involute = theta_f >= 0.0
    theta_s = theta_f if on_involute else 0.0
    if theta_s >= theta_a:
        return False
    nominal = Flank(rb, -beta_b, theta_s, theta_a)
    top, centre = arc_fillet_top(nominal, theta_s, on_involute, rf, rho, beta_b)
    nodes: list[tuple[float, float]] = []
    if rho > 0.0:
        nodes += polar_profile([Arc.between(centre * (rf / centre.norm()), top, centre, rho, ccw=False)])
    if not on_involute:
        nodes += polar_profile([Line(top, polar(rb, -beta_b))])
    r_inv = rb * math.hypot(1.0, theta_s)
    if not nodes or any(b[0] < a[0] for a, b in itertools.pairwise(nodes)):
        return False
    radii = [n[0] for n in nodes]
    # Each piece's slope dA/dr; a piece of no radial extent is one the comparison never uses.
    slopes = [(a1 - a0) / (r1 - r0) if r1 != r0 else 0.0 for (r0, a0), (r1, a1) in itertools.pairwise(nodes)]
    first = next((k for k in slopes if k != 0.0), 0.0)
    slopes = [abs(k) for k in slopes] or [0.0]

    def arc_angle(rr: float) -> float:
        """A lower bound of the drawn arc profile's polar angle at radius rr."""
        if rr >= r_inv:
            return -beta_b + polar_angle(rb, rr) - err / rb
        if rr <= radii[0]:
            return nodes[0][1] + first * (rr - radii[0])  # the first piece, continued
        if rr >= radii[-1]:
            return nodes[-1][1]
        i = max(bisect.bisect_left(radii, rr) - 1, 0)
        (r0, a0), (r1, a1) = nodes[i], nodes[i + 1]
        return a0 if r1 == r0 else a0 + (a1 - a0) * (rr - r0) / (r1 - r0)

    def slope_near(r_lo: float, r_hi: float) -> float:
        k = 0.0
        if r_hi >= r_inv:
            k = math.sqrt(max(r_hi * r_hi - rb * rb, 0.0)) / (rb * r_hi)
        if r_lo < r_inv:
            i = max(bisect.bisect_left(radii, r_lo) - 1, 0)
            n = min(bisect.bisect_right(radii, r_hi), len(slopes))
            k = max(k, abs(first) if r_lo <= radii[0] else 0.0, *slopes[i : max(n, i + 1)])
        return k

    # Both on the involute: the two drawings' errors, and no more.
    if PROOF_SAFETY * (2.0 + theta_a) * err * ra / rb >= eps:
        return False

    def measure(p: Vec) -> tuple[float, float, float]:
        """(g, |∠p − A|, |p|) at p (below the root circle, where the comparison takes no
        point, A continued: a bound all the same)."""
        rr = math.hypot(p.x, p.y)
        gap = math.atan2(p.y, p.x) - arc_angle(rr)
        return gap * rr, abs(gap), rr

    def proved(curve: Callable[[float], Vec], t0: float, t1: float, clear_above_involute: bool) -> bool:
        step = (t1 - t0) / PROOF_PIECES
        pieces = [(t0 + step * k, t0 + step * (k + 1)) for k in range(PROOF_PIECES)]
        done = 0
        while pieces:
            ta, tb = pieces.pop()
            tm = (ta + tb) / 2.0
            pa, pm, pb = curve(ta), curve(tm), curve(tb)
            (ga, da, r_a), (gm, dm, r_m), (gb, db, r_b) = measure(pa), measure(pm), measure(pb)
            ell = PROOF_SAFETY * (math.hypot(pm.x - pa.x, pm.y - pa.y) + math.hypot(pb.x - pm.x, pb.y - pm.y))
            r_lo, r_hi = min(r_a, r_m, r_b) - ell - err, max(r_a, r_m, r_b) + ell + err
            if r_hi < rf - 2.0 * err or (clear_above_involute and r_lo >= r_inv):
                continue
            grad = PROOF_SAFETY * (1.0 + max(da, dm, db) + ell + r_hi * slope_near(r_lo, r_hi))
            worst = max(ga, gm, gb) + grad * err
            if worst >= eps:
                return False  # a drawn point may stand proud: the comparison must decide
            # Between samples a smooth g exceeds them by about its midpoint's bow, to second order.
            bow = abs(gm - (ga + gb) / 2.0)
            if worst + PROOF_SAFETY * 2.0 * bow < eps:
                continue
            done += 1
            if done > PROOF_MAX_PIECES:
                return False
            pieces += [(ta, tm), (tm, tb)]
        return True

    # Without undercut the rack's fillet stays on the space's side of the involute (else the
    # rack would cut into the tooth, which is undercut): where the arc profile is the involute,
    # g is at most the drawings' errors there, which the check above bounds.
    if not proved(lambda phi: envelope(rack, phi), lo, hi, not rack.undercuts):
        return False
    if theta_j < theta_s:
        return proved(nominal.point, theta_j, theta_s, False)
    return True


def polar_profile(segments: object) -> list[tuple[float, float]]:
    """(radius, polar angle) of the lower half's points below the tip circle, root upwards."""
    out: list[tuple[float, float]] = []
    for seg in segments:  # type: ignore[attr-defined]
        if type(seg).__name__ == "Arc" and seg.center.norm() < 1e-12:
            break  # the tip arc: the lower half ends here
        for i in range(17):
            p = seg.point(i / 16)
            out.append((math.hypot(p.x, p.y), math.atan2(p.y, p.x)))
    return out


def _angle_at(profile: list[tuple[float, float]], r: float, start: int = 0) -> float | None:
    """The polar angle at radius r, interpolated in the first piece of ``profile`` (from
    piece ``start`` on) whose radii span r."""
    for (r0, a0), (r1, a1) in itertools.pairwise(profile[start:]):
        if min(r0, r1) <= r <= max(r0, r1) and r1 != r0:
            return a0 + (a1 - a0) * (r - r0) / (r1 - r0)
    return None


def profile_interpolator(profile: list[tuple[float, float]]) -> Callable[[float], float | None]:
    """``r ↦ _angle_at(profile, r)``, found by bisection when the radii never decrease.

    Then every piece before the one ending at the first radius ≥ r lies wholly below r, so
    the linear search may start there and finds the same piece.
    """
    radii = [r for r, _ in profile]
    if any(b < a for a, b in itertools.pairwise(radii)):
        return lambda r: _angle_at(profile, r)

    def angle_at(r: float) -> float | None:
        return _angle_at(profile, r, max(bisect.bisect_left(radii, r) - 1, 0))

    return angle_at
