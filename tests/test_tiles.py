"""Big canvases as tiles (bezraster.tools.tiles, render --tile): tiles put together
are the single-canvas render, calls are culled by their boxes (and the boxes
hold everything a call draws), canvases beyond the Canvas limit, the index,
bad input."""

from __future__ import annotations

import io
import json
import math
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from PIL import Image

import bezraster as br
from bezraster.tools import tiles
from bezraster.tools.cli import main
from bezraster.display import play
from bezraster.scene import plan

COLORS = ["#1f77b4", "#ff7f0ecc", "#2ca02c80", "#d6272840", "black"]


def blob(rng, width, height, closed=True) -> list:
    """A closed (or open) chain of cubics, anywhere on and around the canvas."""
    k = int(rng.integers(2, 6))
    center = rng.uniform(-0.1, 1.1, 2) * (width, height)
    knots = center + rng.normal(0, max(width, height) / 5, (k, 2))
    curves = []
    for j in range(k if closed else k - 1):
        a, b = knots[j], knots[(j + 1) % k]
        c1, c2 = a + rng.normal(0, 20, 2), b + rng.normal(0, 20, 2)
        curves.append([a.tolist(), c1.tolist(), c2.tolist(), b.tolist()])
    return curves


def fill_scene(seed: int, width: int, height: int, shapes: int = 12) -> dict:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(shapes):
        shape = {"curves": blob(rng, width, height), "fill": COLORS[i % len(COLORS)],
                 "fill_rule": ["nonzero", "evenodd"][i % 2]}
        if i % 3 == 0:
            shape["transform"] = [1.1, 0.2, -0.3, 0.9, float(rng.uniform(-20, 20)), 3.5]
        out.append(shape)
    return {"width": width, "height": height, "background": "white", "shapes": out}


def render_tiled(doc, tile: int, tmp_path: Path, **options) -> np.ndarray:
    folder = tmp_path / f"tiles{tile}"
    report = br.render_many([_write(tmp_path, doc)], folder, tile=tile, jobs=1,
                            err=io.StringIO(), **options)
    assert report.exit_status == 0, report.failed
    return tiles.assemble(str(folder))


def _write(folder: Path, doc, name="scene.json") -> str:
    path = folder / name
    path.write_text(json.dumps(doc))
    return str(path)


# ------------------------------------------------- tiles = the single canvas
def simple_fills(seed: int, width: int, height: int, shapes: int = 10) -> dict:
    """Ellipses (arcs), convex polygons and rectangles, each a path that does not
    overlap itself, anywhere on and around the canvas, some transformed."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(shapes):
        cx, cy = rng.uniform(-0.1, 1.1, 2) * (width, height)
        r = float(rng.uniform(3, max(width, height) / 3))
        if i % 3 == 0:
            path = (f"M {cx - r} {cy} A {r} {0.6 * r} 0 1 0 {cx + r} {cy} "
                    f"A {r} {0.6 * r} 0 1 0 {cx - r} {cy} Z")
        elif i % 3 == 1:
            angles = np.sort(rng.uniform(0, 2 * np.pi, int(rng.integers(3, 9))))
            path = "M " + " L ".join(f"{cx + r * np.cos(a)} {cy + r * np.sin(a)}"
                                     for a in angles) + " Z"
        else:
            path = f"M {cx} {cy} h {r} v {r / 2} h {-r} Z"
        shape = {"path": path, "fill": COLORS[i % len(COLORS)],
                 "fill_rule": ["nonzero", "evenodd"][i % 2]}
        if i % 4 == 0:
            shape["transform"] = [1.1, 0.2, -0.3, 0.9, float(rng.uniform(-20, 20)), 3.5]
        out.append(shape)
    return {"width": width, "height": height, "background": "white", "shapes": out}


@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 2**31), tile=st.sampled_from([16, 37, 64, 100]),
       width=st.integers(40, 260), height=st.integers(30, 200))
def test_filled_tiles_equal_the_single_canvas_to_the_bit(tmp_path, seed, tile, width, height):
    doc = simple_fills(seed, width, height)
    whole = br.render(doc).to_array()
    assert np.array_equal(render_tiled(doc, tile, tmp_path), whole)


def test_a_misplaced_tile_fails_the_comparison(tmp_path, monkeypatch):
    """The equality above can fail: tiles drawn half a pixel off do not match."""
    doc = simple_fills(7, 200, 150)
    whole = br.render(doc).to_array()
    real_fill = br.Canvas.fill

    def half_a_pixel_off(self, path, color, transform=None, **options):
        a, b, c, d, e, f = transform
        return real_fill(self, path, color, transform=(a, b, c, d, e + 0.5, f), **options)
    monkeypatch.setattr(br.Canvas, "fill", half_a_pixel_off)
    assert not np.array_equal(render_tiled(doc, 64, tmp_path), whole)


STROKES = [  # strokes that do not cross themselves, across tile seams (identity pen matrix)
    {"path": "M 10 10 C 90 -20 140 160 190 40", "stroke": "#1f77b4", "stroke_width": 6,
     "line_cap": "round"},
    {"path": "M 20 130 L 70 20 L 120 130 L 170 20", "stroke": "#000000c0", "stroke_width": 9,
     "line_join": "miter", "miter_limit": 10},
    {"path": "M 15 60 L 185 75", "stroke": "red", "stroke_width": 0},
    {"path": "M 60 20 Q 100 150 140 20", "stroke": "green", "stroke_width": 0.6},
    {"path": "M 40 40 H 160 V 110 H 40 Z", "stroke": "#ff7f0e", "stroke_width": 5,
     "line_join": "bevel"},
]


@pytest.mark.parametrize("tile", [32, 50])
def test_stroked_tiles_equal_the_single_canvas(tmp_path, tile):
    doc = {"width": 200, "height": 150, "background": "white", "shapes": STROKES}
    whole = br.render(doc).to_array()
    assert np.array_equal(render_tiled(doc, tile, tmp_path), whole)


# Known differences (strict: each fails today; when the renderer changes so
# that it passes, drop the mark).  They are the single-canvas renderer's own:
# the same scene on a larger canvas, cropped, differs from it the same way.
SELF_CROSSING_STROKE = {"curves": [
    [[48.6, 137.2], [36.2, 122.4], [85.0, 8.9], [25.0, 10.7]],
    [[25.0, 10.7], [87.5, 59.5], [71.6, 23.6], [54.0, 16.1]],
    [[54.0, 16.1], [46.2, 73.3], [128.8, 91.6], [63.5, 35.0]],
    [[63.5, 35.0], [148.1, 66.1], [98.7, 72.2], [179.5, 91.1]],
    [[179.5, 91.1], [158.8, 61.5], [106.0, 136.9], [48.6, 137.2]]],
    "closed": True, "stroke": "#c40d91", "stroke_width": 1.6, "line_join": "round"}
SELF_OVERLAPPING_FILL = {"path": (
    "M 21.58 -9.02 C -27.58 52.98 22.0 -26.26 35.97 -11.66 C 53.2 -12.46 0.29 11.33 35.88 -1.21 "
    "C 52.99 -10.21 37.22 1.63 42.85 -8.09 C 24.67 0.68 34.64 -11.61 30.65 1.89 "
    "C 2.81 -2.62 4.07 11.01 21.58 -9.02 Z"), "fill": "#ff7f0ecc", "fill_rule": "evenodd"}
SKEWED_STROKE = dict(STROKES[4], transform=[1, 0.2, 0, 1, 0, 0])


@pytest.mark.parametrize("shape,size,tile", [
    (SELF_CROSSING_STROKE, (200, 150), 32),
    (SELF_OVERLAPPING_FILL, (40, 30), 16),
], ids=["self-crossing-stroke", "self-overlapping-fill"])
def test_overlaps_are_the_same_in_tiles(tmp_path, shape, size, tile):
    """Once known differences (up to 242 and 22/255): culling off-canvas
    curves of a self-crossing stroke to chords changed its on-canvas
    coverage, and the exact overlap cut was made only in rows where the
    canvas showed a winding above 1.  The stroke is a union of pieces and
    overlaps are found by crossings now (kernels/stroke.py, exact.py), so
    neither depends on what lies outside the tile."""
    doc = {"width": size[0], "height": size[1], "background": "white", "shapes": [shape]}
    assert np.array_equal(render_tiled(doc, tile, tmp_path), br.render(doc).to_array())


@pytest.mark.xfail(strict=True, reason="known difference, see the comment above")
@pytest.mark.parametrize("shape,size,tile,why", [
    (SKEWED_STROKE, (200, 150), 32,
     "a pen matrix maps the outline after the tile's translation is folded in: rounding "
     "differs, and pixels exactly half covered flip by 1/255"),
], ids=["skewed-stroke"])
def test_known_differences_from_the_single_canvas(tmp_path, shape, size, tile, why):
    doc = {"width": size[0], "height": size[1], "background": "white", "shapes": [shape]}
    whole = br.render(doc).to_array()
    assert np.array_equal(render_tiled(doc, tile, tmp_path), whole), why


# ------------------------------------------------------------------ culling
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 2**31))
def test_a_calls_box_holds_every_pixel_it_draws(seed):
    """Culling is safe: each call drawn alone on the whole canvas touches no
    pixel outside its box (strokes with joins, caps, miters, transforms)."""
    rng = np.random.default_rng(seed)
    shape = {"curves": blob(rng, 160, 120, closed=bool(rng.integers(2))),
             "stroke": "black", "stroke_width": float(rng.choice([0, 0.5, 3, 12])),
             "line_join": str(rng.choice(["miter", "round", "bevel"])),
             "line_cap": str(rng.choice(["butt", "round", "square"])),
             "miter_limit": float(rng.uniform(1, 10)), "fill": "#0000ff80"}
    if rng.integers(2):
        shape["transform"] = [float(v) for v in rng.uniform(-1.5, 1.5, 4)] + [80.0, 60.0]
    doc = {"width": 160, "height": 120, "shapes": [shape]}
    drawing = plan(doc)
    for op in drawing.ops:
        canvas = br.Canvas(160, 120)
        play(canvas, [op])
        ys, xs = np.nonzero(canvas.to_array()[..., 3])
        if xs.size == 0:
            continue
        x0, y0, x1, y1 = tiles.op_box(op)
        assert x0 <= xs.min() and xs.max() + 1 <= x1 and y0 <= ys.min() and ys.max() + 1 <= y1


def test_a_tile_draws_only_what_crosses_it(tmp_path, monkeypatch):
    """1000 small shapes in one corner of a 4 x 4 tile grid: the other tiles
    draw nothing but their background."""
    shapes = [{"path": f"M {x} {y} h 6 v 6 h -6 Z", "fill": "#1f77b4"}
              for x in range(2, 100, 10) for y in range(2, 1000, 10)][:1000]
    doc = {"width": 400, "height": 1024, "background": "white", "shapes": shapes}
    drawn = []
    real_fill, real_fill_many = br.Canvas.fill, br.Canvas.fill_many

    def counting_fill(self, *args, **kwargs):
        drawn.append(self.width)
        return real_fill(self, *args, **kwargs)

    def counting_fill_many(self, paths, *args, **kwargs):  # display.play's runs of fills
        drawn.extend([self.width] * len(paths))
        return real_fill_many(self, paths, *args, **kwargs)
    monkeypatch.setattr(br.Canvas, "fill", counting_fill)
    monkeypatch.setattr(br.Canvas, "fill_many", counting_fill_many)
    scene = tiles.Tiled(plan(doc), 256)
    per_tile = {(c, r): len(scene.ops_in(c, r))
                for r in range(scene.grid.rows) for c in range(scene.grid.columns)}
    assert sum(per_tile[(0, r)] for r in range(4)) >= 1000  # seams: some in two tiles
    assert all(n == 0 for (c, _), n in per_tile.items() if c > 0)
    tiles.render_tile(scene, 1, 2, 0.01)
    assert drawn == []
    tiles.render_tile(scene, 0, 2, 0.01)
    assert len(drawn) >= 250


# ------------------------------------------------ beyond the Canvas limit
def test_a_canvas_wider_than_65536_px_as_tiles(tmp_path):
    """100000 x 300 px: too wide for one Canvas; a shape near the far end is
    drawn where it belongs, as a small scene of the same shape shows it."""
    far = {"path": "M 99000.5 20 C 99400 -50 99700 350 99990 280 L 99100 250 Z",
           "fill": "#d62728", "stroke": "black", "stroke_width": 3}
    doc = {"width": 100000, "height": 300, "background": "white", "shapes": [far]}
    with pytest.raises(ValueError, match="over the limit of 65536 pixels a side"):
        br.render(doc)
    out = tmp_path / "wide"
    result = CliRunner().invoke(main, ["render", _write(tmp_path, doc), "-o", str(out),
                                       "--tile", "16384"])
    assert result.exit_code == 0, result.output
    index = json.loads((out / "tiles.json").read_text())
    assert (index["width"], index["height"], index["columns"], index["rows"], index["z"]) \
        == (100000, 300, 7, 1, 3)
    last = np.asarray(Image.open(out / "3" / "6" / "0.png"))
    assert last.shape == (300, 100000 - 6 * 16384, 4)
    near = {"width": 1696, "height": 300, "background": "white",
            "shapes": [dict(far, transform=[1, 0, 0, 1, -6 * 16384, 0])]}
    assert np.array_equal(last, br.render(near).to_array())


# ------------------------------------------------------- jobs, index, errors
def test_tiles_in_two_processes_are_the_same_files(tmp_path):
    src = _write(tmp_path, fill_scene(3, 300, 200))
    one = br.render_many([src], tmp_path / "one", tile=64, jobs=1, err=io.StringIO())
    two = br.render_many([src], tmp_path / "two", tile=64, jobs=2, err=io.StringIO())
    assert one.exit_status == two.exit_status == 0
    assert len(one.rendered) == 5 * 4 and one.line().startswith("20 rendered, 0 failed")
    names = sorted(p.relative_to(tmp_path / "one") for p in (tmp_path / "one").rglob("*.png"))
    assert len(names) == 20
    for name in names + [Path("tiles.json")]:
        assert (tmp_path / "one" / name).read_bytes() == (tmp_path / "two" / name).read_bytes()


def test_several_scenes_each_get_a_folder(tmp_path):
    a = _write(tmp_path, fill_scene(1, 50, 40), "a.json")
    b = _write(tmp_path, fill_scene(2, 90, 20), "b.json")
    report = br.render_many([a, b], tmp_path / "out", tile=32, err=io.StringIO())
    assert report.exit_status == 0
    assert json.loads((tmp_path / "out" / "a" / "tiles.json").read_text())["columns"] == 2
    assert json.loads((tmp_path / "out" / "b" / "tiles.json").read_text())["columns"] == 3


def test_a_failed_tile_is_named_and_the_index_is_not_written(tmp_path, monkeypatch):
    real = tiles.render_tile

    def failing(scene, column, row, tolerance):
        if (column, row) == (1, 0):
            raise MemoryError
        return real(scene, column, row, tolerance)
    monkeypatch.setattr(tiles, "render_tile", failing)
    src = _write(tmp_path, fill_scene(4, 100, 40))
    err = io.StringIO()
    report = br.render_many([src], tmp_path / "out", tile=32, jobs=1, err=err)
    assert report.exit_status == 1
    assert [(f.input, f.reason) for f in report.failed] == [(src, "out of memory")]
    assert report.failed[0].target.endswith("2/1/0.png")
    assert not (tmp_path / "out" / "tiles.json").exists()
    assert not (tmp_path / "out" / "2" / "1" / "0.png").exists()
    assert len(report.rendered) == 7


@pytest.mark.parametrize("doc,args,message", [
    ({"width": -5, "height": 10, "shapes": []}, ["--tile", "64"],
     "width: -5 is less than or equal to the minimum of 0"),
    ({"width": 20_000_000, "height": 10, "shapes": []}, ["--tile", "16384"],
     "over the tiled limit of 16777216 pixels a side"),
    ({"width": 10, "height": 10, "shapes": []}, ["--tile", "8"], "--tile: tile must be"),
    ({"width": 10, "height": 10, "shapes": []}, ["--tile", "64", "-o", "x.png"],
     "not a .png file"),
])
def test_bad_tiled_input_is_refused_with_nothing_written(tmp_path, doc, args, message):
    out = tmp_path / "out"
    args = args if "-o" in args else args + ["-o", str(out)]
    result = CliRunner().invoke(main, ["render", _write(tmp_path, doc), *args])
    assert result.exit_code == 2, result.output
    assert message in result.output
    assert not out.exists() or list(out.rglob("*")) == []


def test_svg_is_not_tiled(tmp_path):
    svg = tmp_path / "a.svg"
    svg.write_text("<svg xmlns='http://www.w3.org/2000/svg' width='8' height='8'/>")
    result = CliRunner().invoke(main, ["render", str(svg), "-o", str(tmp_path / "t"),
                                       "--tile", "64"])
    assert result.exit_code == 2 and "--tile draws .json scenes" in result.output


def test_grid_zoom_level_holds_the_canvas():
    for width, height, tile in [(1, 1, 16), (4096, 4096, 4096), (20000, 20000, 4096),
                                (70000, 10, 4096)]:
        grid = tiles.Grid(width, height, tile)
        assert 2 ** grid.z >= max(grid.columns, grid.rows) > 2 ** (grid.z - 1) or grid.z == 0
        assert grid.columns == math.ceil(width / tile)


# Groups (opacity, blend, mask, clip), clipped shapes, gradients and fills with
# a transform: tiles once crashed on a group ('Layer' has no 'path') and culled
# a transformed fill by its untransformed box.
PAINTED = [
    {"group": [{"path": "M 4 4 H 90 V 60 H 4 Z", "fill": "#d62728"},
               {"path": "M 20 10 C 90 0 90 70 20 60 Z", "fill": "#1f77b4", "blend": "multiply"}],
     "opacity": 0.6, "clip": {"path": "M 0 0 H 70 V 70 H 0 Z"}},
    {"path": "M 0 0 H 30 V 30 H 0 Z", "transform": [1, 0.3, -0.2, 1.2, 100, 30],
     "fill": {"type": "linear", "start": [0, 0], "end": [30, 0],
              "stops": [[0, "blue"], [1, "#2ca02c80"]], "spread": "reflect"}},
    {"group": [{"path": "M 60 40 H 150 V 95 H 60 Z", "fill": "#9467bd"}],
     "mask": {"shapes": [{"path": "M 60 40 L 150 95 L 60 95 Z", "fill": "white"}],
              "mode": "alpha"}},
    {"path": "M 120 5 L 155 20 L 125 50 Z", "fill": "#ff7f0e",
     "clip": {"path": "M 110 0 H 140 V 60 H 110 Z"}},
]


@pytest.mark.parametrize("tile", [16, 37])
def test_painted_tiles_equal_the_single_canvas(tmp_path, tile):
    """Equal up to rounding: a tile draws its operations with the tile's
    translation folded into their transforms, so a transformed fill's points
    (and a gradient's inverse matrix) and a clipped fill round differently
    in a few edge pixels, by 1/255 (measured: 2 and 6 of 16000 pixels);
    everything else is bit for bit."""
    doc = {"width": 160, "height": 100, "background": "white", "shapes": PAINTED}
    whole = br.render(doc).to_array().astype(int)
    diff = np.abs(render_tiled(doc, tile, tmp_path).astype(int) - whole).max(axis=-1)
    assert diff.max() <= 1 and (diff > 0).sum() <= 16, (diff.max(), (diff > 0).sum())
    plain = {**doc, "shapes": [PAINTED[0], PAINTED[2]]}  # groups, blend, mask, clip
    (tmp_path / "plain").mkdir()
    assert np.array_equal(render_tiled(plain, tile, tmp_path / "plain"),
                          br.render(plain).to_array())
