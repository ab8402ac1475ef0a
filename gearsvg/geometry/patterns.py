"""Patterns: a chained period of segments copied by turns, made when first asked for."""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator, Sequence
from itertools import repeat
from operator import itemgetter
from typing import Any, overload

from gearsvg.geometry.segments import Arc, Cubic, Line, Segment
from gearsvg.geometry.vectors import Vec

#: |copies·pitch| within this of 2π (radians) makes a whole turn: float noise of 2π/n·n is
#: about 1e-15; a pattern short of a whole turn by any real angle is far beyond it.
WHOLE_TURN = 1e-9


class Pattern(Sequence[Segment]):
    """The segments of ``copies`` copies of a chained period, copy k turned by k·``pitch``.

    A sequence equal to the tuple of its segments, made when first asked for.  Writers that
    know it read each copy's turned points (:meth:`turned_xy`) instead, without making the
    segments: a 10000-tooth gear is then 28 segments and 10000 rotations, not 280000 objects.

    Copy k's points are turned as :func:`rotation` turns them, (x·c − y·s, x·s + y·c) with
    (c, s) = :meth:`turn` (k), and each segment ends where the next begins (copy ``copies`` is
    copy 0: the chain closes exactly).  Where the copies make a whole turn in 4 (or 2) equal
    blocks, each block's copies are the first block's turned by exact quarter (or half)
    turns, bit for bit: (x, y) → (−y, x) (or (−x, −y)).
    """

    __slots__ = (
        "_builders",
        "_consts",
        "_extremes",
        "_neg_ys",
        "_pairs",
        "_plans",
        "_points",
        "_segments",
        "_sign",
        "_xs",
        "_ys",
        "block",
        "blocks",
        "copies",
        "period",
        "pitch",
        "starts",
    )

    def __init__(self, period: tuple[Segment, ...], copies: int, pitch: float) -> None:
        self.period, self.copies, self.pitch = period, copies, pitch
        # Per segment, the points that turn with it: its start, and a cubic's inner control
        # points or an arc's centre.  Its end is the next segment's start: in a copy's list
        # of points, after which come the next copy's first point and the arcs' radii and
        # sweeps.  Each segment is then picked from that list by one itemgetter.
        points: list[Vec] = []
        starts: list[int] = []
        for seg in period:
            starts.append(len(points))
            if isinstance(seg, Cubic):
                points += (seg.p0, seg.p1, seg.p2)
            elif isinstance(seg, Arc):
                points += (seg.start, seg.center)
            else:
                points.append(seg.start)
        after = len(points)
        consts: list[float] = []
        builders: list[tuple[type, Callable[[list[Any]], tuple[Any, ...]]]] = []
        for i, seg in enumerate(period):
            j = starts[i]
            end = starts[i + 1] if i + 1 < len(period) else after
            if isinstance(seg, Cubic):
                builders.append((Cubic, itemgetter(j, j + 1, j + 2, end)))
            elif isinstance(seg, Arc):
                r = after + 1 + len(consts)
                consts += (seg.radius, seg.sweep)
                builders.append((Arc, itemgetter(j, end, j + 1, r, r + 1)))
            else:
                builders.append((Line, itemgetter(j, end)))
        self._points, self._consts, self._builders = points, consts, builders
        #: Where each segment's start is among a copy's points (an arc's centre follows it, a
        #: cubic's inner control points too); the last segment ends at the next copy's first.
        self.starts = tuple(starts)
        self._xs = [p.x for p in points]
        self._ys = [p.y for p in points]
        self._neg_ys = [-y for y in self._ys]
        self._pairs = list(zip(self._xs, self._ys, strict=True))
        self._segments: tuple[Segment, ...] | None = None
        #: flat_xy's plans, by picks and flip_y (:meth:`_flat_plan`).
        self._plans: dict[tuple[tuple[int, ...], bool], Any] = {}
        #: (xmin, ymin, xmax, ymax) of the extent points, once a drawing's bounds ask for them.
        self._extremes: tuple[float, float, float, float] | None = None
        #: The copies in equal blocks, each the one before turned by an exact quarter turn (4
        #: blocks) or half turn (2): ``blocks`` of ``block`` copies; 1 block of all where the
        #: copies make no whole turn, or their number is odd.
        whole = abs(copies * pitch) - 2.0 * math.pi
        self.blocks = next((b for b in (4, 2) if copies % b == 0), 1) if abs(whole) <= WHOLE_TURN else 1
        self.block = copies // self.blocks
        self._sign = 1.0 if pitch >= 0.0 else -1.0

    def turn(self, k: int) -> tuple[float, float]:
        """(c, s), the cosine and sine of copy k's turn: of j·pitch for k = m·block + j, then
        turned m times by a quarter turn of the pitch's sense, (c, s) → (−s, c) (or back,
        (s, −c)), or by a half turn, (−c, −s) (see :attr:`blocks`).  Negation and swapping are
        exact, so copy k's points are copy j's exactly turned: x·c − y·s becomes −(x·s + y·c)."""
        m, j = divmod(k, self.block)
        c, s = math.cos(j * self.pitch), math.sin(j * self.pitch)
        m %= self.blocks
        if m == 0:
            return c, s
        if self.blocks == 2 or m == 2:
            return -c, -s
        if (m == 1) == (self._sign > 0.0):
            return -s, c
        return s, -c

    def turned_xy(
        self, k: int, flip_y: bool = False, only: Sequence[int] | None = None
    ) -> tuple[list[float], list[float]]:
        """x and y of copy k's points (each segment's start, then a cubic's inner control points
        or an arc's centre: see :attr:`starts`), as :func:`rotation` turns them; with ``flip_y``,
        x and −y (an SVG's y-down coordinates; negation is exact); with ``only``, just those
        points, in that order."""
        if k in (0, self.copies):
            xs, ys = self._xs, (self._neg_ys if flip_y else self._ys)
            if only is None:
                return xs, ys
            return [xs[n] for n in only], [ys[n] for n in only]
        c, s = self.turn(k)
        pairs = self._pairs if only is None else [self._pairs[n] for n in only]
        if flip_y:
            return [x * c - y * s for x, y in pairs], [-(x * s + y * c) for x, y in pairs]
        return [x * c - y * s for x, y in pairs], [x * s + y * c for x, y in pairs]

    def flat_xy(self, picks: Sequence[int], first: int, stop: int, flip_y: bool = False) -> list[float]:
        """x and y of points ``picks`` of copies ``first`` to ``stop`` − 1, flat, copy after
        copy: [x, y of picks[0], x, y of picks[1], …]; a last pick of len(points) is the next
        copy's first point (where the copy's last segment ends).

        The values of :meth:`turned_xy`, made with one product sum per number: x·c + (−y)·s
        for x·c − y·s, y·c + x·s for x·s + y·c (the same operations, so the same floats), and
        with ``flip_y`` (−y)·c + (−x)·s for −(x·s + y·c), which is the same float but for the
        sign of a zero (rounding is symmetric; an exact zero sum is +0 either way).
        """
        key = (tuple(picks), flip_y)
        plan = self._plans.get(key)
        if plan is None:
            plan = self._plans[key] = self._flat_plan(picks, flip_y)
        coefs, plain, closing, (ax, bx, ay, by) = plan
        copies = self.copies
        turns = list(map(self.turn, range(first, stop + 1)))
        if closing and stop - first > 1:
            # Copy after copy, each copy's last number is the next one's first point: the
            # copies between the first and the last are one run of that point and the picks.
            if first % copies == 0:
                out = list(plain)
            else:
                c, s = turns[0]
                out = [a * c + b * s for a, b in coefs]
            run = [(ax, bx), (ay, by), *coefs]
            out += [a * c + b * s for c, s in turns[1:-1] for a, b in run]
            if stop % copies == 0:
                out += (ax, ay)
            else:
                c, s = turns[-1]
                out += (ax * c + bx * s, ay * c + by * s)
            return out
        out = []
        for k in range(first, stop):
            if k % copies == 0:
                out += plain
            else:
                c, s = turns[k - first]
                out += [a * c + b * s for a, b in coefs]
            if closing:
                if (k + 1) % copies == 0:
                    out += (ax, ay)
                else:
                    c, s = turns[k + 1 - first]
                    out += (ax * c + bx * s, ay * c + by * s)
        return out

    def _flat_plan(
        self, picks: Sequence[int], flip_y: bool
    ) -> tuple[list[tuple[float, float]], list[float], bool, tuple[float, float, float, float]]:
        """What :meth:`flat_xy` turns for these picks, made once: each number's (a, b) of
        a·c + b·s, the unturned numbers, whether the next copy's first point closes each copy,
        and that point's (a, b) for x and for y."""
        after = len(self._points)
        closing = bool(picks) and picks[-1] == after
        pairs = [self._pairs[n] for n in (picks[:-1] if closing else picks)]
        if flip_y:
            coefs = [ab for x, y in pairs for ab in ((x, -y), (-y, -x))]
            plain = [v for x, y in pairs for v in (x, -y)]
        else:
            coefs = [ab for x, y in pairs for ab in ((x, -y), (y, x))]
            plain = [v for x, y in pairs for v in (x, y)]
        x0, y0 = self._pairs[0]
        ends = (x0, -y0, -y0, -x0) if flip_y else (x0, -y0, y0, x0)
        return coefs, plain, closing, ends

    def segments(self) -> tuple[Segment, ...]:
        """Every copy's segments, chained, as a tuple (made once)."""
        if self._segments is None:
            new = tuple.__new__  # Vec(x, y) etc. without the NamedTuple constructor's Python frame
            vecs = repeat(Vec)
            consts = self._consts
            builders = self._builders
            out: list[Segment] = []
            pts = self._points
            for k in range(self.copies):
                if k + 1 == self.copies:
                    following = self._points
                else:
                    tx, ty = self.turned_xy(k + 1)
                    following = list(map(new, vecs, zip(tx, ty, strict=True)))
                ext = [*pts, following[0], *consts]
                out += [new(cls, pick(ext)) for cls, pick in builders]
                pts = following
            self._segments = tuple(out)
        return self._segments

    def __len__(self) -> int:
        return len(self.period) * self.copies

    @overload
    def __getitem__(self, i: int) -> Segment: ...

    @overload
    def __getitem__(self, i: slice) -> tuple[Segment, ...]: ...

    def __getitem__(self, i: int | slice) -> Segment | tuple[Segment, ...]:
        return self.segments()[i]

    def __iter__(self) -> Iterator[Segment]:
        return iter(self.segments())

    def __reversed__(self) -> Iterator[Segment]:
        return reversed(self.segments())

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Pattern):
            other = other.segments()
        return self.segments() == other

    def __hash__(self) -> int:
        return hash(self.segments())

    def __repr__(self) -> str:
        return f"Pattern({self.copies} copies of {len(self.period)} segments, pitch {self.pitch!r})"
