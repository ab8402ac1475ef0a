"""A gear's dimensions, as ``gearsvg info`` prints them: one value per key, in a fixed order.

Each key carries its unit (``tip_diameter_mm``, ``pressure_angle_deg``); the command line only
labels and formats what :func:`gear_dimensions` returns.
"""

from __future__ import annotations

from gearsvg.parts.spec import GearSpec
from gearsvg.profiles.system import Value

__all__ = ["Value", "gear_dimensions"]


def gear_dimensions(spec: GearSpec) -> dict[str, Value]:
    """Every dimension of the gear, keyed by name and unit, in the order they are printed: its
    tooth system's (gearsvg.profiles.system.ToothSystem.dimensions), then its body's (a ring's
    rim, or the bore), then the teeth's notes (keys ending in ``_note``)."""
    teeth = spec.system.dimensions(spec.tooth)
    dims = {k: v for k, v in teeth.items() if not k.endswith("_note")}
    if spec.internal:
        assert spec.rim_diameter_mm is not None
        dims["rim_diameter_mm"] = spec.rim_diameter_mm
    elif spec.bore_mm is not None:
        dims["bore_mm"] = spec.bore_mm
    dims.update((k, v) for k, v in teeth.items() if k.endswith("_note"))
    return dims
