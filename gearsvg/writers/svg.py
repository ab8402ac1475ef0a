"""SVG writer (svgwrite): millimetre document, y up by flipping coordinates, native C and A.

The document's width and height are in mm and its viewBox is in mm, so one user unit is one
millimetre and the unitless stroke width is in mm too.  No transforms: y is flipped in the
coordinates themselves (svg_y = −y), which also swaps every arc's sweep direction.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Iterator
from operator import itemgetter
from typing import Any

from gearsvg.geometry import Arc, Contour, Cubic, Drawing, Line, MarkCircle, MarkLine, MarkText, Pattern, Vec
from gearsvg.limits import MM_PER_INCH
from gearsvg.numfmt import (
    DEFAULT_DECIMALS,
    SLOT,
    NumberTemplate,
    fmt,
    fmt_many,
    fmt_units,
    straight_when_written,
    units,
)
from gearsvg.records import NamedTuple
from gearsvg.writers import full_circle

__all__ = [
    "PathSlots",
    "SvgOptions",
    "marks_group",
    "page_document",
    "path_data",
    "path_pieces",
    "to_svg",
    "xml_bytes",
]

#: Blank space (mm) around the drawing, so that the stroke is not clipped by the page edge.
MARGIN_MM = 1.0


class SvgOptions(NamedTuple):
    """How the SVG looks; the geometry is fixed by the drawing."""

    stroke: str = "black"
    stroke_width_mm: float = 0.1
    mark_color: str = "blue"
    precision: int = DEFAULT_DECIMALS
    #: Unit of the document's width and height ("mm" or "in"); the viewBox stays in mm.
    units: str = "mm"
    #: (x, y, width, height) in mm of the page, e.g. a sheet; None: the drawing plus a margin.
    page: tuple[float, float, float, float] | None = None


def document_size(w_mm: float, h_mm: float, units: str) -> tuple[str, str]:
    """Width and height attributes in the asked unit."""
    if units == "in":
        return f"{fmt(w_mm / MM_PER_INCH, 5)}in", f"{fmt(h_mm / MM_PER_INCH, 5)}in"
    if units != "mm":
        raise ValueError(f"units {units!r} is not one of mm, in")
    return f"{fmt(w_mm, 3)}mm", f"{fmt(h_mm, 3)}mm"


def page_box(drawing: Drawing, options: SvgOptions) -> tuple[float, float, float, float]:
    """(x, y, w, h) in mm of the page: the asked page, or the drawing's bounds plus a margin."""
    if options.page is not None:
        return options.page
    xmin, ymin, xmax, ymax = drawing.bounds()
    pad = MARGIN_MM + options.stroke_width_mm
    return xmin - pad, ymin - pad, (xmax - xmin) + 2 * pad, (ymax - ymin) + 2 * pad


def _circle_path_data(center: Vec, radius: float, ccw: bool, precision: int) -> str:
    """A full circle as two half arcs about its rounded centre, with its rounded radius.

    With (cx, cy) and R the exact centre and radius rounded, the end points are written as
    (cx ± R, cy), exact sums of rounded numbers: the chord is then exactly 2R, and a reader
    (SVG 1.1, F.6.5) puts both halves' centre at the chord's midpoint, the rounded centre,
    with radius R.  Rounding the end points themselves instead makes the chord differ from 2R
    by up to a rounding step δ, which moves each half's centre by about √(2·R·δ).
    """
    cx, cy, r = units(center.x, precision), units(-center.y, precision), units(radius, precision)
    x0, x1, y, rr = (fmt_units(v, precision) for v in (cx + r, cx - r, cy, r))
    sweep = 0 if ccw else 1  # y flipped: a CCW circle turns clockwise on the page
    return f"M {x0} {y} A {rr} {rr} 0 0 {sweep} {x1} {y} A {rr} {rr} 0 0 {sweep} {x0} {y} Z"


def _half_circle_radius(seg: Arc, r: str, precision: int) -> str:
    """The radius to write for a half circle that is not a whole circle's (a plate's end), so
    that readers put its centre right.

    A reader finds an arc's centre from its end points and radius.  For a half circle that is
    ill-conditioned: if the rounded radius exceeds half the rounded chord by ε, the centre
    moves sideways by √(2rε), 0.01 mm for ε = 2 µm on a 25 mm circle, and the two halves of a
    circle get different centres.  When the rounded end points lie closer together than the
    rounded diameter, the radius is written as half their distance, rounded down; a reader
    then scales it up to exactly half the chord (SVG 1.1, F.6.6), which puts the centre
    midway between the end points, within the rounding of the true centre.  Compared in exact
    decimal integers, so a circle whose end points round exactly keeps its written radius.
    """
    dx = units(seg.end.x, precision) - units(seg.start.x, precision)
    dy = units(seg.end.y, precision) - units(seg.start.y, precision)
    chord2 = dx * dx + dy * dy
    written = units(float(r), precision)
    if 4 * written * written <= chord2:
        return r
    return fmt_units(math.isqrt(chord2) // 2, precision)


def path_data(contour: Contour, precision: int = DEFAULT_DECIMALS) -> str:
    """The ``d`` attribute of one closed contour, in flipped (y-down) coordinates.

    Arcs: A r r 0 large sweep x y, where a CCW arc (in y-up terms) has sweep flag 0 once y
    is flipped, and large is 1 when |sweep| > π.

    Every number is written as :func:`~gearsvg.numfmt.fmt` writes it; the coordinates of the
    whole contour are formatted in one run (:func:`~gearsvg.numfmt.fmt_many`) and dropped into
    a template of the commands, which is what makes a 10000-tooth gear quick.
    """
    if isinstance(contour.segments, Pattern):
        return b" ".join(_pattern_path_data(contour.segments, precision)).decode("ascii")
    circle = full_circle(contour)
    if circle is not None and units(circle[1], precision) > 0:
        return _circle_path_data(*circle, precision)
    first = contour.segments[0].start
    done: list[str] = []
    pieces = ["M %s %s"]
    nums: list[float] = [first.x, -first.y]
    radii: dict[float, str] = {}
    for i, seg in enumerate(contour.segments):
        if i % PATH_CHUNK == PATH_CHUNK - 1:  # a few thousand segments at a time: less memory
            done.append(" ".join(pieces) % tuple(fmt_many(nums, precision)))
            pieces, nums = [], []
        kind = type(seg)
        if kind is Cubic:
            _, (x1, y1), (x2, y2), (x3, y3) = seg  # type: ignore[misc]
            pieces.append("C %s %s %s %s %s %s")
            nums += (x1, -y1, x2, -y2, x3, -y3)
        elif kind is Line or straight_when_written((seg.end - seg.start).norm(), precision):
            end = seg.end
            pieces.append("L %s %s")
            nums += (end.x, -end.y)
        else:
            assert isinstance(seg, Arc)
            large = 1 if abs(seg.sweep) > math.pi else 0
            sweep = 0 if seg.sweep > 0 else 1
            r = radii.get(seg.radius)
            if r is None:
                r = radii[seg.radius] = fmt(seg.radius, precision)
            if abs(abs(seg.sweep) - math.pi) <= 1e-9:
                r = _half_circle_radius(seg, r, precision)
            end = seg.end
            pieces.append(f"A {r} {r} 0 {large} {sweep} %s %s")
            nums += (end.x, -end.y)
    pieces.append("Z")
    done.append(" ".join(pieces) % tuple(fmt_many(nums, precision)))
    return " ".join(done)


#: Segments formatted at a time by :func:`path_data`.
PATH_CHUNK = 4096

#: |sweep − π| below which an arc is written as a half circle (radians; far below any
#: tooth's arcs, which never sweep half a turn).
HALF_CIRCLE = 1e-9


def path_pieces(contour: Contour, precision: int = DEFAULT_DECIMALS) -> Iterator[bytes]:
    """:func:`path_data` in pieces of ASCII, to be joined with spaces, made as they are asked
    for: a patterned contour's chunks, which a document puts in without joining them first
    and without ever holding them as a str (a large gear's megabytes twice less)."""
    if isinstance(contour.segments, Pattern):
        return _pattern_path_data(contour.segments, precision)
    return iter((path_data(contour, precision).encode("ascii"),))


def _pattern_path_data(pattern: Pattern, precision: int) -> Iterator[bytes]:
    """:func:`path_data` of a patterned contour, the same text in pieces to be joined with
    spaces, from each copy's turned points.

    The commands are the period's, once per copy, as a :class:`~gearsvg.numfmt.NumberTemplate`
    filled a chunk of copies at a time; the numbers are each copy's points
    (:meth:`Pattern.flat_xy`), y negated, the next copy's first point ending the copy's last
    segment.  No segment is made, and no string per number.  Only the first of the pattern's
    blocks (:attr:`Pattern.blocks`) is formatted: each later block's text is the first's
    words, swapped and negated (:class:`_BlockTurns`).
    """
    period = pattern.period
    if any(type(seg) is Arc and abs(abs(seg.sweep) - math.pi) <= HALF_CIRCLE for seg in period):
        # A half circle's radius may depend on its rounded ends, copy by copy: the plain way.
        yield path_data(Contour(tuple(pattern), "CUT"), precision).encode("ascii")
        return
    pieces: list[str] = []
    picks: list[int] = []  # a copy's points (see Pattern.starts), then the next copy's first
    starts = pattern.starts
    first_x, first_y = pattern.turned_xy(0, flip_y=True)
    after = len(first_x)
    for i, seg in enumerate(period):
        end = starts[i + 1] if i + 1 < len(period) else after
        if type(seg) is Cubic:
            pieces.append(CUBIC_SLOTS)
            picks += (starts[i] + 1, starts[i] + 2, end)
        elif type(seg) is Line or straight_when_written((seg.end - seg.start).norm(), precision):
            pieces.append(LINE_SLOTS)
            picks.append(end)
        else:
            assert isinstance(seg, Arc)
            large = 1 if abs(seg.sweep) > math.pi else 0
            sweep = 0 if seg.sweep > 0 else 1
            r = fmt(seg.radius, precision)
            pieces.append(f"A {r} {r} 0 {large} {sweep} {SLOT} {SLOT}")
            picks.append(end)
    text = " ".join(pieces)
    template = NumberTemplate(text, precision)
    per_chunk = max(1, PATTERN_CHUNK // len(period))
    mx, my = fmt_many([first_x[0], first_y[0]], precision)
    yield f"M {mx} {my}".encode("ascii")
    turned = _BlockTurns(text.split(" "), pattern.blocks, pattern.pitch) if pattern.blocks > 1 else None
    later: list[list[bytes]] = [[] for _ in range(pattern.blocks - 1)]
    for k in range(0, pattern.block, per_chunk):
        stop = min(k + per_chunk, pattern.block)
        chunk = template.fill_bytes(pattern.flat_xy(picks, k, stop, flip_y=True), stop - k)
        yield chunk
        if turned is not None:
            for texts, piece in zip(later, turned.blocks(chunk, stop - k), strict=True):
                texts.append(piece)
    for texts in later:
        yield from texts
    yield b"Z"


class _BlockTurns:
    """The text of a pattern's later blocks of copies from the first block's
    (:attr:`Pattern.blocks`): the same words, each point's numbers exactly turned.

    A block's copies are the first block's turned by exact quarter or half turns, so their
    numbers are the first block's, swapped and negated, and fmt writes −x as x with its sign
    changed (correct rounding is symmetric; "0" stays "0": fmt never writes "-0").  In SVG's
    y-down coordinates a quarter turn the pitch's way takes (x, y) to (y, −x) (to (−y, x)
    against it), a half turn to (−x, −y).  Each copy's words in a later block are picked by
    one itemgetter from its words in the first block and their negations.
    """

    def __init__(self, words: list[str], blocks: int, pitch: float) -> None:
        n = self._words = len(words)
        slots = [i for i, w in enumerate(words) if w == SLOT]
        ahead, back = (_QUARTER, _BACK) if pitch >= 0.0 else (_BACK, _QUARTER)
        turns = [_HALF] if blocks == 2 else [ahead, _HALF, back]
        #: Per later block, which of a copy's n words (< n), or of their negations (n + i),
        #: each of its words is.
        self._picks: list[itemgetter[Any]] = []
        for (x_from_y, x_negated), (y_from_y, y_negated) in turns:
            order = list(range(n))
            for i in range(0, len(slots), 2):
                x, y = slots[i], slots[i + 1]
                order[x] = (y if x_from_y else x) + (n if x_negated else 0)
                order[y] = (y if y_from_y else x) + (n if y_negated else 0)
            self._picks.append(itemgetter(*order))

    def blocks(self, chunk: bytes, copies: int) -> list[bytes]:
        """The texts of the copies of each later block that match this chunk of the first
        block's ``copies`` copies."""
        words = chunk.split(b" ")
        # Each word with its sign changed, in one text: "--" made "" and "-0" made "0" (twice:
        # two zeros in a row share a space).
        negated = (b" -" + b" -".join(words) + b" ").replace(b"--", b"")
        negated = negated.replace(b" -0 ", b" 0 ").replace(b" -0 ", b" 0 ")
        flipped = negated.split(b" ")
        n = self._words
        out: list[list[bytes]] = [[] for _ in self._picks]
        # One copy at a time: its words, then their negations (flipped has an empty word first).
        for start in range(0, copies * n, n):
            both = words[start : start + n] + flipped[start + 1 : start + 1 + n]
            for texts, pick in zip(out, self._picks, strict=True):
                texts += pick(both)
        return [b" ".join(texts) for texts in out]


#: A point's new x and y in a turned block, in SVG's y-down coordinates: each (from the old y,
#: negated).  A quarter turn the positive way takes (x, y) to (y, −x), back (−y, x), a half
#: turn (−x, −y).
_QUARTER = ((True, False), (False, True))
_BACK = ((True, True), (False, False))
_HALF = ((False, True), (True, True))


#: Segments of a patterned contour formatted at a time: a chunk's texts (some 18 kB) stay far
#: under glibc's 128 kB threshold for a mapping of their own, so each chunk reuses the memory
#: that the last one freed instead of faulting in fresh pages (a 10000-tooth SVG's minor page
#: faults 27,000 at 4096 segments, 14,000 at 1024), and the words of a chunk turned into the
#: later blocks leave no holes among the texts kept (its peak resident set 65 MiB at 1024,
#: 63 at 256, as without turned blocks).
PATTERN_CHUNK = 256

#: A cubic's and a line's commands in a path's number template.
CUBIC_SLOTS = "C " + " ".join([SLOT] * 6)
LINE_SLOTS = f"L {SLOT} {SLOT}"


def page_document(drawing: Drawing, options: SvgOptions) -> Any:
    """An empty svgwrite document for the drawing's page: size in the asked unit, a viewBox in
    mm (y flipped, see the module docstring)."""
    import svgwrite  # deferred: keeps ezdxf-only and --help runs from loading it

    x, y, w, h = page_box(drawing, options)
    return svgwrite.Drawing(
        size=document_size(w, h, options.units),
        viewBox=f"{fmt(x, 3)} {fmt(-(y + h), 3)} {fmt(w, 3)} {fmt(h, 3)}",
        debug=False,
        profile="full",
    )


class PathSlots:
    """Path data held aside while svgwrite writes a document, and put in afterwards.

    ElementTree would copy and scan megabytes of path data for characters to escape, and it
    has none (digits, signs, points, spaces and command letters), so :meth:`document_bytes`
    gives the same bytes as svgwrite writing the data itself.
    """

    def __init__(self) -> None:
        self._data: list[list[bytes]] = []

    def slot(self, data: str | Iterable[bytes]) -> str:
        """The placeholder to give svgwrite as a path's ``d``, for ``data`` (or its pieces of
        ASCII, to be joined with spaces: :func:`path_pieces`)."""
        spaced: list[bytes] = []
        for piece in [data.encode("utf-8")] if isinstance(data, str) else data:
            spaced += (b" ", piece)
        self._data.append(spaced[1:])
        return f"@path{len(self._data) - 1}@"

    def document_bytes(self, dwg: Any) -> bytes:
        """The document as :func:`xml_bytes`, with the paths' data put in.

        The pieces' bytes are joined once with the encoded declaration and document: a large
        gear's megabytes are copied once after they are made (each copy is fresh memory the
        process must fault in).  UTF-8 of a concatenation is the concatenation of the parts'.
        """
        head, *rest = dwg.tostring().split('d="@path')
        out = [XML_DECLARATION.encode("utf-8"), head.encode("utf-8")]
        for piece in rest:
            index, tail = piece.split('@"', 1)
            out += (b'd="', *self._data[int(index)], b'"', tail.encode("utf-8"))
        out.append(b"\n")
        return b"".join(out)


#: What every SVG file starts with.
XML_DECLARATION = '<?xml version="1.0" encoding="utf-8" ?>\n'


def xml_bytes(body: str) -> bytes:
    """An SVG document's text as UTF-8 bytes, after an XML declaration, ending in a newline."""
    return (XML_DECLARATION + body + "\n").encode("utf-8")


def to_svg(drawing: Drawing, options: SvgOptions | None = None) -> bytes:
    """The drawing as SVG bytes: one ``<path>`` per contour, inner contours first."""
    options = options or SvgOptions()
    dwg = page_document(drawing, options)
    sw = fmt(options.stroke_width_mm, 4)
    paths = PathSlots()
    for i, contour in enumerate(drawing.contours):
        dwg.add(
            dwg.path(
                d=paths.slot(path_pieces(contour, options.precision)),
                id=f"cut{i}",
                fill="none",
                stroke=options.stroke,
                stroke_width=sw,
            )
        )
    if drawing.marks:
        dwg.add(marks_group(dwg, drawing, options, sw))
    return paths.document_bytes(dwg)


def marks_group(dwg: Any, drawing: Drawing, options: SvgOptions, sw: str, name: str = "marks") -> Any:
    """Marks in their own group and colour, after every cut path: never cut as a part."""
    p = options.precision
    group = dwg.g(id=name, fill="none", stroke=options.mark_color, stroke_width=sw)
    lines = [mk for mk in drawing.marks if isinstance(mk, MarkLine)]
    if lines:
        d = " ".join(
            f"M {fmt(mk.start.x, p)} {fmt(-mk.start.y, p)} L {fmt(mk.end.x, p)} {fmt(-mk.end.y, p)}"
            for mk in lines
        )
        group.add(dwg.path(d=d, id="mark-lines" if name == "marks" else f"{name}-lines"))
    for mk in drawing.marks:
        if isinstance(mk, MarkCircle):
            group.add(dwg.circle(center=(fmt(mk.center.x, p), fmt(-mk.center.y, p)), r=fmt(mk.radius, p)))
        elif isinstance(mk, MarkText):
            group.add(
                dwg.text(
                    mk.text,
                    insert=(fmt(mk.position.x, p), fmt(-mk.position.y, p)),
                    font_size=fmt(mk.height, 3),
                    font_family="sans-serif",
                    text_anchor="middle",
                    fill=options.mark_color,
                    stroke="none",
                )
            )
    return group
