"""The comparison sheet: images side by side, heat maps of the differences with
their colour scale, and a table of metrics and render times (drawn by bezraster)."""

from __future__ import annotations

import importlib
import math
import os

import numpy as np

from ..canvas import Canvas
from ..path import Path
from .comparison import Comparison
from .measure import OVER, difference
from .references.cairo import cairo_module


#: Heat map colors (inferno, sampled at 9 stops) over log2(1 + diff) / 8:
#: every doubling of the difference is one equal step, 0 is black.
HEAT_STOPS = np.array([[0, 0, 0], [31, 12, 72], [85, 15, 109], [136, 34, 106], [186, 54, 85],
                       [227, 89, 51], [249, 140, 10], [249, 201, 50], [252, 255, 164]], float)
HEAT_TICKS = (0, 1, 2, 4, 8, 16, 32, 64, 128, 255)
INK, GREY, RULE = (0.1, 0.1, 0.12, 1.0), (0.38, 0.38, 0.42, 1.0), (0.82, 0.82, 0.85, 1.0)


def heat_colors(diff: np.ndarray) -> np.ndarray:
    """Differences (0..255) to RGB8 on the HEAT_STOPS scale."""
    t = np.log2(1.0 + np.clip(diff, 0, 255)) / 8.0 * (len(HEAT_STOPS) - 1)
    return np.stack([np.interp(t, np.arange(len(HEAT_STOPS)), HEAT_STOPS[:, c])
                     for c in range(3)], axis=-1).round().astype(np.uint8)


def on_checkerboard(rgba: np.ndarray, cell: int) -> np.ndarray:
    """Straight RGBA8 over a light checkerboard (transparency stays visible), RGB8."""
    h, w, _ = rgba.shape
    yy, xx = np.mgrid[0:h, 0:w]
    board = np.where((((yy // cell) + (xx // cell)) % 2)[..., None] == 0, 236.0, 206.0)
    a = rgba[..., 3:] / 255.0
    return (rgba[..., :3] * a + board * (1 - a)).round().astype(np.uint8)


class _Sheet:
    """A white bezraster Canvas with helpers to paste images and set text."""

    def __init__(self, width: int, height: int):
        self.canvas = Canvas(width, height, background="#ffffff")

    def text(self, s: str, x: float, y: float, size: float = 13, color=INK,
             anchor: str = "start") -> float:
        from ..text import measure_text, text_path
        self.canvas.fill(text_path(s, size, x, y, anchor=anchor), color)
        return measure_text(s, size).advance

    def rect(self, x, y, w, h, color) -> None:
        self.canvas.fill(Path.rect(x, y, w, h), color)

    def frame(self, x, y, w, h) -> None:
        self.canvas.stroke(Path.rect(x - 0.5, y - 0.5, w + 1, h + 1), RULE, width=1.0)

    def paste(self, rgb: np.ndarray, x: int, y: int) -> None:
        h, w, _ = rgb.shape
        view = self.canvas.to_premultiplied()
        view[y:y + h, x:x + w, :3] = rgb
        view[y:y + h, x:x + w, 3] = 255


def _enlarge(rgb: np.ndarray, k: int) -> np.ndarray:
    return rgb.repeat(k, axis=0).repeat(k, axis=1) if k > 1 else rgb


def _ms(seconds) -> str:
    if seconds is None:
        return "-"
    return f"{seconds * 1e3:.3g} ms" if seconds < 10 else f"{seconds:.1f} s"


def _version(name: str) -> str:
    try:
        if name == "skia":
            import skia
            return f"skia-python {skia.__version__}"
        if name == "cairo":
            cairo = importlib.import_module(cairo_module())
            return f"cairo {cairo.cairo_version_string()}"
        if name == "aggdraw":
            import aggdraw
            return f"aggdraw {aggdraw.VERSION}"
        if name == "bezraster":
            from .. import __version__
            return f"bezraster {__version__}"
    except Exception:  # a version string is decoration, never a failure
        pass
    return name


def sheet(c: Comparison, reference: str) -> Canvas:
    """The comparison figure of bezraster against one reference (module docstring)."""
    r = c.renderings
    exact = "exact" in r
    w, h = c.width, c.height
    k = max(1, min(8, 400 // max(w, h)))
    pw, ph = w * k, h * k
    images = [("bezraster", r["bezraster"].image), (reference, r[reference].image)]
    heats = [(f"|bezraster \u2212 {reference}|", difference(r["bezraster"].image,
                                                           r[reference].image))]
    if exact:
        images.append(("exact (oracle)", r["exact"].image))
        heats += [("|bezraster \u2212 exact|", difference(r["bezraster"].image, r["exact"].image)),
                  (f"|{reference} \u2212 exact|", difference(r[reference].image, r["exact"].image))]
    columns = 3
    rows = [images + heats[:1]] if not exact else [images, heats]
    gap, margin, label = 24, 28, 40
    notes = [n for name in r for n in r[name].notes if name == reference]
    table_rows = 1 + (3 if exact else 1)
    sheet_w = max(2 * margin + columns * pw + (columns - 1) * gap, 760)
    top = margin + 58 + 18 * len(notes)
    panels_h = len(rows) * (ph + label + 30)
    bar_h, table_h = 64, 22 * table_rows + 44 + (20 if exact else 0)
    s = _Sheet(sheet_w, top + panels_h + bar_h + table_h + margin)

    s.text(f"bezraster vs {reference}", margin, margin + 18, size=22)
    s.text(f"{os.path.basename(c.source)}   {w} \u00d7 {h} px   "
           f"{_version('bezraster')}, {_version(reference)}", margin, margin + 44, 13, GREY)
    for i, n in enumerate(notes):
        s.text(f"{reference}: {n}", margin, margin + 64 + 18 * i, 12, GREY)

    y = top
    for row in rows:
        for col, (title, content) in enumerate(row):
            x = margin + col * (pw + gap)
            s.text(title, x, y + 18, 14)
            if content.ndim == 3:
                rgb = on_checkerboard(_enlarge(content, k), max(4, 2 * k))
                name = title.split(" ")[0]
                caption = (f"{_ms(r[name].seconds)}  {r[name].timed}, median of {r[name].runs}"
                           if name in r and name != "exact" else
                           ("exact area per pixel" if name == "exact" else ""))
            else:
                rgb = _enlarge(heat_colors(content), k)
                caption = f"max {int(content.max())}, mean {content.mean():.3g}"
            s.paste(rgb, x, y + label - 12)
            s.frame(x, y + label - 12, pw, ph)
            s.text(caption, x, y + label - 12 + ph + 18, 12, GREY)
        y += ph + label + 30

    _color_bar(s, margin, y + 6, min(sheet_w - 2 * margin, 520))
    _table(s, c, reference, margin, y + bar_h + 20)
    return s.canvas


def _color_bar(s: _Sheet, x: float, y: float, width: float) -> None:
    """The heat map's scale: a gradient with the tick values under it."""
    ticks = np.array(HEAT_TICKS, float)
    pos = np.log2(1.0 + ticks) / 8.0
    t = np.linspace(0.0, 1.0, int(width))
    diff = 2.0 ** (t * 8.0) - 1.0
    bar = np.repeat(heat_colors(diff)[None, :, :], 14, axis=0)
    s.text("difference per pixel: largest premultiplied channel difference, 1/255 "
           "(log scale)", x, y + 4, 12, GREY)
    s.paste(bar, int(x), int(y + 12))
    s.frame(int(x), int(y + 12), bar.shape[1], bar.shape[0])
    for value, p in zip(HEAT_TICKS, pos):
        px = x + p * (width - 1)
        s.rect(px - 0.5, y + 26, 1, 4, GREY)
        s.text(str(value), px, y + 42, 11, GREY, anchor="middle")


def _table(s: _Sheet, c: Comparison, reference: str, x: float, y: float) -> None:
    headers = ["images compared", "max", "mean", "PSNR", f"pixels > {OVER}"]
    stops = [x, x + 230, x + 290, x + 360, x + 440]
    pairs = [("bezraster", reference)]
    if "exact" in c.renderings:
        pairs += [("bezraster", "exact"), (reference, "exact")]
    for stop, head in zip(stops, headers):
        s.text(head, stop, y, 12, GREY)
    s.rect(x, y + 6, stops[-1] + 90 - x, 1, RULE)
    for i, (a, b) in enumerate(pairs):
        m = c.pairs[(a, b)]
        row_y = y + 24 + 22 * i
        psnr = "identical" if m["psnr"] == math.inf else f"{m['psnr']:.1f} dB"
        cells = [f"{a} vs {b}", str(m["max"]), f"{m['mean']:.3g}", psnr,
                 f"{100 * m['over_8']:.2f} %"]
        for stop, cell in zip(stops, cells):
            s.text(cell, stop, row_y, 13)
    below = y + 24 + 22 * len(pairs) + 4
    if "exact" in c.renderings:
        mb, mr = c.pairs[("bezraster", "exact")]["mean"], c.pairs[(reference, "exact")]["mean"]
        closer = "bezraster" if mb < mr else reference if mr < mb else "neither"
        s.text(f"closer to the exact image (mean difference): {closer}", x, below, 13)
        below += 20
    s.text("times: median of warm runs; drawing = from parsed paths to pixels, parse + render "
           "= from the document's bytes", x, below, 12, GREY)
