"""Two gears in mesh: centre distance, working pressure angle, contact ratio, interference.

Circumferential backlash jt is measured on the reference pitch circle (the free turn of a
gear times its pitch radius).  For gears of pitch-circle thicknesses s1, s2 at centre
distance a' with working pressure angle α' (cos α' = a·cos α / a'), the involute geometry
gives exactly

    external:  jt = p − s1 − s2 + 2a·(inv α' − inv α)          a = m(z1 + z2)/2
    ring:      jt = e2 − s1 − 2a·(inv α' − inv α)              a = m(z2 − z1)/2

with e2 the ring's space width.  To first order a' − a = jt / (2 tan α), the article's ΔC.
So opening backlash by the centre distance moves an external pair apart and a pinion and
ring *together*: moving the pinion towards the ring's teeth closes the gap.  The article says
it increased the distance for its ring example too; the geometry (and the rotation test)
says otherwise.  ``backlash_by="teeth"`` keeps a' = a and thins each gear's teeth by jt/2.

Contact ratio, with ra the tip radii (for a ring, its inner tip, and never inside its base
circle) and p_b = π·m·cos α the base pitch:

    external:  ε = (√(ra1² − rb1²) + √(ra2² − rb2²) − a' sin α') / p_b
    ring:      ε = (√(ra1² − rb1²) − √(ra2² − rb2²) + a' sin α') / p_b
"""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import lru_cache
from typing import Any

from gearsvg.assembly.meshing import (
    OVERLAP_TOLERANCE_PER_MODULE,
    RADIUS_NOISE,
    MeshReport,
    OutlineIndex,
    PairSpec,
    deepest,
    outline_points,
)
from gearsvg.errors import Notice
from gearsvg.geometry import Contour, Segment, Vec
from gearsvg.geometry.hulls import bounding_disc
from gearsvg.limits import DEFAULT_BACKLASH_PER_MODULE
from gearsvg.numfmt import fmt_mm
from gearsvg.parts.checks import gear_warnings
from gearsvg.parts.spec import BODY_FIELDS, GearSpec
from gearsvg.profiles import involute_pair
from gearsvg.profiles.involute_pair import (
    BACKLASH_METHODS,
    contact_ratio,
    design_pair,
    inv_inverse,
    line_of_action,
)
from gearsvg.profiles.involute_tooth import root_form
from gearsvg.profiles.system import MIN_CONTACT_RATIO, Mesh, contact_ratio_warning
from gearsvg.records import replace

__all__ = [
    "BACKLASH_METHODS",
    "DEFAULT_BACKLASH_PER_MODULE",
    "MIN_CONTACT_RATIO",
    "inv_inverse",
    "make_pair",
    "mesh_report",
    "overlap_depth",
    "shifts_for_distance",
]

# The article's recommended backlash, as a fraction of the module (DEFAULT_BACKLASH_PER_MODULE),
# is in gearsvg.limits, with the other defaults, and imported above; the pair's design on the
# teeth alone (BACKLASH_METHODS, inv_inverse, the shifts) is gearsvg.profiles.involute_pair's.


def make_pair(
    pinion: GearSpec,
    mate_teeth: int,
    backlash_mm: float | None = None,
    backlash_by: str = "center",
    mate_options: dict[str, Any] | None = None,
    names: tuple[str, str] | None = None,
) -> PairSpec:
    """Set ``pinion`` in mesh with a mate of ``mate_teeth`` teeth, with backlash jt.

    The mate takes the pinion's module, pressure angle, fit and root form; ``mate_options``
    adds its own GearSpec fields (``internal=True`` for a ring, ``shift``, bore_mm,
    outer_diameter_mm, coefficients).  jt defaults to 0.04·m.  ``backlash_by="center"`` solves
    the exact involute relation of the module docstring for a', with the gears' own
    thicknesses (shifts included): inv α' = inv α + 2·tan α·(x1 + x2)/(z1 + z2) + jt/(2a) for
    an external pair.  ``"teeth"`` thins each gear by jt/2 and solves the same relation
    without the jt term.

    A gear whose teeth cannot be drawn fails here, its GeometryError naming it by ``names``
    (default "pinion" and "mate" or "ring").
    """
    opts = dict(mate_options or {})
    body = {k: opts.pop(k) for k in BODY_FIELDS if k in opts}
    mesh = design_pair(pinion.involute, mate_teeth, backlash_mm, backlash_by, opts, names)
    return pair_of(pinion, mesh, body)


def pair_of(pinion: GearSpec, mesh: Mesh, mate_body: dict[str, Any] | None = None) -> PairSpec:
    """The pair ``mesh`` designs (gearsvg.profiles.involute_pair), the pinion's body kept and
    the mate's ``mate_body`` (gearsvg.parts.spec.BODY_FIELDS)."""
    pin = GearSpec(
        tooth=mesh.driver, bore_mm=pinion.bore_mm, outer_diameter_mm=pinion.outer_diameter_mm, hub=pinion.hub
    )
    mate = GearSpec.of(mesh.driven, **(mate_body or {}))
    return PairSpec(
        pin, mate, mesh.backlash_mm, mesh.backlash_by, mesh.center_distance_mm, mesh.working_pressure_angle
    )


# ----------------------------------------------------------------------- outline sampling


def shifts_for_distance(
    pinion: GearSpec,
    mate_teeth: int,
    distance_mm: float,
    backlash_mm: float,
    backlash_by: str,
    internal: bool,
) -> tuple[float, float]:
    """(x1, x2) that mesh at ``distance_mm`` with backlash jt, the pinion's and the mate's
    (gearsvg.profiles.involute_pair.shifts_for_distance, on the pinion's teeth)."""
    return involute_pair.shifts_for_distance(
        pinion.involute, mate_teeth, distance_mm, backlash_mm, backlash_by, internal
    )


class _Mesh:
    """The drawn outlines of a pair, and the points of each that can reach the other.

    The relative position repeats after one pinion pitch (the mate then turns one of its
    pitches), so every check turns the pinion by at most ``turn`` and shifts it by at most
    ``shift``; points that cannot come within reach over that motion are dropped up front.
    """

    def __init__(self, pair: PairSpec, turn: float, shift: float) -> None:
        self.pair = pair
        a = pair.center_distance_mm
        pin_c = Vec(a, 0.0) if pair.internal else Vec(0.0, 0.0)
        mate_c = Vec(0.0, 0.0) if pair.internal else Vec(a, 0.0)
        self.pin_c, self.mate_c = pin_c, mate_c
        pin, mate = (_drawn(GearSpec(tooth=g.tooth)) for g in (pair.pinion, pair.mate))
        self.pin_contour, self.pin_profile = pin
        self.mate_contour, self.mate_profile = mate
        p1, p2 = pair.pinion, pair.mate
        lo2, hi2 = sorted((p2.tip_radius_mm, p2.root_radius_mm))
        mate_turn = turn * pair.ratio
        # The Vec arithmetic of (q + pin_c − mate_c).norm() and (q turned by c0, s0 + mate_c −
        # pin_c).norm(), written out on floats in the same order: the same bits.
        (pcx, pcy), (mcx, mcy) = pin_c, mate_c
        hypot = math.hypot
        reach = p1.tip_radius_mm
        c0, s0 = math.cos(_mate_turn(pair, 0.0)), math.sin(_mate_turn(pair, 0.0))

        # Whether the point (x, y) can come within reach over the motion or, given ρ, any point
        # of the disc of radius ρ about it: their distance from the other centre is that of
        # (x, y) ± ρ, their radius at most |(x, y)| + ρ (widened by float noise).  A segment
        # lies in its bounding disc: only segments whose disc can reach are probed.
        def pin_reaches(x: float, y: float, rho: float = 0.0) -> bool:
            d = hypot((x + pcx) - mcx, (y + pcy) - mcy)  # at turn 0, relative to the mate's centre
            slack = (hypot(x, y) + rho) * turn + shift
            if rho:
                slack += rho + RADIUS_NOISE * (1.0 + d)
            return lo2 - slack <= d <= hi2 + slack

        def mate_reaches(x: float, y: float, rho: float = 0.0) -> bool:
            d = hypot(((x * c0 - y * s0) + mcx) - pcx, ((x * s0 + y * c0) + mcy) - pcy)
            if rho:
                d -= rho + RADIUS_NOISE * (1.0 + d)
            return d <= reach + (hypot(x, y) + rho) * mate_turn + shift

        def probes(contour: Contour, reaches: Callable[..., bool]) -> list[Vec]:
            def keep(seg: Segment) -> bool:
                return reaches(*bounding_disc(seg))

            return [q for q in outline_points(contour, PROBES_PER_SEGMENT, keep) if reaches(*q)]

        self.pin_points = probes(self.pin_contour, pin_reaches)
        self.mate_points = probes(self.mate_contour, mate_reaches)


#: The points of each curve of an outline that the mesh check looks up (a line's start alone).
PROBES_PER_SEGMENT = 12


@lru_cache(maxsize=8)
def _drawn(gear: GearSpec) -> tuple[Contour, OutlineIndex]:
    """A gear's toothed outline drawn the default way (judged_as_drawn_by_default) and its
    :class:`OutlineIndex`: functions of its teeth alone (``gear`` has no body), whatever motion
    they are turned through (cached: a sweep's positions, and a planetary set's two pairs,
    share them)."""
    from gearsvg.parts.gear import judged_as_drawn_by_default, toothed_contour

    contour = toothed_contour(judged_as_drawn_by_default(gear))
    return contour, OutlineIndex(contour)


def _mate_turn(pair: PairSpec, pinion_turn: float) -> float:
    # External: the mate turns the other way; a ring the same way.  Both phased so that a
    # pinion tooth at angle 0 faces a mate space on the line of centres.
    if pair.internal:
        return pinion_turn * pair.ratio
    return math.pi - math.pi / pair.mate.teeth - pinion_turn * pair.ratio


def _overlap(mesh: _Mesh, t: float, extra: float = 0.0, shift: float = 0.0) -> float:
    """Deepest radial penetration (mm) of either outline into the other, at one position."""
    pair = mesh.pair
    u = _mate_turn(pair, t) + extra
    pin_c = mesh.pin_c + Vec(shift, 0.0)
    ct, st = math.cos(t), math.sin(t)
    cu, su = math.cos(-u), math.sin(-u)
    worst = deepest(
        mesh.pin_points, (ct, st, pin_c, mesh.mate_c, cu, su), mesh.mate_profile, pair.internal, -math.inf
    )
    cti, sti = math.cos(-t), math.sin(-t)
    cuf, suf = math.cos(u), math.sin(u)
    return deepest(mesh.mate_points, (cuf, suf, mesh.mate_c, pin_c, cti, sti), mesh.pin_profile, False, worst)


def overlap_depth(pair: PairSpec, pinion_turn: float, mate_extra: float = 0.0, shift: float = 0.0) -> float:
    """Deepest radial penetration (mm) of either drawn outline into the other, at one position.

    A ring pair has the ring at the origin and the pinion at (a', 0); an external pair has the
    pinion at the origin and the mate at (a', 0).  The pinion turns by ``pinion_turn``, the
    mate by the exact ratio plus ``mate_extra``; ``shift`` moves the pinion's centre along the
    line of centres.  Negative: the outlines are apart.
    """
    pitch = 2.0 * math.pi / pair.pinion.teeth
    mesh = _Mesh(pair, abs(pinion_turn) + pitch, abs(shift))
    return _overlap(mesh, pinion_turn, mate_extra, shift)


# ----------------------------------------------------------------------- the report


def mesh_report(
    pair: PairSpec, names: tuple[str, str] | None = None, sweep_steps_per_pitch: int = 40
) -> MeshReport:
    """Centre distance, working angle, contact ratio, backlash and warnings for a pair.

    ``names`` names the two gears in the warnings (default "pinion" and "mate" or "ring").
    """
    p1, p2 = pair.pinion, pair.mate
    a, aw = pair.center_distance_mm, pair.working_pressure_angle
    names = names or ("pinion", "ring" if pair.internal else "mate")
    pin, other = names
    # Along the line of action, as roll lengths u on the pinion (from its tangency point T1):
    # the pinion's tip at g1, the mate's tip and the ends of both drawn involutes.
    loa = line_of_action(pair.mesh)
    g1, mate_tip, f1, mate_form = loa.pinion_tip, loa.mate_tip, loa.pinion_form, loa.mate_form
    eps = contact_ratio(pair.mesh)
    warn: list[Notice] = []
    low = contact_ratio_warning(eps)
    if low is not None:
        warn.append(low)
    for name, g in zip(names, (p1, p2), strict=True):
        warn += gear_warnings(g, name)
    tol = OVERLAP_TOLERANCE_PER_MODULE * p1.module_mm
    at_rest, sweep, trim = _turned(_as_drawn_by_default(pair), sweep_steps_per_pitch)
    collides = sweep > tol
    # Only shown when they collide (with no point within reach of the other gear, it is −∞).
    clash = f"the drawn outlines collide by up to {fmt_mm(sweep)} mm as they turn" if collides else ""
    # A tip that reaches past where the other gear's drawn involute ends is interference only
    # if the outlines really meet; otherwise the contact there is merely off the involute.
    # A root the rack generated is its own clearance cut: no tip of the system reaches past it.
    reaches: list[str] = []
    generated = [root_form(g.involute) == "generated" for g in (p1, p2)]
    cause: Notice | None = None
    if pair.internal and mate_tip < 0.0:
        cause = Notice(
            "involute-interference",
            f"involute interference: the {other}'s tip reaches past the {pin}'s base circle "
            f"(by {fmt_mm(-mate_tip)} mm along the line of action)",
        )
        warn.append(cause)
    elif mate_tip < f1 and not generated[0]:
        what = "below the base circle" if mate_tip < 0.0 else "below the usable involute"
        reaches.append(f"the {other}'s tip reaches {fmt_mm(f1 - mate_tip)} mm {what} of the {pin}")
    if g1 > mate_form and not generated[1]:
        where = "into its root fillet" if pair.internal else "below its usable involute"
        reaches.append(f"the {pin}'s tip reaches {fmt_mm(g1 - mate_form)} mm {where} of the {other}")
    for r in reaches:
        if collides:
            tip = Notice("tip-interference", f"tip interference: {r}")
            cause = cause or tip
            warn.append(tip.plus(f", and {clash}"))
        else:
            warn.append(Notice("off-involute", f"contact off the involute: {r}; the drawn outlines clear it"))
    if collides and not reaches:
        kind = f"the {names[0]}'s and the {names[1]}'s tips" if pair.internal else "the teeth"
        warn.append(Notice("collision", f"{clash}: {kind} interfere"))
        cause = cause or warn[-1]
    if pair.internal and trim > tol:
        warn.append(
            Notice(
                "trimming-interference",
                f"trimming interference: the {names[0]} cannot be put in radially (outlines overlap by "
                f"{fmt_mm(trim)} mm); assemble it axially",
            )
        )
    return MeshReport(
        a,
        pair.nominal_center_distance_mm,
        math.degrees(aw),
        eps,
        pair.backlash_mm,
        pair.backlash_by,
        tuple(warn),
        at_rest if at_rest > tol else 0.0,
        sweep if collides else 0.0,
        cause if collides else None,
        -sweep,
    )


def _as_drawn_by_default(pair: PairSpec) -> PairSpec:
    """The pair with both gears drawn the default way (gearsvg.parts.gear.judged_as_drawn_by_default),
    and no bodies: all that the outlines turned by :func:`_turned` depend on."""
    from gearsvg.parts.gear import judged_as_drawn_by_default

    pin, mate = (GearSpec(tooth=judged_as_drawn_by_default(g).tooth) for g in (pair.pinion, pair.mate))
    return replace(pair, pinion=pin, mate=mate, names=("pinion", "mate"))


@lru_cache(maxsize=16)
def _turned(pair: PairSpec, steps_per_pitch: int) -> tuple[float, float, float]:
    """(at rest, through a pitch, pushed in radially) the deepest overlap of the pair's drawn
    outlines (:func:`_overlap`; negative: the least gap), the last for a ring pair only (else
    −∞).

    One pinion pitch covers every relative position (each tooth takes the next one's place),
    at ``steps_per_pitch`` positions.  Radial assembly: the pinion pushed in along the line of
    centres, unturned, from where its tips clear the ring's tips, at 61 depths.  A function of
    the drawn outlines alone, so the SVG's and the DXF's of one pair are the same (cached: a
    command or a batch that draws a pair twice measures it once).
    """
    p1, p2 = pair.pinion, pair.mate
    pitch = 2.0 * math.pi / p1.teeth
    mesh = _Mesh(pair, pitch, 0.0)
    at_rest = _overlap(mesh, 0.0)
    n = steps_per_pitch
    # The sweep's first position (k = 0) is the one at rest.
    sweep = max([at_rest, *(_overlap(mesh, pitch * k / n) for k in range(1, n))])
    trim = -math.inf
    if pair.internal:
        depth = p1.tip_radius_mm - (p2.tip_radius_mm - pair.center_distance_mm) + p1.module_mm
        trimming = _Mesh(pair, 0.0, depth)
        trim = max(_overlap(trimming, 0.0, 0.0, -depth * (1 - k / 60)) for k in range(61))
    return at_rest, sweep, trim
