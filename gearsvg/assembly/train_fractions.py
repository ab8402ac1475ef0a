"""The fractions a gear train's search tries: those of a window, and which can be trains.

docs/trains.md, "How it finds the best".
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from fractions import Fraction

__all__ = ["farey_between", "primes", "window_fractions"]


def primes(n: int) -> list[int]:
    """The primes up to n (the sieve of Eratosthenes)."""
    sieve = bytearray([1]) * (n + 1)
    sieve[:2] = b"\x00\x00"[: n + 1]
    for i in range(2, math.isqrt(n) + 1):
        if sieve[i]:
            sieve[i * i :: i] = bytearray(len(range(i * i, n + 1, i)))
    return [i for i in range(n + 1) if sieve[i]]


def farey_between(low: Fraction, high: Fraction, max_num: int, max_den: int) -> Iterator[tuple[int, int]]:
    """Every fraction p/q in lowest terms with low ≤ p/q ≤ high (low > 0), p ≤ max_num and
    q ≤ max_den, as (p, q), in increasing order, as Farey neighbours.

    Every such p/q has q ≤ Q = min(max_den, ⌊max_num / low⌋), so they are the terms of the
    Farey sequence F_Q in the window with p ≤ max_num.  After consecutive terms a/b < c/d of
    F_Q comes (k·c − a)/(k·d − b), k = ⌊(Q + b)/d⌋ (Hardy & Wright, Theorem 30): small integers
    a step.
    """
    if low > high:
        return
    Q = min(max_den, max_num * low.denominator // low.numerator)
    if Q < 1:
        return
    a, b, c, d = _neighbours(low.numerator, low.denominator, Q, strict=False)
    e, f, _, _ = _neighbours(high.numerator, high.denominator, Q, strict=True)
    if d == 0 or c * f > e * d:
        return
    while True:
        if c <= max_num:
            yield c, d
        if c == e and d == f:
            return
        k = (Q + b) // d
        a, b, c, d = c, d, k * c - a, k * d - b


def _neighbours(xn: int, xd: int, Q: int, *, strict: bool) -> tuple[int, int, int, int]:
    """Consecutive terms a/b < c/d of the Farey sequence F_Q (c/d may be 1/0) with
    a/b < x ≤ c/d, or with ``strict`` a/b ≤ x < c/d, x = xn/xd > 0.

    The Stern–Brocot descent towards x with denominators at most Q, each run of steps to one
    side at once: the largest k with (a + k·c)/(b + k·d) on a/b's side, k·(c·xd − xn·d) < (≤)
    xn·b − a·xd, and b + k·d ≤ Q (and likewise for c/d).
    """
    a, b, c, d = 0, 1, 1, 0
    while b + d <= Q:
        A = xn * b - a * xd  # x − a/b, times b·xd
        C = c * xd - xn * d  # c/d − x, times d·xd
        p, q = a + c, b + d
        if (p * xd <= xn * q) if strict else (p * xd < xn * q):
            k = A // C if strict else ((A - 1) // C if C else Q)
            if d:
                k = min(k, (Q - b) // d)
            a, b = a + k * c, b + k * d
        else:
            k = ((C - 1) // A if A else Q) if strict else C // A
            k = min(k, (Q - d) // b)
            c, d = c + k * a, d + k * b
    return a, b, c, d


def window_fractions(
    R: Fraction,
    low: Fraction,
    high: Fraction,
    before: Fraction,
    most: tuple[int, int],
    prime_products: tuple[int, int],
    left: int,
) -> tuple[list[tuple[float, int, int]], int]:
    """The fractions p/q of ``low`` to ``high`` (p, q at most ``most``) outside the last window
    ``before`` (−1: none), counted, and of them those that can be trains, as (|p·rd − rn·q| / q, p, q).

    Outside the last window: |p/q − R| / R = |p·rd − rn·q| / (q·rn) > before, so only
    [low, R(1 − before)] and [R(1 + before), high] are entered.  A train's p is a product of
    driven counts: every prime factor of p divides the product P of the primes up to the most
    driven teeth, with multiplicity below p's bit length e, so p | Pᵉ: Pᵉ mod p = 0 (q likewise).
    The count stops at ``left`` + 1 (the budget spent).
    """
    rn, rd = R.numerator, R.denominator
    bn, bd = before.numerator, before.denominator
    bnrn = bn * rn
    max_num, max_den = most
    num_p, den_p = prime_products
    num_e, den_e = max_num.bit_length(), max_den.bit_length()
    spans = (
        [(low, high)]
        if before < 0
        else [(low, min(high, R * (1 - before))), (max(low, R * (1 + before)), high)]
    )
    found: list[tuple[float, int, int]] = []
    n = 0
    for lo, hi in spans:
        for p, d in farey_between(lo, hi, max_num, max_den):
            off = abs(p * rd - rn * d)
            if off * bd <= bnrn * d:
                continue  # within the last window (its ends)
            n += 1
            if n > left:
                return found, n
            if pow(num_p, num_e, p) == 0 and pow(den_p, den_e, d) == 0:
                found.append((off / d, p, d))
    return found, n
