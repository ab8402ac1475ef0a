"""Gear trains for a ratio: the best tooth counts, stage by stage (docs/trains.md).

A train of stages (a₁, b₁) … (aₛ, bₛ), driver aᵢ and driven bᵢ teeth, turns its input
R = Π bᵢ / Π aᵢ times per output turn.  The search lists the fractions p/q near the target in
the order of their error |p/q − R| / R (each window of error bound walked as Farey
neighbours: gearsvg.assembly.train_fractions.window_fractions) and, for each, every train of
exactly that ratio (:func:`_realise`); so the first trains it finds are the best there are.
Ranking: the error, then fewer stages, then fewer teeth in all, then the largest gear's
teeth, then the tooth counts themselves.
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from gearsvg.assembly.train_fractions import primes, window_fractions
from gearsvg.errors import GeometryError, Notice, Opt

__all__ = [
    "SEARCH_BUDGET",
    "Train",
    "TrainQuery",
    "TrainResult",
    "parse_ratio",
    "search_trains",
]

#: Fractions and partial trains the search may look at before it stops and says so: about a
#: minute of a slow machine's time.
SEARCH_BUDGET = 3_000_000

#: The error bounds of the search's windows, each this factor over the last, from
#: :data:`FIRST_WINDOW` up: narrow windows cost nothing when they hold no fraction.
WINDOW_FACTOR = 8
FIRST_WINDOW = Fraction(1, 10**16)


def parse_ratio(text: str) -> Fraction:
    """A ratio from an integer, a fraction "365/12" or a decimal "3.14159" (exactly, as the
    decimal's own fraction); positive."""
    s = text.strip()
    try:
        if "/" in s:
            num, den = s.split("/", 1)
            value = Fraction(int(num), int(den))
        else:
            value = Fraction(s)
    except (ValueError, ZeroDivisionError):
        raise ValueError(
            f"ratio: {text!r} is not a number (give an integer, a fraction such as 365/12, or a decimal)"
        ) from None
    if value <= 0:
        raise ValueError(f"ratio: {text!r} must be positive (input turns per output turn)")
    return value


@dataclass(frozen=True)
class TrainQuery:
    """What a train must be: the ratio, stage counts, tooth ranges and the rules it keeps.

    ``driver`` and ``driven`` are the (least, most) teeth of every stage's driving and driven
    gear; ``stage_ratio`` bounds each stage's larger over smaller count (None: any).
    ``modules`` is one module for every stage, or one per stage (then every stage count is
    their number); ``tolerance`` a relative error bound (0: exact only; None: any error).
    ``clears``: whether a train can be drawn (gearsvg.assembly.train.train_clears: its gears
    clear every other arbor); only trains it passes are kept (None: every train).
    """

    ratio: Fraction
    stages: tuple[int, ...]
    driver: tuple[int, int]
    driven: tuple[int, int]
    modules: tuple[Fraction, ...] = (Fraction(1),)
    coaxial: bool = False
    hunting: bool = False
    tolerance: Fraction | None = None
    top: int = 10
    stage_ratio: tuple[Fraction, Fraction] | None = None
    budget: int = SEARCH_BUDGET
    clears: Callable[[Train], bool] | None = field(default=None, compare=False)

    def module(self, stage: int) -> Fraction:
        return self.modules[stage] if len(self.modules) > 1 else self.modules[0]


#: A train's ranking (:meth:`Train.rank`): |error|, stages, total teeth, the largest gear, the counts.
Rank = tuple[Fraction, int, int, int, tuple[tuple[int, int], ...]]


@dataclass(frozen=True)
class Train:
    """A train: its stages' (driver, driven) teeth, its exact ratio and signed relative error."""

    stages: tuple[tuple[int, int], ...]
    ratio: Fraction
    error: Fraction
    modules: tuple[Fraction, ...]

    @property
    def teeth(self) -> int:
        return sum(a + b for a, b in self.stages)

    @property
    def centre_distances(self) -> tuple[Fraction, ...]:
        """Each stage's pitch circles' centre distance m(a + b)/2, exactly."""
        return tuple(m * (a + b) / 2 for m, (a, b) in zip(self.modules, self.stages, strict=True))

    @property
    def centre_distances_mm(self) -> tuple[float, ...]:
        return tuple(float(c) for c in self.centre_distances)

    @property
    def span_mm(self) -> float:
        """Length of the pitch circles with the arbors in one line: from the first driver's far
        edge, along every centre distance, to the last driven gear's far edge."""
        first, last = self.stages[0][0], self.stages[-1][1]
        m0, m1 = self.modules[0], self.modules[-1]
        return float(m0 * first / 2 + sum(self.centre_distances) + m1 * last / 2)

    def rank(self) -> Rank:
        """The ranking: |error|, then stages, total teeth, the largest gear, the counts."""
        return (abs(self.error), len(self.stages), self.teeth, max(max(s) for s in self.stages), self.stages)


@dataclass(frozen=True)
class TrainResult:
    """The best trains, in rank order, and whether the search proved them the best (it looked
    at every fraction as near as the last train's error before its budget ran out)."""

    trains: tuple[Train, ...]
    complete: bool
    looked_at: int = 0
    windows: tuple[Fraction, ...] = field(default=())
    #: Trains that would have been listed but for TrainQuery.clears.
    blocked: int = 0


class _Budget:
    def __init__(self, left: int) -> None:
        self.left = left

    def spend(self, n: int = 1) -> bool:
        self.left -= n
        return self.left >= 0


class _Stages:
    """Every allowed stage (a, b), by its reduced ratio b/a; the bounds that prune."""

    def __init__(self, q: TrainQuery) -> None:
        a0, a1 = q.driver
        b0, b1 = q.driven
        self.drivers = list(range(a0, a1 + 1))
        self.driven = list(range(b0, b1 + 1))
        self.pairs: list[tuple[int, int]] = []
        for a in self.drivers:
            for b in self.driven:
                if a == b:
                    continue  # a 1:1 stage turns nothing
                if q.hunting and math.gcd(a, b) != 1:
                    continue
                if q.stage_ratio is not None:
                    lo, hi = q.stage_ratio
                    if not lo <= Fraction(max(a, b), min(a, b)) <= hi:
                        continue
                self.pairs.append((a, b))
        self.by_ratio: dict[tuple[int, int], list[tuple[int, int]]] = {}
        for a, b in self.pairs:
            g = math.gcd(a, b)
            self.by_ratio.setdefault((b // g, a // g), []).append((a, b))
        #: The product of the primes up to the most driven (driver) teeth: a ratio whose
        #: numerator (denominator) has a larger prime factor cannot be made.
        self.num_primes = math.prod(primes(b1))
        self.den_primes = math.prod(primes(a1))
        self.pair_set = frozenset(self.pairs)
        self.lo, self.hi = _extremes(self.pairs)
        self.least_teeth = min((a + b for a, b in self.pairs), default=0)


def _extremes(pairs: Sequence[tuple[int, int]]) -> tuple[Fraction, Fraction]:
    """The least and greatest b/a of the stages (a, b), compared as b·a' < b'·a (1, 1 if none)."""
    if not pairs:
        return Fraction(1), Fraction(1)
    (la, lb), (ha, hb) = pairs[0], pairs[0]
    for a, b in pairs:
        if b * la < lb * a:
            la, lb = a, b
        if b * ha > hb * a:
            ha, hb = a, b
    return Fraction(lb, la), Fraction(hb, ha)


def _check(q: TrainQuery, st: _Stages) -> None:
    """Refuse what no search could answer, with its numbers."""
    for name, (lo, hi) in (("driver", q.driver), ("driven", q.driven)):
        if lo > hi:
            raise ValueError(f"{name} teeth: the range {lo} to {hi} is empty")
    if not st.pairs:
        raise GeometryError(
            f"no stage can be made of {q.driver[0]} to {q.driver[1]} driver teeth and "
            f"{q.driven[0]} to {q.driven[1]} driven teeth"
            + (" that share no factor" if q.hunting else "")
            + (
                f" with a stage ratio of {q.stage_ratio[0]} to {q.stage_ratio[1]}"
                if q.stage_ratio is not None
                else ""
            )
        )
    if q.coaxial and min(q.stages) < 2:
        raise ValueError(
            "coaxial: one stage cannot bring the output back to the input's axis; give 2 to 4 stages"
        )
    reach_lo, reach_hi = st.lo ** max(q.stages), st.hi ** max(q.stages)
    if not reach_lo <= q.ratio <= reach_hi:
        raise GeometryError(
            Notice(
                "train-range",
                f"ratio {_show(q.ratio)} is out of reach: {_stages(max(q.stages))} of these teeth span "
                f"{_show(reach_lo)} to {_show(reach_hi)}; give more ",
                Opt("stages"),
                " or wider tooth ranges",
            )
        )


def _stages(n: int) -> str:
    return "1 stage" if n == 1 else f"{n} stages"


def _show(x: Fraction) -> str:
    return str(x.numerator) if x.denominator == 1 else f"{float(x):.6g}"


def search_trains(q: TrainQuery) -> TrainResult:
    """The best ``q.top`` trains for ``q``, in rank order (the module docstring's ranking).

    Windows of growing error bound ε (0, then :data:`FIRST_WINDOW` × 8ᵏ) around R: every
    fraction of a window that the stages can reach is tried, nearest first, and every train
    of that exact ratio kept.  Once ``top`` trains are in hand, no fraction outside the window
    can outrank them, and the search ends: what it lists is the best, unless the budget ran
    out first (``complete`` False).  A tolerance ends the windows there: GeometryError if no
    train is within it, naming the best there is.
    """
    st = _Stages(q)
    _check(q, st)
    if q.coaxial:
        return _coaxial_search(q, st)
    budget = _Budget(q.budget)
    kept = _Kept(q)
    best = kept.heap  # a heap of (−rank, train): the worst on top
    windows: list[Fraction] = []
    eps = Fraction(0)
    cap = q.tolerance
    complete = True
    max_num = {s: q.driven[1] ** s for s in q.stages}
    max_den = {s: q.driver[1] ** s for s in q.stages}
    top_num, top_den = max(max_num.values()), max(max_den.values())
    R = q.ratio
    rn = R.numerator
    reach = {s: (st.lo**s, st.hi**s) for s in q.stages}
    before = Fraction(-1)
    stop = False
    while not stop:
        windows.append(eps)
        low = max(R * (1 - eps), st.lo ** min(q.stages))
        high = min(R * (1 + eps), st.hi ** max(q.stages))
        found, looked = window_fractions(
            R, low, high, before, (top_num, top_den), (st.num_primes, st.den_primes), budget.left
        )
        budget.left -= looked
        if budget.left < 0:
            complete = False
            break
        found.sort()
        for key, p, d in found:
            f = Fraction(p, d)
            err = (f - R) / R
            if len(best) >= q.top and abs(err) > best[0][1].rank()[0]:
                # Sorted by a float, the order may err only among errors a rounding apart.
                if key > float(best[0][1].rank()[0] * rn) * (1.0 + 1e-9):
                    break
                continue
            for s in sorted(q.stages):
                lo, hi = reach[s]
                if p > max_num[s] or d > max_den[s] or not lo <= f <= hi:
                    continue
                for stages in _realise(q, st, f, s, best, err, budget):
                    kept.offer(Train(stages, f, err, _modules(q, s)))
                if budget.left < 0:
                    complete = False
                    stop = True
                    break
            if stop:
                break
        before = eps
        if stop or len(best) >= q.top:
            break
        if cap is not None and eps >= cap:
            break
        if low <= st.lo ** min(q.stages) and high >= st.hi ** max(q.stages):
            break  # every reachable fraction is tried
        eps = FIRST_WINDOW if eps == 0 else eps * WINDOW_FACTOR
        if cap is not None and eps > cap:
            eps = cap
    trains = kept.ranked()
    if cap is not None:
        trains = tuple(t for t in trains if abs(t.error) <= cap)
        if not trains:
            raise GeometryError(_nothing_within(q))
    if not trains and kept.blocked:
        raise GeometryError(_none_clear(q, kept.blocked))
    return TrainResult(trains, complete, q.budget - budget.left, tuple(windows), kept.blocked)


def _nothing_within(q: TrainQuery) -> Notice:
    """The refusal of a tolerance no train meets: the best train there is, and its error."""
    from dataclasses import replace

    within = "an exact train" if q.tolerance == 0 else f"a train within {float(q.tolerance or 0):.3g}"
    try:
        nearest = search_trains(replace(q, tolerance=None, top=1)).trains
    except GeometryError:
        nearest = ()
    if not nearest:
        return Notice("train-tolerance", f"no train reaches ratio {_show(q.ratio)}")
    t = nearest[0]
    counts = " ".join(f"{a}:{b}" for a, b in t.stages)
    return Notice(
        "train-tolerance",
        f"no train of these teeth reaches ratio {_show(q.ratio)} as {within}: the best is {counts} "
        f"({t.ratio.numerator}/{t.ratio.denominator}), error {float(t.error):.3g}; widen ",
        Opt("tolerance"),
        ", the tooth ranges or ",
        Opt("stages"),
    )


def _none_clear(q: TrainQuery, blocked: int) -> Notice:
    """The refusal where every train in range was passed over for its arbors' clearance."""
    return Notice(
        "train-clearance",
        f"no train of these teeth for ratio {_show(q.ratio)} can be drawn: in every one of the "
        f"{blocked} found, a gear's tips would reach another arbor's axle; widen the tooth ranges, "
        "give more ",
        Opt("stages"),
        " or a thinner ",
        Opt("axle"),
    )


def _modules(q: TrainQuery, s: int) -> tuple[Fraction, ...]:
    return tuple(q.module(i) for i in range(s))


class _Kept:
    """The ``top`` best trains so far (a heap whose top is the worst kept), each one that the
    query's ``clears`` passes; ``blocked`` counts those it did not."""

    def __init__(self, q: TrainQuery) -> None:
        self.heap: list[tuple[_Reversed, Train]] = []
        self.top = q.top
        self.clears = q.clears
        self.blocked = 0
        #: Whether the heap is full, and then its worst train's |error| as wn / wd.
        self.full = False
        self.wn, self.wd = 0, 1

    def offer(self, train: Train) -> bool:
        """Keep ``train`` if it is among the best so far and clears; False where it would have
        been kept but does not clear."""
        rank = train.rank()
        full = len(self.heap) >= self.top
        if full and not rank < self.heap[0][0].key:
            return True
        if self.clears is not None and not self.clears(train):
            self.blocked += 1
            return False
        key = _Reversed(rank)
        if full:
            heapq.heapreplace(self.heap, (key, train))
        else:
            heapq.heappush(self.heap, (key, train))
        if len(self.heap) >= self.top:
            worst = self.heap[0][0].key[0]
            self.full, self.wn, self.wd = True, worst.numerator, worst.denominator
        return True

    def beaten_by(self, en: int, ed: int) -> bool:
        """Whether every train of the error en / ed (ed > 0) would be passed over (:meth:`offer`
        returns True for it without keeping it): the heap is full and its worst train's error
        wn / wd is smaller, by cross-multiplication: |en|·wd > wn·ed."""
        return self.full and abs(en) * self.wd > self.wn * ed

    def ranked(self) -> tuple[Train, ...]:
        return tuple(t for _, t in sorted(self.heap, key=lambda e: e[1].rank()))


class _Reversed:
    """A rank that sorts backwards, so that the heap's top is the worst train kept."""

    __slots__ = ("key",)

    def __init__(self, key: Rank) -> None:
        self.key = key

    def __lt__(self, other: _Reversed) -> bool:
        return bool(self.key > other.key)


def _teeth_bound(best: Sequence[tuple[object, Train]], top: int, err: Fraction, s: int) -> int | None:
    """The most teeth a train of error ``err`` and ``s`` stages may have and still be kept."""
    if len(best) < top:
        return None
    worst = best[0][1]
    e, n, teeth = worst.rank()[:3]
    if abs(err) < e or s < n:
        return None
    return teeth


def _realise(
    q: TrainQuery,
    st: _Stages,
    f: Fraction,
    s: int,
    best: Sequence[tuple[object, Train]],
    err: Fraction,
    budget: _Budget,
) -> Iterator[tuple[tuple[int, int], ...]]:
    """Every train of ``s`` stages whose ratio is exactly ``f`` (that could still be kept).

    Stage by stage: after (a, b), what is left is f·a/b, in lowest terms p/q; its numerator
    is a product of the driven teeth still to come divided by a common factor, so
    p ≤ (most driven teeth)^stages left, and likewise q: a driven count b must share with p
    at least p / max^(left − 1).  The last stage is looked up by its reduced ratio.  With one
    module the stages' order changes nothing, and only their sorted order is tried.
    """
    sorted_only = len(q.modules) == 1
    amax, bmax = q.driver[1], q.driven[1]
    least = st.least_teeth
    allowed = st.pair_set  # a ≠ b, the hunting rule and the stage ratio, as _Stages chose
    # What the stages after this one can make: lo^n to hi^n, as integers, by stages left n.
    rest = [
        (lo.numerator, lo.denominator, hi.numerator, hi.denominator)
        for lo, hi in ((st.lo**n, st.hi**n) for n in range(s))
    ]

    def go(
        p: int, d: int, left: int, chosen: tuple[tuple[int, int], ...], teeth: int
    ) -> Iterator[tuple[tuple[int, int], ...]]:
        if not budget.spend():
            return
        limit = _teeth_bound(best, q.top, err, s)
        if limit is not None and teeth + left * least > limit:
            return
        i = len(chosen)
        target = _coaxial_sum(q, chosen, i)
        if left == 1:
            for a, b in st.by_ratio.get((p, d), ()):
                if sorted_only and chosen and (a, b) < chosen[-1]:
                    continue
                if target is not None and q.module(i) * (a + b) != target:
                    continue
                if limit is not None and teeth + a + b > limit:
                    continue
                yield (*chosen, (a, b))
            return
        need_p = -(-p // bmax ** (left - 1))
        need_d = -(-d // amax ** (left - 1))
        bs = [b for b in st.driven if math.gcd(p, b) >= need_p]
        as_ = [a for a in st.drivers if math.gcd(d, a) >= need_d]
        lo_n, lo_d, hi_n, hi_d = rest[left - 1]
        for a in as_:
            for b in bs:
                if (a, b) not in allowed or (sorted_only and chosen and (a, b) < chosen[-1]):
                    continue
                if target is not None and q.module(i) * (a + b) != target:
                    continue
                if limit is not None and teeth + a + b + (left - 1) * least > limit:
                    continue
                np_, nd = p * a, d * b
                g = math.gcd(np_, nd)
                np_, nd = np_ // g, nd // g
                if np_ > bmax ** (left - 1) or nd > amax ** (left - 1):
                    continue
                if np_ * lo_d < lo_n * nd or np_ * hi_d > hi_n * nd:
                    continue
                yield from go(np_, nd, left - 1, (*chosen, (a, b)), teeth + a + b)
                if budget.left < 0:
                    return

    yield from go(f.numerator, f.denominator, s, (), 0)


def _coaxial_sum(q: TrainQuery, chosen: tuple[tuple[int, int], ...], i: int) -> Fraction | None:
    """What m·(a + b) every later stage of a coaxial train must have: the first stage's."""
    if not q.coaxial or not chosen:
        return None
    a, b = chosen[0]
    return q.module(0) * (a + b)


def _coaxial_search(q: TrainQuery, st: _Stages) -> TrainResult:
    """Coaxial trains, exhaustively: every stage has one centre distance C = m·(a + b)/2, so
    the trains of each C are the combinations of its few stages.  For each C, every choice of
    the first stages is tried (in sorted order at one module), and the last stage is the one
    nearest R / (their ratio) by bisection, with its neighbours on either side as far as they
    could still be kept; the budget bounds the choices tried."""
    budget = _Budget(q.budget)
    kept = _Kept(q)
    cap = q.tolerance
    complete = True
    for s in sorted(q.stages):
        mods = _modules(q, s)
        groups: dict[Fraction, list[list[tuple[Fraction, int, int]]]] = {}
        for i, m in enumerate(mods):
            for a, b in st.pairs:
                slot = groups.setdefault(m * (a + b), [[] for _ in mods])
                slot[i].append((Fraction(b, a), a, b))
        for c in sorted(groups):
            per_f = groups[c]
            if any(not g for g in per_f):
                continue
            # Sorted by (b/a, a, b); then each stage as (b/a in lowest terms, a, b), integers.
            per = [[(v.numerator, v.denominator, a, b) for v, a, b in sorted(g)] for g in per_f]
            last = per[-1]
            values = [vn / vd for vn, vd, _, _ in last]

            def go(
                i: int,
                xn: int,
                xd: int,
                chosen: tuple[tuple[int, int], ...],
                start: int,
                s: int = s,
                per: list[list[tuple[int, int, int, int]]] = per,
                last: list[tuple[int, int, int, int]] = last,
                values: list[float] = values,
                mods: tuple[Fraction, ...] = mods,
            ) -> None:
                nonlocal complete
                if not budget.spend():
                    complete = False
                    return
                if i == s - 1:
                    _nearest_last(
                        q, kept, last, values, xn, xd, chosen, mods, start if len(q.modules) == 1 else 0
                    )
                    return
                group = per[i]
                for j in range(start if len(q.modules) == 1 else 0, len(group)):
                    vn, vd, a, b = group[j]
                    go(i + 1, xn * vn, xd * vd, (*chosen, (a, b)), j)
                    if budget.left < 0:
                        return

            go(0, 1, 1, (), 0)
            if budget.left < 0:
                break
    trains = kept.ranked()
    if cap is not None:
        trains = tuple(t for t in trains if abs(t.error) <= cap)
        if not trains:
            raise GeometryError(_nothing_within(q))
    if not trains and kept.blocked:
        raise GeometryError(_none_clear(q, kept.blocked))
    if not trains:
        sums = [a + b for a, b in st.pairs]
        spans = "; ".join(
            f"at module {_show(m)} from {_show(m * min(sums) / 2)} to {_show(m * max(sums) / 2)} mm"
            for m in dict.fromkeys(q.modules)
        )
        raise GeometryError(
            Notice(
                "coaxial",
                f"no coaxial train of {', '.join(map(str, q.stages))} stages can be made of these teeth: "
                f"no centre distance is shared by every stage (the stages' centre distances run {spans})",
            )
        )
    return TrainResult(trains, complete, q.budget - budget.left, blocked=kept.blocked)


def _nearest_last(
    q: TrainQuery,
    kept: _Kept,
    last: list[tuple[int, int, int, int]],
    values: list[float],
    xn: int,
    xd: int,
    chosen: tuple[tuple[int, int], ...],
    mods: tuple[Fraction, ...],
    start: int,
) -> None:
    """Keep the trains ``chosen`` (ratio xn/xd) + one last stage (vn/vd, a, b) of ``last``
    nearest the target: from the bisection point outwards on each side, while a stage could
    still be kept (the error only grows outwards; at least ``q.top`` on each side, and every
    equal value).

    In integers: R = rn/rd wants v = rn·xd / (rd·xn), found among the floats ``values`` (a
    float is monotone in the value, so it undercounts only among equal floats) and then
    exactly, vn·wd < wn·vd; the error is (xn·vn·rd − rn·xd·vd) / (rn·xd·vd).
    """
    import bisect

    rn, rd = q.ratio.numerator, q.ratio.denominator
    wn, wd = rn * xd, rd * xn
    n = len(last)
    k = bisect.bisect_left(values, wn / wd)
    while k > 0 and last[k - 1][0] * wd >= wn * last[k - 1][1]:
        k -= 1
    while k < n and last[k][0] * wd < wn * last[k][1]:
        k += 1
    top = q.top
    for step, first in ((-1, k - 1), (1, k)):
        j, taken, prev = first, 0, (0, 0)
        while 0 <= j < n:
            vn, vd, a, b = last[j]
            if taken >= top and (vn != prev[0] or vd != prev[1]):
                break
            if j >= start:
                den = xd * vd
                ed = rn * den
                en = xn * vn * rd - ed
                if kept.beaten_by(en, ed):
                    # Passed over as offer would pass it over: counted, not made.
                    taken += 1
                else:
                    stages = (*chosen, (a, b))
                    # At one module the stages' order is free: the train is named by its sorted stages.
                    named = tuple(sorted(stages)) if len(q.modules) == 1 else stages
                    # A train that does not clear its arbors is passed over, not counted.
                    if kept.offer(Train(named, Fraction(xn * vn, den), Fraction(en, ed), mods)):
                        taken += 1
            prev = (vn, vd)
            j += step
