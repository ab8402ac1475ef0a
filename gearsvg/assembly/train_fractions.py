"""The fractions a gear train's search tries: those of a window, and which can be trains.

docs/trains.md, "How it finds the best".
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from fractions import Fraction

__all__ = ["fractions_between", "primes", "smooth"]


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


def smooth(n: int, primes: int) -> bool:
    """Whether every prime factor of n divides ``primes`` (a product of primes)."""
    while n > 1:
        g = math.gcd(n, primes)
        if g == 1:
            return False
        n //= g
    return True
