"""Involute maths and the cubic Bézier fits of an involute flank.

The involute of a base circle of radius Rb, starting on it at polar angle 0, is

    x = Rb (cos θ + θ sin θ),   y = Rb (sin θ − θ cos θ)

with roll angle θ ≥ 0.  Its radius is r = Rb √(1 + θ²), its polar angle is
inv(α_r) = tan α_r − α_r = θ − atan θ with cos α_r = Rb / r, and its profile length from the
base circle is s = Rb θ² / 2.  Its unit tangent is (cos θ, sin θ).

All involutes of one base circle are turned copies of each other, and parallel curves.
A point at radius r ≥ Rb and polar angle φ therefore lies at the exact normal distance
Rb (φ − inv α_r − φ0) from the involute whose origin is at φ0: :func:`deviation`.  That
closed form is the fits' objective and the tests' oracle.

The fits work on the unit base circle (Rb = 1) in the standard frame above; the tooth
builder scales, turns and mirrors them.  Every fit returns the four control points of one
cubic over a roll-angle interval [θ0, θ1]:

* :func:`minimax_cubic` — end points and end tangents exactly on the involute (G1), the two
  tangent lengths chosen so that the maximum normal deviation is least.  At the optimum the
  signed error equioscillates at three interior extrema (+E, −E, +E).
* :func:`higuchi_cubic` — Higuchi et al.: the Chebyshev approximation of the involute over
  [θ0, θ1], converted to Bernstein form, end points snapped onto the involute.
* :func:`published_cubic` — the article's ``involuteBezCoeffs`` exactly as published, whose
  Chebyshev nodes are fed in as if they were the Bézier parameter (so the series spans twice
  the interval).  Kept only to reproduce the article's Table 2.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache
from math import comb

from .geometry import Cubic, Vec

__all__ = [
    "FITS",
    "deviation",
    "higuchi_cubic",
    "inv",
    "involute_point",
    "involute_tangent",
    "minimax_cubic",
    "polar_angle",
    "published_cubic",
    "roll_angle",
    "split_roll_angle",
]

#: Names accepted by ``--fit``.
FITS = ("minimax", "higuchi")

#: Chebyshev nodes per coefficient, as in the article's JavaScript ("a suitably large number,
#: N >> p").  With N = 50 the aliasing error of the degree-3 coefficients is far below 1e-12.
CHEBYSHEV_NODES = 50

#: Samples per cubic for the minimax search.  The error is a smooth curve with three humps;
#: 40 samples bracket each hump, and each extremum is then refined by parabolic steps.
MINIMAX_GRID = 40

#: The Newton iteration stops when the three extremal errors agree to this fraction: the
#: maximum then exceeds the true minimax value by at most about this fraction.
MINIMAX_EQUIOSCILLATION = 1e-4

#: Newton steps allowed; from the least-squares start it converges in 3 to 6.
MINIMAX_ITERATIONS = 20

#: Parabolic steps per extremum, and the bracket width in t at which they stop.  An error
#: of δ in t changes the extremal value by O(δ²), far below the balance asked.
MINIMAX_REFINE_STEPS = 12
MINIMAX_T_RESOLUTION = 1e-6


def inv(alpha: float) -> float:
    """The involute function inv α = tan α − α."""
    return math.tan(alpha) - alpha


def roll_angle(rb: float, r: float) -> float:
    """Roll angle θ at radius r: θ = √(r² − Rb²) / Rb (0 at and below the base circle)."""
    if r <= rb:
        return 0.0
    return math.sqrt(r * r - rb * rb) / rb


def polar_angle(rb: float, r: float) -> float:
    """Polar angle of the involute at radius r: inv(acos(Rb/r)) = θ − atan θ."""
    th = roll_angle(rb, r)
    return th - math.atan(th)


def involute_point(rb: float, theta: float) -> Vec:
    """Point of the standard involute at roll angle θ: Rb(cos θ + θ sin θ, sin θ − θ cos θ)."""
    c, s = math.cos(theta), math.sin(theta)
    return Vec(rb * (c + theta * s), rb * (s - theta * c))


def involute_tangent(theta: float) -> Vec:
    """Unit tangent (cos θ, sin θ) of the standard involute, pointing away from the base."""
    return Vec(math.cos(theta), math.sin(theta))


def split_roll_angle(theta0: float, theta1: float, fraction: float = 0.25) -> float:
    """Roll angle at ``fraction`` of the profile length from θ0 to θ1.

    s = Rb θ²/2, so f_mid = f0 + (f1 − f0)·fraction in θ² and θ_mid = √f_mid.
    """
    return math.sqrt(theta0 * theta0 + (theta1 * theta1 - theta0 * theta0) * fraction)


def _wrap(a: float) -> float:
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def deviation(p: Vec, rb: float = 1.0, origin: float = 0.0, sense: int = 1) -> float:
    """Signed normal distance (same units as Rb) of point p from an involute.

    The involute starts on the base circle at polar angle ``origin`` and unwinds CCW
    (``sense`` = +1, polar angle origin + inv α_r) or CW (``sense`` = −1, its mirror).
    The distance is Rb·(φ_own − origin)·sense, where φ_own = φ − sense·inv α_r is the origin
    of the involute through p.  Positive means p lies on the involute's convex side, away
    from the base circle contact point.  Points inside the base circle count as on it.
    """
    r = math.hypot(p.x, p.y)
    phi = math.atan2(p.y, p.x)
    own = phi - sense * polar_angle(rb, r)
    return -rb * sense * _wrap(own - origin)


# --------------------------------------------------------------------------- minimax fit


def _g1_cubic(theta0: float, theta1: float, a: float, b: float) -> Cubic:
    p0 = involute_point(1.0, theta0)
    p3 = involute_point(1.0, theta1)
    t0 = involute_tangent(theta0)
    t3 = involute_tangent(theta1)
    return Cubic(p0, Vec(p0.x + a * t0.x, p0.y + a * t0.y), Vec(p3.x - b * t3.x, p3.y - b * t3.y), p3)


def _error_function(c: Cubic) -> Callable[[float], float]:
    """e(t) = deviation(c.point(t)) from the unit standard involute, as a fast closure.

    The same floating-point operations as :meth:`Cubic.point` and :func:`deviation` with
    Rb = 1, origin 0 and sense +1 (whose factors 1 and terms 0 change no bits), without the
    Vec objects and calls in between: the fits depend on every bit of it.
    """
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = c
    hypot, atan2, sqrt, atan = math.hypot, math.atan2, math.sqrt, math.atan
    pi = math.pi
    two_pi = 2.0 * math.pi

    def err(t: float) -> float:
        if t == 0.0:
            px, py = x0, y0
        elif t == 1.0:
            px, py = x3, y3
        else:
            u = 1.0 - t
            b0, b1, b2, b3 = u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t
            px = b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3
            py = b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3
        r = hypot(px, py)
        phi = atan2(py, px)
        th = 0.0 if r <= 1.0 else sqrt(r * r - 1.0)
        return -((phi - (th - atan(th)) + pi) % two_pi - pi)

    return err


def _grid_errors(c: Cubic, grid: list[tuple[float, float, float, float]]) -> list[float]:
    """``[err(t) for t in ts]`` of :func:`_error_function`, for interior parameters 0 < t < 1
    given by their Bernstein weights (b0, b1, b2, b3): the same operations, in one pass."""
    (x0, y0), (x1, y1), (x2, y2), (x3, y3) = c
    hypot, atan2, sqrt, atan = math.hypot, math.atan2, math.sqrt, math.atan
    pi = math.pi
    two_pi = 2.0 * math.pi
    out = []
    for b0, b1, b2, b3 in grid:
        px = b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3
        py = b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3
        r = hypot(px, py)
        th = 0.0 if r <= 1.0 else sqrt(r * r - 1.0)
        out.append(-((atan2(py, px) - (th - atan(th)) + pi) % two_pi - pi))
    return out


def _bernstein_weights(ts: list[float]) -> list[tuple[float, float, float, float]]:
    """(b0, b1, b2, b3) of each t, as :meth:`Cubic.point` computes them."""
    out = []
    for t in ts:
        u = 1.0 - t
        out.append((u * u * u, 3.0 * u * u * t, 3.0 * u * t * t, t * t * t))
    return out


#: The interior grid of the least-squares start, t = i/MINIMAX_GRID for 0 < i < MINIMAX_GRID.
_GRID = _bernstein_weights([i / MINIMAX_GRID for i in range(1, MINIMAX_GRID)])


def _refine_extremum(
    err: Callable[[float], float], lo: float, mid: float, hi: float, sign: float
) -> tuple[float, float]:
    """Refine an extremum of sign·e(t) bracketed by lo < mid < hi; returns (t, e).

    Successive parabolic interpolation through the three best points, falling back to
    halving the larger side when the vertex leaves the bracket.
    """
    fa, fm, fb = sign * err(lo), sign * err(mid), sign * err(hi)
    a, m, b = lo, mid, hi
    for _ in range(MINIMAX_REFINE_STEPS):
        den = (m - a) * (fm - fb) - (m - b) * (fm - fa)
        x = m
        if den != 0.0:
            x = m - 0.5 * ((m - a) ** 2 * (fm - fb) - (m - b) ** 2 * (fm - fa)) / den
        if not (a < x < b) or abs(x - m) < 1e-12:
            x = (m + b) / 2.0 if (b - m) > (m - a) else (a + m) / 2.0
        fx = sign * err(x)
        if fx > fm:
            if x > m:
                a, fa = m, fm
            else:
                b, fb = m, fm
            m, fm = x, fx
        elif x > m:
            b, fb = x, fx
        else:
            a, fa = x, fx
        if b - a < MINIMAX_T_RESOLUTION:
            break
    return m, sign * fm


def _extrema(c: Cubic, n: int = MINIMAX_GRID) -> list[tuple[float, float]]:
    """Interior local extrema (t, e) of the signed error of cubic c, in order of t."""
    err = _error_function(c)
    ts = [i / n for i in range(n + 1)]
    grid = _GRID if n == MINIMAX_GRID else _bernstein_weights(ts[1:-1])
    es = [0.0, *_grid_errors(c, grid), 0.0]
    out = []
    for i in range(1, n):
        e = es[i]
        if (e >= es[i - 1] and e > es[i + 1]) or (e <= es[i - 1] and e < es[i + 1]):
            sign = 1.0 if e > 0 else -1.0
            out.append(_refine_extremum(err, ts[i - 1], ts[i], ts[i + 1], sign))
    return out


def max_deviation(c: Cubic, n: int = MINIMAX_GRID) -> float:
    """Largest |normal deviation| of cubic c from the unit standard involute."""
    ex = _extrema(c, n)
    return max((abs(e) for _, e in ex), default=0.0)


def _least_squares_lengths(theta0: float, theta1: float) -> tuple[float, float]:
    """Tangent lengths (a, b) minimising Σ e(t_i)² on the grid, by Gauss–Newton.

    B(t) is linear in (a, b) and e is close to linear in B, so a few steps suffice.  The
    least-squares error already has the three alternating humps of the minimax one.
    """
    chord = (involute_point(1.0, theta1) - involute_point(1.0, theta0)).norm()
    a = b = chord / 3.0
    h = 1e-7 * chord
    for _ in range(6):
        es = _grid_errors(_g1_cubic(theta0, theta1, a, b), _GRID)
        es_a = _grid_errors(_g1_cubic(theta0, theta1, a + h, b), _GRID)
        es_b = _grid_errors(_g1_cubic(theta0, theta1, a, b + h), _GRID)
        saa = sab = sbb = sae = sbe = 0.0
        for e, e_a, e_b in zip(es, es_a, es_b, strict=True):
            ga = (e_a - e) / h
            gb = (e_b - e) / h
            saa += ga * ga
            sab += ga * gb
            sbb += gb * gb
            sae += ga * e
            sbe += gb * e
        det = saa * sbb - sab * sab
        if det == 0.0:
            break
        da = -(sae * sbb - sbe * sab) / det
        db = -(saa * sbe - sab * sae) / det
        a = max(a + da, 0.1 * a)
        b = max(b + db, 0.1 * b)
        if abs(da) < 1e-9 * chord and abs(db) < 1e-9 * chord:
            break
    return a, b


@lru_cache(maxsize=256)
def minimax_cubic(theta0: float, theta1: float) -> Cubic:
    """G1 minimax cubic of the unit involute over roll angles [θ0, θ1].

    P0 = I(θ0), P3 = I(θ1); P1 = P0 + a·T(θ0), P2 = P3 − b·T(θ1).  Start from the
    least-squares lengths, then Newton's method on the equioscillation conditions
    E1 + E2 = 0, E2 + E3 = 0 at the three interior extrema of the signed error; by the
    envelope theorem the Jacobian is ∂e/∂a, ∂e/∂b at the fixed extremal t.
    """
    a, b = _least_squares_lengths(theta0, theta1)
    chord = (involute_point(1.0, theta1) - involute_point(1.0, theta0)).norm()
    best = (math.inf, a, b)
    for _ in range(MINIMAX_ITERATIONS):
        c = _g1_cubic(theta0, theta1, a, b)
        ex = _extrema(c)
        worst = max((abs(e) for _, e in ex), default=0.0)
        if worst < best[0]:
            best = (worst, a, b)
        if len(ex) != 3 or not (ex[0][1] * ex[1][1] < 0 < ex[0][1] * ex[2][1]):
            break  # no three-point alternation to balance: keep the best seen
        (_, e1), (_, e2), (_, e3) = ex
        f1, f2 = e1 + e2, e2 + e3
        if max(abs(f1), abs(f2)) <= MINIMAX_EQUIOSCILLATION * worst:
            break
        h = 1e-7 * chord
        err_a = _error_function(_g1_cubic(theta0, theta1, a + h, b))
        err_b = _error_function(_g1_cubic(theta0, theta1, a, b + h))
        ga = [(err_a(t) - e) / h for t, e in ex]
        gb = [(err_b(t) - e) / h for t, e in ex]
        j11, j12 = ga[0] + ga[1], gb[0] + gb[1]
        j21, j22 = ga[1] + ga[2], gb[1] + gb[2]
        det = j11 * j22 - j12 * j21
        if det == 0.0:
            break
        # Newton can overshoot from a poor start; keep both lengths positive.
        a = max(a - (f1 * j22 - f2 * j12) / det, 0.5 * a)
        b = max(b - (j11 * f2 - j21 * f1) / det, 0.5 * b)
    return _g1_cubic(theta0, theta1, best[1], best[2])


# --------------------------------------------------------------------------- Higuchi fits


def _chebyshev_power(values: list[float], degree: int) -> list[float]:
    """Power-basis coefficients in x ∈ [−1, 1] of the Chebyshev series through node values.

    c_j = (2/N) Σ_k g(x_k) cos(jπ(k−½)/N) at x_k = cos(π(k−½)/N); series Σ c_j T_j − c0/2.
    """
    n = len(values)
    cheb = []
    for j in range(degree + 1):
        s = sum(values[k] * math.cos(math.pi * j * (k + 0.5) / n) for k in range(n))
        cheb.append(2.0 * s / n)
    # Power coefficients of T_j by T_{j+1} = 2x T_j − T_{j−1}.
    t_prev, t_cur = [1.0] + [0.0] * degree, [0.0, 1.0] + [0.0] * (degree - 1)
    rows = [t_prev, t_cur]
    for _ in range(2, degree + 1):
        nxt = [0.0] * (degree + 1)
        for i in range(degree):
            nxt[i + 1] += 2.0 * t_cur[i]
        for i in range(degree + 1):
            nxt[i] -= t_prev[i]
        rows.append(nxt)
        t_prev, t_cur = t_cur, nxt
    power = [sum(cheb[j] * rows[j][k] for j in range(degree + 1)) for k in range(degree + 1)]
    power[0] -= cheb[0] / 2.0
    return power


def _bernstein(power_t: list[float]) -> list[float]:
    """Bernstein coefficients b_i = Σ_{j≤i} C(i,j)/C(p,j)·a_j of a power series in t ∈ [0, 1]."""
    p = len(power_t) - 1
    return [sum(comb(i, j) / comb(p, j) * power_t[j] for j in range(i + 1)) for i in range(p + 1)]


def _shift_to_unit(power_x: list[float]) -> list[float]:
    """Power coefficients in t of q(2t − 1), given those of q(x)."""
    p = len(power_x) - 1
    out = [0.0] * (p + 1)
    for k, ck in enumerate(power_x):
        # (2t − 1)^k = Σ_i C(k,i) (2t)^i (−1)^(k−i)
        for i in range(k + 1):
            out[i] += ck * comb(k, i) * (2.0**i) * (-1.0) ** (k - i)
    return out


def _chebyshev_bezier(theta_of_x: list[float]) -> tuple[list[float], list[float]]:
    xs = [math.cos(th) + th * math.sin(th) for th in theta_of_x]
    ys = [math.sin(th) - th * math.cos(th) for th in theta_of_x]
    return _chebyshev_power(xs, 3), _chebyshev_power(ys, 3)


@lru_cache(maxsize=256)
def higuchi_cubic(theta0: float, theta1: float) -> Cubic:
    """Higuchi's Chebyshev cubic of the unit involute over [θ0, θ1], done right.

    θ(x) = (θ0+θ1)/2 + x(θ1−θ0)/2 on the Chebyshev nodes x_k; the degree-3 series is moved to
    t by x = 2t − 1 and converted to Bernstein form.  The end points are then snapped onto
    the involute; the inner control points (and so the end tangents) are the series'.
    """
    n = CHEBYSHEV_NODES
    mid, half = (theta0 + theta1) / 2.0, (theta1 - theta0) / 2.0
    nodes = [mid + half * math.cos(math.pi * (k + 0.5) / n) for k in range(n)]
    px, py = _chebyshev_bezier(nodes)
    bx = _bernstein(_shift_to_unit(px))
    by = _bernstein(_shift_to_unit(py))
    return Cubic(
        involute_point(1.0, theta0),
        Vec(bx[1], by[1]),
        Vec(bx[2], by[2]),
        involute_point(1.0, theta1),
    )


def published_cubic(theta0: float, theta1: float) -> Cubic:
    """The article's ``involuteBezCoeffs`` (order 3) as published, on the unit base circle.

    Its ``chebyExpnCoeffs`` calls the involute with the Chebyshev node x_k in place of the
    Bézier parameter t, and ``involuteXbez`` then maps t → 2t − 1 → θ.  The series therefore
    fits θ over [2θ0 − θ1, θ1], twice the interval, and its power coefficients (in what the
    code takes to be t) go to Bernstein form without the x = 2t − 1 substitution.  The end
    points are not snapped.
    """
    n = CHEBYSHEV_NODES
    mid, half = (theta0 + theta1) / 2.0, (theta1 - theta0) / 2.0
    nodes = [mid + half * (2.0 * math.cos(math.pi * (k + 0.5) / n) - 1.0) for k in range(n)]
    px, py = _chebyshev_bezier(nodes)
    bx, by = _bernstein(px), _bernstein(py)
    return Cubic(*(Vec(bx[i], by[i]) for i in range(4)))
