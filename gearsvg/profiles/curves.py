"""How every tooth system draws its curves: the curve forms, and the limits on a tolerance.

A fitted flank is drawn with n ≈ chords^k pieces of the form asked for, where ``chords`` is
the number of straight chords that would draw it within the tolerance (k in
:data:`PIECES_PER_CHORDS`); an outline of z teeth needs about z·(f·n + e) segments for f
fitted curves and e exact segments per tooth, and is refused above :data:`MAX_SEGMENTS`.
"""

from __future__ import annotations

from gearsvg.numfmt import fmt_mm

__all__ = [
    "CURVE_FORMS",
    "MAX_SEGMENTS",
    "MIN_RELATIVE_TOLERANCE",
    "PIECES_PER_CHORDS",
    "check_curve_form",
    "check_float_tolerance",
    "check_segment_budget",
]

#: How curves are drawn: cubic Béziers (SVG, DXF splines), circular arcs (biarcs, DXF
#: polylines with bulges) or straight chords (DXF polylines of lines).
CURVE_FORMS = ("cubic", "arc", "line")

#: Most segments one toothed outline may need for its tolerance: about 200 MB of segments,
#: a few hundred MB of file; beyond it the tool refuses rather than run for minutes.
MAX_SEGMENTS = 2_000_000

#: Smallest tolerance relative to the base radius: float coordinates carry about 16 digits,
#: and the fits' error is measured to about 1e-15 of the radius.
MIN_RELATIVE_TOLERANCE = 1e-12

#: Pieces of a cover against the chords that would draw the same curve within the same
#: tolerance: biarcs about their count to the power 2/3, cubics to the power 1/3 (their
#: errors grow as L³ and L⁶ against the chords' L²).
PIECES_PER_CHORDS = {"line": 1.0, "arc": 2.0 / 3.0, "cubic": 1.0 / 3.0}


def check_curve_form(curves: str) -> None:
    """Refuse a form of curve that is not one of :data:`CURVE_FORMS`."""
    if curves not in CURVE_FORMS:
        raise ValueError(f"curves {curves!r} is not one of {', '.join(CURVE_FORMS)}")


def check_float_tolerance(tolerance_mm: float, radius_mm: float, circle: str) -> None:
    """Refuse a tolerance under MIN_RELATIVE_TOLERANCE of the radius of ``circle`` ("base",
    "tip"): floats cannot draw it."""
    if tolerance_mm < MIN_RELATIVE_TOLERANCE * radius_mm:
        raise ValueError(
            f"tolerance {fmt_mm(tolerance_mm)} mm is finer than floats can draw a {circle} circle of "
            f"{fmt_mm(2 * radius_mm)} mm diameter: at least {fmt_mm(MIN_RELATIVE_TOLERANCE * radius_mm)} mm"
        )


def check_segment_budget(
    tolerance_mm: float, chords: float, curves: str, teeth: int, fitted: float, others: float
) -> None:
    """Refuse an outline of more than MAX_SEGMENTS segments: per tooth, ``fitted`` curves each
    drawn with chords^PIECES_PER_CHORDS[curves] pieces (``chords`` the chords one would need),
    and ``others`` exact segments."""
    total = teeth * (fitted * chords ** PIECES_PER_CHORDS[curves] + others)
    if total > MAX_SEGMENTS:
        raise ValueError(
            f"tolerance {fmt_mm(tolerance_mm)} mm needs about {fmt_mm(round(total))} segments for {teeth} "
            f"teeth drawn as {curves}s, more than the {fmt_mm(MAX_SEGMENTS)} allowed; "
            "raise tolerance"
        )
