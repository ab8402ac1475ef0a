"""``--profile``: which tooth system a command draws, the checks that go with it, and its spec.

The tooth systems are gearsvg.profiles.registry's: their names, their own options and which of
the involute's tooth options they take.  The involute keeps every option; a system designed
for its mate (``--mate``) takes none of the involute's.  A gear's spec is made by its system's
``spec``, its drawing by the code every gear uses.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import click

from gearsvg.cli.jobs import library

if TYPE_CHECKING:
    from gearsvg.parts.hub import HubSpec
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


def involute_options(
    *,
    pressure_angle_deg: float,
    fit: str,
    internal: bool,
    outer_diameter_mm: float | None,
    addendum_coef: float | None,
    dedendum_coef: float | None,
    fillet_coef: float | None,
    shift: float | str,
    root: str,
    rack_tip_coef: float | None,
) -> dict[str, Any]:
    """One gear's involute tooth options, as ``gear``, ``info`` and ``accuracy`` take them, by
    their keywords (:data:`INVOLUTE_ONLY`): what :func:`take_profile` checks and
    :func:`build_gear` draws."""
    return {
        "pressure_angle_deg": pressure_angle_deg,
        "fit": fit,
        "internal": internal,
        "outer_diameter_mm": outer_diameter_mm,
        "addendum_coef": addendum_coef,
        "dedendum_coef": dedendum_coef,
        "fillet_coef": fillet_coef,
        "shift": shift,
        "root": root,
        "rack_tip_coef": rack_tip_coef,
    }


def system_named(profile: str) -> ToothSystem:
    """The tooth system ``--profile`` names (gearsvg.profiles.registry.get)."""
    from gearsvg.profiles.registry import get

    try:
        return get(profile)
    except ValueError as e:
        raise click.BadParameter(str(e), param_hint="'--profile'") from None


def take_profile(profile: str, own: Mapping[str, Any], tooth: Mapping[str, Any]) -> ToothSystem:
    """The tooth system ``--profile`` names; refuse the options given that do not apply to it:
    the other systems' own (``own``: the systems' options the command takes, by keyword) and
    the involute's tooth options it does not take (``tooth``: those the command takes)."""
    from gearsvg.profiles.registry import declared_options

    system = system_named(profile)
    mine = {d.keyword for d in system.options}
    for decl, systems in declared_options().values():
        key = decl.keyword
        if key not in mine and key in own and own[key] != decl.default:
            raise click.UsageError(f"--{decl.name} applies to --profile {' or '.join(systems)}")
    for key, (default, flag) in INVOLUTE_ONLY.items():
        if key not in system.shared and key in tooth and tooth[key] != default:
            raise click.UsageError(f"{flag} applies to involute gears, not to --profile {system.name}")
    return system


def need_mate(system: ToothSystem, mate: int | None) -> int:
    if mate is None:
        raise click.UsageError(
            f"--profile {system.name} needs --mate: a {system.name} gear is designed for its mate's teeth"
        )
    return mate


def own_options(system: ToothSystem, own: Mapping[str, Any], tooth: Mapping[str, Any]) -> dict[str, Any]:
    """The keywords its spec takes besides the size: its own options (from ``own``), and the
    involute's tooth options it takes (from ``tooth``; not the body's, such as a ring's outer
    diameter); None (not given) is left out."""
    from gearsvg.parts.spec import BODY_FIELDS

    taken = {d.keyword: own[d.keyword] for d in system.options if d.spec and d.keyword in own}
    shared = [k for k in INVOLUTE_ONLY if k in system.shared and k not in BODY_FIELDS]
    taken.update({k: tooth[k] for k in shared if k in tooth})
    return {k: v for k, v in taken.items() if v is not None}


def build_gear(
    system: ToothSystem,
    mate: int | None,
    *,
    module_mm: float,
    teeth: int,
    backlash_mm: float | None,
    tolerance_mm: float | None,
    curves: str,
    own: Mapping[str, Any],
    tooth: Mapping[str, Any],
    bore_mm: float | None,
    hub: HubSpec | None = None,
) -> GearSpec:
    """The gear of ``system`` that a command draws, designed for a mate of ``mate`` teeth where
    the system needs one: its teeth from the system's spec (a backlash of 0: the standard's),
    its body from the bore, the hub and, where the system takes it, a ring's outer diameter.
    A shift of ``auto`` is the least shift without undercut (gearsvg.profiles.rackcut.auto_shift)."""
    from gearsvg.parts.spec import GearSpec

    if tooth.get("shift") == "auto":
        from gearsvg.profiles.rackcut import auto_shift

        least = auto_shift(
            teeth,
            tooth["pressure_angle_deg"],
            bool(tooth.get("internal")),
            tooth.get("addendum_coef"),
            tooth.get("dedendum_coef"),
            tooth.get("rack_tip_coef"),
        )
        tooth = {**tooth, "shift": least}
    options = own_options(system, own, tooth)
    spec_of_teeth = library(
        lambda: system.spec(
            module_mm=module_mm,
            teeth=teeth,
            mate_teeth=mate,
            backlash_mm=backlash_mm or None,
            tolerance_mm=tolerance_mm,
            curves=curves,
            **options,
        ),
        usage=True,
    )
    body: dict[str, Any] = {"bore_mm": bore_mm}
    if "outer_diameter_mm" in system.shared and "outer_diameter_mm" in tooth:
        body["outer_diameter_mm"] = tooth["outer_diameter_mm"]
    if hub is not None:
        body["hub"] = hub
    spec: GearSpec = library(lambda: GearSpec.of(spec_of_teeth, **body), usage=True)
    return spec


def build_spec(
    *,
    profile: str,
    own: Mapping[str, Any],
    tooth: Mapping[str, Any],
    module_mm: float,
    teeth: int,
    backlash_mm: float | None = None,
    tolerance_mm: float | None = None,
    curves: str = "cubic",
    bore_mm: float | None = None,
) -> GearSpec:
    """An involute GearSpec from CLI values (another stand-alone system's where --profile names
    one); contradictions are usage errors, the rest geometry errors."""
    system = take_profile(profile, own, tooth)  # refuses the other systems' options
    if system.needs_mate:
        raise click.UsageError(
            f"--profile {system.name} is drawn by `gear` and `pair`; this command reports involutes"
        )
    return build_gear(
        system,
        None,
        module_mm=module_mm,
        teeth=teeth,
        backlash_mm=backlash_mm,
        tolerance_mm=tolerance_mm,
        curves=curves,
        own=own,
        tooth=tooth,
        bore_mm=bore_mm,
    )


def mate_systems() -> str:
    """The built-in systems designed for their mate, as messages name them: "cycloidal or lantern"."""
    from gearsvg.profiles.registry import PROFILES, get

    return " or ".join(n for n in PROFILES if get(n).needs_mate)


def the_involute(system: ToothSystem) -> bool:
    """Whether ``system`` is the involute, whose pairs, racks and reports are its own."""
    from gearsvg.profiles.registry import PROFILES, get

    return system is get(PROFILES[0])
