"""One-dimensional searches: a minimum by golden section, a foot point by Newton's method, where
an increasing function reaches a value by bisection.

Golden section (Kiefer, 1953): a bracket [lo, hi] of a unimodal f holds two inner points
x₁ = hi − g·(hi − lo) and x₂ = lo + g·(hi − lo), g = (√5 − 1)/2; each step keeps the side of
the better one and reuses it as an inner point, so it costs one evaluation and shrinks the
bracket by g.

Foot point of p on a curve C: the parameter τ where (C(τ) − p)·C′(τ) = 0, by Newton's method
from a hint, with the derivative (C − p)·C″ + |C′|² (positive near a nearest point).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from gearsvg.geometry.vectors import Vec
from gearsvg.records import NamedTuple

__all__ = [
    "FOOT_ITERATIONS",
    "FOOT_STEP_TOLERANCE",
    "GOLDEN",
    "Bracket",
    "foot_parameter",
    "golden_section_min",
    "increasing_root",
    "newton_root",
    "predicate_edge",
]

#: g = (√5 − 1)/2, the fraction of the bracket kept by each golden-section step.
GOLDEN = (math.sqrt(5.0) - 1.0) / 2.0

#: Newton steps allowed when a point's foot on an exact curve is sought.  From a hint within
#: the fitted piece it converges in 3 to 5 steps; what is left then is float noise, and a
#: step tolerance finer than the parameter's own spacing can leave it stepping back and forth
#: by an ulp until this limit ends it.  40, the most any of the curves' own copies allowed:
#: with it every outline is drawn as before, to the bit.
FOOT_ITERATIONS = 40

#: A Newton step smaller than this fraction of (1 + |t|) is at the float limit: stop.
FOOT_STEP_TOLERANCE = 1e-15

#: (h(t), h′(t)) of a function whose root is sought.
Residual = Callable[[float], tuple[float, float]]

#: (x, y, x′, y′, x″, y″) of a curve at a parameter.
Derivatives = Callable[[float], tuple[float, float, float, float, float, float]]


class Bracket(NamedTuple):
    """Where a golden-section search ended: the bracket, and its better inner point."""

    lo: float
    hi: float
    x: float
    fx: float

    @property
    def middle(self) -> float:
        return (self.lo + self.hi) / 2.0


def golden_section_min(
    f: Callable[[float], float], lo: float, hi: float, steps: int, rel_width: float = 0.0
) -> Bracket:
    """Narrow [lo, hi] about a minimum of a unimodal ``f`` by ``steps`` golden-section steps,
    or until the bracket is narrower than ``rel_width``·(1 + |hi|).

    A maximum is the minimum of −f (the same comparisons, the same points).
    """
    g = GOLDEN
    x1, x2 = hi - g * (hi - lo), lo + g * (hi - lo)
    f1, f2 = f(x1), f(x2)
    for _ in range(steps):
        if hi - lo < rel_width * (1.0 + abs(hi)):
            break
        if f1 < f2:
            hi, x2, f2 = x2, x1, f1
            x1 = hi - g * (hi - lo)
            f1 = f(x1)
        else:
            lo, x1, f1 = x1, x2, f2
            x2 = lo + g * (hi - lo)
            f2 = f(x2)
    return Bracket(lo, hi, x1, f1) if f1 < f2 else Bracket(lo, hi, x2, f2)


def increasing_root(f: Callable[[float], float], target: float, lo: float, hi: float) -> float:
    """The x in [lo, hi] at which an increasing ``f`` reaches ``target`` (f(lo) < target ≤
    f(hi)), by bisection until the bracket is one float wide: each step halves it, keeping
    f(lo) < target ≤ f(hi)."""
    while True:
        mid = 0.5 * (lo + hi)
        if not lo < mid < hi:
            return mid
        if f(mid) < target:
            lo = mid
        else:
            hi = mid


def predicate_edge(holds: Callable[[float], bool], a: float, b: float, steps: int) -> tuple[float, float]:
    """Where ``holds`` turns true between a (false) and b (true): the bracket (a, b) halved, at
    most ``steps`` times, keeping holds(a) false and holds(b) true, until it is no wider than
    1e-16 of its middle's size (at least 1)."""
    for _ in range(steps):
        mid = (a + b) / 2.0
        if holds(mid):
            b = mid
        else:
            a = mid
        if b - a <= 1e-16 * max(1.0, abs(mid)):
            break
    return a, b


def newton_root(residual: Residual, t: float, step_tolerance: float = FOOT_STEP_TOLERANCE) -> float:
    """The root of h near ``t`` by Newton's method, ``residual(t)`` giving (h, h′).

    At most :data:`FOOT_ITERATIONS` steps; it stops where h′ ≤ 0 (past a farthest point, where
    the step would run away) and after a step under ``step_tolerance``·(1 + |t|).
    """
    # Every step is a function of t alone: once t comes back to a value it had (a tolerance
    # finer than the float steps leaves it cycling between neighbours), the rest of the steps
    # repeat that cycle, and the t they would end at is read from it instead of computed.
    seen: dict[float, int] = {}
    path: list[float] = []
    for i in range(FOOT_ITERATIONS):
        j = seen.get(t)
        if j is not None and t != 0.0:  # (0.0 and -0.0 are equal keys, but not the same t)
            return path[j + (FOOT_ITERATIONS - j) % (i - j)]
        seen[t] = i
        path.append(t)
        h, dh = residual(t)
        if dh <= 0.0:
            break
        step = h / dh
        t -= step
        if abs(step) <= step_tolerance * (1.0 + abs(t)):
            break
    return t


def foot_parameter(derivatives: Derivatives, p: Vec, t: float) -> float:
    """The parameter of p's foot on the curve near ``t``: :func:`newton_root` on
    h(τ) = (C(τ) − p)·C′(τ), h′(τ) = |C′|² + (C − p)·C″, from ``derivatives(τ)``."""
    px, py = p.x, p.y

    def residual(tau: float) -> tuple[float, float]:
        x, y, d1x, d1y, d2x, d2y = derivatives(tau)
        ex, ey = x - px, y - py
        return ex * d1x + ey * d1y, d1x * d1x + d1y * d1y + ex * d2x + ey * d2y

    return newton_root(residual, t)
