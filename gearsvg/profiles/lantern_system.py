"""The lantern tooth system (a wheel and a disc of pins, its two parts one system) as the
registry holds it: its name, options and contract (gearsvg.profiles.system); the geometry is
gearsvg.profiles.lantern's, imported when first used."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from gearsvg.profiles.cycloidal_system import ROLE, choose_role
from gearsvg.profiles.system import COMMON_LABELS, Mesh, OptionDecl, Value

if TYPE_CHECKING:
    from collections.abc import Mapping

    from gearsvg.errors import Notice
    from gearsvg.geometry import Contour
    from gearsvg.profiles.lantern import LanternDisc, LanternSpec
    from gearsvg.profiles.period import CurvePiece, Period

    Lantern = LanternSpec | LanternDisc

__all__ = ["SYSTEM", "LanternSystem"]


#: How ``info`` labels its dimensions.
_LABELS = dict(
    COMMON_LABELS,
    pins="pins",
    pin_diameter_mm="pin diameter",
    clearance_mm="root clearance",
    backlash_mm="backlash",
    contact_ratio="contact ratio",
    pin_circle_diameter_mm="pin circle diameter",
    disc_diameter_mm="disc diameter",
    pins_inner_diameter_mm="pins' inner diameter",
)


class LanternSystem:
    """Lantern gears: a wheel (LanternSpec) driving a disc of pins (LanternDisc, its pinion)."""

    name = "lantern"
    summary = "lantern (a wheel and a disc of pins, needs --mate)"
    options = (
        ROLE,
        OptionDecl(
            "pin-diameter",
            "pin_diameter_mm",
            limit="pin-diameter",
            help="Diameter of a lantern's pins (and of their holes in its disc), mm.",
            default_text="π·m/2 for a lantern",
        ),
        OptionDecl(
            "plates",
            choices=("1", "2"),
            default="1",
            show_default=True,
            help="Lantern: draw one disc of pin holes, or two (one for each end of the pins).",
            spec=False,
        ),
    )
    shared: frozenset[str] = frozenset()
    needs_mate = True
    mesh_check = "rotation"
    accuracy_report = "curves"

    def labels(self, spec: Any) -> dict[str, str]:
        return _LABELS

    def spec(
        self,
        *,
        module_mm: float,
        teeth: int,
        mate_teeth: int | None = None,
        backlash_mm: float | None = None,
        tolerance_mm: float | None = None,
        curves: str = "cubic",
        role: str | None = None,
        pin_diameter_mm: float | None = None,
        **options: Any,
    ) -> Lantern:
        """The wheel of ``teeth`` for a lantern of ``mate_teeth`` pins, or (role "pinion") the
        lantern's disc of ``teeth`` pins for a wheel of ``mate_teeth``."""
        from gearsvg.profiles.lantern import LanternDisc, LanternSpec

        if mate_teeth is None:
            raise ValueError("mate: a lantern gear is designed for its mate's teeth")
        if options.get("addendum_form") is not None:
            raise ValueError("addendum-form applies to cycloidal gears")
        if choose_role(role, teeth, mate_teeth) == "wheel":
            return LanternSpec(
                module_mm, teeth, mate_teeth, pin_diameter_mm, None, None, tolerance_mm, curves, backlash_mm
            )
        wheel = LanternSpec(
            module_mm, mate_teeth, teeth, pin_diameter_mm, None, None, tolerance_mm, curves, backlash_mm
        )
        return LanternDisc(wheel)

    def period(self, spec: Lantern, offset_mm: float = 0.0) -> Period:
        from gearsvg.profiles.lantern import LanternDisc, lantern_disc_period, lantern_wheel_period

        if isinstance(spec, LanternDisc):
            return lantern_disc_period(spec, offset_mm)
        return lantern_wheel_period(spec, offset_mm)

    def holes(self, spec: Lantern, offset_mm: float = 0.0) -> tuple[Contour, ...]:
        from gearsvg.profiles.lantern import LanternDisc, lantern_disc_holes

        return lantern_disc_holes(spec, offset_mm) if isinstance(spec, LanternDisc) else ()

    def warnings(
        self, spec: Lantern, driving: bool | None = None, name: str | None = None
    ) -> tuple[Notice, ...]:
        from gearsvg.profiles.lantern import LanternDisc, lantern_warnings

        return () if isinstance(spec, LanternDisc) else lantern_warnings(spec)

    def dimensions(self, spec: Lantern) -> dict[str, Value]:
        from gearsvg.profiles.lantern import LanternDisc

        s = spec
        if isinstance(s, LanternDisc):
            w = s.wheel
            return {
                "kind": "lantern (pin disc)",
                "module_mm": s.module_mm,
                "pins": s.teeth,
                "mate_teeth": w.teeth,
                "pin_diameter_mm": w.pin_diameter_value_mm,
                "pin_circle_diameter_mm": s.pitch_diameter_mm,
                "disc_diameter_mm": s.tip_diameter_mm,
                "pins_inner_diameter_mm": s.root_diameter_mm,
                "circular_pitch_mm": s.circular_pitch_mm,
            }
        return {
            "kind": "lantern wheel",
            "module_mm": s.module_mm,
            "teeth": s.teeth,
            "pins": s.pins,
            "pin_diameter_mm": s.pin_diameter_value_mm,
            "pitch_diameter_mm": s.pitch_diameter_mm,
            "tip_diameter_mm": s.tip_diameter_mm,
            "root_diameter_mm": s.root_diameter_mm,
            "circular_pitch_mm": s.circular_pitch_mm,
            "addendum_mm": s.addendum_mm,
            "clearance_mm": s.clearance_value_mm,
            "backlash_mm": s.backlash_value_mm,
            "contact_ratio": s.contact_ratio,
        }

    def label(self, spec: Lantern) -> str:
        return self.name

    def accuracy(self, spec: Lantern, offset_mm: float = 0.0) -> tuple[CurvePiece, ...]:
        return self.period(spec, offset_mm).pieces

    def curve_tolerance_mm(self, spec: Lantern) -> float:
        return spec.curve_tolerance_mm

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
        **options: Any,
    ) -> Mesh:
        """The wheel of ``teeth`` drives the lantern of ``mate_teeth`` pins (its backlash always
        by thinner teeth: ``backlash_by`` is not the system's to choose)."""
        common = dict(
            module_mm=module_mm, backlash_mm=backlash_mm, tolerance_mm=tolerance_mm, curves=curves, **options
        )
        driver = self.spec(teeth=teeth, mate_teeth=mate_teeth, role="wheel", **common)
        driven = self.spec(teeth=mate_teeth, mate_teeth=teeth, role="pinion", **common)
        from gearsvg.profiles.lantern import LanternSpec

        assert isinstance(driver, LanternSpec)  # role "wheel"
        jt = driver.backlash_value_mm
        return Mesh(driver, driven, ("wheel", "lantern"), jt, driver.pitch_radius_mm + driven.pitch_radius_mm)

    def contact_ratio(self, mesh: Mesh) -> float:
        """The wheel's (a lantern wheel acts in recess only)."""
        from gearsvg.profiles.lantern import LanternSpec

        wheel = mesh.driver if isinstance(mesh.driver, LanternSpec) else mesh.driven
        assert isinstance(wheel, LanternSpec)
        return wheel.contact_ratio

    def inert_options(self, command: str, values: Mapping[str, Any]) -> tuple[tuple[str, str], ...]:
        """``--backlash-by`` in a pair (its backlash is always in the wheel's teeth); for one
        gear, ``--plates`` for the wheel and ``--backlash`` for the lantern (its pins and discs
        are not thinned)."""
        found: list[tuple[str, str]] = []
        if command in ("pair", "info"):
            found.append(("backlash-by", "a lantern pair's backlash is always in its teeth"))
        if command == "gear" and values.get("mate") is not None:
            if choose_role(values.get("role"), values["teeth"], values["mate"]) == "wheel":
                why = (
                    "it counts the lantern's discs, and this gear is its wheel, not the lantern (role pinion)"
                )
                found.append(("plates", why))
            else:
                why = "a lantern's pins and discs are not thinned; the backlash is in the wheel's teeth"
                found.append(("backlash", why))
        return tuple(found)


#: The lantern tooth system.
SYSTEM = LanternSystem()
