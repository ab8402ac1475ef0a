"""The involute's own warnings about one gear's teeth, one function per concern (the
involute system's ``warnings``; gearsvg.parts.checks adds the body's):

- :func:`tip_land_warning`: pointed teeth, tip land under POINTED_TIP_LAND·m;
- :func:`undercut_warning`: shift below the least x at which the rack cuts no undercut,
  x_min = max(ha, h_aP − ρ(1 − sin φ)) − z·sin²φ/2 (negative for large z);
- :func:`form_warning`: the involute starts above the pitch circle, so contact never reaches it;
- :func:`ring_tip_warning`: a ring's tips inside its base circle, where no involute exists.
"""

from __future__ import annotations

import math

from gearsvg.errors import Notice
from gearsvg.numfmt import fmt_mm
from gearsvg.profiles.involute_spec import InvoluteSpec
from gearsvg.profiles.involute_tooth import root_form, tip_land_mm, tooth_period
from gearsvg.profiles.rackcut import least_undercut_free_shift

__all__ = [
    "POINTED_TIP_LAND",
    "SHIFT_SLACK",
    "form_warning",
    "ring_tip_warning",
    "tip_land_warning",
    "tooth_warnings",
    "undercut_warning",
]

#: Teeth whose tip land is under this × m count as pointed: the tip then burns away or
#: chips on a laser-cut gear, and the usual design minimum (0.25·m) is about there.
POINTED_TIP_LAND = 0.2

#: How far (× m) a shift may fall short of the least undercut-free one before the undercut
#: warning speaks: a shortfall of 0.01 cuts a few micrometres per mm of module off the flank's
#: foot, well inside a laser's kerf (a standard 17-tooth gear at 20° falls 0.0057 short).
SHIFT_SLACK = 0.01


def tip_land_warning(spec: InvoluteSpec, name: str = "gear") -> list[Notice]:
    """Pointed teeth: the tip land, 2·ra·(β_b − inv α_a), under POINTED_TIP_LAND·m."""
    land = tip_land_mm(spec)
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


def undercut_warning(spec: InvoluteSpec, name: str = "gear") -> list[Notice]:
    """Undercut: shift x below x_min = max(ha, h_aP − ρ(1 − sin φ)) − z·sin²φ/2.

    x_min is negative for large tooth counts, so a negative shift above it is not undercut.
    """
    if spec.internal:
        return []
    t = spec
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


def form_radius_mm(spec: InvoluteSpec) -> float:
    """Where the drawn involute starts: Rb·√(1 + θ_lo²), θ_lo the flank's first roll angle."""
    fl = tooth_period(spec).flank
    return fl.base_radius * math.sqrt(1.0 + fl.theta_lo**2)


def form_warning(spec: InvoluteSpec, name: str = "gear") -> list[Notice]:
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


def ring_tip_warning(spec: InvoluteSpec, name: str = "ring") -> list[Notice]:
    """A ring's tips inside its base circle: there the flanks are radial lines, not involutes."""
    if not spec.internal or spec.tip_radius_mm >= spec.base_radius_mm:
        return []
    return [
        Notice(
            "ring-tips",
            f"the {name}'s tips ({fmt_mm(spec.tip_diameter_mm)} mm) lie inside its base circle "
            f"({fmt_mm(spec.base_diameter_mm)} mm): the flanks there are radial, not involute",
        )
    ]


def tooth_warnings(spec: InvoluteSpec, name: str | None = None) -> list[Notice]:
    """Every warning about the teeth, in a fixed order, the gear called ``name`` (default
    "gear", or "ring" for a ring)."""
    name = name or ("ring" if spec.internal else "gear")
    return (
        tip_land_warning(spec, name)
        + undercut_warning(spec, name)
        + form_warning(spec, name)
        + ring_tip_warning(spec, name)
    )
