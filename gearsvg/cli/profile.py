"""``--profile``: which tooth system a command draws, the checks that go with it, and its spec.

The tooth systems are gearsvg.profiles.registry's: their names, their own options and which of
the involute's tooth options they take.  The involute keeps every option; a system designed
for its mate (``--mate``) takes none of the involute's.  A gear's spec is made by its system's
``spec``, its drawing by the code every gear uses.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import click

from gearsvg.cli.jobs import library

if TYPE_CHECKING:
    from gearsvg.parts.spec import GearSpec
    from gearsvg.profiles.system import ToothSystem

#: The involute's tooth options (gearsvg.profiles.system.TOOTH_OPTIONS), their defaults and
#: flags: a system that does not take one refuses it.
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


def system_named(profile: str) -> ToothSystem:
    """The tooth system ``--profile`` names (gearsvg.profiles.registry.get)."""
    from gearsvg.profiles.registry import get

    try:
        return get(profile)
    except ValueError as e:
        raise click.BadParameter(str(e), param_hint="'--profile'") from None


def take_profile(kw: dict[str, Any]) -> ToothSystem:
    """Pop ``--profile``; refuse the options that do not apply to its system (popping the
    other systems' own options)."""
    from gearsvg.profiles.registry import declared_options

    system = system_named(kw.pop("profile", "involute"))
    own = {d.keyword for d in system.options}
    for decl, systems in declared_options().values():
        key = decl.keyword
        if key not in own and key in kw and kw.pop(key) != decl.default:
            raise click.UsageError(f"--{decl.name} applies to --profile {' or '.join(systems)}")
    for key, (default, flag) in INVOLUTE_ONLY.items():
        if key not in system.shared and key in kw and kw.pop(key) != default:
            raise click.UsageError(f"{flag} applies to involute gears, not to --profile {system.name}")
    return system


def need_mate(system: ToothSystem, mate: int | None) -> int:
    if mate is None:
        raise click.UsageError(
            f"--profile {system.name} needs --mate: a {system.name} gear is designed for its mate's teeth"
        )
    return mate


def own_options(system: ToothSystem, kw: dict[str, Any]) -> dict[str, Any]:
    """Pop the options its spec takes from ``kw``: its own, and the involute's tooth options it
    takes (not the body's, such as a ring's outer diameter); None (not given) is left out."""
    from gearsvg.parts.spec import BODY_FIELDS

    shared = [k for k in INVOLUTE_ONLY if k in system.shared and k not in BODY_FIELDS]
    keys = [d.keyword for d in system.options if d.spec] + shared
    taken = {k: kw.pop(k) for k in keys if k in kw}
    return {k: v for k, v in taken.items() if v is not None}


def build_gear(system: ToothSystem, mate: int | None, kw: dict[str, Any]) -> GearSpec:
    """The gear of ``system`` that ``gear`` draws, designed for a mate of ``mate`` teeth where
    the system needs one: its teeth from the system's spec, its body from the rest of ``kw``."""
    from gearsvg.parts.spec import GearSpec

    backlash = kw.pop("backlash_mm", None) or None  # 0: the standard's
    module_mm, teeth = kw.pop("module_mm"), kw.pop("teeth")
    tolerance_mm, curves = kw.pop("tolerance_mm", None), kw.pop("curves", "cubic")
    own = own_options(system, kw)
    tooth = library(
        lambda: system.spec(
            module_mm=module_mm,
            teeth=teeth,
            mate_teeth=mate,
            backlash_mm=backlash,
            tolerance_mm=tolerance_mm,
            curves=curves,
            **own,
        ),
        usage=True,
    )
    for d in system.options:
        if not d.spec:
            kw.pop(d.keyword, None)
    spec: GearSpec = library(lambda: GearSpec.of(tooth, **kw), usage=True)
    return spec


def standalone_gear(system: ToothSystem, kw: dict[str, Any]) -> GearSpec:
    """A gear that stands alone (not designed for a mate), from CLI values; ``shift`` may be
    ``auto``: the least shift without undercut."""
    if kw.get("shift") == "auto":
        from gearsvg.profiles.rackcut import auto_shift

        kw["shift"] = auto_shift(
            kw["teeth"],
            kw["pressure_angle_deg"],
            bool(kw.get("internal")),
            kw.get("addendum_coef"),
            kw.get("dedendum_coef"),
            kw.get("rack_tip_coef"),
        )
    return build_gear(system, None, kw)


def build_spec(**kw: Any) -> GearSpec:
    """An involute GearSpec from CLI values (another stand-alone system's where --profile names
    one); contradictions are usage errors, the rest geometry errors."""
    system = take_profile(kw)  # refuses the other systems' options
    if system.needs_mate:
        raise click.UsageError(
            f"--profile {system.name} is drawn by `gear` and `pair`; this command reports involutes"
        )
    return standalone_gear(system, kw)


def mate_systems() -> str:
    """The built-in systems designed for their mate, as messages name them: "cycloidal or lantern"."""
    from gearsvg.profiles.registry import PROFILES, get

    return " or ".join(n for n in PROFILES if get(n).needs_mate)


def the_involute(system: ToothSystem) -> bool:
    """Whether ``system`` is the involute, whose pairs, racks and reports are its own."""
    from gearsvg.profiles.registry import PROFILES, get

    return system is get(PROFILES[0])
