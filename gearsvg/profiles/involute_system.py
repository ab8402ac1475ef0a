"""The involute tooth system as the registry holds it: its name, options and contract
(gearsvg.profiles.system); the geometry is gearsvg.profiles.involute_tooth's, imported when first used.

Its gears stand alone.  Its pairs are designed by gearsvg.profiles.involute_pair (shifts,
working pressure angle, line of action) and checked along the line of action by
gearsvg.assembly.involute_mesh; its racks and planetary sets are gearsvg.assembly's, its accuracy
report gearsvg.parts.involute_accuracy's and its warnings gearsvg.profiles.involute_checks'.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from gearsvg.limits import MM_PER_INCH, STANDARD_FILLET
from gearsvg.numfmt import fmt
from gearsvg.profiles.system import COMMON_LABELS, TOOTH_OPTIONS, Mesh, OptionDecl, Value

if TYPE_CHECKING:
    from collections.abc import Mapping

    from gearsvg.errors import Notice
    from gearsvg.geometry import Contour
    from gearsvg.profiles.involute_spec import InvoluteSpec
    from gearsvg.profiles.involute_tooth import ToothPeriod
    from gearsvg.profiles.period import CurvePiece

__all__ = ["SYSTEM", "InvoluteSystem"]

_LABELS = dict(
    COMMON_LABELS,
    diametral_pitch="diametral pitch (teeth per inch)",
    circular_pitch_in="circular pitch (inches)",
    pressure_angle_deg="pressure angle",
    shift="profile shift",
    root="root",
    base_diameter_mm="base diameter",
    fillet_radius_mm="fillet radius",
    form_diameter_mm="involute starts at diameter",
    tip_land_mm="tip land",
    rim_diameter_mm="rim diameter",
    fillet_note="fillet radius is the",
)
#: A ring's involute runs from its tip outwards.
_RING_LABELS = dict(_LABELS, form_diameter_mm="involute ends at diameter")


class InvoluteSystem:
    """Involute spur gears and rings, every tooth option their own (gearsvg.profiles.system's
    TOOTH_OPTIONS)."""

    name = "involute"
    summary = "involute"
    options: tuple[OptionDecl, ...] = ()
    shared = frozenset(TOOTH_OPTIONS)
    needs_mate = False
    mesh_check = "line-of-action"
    accuracy_report = "involute-flank"

    def spec(
        self,
        *,
        module_mm: float,
        teeth: int,
        mate_teeth: int | None = None,
        backlash_mm: float | None = None,
        tolerance_mm: float | None = None,
        curves: str = "cubic",
        **options: Any,
    ) -> InvoluteSpec:
        """The involute teeth; ``options`` are InvoluteSpec's fields (pressure_angle_deg, shift…).
        ``mate_teeth`` is not needed: an involute gear meshes with any of its module."""
        from gearsvg.profiles.involute_spec import InvoluteSpec

        return InvoluteSpec(
            module_mm=module_mm,
            teeth=teeth,
            backlash_mm=backlash_mm or 0.0,
            tolerance_mm=tolerance_mm,
            curves=curves,
            **options,
        )

    def period(self, spec: InvoluteSpec, offset_mm: float = 0.0) -> ToothPeriod:
        from gearsvg.profiles.involute_tooth import tooth_period

        return tooth_period(spec, offset_mm)

    def holes(self, spec: InvoluteSpec, offset_mm: float = 0.0) -> tuple[Contour, ...]:
        return ()

    def warnings(
        self, spec: InvoluteSpec, driving: bool | None = None, name: str | None = None
    ) -> tuple[Notice, ...]:
        """Pointed teeth, undercut, the form above the pitch circle, a ring's tips inside its
        base circle (gearsvg.profiles.involute_checks), the gear called ``name``."""
        from gearsvg.profiles.involute_checks import tooth_warnings

        return tuple(tooth_warnings(spec, name))

    def dimensions(self, spec: InvoluteSpec) -> dict[str, Value]:
        from gearsvg.profiles.involute_tooth import form_diameter_mm, root_form, tip_land_mm

        dims: dict[str, Value] = {
            "kind": "internal (ring)" if spec.internal else "external",
            "module_mm": spec.module_mm,
            "diametral_pitch": MM_PER_INCH / spec.module_mm,
            "circular_pitch_in": spec.circular_pitch_mm / MM_PER_INCH,
            "teeth": spec.teeth,
            "pressure_angle_deg": spec.pressure_angle_deg,
            "shift": spec.shift,
            "root": root_form(spec),
            "pitch_diameter_mm": spec.pitch_diameter_mm,
            "base_diameter_mm": spec.base_diameter_mm,
            "tip_diameter_mm": spec.tip_diameter_mm,
            "root_diameter_mm": spec.root_diameter_mm,
            "circular_pitch_mm": spec.circular_pitch_mm,
            "tooth_thickness_mm": spec.tooth_thickness_mm,
            "addendum_mm": spec.addendum_mm,
            "dedendum_mm": spec.dedendum_mm,
            "fillet_radius_mm": spec.fillet_radius_mm,
            "form_diameter_mm": form_diameter_mm(spec),
            "tip_land_mm": tip_land_mm(spec),
        }
        if spec.fillet_reduced:
            dims["fillet_note"] = f"largest that fits; the standard {STANDARD_FILLET}·m does not"
        return dims

    def labels(self, spec: InvoluteSpec) -> dict[str, str]:
        return _RING_LABELS if spec.internal else _LABELS

    def label(self, spec: InvoluteSpec) -> str:
        """Its pressure angle: "25deg"."""
        return f"{fmt(spec.pressure_angle_deg, 2)}deg"

    def accuracy(self, spec: InvoluteSpec, offset_mm: float = 0.0) -> tuple[CurvePiece, ...] | None:
        """None: the involute's flanks are measured by gearsvg.parts.involute_accuracy."""
        return None

    def curve_tolerance_mm(self, spec: InvoluteSpec) -> float:
        from gearsvg.profiles.involute_tooth import CURVE_TOLERANCE_MM, curve_tolerance_mm

        t = curve_tolerance_mm(spec)
        return CURVE_TOLERANCE_MM if t is None else t

    def pair(
        self,
        *,
        module_mm: float,
        teeth: int,
        mate_teeth: int,
        backlash_mm: float | None = None,
        tolerance_mm: float | None = None,
        curves: str = "cubic",
        backlash_by: str | None = None,
        internal: bool = False,
        mate_shift: float | str = 0.0,
        center_distance_mm: float | None = None,
        **options: Any,
    ) -> Mesh:
        """The pinion of ``teeth`` (``options``: its InvoluteSpec fields; a shift of "auto" its
        least without undercut) in mesh with a mate of ``mate_teeth`` (a ring where
        ``internal``) of shift ``mate_shift`` (or "auto"), with backlash jt (default 0.04·m)
        made by ``backlash_by`` ("center", the default, or "teeth"); with
        ``center_distance_mm`` both shifts are solved for
        (gearsvg.profiles.involute_pair.pair_teeth)."""
        from gearsvg.profiles.involute_pair import pair_teeth

        if options.get("shift") == "auto":
            from gearsvg.profiles.rackcut import auto_shift

            options["shift"] = auto_shift(
                teeth,
                options.get("pressure_angle_deg", 20.0),
                False,
                options.get("addendum_coef"),
                options.get("dedendum_coef"),
                options.get("rack_tip_coef"),
            )
        pinion = self.spec(
            module_mm=module_mm, teeth=teeth, tolerance_mm=tolerance_mm, curves=curves, **options
        )
        return pair_teeth(
            pinion,
            mate_teeth,
            internal=internal,
            backlash_mm=backlash_mm,
            backlash_by=backlash_by or "center",
            mate_shift=mate_shift,
            center_distance_mm=center_distance_mm,
        )

    def contact_ratio(self, mesh: Mesh) -> float:
        """ε along the line of action (gearsvg.profiles.involute_pair.contact_ratio)."""
        from gearsvg.profiles.involute_pair import contact_ratio

        return contact_ratio(mesh)

    def inert_options(self, command: str, values: Mapping[str, Any]) -> tuple[tuple[str, str], ...]:
        """None: every involute option a command takes shapes what it draws or reports (the
        rules that depend on other options are gearsvg.cli.inert's)."""
        return ()


#: The involute tooth system.
SYSTEM = InvoluteSystem()
