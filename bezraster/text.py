"""Simple text layout: strings to glyph-outline Paths with the bundled font.

The layout is what figure labels need and no more: one glyph per character
through the font's cmap (a character the font lacks draws ``.notdef``, a
box), advances from ``hmtx``, pair kerning from the legacy ``kern`` table
(GPOS is not read), ``\\n`` for line breaks.  No shaping, no bidi, no
ligatures, no hinting.

Coordinates are device space, y down; ``size`` is the em size in pixels.  A
glyph outline is extracted once per font, flipped to y-down font units and
cached as (verbs, points) arrays; laying out a string is then a few
dictionary lookups per character and one vectorized scale-and-offset of
all points, so thousands of glyphs take milliseconds.

The bundled font is a subset of DejaVu Sans (see ``data/``).
"""

from __future__ import annotations

import functools
import os
from typing import NamedTuple

import numpy as np
from fontTools.pens.boundsPen import BoundsPen
from fontTools.ttLib import TTFont

from .path import Path, _check_number
from .pen import PathPen

DEFAULT_FONT = os.path.join(os.path.dirname(__file__), "data", "DejaVuSans-subset.ttf")
ANCHORS = ("start", "middle", "end")
BASELINES = ("alphabetic", "top", "middle", "central", "bottom")

_FLIP = (1.0, 0.0, 0.0, -1.0, 0.0, 0.0)  # font units are y-up


class Font:
    """A TrueType/OpenType font prepared for layout: metrics, cmap, advances,
    kerning pairs, and a cache of glyph outlines in y-down font units."""

    def __init__(self, path: str):
        self.path = path
        tt = TTFont(path)
        self._tt = tt
        self.glyph_set = tt.getGlyphSet()
        self.units_per_em = tt["head"].unitsPerEm
        hhea = tt["hhea"]
        self.ascender, self.descender, self.line_gap = hhea.ascent, hhea.descent, hhea.lineGap
        self.cmap = tt.getBestCmap() or {}
        self.advances = {name: adv for name, (adv, _) in tt["hmtx"].metrics.items()}
        self.kerning: dict[tuple[str, str], int] = {}
        if "kern" in tt:
            for table in tt["kern"].kernTables:
                if getattr(table, "format", None) == 0 and hasattr(table, "kernTable"):
                    self.kerning.update(table.kernTable)
        self._outlines: dict[str, tuple[np.ndarray, np.ndarray]] = {}
        self._ink: dict[str, tuple[float, float, float, float] | None] = {}
        self.x_height = self._height("OS/2", "sxHeight", "x", 0.5)
        self.cap_height = self._height("OS/2", "sCapHeight", "H", 0.7)

    def _height(self, table: str, attr: str, glyph_char: str, fallback_em: float) -> float:
        """A vertical metric from OS/2, else from a reference glyph's top."""
        value = getattr(self._tt[table], attr, 0) if table in self._tt else 0
        if value:
            return float(value)
        name = self.cmap.get(ord(glyph_char))
        ink = self.ink_bounds(name) if name else None
        return float(-ink[1]) if ink else fallback_em * self.units_per_em

    def glyph_name(self, char: str) -> str:
        return self.cmap.get(ord(char), ".notdef")

    def outline(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """(verbs, points) of a glyph in y-down font units, cached."""
        cached = self._outlines.get(name)
        if cached is None:
            pen = PathPen(self.glyph_set, transform=_FLIP)
            self.glyph_set[name].draw(pen)
            cached = (pen.path.verbs, pen.path.points)
            self._outlines[name] = cached
        return cached

    def ink_bounds(self, name: str) -> tuple[float, float, float, float] | None:
        """Tight (xmin, ymin, xmax, ymax) of a glyph, y-down font units; None if blank."""
        if name not in self._ink:
            pen = BoundsPen(self.glyph_set)
            self.glyph_set[name].draw(pen)
            b = pen.bounds
            self._ink[name] = None if b is None else (b[0], -b[3], b[2], -b[1])
        return self._ink[name]


@functools.lru_cache(maxsize=8)
def load_font(path: str | None = None) -> Font:
    """The font at ``path`` (default: the bundled DejaVu Sans subset), loaded once."""
    return Font(DEFAULT_FONT if path is None else path)


def _font(font) -> Font:
    if font is None or isinstance(font, Font):
        return font or load_font()
    if isinstance(font, (str, os.PathLike)):
        return load_font(os.path.abspath(os.fspath(font)))
    raise TypeError(f"text: font must be None, a file path or a Font, got {type(font).__name__}")


class TextMetrics(NamedTuple):
    """Extent of laid-out text, in the device coordinates ``text_path`` uses.

    ``advance``: width of the widest line (sum of advances and kerning);
    ``box``: (x0, y0, x1, y1) of the line boxes (advance by ascender to
    descender of every line), the space text reserves; ``ink``: tight bounds
    of the glyph outlines, None if nothing is drawn (spaces only);
    ``line_height``: distance between baselines.
    """

    advance: float
    box: tuple[float, float, float, float]
    ink: tuple[float, float, float, float] | None
    line_height: float


class _Layout(NamedTuple):
    glyphs: list[tuple[str, float, float]]  # name, pen x, baseline y (device px)
    metrics: TextMetrics
    scale: float


def _line_advances(font: Font, line: str, kerning: bool) -> tuple[list[str], list[float]]:
    """Glyph names of a line and the pen position (font units) before each."""
    names, xs = [], []
    pen, prev = 0.0, None
    for ch in line:
        if ch == "\r":
            continue
        name = font.glyph_name(" " if ch == "\t" else ch)
        if kerning and prev is not None:
            pen += font.kerning.get((prev, name), 0)
        names.append(name)
        xs.append(pen)
        pen += font.advances.get(name, 0)
        prev = name
    xs.append(pen)  # the line's advance
    return names, xs


def _layout(text, size, x, y, font, anchor, baseline, line_height, kerning) -> _Layout:
    where = "text_path"
    if not isinstance(text, str):
        raise TypeError(f"{where}: text must be a str, got {type(text).__name__}")
    size = _check_number(where, "size", size)
    if size <= 0:
        raise ValueError(f"{where}: size={size!r} must be > 0")
    x, y = _check_number(where, "x", x), _check_number(where, "y", y)
    if anchor not in ANCHORS:
        raise ValueError(f"{where}: anchor={anchor!r}, expected one of {', '.join(ANCHORS)}")
    if baseline not in BASELINES:
        raise ValueError(f"{where}: baseline={baseline!r}, expected one of {', '.join(BASELINES)}")
    f = _font(font)
    s = size / f.units_per_em
    asc, desc = f.ascender * s, -f.descender * s  # both >= 0 for sane fonts
    if line_height is None:
        lh = (f.ascender - f.descender + f.line_gap) * s
    else:
        lh = _check_number(where, "line_height", line_height) * size
    lines = text.split("\n")
    n = len(lines)
    # y of the first baseline for each vertical alignment of the text block
    first = {"alphabetic": y, "top": y + asc, "bottom": y - desc - (n - 1) * lh,
             "middle": y + f.x_height * s / 2 - (n - 1) * lh / 2,
             "central": y + (asc - desc) / 2 - (n - 1) * lh / 2}[baseline]
    glyphs: list[tuple[str, float, float]] = []
    ink = []
    spans = []  # (left, right) of each line
    for i, line in enumerate(lines):
        names, xs = _line_advances(f, line, kerning)
        width = xs[-1] * s
        left = x - {"start": 0.0, "middle": width / 2, "end": width}[anchor]
        base = first + i * lh
        spans.append((left, left + width))
        for name, gx in zip(names, xs):
            px = left + gx * s
            glyphs.append((name, px, base))
            b = f.ink_bounds(name)
            if b is not None:
                ink.append((px + b[0] * s, base + b[1] * s, px + b[2] * s, base + b[3] * s))
    widest = max(r - l for l, r in spans)
    box = (min(l for l, _ in spans), first - asc, max(r for _, r in spans),
           first + (n - 1) * lh + desc)
    ink_box = None
    if ink:
        a = np.array(ink)
        ink_box = (float(a[:, 0].min()), float(a[:, 1].min()),
                   float(a[:, 2].max()), float(a[:, 3].max()))
    return _Layout(glyphs, TextMetrics(widest, box, ink_box, lh), s)


def text_path(text: str, size: float, x: float = 0.0, y: float = 0.0, font=None,
              anchor: str = "start", baseline: str = "alphabetic",
              line_height: float | None = None, kerning: bool = True) -> Path:
    """The outlines of ``text`` as one Path, in y-down device space.

    ``size`` is the em size in px.  (x, y) is the anchor point: ``anchor``
    says which end (or the middle) of each line is at x; ``baseline`` which
    line of the text block is at y: "alphabetic" (the first line's
    baseline), "top" (its ascender), "bottom" (the last line's descender),
    "middle" (halfway up the x-height, block-centered) or "central" (the
    middle of the ascender-descender box, block-centered).  ``line_height``
    is a multiple of ``size`` (default: the font's ascender - descender +
    line gap).  ``font`` is None (bundled DejaVu Sans), a font file or a Font.
    """
    lay = _layout(text, size, x, y, font, anchor, baseline, line_height, kerning)
    f = _font(font)
    verb_parts, point_parts, offsets, counts = [], [], [], []
    for name, px, py in lay.glyphs:
        verbs, pts = f.outline(name)
        if len(verbs):
            verb_parts.append(verbs)
            point_parts.append(pts)
            offsets.append((px, py))
            counts.append(len(pts))
    if not verb_parts:
        return Path()
    points = np.concatenate(point_parts) * lay.scale
    points += np.repeat(np.array(offsets), counts, axis=0)
    if not np.isfinite(points).all():
        raise ValueError("text_path: coordinates overflow (size or position too large)")
    return Path._from_trusted_arrays(np.concatenate(verb_parts), points)


def measure_text(text: str, size: float, x: float = 0.0, y: float = 0.0, font=None,
                 anchor: str = "start", baseline: str = "alphabetic",
                 line_height: float | None = None, kerning: bool = True) -> TextMetrics:
    """Advance, line box and ink bounds of ``text`` placed as ``text_path`` would."""
    return _layout(text, size, x, y, font, anchor, baseline, line_height, kerning).metrics


def text_width(text: str, size: float, font=None, kerning: bool = True) -> float:
    """Advance width in px of the widest line of ``text``."""
    return measure_text(text, size, font=font, kerning=kerning).advance
