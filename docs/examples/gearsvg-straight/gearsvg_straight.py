"""Straight-sided teeth for gearsvg: an example tooth system, registered through the entry
point group ``gearsvg.tooth_systems`` (see gearsvg's docs/extending.md).

A tooth of module m on z teeth: pitch radius r = m·z/2, tip r + a·m (a: --tip-height, 1 by
default), root r − 1.25·m; its
thickness on the pitch circle π·m/2 − jt/2 (jt the backlash); each flank the straight line
through its pitch point at the pressure angle φ to the radius there, narrowing outwards.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

from gearsvg.geometry import Arc, Line, Vec, polar
from gearsvg.limits import check_range
from gearsvg.profiles.period import Diameters, Period
from gearsvg.profiles.system import COMMON_LABELS, Mesh, OptionDecl

__all__ = ["SYSTEM", "StraightSpec", "StraightSystem"]

ADDENDUM = 1.0
DEDENDUM = 1.25


@dataclass(frozen=True)
class StraightSpec(Diameters):
    """One straight-sided gear."""

    tooth_system: ClassVar[str] = "straight"
    internal: ClassVar[bool] = False

    module_mm: float
    teeth: int
    pressure_angle_deg: float = 20.0
    backlash_mm: float = 0.0
    tolerance_mm: float | None = None
    curves: str = "cubic"
    #: The tip's height above the pitch circle × m (--tip-height).
    tip_height: float = ADDENDUM

    def __post_init__(self) -> None:
        check_range("module", self.module_mm)
        check_range("teeth", self.teeth)
        check_range("pressure-angle", self.pressure_angle_deg)
        check_range("backlash", self.backlash_mm)
        check_range("addendum", self.tip_height, "tip-height")
        if self.flank_point(self.root_radius_mm)[1] <= -math.pi / self.teeth:
            raise ValueError(f"teeth {self.teeth}: the spaces close below the pitch circle; give more teeth")
        if self.flank_point(self.tip_radius_mm)[1] <= 0.0:
            raise ValueError(
                f"pressure-angle {self.pressure_angle_deg:g}: the flanks meet below the tip; give less"
            )

    @property
    def pitch_radius_mm(self) -> float:
        return self.module_mm * self.teeth / 2.0

    @property
    def tip_radius_mm(self) -> float:
        return self.pitch_radius_mm + self.tip_height * self.module_mm

    @property
    def root_radius_mm(self) -> float:
        return self.pitch_radius_mm - DEDENDUM * self.module_mm

    @property
    def tooth_thickness_mm(self) -> float:
        return math.pi * self.module_mm / 2.0 - self.backlash_mm / 2.0

    def flank_point(self, radius: float) -> tuple[Vec, float]:
        """Where the upper flank (the tooth on +x) meets the circle of ``radius``, and its angle."""
        r = self.pitch_radius_mm
        beta = self.tooth_thickness_mm / (2.0 * r)
        p = polar(r, beta)
        phi = math.radians(self.pressure_angle_deg)
        u = polar(1.0, beta - phi)  # outwards, leaning towards the tooth's axis
        # |p + t·u| = radius: t² + 2t(p·u) + |p|² − radius² = 0
        pu = p.x * u.x + p.y * u.y
        t = -pu + math.sqrt(pu * pu - r * r + radius * radius)
        q = Vec(p.x + t * u.x, p.y + t * u.y)
        return q, math.atan2(q.y, q.x)


def straight_period(spec: StraightSpec, offset_mm: float = 0.0) -> Period:
    """One pitch, CCW from the bottom of the space below the tooth on +x: root arc, lower flank,
    tip arc, upper flank, root arc."""
    if offset_mm != 0.0:
        raise ValueError("kerf: this example draws no kerf")
    half = math.pi / spec.teeth
    origin = Vec(0.0, 0.0)
    ra, rf = spec.tip_radius_mm, spec.root_radius_mm
    tip, _ = spec.flank_point(ra)
    foot, _ = spec.flank_point(rf)
    low_tip, low_foot = Vec(tip.x, -tip.y), Vec(foot.x, -foot.y)
    segments = (
        Arc.between(polar(rf, -half), low_foot, origin, rf, ccw=True),
        Line(low_foot, low_tip),
        Arc.between(low_tip, tip, origin, ra, ccw=True),
        Line(tip, foot),
        Arc.between(foot, polar(rf, half), origin, rf, ccw=True),
    )
    return Period(segments, 2.0 * half, ())


_LABELS = dict(COMMON_LABELS, pressure_angle_deg="flank angle", tip_height="tip height × m")


class StraightSystem:
    """Straight-sided teeth: a gear stands alone, drawn from the size and the pressure angle."""

    name = "straight"
    summary = "straight (straight-sided teeth, an example)"
    #: Its own option: a click option when --profile straight is given (gearsvg adds it then).
    options: tuple[OptionDecl, ...] = (
        OptionDecl(
            "tip-height",
            limit="addendum",
            default=ADDENDUM,
            show_default=True,
            help="Straight teeth: the tip's height above the pitch circle × m.",
        ),
    )
    shared = frozenset({"pressure_angle_deg"})
    needs_mate = False
    mesh_check = "rotation"
    accuracy_report = "curves"

    def spec(
        self,
        *,
        module_mm: float,
        teeth: int,
        mate_teeth: int | None = None,
        backlash_mm: float | None = None,
        tolerance_mm: float | None = None,
        curves: str = "cubic",
        pressure_angle_deg: float = 20.0,
        tip_height: float = ADDENDUM,
        **options: Any,
    ) -> StraightSpec:
        return StraightSpec(
            module_mm, teeth, pressure_angle_deg, backlash_mm or 0.0, tolerance_mm, curves, tip_height
        )

    def period(self, spec: StraightSpec, offset_mm: float = 0.0) -> Period:
        return straight_period(spec, offset_mm)

    def holes(self, spec: StraightSpec, offset_mm: float = 0.0) -> tuple[Any, ...]:
        return ()

    def warnings(
        self, spec: StraightSpec, driving: bool | None = None, name: str | None = None
    ) -> tuple[str, ...]:
        return ("straight flanks are not conjugate: the ratio varies as the teeth turn",)

    def dimensions(self, spec: StraightSpec) -> dict[str, float | int | str]:
        return {
            "kind": "straight-sided",
            "module_mm": spec.module_mm,
            "teeth": spec.teeth,
            "pressure_angle_deg": spec.pressure_angle_deg,
            "pitch_diameter_mm": spec.pitch_diameter_mm,
            "tip_height": spec.tip_height,
            "tip_diameter_mm": spec.tip_diameter_mm,
            "root_diameter_mm": spec.root_diameter_mm,
            "circular_pitch_mm": spec.circular_pitch_mm,
            "tooth_thickness_mm": spec.tooth_thickness_mm,
        }

    def labels(self, spec: StraightSpec) -> dict[str, str]:
        return _LABELS

    def label(self, spec: StraightSpec) -> str:
        return self.name

    def accuracy(self, spec: StraightSpec, offset_mm: float = 0.0) -> tuple[Any, ...]:
        return ()  # lines and arcs, exact: nothing to measure

    def curve_tolerance_mm(self, spec: StraightSpec) -> float:
        return 0.0

    def pair(self, **options: Any) -> Mesh:
        raise ValueError("straight-sided pairs are not drawn by this example")

    def contact_ratio(self, mesh: Mesh) -> float:
        raise ValueError("straight-sided pairs are not drawn by this example")

    def inert_options(self, command: str, values: Any) -> tuple[tuple[str, str], ...]:
        return ()  # its one option, --tip-height, always shapes the teeth


#: The tooth system the entry point names.
SYSTEM = StraightSystem()
