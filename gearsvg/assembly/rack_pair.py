"""A pinion laid out in mesh with a rack: the pair's spec, its parts, and its mesh report.

The pinion's centre sits above the rack's pitch line by its pitch radius plus the shift and the
rack's offset for backlash; turning the pinion by t moves the rack by r·t.
"""

from __future__ import annotations

import math

from gearsvg.assembly.involute_mesh import (
    BACKLASH_METHODS,
    DEFAULT_BACKLASH_PER_MODULE,
)
from gearsvg.assembly.meshing import OVERLAP_TOLERANCE_PER_MODULE, OutlineIndex, deepest, outline_points
from gearsvg.assembly.placed import Placed, placed_part
from gearsvg.errors import GeometryError, Notice, Opt
from gearsvg.geometry import ORIGIN, Part, Vec
from gearsvg.numfmt import Hold, fmt_mm
from gearsvg.parts.checks import gear_holds, gear_warnings
from gearsvg.parts.gear import judged_as_drawn_by_default, toothed_contour
from gearsvg.parts.rack import ISO53, RackSpec, rack_contour, rack_holds, rack_part, rack_profile
from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.involute_tooth import root_form, tooth_period
from gearsvg.profiles.system import contact_ratio_warning
from gearsvg.records import NamedTuple, frozen


@frozen
class RackPairSpec:
    """A pinion above a rack, in mesh: the rack's pitch line ``line_mm`` below the pinion's axle.

    With the rack unshifted and the pinion shifted x·m, the line is r + x·m away for no
    backlash; the rack's flanks are straight, so moving it ΔC further opens exactly
    jt = 2·ΔC·tan φ.  Thinning instead takes jt/2 off the pinion's and the rack's teeth.
    """

    pinion: GearSpec
    rack: RackSpec
    backlash_mm: float
    backlash_by: str
    line_mm: float

    @property
    def pitch_radius_mm(self) -> float:
        return self.pinion.pitch_radius_mm


#: The rack's advice in :func:`make_rack_pair`'s words: its teeth are ``mate``; it has the
#: standard fillet and no shift.
RACK_WORDS: dict[str, str | None] = {"teeth": "mate", "fillet": None, "shift": None}


def make_rack_pair(
    pinion: GearSpec,
    rack_teeth: int,
    backlash_mm: float | None = None,
    backlash_by: str = "center",
    height_mm: float | None = None,
) -> RackPairSpec:
    """A pinion and a rack of ``rack_teeth`` teeth, in mesh with backlash jt (default 0.04·m)."""
    if pinion.internal:
        raise ValueError("a rack meshes with an external pinion, not a ring")
    if backlash_by not in BACKLASH_METHODS:
        raise ValueError(f"backlash-by {backlash_by!r} is not one of {', '.join(BACKLASH_METHODS)}")
    m = pinion.module_mm
    jt = DEFAULT_BACKLASH_PER_MODULE * m if backlash_mm is None else backlash_mm
    thin = jt if backlash_by == "teeth" else 0.0
    pin = pinion.with_tooth(backlash_mm=thin)
    try:
        tooth_period(pin.involute)
    except GeometryError as e:
        raise e.about("pinion") from None
    try:
        rack = RackSpec(m, rack_teeth, pinion.involute.pressure_angle_deg, 0.0, thin, height_mm)
        rack_profile(rack)
    except GeometryError as e:
        raise e.about("rack", RACK_WORDS) from None
    gap = 0.0 if backlash_by == "teeth" else jt / (2.0 * math.tan(pinion.involute.pressure_angle))
    return RackPairSpec(pin, rack, jt, backlash_by, pin.pitch_radius_mm + pin.involute.shift * m + gap)


def rack_pair_holds(pair: RackPairSpec) -> list[Hold]:
    """What a pinion-and-rack file must keep as written besides its gap: the pinion's curves
    and webs (gearsvg.parts.checks.gear_holds) and the rack's body (gearsvg.parts.rack.rack_holds)."""
    return [*gear_holds(pair.pinion, "pinion"), *rack_holds(pair.rack)]


def rack_offset_mm(pair: RackPairSpec) -> float:
    """Where the rack part starts along x: a space of the rack centred under the pinion."""
    return -(pair.rack.teeth // 2) * pair.rack.pitch_mm


def rack_pair_parts(pair: RackPairSpec, kerf_mm: float = 0.0, marks: bool = False) -> list[Part]:
    """The pinion (a tooth pointing down, at the origin) and the rack below it, in mesh."""
    pin = Placed("pinion", pair.pinion, ORIGIN, -math.pi / 2.0)
    gear = placed_part(pin, kerf_mm, marks)
    try:
        rack = rack_part(pair.rack, kerf_mm, marks).translated(rack_offset_mm(pair), -pair.line_mm)
    except GeometryError as e:
        raise e.about("rack", RACK_WORDS) from None
    return [gear, rack]


class RackReport(NamedTuple):
    """What ``info --rack`` prints and ``pair --rack`` warns about."""

    line_mm: float
    nominal_line_mm: float
    contact_ratio: float
    backlash_mm: float
    backlash_by: str
    warnings: tuple[Notice, ...]
    #: The deepest overlap of the pinion's drawn outline into the rack over a pitch (0: none).
    collision_mm: float = 0.0
    #: What makes them collide, where a warning says it (as in gearsvg.assembly.meshing.MeshReport).
    collision_cause: Notice | None = None
    #: The least clearance of the drawn pinion and rack through a pitch (0 or less: they touch).
    least_gap_mm: float = math.inf


def rack_report(pair: RackPairSpec) -> RackReport:
    """Contact ratio and warnings of a pinion and rack.

    The rack's tip reaches h = r − (line − ha·m) below the rolling line; along the line of
    action from the pitch point that is h/sin φ towards the pinion, and the pinion's tip
    √(ra² − rb²) − r·sin φ the other way: ε = (√(ra² − rb²) − r·sin φ + h/sin φ)/(π·m·cos φ),
    with contact cut short where the pinion's drawn involute starts (undercut).
    """
    p = pair.pinion
    a = p.involute.pressure_angle
    m, r, rb, ra = p.module_mm, p.pitch_radius_mm, p.involute.base_radius_mm, p.tip_radius_mm
    h = r - (pair.line_mm - ISO53[0] * m)
    fl = tooth_period(p.involute).flank
    form = fl.base_radius * fl.theta_lo  # where the pinion's drawn involute starts
    rack_tip = r * math.sin(a) - h / math.sin(a)  # the rack's tip, as a roll length on the pinion
    eps = (math.sqrt(ra * ra - rb * rb) - max(rack_tip, form)) / (math.pi * m * math.cos(a))
    if eps <= 0.0:
        raise GeometryError(
            f"the pinion and the rack do not mesh: with the rack's pitch line {fmt_mm(pair.line_mm)} mm "
            f"from the pinion's axle their teeth never meet on the line of action (contact ratio "
            f"{eps:.3f}); lower the backlash"
        )
    warn: list[Notice] = []
    low = contact_ratio_warning(eps)
    if low is not None:
        warn.append(low)
    warn += gear_warnings(p, "pinion")
    sweep = _rack_overlap(pair)
    collides = sweep > OVERLAP_TOLERANCE_PER_MODULE * m
    # Only shown when they collide (with no point within reach of the rack, it is −∞).
    clash = f"the drawn outlines collide by up to {fmt_mm(sweep)} mm as they turn" if collides else ""
    cause: Notice | None = None
    if rack_tip < form - 1e-9 * m and root_form(p.involute) != "generated":
        what = "below the base circle" if rack_tip < 0.0 else "below the usable involute"
        reach = f"the rack's tip reaches {fmt_mm(form - rack_tip)} mm {what} of the pinion"
        if collides:
            cause = Notice("tip-interference", f"tip interference: {reach}")
            warn.append(cause.plus(f", and {clash}"))
        else:
            warn.append(
                Notice("off-involute", f"contact off the involute: {reach}; the drawn outlines clear it")
            )
    elif collides:
        cause = Notice("collision", f"{clash}: the teeth interfere")
        warn.append(cause)
    return RackReport(
        pair.line_mm,
        r + p.involute.shift * m,
        eps,
        pair.backlash_mm,
        pair.backlash_by,
        tuple(warn),
        sweep if collides else 0.0,
        cause,
        -sweep,
    )


def rack_collision_refusal(rep: RackReport) -> Notice | None:
    """Why a pinion and rack are refused: the pinion's drawn outline cuts into the rack as it
    turns (the same rule as gearsvg.assembly.pair.collision_refusal); or None."""
    if rep.collision_mm <= 0.0:
        return None
    cause = f" ({rep.collision_cause})" if rep.collision_cause is not None else ""
    return Notice(
        "collision",
        f"the drawn pinion and rack collide: their outlines overlap by up to {fmt_mm(rep.collision_mm)} mm "
        f"as the pinion turns{cause}; give ",
        Opt("allow-collision"),
        " to draw them anyway",
    )


class _RackMaterial:
    """The rack's material, for gearsvg.assembly.meshing.deepest: its OutlineIndex, but a point
    no ray from the pinion's axle to the rack passes through (a tooth turned away from it) lies
    outside by at least its height above the rack's tip line ``top``."""

    def __init__(self, index: OutlineIndex, top: float) -> None:
        self.index, self.top = index, top

    def material_depth(self, p: Vec, internal: bool, floor: float) -> float:
        d = self.index.material_depth(p, internal, floor)
        return min(d, self.top - p.y) if math.isinf(d) else d

    def depth_bound(self, r: float, internal: bool) -> float:
        return self.index.depth_bound(r, internal)

    def window_bound(self, px: float, py: float, r: float, internal: bool, worst: float) -> float:
        return self.index.window_bound(px, py, r, internal, worst)


def _rack_overlap(pair: RackPairSpec, steps: int = 40) -> float:
    """Deepest overlap (mm) of the pinion's drawn outline and the rack's over one pitch, or
    (negative) minus their least gap: the Euclidean distance between the two outlines, along
    their normal, by the mesh check of every pair (gearsvg.assembly.meshing.deepest).

    The rack is indexed where it lies at rest, in the frame of the pinion's axle (which lies
    outside it, so a ray from a point away from the axle tells inside from outside, as for a
    gear); the pinion turns by t from its place (a tooth down) and the rack slides by r·t.
    """
    p = pair.pinion
    r, line = p.pitch_radius_mm, pair.line_mm
    rack = rack_contour(pair.rack).translated(rack_offset_mm(pair), -line)
    pin = toothed_contour(judged_as_drawn_by_default(p))
    top = pair.rack.tip_y_mm - line
    rack_index = _RackMaterial(OutlineIndex(rack), top)
    pin_index = OutlineIndex(pin)
    pitch = 2.0 * math.pi / p.teeth
    # Only what can come within reach over a pitch: the pinion beyond the rack's tip line, the
    # rack within the pinion's tip circle, widened by the rack's travel.
    reach = line - pair.rack.tip_y_mm
    pin_points = [q for q in outline_points(pin) if math.hypot(q.x, q.y) >= reach - 1e-9]
    near = p.tip_radius_mm + r * pitch
    rack_points = [q for q in outline_points(rack) if math.hypot(q.x, q.y) <= near]
    worst = -math.inf
    for k in range(steps):
        t = pitch * k / steps
        a, slide = t - math.pi / 2.0, Vec(r * t, 0.0)
        c, sn = math.cos(a), math.sin(a)
        # A pinion point, turned to its place and into the rack's frame at rest; one that lies
        # higher above the rack's tip line than the gap found so far cannot be nearer.
        below = [q for q in pin_points if top - (q.x * sn + q.y * c) > worst]
        worst = deepest(below, (c, sn, ORIGIN, slide, 1.0, 0.0), rack_index, False, worst)
        # A rack point, slid to its place and into the pinion's own frame.
        worst = deepest(rack_points, (1.0, 0.0, slide, ORIGIN, c, -sn), pin_index, False, worst)
    return worst
