"""Big canvases as tiles: a scene drawn as independent square tiles.

``bezraster render big.json -o tiles/ --tile 4096`` writes::

    tiles/tiles.json              the index (below), written last
    tiles/{z}/{x}/{y}.png         column x, row y; edge tiles are cropped

Each tile is its own Canvas, of at most tile x tile pixels: the scene's
calls are drawn on it translated by the tile's origin (the ``transform=``
argument of Canvas.fill and Canvas.stroke), and only the calls whose
bounding box crosses the tile are drawn at all (each call's box is computed
once per scene, from the convex hull of its control points, grown by the
pen's reach for strokes).  So a tile costs in proportion to what crosses
it, memory is bounded by one tile whatever the canvas, and canvases beyond
the Canvas limit (65536 px a side) are possible, up to MAX_TILED_SIDE.

Why PNG tiles and not one Zarr array: the output is what the rest of
bezraster writes (the same encoder, metadata and atomic writes, one file
per tile, so a failed or interrupted tile costs that tile only, on any
fsspec store); any image viewer or XYZ map viewer (Leaflet, OpenLayers,
OpenSeadragon) reads it; and it needs no dependency, so tiling works
without Dask.  ``z`` is the zoom level at which a whole-world XYZ grid of
2^z x 2^z tiles holds the canvas, so that such a viewer opens it as is
(only this full-resolution level is written).

The index, ``tiles.json``::

    {"format": "bezraster-tiles", "version": 1, "source": "big.json",
     "width": 20000, "height": 20000, "tile_size": 4096, "z": 3,
     "columns": 5, "rows": 5, "tiles": "{z}/{x}/{y}.png", "tolerance": 0.01}

It is written only when every tile was rendered, so its presence means the
set is complete.  ``assemble(folder)`` puts tiles back together (for
canvases that fit in memory).
"""

from __future__ import annotations

import json
import math
from collections import OrderedDict
from dataclasses import dataclass, replace

import numpy as np

from .batch import Job, Options
from ..display import Layer, Stroke, play
from ..transforms import IDENTITY

#: Largest tiled canvas side: pixel centres stay exact in float64 far
#: beyond this; the bound keeps tile counts (and index loops) sane.
MAX_TILED_SIDE = 1 << 24
#: Most tiles one scene may make.
MAX_TILES = 1 << 20
#: Tile sides accepted (one tile must fit the Canvas limits).
MIN_TILE, MAX_TILE = 16, 16384
INDEX_NAME = "tiles.json"
TILE_PATTERN = "{z}/{x}/{y}.png"


@dataclass(frozen=True)
class Grid:
    width: int
    height: int
    tile: int

    @property
    def columns(self) -> int:
        return -(-self.width // self.tile)

    @property
    def rows(self) -> int:
        return -(-self.height // self.tile)

    @property
    def z(self) -> int:
        return max(0, math.ceil(math.log2(max(self.columns, self.rows))))

    def box(self, column: int, row: int) -> tuple[int, int, int, int]:
        """(x0, y0, x1, y1) of a tile in canvas pixels."""
        x0, y0 = column * self.tile, row * self.tile
        return x0, y0, min(x0 + self.tile, self.width), min(y0 + self.tile, self.height)

    def tile_name(self, column: int, row: int) -> tuple[str, str, str]:
        return str(self.z), str(column), f"{row}.png"


@dataclass(frozen=True)
class TileJob(Job):
    """One tile of input ``name``: batch.render_job renders it (kind "tile")."""
    column: int = 0
    row: int = 0
    tile: int = 0
    source_kind: str = "scene"   # "scene" or "example"
    run: str = ""                # the run's id: a planned scene is kept for its run only

    def render(self, options: Options, tolerance: float):
        """This tile's Canvas (batch.render_job calls this for kind "tile")."""
        return render_tile_job(self, options, tolerance)


def check_tile(tile) -> int:
    if isinstance(tile, bool) or not isinstance(tile, (int, np.integer)) \
            or not MIN_TILE <= tile <= MAX_TILE:
        raise ValueError(f"tile must be a whole number of pixels from {MIN_TILE} to "
                         f"{MAX_TILE}, got {tile!r}")
    return int(tile)


# ------------------------------------------------------ a scene, planned once
class Tiled:
    """A planned scene, its grid, and each call's device bounding box."""

    def __init__(self, drawing, tile: int):
        self.plan = drawing
        self.grid = Grid(drawing.width, drawing.height, tile)
        self.boxes = np.array([op_box(op) for op in drawing.ops],
                              dtype=np.float64).reshape(-1, 4)
        self._bands: dict[int, np.ndarray] = {}

    def ops_in(self, column: int, row: int) -> list:
        """The operations whose box crosses tile (column, row), in drawing order."""
        x0, y0, x1, y1 = self.grid.box(column, row)
        band = self._bands.get(row)
        if band is None:  # operations crossing this row of tiles, found once per row
            b = self.boxes
            band = np.nonzero((b[:, 1] <= y1) & (b[:, 3] >= y0))[0]
            self._bands = {row: band}  # rows are rendered in order: keep one
        b = self.boxes[band]
        hit = band[(b[:, 0] <= x1) & (b[:, 2] >= x0)]
        return [self.plan.ops[i] for i in hit]


_NOWHERE = (math.inf, math.inf, -math.inf, -math.inf)


def op_box(op) -> tuple[float, float, float, float]:
    """Device box of a display operation, grown by one pixel (anti-aliasing) and, for
    strokes, by the pen's reach: half the width, times the matrix's largest
    stretch, times the miter limit (or sqrt 2, for square caps).  A layer's box
    is its operations' (a layer draws nothing where they draw nothing: its
    opacity, mask and blend mode act on what they drew), cut by its clip's."""
    if isinstance(op, Layer):
        boxes = [op_box(child) for child in op.ops]
        box = (min((b[0] for b in boxes), default=math.inf),
               min((b[1] for b in boxes), default=math.inf),
               max((b[2] for b in boxes), default=-math.inf),
               max((b[3] for b in boxes), default=-math.inf))
        if op.clip is not None:
            clip = op_box(op.clip)
            box = (max(box[0], clip[0]), max(box[1], clip[1]),
                   min(box[2], clip[2]), min(box[3], clip[3]))
        return box if box[0] <= box[2] and box[1] <= box[3] else _NOWHERE
    points = op.path.points
    if len(points) == 0:
        return _NOWHERE  # crosses nothing
    a, b, c, d, e, f = op.transform or IDENTITY
    points = points @ np.array([[a, b], [c, d]]) + (e, f)
    reach = 1.0
    if isinstance(op, Stroke):
        stretch = abs(a) + abs(b) + abs(c) + abs(d)  # >= the largest singular value
        reach += 0.5 * op.style.width * stretch * max(op.style.miter_limit, math.sqrt(2.0)) + 1.0
    lo, hi = points.min(axis=0), points.max(axis=0)
    return (lo[0] - reach, lo[1] - reach, hi[0] + reach, hi[1] + reach)


def translated(op, dx: float, dy: float):
    """``op`` moved by (dx, dy) device pixels: its transform composed with the
    translation (a layer's operations, clip and mask likewise)."""
    if isinstance(op, Layer):
        mask = op.mask and replace(op.mask, ops=tuple(translated(o, dx, dy) for o in op.mask.ops))
        return replace(op, ops=tuple(translated(o, dx, dy) for o in op.ops), mask=mask,
                       clip=op.clip and translated(op.clip, dx, dy))
    a, b, c, d, e, f = op.transform or IDENTITY
    return replace(op, transform=(a, b, c, d, e + dx, f + dy))


#: Planned scenes kept per process (workers render many tiles of one scene).
_CACHE: OrderedDict = OrderedDict()
_CACHE_SIZE = 2


def tiled(name: str, kind: str, options: Options, tile: int, run: str = "") -> Tiled:
    """The scene ``name`` planned for tiles, cached per process for the run
    ``run`` (a worker outlives runs, and inputs change between them): read
    here, so that on a cluster each worker reads the input itself."""
    key = (name, kind, repr(options), tile, run)
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    from ..scene import plan
    drawing = plan(_scene_source(name, kind), scale=options.scale,
                   background=options.background, canvas_limits=False)
    _check_grid(Grid(drawing.width, drawing.height, tile), name)
    _CACHE[key] = result = Tiled(drawing, tile)
    while len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return result


def _scene_source(name: str, kind: str):
    if kind == "example":
        from .example import scene
        return scene()
    from .storage import is_url, read_bytes
    if not is_url(name):
        return name
    from ..scene_schema import SceneError, parse_json
    doc = parse_json(read_bytes(name), name)
    if not isinstance(doc, dict):
        raise SceneError([f"not a scene: expected a JSON object, got {type(doc).__name__}"], name)
    return doc


def _check_grid(grid: Grid, name: str) -> None:
    from ..scene_schema import SceneError
    problems = [f"{key}: {value} pixels is over the tiled limit of {MAX_TILED_SIDE} pixels "
                f"a side" for key, value in (("width", grid.width), ("height", grid.height))
                if value > MAX_TILED_SIDE]
    if not problems and grid.columns * grid.rows > MAX_TILES:
        problems.append(f"scene: {grid.columns} x {grid.rows} tiles of {grid.tile} px is over "
                        f"the limit of {MAX_TILES} tiles (use a larger --tile)")
    if problems:
        raise SceneError(problems, name)


# --------------------------------------------------------------- one tile
def render_tile(scene: Tiled, column: int, row: int, tolerance: float):
    """Tile (column, row) of a planned scene, as a Canvas of its own size: the
    operations that cross it, moved to the tile's origin and played."""
    from ..canvas import Canvas
    from ..scene_schema import SceneError
    x0, y0, x1, y1 = scene.grid.box(column, row)
    canvas = Canvas(x1 - x0, y1 - y0, scene.plan.background)

    def refuse(where, exc):
        return SceneError([f"{where}: {exc}"], scene.plan.source)
    play(canvas, [translated(op, -x0, -y0) for op in scene.ops_in(column, row)], tolerance,
         refuse)
    return canvas


def render_tile_job(job: TileJob, options: Options, tolerance: float):
    """The Canvas of a TileJob (batch.render_job calls this for kind "tile")."""
    scene = tiled(job.name, job.source_kind, options, job.tile, job.run)
    return render_tile(scene, job.column, job.row, tolerance)


# --------------------------------------------------------- jobs and index
def tile_jobs(name: str, kind: str, folder: str, grid: Grid, run: str) -> list[TileJob]:
    """One TileJob per tile of ``grid``, row by row, writing into ``folder``."""
    from .storage import join
    return [TileJob(name, "tile", join(folder, *grid.tile_name(x, y)), column=x, row=y,
                    tile=grid.tile, source_kind=kind, run=run)
            for y in range(grid.rows) for x in range(grid.columns)]


def index(name: str, grid: Grid, tolerance: float) -> dict:
    import posixpath
    return {"format": "bezraster-tiles", "version": 1, "source": posixpath.basename(name),
            "width": grid.width, "height": grid.height, "tile_size": grid.tile, "z": grid.z,
            "columns": grid.columns, "rows": grid.rows, "tiles": TILE_PATTERN,
            "tolerance": tolerance}


def index_bytes(name: str, grid: Grid, tolerance: float) -> bytes:
    return (json.dumps(index(name, grid, tolerance), indent=1) + "\n").encode()


def assemble(folder: str) -> np.ndarray:
    """The tiles in ``folder`` (a local path) put together: (H, W, 4) uint8 RGBA."""
    import os
    from PIL import Image
    with open(os.path.join(folder, INDEX_NAME), encoding="utf-8") as fh:
        info = json.load(fh)
    grid = Grid(info["width"], info["height"], info["tile_size"])
    out = np.zeros((grid.height, grid.width, 4), dtype=np.uint8)
    for row in range(grid.rows):
        for column in range(grid.columns):
            x0, y0, x1, y1 = grid.box(column, row)
            with Image.open(os.path.join(folder, *grid.tile_name(column, row))) as image:
                out[y0:y1, x0:x1] = np.asarray(image.convert("RGBA"))
    return out
