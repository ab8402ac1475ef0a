"""The cycloidal drive's animated preview (``gearsvg cycloidal-drive --animate``), played in a real
browser as tests/test_browser.py plays the gears': the eccentric turns, the disc orbits on it
and turns back at 1/(N−1), the output plate turns with it, the ring plate is held.  The drive's
parts lie one on another, so each part's ink is counted where its still alone has ink, less
round the others' (:func:`ink_masks`), not in annuli."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from gearsvg.geometry import Contour, Drawing, Vec, polar
from gearsvg.parts.drive import DriveSpec, disc_part, output_part, ring_part
from gearsvg.profiles.disc import DiscSpec
from gearsvg.writers.svg import SvgOptions, to_svg
from tests.test_browser import (
    Angles,
    Browser,
    DevTools,
    Frame,
    Gear,
    Scene,
    browser,
    check_scene,
    deg,
    ink,
    render,
)

__all__ = ["browser"]  # the module's Chromium, shared with its tests


@dataclass(frozen=True)
class Piece:
    """A part drawn about its own centre (a drive's), posed: turned about the origin, then moved
    to ``center``.  Posed like a :class:`Gear`."""

    name: str
    base: tuple[Contour, ...]
    center: Vec
    turn: float

    def contours(self) -> list[Contour]:
        return [c.rotated(self.turn).translated(self.center.x, self.center.y) for c in self.base]

    def radii(self) -> tuple[float, float]:
        return Gear.radii(self)  # type: ignore[arg-type]


def ink_masks(tools: DevTools, frame: Frame, scene: Scene, gears: list[Gear]) -> dict[str, np.ndarray]:
    """Where each part is, in pixels: where its still alone has ink, less 3 px round every other
    part's ink (where parts cross, neither is checked)."""
    alone = {}
    for g in gears:
        svg = to_svg(Drawing(tuple(g.contours())), SvgOptions(stroke_width_mm=scene.stroke_mm))
        alone[g.name] = ink(render(tools, frame, svg)) > 0.2
    grown = {}
    for name, m in alone.items():
        out = m.copy()
        for dy in range(-3, 4):
            for dx in range(-3, 4):
                out |= np.roll(np.roll(m, dy, axis=0), dx, axis=1)
        grown[name] = out
    return {
        name: m & ~np.logical_or.reduce([grown[o] for o in alone if o != name]) for name, m in alone.items()
    }


def drive_scene(name: str, pins: int, instants: tuple[float, ...]) -> Scene:
    """The input (the eccentric) driven CCW at rpm with the ring held: the disc's centre goes
    round on a circle of E, the disc turns back by θ/(N−1) and the output plate with it."""
    rpm = 6.0
    e = 1.5
    spec = DriveSpec(DiscSpec(pins, 5.0, 60.0, e))
    lobes = pins - 1
    disc, ring, out = disc_part(spec), ring_part(spec), output_part(spec)

    def expected(t: float) -> Angles:
        theta = 2 * math.pi * rpm / 60 * t
        return {"input": theta, "disc": -theta / lobes, "output": -theta / lobes, "ring": 0.0}

    def pose(a: Angles) -> list[Gear]:
        return [  # type: ignore[list-item]
            Piece("ring", ring.contours, Vec(0.0, 0.0), a["ring"]),
            Piece("output", out.contours, Vec(0.0, 0.0), a["output"]),
            Piece("disc", disc.contours, polar(e, a["input"]), a["disc"]),
        ]

    wrong: dict[str, Callable[[Angles], Angles]] = {
        "disc-not-turning-back": lambda a: {**a, "disc": 0.0},
        "disc-turns-with-the-input": lambda a: {**a, "disc": a["input"]},
        "disc-turns-forwards": lambda a: {**a, "disc": -a["disc"]},
        "disc-at-1/N": lambda a: {
            **a,
            "disc": a["disc"] * lobes / pins,
            "output": a["output"] * lobes / pins,
        },
        "output-held": lambda a: {**a, "output": 0.0},
        "output-forwards": lambda a: {**a, "output": -a["output"]},
        "output-at-input-speed": lambda a: {**a, "output": a["input"]},
        "input-the-wrong-way": lambda a: {**a, "input": -a["input"]},
        "input-10deg-ahead": lambda a: {**a, "input": a["input"] + deg(10)},
        "ring-turns-with-output": lambda a: {**a, "ring": a["output"]},
        "standing-still": lambda a: {k: 0.0 for k in a},
    }
    return Scene(
        name=name,
        args=(
            "cycloidal-drive",
            "--pins",
            str(pins),
            "--pin-diameter",
            "5",
            "--pin-circle",
            "60",
            "--eccentricity",
            "1.5",
        ),
        rpm=rpm,
        px_per_mm=4.0,
        stroke_mm=0.5,
        instants=instants,
        expected=expected,
        wrong=wrong,
        symmetry={
            "input": 2 * math.pi,
            "disc": 2 * math.pi / math.gcd(lobes, spec.output_holes),
            "output": 2 * math.pi / spec.output_holes,
            "ring": 2 * math.pi / math.gcd(pins, spec.mounting_holes),
        },
        pose=pose,
        masks=ink_masks,
        # Arcs turned by Chromium's transforms render about 0.015 away from the same arcs drawn
        # turned (as the ring pair's do, 0.017); here 0.014 to 0.015, every part in place, and
        # stills ±0.01 s away 0.028 and more.  An input only 3° ahead was 0.041 away, too near
        # to tell apart reliably (CI under load once judged the right frame closer to it): the
        # phase check takes 10° ahead, and the wrong ones must be 2.5 times further, not 10.
        wrong_factor=2.5,
    )


DRIVE = drive_scene("cycloidal-11-pins", 11, instants=(3.3, 7.7))


def test_drive_preview_turns_the_disc_back_and_the_output_with_it(browser: Browser) -> None:
    check_scene(browser, DRIVE)
