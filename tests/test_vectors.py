"""gearsvg.geometry.vectors: points, polar points and rotations."""

from __future__ import annotations

import math

import pytest

from gearsvg.geometry.vectors import Vec, polar, rotation


def test_polar_and_norm() -> None:
    p = polar(2.0, math.pi / 6)
    assert p.norm() == pytest.approx(2.0, rel=1e-15)
    assert p.angle() == pytest.approx(math.pi / 6, rel=1e-15)


def test_rotation_keeps_lengths_and_adds_angles() -> None:
    p = Vec(3.0, 4.0)
    q = rotation(math.pi / 2)(p)
    assert q.x == pytest.approx(-4.0, abs=1e-15) and q.y == pytest.approx(3.0, abs=1e-15)


def test_vectors_are_values() -> None:
    p = Vec(1.0, 2.0)
    assert p + Vec(1.0, 1.0) == Vec(2.0, 3.0) and p == Vec(1.0, 2.0)
    assert p * 2.0 == Vec(2.0, 4.0)


@pytest.mark.parametrize(
    "add",
    [
        lambda v: (1.0, 2.0) + v,  # noqa: RUF005 (the concatenation is what is refused)
        lambda v: v + (1.0, 2.0),  # noqa: RUF005
        lambda v: [1.0, 2.0] + v,  # noqa: RUF005
        lambda v: (1.0, 2.0) - v,
        lambda v: v - (1.0, 2.0),
        lambda v: sum([v]),
    ],
    ids=["tuple+vec", "vec+tuple", "list+vec", "tuple-vec", "vec-tuple", "sum-from-0"],
)
def test_a_plain_tuple_is_not_added_to_a_vec(add) -> None:  # type: ignore[no-untyped-def]
    """Vec is a tuple, but + and − with a plain tuple (either order) refuse, rather than
    concatenate into a 4-tuple."""
    with pytest.raises(TypeError):
        add(Vec(3.0, 4.0))


def test_vec_arithmetic_stays_vec() -> None:
    p = Vec(3.0, 4.0)
    for q in (p + Vec(1.0, 2.0), p - Vec(1.0, 2.0), p * 2.0, 2.0 * p, -p):
        assert type(q) is Vec
    assert sum([p, Vec(1.0, 2.0)], Vec(0.0, 0.0)) == Vec(4.0, 6.0)
