"""The SVG conformance harness: renderers, the expected images, the criterion.

A case is a small document testing one rule, and its expectation, either

- ``ref``: an equivalent document written with plainer means (rects, paths,
  flat colours, plain transforms: what every renderer draws alike), drawn
  by skia.SVGDOM, an independent SVG implementation; or
- ``probes``: colours the rule fixes at points away from edges, stated in
  closed form.

Criterion, as the issue's: both images composited over white; a case
passes when at most 0.5% of its pixels differ by more than 48/255 in some
channel (probe cases: every probe within 48/255).

Any renderer can be scored on a case: ``bezraster`` (the render_svg
importable here, so ``PYTHONPATH=/some/other/tree`` scores that tree) and
``skia`` (skia.SVGDOM on the test document itself).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

NS = 'xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"'
THRESHOLD = 48           # per channel, in 1/255
MAX_BAD_FRACTION = 0.005  # of the pixels


@dataclass(frozen=True)
class Case:
    name: str
    category: str
    svg: str
    ref: str | None = None
    probes: tuple = ()      # ((x, y, (r, g, b)), ...) over white
    needs: tuple = ()       # the Canvas paint API features the rule exercises
    note: str = ""


def doc(body: str, w: int = 60, h: int = 60, attrs: str = "") -> str:
    return f'<svg {NS} width="{w}" height="{h}" {attrs}>{body}</svg>'


def size_of(svg: str) -> tuple[int, int]:
    import re
    w = re.search(r'<svg[^>]*\swidth="(\d+)"', svg)
    h = re.search(r'<svg[^>]*\sheight="(\d+)"', svg)
    return int(w.group(1)), int(h.group(1))


def render_skia(svg: str) -> np.ndarray:
    """skia.SVGDOM's image of a document with integer width and height."""
    import skia
    w, h = size_of(svg)
    dom = skia.SVGDOM.MakeFromStream(skia.MemoryStream(svg.encode()))
    surface = skia.Surface(w, h)
    canvas = surface.getCanvas()
    canvas.clear(skia.Color4f(0, 0, 0, 0))
    if dom is not None:
        dom.setContainerSize(skia.Size(w, h))
        dom.render(canvas)
    image = surface.makeImageSnapshot()
    return np.ascontiguousarray(image.toarray(colorType=skia.ColorType.kRGBA_8888_ColorType,
                                              alphaType=skia.AlphaType.kUnpremul_AlphaType))


def render_bezraster(svg: str) -> np.ndarray:
    from bezraster.svg import render_svg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return render_svg(svg).to_array()


RENDERERS = {"bezraster": render_bezraster, "skia": render_skia}


def over_white(rgba: np.ndarray) -> np.ndarray:
    a = rgba[..., 3:4].astype(np.float64) / 255.0
    return rgba[..., :3].astype(np.float64) * a + 255.0 * (1.0 - a)


def expected(case: Case) -> np.ndarray | None:
    """The expected image over white (None for a probe case)."""
    return None if case.ref is None else over_white(render_skia(case.ref))


def judge(case: Case, image: np.ndarray, reference: np.ndarray | None = None) -> tuple[bool, str]:
    """(passes, what differs) of a renderer's straight RGBA image of ``case``."""
    got = over_white(image)
    if case.ref is not None:
        ref = expected(case) if reference is None else reference
        if ref.shape != got.shape:
            return False, f"size {got.shape[1]}x{got.shape[0]}, expected {ref.shape[1]}x{ref.shape[0]}"
        bad = (np.abs(got - ref) > THRESHOLD).any(axis=-1)
        fraction = bad.mean()
        return fraction <= MAX_BAD_FRACTION, f"{bad.sum()} pixels ({100 * fraction:.2f}%) differ"
    misses = []
    for x, y, rgb in case.probes:
        if not (0 <= y < got.shape[0] and 0 <= x < got.shape[1]):
            misses.append(f"({x}, {y}) outside the image")
            continue
        value = got[y, x]
        if (np.abs(value - np.array(rgb, dtype=np.float64)) > THRESHOLD).any():
            misses.append(f"({x}, {y}) is {tuple(int(round(v)) for v in value)}, expected {rgb}")
    return not misses, "; ".join(misses) or f"{len(case.probes)} probes match"
