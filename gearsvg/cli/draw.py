"""The drawing commands: ``gear``, ``pair``, ``planetary`` and ``rack``.

Each checks its options and returns a :class:`~gearsvg.cli.jobs.Job`, which the command
(a :class:`~gearsvg.cli.jobs.DrawingCommand`) then runs and ``batch`` checks before it runs any.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import click

from gearsvg.cli.jobs import (
    DrawingCommand,
    Job,
    Refusal,
    Say,
    check_animate,
    library,
    take_hub,
    take_output,
)
from gearsvg.cli.options import (
    BACKLASH_DEFAULT,
    BACKLASH_HELP,
    RING_RIM_HELP,
    drawing_options,
    gear_options,
    hub_options,
    motion_options,
    option,
    output_options,
    pair_options,
    size_options,
)
from gearsvg.cli.profile import build_spec
from gearsvg.errors import GeometryError, Notice
from gearsvg.numfmt import fmt_mm

if TYPE_CHECKING:
    from gearsvg.assembly.meshing import MeshReport, PairSpec
    from gearsvg.geometry import Part
    from gearsvg.profiles.system import ToothSystem


# --------------------------------------------------------------------------- gear


@click.command(
    cls=DrawingCommand,
    epilog="""\b
Examples:
  gearsvg gear -m 3 -z 17 -a 25 -o gear.svg
  gearsvg gear -m 2 -z 40 --bore 8 -o wheel.dxf
  gearsvg gear -m 5 -z 42 --internal -o ring.svg
  gearsvg gear -m 1 -z 12 --format dxf > pinion.dxf
  gearsvg gear -m 2 -z 40 --bore 10 --keyway auto --holes 4 --hole-diameter 4 --hole-circle 40 -o h.dxf
  gearsvg gear -m 2 -z 60 --bore 8 --spokes 5 --hub 24 --rim 8 --marks -o spoked.svg
""",
)
@gear_options
@option("backlash")
@hub_options
@drawing_options
@output_options
@option("mate", required=False, help="Cycloidal or lantern: teeth (or pins) of the mate it is designed for.")
@option("plates")
def gear(kerf_mm: float, marks: bool, mate: int | None, plates: str, **kw: Any) -> Job:
    """Draw one gear as SVG or DXF."""
    from gearsvg.cli.profile import build_gear, mate_systems, need_mate, standalone_gear, take_profile

    out = take_output(kw)
    kw["plates"] = plates
    system = take_profile(kw)
    if system.needs_mate:
        spec = build_gear(system, need_mate(system, mate), take_hub(kw))
    else:
        if mate is not None:
            raise click.UsageError(f"--mate applies to --profile {mate_systems()}; draw a pair with `pair`")
        spec = standalone_gear(system, take_hub(kw))
    copies = int(plates)

    def make(say: Say) -> bytes:
        from gearsvg.parts.checks import gear_warnings
        from gearsvg.parts.gear import gear_copies, gear_part

        part = library(lambda: gear_part(spec, kerf_mm, marks))
        # Warnings only for a gear that is drawn: a refusal is one line.
        say(library(lambda: gear_warnings(spec)))
        return out.encode(gear_copies(part, copies))

    return Job(out, make)


# --------------------------------------------------------------------------- pair


def build_pair(kw: dict[str, Any]) -> PairSpec:
    """A PairSpec from the pair options (popped from ``kw``): gearsvg.assembly.pair.build_pair.

    With --center-distance, the shifts are solved for (gearsvg.assembly.involute_mesh.shifts_for_distance).
    """
    from gearsvg.assembly.pair import build_pair as pair_of

    internal = kw.pop("internal")
    mate_bore = kw.pop("mate_bore_mm", None)
    outer = kw.pop("outer_diameter_mm", None)
    mate_shift = kw.pop("mate_shift", 0.0)
    distance = kw.pop("center_distance_mm", None)
    if internal and mate_bore is not None:
        raise click.UsageError(
            "--mate-bore applies to an external mate; a ring's size is set by --outer-diameter"
        )
    if not internal and outer is not None:
        raise click.UsageError("--outer-diameter applies to a ring mate (--internal)")
    mate_teeth = kw.pop("mate")
    backlash, by = kw.pop("backlash_mm"), kw.pop("backlash_by")
    if distance is not None and (kw.get("shift") != 0.0 or mate_shift != 0.0):
        raise click.UsageError("--center-distance chooses the shifts: give neither --shift nor --mate-shift")
    pinion = build_spec(**kw)
    pair: PairSpec = library(
        lambda: pair_of(
            pinion,
            mate_teeth,
            internal=internal,
            backlash_mm=backlash,
            backlash_by=by,
            mate_shift=mate_shift,
            center_distance_mm=distance,
            mate_bore_mm=mate_bore,
            outer_diameter_mm=outer,
        ),
        usage=True,
    )
    return pair


def build_system_pair(system: ToothSystem, kw: dict[str, Any]) -> PairSpec:
    """A pair of a system designed for its mate, from the pair options:
    gearsvg.assembly.pair.build_profile_pair."""
    from gearsvg.assembly.pair import build_profile_pair
    from gearsvg.cli.profile import own_options

    kw.pop("backlash_by")
    own = own_options(system, kw)
    pair: PairSpec = library(
        lambda: build_profile_pair(
            system.name,
            kw["module_mm"],
            kw["teeth"],
            kw["mate"],
            backlash_mm=kw["backlash_mm"],
            **own,
            tolerance_mm=kw["tolerance_mm"],
            curves=kw["curves"],
            bore_mm=kw["bore_mm"],
            mate_bore_mm=kw["mate_bore_mm"],
        ),
        usage=True,
    )
    return pair


def report_mesh(
    say: Say,
    pair: PairSpec,
    names: tuple[str, str] | None = None,
    allow_collision: bool = False,
    in_mesh: bool = False,
) -> MeshReport:
    """Print a pair's warnings by ``say``; refuse it where the drawn gears collide
    (gearsvg.assembly.pair.collision_refusal), unless --allow-collision, and an assembly view
    (``in_mesh``: the parts written where they mesh) whose outlines touch (touching_refusal).
    Any tooth system: gearsvg.assembly.pair.pair_report reports its mesh."""
    from gearsvg.assembly.pair import collision_refusal, mesh_prefix, pair_report, touching_refusal

    rep: MeshReport = library(lambda: pair_report(pair, names))
    refusal = collision_refusal(rep, names)
    if refusal is not None and not allow_collision:
        raise Refusal(GeometryError(refusal))
    touching = touching_refusal(rep, pair.pinion.module_mm, names) if in_mesh else None
    if touching is not None:
        raise Refusal(GeometryError(touching))
    say(Notice.of(w).prefixed(mesh_prefix(names)) for w in rep.warnings)
    return rep


def build_rack_pair(
    kw: dict[str, Any],
    plate: bool,
    animate: bool,
    height: float | None,
    kerf_mm: float,
    marks: bool,
    allow_collision: bool = False,
    in_mesh: bool = True,
) -> Callable[[Say], list[Part]]:
    """``pair --rack``, checked: a function that makes its parts, warning by its ``say`` like ``pair``."""
    from gearsvg.assembly.rack_pair import make_rack_pair, rack_pair_parts, rack_report

    for flag, given in (
        ("--internal", kw.pop("internal")),
        ("--plate", plate),
        ("--animate", animate),
        ("--center-distance", kw.pop("center_distance_mm") is not None),
        ("--mate-bore", kw.pop("mate_bore_mm") is not None),
        ("--outer-diameter", kw.pop("outer_diameter_mm") is not None),
        ("--mate-shift", kw.pop("mate_shift") != 0.0),
    ):
        if given:
            raise click.UsageError(f"{flag} does not apply to --rack")
    teeth, backlash, by = kw.pop("mate"), kw.pop("backlash_mm"), kw.pop("backlash_by")
    pinion = build_spec(**kw)
    pr = library(lambda: make_rack_pair(pinion, teeth, backlash, by, height), usage=True)

    def parts(say: Say) -> list[Part]:
        from gearsvg.assembly.pair import touching_refusal
        from gearsvg.assembly.rack_pair import rack_collision_refusal

        rep = library(lambda: rack_report(pr))
        refusal = rack_collision_refusal(rep)
        if refusal is not None and not allow_collision:
            raise Refusal(GeometryError(refusal))
        touching = touching_refusal(rep, pinion.module_mm, parts="pinion and rack") if in_mesh else None
        if touching is not None:
            raise Refusal(GeometryError(touching))
        say(rep.warnings)
        made: list[Part] = library(lambda: rack_pair_parts(pr, kerf_mm, marks))
        return made

    return parts


@click.command(
    cls=DrawingCommand,
    epilog="""\b
Examples:
  gearsvg pair -m 5 -z 24 --mate 52 -o pair.svg
  gearsvg pair -m 5 -z 22 --mate 42 --internal --plate -o ring-pair.dxf
  gearsvg pair -m 2 -z 12 --mate 30 --backlash 0.1 --backlash-by teeth -o pair.svg
  gearsvg pair -m 2 -z 10 --mate 30 --shift auto --center-distance 41 -o shifted.svg
  gearsvg pair -m 5 -z 6 --mate 8 --rack -o rack-pair.svg
  gearsvg pair -m 5 -z 24 --mate 52 --animate --rpm 20 -o preview.svg
""",
)
@pair_options
@option("plate")
@option("axle")
@option("allow-collision")
@motion_options
@drawing_options
@output_options
def pair(
    plate: bool,
    axle_mm: float,
    allow_collision: bool,
    animate: bool,
    rpm: float,
    kerf_mm: float,
    marks: bool,
    rack: bool,
    rack_height_mm: float | None,
    **kw: Any,
) -> Job:
    """Draw a pinion and its mate (a gear, a ring or a rack) in mesh, at the working centre distance.

    This is an assembly view: the parts lie in mesh, their backlash apart.  To cut them, lay
    them out apart with --sheet (with --kerf they always are).  Warnings (contact ratio,
    undercut, pointed teeth, interference) go to standard error; gears whose drawn outlines
    collide as they turn are refused, unless --allow-collision.
    """
    out = take_output(kw)
    check_animate(out, animate)
    from gearsvg.cli.profile import mate_systems, take_profile, the_involute

    plates = int(kw["plates"])
    system = take_profile(kw)
    kw.pop("plates", None)
    if rack and "rack" not in system.shared:
        raise click.UsageError(f"--rack applies to involute gears, not to --profile {system.name}")
    if rack:
        in_mesh = not (kerf_mm > 0.0 or out.sheet)
        rack_parts = build_rack_pair(
            kw, plate, animate, rack_height_mm, kerf_mm, marks, allow_collision, in_mesh
        )
        return Job(out, lambda say: out.encode(rack_parts(say), apart=kerf_mm > 0.0))
    if rack_height_mm is not None:
        raise click.UsageError("--rack-height applies to --rack")
    if not (system.needs_mate or the_involute(system)):
        raise click.UsageError(
            f"`pair` draws involute pairs and --profile {mate_systems()}, not {system.name}"
        )
    spec = build_system_pair(system, kw) if system.needs_mate else build_pair(kw)

    def make(say: Say) -> bytes:
        from gearsvg.assembly.pair import laid_apart, pair_motion, pair_parts

        apart = laid_apart(spec, kerf_mm)
        report_mesh(say, spec, None, allow_collision, in_mesh=not (animate or apart or out.sheet))
        from gearsvg.assembly.plate import PlateSpec

        parts = library(
            lambda: pair_parts(spec, PlateSpec(axle_mm) if plate else None, kerf_mm, marks, plates)
        )
        if animate:
            return out.encode_animation(pair_motion(spec, rpm, marks))
        return out.encode(parts, apart)

    return Job(out, make)


# --------------------------------------------------------------------------- planetary


@click.command(
    cls=DrawingCommand,
    epilog="""\b
Examples:
  gearsvg planetary -m 2 --sun 12 --ring 36 --planets 3 -o planetary.svg
  gearsvg planetary -m 1 --sun 20 --ring 60 --planets 4 --animate -o preview.svg
  gearsvg planetary -m 1 --sun 20 --ring 60 --planets 4 --kerf 0.1 --sheet 200x150 -o cut.dxf
""",
)
@size_options(option("sun"), option("ring"), option("planets"))
@option(
    "backlash",
    default=None,
    show_default=False,
    help=BACKLASH_HELP["planetary"],
    default_text=BACKLASH_DEFAULT,
)
@option("outer-diameter", help=RING_RIM_HELP)
@option("allow-collision")
@motion_options
@drawing_options
@output_options
def planetary(
    animate: bool, rpm: float, kerf_mm: float, marks: bool, allow_collision: bool, **kw: Any
) -> Job:
    """Draw a sun, (ring − sun)/2-tooth planets and a ring in mesh, with the carrier's axle marks.

    Sets that cannot be assembled with equally spaced planets, or whose planets collide,
    are refused with the reason.
    """
    out = take_output(kw)
    check_animate(out, animate)
    from gearsvg.assembly.planetary import make_planetary

    ps = library(lambda: make_planetary(**kw), usage=True)

    def make(say: Say) -> bytes:
        from gearsvg.assembly.planetary import planetary_meshes, planetary_motion, planetary_parts

        sun_planet, planet_ring = library(lambda: planetary_meshes(ps))
        apart = kerf_mm > 0.0
        in_mesh = not (animate or apart or out.sheet)
        report_mesh(say, sun_planet, ("sun", "planet"), allow_collision, in_mesh)
        report_mesh(say, planet_ring, ("planet", "ring"), allow_collision, in_mesh)
        parts = library(lambda: planetary_parts(ps, kerf_mm, marks))
        if animate:
            return out.encode_animation(planetary_motion(ps, rpm, marks))
        return out.encode(parts, apart)

    return Job(out, make)


@click.command(
    cls=DrawingCommand,
    epilog="""\b
Examples:
  gearsvg rack -m 2 --teeth 20 -o rack.svg
  gearsvg rack -m 1 --length 150 --height 5 -o rack.dxf
  gearsvg rack --diametral-pitch 24 --teeth 30 --units in -o rack.svg
""",
)
@size_options(
    option(
        "teeth",
        dest="rack_teeth",
        short=None,
        limit="rack-teeth",
        required=False,
        help="Number of teeth; or give --length.",
    )
)
@option("length")
@option(
    "shift",
    auto=False,
    help="Profile shift coefficient: the teeth x·m higher, thicker on the pitch line.",
)
@option("height")
@option(
    "fillet",
    help="Root fillet radius × m.",
    default_text="0.38, less where it does not fit the space (0.318 at 25°)",
)
@option("backlash", help=BACKLASH_HELP["rack"])
@drawing_options
@output_options
def rack(rack_teeth: int | None, length_mm: float | None, kerf_mm: float, marks: bool, **kw: Any) -> Job:
    """Draw a straight rack with the ISO 53 profile, its ends cut at half a space."""
    out = take_output(kw)
    # A rack is straight lines and exact arcs: nothing to fit, at any tolerance.
    for key in ("fit", "tolerance_mm", "curves"):
        kw.pop(key)
    m = kw["module_mm"]
    if (rack_teeth is None) == (length_mm is None):
        raise click.UsageError("give the rack's size once: --teeth N or --length L")
    if length_mm is not None:
        from gearsvg.parts.rack import teeth_in_length

        rack_teeth = teeth_in_length(m, length_mm)
        if rack_teeth < 1:
            raise click.UsageError(
                f"--length {fmt_mm(length_mm)} mm is shorter than one pitch ({fmt_mm(math.pi * m)} mm)"
            )
    from gearsvg.parts.rack import RackSpec, rack_part

    assert rack_teeth is not None
    teeth = rack_teeth
    spec = library(lambda: RackSpec(teeth=teeth, **kw), usage=True)
    return Job(out, lambda _: out.encode([library(lambda: rack_part(spec, kerf_mm, marks))]))


#: The drawing commands, by name: what ``batch`` entries name.
COMMANDS: dict[str, click.Command] = {"gear": gear, "pair": pair, "planetary": planetary, "rack": rack}
