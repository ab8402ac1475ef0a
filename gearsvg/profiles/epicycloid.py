"""Epicycloids as exact curves, and the helpers that fit a cycloidal period.

Shared by gearsvg.profiles.cycloid (BS 978-2 wheels and pinions) and gearsvg.profiles.lantern
(a wheel driving a lantern's pins); see gearsvg.profiles.cycloid for the frame and orientation.
"""

from __future__ import annotations

import math
from collections.abc import Callable

from gearsvg.geometry import Segment, Vec
from gearsvg.geometry.search import FOOT_ITERATIONS
from gearsvg.geometry.segments import point_function
from gearsvg.records import NamedTuple

__all__ = [
    "BISECTIONS",
    "DEGENERATE_FRACTION",
    "TOLERANCE_PER_MODULE",
    "Epicycloid",
    "MirroredCurve",
    "curve_kind",
    "estimate_chords",
    "pointed_parameter",
    "radius_parameter",
]

TOLERANCE_PER_MODULE = 5e-5

#: Segments shorter than this fraction of the module are left out (as gearsvg.profiles.involute_tooth).
DEGENERATE_FRACTION = 1e-9

#: The foot point's Newton iteration stops after a step under this fraction of (1 + |t|).
#: Newton's steps shrink quadratically, so after a step δ the root is about δ² away, far under
#: the float spacing of t once δ is this small.  A stop below that spacing (1e-16) leaves a
#: converged iteration stepping by ulps, near the cusp by many, for up to FOOT_ITERATIONS
#: steps: one foot in six did, half the steps of a cycloidal or lantern fit.
EPICYCLOID_STEP_TOLERANCE = 1e-13

#: Bisection steps for parameters found by search (2⁻²⁰⁰ of the span: to the last bit).
BISECTIONS = 200


# --------------------------------------------------------------------------- exact curves


class Epicycloid(NamedTuple):
    """The epicycloid a point on a circle of radius ρ traces rolling outside a circle of radius R,
    turned to have its cusp at polar angle ``origin``, or its parallel curve at ``offset``.

    With a = origin, t the polar angle the rolling circle's centre has moved on from a, and
    q = (R + ρ)/ρ, the base curve is

        E(t) = (R + ρ)·u(a + t) − ρ·u(a + q·t),          u(x) = (cos x, sin x),

    which leaves the cusp E(0) = R·u(a) radially outwards and bends CCW (towards larger polar
    angles).  Its derivative, by sum-to-product, is

        E′(t) = 2(R + ρ)·sin(R·t/(2ρ)) · u(φ),           φ(t) = a + (q + 1)·t/2,

    so the unit tangent is u(φ) (radial at the cusp, where E′ vanishes), the speed
    v(t) = 2(R + ρ)·sin(R·t/(2ρ)), the tangent turns at the constant rate φ′ = (R + 2ρ)/(2ρ)
    and the radius of curvature is v/φ′ = 4ρ(R + ρ)/(R + 2ρ)·sin(R·t/(2ρ)).  The curve's polar
    radius is |E(t)|² = (R + ρ)² + ρ² − 2ρ(R + ρ)·cos(R·t/ρ), largest (R + 2ρ) at the apex
    t = πρ/R.

    The drawn curve is P(t) = E(t) + offset·N(t), N(t) = u(φ − π/2) the unit normal on the
    right of the way t grows: outwards, away from the tooth the flank bounds and from the
    centre of curvature.  offset > 0 is a kerf's outward offset (always regular); offset < 0
    moves towards the tooth (a lantern wheel's flank, the pin path less the pin radius), which
    is regular, with the same unit tangent u(φ), where v(t) + offset·φ′ > 0.
    """

    pitch_radius: float
    rolling_radius: float
    origin: float = 0.0
    offset: float = 0.0

    @property
    def turn_rate(self) -> float:
        """φ′ = (R + 2ρ)/(2ρ)."""
        return (self.pitch_radius + 2.0 * self.rolling_radius) / (2.0 * self.rolling_radius)

    @property
    def apex(self) -> float:
        """The parameter πρ/R of the arch's apex, at polar radius R + 2ρ."""
        return math.pi * self.rolling_radius / self.pitch_radius

    def _frame(self, t: float) -> tuple[float, float, float, float]:
        """(Ex, Ey, cos φ, sin φ)."""
        big, rho = self.pitch_radius, self.rolling_radius
        k = big + rho
        a = self.origin
        w = a + t
        v = a + (k / rho) * t
        phi = a + self.turn_rate * t
        return (
            k * math.cos(w) - rho * math.cos(v),
            k * math.sin(w) - rho * math.sin(v),
            math.cos(phi),
            math.sin(phi),
        )

    def base_point(self, t: float) -> Vec:
        """E(t), the epicycloid itself."""
        ex, ey, _, _ = self._frame(t)
        return Vec(ex, ey)

    def speed(self, t: float) -> float:
        """|E′(t)| = 2(R + ρ)·sin(R·t/(2ρ)) (signed: negative for t < 0)."""
        big, rho = self.pitch_radius, self.rolling_radius
        return 2.0 * (big + rho) * math.sin(big * t / (2.0 * rho))

    def point(self, t: float) -> Vec:
        ex, ey, c, s = self._frame(t)
        d = self.offset
        return Vec(ex + d * s, ey - d * c)

    def tangent(self, t: float) -> Vec:
        """u(φ(t)): the way t grows where the curve is regular (see the class docstring)."""
        phi = self.origin + self.turn_rate * t
        return Vec(math.cos(phi), math.sin(phi))

    def normal(self, t: float) -> Vec:
        """N(t) = u(φ − π/2): outwards, into the waste."""
        phi = self.origin + self.turn_rate * t
        return Vec(math.sin(phi), -math.cos(phi))

    def foot(self, p: Vec, t: float) -> float:
        """The parameter of p's foot on E near t: the root of h(t) = (E(t) − p)·u(φ(t)).

        h′(t) = v(t) + (E − p)·φ′·u(φ + π/2), which is v + offset·φ′ > 0 for p on the drawn
        curve, so Newton's method converges from any hint within a fitted piece.
        """
        return _foot(self, p.x, p.y, t)

    def error(self, p: Vec, t: float) -> float:
        """Signed distance of p from the drawn curve, positive outwards (into the waste).

        Parallel curves share their normals, so it is p's distance along N from its foot on E,
        less the offset.
        """
        tf = self.foot(p, t)
        ex, ey, c, s = self._frame(tf)
        return (p.x - ex) * s - (p.y - ey) * c - self.offset

    def segment_error(self, seg: Segment, a: float, b: float) -> Callable[[float], float]:
        """e(s) = error(seg.point(s), a + (b − a)·s), bit for bit, as one closure (the fits'
        innermost loop; gearsvg.geometry.fitting)."""
        return _segment_error(self, seg, a, b, 1.0)

    def polar_radius(self, t: float) -> float:
        return self.point(t).norm()


class MirroredCurve(NamedTuple):
    """An exact curve mirrored in the x axis (y → −y), the same parameter.

    ``error`` keeps its sign's meaning: positive into the waste, as the curve mirrored.
    """

    curve: Epicycloid

    def point(self, t: float) -> Vec:
        p = self.curve.point(t)
        return Vec(p.x, -p.y)

    def tangent(self, t: float) -> Vec:
        u = self.curve.tangent(t)
        return Vec(u.x, -u.y)

    def error(self, p: Vec, t: float) -> float:
        return self.curve.error(Vec(p.x, -p.y), t)

    def segment_error(self, seg: Segment, a: float, b: float) -> Callable[[float], float]:
        """As :meth:`Epicycloid.segment_error`, of the mirrored point."""
        return _segment_error(self.curve, seg, a, b, -1.0)


def _foot(curve: Epicycloid, px: float, py: float, t: float) -> float:
    """:meth:`Epicycloid.foot` of (px, py), by :func:`_foot_function`."""
    return _foot_function(curve)(px, py, t)


def _foot_function(curve: Epicycloid) -> Callable[[float, float, float], float]:
    """foot(px, py, t): gearsvg.geometry.search.newton_root on :meth:`Epicycloid.foot`'s
    residual, written out in one loop (the same steps, the same operations in the same order,
    so the same bits), as it runs in every fit's innermost loop.

    Each step is a function of t alone, so once t comes back to a value t_j it had, the steps
    repeat, and the iterate after FOOT_ITERATIONS steps is known.  newton_root looks the
    revisit up among all earlier values; here only the two-step cycle (t_i = t_{i−2}, the
    one a converged iteration falls into) is looked for, and a longer cycle runs on to
    FOOT_ITERATIONS steps: the same iterate, and so the same float, without a table per step.
    """
    rate = curve.turn_rate
    # v(t) as speed() has it, and the frame as _frame has it.
    big, rho = curve.pitch_radius, curve.rolling_radius
    k, w = 2.0 * (big + rho), 2.0 * rho
    kf, a = big + rho, curve.origin
    kv = kf / rho
    n = FOOT_ITERATIONS

    # The constants as defaults: locals in the loop, not closure cells.
    def foot(
        px: float,
        py: float,
        t: float,
        rate: float = rate,
        big: float = big,
        rho: float = rho,
        k: float = k,
        w: float = w,
        kf: float = kf,
        a: float = a,
        kv: float = kv,
        n: int = n,
        tol: float = EPICYCLOID_STEP_TOLERANCE,
        sin: Callable[[float], float] = math.sin,
        cos: Callable[[float], float] = math.cos,
    ) -> float:
        back1 = back2 = math.nan  # t one and two steps ago
        for i in range(n):
            if t == back2 and t != 0.0:
                # t_i = t_{i-2}: t_n is t_i or t_{i-1}, by the parity of n - i.
                return t if (n - i) % 2 == 0 else back1
            phi = a + rate * t
            c = cos(phi)
            s = sin(phi)
            u = a + t
            v = a + kv * t
            dx = (kf * cos(u) - rho * cos(v)) - px
            dy = (kf * sin(u) - rho * sin(v)) - py
            # dy·c − dx·s is −dx·s + dy·c rounded once, as x − y is x + (−y) and + commutes.
            dh = k * sin(big * t / w) + rate * (dy * c - dx * s)
            if dh <= 0.0:
                break
            step = (dx * c + dy * s) / dh
            back2 = back1
            back1 = t
            t -= step
            # |step| <= tol·(1 + |t|), without the calls.
            lim = tol * (1.0 + (t if t >= 0.0 else -t))
            if -lim <= step <= lim:
                break
        return t

    return foot


def _segment_error(
    curve: Epicycloid, seg: Segment, a: float, b: float, mirror: float
) -> Callable[[float], float]:
    """e(s) = curve.error of seg.point(s), its y times ``mirror`` (1, or −1 for
    :class:`MirroredCurve`), the foot sought from a + (b − a)·s."""
    xy = point_function(seg)
    rate = curve.turn_rate
    big, rho = curve.pitch_radius, curve.rolling_radius
    k = big + rho
    origin, offset = curve.origin, curve.offset
    kr = k / rho
    sin, cos = math.sin, math.cos
    span = b - a
    foot = _foot_function(curve)

    # The closure's values as defaults: locals, not cells (as in _foot_function).
    def e(
        s: float,
        xy: Callable[[float], tuple[float, float]] = xy,
        foot: Callable[[float, float, float], float] = foot,
        mirror: float = mirror,
        a: float = a,
        span: float = span,
        origin: float = origin,
        rate: float = rate,
        kr: float = kr,
        k: float = k,
        rho: float = rho,
        offset: float = offset,
        sin: Callable[[float], float] = sin,
        cos: Callable[[float], float] = cos,
    ) -> float:
        px, py = xy(s)
        py = mirror * py
        tf = foot(px, py, a + span * s)
        # _frame(tf), inline.
        phi = origin + rate * tf
        w = origin + tf
        v = origin + kr * tf
        ex = k * cos(w) - rho * cos(v)
        ey = k * sin(w) - rho * sin(v)
        return (px - ex) * sin(phi) - (py - ey) * cos(phi) - offset

    return e


def radius_parameter(curve: Epicycloid, radius: float, lo: float, hi: float) -> float:
    """The parameter in [lo, hi] where the drawn curve reaches polar ``radius`` (bisection; the
    radius grows with t up to the apex)."""
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if curve.polar_radius(mid) < radius:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def pointed_parameter(curve: Epicycloid, lo: float = 0.0) -> float | None:
    """The parameter where the drawn curve, a lower flank, crosses the tooth's centre line (polar
    angle 0), searched in [lo, apex] by bisection; None when it reaches the apex first."""
    hi = curve.apex
    if curve.point(hi).angle() < 0.0:
        return None
    for _ in range(BISECTIONS):
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if curve.point(mid).angle() < 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


# --------------------------------------------------------------------------- drawing


def curve_kind(curves: str) -> str:
    """gearsvg.geometry.fitting's kind for a curve form: "minimax" for cubics."""
    return "minimax" if curves == "cubic" else curves


def estimate_chords(curve: Epicycloid, t0: float, t1: float, tolerance: float, steps: int = 64) -> float:
    """About how many chords draw the curve within ``tolerance``: ∫ √(κ/(8T)) ds.

    A chord of length L on curvature κ stands off κL²/8; with κ = φ′/w and ds = w·dt, where
    w = v + offset·φ′ is the drawn curve's speed, the integrand is √(φ′·w/(8T)) dt.
    """
    rate = curve.turn_rate
    h = (t1 - t0) / steps
    total = 0.0
    for i in range(steps):
        t = t0 + (i + 0.5) * h
        w = max(curve.speed(t) + curve.offset * rate, 0.0)
        total += math.sqrt(rate * w / (8.0 * tolerance)) * h
    return total + 1.0
