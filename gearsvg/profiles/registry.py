"""The tooth systems, and the one dispatch from a tooth system's spec to its period.

Every profile module turns its own frozen spec into one period of outline (segments and
pitch angle, as gearsvg.profiles.period describes).  Parts, assemblies and reports ask this
module for it, never a profile module by name, so that a new tooth system is one module here
and one line below.  The modules are imported when first used: a run that draws involutes
does not load the cycloid's.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any, Protocol

if TYPE_CHECKING:
    from gearsvg.geometry import Contour, Segment

__all__ = ["PROFILES", "ToothSystem", "period_of", "pieces_of", "profile_holes", "profile_of", "warnings_of"]

#: The tooth systems a command's ``--profile`` chooses from; the first is the default.
PROFILES = ("involute", "cycloidal", "lantern")


class ToothSystem(Protocol):
    """What every tooth system's spec gives: its size and how its curves are drawn."""

    @property
    def module_mm(self) -> float: ...
    @property
    def teeth(self) -> int: ...
    @property
    def curves(self) -> str: ...
    @property
    def tolerance_mm(self) -> float | None: ...
    @property
    def pitch_radius_mm(self) -> float: ...
    @property
    def pitch_diameter_mm(self) -> float: ...
    @property
    def tip_radius_mm(self) -> float: ...
    @property
    def tip_diameter_mm(self) -> float: ...
    @property
    def root_radius_mm(self) -> float: ...
    @property
    def root_diameter_mm(self) -> float: ...
    @property
    def circular_pitch_mm(self) -> float: ...


class PeriodLike(Protocol):
    @property
    def segments(self) -> tuple[Segment, ...]: ...
    @property
    def pitch_angle(self) -> float: ...


#: Spec class name → (profile, module, period function, holes function or "", warnings or "").
SYSTEMS: dict[str, tuple[str, str, str, str, str]] = {
    "InvoluteSpec": ("involute", "gearsvg.profiles.tooth", "tooth_period", "", ""),
    "CycloidalSpec": ("cycloidal", "gearsvg.profiles.cycloid", "cycloid_period", "", "cycloid_warnings"),
    "LanternSpec": ("lantern", "gearsvg.profiles.lantern", "lantern_wheel_period", "", "lantern_warnings"),
    "LanternDisc": ("lantern", "gearsvg.profiles.lantern", "lantern_disc_period", "lantern_disc_holes", ""),
}


def _entry(system: object) -> tuple[str, str, str, str, str]:
    try:
        return SYSTEMS[type(system).__name__]
    except KeyError:
        raise TypeError(f"{type(system).__name__} is not a tooth system") from None


def _function(module: str, name: str) -> Any:
    return getattr(importlib.import_module(module), name)


def profile_of(system: object) -> str:
    """The tooth system's name, one of :data:`PROFILES`."""
    return _entry(system)[0]


def period_of(system: ToothSystem, offset_mm: float = 0.0) -> PeriodLike:
    """One period of the toothed outline, ``offset_mm`` (half the kerf) into the waste."""
    _, module, period, _, _ = _entry(system)
    result: PeriodLike = _function(module, period)(system, offset_mm)
    return result


def pieces_of(system: ToothSystem, offset_mm: float = 0.0) -> tuple[Any, ...]:
    """The exact curves of one period (gearsvg.profiles.period.CurvePiece); the involute's
    flanks are measured by gearsvg.parts.accuracy itself, so none for it."""
    period = period_of(system, offset_mm)
    return tuple(getattr(period, "pieces", ()))


def profile_holes(system: ToothSystem, offset_mm: float = 0.0) -> tuple[Contour, ...]:
    """Holes the tooth system itself needs (a lantern's pin holes), CW, offset into the waste."""
    _, module, _, holes, _ = _entry(system)
    if not holes:
        return ()
    result: tuple[Contour, ...] = _function(module, holes)(system, offset_mm)
    return result


def warnings_of(system: ToothSystem) -> tuple[str, ...]:
    """What the tooth system's own rules say about this gear (the involute's are in parts)."""
    _, module, _, _, warnings = _entry(system)
    if not warnings:
        return ()
    result: tuple[str, ...] = _function(module, warnings)(system)
    return result


def make_system(
    profile: str,
    module_mm: float,
    teeth: int,
    mate_teeth: int,
    role: str | None = None,
    backlash_mm: float | None = None,
    pin_diameter_mm: float | None = None,
    tolerance_mm: float | None = None,
    curves: str = "cubic",
    addendum_form: str | None = None,
) -> ToothSystem:
    """One gear of a cycloidal or lantern pair, designed for its mate of ``mate_teeth``.

    ``role`` None: the gear with fewer teeth than its mate is the pinion (a lantern's pinion
    is its disc of ``teeth`` pins), else the wheel.  ``addendum_form`` is a cycloidal wheel's
    ("exact" or "ogive"; None: "exact"); a pinion's addendum is its BS 978-2 profile's.
    """
    if role is None:
        role = "pinion" if teeth < mate_teeth else "wheel"
    if profile == "cycloidal":
        from gearsvg.profiles.cycloid import CycloidalSpec

        if pin_diameter_mm is not None:
            raise ValueError("pin-diameter applies to lantern gears")
        if addendum_form is not None and role != "wheel":
            raise ValueError(
                f"addendum-form applies to a cycloidal wheel: the {teeth}-leaf pinion's addendum is "
                "its BS 978-2 profile's (A round, B or C ogival)"
            )
        return CycloidalSpec(
            module_mm, teeth, mate_teeth, role, addendum_form, None, backlash_mm, tolerance_mm, curves
        )
    if addendum_form is not None:
        raise ValueError("addendum-form applies to cycloidal gears")
    if profile == "lantern":
        from gearsvg.profiles.lantern import LanternDisc, LanternSpec

        if role == "wheel":
            return LanternSpec(
                module_mm, teeth, mate_teeth, pin_diameter_mm, None, None, tolerance_mm, curves, backlash_mm
            )
        wheel = LanternSpec(
            module_mm, mate_teeth, teeth, pin_diameter_mm, None, None, tolerance_mm, curves, backlash_mm
        )
        return LanternDisc(wheel)
    raise ValueError(f"profile {profile!r} is not one of {', '.join(PROFILES[1:])}")
