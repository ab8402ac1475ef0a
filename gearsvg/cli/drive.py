"""``gearsvg cycloidal``: a cycloidal drive's parts; and ``info --pins``, its report.

The command checks its options and returns a :class:`~gearsvg.cli.jobs.Job`, as the drawing
commands of gearsvg.cli.draw do.  :func:`or_a_drive` is ``info``'s decorator: with --pins
``info`` prints the drive's report (gearsvg.profiles.disc.drive_report) instead of a gear's
dimensions.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TypeVar

import click
from click.core import ParameterSource

from gearsvg.cli.jobs import DrawingCommand, Job, Say, check_animate, library, take_output
from gearsvg.cli.options import (
    DRIVE_INFO_OPTIONS,
    OPTIONS,
    disc_options,
    drive_options,
    option,
    options,
)
from gearsvg.numfmt import fmt, quantize

if TYPE_CHECKING:
    from gearsvg.parts.drive import DriveSpec
    from gearsvg.profiles.disc import DiscSpec

F = TypeVar("F", bound=Callable[..., Any])

#: The keywords of the disc's options (DiscSpec's fields).
DISC_KEYS = ("pins", "pin_diameter_mm", "pin_circle_mm", "eccentricity_mm", "clearance_mm")

#: The keywords of the rest of the drive's options (DriveSpec's fields); None: its default.
DRIVE_KEYS = (
    "discs",
    "output_holes",
    "output_pin_diameter_mm",
    "output_circle_mm",
    "bore_mm",
    "input_bore_mm",
    "mounting_holes",
    "mounting_hole_diameter_mm",
    "mounting_circle_mm",
    "ring_diameter_mm",
    "output_plate_mm",
    "output_bore_mm",
)


def drive_output_options(f: F) -> F:
    """Where and how a drive's parts are written: the drawing commands' output options, with
    the disc's own tolerance and units."""
    for opt in reversed(
        [
            option("output"),
            option("format"),
            option(
                "tolerance",
                help="Largest deviation (mm) of the disc's outline from the exact curve: as few "
                "cubics, arcs or lines as it allows.",
                default_text="0.00005 × the pin circle (3 µm on a 60 mm circle)",
            ),
            options("precision", "stroke", "stroke-width", "mark-color", "chord-tolerance"),
            options("dxf-version", "dxf-curves", "sheet", "margin"),
            option(
                "units",
                help="Unit of the SVG's width and height, and of --sheet and --margin (the "
                "geometry stays in mm).",
            ),
        ]
    ):
        f = opt(f)
    return f


def made_option(name: str, **changes: Any) -> click.Option:
    """The click.Option that ``option(name, **changes)`` adds to a command."""

    def probe() -> None:
        pass

    option(name, **changes)(probe)
    made: click.Option = probe.__click_params__[0]  # type: ignore[attr-defined]
    return made


def build_disc(kw: dict[str, Any]) -> DiscSpec:
    """A DiscSpec from the disc's options (popped from ``kw``) and ``kw``'s drawing fields."""
    from gearsvg.profiles.disc import DiscSpec

    given = {k: v for k in DISC_KEYS if (v := kw.pop(k)) is not None}
    drawing = {k: kw.pop(k) for k in ("tolerance_mm", "curves") if k in kw}
    spec: DiscSpec = library(lambda: DiscSpec(**given, **drawing), usage=True)
    return spec


def build_drive(kw: dict[str, Any]) -> DriveSpec:
    """A DriveSpec from the drive's options (popped from ``kw``)."""
    from gearsvg.parts.drive import DriveSpec

    disc = build_disc(kw)
    given = {k: v for k in DRIVE_KEYS if (v := kw.pop(k)) is not None}
    spec: DriveSpec = library(lambda: DriveSpec(disc, **given), usage=True)
    return spec


@click.command(
    cls=DrawingCommand,
    epilog="""\b
Examples:
  gearsvg cycloidal --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5 -o drive.svg
  gearsvg cycloidal --pins 21 --pin-diameter 5 --pin-circle 80 --eccentricity 1 --discs 2 -o drive.dxf
  gearsvg cycloidal --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5 --part disc -o disc.dxf
  gearsvg cycloidal --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5 --sheet 300x200 -o cut.svg
  gearsvg cycloidal --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5 --animate -o preview.svg
  gearsvg info --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5
""",
)
@disc_options
@drive_options
@option(
    "bore", help="The disc's bore for the eccentric bearing, mm.", default_text="22, a 608 bearing's outside"
)
@option(
    "animate",
    help="Write an animated SVG preview instead: the input turns, the disc wobbles and turns back "
    "at 1/(N−1), the output turns with it.",
)
@option("rpm", help="Speed of the input (the eccentric) in the preview, turns per minute.")
@option("kerf")
@option(
    "marks",
    help="Also draw, not cut, each part's circle (the pin circle, the output circle, the disc's "
    "rolling circle E·(N−1)), centre cross and label.",
)
@drive_output_options
def cycloidal(part: str, animate: bool, rpm: float, kerf_mm: float, marks: bool, **kw: Any) -> Job:
    """Draw a cycloidal drive's disc (or two), pin-ring plate and output plate.

    N pins on the pin circle, a disc of N−1 lobes on an eccentric, K output pins in holes
    d + 2E wide: the output turns N−1 times slower than the input, the other way round.
    """
    out = take_output(kw)
    check_animate(out, animate)
    if animate and part != "all":
        raise click.UsageError("--animate shows the whole drive turning: --part applies to drawings")
    spec = build_drive(kw)

    def make(_: Say) -> bytes:
        from gearsvg.assembly.drive import drive_motion, drive_selection

        if animate:
            return out.encode_animation(library(lambda: drive_motion(spec, rpm, marks)))
        return out.encode(library(lambda: drive_selection(spec, part, kerf_mm, marks)))

    return Job(out, make)


# --------------------------------------------------------------------------- info --pins

#: How ``info --pins`` labels each value of the report (gearsvg.profiles.disc.DiscReport).
DRIVE_LABELS = {
    "ratio": "reduction (input turns per output turn)",
    "lobes": "lobes",
    "pressure_angle_min_deg": "pressure angle, least (on the flank)",
    "pressure_angle_max_deg": "pressure angle, greatest (tip and valley)",
    "pressure_angle_min_at_deg": "  least at polar angle from a valley",
    "min_curvature_radius_mm": "pin path's smallest radius of curvature",
    "disc_min_curvature_radius_mm": "disc's smallest convex radius of curvature",
    "disc_min_concave_radius_mm": "disc's smallest concave radius of curvature",
    "root_diameter_mm": "disc's root diameter",
    "tip_diameter_mm": "disc's tip diameter",
}

UNITS = {"_mm": " mm", "_deg": "°"}


def drive_info(kw: dict[str, Any], as_json: bool) -> None:
    """Print the drive's report: a table, or JSON whose keys carry their units."""
    import json

    from gearsvg.profiles.disc import drive_report

    spec = build_disc(kw)
    rep = drive_report(spec)._asdict()
    if as_json:
        doc = {k: quantize(v, 6) if isinstance(v, float) else v for k, v in rep.items()}
        click.echo(json.dumps(doc, indent=2))
        return
    width = max(len(label) for label in DRIVE_LABELS.values())
    for key, v in rep.items():
        unit = next((u for suffix, u in UNITS.items() if key.endswith(suffix)), "")
        shown = "none" if v is None else (fmt(v, 4) + unit if isinstance(v, float) else str(v))
        click.echo(f"{DRIVE_LABELS[key]:<{width}}  {shown}")


def _given(ctx: click.Context, name: str) -> bool:
    return ctx.get_parameter_source(name) not in (None, ParameterSource.DEFAULT)


def _flag(ctx: click.Context, name: str) -> str:
    param = next(p for p in ctx.command.params if p.name == name)
    return next(o for o in param.opts if o.startswith("--"))


def or_a_drive(f: F) -> F:
    """``info``'s decorator (outermost): with --pins, report a cycloidal drive instead of a gear.

    It adds the disc's options, optional here and last in ``--help``, and makes ``-z`` optional
    too: without --pins a gear needs -z (and none of the drive's options); with --pins a drive
    needs --pin-diameter, --pin-circle and --eccentricity (and none of the gear's options but
    --json).
    """
    keys = [OPTIONS[n].dest or n for n in DRIVE_INFO_OPTIONS]

    @functools.wraps(f)
    def dispatch(**kw: Any) -> Any:
        ctx = click.get_current_context()
        drive = {k: kw.pop(k) for k in keys}
        if drive["pins"] is None:
            # --pin-diameter is a lantern's too: without --pins it stays the gear's.
            kw["pin_diameter_mm"] = drive["pin_diameter_mm"]
            extra = [k for k in keys if k != "pin_diameter_mm" and _given(ctx, k)]
            if extra:
                raise click.UsageError(f"{_flag(ctx, extra[0])} describes a cycloidal drive: give --pins too")
            if kw["teeth"] is None:
                raise click.UsageError("Missing option '-z' / '--teeth' (or --pins, for a cycloidal drive)")
            return f(**kw)
        gear = [k for k in kw if k != "as_json" and _given(ctx, k)]
        if gear:
            raise click.UsageError(f"{_flag(ctx, gear[0])} describes a gear: it does not go with --pins")
        for k in keys[1:4]:
            if drive[k] is None:
                raise click.UsageError(f"Missing option {_flag(ctx, k)} (a drive of --pins needs it)")
        drive_info(drive, kw["as_json"])
        return None

    params: list[click.Parameter] = dispatch.__click_params__  # type: ignore[attr-defined]
    for i, p in enumerate(params):
        if p.name == "teeth":
            params[i] = made_option(
                "teeth", required=False, help="Number of teeth z; or --pins, for a drive."
            )
    # Added first, shown last (click lists the decorators' options from the top).
    help_ = {"pins": "Instead of a gear: a cycloidal drive of N ring pins (its report)."}
    params[:0] = [
        made_option(n, required=False, **({"help": help_[n]} if n in help_ else {}))
        for n in reversed(DRIVE_INFO_OPTIONS)
        if n not in {p.name.replace("_mm", "").replace("_", "-") for p in params if p.name}
    ]
    return dispatch  # type: ignore[return-value]
