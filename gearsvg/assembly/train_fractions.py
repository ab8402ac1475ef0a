"""The fractions a gear train's search tries: those of a window, and which can be trains.

docs/trains.md, "How it finds the best".
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from fractions import Fraction

__all__ = ["fractions_between", "primes", "window_fractions"]


def fractions_between(low: Fraction, high: Fraction, max_num: int, max_den: int) -> Iterator[tuple[int, int]]:
    """Every fraction p/q in lowest terms with low ≤ p/q ≤ high, p ≤ max_num, q ≤ max_den, as (p, q).

    The Stern–Brocot tree, entered between its neighbours a/b < c/d (0/1 and 1/0): the mediant
    (a + c)/(b + d) is the simplest fraction between them, and every fraction between them is
    in its subtree.  A run of steps that stays on one side of the window is taken at once
    (the largest k with (a + k·c)/(b + k·d) below it: the continued fraction's partial
    quotient), so the path to the window passes through R's convergents and semiconvergents
    in O(log) steps, and each fraction in the window costs a few more.
    """
    if low > high:
        return
    ln, ld, hn, hd = low.numerator, low.denominator, high.numerator, high.denominator
    stack = [(0, 1, 1, 0)]
    while stack:
        a, b, c, d = stack.pop()
        while True:
            if a * hd >= hn * b or c * ld <= ln * d:
                break  # the window lies on one side of this subtree, or at its end
            p, q = a + c, b + d
            if p > max_num or q > max_den:
                break
            if p * ld < ln * q:
                # Below the window: a/b moves right, k steps at once.
                k = (ln * b - a * ld - 1) // (c * ld - ln * d)
                a, b = a + k * c, b + k * d
                continue
            if p * hd > hn * q:
                k = (c * hd - hn * d - 1) // (hn * b - a * hd)
                c, d = c + k * a, d + k * b
                continue
            yield p, q
            stack.append((a, b, p, q))
            stack.append((p, q, c, d))
            break


def primes(n: int) -> list[int]:
    """The primes up to n (the sieve of Eratosthenes)."""
    sieve = bytearray([1]) * (n + 1)
    sieve[:2] = b"\x00\x00"[: n + 1]
    for i in range(2, math.isqrt(n) + 1):
        if sieve[i]:
            sieve[i * i :: i] = bytearray(len(range(i * i, n + 1, i)))
    return [i for i in range(n + 1) if sieve[i]]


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
        for p, d in fractions_between(lo, hi, max_num, max_den):
            off = abs(p * rd - rn * d)
            if off * bd <= bnrn * d:
                continue  # within the last window (its ends)
            n += 1
            if n > left:
                return found, n
            if pow(num_p, num_e, p) == 0 and pow(den_p, den_e, d) == 0:
                found.append((off / d, p, d))
    return found, n
