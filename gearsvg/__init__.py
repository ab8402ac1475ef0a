"""gearsvg: gears as laser-ready SVG and DXF outlines, from exact curves.

Involute spur and ring gears, pairs, racks and planetary sets; BS 978 cycloidal clock wheels
and pinions; lantern gears; and the discs and plates of a cycloidal drive.

The library is a straight path of plain functions::

    spec = GearSpec(module_mm=3, teeth=17, pressure_angle_deg=25)   # validated, frozen
    drawing = gear_drawing(spec)                                    # contours of segments
    data = to_svg(drawing)                                          # or to_dxf(drawing)
    write_atomic("gear.svg", data)

The geometry core (spec, involute, tooth, gear, accuracy) imports no I/O library; each
writer imports its own library when it is called.  The names above are loaded on first
use, so that ``import gearsvg`` (and the command line's start-up) costs next to nothing.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

__all__ = [
    "GearSpec",
    "GeometryError",
    "__version__",
    "gear_drawing",
    "to_dxf",
    "to_svg",
    "write_atomic",
]

#: Where each lazily loaded name lives.
_LAZY = {
    "GearSpec": ".parts.spec",
    "GeometryError": ".errors",
    "gear_drawing": ".parts.gear",
    "write_atomic": ".fileio",
}

if TYPE_CHECKING:
    from gearsvg.errors import GeometryError
    from gearsvg.fileio import write_atomic
    from gearsvg.geometry import Drawing
    from gearsvg.parts.gear import gear_drawing
    from gearsvg.parts.spec import GearSpec


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name], __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


def to_svg(drawing: Drawing, **options: Any) -> bytes:
    """The drawing as SVG bytes (see :class:`gearsvg.writers.svg.SvgOptions`)."""
    from gearsvg.writers.svg import SvgOptions
    from gearsvg.writers.svg import to_svg as _to_svg

    return _to_svg(drawing, SvgOptions(**options))


def to_dxf(drawing: Drawing, **options: Any) -> bytes:
    """The drawing as DXF bytes (see :class:`gearsvg.writers.dxf.DxfOptions`)."""
    from gearsvg.writers.dxf import DxfOptions
    from gearsvg.writers.dxf import to_dxf as _to_dxf

    return _to_dxf(drawing, DxfOptions(**options))
