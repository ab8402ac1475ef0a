"""A cycloidal drive put together: its parts chosen and laid out apart, and its motion.

Each part of gearsvg.parts.drive is drawn about its own centre.  Several of them (``all``, or
both discs) are laid out apart in a row along +x, :data:`LAYOUT_GAP_MM` between their nominal
outlines (the kerf moves no part, only its edges), every centre on the x axis.

The motion (gearsvg.writers.animate): the ring plate is held; the input, an eccentric carrier
about the drive's centre, turns CCW at the input speed ω and carries the disc, whose centre it
holds at E·u(θ) (the second disc's at −E·u(θ)).  The disc turns back, −θ/(N−1) in all, so
relative to the carrier it turns by −θ·N/(N−1) about its own centre; the output plate turns
with the disc, by −θ/(N−1) about the drive's centre.  At θ = 0 every part is where
gearsvg.parts.drive puts it: pin 0 on +x in the disc's first valley.
"""

from __future__ import annotations

from gearsvg.geometry import ORIGIN, Motion, Part, Vec
from gearsvg.parts.drive import DriveSpec, disc_part, output_part, ring_part

__all__ = ["DRIVE_PARTS", "LAYOUT_GAP_MM", "drive_motion", "drive_selection"]

#: What ``--part`` chooses from.
DRIVE_PARTS = ("all", "disc", "ring", "output")

#: The gap (mm) between parts laid out apart.
LAYOUT_GAP_MM = 5.0


def _parts(spec: DriveSpec, which: str, kerf_mm: float, marks: bool) -> list[tuple[Part, float]]:
    """The chosen parts, each about its own centre, with its nominal outer radius."""
    out: list[tuple[Part, float]] = []
    if which in ("all", "disc"):
        tip = spec.disc.tip_radius_mm
        out.append((disc_part(spec, kerf_mm, marks), tip))
        if spec.discs == 2:
            out.append((disc_part(spec, kerf_mm, marks, second=True), tip))
    if which in ("all", "ring"):
        out.append((ring_part(spec, kerf_mm, marks), spec.ring_radius_mm))
    if which in ("all", "output"):
        out.append((output_part(spec, kerf_mm, marks), spec.output_plate_radius_mm))
    return out


def drive_selection(
    spec: DriveSpec, which: str = "all", kerf_mm: float = 0.0, marks: bool = False
) -> list[Part]:
    """The parts ``which`` (one of :data:`DRIVE_PARTS`) selects: one about its own centre, or
    several laid out apart in a row (see the module doc)."""
    if which not in DRIVE_PARTS:
        raise ValueError(f"part {which!r} is not one of {', '.join(DRIVE_PARTS)}")
    chosen = _parts(spec, which, kerf_mm, marks)
    placed: list[Part] = []
    x, last = 0.0, None
    for part, radius in chosen:
        if last is not None:
            x += last + LAYOUT_GAP_MM + radius
        placed.append(part.translated(x, 0.0) if x else part)
        last = radius
    return placed


def drive_motion(spec: DriveSpec, rpm: float, marks: bool = False) -> tuple[Motion, ...]:
    """The drive turning, the input at ``rpm`` CCW: the ring held, the eccentric carrying the
    disc(s), each turning relative to it at −N/(N−1) of its speed, and the output plate at
    −1/(N−1) of it (see the module doc)."""
    period = 60.0 / rpm
    n = spec.disc.pins
    e = spec.disc.eccentricity_mm
    discs = []
    for second, name, sign in ((False, "disc", 1.0), (True, "disc2", -1.0))[: spec.discs]:
        part = disc_part(spec, 0.0, marks, second).translated(sign * e, 0.0)
        discs.append(Motion(name, part.contours, Vec(sign * e, 0.0), -period * (n - 1) / n, (), part.marks))
    ring, out = ring_part(spec, 0.0, marks), output_part(spec, 0.0, marks)
    return (
        Motion("ring", ring.contours, ORIGIN, 0.0, (), ring.marks),
        Motion("output", out.contours, ORIGIN, -period * (n - 1), (), out.marks),
        Motion("eccentric", (), ORIGIN, period, tuple(discs)),
    )
