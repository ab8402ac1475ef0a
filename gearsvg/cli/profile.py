"""``--profile``: which tooth system a command draws, the checks that go with it, and its spec.

The involute is the default and keeps every option; a cycloidal or lantern gear is designed
for its mate (``--mate``) and takes none of the involute's tooth options.  The tooth system's
spec is made by gearsvg.profiles.registry.make_system, its drawing by the code every gear uses.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import click

from gearsvg.cli.jobs import library

if TYPE_CHECKING:
    from gearsvg.parts.spec import GearSpec

#: The involute's own options, their defaults, and their flags: none applies to another system.
INVOLUTE_ONLY: dict[str, tuple[Any, str]] = {
    "pressure_angle_deg": (20.0, "--pressure-angle"),
    "fit": ("minimax", "--fit"),
    "internal": (False, "--internal"),
    "outer_diameter_mm": (None, "--outer-diameter"),
    "addendum_coef": (None, "--addendum"),
    "dedendum_coef": (None, "--dedendum"),
    "fillet_coef": (None, "--fillet"),
    "shift": (0.0, "--shift"),
    "mate_shift": (0.0, "--mate-shift"),
    "root": ("auto", "--root"),
    "rack_tip_coef": (None, "--rack-tip-radius"),
    "center_distance_mm": (None, "--center-distance"),
    "rack": (False, "--rack"),
    "rack_height_mm": (None, "--rack-height"),
}

#: Options of the other systems, by keyword: their defaults, flags, and the systems they apply to.
SYSTEM_ONLY: dict[str, tuple[Any, str, tuple[str, ...]]] = {
    "role": (None, "--role", ("cycloidal", "lantern")),
    "addendum_form": (None, "--addendum-form", ("cycloidal",)),
    "pin_diameter_mm": (None, "--pin-diameter", ("lantern",)),
    "plates": ("1", "--plates", ("lantern",)),
}


def take_profile(kw: dict[str, Any]) -> str:
    """Pop ``--profile``; refuse the options that do not apply to it (popping them for others)."""
    profile: str = kw.pop("profile", "involute")
    for key, (default, flag, systems) in SYSTEM_ONLY.items():
        if profile not in systems and key in kw and kw.pop(key) != default:
            raise click.UsageError(f"{flag} applies to --profile {' or '.join(systems)}")
    if profile == "involute":
        return profile
    for key, (default, flag) in INVOLUTE_ONLY.items():
        if key in kw and kw.pop(key) != default:
            raise click.UsageError(f"{flag} applies to involute gears, not to --profile {profile}")
    return profile


def need_mate(profile: str, mate: int | None) -> int:
    if mate is None:
        raise click.UsageError(
            f"--profile {profile} needs --mate: a {profile} gear is designed for its mate's teeth"
        )
    return mate


def build_system_gear(profile: str, mate: int, kw: dict[str, Any]) -> GearSpec:
    """The gear of a cycloidal or lantern pair that ``gear`` draws (its body from ``kw``)."""
    from gearsvg.parts.spec import GearSpec
    from gearsvg.profiles.registry import make_system

    backlash = kw.pop("backlash_mm", None) or None  # 0: the standard's
    system = library(
        lambda: make_system(
            profile,
            kw.pop("module_mm"),
            kw.pop("teeth"),
            mate,
            kw.pop("role", None),
            backlash,
            kw.pop("pin_diameter_mm", None),
            kw.pop("tolerance_mm"),
            kw.pop("curves"),
            addendum_form=kw.pop("addendum_form", None),
        ),
        usage=True,
    )
    kw.pop("plates", None)
    spec: GearSpec = library(lambda: GearSpec.of(system, **kw), usage=True)
    return spec


def build_spec(**kw: Any) -> GearSpec:
    """A GearSpec from CLI values; contradictions are usage errors, the rest geometry errors."""
    from gearsvg.parts.spec import GearSpec
    from gearsvg.profiles.rackcut import auto_shift

    profile = take_profile(kw)  # refuses the other systems' options
    if profile != "involute":
        raise click.UsageError(
            f"--profile {profile} is drawn by `gear` and `pair`; this command reports involutes"
        )
    if kw.get("shift") == "auto":
        kw["shift"] = auto_shift(
            kw["teeth"],
            kw["pressure_angle_deg"],
            bool(kw.get("internal")),
            kw.get("addendum_coef"),
            kw.get("dedendum_coef"),
            kw.get("rack_tip_coef"),
        )
    spec: GearSpec = library(lambda: GearSpec(**kw), usage=True)
    return spec
