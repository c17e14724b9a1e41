"""Legends and boxed text panels, drawn the same way in every figure."""

from __future__ import annotations

from typing import Sequence

from . import style
from .draw import Drawing, cap_height, measure

SWATCH_W = 26.0       # legend swatch width
ROW = 21.0            # legend row pitch
PAD = 12.0            # panel padding


def swatch(d: Drawing, kind: str, x: float, y: float) -> None:
    """The legend symbol of ``kind`` in the box x..x+SWATCH_W, centred on y."""
    x1, xm = x + SWATCH_W, x + SWATCH_W / 2
    if kind == "curve":
        d.curve([(x, y + 4), (x + 9, y - 6), (x + 17, y - 6), (x1, y + 4)], style.CURVE,
                style.BOLD)
    elif kind == "reference":
        d.line((x, y), (x1, y), style.FAINT, style.MEDIUM)
    elif kind == "dashed_reference":
        d.line((x, y), (x1, y), style.FAINT, style.THIN, dash=style.DASHED, cap="butt")
    elif kind == "endpoint":
        d.dot(xm, y, style.DOT_LARGE - 0.5, style.INK, edge="white", edge_width=1.5)
    elif kind == "control":
        d.square(xm, y, style.DOT_MEDIUM + 0.5, "white", edge=style.CONTROL,
                 edge_width=style.REGULAR)
    elif kind == "handle":
        d.line((x + 2, y), (x1 - 2, y), style.HANDLE, style.REGULAR)
    elif kind == "hull":
        d.rect(x + 2, y - 7, x1 - 2, y + 7, fill=style.HULL, edge=style.HULL_EDGE)
    elif kind == "bounds":
        d.rect(x + 2, y - 7, x1 - 2, y + 7, edge=style.BOUNDS, width=style.THIN,
               dash=(3.0, 2.5))
    elif kind == "tangent":
        d.line((x, y), (x1 - 6, y), style.TANGENT, style.THIN, dash=style.DASHED)
        d.arrow_head((x1, y), (1, 0), style.TANGENT, 8, 3.5)
    elif kind == "casteljau":
        d.line((x + 1, y + 4), (xm, y - 4), style.LEVELS[0], style.THIN)
        d.line((xm, y - 4), (x1 - 1, y + 4), style.LEVELS[1], style.THIN)
        d.dot(x + 1, y + 4, style.DOT_SMALL, style.LEVELS[0])
        d.dot(xm, y - 4, style.DOT_SMALL, style.LEVELS[1])
        d.dot(x1 - 1, y + 4, style.DOT_SMALL, style.LEVELS[1])
    elif kind == "point":
        d.dot(xm, y, style.DOT_LARGE, style.HIGHLIGHT, edge="white", edge_width=1.5)
    elif kind == "ticks":
        d.line((x, y), (x1, y), style.CURVE, style.MEDIUM)
        for i in range(4):
            tx = x + 3 + i * (SWATCH_W - 6) / 3
            d.line((tx, y - 5), (tx, y + 5), style.INK, style.THIN, cap="butt")
    elif kind == "timed":
        d.dot(xm, y, style.DOT_MEDIUM, style.CURVE_ALT, edge="white", edge_width=1.25)
    elif kind == "error":
        d.line((x, y), (x1, y), style.ERROR, style.MEDIUM)
    else:
        raise ValueError(f"legend: unknown swatch kind {kind!r}")


def legend_extent(items: Sequence[tuple[str, str]], size: float = style.SMALL):
    """(width, height) of a legend's rows, without a panel."""
    width = max(SWATCH_W + 10 + measure(text, size).advance for _, text in items)
    return width, ROW * (len(items) - 1) + 14


def draw_legend(d: Drawing, items: Sequence[tuple[str, str]], x: float, y: float,
                size: float = style.SMALL) -> None:
    """Rows of (swatch kind, markup); (x, y) is the top left of the first row."""
    for i, (kind, text) in enumerate(items):
        cy = y + 7 + i * ROW
        swatch(d, kind, x, cy)
        d.text(text, x + SWATCH_W + 10, cy + cap_height(size) / 2, size, style.INK)


def headed_panel(d: Drawing, box, title: str, note: str, color=style.INK) -> None:
    """A light panel headed by a title (in ``color``) and a muted note under it,
    as the circle, motion and shape figures draw theirs."""
    x0, y0, x1, y1 = box
    d.rect(x0, y0, x1, y1, fill=style.PANEL, edge=style.PANEL_EDGE, width=style.HAIR)
    d.text(title, x0 + 14, y0 + 14 + cap_height(style.LABEL), style.LABEL, color)
    d.text(note, x0 + 14, y0 + 36 + cap_height(style.SMALL), style.SMALL, style.MUTED)


def panel(d: Drawing, box, title: str | None = None) -> float:
    """A light panel with an optional title; returns the y where content starts."""
    x0, y0, x1, y1 = box
    d.rect(x0, y0, x1, y1, fill=style.PANEL, edge=style.PANEL_EDGE, width=style.HAIR)
    if title is None:
        return y0 + PAD
    d.text(title, x0 + PAD, y0 + PAD + cap_height(style.LABEL), style.LABEL, style.INK)
    return y0 + PAD + cap_height(style.LABEL) + 12


def legend_panel(d: Drawing, items, x0: float, y0: float, width: float,
                 title: str | None = "Legend") -> float:
    """A panel holding a legend, top left at (x0, y0); returns its bottom."""
    _, h = legend_extent(items)
    head = 0.0 if title is None else cap_height(style.LABEL) + 12
    y1 = y0 + PAD + head + h + PAD
    top = panel(d, (x0, y0, x0 + width, y1), title)
    draw_legend(d, items, x0 + PAD, top)
    return y1


def legend_row(d: Drawing, items, y: float, x0: float | None = None,
               x1: float | None = None) -> None:
    """The legend as one row, centred between x0 and x1 (default: the figure)."""
    x0 = 0.0 if x0 is None else x0
    x1 = d.width if x1 is None else x1
    widths = [legend_extent([it])[0] + 26 for it in items]
    x = (x0 + x1 - sum(widths) + 26) / 2
    for item, w in zip(items, widths):
        draw_legend(d, [item], x, y)
        x += w
