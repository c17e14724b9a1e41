"""Measure the figures the stroke golden tolerance is derived from; print markdown tables.

    python -m goldens.measure_strokes            # every stroke_* case
    python -m goldens.measure_strokes NAME ...   # some cases

Same metric as the fills (goldens/support.py: excess of a render over
Skia's own error against the exact reference, 1/255 premultiplied). Renders:

- bezraster: `bezraster.render(scene)`, the stroker under test.
- ideal outline: bezraster's fill rasterizer drawing the reference region's
  own boundary (evenodd, no overlaps): what a perfect stroker feeding the
  fill rasterizer scores, so the floor of the legit figures.
- Skia's outline: bezraster's fill rasterizer drawing Skia's high-resolution
  stroke outline (nonzero, with its overlaps: inner joins through the pivot,
  round joins as circles), i.e. a near-perfect stroker whose outline
  overlaps itself.
- wrong renders (goldens/support.WRONG_STROKE: width x1.1, half-pixel
  shifts, the other join, caps dropped, the dash moved by one pixel, the
  miter limit ignored), drawn by Skia itself and by bezraster. A wrong
  render counts only where it changes the *exact* picture by more than the
  bound (its own exact reference against the case's): a change the truth
  does not show (a miter and a round join on a 170-degree corner) is not a
  wrong render.

Then, for every stroked shape where bezraster is more than 8/255 from the
reference, why (`why_table`): bezraster's own outline (Path.stroked, mapped
to device space) has its exact coverage and its ideal-accumulator coverage
computed by bezraster.testing.oracle, which splits bezraster's error into geometry
(the exact coverage of its outline against the reference), model (the
accumulator against that exact coverage: outline pieces that overlap inside
edge pixels count twice) and the rest (its render against the accumulator).

bezraster is imported from sys.path, so `PYTHONPATH=/some/snapshot` measures
a given version (the figures in docs/measurements.md say which commit).
"""

from __future__ import annotations

import argparse
import sys

import numpy as np
import skia

from goldens import stroke_oracle as so
from goldens import support as gs
from goldens.skia_scene import render_scene, skia_color, straight_rgba8

MOVE, LINE, QUAD, CLOSE = 0, 1, 2, 255


def region_path_arrays(region) -> tuple[np.ndarray, np.ndarray]:
    """A shapely (multi)polygon's rings as path arrays (fill them evenodd)."""
    verbs, points = [], []
    for poly in getattr(region, "geoms", [region]):
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        for ring in [poly.exterior, *poly.interiors]:
            xy = np.asarray(ring.coords)[:-1]
            verbs += [MOVE] + [LINE] * (len(xy) - 1) + [CLOSE]
            points.append(xy)
    return np.array(verbs, dtype=np.uint8), (np.vstack(points) if points else np.zeros((0, 2)))


def skia_path_arrays(path: skia.Path) -> tuple[np.ndarray, np.ndarray]:
    """A skia.Path as path arrays (conics as 16 quadratics, within 1e-4 px here)."""
    verbs, points = [], []
    it = skia.Path.Iter(path, False)
    while True:
        verb, pts = it.next()
        xy = [(p.x(), p.y()) for p in pts]
        if verb == skia.Path.kDone_Verb:
            break
        if verb == skia.Path.kMove_Verb:
            verbs.append(MOVE), points.append(xy[0])
        elif verb == skia.Path.kLine_Verb:
            verbs.append(LINE), points.append(xy[1])
        elif verb == skia.Path.kQuad_Verb:
            verbs.append(QUAD), points.extend(xy[1:])
        elif verb == skia.Path.kCubic_Verb:
            verbs.append(3), points.extend(xy[1:])
        elif verb == skia.Path.kConic_Verb:
            quads = skia.Path.ConvertConicToQuads(pts[0], pts[1], pts[2], it.conicWeight(), 4)
            for i in range(1, len(quads), 2):
                verbs.append(QUAD), points.extend([(quads[i].x(), quads[i].y()),
                                                   (quads[i + 1].x(), quads[i + 1].y())])
        elif verb == skia.Path.kClose_Verb:
            verbs.append(CLOSE)
    return np.array(verbs, dtype=np.uint8), np.array(points, dtype=np.float64).reshape(-1, 2)


def proxy_render(scene: dict, which: str) -> np.ndarray:
    """The scene with every stroke drawn by bezraster's *fill* rasterizer from an
    outline made here: "ideal" (the reference region) or "skia" (Skia's outline).
    Hairlines are always the reference region (Skia has no hairline outline)."""
    import bezraster as br
    W, H = scene["width"], scene["height"]
    canvas = br.Canvas(W, H, scene.get("background"))
    for shape in scene["shapes"]:
        if shape.get("fill") is not None:
            path = (br.Path.from_svg(shape["path"]) if "path" in shape
                    else br.Path.from_curves(shape["curves"]))
            canvas.fill(path, shape["fill"], fill_rule=shape.get("fill_rule", "nonzero"),
                        transform=shape.get("transform"))
        if shape.get("stroke") is None:
            continue
        c = skia_color(shape["stroke"])
        factor = so.hairline_factor(float(shape.get("stroke_width", 1.0)),
                                    shape.get("transform", so.IDENTITY))
        color = (c.fR, c.fG, c.fB, c.fA * (factor or 1.0))
        if factor is not None or which == "ideal":
            region, _ = so.stroke_region(shape, W, H)
            verbs, points = region_path_arrays(region)
            rule = "evenodd"
        else:
            verbs, points = skia_path_arrays(so.stroke_outline(shape))
            rule = "nonzero"
        if len(verbs):
            canvas.fill(br.Path.from_arrays(verbs, points), color, fill_rule=rule)
    return canvas.to_array()


def why_table(names: list[str]) -> None:
    """Split bezraster's stroke error into geometry, model and the rest (module docstring)."""
    import bezraster as br
    from bezraster.testing import oracle as to
    print("\n### Why bezraster's strokes are off (per stroked shape more than 8/255 from the "
          "reference; max 1/255)\n")
    print("| case | shape | geometry (px^2 off) | model | rest | total |")
    print("|---|---:|---|---:|---:|---:|")
    for name in names:
        sc = gs.load_scene(name)
        W, H = sc["width"], sc["height"]
        for i, sh in enumerate(sc["shapes"]):
            if sh.get("stroke") is None:
                continue
            t = sh.get("transform", list(so.IDENTITY))
            w = float(sh.get("stroke_width", 1.0))
            alone = {k: v for k, v in sh.items() if k not in ("fill", "fill_rule")}
            got = br.render({"width": W, "height": H, "shapes": [{**alone, "stroke": "#000"}]})
            got = got.to_array()[..., 3] / 255.0
            ref = so.stroke_coverage(sh, W, H)
            total = np.abs(got - ref).max() * 255
            if total <= 8:
                continue
            if so.hairline_factor(w, t) is not None:
                print(f"| {name} | {i} | hairline: not split | - | - | {total:.0f} |")
                continue
            p = br.Path.from_svg(sh["path"]) if "path" in sh else br.Path.from_curves(sh["curves"])
            tol = br.DEFAULT_TOLERANCE / so.res_scale(so.skia_matrix(t))
            outline = p.stroked(w, sh.get("line_join", "miter"), sh.get("line_cap", "butt"),
                                sh.get("miter_limit", 4.0), sh.get("dash"),
                                sh.get("dash_offset", 0.0), tolerance=tol).transformed(t)
            truth = to.truth(to.Case(name, outline.verbs, outline.points, W, H))
            geometry = np.abs(truth.exact - ref)
            print(f"| {name} | {i} | {geometry.max() * 255:.0f} ({geometry.sum():.2f}) | "
                  f"{np.abs(truth.accumulated - truth.exact).max() * 255:.0f} | "
                  f"{np.abs(got - truth.accumulated).max() * 255:.0f} | {total:.0f} |", flush=True)


def max_mean(d: np.ndarray) -> str:
    return f"{d.max(initial=0):.0f} / {d.mean() if d.size else 0:.2f}"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("cases", nargs="*")
    args = ap.parse_args(argv)
    names = args.cases or [n for n in gs.case_names() if n.startswith("stroke_")]
    dist = lambda a, b: np.abs(a - b).max(axis=-1)  # noqa: E731

    print("### Per case, legit renders (excess max / mean; 1/255 premultiplied)\n")
    print("| case | Skia vs exact | bezraster vs exact | bezraster excess | ideal outline excess "
          "| Skia's outline excess | verdict |")
    print("|---|---|---|---|---|---|---|")
    legit, wrong_rows = {}, []
    for name in names:
        scene, refs = gs.load_scene(name), gs.load_references(name)
        skia_img, exact = gs.premultiply(refs.skia), gs.premultiply(refs.exact)
        actual = gs.render_actual(scene)
        m = gs.measure(refs, actual)
        figures = {"bezraster": m}
        for which in ("ideal", "skia"):
            figures[which] = gs.measure(refs, proxy_render(scene, which))
        legit[name] = figures
        bad = gs.violations(m)
        print(f"| {name} | {max_mean(dist(skia_img, exact))} | "
              f"{max_mean(dist(gs.premultiply(actual), exact))} | "
              f"{m.excess_max} / {m.excess_mean:.3f} | "
              f"{figures['ideal'].excess_max} / {figures['ideal'].excess_mean:.3f} | "
              f"{figures['skia'].excess_max} / {figures['skia'].excess_mean:.3f} | "
              f"{'FAIL ' + '; '.join(bad) if bad else 'pass'} |", flush=True)
        for label, make in gs.WRONG_STROKE.items():
            wrong = make(scene)
            if wrong is None:
                continue
            wrong_exact = straight_rgba8(so.render_exact_cached(f"{name}-wrong", wrong)[0])
            if gs.pixel_diff(wrong_exact, refs.exact).max() <= gs.TOLERANCE.excess_max:
                continue  # a change the true picture hardly shows
            by_skia = render_scene(wrong)
            wrong_rows.append((name, label, "Skia", gs.measure(refs, by_skia)))
            wrong_rows.append((name, label, "bezraster", gs.measure(refs, gs.render_actual(wrong))))

    print("\n### Wrong renders by kind (drawn by Skia and by bezraster)\n")
    print("| wrong render | drawn by | renders | rejected | smallest excess max | median | "
          "smallest excess mean |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for label in gs.WRONG_STROKE:
        for painter in ("Skia", "bezraster"):
            rows = [r for r in wrong_rows if r[1] == label and r[2] == painter]
            if rows:
                ex = sorted(r[3].excess_max for r in rows)
                print(f"| {label} | {painter} | {len(rows)} | "
                      f"{sum(bool(gs.violations(r[3])) for r in rows)} | {ex[0]} | {ex[len(ex) // 2]} | "
                      f"{min(r[3].excess_mean for r in rows):.3f} |")

    print("\n### Wrong renders that pass\n")
    for name, label, painter, wm in wrong_rows:
        if not gs.violations(wm):
            print(f"- {name}, {label} by {painter}: excess {wm.excess_max} / {wm.excess_mean:.3f}")

    why_table(names)

    print("\n### Summary\n")
    for which in ("bezraster", "ideal", "skia"):
        worst = max(legit.values(), key=lambda f: f[which].excess_max)[which].excess_max
        who = [n for n, f in legit.items() if f[which].excess_max == worst]
        mean = max(f[which].excess_mean for f in legit.values())
        passing = sum(not gs.violations(f[which]) for f in legit.values())
        print(f"- {which}: largest excess_max {worst} ({', '.join(who)}), largest excess_mean "
              f"{mean:.3f}; {passing} of {len(legit)} cases within the bound")
    for painter in ("Skia", "bezraster"):
        rows = [r for r in wrong_rows if r[2] == painter]
        if rows:
            low = min(r[3].excess_max for r in rows)
            print(f"- wrong renders by {painter}: {sum(bool(gs.violations(r[3])) for r in rows)} of "
                  f"{len(rows)} rejected; smallest excess_max {low} "
                  f"({', '.join(f'{n} {lab}' for n, lab, p, w in rows if p == painter and w.excess_max == low)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
