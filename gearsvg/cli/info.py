"""``gearsvg info``: a gear's dimensions, or with --mate a pair's mesh data and warnings; with
--pins a cycloidal drive's report (gearsvg.cli.drive)."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import click

from gearsvg.cli.draw import build_pair
from gearsvg.cli.drive import or_a_drive
from gearsvg.cli.jobs import library, warn
from gearsvg.cli.options import BACKLASH_DEFAULT, BACKLASH_HELP, gear_options, option
from gearsvg.cli.profile import build_spec
from gearsvg.numfmt import fmt, quantize

if TYPE_CHECKING:
    from gearsvg.assembly.mesh import MeshReport, PairSpec
    from gearsvg.parts.spec import GearSpec


#: How ``info`` labels each dimension that the library returns (gearsvg.parts.dimensions,
#: gearsvg.assembly.pair.mesh_dimensions), by its key.
LABELS = {
    "kind": "kind",
    "module_mm": "module",
    "diametral_pitch": "diametral pitch (teeth per inch)",
    "circular_pitch_in": "circular pitch (inches)",
    "teeth": "teeth",
    "pressure_angle_deg": "pressure angle",
    "shift": "profile shift",
    "root": "root",
    "pitch_diameter_mm": "pitch diameter",
    "base_diameter_mm": "base diameter",
    "tip_diameter_mm": "tip diameter",
    "root_diameter_mm": "root diameter",
    "circular_pitch_mm": "circular pitch",
    "tooth_thickness_mm": "tooth thickness (pitch circle)",
    "addendum_mm": "addendum",
    "dedendum_mm": "dedendum",
    "fillet_radius_mm": "fillet radius",
    "form_diameter_mm": "involute starts at diameter",
    "tip_land_mm": "tip land",
    "rim_diameter_mm": "rim diameter",
    "bore_mm": "bore diameter",
    "fillet_note": "fillet radius is the",
    "mate_teeth": "mate",
    "mate_kind": "mate kind",
    "center_distance_mm": "centre distance",
    "nominal_center_distance_mm": "nominal centre distance",
    "center_distance_change_mm": "centre distance change",
    "first_order_change_mm": "  (first order ±jt/(2 tan φ))",
    "working_pressure_angle_deg": "working pressure angle",
    "contact_ratio": "contact ratio",
    "backlash_mm": "backlash",
    "backlash_by": "backlash made by",
    # Cycloidal and lantern gears (gearsvg.parts.system_dimensions).
    "ratio": "ratio",
    "addendum_factor": "addendum factor f (BS 978-2)",
    "ogive_radius_factor": "ogive radius factor fr",
    "generating_radius_mm": "generating circle radius",
    "addendum_form": "addendum form",
    "pinion_profile": "pinion profile",
    "leaf_thickness_mm": "leaf thickness (pitch circle)",
    "pins": "pins",
    "pin_diameter_mm": "pin diameter",
    "clearance_mm": "root clearance",
    "pin_circle_diameter_mm": "pin circle diameter",
    "disc_diameter_mm": "disc diameter",
    "pins_inner_diameter_mm": "pins' inner diameter",
    "least_gap_mm": "least gap through a pitch",
}

Row = tuple[str, str, "float | int | str"]


def _rows(values: dict[str, float | int | str], internal: bool = False) -> list[Row]:
    """(label, json key, value) for every dimension, in the library's order."""
    labels = dict(LABELS, form_diameter_mm="involute ends at diameter") if internal else LABELS
    return [(labels[key], key, v) for key, v in values.items()]


def _info_rows(spec: GearSpec) -> list[Row]:
    """(label, json key, value) for every dimension of the gear that ``info`` prints."""
    from gearsvg.parts.dimensions import gear_dimensions

    return _rows(library(lambda: gear_dimensions(spec)), spec.internal)


def _mesh_rows(pair: PairSpec, rep: MeshReport) -> list[Row]:
    from gearsvg.assembly.pair import mesh_dimensions

    return _rows(mesh_dimensions(pair, rep))


UNITS = {"_mm": " mm", "_deg": "°"}


def _print_rows(rows: list[Row], width: int) -> None:
    for label, key, v in rows:
        unit = next((u for suffix, u in UNITS.items() if key.endswith(suffix)), "")
        shown = fmt(v, 4) if isinstance(v, float) else str(v)
        click.echo(f"{label:<{width}}  {shown}{unit}")


def _json_value(v: float | int | str) -> float | int | str:
    return quantize(v, 6) if isinstance(v, float) else v


@or_a_drive
@click.command(
    epilog="""\b
Examples:
  gearsvg info -m 3 -z 17 -a 25
  gearsvg info -m 5 -z 42 --internal --json
  gearsvg info -m 5 -z 24 --mate 52
  gearsvg info -m 5 -z 22 --mate 42 --internal --json
  gearsvg info --pins 11 --pin-diameter 5 --pin-circle 60 --eccentricity 1.5
"""
)
@gear_options
@option(
    "backlash",
    default=None,
    show_default=False,
    help=BACKLASH_HELP["info"],
    default_text=BACKLASH_DEFAULT,
)
@option(
    "mate",
    required=False,
    help="Also print the mesh with a mate of this many teeth (with --internal, a ring).",
)
@option("backlash-by", help="With --mate: how the backlash is made.")
@option("json")
def info(as_json: bool, mate: int | None, backlash_by: str, units: str, **kw: Any) -> None:
    """Print a gear's dimensions, and with --mate the mesh data and warnings of the pair.

    With --mate, the gear given by -z is the pinion, and --internal makes the mate a ring.
    With --pins (instead of -m and -z), a cycloidal drive's reduction, lobes, pressure angles
    along the lobe and smallest radii of curvature.
    """
    import json

    if kw.get("profile", "involute") != "involute":
        _system_info(mate, as_json, kw)
        return
    if mate is None:
        if kw["backlash_mm"] is None:
            kw["backlash_mm"] = 0.0
        from gearsvg.parts.checks import gear_warnings

        spec = build_spec(**kw)
        rows = _info_rows(spec)
        warnings = library(lambda: gear_warnings(spec))
        if as_json:
            values: dict[str, object] = {key: _json_value(v) for _, key, v in rows}
            values["warnings"] = warnings
            click.echo(json.dumps(values, indent=2))
        else:
            _print_rows(rows, max(len(label) for label, _, _ in rows))
            warn(warnings)
        return
    from gearsvg.assembly.mesh import mesh_report

    kw.update(mate=mate, backlash_by=backlash_by, mate_bore_mm=None)
    if kw.pop("bore_mm") is not None:
        raise click.UsageError("--bore is not used by info --mate")
    pr = build_pair(kw)
    rep = library(lambda: mesh_report(pr))
    pin_rows, mate_rows, mesh_rows = _info_rows(pr.pinion), _info_rows(pr.mate), _mesh_rows(pr, rep)
    if as_json:
        doc = {
            "pinion": {key: _json_value(v) for _, key, v in pin_rows},
            "mate": {key: _json_value(v) for _, key, v in mate_rows},
            "mesh": {key: _json_value(v) for _, key, v in mesh_rows},
            "warnings": list(rep.warnings),
        }
        click.echo(json.dumps(doc, indent=2))
        return
    width = max(len(label) for label, _, _ in pin_rows + mesh_rows)
    click.echo("pinion")
    _print_rows(pin_rows, width)
    click.echo("\nmate")
    _print_rows(mate_rows, width)
    click.echo("\nmesh")
    _print_rows(mesh_rows, width)
    for w in rep.warnings:
        click.echo(f"warning: {w}")


def _system_info(mate: int | None, as_json: bool, kw: dict[str, Any]) -> None:
    """``info --profile cycloidal|lantern --mate N``: both gears of the pair (the -z gear
    drives) and the mesh, checked by rotation (gearsvg.assembly.profile_mesh)."""
    import functools
    import json

    from gearsvg.assembly.pair import build_profile_pair, pair_report
    from gearsvg.assembly.profile_mesh import profile_mesh_dimensions
    from gearsvg.cli.profile import need_mate, take_profile
    from gearsvg.parts.system_dimensions import system_dimensions

    profile = take_profile(kw)
    mate = need_mate(profile, mate)
    if kw.pop("role", None) is not None:
        raise click.UsageError("--role applies to `gear`; info --mate reports both gears")
    pr = library(
        lambda: build_profile_pair(
            profile,
            kw["module_mm"],
            kw["teeth"],
            mate,
            backlash_mm=kw["backlash_mm"] or None,
            pin_diameter_mm=kw.get("pin_diameter_mm"),
            addendum_form=kw.get("addendum_form"),
            bore_mm=kw.get("bore_mm"),
        ),
        usage=True,
    )
    rep = library(lambda: pair_report(pr))
    names = pr.names or ("driver", "driven")
    parts = [_rows(library(functools.partial(system_dimensions, g))) for g in (pr.pinion, pr.mate)]
    mesh = _rows(profile_mesh_dimensions(pr, rep))
    if as_json:
        doc: dict[str, Any] = {
            n: {key: _json_value(v) for _, key, v in r} for n, r in zip(names, parts, strict=True)
        }
        doc["mesh"] = {key: _json_value(v) for _, key, v in mesh}
        doc["warnings"] = list(rep.warnings)
        click.echo(json.dumps(doc, indent=2))
        return
    width = max(len(label) for label, _, _ in parts[0] + parts[1] + mesh)
    for n, r in zip(names, parts, strict=True):
        click.echo(f"{n} (drives)" if r is parts[0] else f"\n{n}")
        _print_rows(r, width)
    click.echo("\nmesh")
    _print_rows(mesh, width)
    for w in rep.warnings:
        click.echo(f"warning: {w}")
