"""Warnings about one gear, shared by every command.

Each returns the lines to print (empty when all is well), with the numbers that decide it:

- the tooth system's own (gearsvg.profiles.registry.warnings_of; the involute's are
  gearsvg.profiles.involute_checks': pointed teeth, undercut, form above the pitch circle, a
  ring's tips inside its base circle);
- :func:`web_warnings`: material thinner than MIN_WEB_PER_MODULE·m between two cuts.

:func:`gear_warnings` is all of them for one gear; `pair`, `planetary`, `rack`, `gear`,
`info` and `batch` print what it returns.
"""

from __future__ import annotations

import math

from gearsvg.errors import Notice
from gearsvg.numfmt import fmt_mm
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.registry import warnings_of

__all__ = [
    "MIN_WEB_PER_MODULE",
    "gear_warnings",
    "web_warnings",
]

#: Material between two cuts thinner than this × m is warned about: a laser's heat and kerf
#: (0.1–0.3 mm) eat a web that thin, and it breaks under the load the teeth carry.
MIN_WEB_PER_MODULE = 0.5


def web_warnings(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Webs under MIN_WEB_PER_MODULE·m: bore (keyway floor included) to root, holes to bore,
    holes to root, and hole to hole on the bolt circle (c·sin(π/n) − d)."""
    hub = spec.hub_holes
    least = MIN_WEB_PER_MODULE * spec.module_mm
    rf = spec.root_radius_mm
    webs: list[tuple[str, float]] = []
    reach = hub.bore_reach_mm
    if reach > 0.0 and not spec.internal:
        what = "the keyway's floor" if hub.keyway is not None else "the bore"
        webs.append((f"between {what} and the root circle", rf - reach))
    if hub.holes and hub.hole_diameter_mm is not None and hub.hole_circle_mm is not None:
        rc, rh = hub.hole_circle_mm / 2.0, hub.hole_diameter_mm / 2.0
        if reach > 0.0:
            webs.append(("between the holes and the bore", rc - rh - reach))
        webs.append(("between the holes and the root circle", rf - rc - rh))
        if hub.holes > 1:
            webs.append(("between neighbouring holes", 2.0 * rc * math.sin(math.pi / hub.holes) - 2.0 * rh))
    return [
        Notice(
            "web",
            f"thin web: the {name} has {fmt_mm(w)} mm of material {where}, under {MIN_WEB_PER_MODULE}·m = "
            f"{fmt_mm(least)} mm",
        )
        for where, w in webs
        if w < least
    ]


def gear_warnings(spec: GearSpec, name: str = "gear") -> list[Notice]:
    """Every warning about one gear, in a fixed order (a ring is named "ring" by default): its
    tooth system's (gearsvg.profiles.registry.warnings_of, the gear called ``name``), then
    the webs."""
    if spec.internal and name == "gear":
        name = "ring"
    return [Notice.of(w) for w in warnings_of(spec.tooth, None, name)] + web_warnings(spec, name)
