"""Warnings about one gear, one function per concern, shared by every command.

Each returns the lines to print (empty when all is well), with the numbers that decide it:

- :func:`tip_land_warning`: pointed teeth, tip land under POINTED_TIP_LAND·m;
- :func:`undercut_warning`: shift below the least x at which the rack cuts no undercut,
  x_min = max(ha, h_aP − ρ(1 − sin φ)) − z·sin²φ/2 (negative for large z);
- :func:`form_warning`: the involute starts above the pitch circle, so contact never reaches it;
- :func:`ring_tip_warning`: a ring's tips inside its base circle, where no involute exists;
- :func:`web_warnings`: material thinner than MIN_WEB_PER_MODULE·m between two cuts (the one web
  rule, gearsvg.parts.webs; under LEAST_WEB_MM gearsvg.parts.gear.gear_part refuses the gear).

:func:`gear_warnings` is all of them for one gear (for a cycloidal or lantern gear, its tooth
system's own and the webs); `pair`, `planetary`, `rack`, `gear`,
`info` and `batch` print what it returns.
"""

from __future__ import annotations

import math

from gearsvg.errors import Notice
from gearsvg.numfmt import fmt_mm
from gearsvg.parts.spec import GearSpec
from gearsvg.parts.webs import SAFE_WEB_PER_MODULE, gear_web_rule
from gearsvg.profiles.involute_spec import is_involute
from gearsvg.profiles.involute_tooth import root_form, tip_land_mm, tooth_period
from gearsvg.profiles.rackcut import least_undercut_free_shift
from gearsvg.profiles.registry import warnings_of

__all__ = [
    "MIN_WEB_PER_MODULE",
    "POINTED_TIP_LAND",
    "form_warning",
    "gear_warnings",
    "ring_tip_warning",
    "tip_land_warning",
    "undercut_warning",
    "web_warnings",
]

#: Teeth whose tip land is under this × m count as pointed: the tip then burns away or
#: chips on a laser-cut gear, and the usual design minimum (0.25·m) is about there.
POINTED_TIP_LAND = 0.2

#: Material between two cuts thinner than this × m is warned about (the one web rule's safe
#: web, gearsvg.parts.webs.SAFE_WEB_PER_MODULE, which gives the reason).
MIN_WEB_PER_MODULE = SAFE_WEB_PER_MODULE

#: How far (× m) a shift may fall short of the least undercut-free one before the undercut
#: warning speaks: a shortfall of 0.01 cuts a few micrometres per mm of module off the flank's
#: foot, well inside a laser's kerf (a standard 17-tooth gear at 20° falls 0.0057 short).
SHIFT_SLACK = 0.01


def tip_land_warning(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Pointed teeth: the tip land, 2·ra·(β_b − inv α_a), under POINTED_TIP_LAND·m."""
    land = tip_land_mm(spec.involute)
    least = POINTED_TIP_LAND * spec.module_mm
    if land >= least:
        return []
    return [
        Notice(
            "pointed-teeth",
            f"pointed teeth: the {name}'s tip land is {fmt_mm(land)} mm, under {POINTED_TIP_LAND}·m "
            f"= {fmt_mm(least)} mm",
        )
    ]


def undercut_warning(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Undercut: shift x below x_min = max(ha, h_aP − ρ(1 − sin φ)) − z·sin²φ/2.

    x_min is negative for large tooth counts, so a negative shift above it is not undercut.
    """
    if spec.internal:
        return []
    t = spec.involute
    x_min = least_undercut_free_shift(spec.teeth, t.pressure_angle, t.ha, t.hf, t.rack_tip)
    if t.shift >= x_min - SHIFT_SLACK:
        return []
    cut = "is drawn undercut, as the rack cuts it" if root_form(t) == "generated" else "has an arc root"
    return [
        Notice(
            "undercut",
            f"undercut: the {name} ({spec.teeth} teeth, shift {fmt_mm(t.shift)}) needs a shift of at least "
            f"{fmt_mm(x_min)} for a rack to cut it without undercut; it {cut}",
        )
    ]


def form_radius_mm(spec: GearSpec) -> float:
    """Where the drawn involute starts: Rb·√(1 + θ_lo²), θ_lo the flank's first roll angle."""
    fl = tooth_period(spec.involute).flank
    return fl.base_radius * math.sqrt(1.0 + fl.theta_lo**2)


def form_warning(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """The involute starts above the pitch circle: a mate's tip then never meets it there."""
    if spec.internal:
        return []
    form, pitch = form_radius_mm(spec), spec.pitch_radius_mm
    if form <= pitch:
        return []
    return [
        Notice(
            "form-above-pitch",
            f"the {name}'s involute starts on a {fmt_mm(2 * form)} mm circle, above its pitch circle "
            f"{fmt_mm(2 * pitch)} mm: a mate at the standard centre distance meets its flanks only "
            "above the pitch point",
        )
    ]


def ring_tip_warning(spec: GearSpec, name: str = "ring") -> list[Notice]:
    """A ring's tips inside its base circle: there the flanks are radial lines, not involutes."""
    if not spec.internal or spec.tip_radius_mm >= spec.involute.base_radius_mm:
        return []
    return [
        Notice(
            "ring-tips",
            f"the {name}'s tips ({fmt_mm(spec.tip_diameter_mm)} mm) lie inside its base circle "
            f"({fmt_mm(spec.involute.base_diameter_mm)} mm): the flanks there are radial, not involute",
        )
    ]


def web_warnings(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Webs under MIN_WEB_PER_MODULE·m: bore (keyway floor included) to root, holes to bore,
    holes to root, and hole to hole on the bolt circle (c·sin(π/n) − d); the one web rule's
    warnings (gearsvg.parts.webs.gear_web_rule, whose refusal gearsvg.parts.gear.gear_part raises)."""
    return list(gear_web_rule(spec.hub_holes, spec.tooth, name).warnings)


def gear_warnings(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Every warning about one gear, in a fixed order (a ring is named "ring" by default).

    A gear of another tooth system has its system's own warnings
    (gearsvg.profiles.registry.warnings_of) in place of the involute's, and the same webs.
    """
    if not is_involute(spec.tooth):
        return [Notice.of(w) for w in warnings_of(spec.tooth)] + web_warnings(spec, name)
    if spec.internal and name == "gear":
        name = "ring"
    return (
        tip_land_warning(spec, name)
        + undercut_warning(spec, name)
        + form_warning(spec, name)
        + ring_tip_warning(spec, name)
        + web_warnings(spec, name)
    )
