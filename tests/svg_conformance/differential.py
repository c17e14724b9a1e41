"""bezraster's SVG reader against resvg on generated documents, per feature.

    python tests/svg_conformance/differential.py [documents per family] [--seed N] [--show K]

resvg (the ``resvg-py`` package, optional) is an independent SVG
implementation; where the two disagree, one of them reads the specification
differently, and the case is worth a look.  Documents are generated from a
small grammar, a family of features at a time (shapes, transforms, stroke
styles, gradients, clips, masks, groups, CSS, units), with random values, so
that no one chose them.  The criterion is the conformance harness's: over
white, at most 0.5% of the pixels may differ by more than 48/255 in some
channel.  The K worst disagreements of each family are written to
/tmp/bezraster-differential/ as SVG and a side-by-side PNG (bezraster,
resvg, difference).

Not a test: resvg has bugs and extensions of its own, and a disagreement
is a question, not a verdict.
"""

from __future__ import annotations

import argparse
import io
import os
import random
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from harness import NS, MAX_BAD_FRACTION, THRESHOLD, over_white  # noqa: E402

W = H = 64
OUT = "/tmp/bezraster-differential"


# --------------------------------------------------------------------- values
def num(rng, lo, hi, digits=2):
    return round(rng.uniform(lo, hi), digits)


def color(rng):
    r, g, b = (rng.randrange(256) for _ in range(3))
    form = rng.randrange(6)
    if form == 0:
        return f"#{r:02x}{g:02x}{b:02x}"
    if form == 1:
        return f"rgb({r},{g},{b})"
    if form == 2:
        return f"rgb({100 * r // 255}%, {100 * g // 255}%, {100 * b // 255}%)"
    if form == 3:
        return rng.choice(["red", "green", "blue", "orange", "purple", "teal", "navy", "gold",
                           "crimson", "black", "silver"])
    if form == 4:
        return f"#{r // 17:x}{g // 17:x}{b // 17:x}"
    return f"hsl({rng.randrange(360)}, {rng.randrange(101)}%, {rng.randrange(101)}%)"


def transform(rng):
    kind = rng.randrange(6)
    if kind == 0:
        return f"translate({num(rng, -10, 10)} {num(rng, -10, 10)})"
    if kind == 1:
        return f"rotate({num(rng, -180, 180)} {num(rng, 20, 44)} {num(rng, 20, 44)})"
    if kind == 2:
        return f"scale({num(rng, 0.5, 1.5)} {num(rng, 0.5, 1.5)})"
    if kind == 3:
        return f"skewX({num(rng, -30, 30)})"
    if kind == 4:
        return f"skewY({num(rng, -30, 30)})"
    a, d = num(rng, 0.6, 1.3), num(rng, 0.6, 1.3)
    return f"matrix({a} {num(rng, -0.3, 0.3)} {num(rng, -0.3, 0.3)} {d} {num(rng, -5, 5)} " \
           f"{num(rng, -5, 5)})"


def shape(rng, paint=""):
    kind = rng.randrange(7)
    if kind == 0:
        x, y = num(rng, 4, 30), num(rng, 4, 30)
        rx = f' rx="{num(rng, 0, 12)}"' if rng.random() < 0.5 else ""
        ry = f' ry="{num(rng, 0, 12)}"' if rng.random() < 0.3 else ""
        return f'<rect x="{x}" y="{y}" width="{num(rng, 8, 30)}" height="{num(rng, 8, 30)}"' \
               f'{rx}{ry} {paint}/>'
    if kind == 1:
        return f'<circle cx="{num(rng, 16, 48)}" cy="{num(rng, 16, 48)}" r="{num(rng, 5, 20)}" ' \
               f'{paint}/>'
    if kind == 2:
        return f'<ellipse cx="{num(rng, 16, 48)}" cy="{num(rng, 16, 48)}" rx="{num(rng, 5, 24)}"' \
               f' ry="{num(rng, 4, 18)}" {paint}/>'
    if kind == 3:
        pts = " ".join(f"{num(rng, 4, 60)},{num(rng, 4, 60)}" for _ in range(rng.randrange(3, 7)))
        return f'<polygon points="{pts}" {paint}/>'
    if kind == 4:
        pts = " ".join(f"{num(rng, 4, 60)},{num(rng, 4, 60)}" for _ in range(rng.randrange(2, 6)))
        return f'<polyline points="{pts}" {paint}/>'
    if kind == 5:
        return path_element(rng, paint)
    return f'<line x1="{num(rng, 4, 60)}" y1="{num(rng, 4, 60)}" x2="{num(rng, 4, 60)}" ' \
           f'y2="{num(rng, 4, 60)}" {paint}/>'


def path_element(rng, paint=""):
    d = [f"M {num(rng, 8, 56)} {num(rng, 8, 56)}"]
    for _ in range(rng.randrange(2, 6)):
        op = rng.randrange(6)
        p = lambda: f"{num(rng, 4, 60)} {num(rng, 4, 60)}"  # noqa: E731
        if op == 0:
            d.append(f"L {p()}")
        elif op == 1:
            d.append(f"C {p()} {p()} {p()}")
        elif op == 2:
            d.append(f"Q {p()} {p()}")
        elif op == 3:
            d.append(f"A {num(rng, 3, 25)} {num(rng, 3, 25)} {num(rng, 0, 90)} "
                     f"{rng.randrange(2)} {rng.randrange(2)} {p()}")
        elif op == 4:
            d.append(f"S {p()} {p()}")
        else:
            d.append(f"l {num(rng, -15, 15)} {num(rng, -15, 15)}")
    if rng.random() < 0.6:
        d.append("Z")
    return f'<path d="{" ".join(d)}" {paint}/>'


def fill_paint(rng):
    parts = [f'fill="{color(rng)}"']
    if rng.random() < 0.3:
        parts.append(f'fill-opacity="{num(rng, 0.2, 1)}"')
    if rng.random() < 0.3:
        parts.append(f'fill-rule="{rng.choice(["nonzero", "evenodd"])}"')
    return " ".join(parts)


def stroke_paint(rng):
    parts = [f'fill="{rng.choice(["none", color(rng)])}"', f'stroke="{color(rng)}"',
             f'stroke-width="{num(rng, 0.5, 8)}"']
    if rng.random() < 0.5:
        parts.append(f'stroke-linejoin="{rng.choice(["miter", "round", "bevel"])}"')
    if rng.random() < 0.5:
        parts.append(f'stroke-linecap="{rng.choice(["butt", "round", "square"])}"')
    if rng.random() < 0.3:
        parts.append(f'stroke-miterlimit="{num(rng, 1, 8)}"')
    if rng.random() < 0.4:
        dashes = ",".join(str(num(rng, 1, 8)) for _ in range(rng.randrange(1, 4)))
        parts.append(f'stroke-dasharray="{dashes}"')
        if rng.random() < 0.5:
            parts.append(f'stroke-dashoffset="{num(rng, -6, 6)}"')
    if rng.random() < 0.2:
        parts.append(f'stroke-opacity="{num(rng, 0.3, 1)}"')
    return " ".join(parts)


# ------------------------------------------------------------------- families
def fam_shapes(rng):
    return "".join(shape(rng, fill_paint(rng)) for _ in range(rng.randrange(1, 4)))


def fam_strokes(rng):
    return "".join(shape(rng, stroke_paint(rng)) for _ in range(rng.randrange(1, 3)))


def fam_transforms(rng):
    inner = shape(rng, rng.choice([fill_paint, stroke_paint])(rng))
    for _ in range(rng.randrange(1, 3)):
        inner = f'<g transform="{transform(rng)}">{inner}</g>'
    return inner


def _stops(rng):
    out = []
    offset = 0.0
    for _ in range(rng.randrange(2, 5)):
        offset = min(1.0, offset + rng.uniform(0, 0.6))
        opacity = f' stop-opacity="{num(rng, 0.3, 1)}"' if rng.random() < 0.3 else ""
        out.append(f'<stop offset="{round(offset, 2)}" stop-color="{color(rng)}"{opacity}/>')
    return "".join(out)


def fam_gradients(rng):
    units = rng.choice(["", ' gradientUnits="userSpaceOnUse"', ' gradientUnits="objectBoundingBox"'])
    user = "userSpaceOnUse" in units
    spread = rng.choice(["", ' spreadMethod="pad"', ' spreadMethod="reflect"',
                         ' spreadMethod="repeat"'])
    gt = f' gradientTransform="{transform(rng)}"' if rng.random() < 0.3 else ""
    span = (4, 60) if user else (0, 1)
    if rng.random() < 0.5:
        coords = " ".join(f'{k}="{num(rng, *span)}"' for k in ("x1", "y1", "x2", "y2"))
        grad = f'<linearGradient id="g" {coords}{units}{spread}{gt}>{_stops(rng)}</linearGradient>'
    else:
        r = num(rng, 10, 30) if user else num(rng, 0.2, 0.7)
        fx = f' fx="{num(rng, *span)}" fy="{num(rng, *span)}"' if rng.random() < 0.4 else ""
        grad = (f'<radialGradient id="g" cx="{num(rng, *span)}" cy="{num(rng, *span)}" r="{r}"'
                f'{fx}{units}{spread}{gt}>{_stops(rng)}</radialGradient>')
    return f"<defs>{grad}</defs>" + shape(rng, 'fill="url(#g)"')


def fam_clips(rng):
    units = rng.choice(["", ' clipPathUnits="userSpaceOnUse"'])
    rule = f' clip-rule="{rng.choice(["nonzero", "evenodd"])}"' if rng.random() < 0.4 else ""
    inner = shape(rng, rule)
    if rng.random() < 0.3:
        inner = f'<g transform="{transform(rng)}">{inner}</g>' if "Units" not in units else inner
    clip = f'<clipPath id="c"{units}>{inner}</clipPath>'
    target = shape(rng, f'{fill_paint(rng)} clip-path="url(#c)"')
    if rng.random() < 0.3:
        target = f'<g clip-path="url(#c)">{shape(rng, fill_paint(rng))}{shape(rng, fill_paint(rng))}</g>'
    return f"<defs>{clip}</defs>" + target


def fam_masks(rng):
    content = shape(rng, fill_paint(rng))
    if rng.random() < 0.5:
        content = f'<rect x="0" y="0" width="64" height="64" fill="{color(rng)}"/>' + content
    units = rng.choice(["", ' maskContentUnits="userSpaceOnUse"'])
    mtype = f' style="mask-type:{rng.choice(["luminance", "alpha"])}"' if rng.random() < 0.3 else ""
    mask = f'<mask id="m" x="0" y="0" width="64" height="64" maskUnits="userSpaceOnUse"' \
           f'{units}{mtype}>{content}</mask>'
    return f"<defs>{mask}</defs>" + shape(rng, f'{fill_paint(rng)} mask="url(#m)"')


def fam_groups(rng):
    body = "".join(shape(rng, fill_paint(rng)) for _ in range(rng.randrange(2, 4)))
    attrs = [f'opacity="{num(rng, 0.2, 0.9)}"']
    if rng.random() < 0.4:
        attrs.append(f'style="mix-blend-mode:{rng.choice(["multiply", "screen", "darken", "lighten", "difference"])}"')
    under = f'<rect width="64" height="32" fill="{color(rng)}"/>'
    return under + f'<g {" ".join(attrs)}>{body}</g>'


def fam_css(rng):
    c1, c2 = color(rng), color(rng)
    sheet = rng.choice([f"rect {{ fill: {c1} }} .a {{ fill: {c2} }}",
                        f"#s {{ fill: {c1}; stroke: {c2}; stroke-width: 3 }}",
                        f"g > * {{ fill: {c1} }} circle {{ fill: {c2} !important }}",
                        f"[data-k=v] {{ fill: {c1} }} * {{ stroke: {c2} }}"])
    body = (f'<g><rect id="s" class="a" data-k="v" x="6" y="6" width="30" height="24" '
            f'style="fill-opacity:{num(rng, 0.4, 1)}"/>'
            f'<circle cx="40" cy="40" r="14" fill="{color(rng)}" class="a"/></g>')
    return f"<style>{sheet}</style>" + body


def fam_units(rng):
    unit = rng.choice(["%", "mm", "pt", "px", "in", "em", "cm", "pc"])
    scale = {"%": 30, "mm": 8, "pt": 30, "px": 40, "in": 0.4, "em": 2.5, "cm": 0.8, "pc": 2.5}[unit]
    v = lambda: f"{round(rng.uniform(0.1, 1.0) * scale, 2)}{unit}"  # noqa: E731
    return (f'<rect x="{v()}" y="{v()}" width="{v()}" height="{v()}" fill="{color(rng)}"/>'
            f'<circle cx="{v()}" cy="{v()}" r="{v()}" fill="none" stroke="{color(rng)}" '
            f'stroke-width="{v()}"/>')


def fam_use(rng):
    sym = shape(rng, fill_paint(rng))
    return (f'<defs><g id="u">{sym}</g></defs>'
            f'<use href="#u" x="{num(rng, -10, 10)}" y="{num(rng, -10, 10)}"/>'
            f'<use xlink:href="#u" transform="{transform(rng)}" fill="{color(rng)}"/>')


def fam_viewbox(rng):
    vb = f"{num(rng, -10, 10)} {num(rng, -10, 10)} {num(rng, 30, 120)} {num(rng, 30, 120)}"
    par = rng.choice(["", "none", "xMidYMid meet", "xMinYMax slice", "xMaxYMin meet"])
    attrs = f'viewBox="{vb}"' + (f' preserveAspectRatio="{par}"' if par else "")
    return attrs, fam_shapes(rng)


def fam_markers(rng):
    w, h = num(rng, 3, 8), num(rng, 3, 8)
    orient = rng.choice(["", ' orient="auto"', ' orient="auto-start-reverse"', f' orient="{num(rng, 0, 90)}"'])
    units = rng.choice(["", ' markerUnits="userSpaceOnUse"', ' markerUnits="strokeWidth"'])
    vb = ' viewBox="0 0 10 10"' if rng.random() < 0.5 else ""
    marker = (f'<marker id="k" markerWidth="{w}" markerHeight="{h}" refX="{num(rng, 0, 5)}" '
              f'refY="{num(rng, 0, 5)}"{orient}{units}{vb}>'
              f'<path d="M 0 0 L 10 5 L 0 10 z" fill="{color(rng)}"/></marker>')
    which = rng.choice(["marker-start", "marker-mid", "marker-end", "marker"])
    use = f'{which}="url(#k)"' if which != "marker" else 'style="marker: url(#k)"'
    body = path_element(rng, f'fill="none" stroke="{color(rng)}" stroke-width="{num(rng, 1, 3)}" {use}')
    return f"<defs>{marker}</defs>" + body


def fam_patterns(rng):
    units = rng.choice(["", ' patternUnits="userSpaceOnUse"'])
    user = bool(units)
    size = (f'width="{num(rng, 6, 20)}" height="{num(rng, 6, 20)}"' if user
            else f'width="{num(rng, 0.1, 0.5)}" height="{num(rng, 0.1, 0.5)}"')
    pt = f' patternTransform="{transform(rng)}"' if rng.random() < 0.3 else ""
    content_units = ' patternContentUnits="objectBoundingBox"' if rng.random() < 0.2 else ""
    inner = (f'<rect width="0.05" height="0.05" fill="{color(rng)}"/>' if content_units
             else f'<circle cx="3" cy="3" r="{num(rng, 1, 4)}" fill="{color(rng)}"/>')
    pattern = f'<pattern id="p" x="{num(rng, 0, 5)}" y="{num(rng, 0, 5)}" {size}{units}{pt}{content_units}>{inner}</pattern>'
    return f"<defs>{pattern}</defs>" + shape(rng, 'fill="url(#p)" stroke="black"')


def fam_inherit(rng):
    c = color(rng)
    child = rng.choice([f'<rect x="8" y="8" width="30" height="30" fill="currentColor"/>',
                        f'<circle cx="32" cy="32" r="16" fill="inherit" stroke="currentColor" stroke-width="4"/>',
                        f'<rect x="8" y="8" width="40" height="20" visibility="hidden"/><rect x="8" y="30" width="40" height="20" visibility="visible"/>',
                        f'<g display="none"><rect width="64" height="64"/></g><rect x="20" y="20" width="20" height="20"/>',
                        f'<rect x="10" y="10" width="40" height="40" fill="url(#missing) {color(rng)}"/>',
                        f'<rect x="10" y="10" width="40" height="40" style="fill: {color(rng)}" fill="red"/>'])
    attrs = f'color="{c}" fill="{color(rng)}"'
    if rng.random() < 0.4:
        attrs += f' visibility="{rng.choice(["hidden", "visible"])}"'
    if rng.random() < 0.3:
        attrs += f' fill-opacity="{num(rng, 0.3, 1)}"'
    return f"<g {attrs}>{child}</g>"


def fam_nested(rng):
    vb = f"0 0 {num(rng, 10, 80)} {num(rng, 10, 80)}"
    par = rng.choice(["", ' preserveAspectRatio="none"', ' preserveAspectRatio="xMaxYMax slice"',
                      ' preserveAspectRatio="xMinYMid meet"'])
    inner = shape(rng, fill_paint(rng))
    if rng.random() < 0.5:
        return (f'<svg x="{num(rng, 0, 20)}" y="{num(rng, 0, 20)}" width="{num(rng, 20, 44)}" '
                f'height="{num(rng, 20, 44)}" viewBox="{vb}"{par}>{inner}</svg>')
    return (f'<defs><symbol id="s" viewBox="{vb}"{par}>{inner}</symbol></defs>'
            f'<use href="#s" x="{num(rng, 0, 20)}" y="{num(rng, 0, 20)}" width="{num(rng, 20, 44)}" '
            f'height="{num(rng, 20, 44)}"/>')


def fam_grad_refs(rng):
    stops = _stops(rng)
    base = f'<linearGradient id="a" x1="0" y1="0" x2="1" y2="{num(rng, 0, 1)}">{stops}</linearGradient>'
    kind = rng.choice(["linearGradient", "radialGradient"])
    extra = rng.choice(["", f' spreadMethod="{rng.choice(["reflect", "repeat"])}"',
                        f' gradientTransform="{transform(rng)}"'])
    geo = ' x2="0.4"' if kind == "linearGradient" else ' r="0.3"'
    ref = f'<{kind} id="b" href="#a"{geo}{extra}/>'
    target = shape(rng, rng.choice(['fill="url(#b)"', f'fill="none" stroke="url(#b)" stroke-width="{num(rng, 3, 10)}"']))
    return f"<defs>{base}{ref}</defs>" + target


FAMILIES = {"shapes": fam_shapes, "strokes": fam_strokes, "transforms": fam_transforms,
            "gradients": fam_gradients, "clips": fam_clips, "masks": fam_masks,
            "groups": fam_groups, "css": fam_css, "units": fam_units, "use": fam_use,
            "viewbox": fam_viewbox, "markers": fam_markers, "patterns": fam_patterns,
            "inherit": fam_inherit, "nested": fam_nested, "gradient-refs": fam_grad_refs}


def document(family: str, rng) -> str:
    made = FAMILIES[family](rng)
    attrs, body = made if isinstance(made, tuple) else ("", made)
    return f'<svg {NS} width="{W}" height="{H}" {attrs}>{body}</svg>'


# ---------------------------------------------------------------- renderers
def render_resvg(svg: str) -> np.ndarray:
    import resvg_py
    from PIL import Image
    # dpi: resvg-py passes its default 0 to resvg, which then draws mm, pt and in as 0 px.
    png = resvg_py.svg_to_bytes(svg_string=svg, skip_system_fonts=True, dpi=96.0)
    return np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))


def render_ours(svg: str) -> np.ndarray:
    from bezraster.svg import render_svg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return render_svg(svg).to_array()


def disagreement(a: np.ndarray, b: np.ndarray) -> float:
    """The fraction of pixels differing by more than THRESHOLD over white."""
    if a.shape != b.shape:
        return 1.0
    return float((np.abs(over_white(a) - over_white(b)) > THRESHOLD).any(axis=-1).mean())


def side_by_side(a: np.ndarray, b: np.ndarray, path: str) -> None:
    from PIL import Image
    wa, wb = over_white(a), over_white(b)
    diff = 255.0 - np.abs(wa - wb).max(axis=-1, keepdims=True).repeat(3, -1)
    strip = np.concatenate([wa, np.full((a.shape[0], 2, 3), 128.0), wb,
                            np.full((a.shape[0], 2, 3), 128.0), diff], axis=1)
    Image.fromarray(strip.astype(np.uint8)).resize((strip.shape[1] * 4, strip.shape[0] * 4),
                                                   Image.NEAREST).save(path)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("count", type=int, nargs="?", default=40)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--show", type=int, default=3)
    parser.add_argument("--families", default=",".join(FAMILIES))
    args = parser.parse_args(argv)
    os.makedirs(OUT, exist_ok=True)
    print(f"{'family':12s} {'documents':>9s} {'agree':>6s}  worst disagreements (% of pixels)")
    for family in args.families.split(","):
        rng = random.Random(f"{args.seed}-{family}")
        scores = []
        for i in range(args.count):
            svg = document(family, rng)
            try:
                theirs = render_resvg(svg)
            except Exception:  # resvg refused it: nothing to compare
                continue
            try:
                ours = render_ours(svg)
            except Exception as exc:
                scores.append((1.0, i, svg, f"{type(exc).__name__}: {exc}", None, theirs))
                continue
            scores.append((disagreement(ours, theirs), i, svg, "", ours, theirs))
        agree = sum(s[0] <= MAX_BAD_FRACTION for s in scores)
        worst = sorted(scores, key=lambda s: -s[0])[:args.show]
        print(f"{family:12s} {len(scores):9d} {agree:6d}  " +
              ", ".join(f"#{s[1]} {100 * s[0]:.1f}" for s in worst if s[0] > MAX_BAD_FRACTION))
        for frac, i, svg, error, ours, theirs in worst:
            if frac <= MAX_BAD_FRACTION:
                continue
            stem = os.path.join(OUT, f"{family}-{i}")
            with open(stem + ".svg", "w") as f:
                f.write(svg + (f"\n<!-- bezraster: {error} -->" if error else "") + "\n")
            if ours is not None:
                side_by_side(ours, theirs, stem + ".png")


if __name__ == "__main__":
    main()
