"""Bounded work: inputs that used to eat gigabytes are drawn or refused
quickly, in memory bounded by the canvas and the documented budgets.

Each reproducer runs in a subprocess under a limit on its address space
(RLIMIT_AS) and a wall-clock timeout, so that a regression fails fast with
a MemoryError instead of swapping the machine.  The limit is the address
space a warm process already has after drawing small shapes (numba and
LLVM reserve about 500 MiB of it) plus HEADROOM_MIB: the reproducers need
0 to 75 MiB beyond that (measured: docs/bounded-work.md), where the code
before the fix took from 336 MB to over 6 GB.  The fuzzers get
FUZZ_HEADROOM_MIB: one stroke at the outline budget needs about 410 MiB.

The time budget, TIME_BUDGET, is 3 s of CPU time (process time, which load
on a shared machine barely changes) for the drawing call alone: the cases
take up to about 1 s, and the code before the fix took 5 to 35 s when it
did not run out of memory.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import textwrap
from pathlib import Path as FilePath

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import bezraster as br
from bezraster.kernels import bands, fill, scan
from test_exact_overlaps import polygon_path

ROOT = FilePath(__file__).resolve().parent.parent
HEADROOM_MIB = 256
FUZZ_HEADROOM_MIB = 512
TIME_BUDGET = 3.0

# Warm-up: compiles (or loads) every kernel the cases use, and measures the
# address space a process has once they are loaded.
_WARM = """
c = br.Canvas(64, 64)
c.fill(br.Path.circle(5, 5, 3), "black")
c.fill(br.Path.circle(5, 5, 3), "black", fill_rule="evenodd", antialias=False)
for kw in ({}, {"dash": [1, 1]}, {"width": 0}, {"width": 0, "dash": [1, 1]}):
    c.stroke(br.Path.circle(5, 5, 3), "black", **kw)
br.Path.circle(5, 5, 3).stroked(1)
br.Path.circle(5, 5, 3).stroked(1, dash=[1, 1])
br.render({"width": 8, "height": 8, "shapes": [{"path": "M 0 0 L 5 5", "stroke": "black"}]})
"""

_HARNESS = """
import json, resource, sys, time
limit = int(sys.argv[1])
if limit:
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
import numpy as np
import bezraster as br
{warm}
def case():
{body}
t0, c0 = time.perf_counter(), time.process_time()
try:
    result = {{"outcome": "drawn", "value": case()}}
except MemoryError:
    result = {{"outcome": "MemoryError"}}
except ValueError as exc:
    result = {{"outcome": "refused", "message": str(exc)}}
result["seconds"] = time.process_time() - c0
result["wall"] = time.perf_counter() - t0
status = open("/proc/self/status").read()
result["vm_peak_kib"] = int(status.split("VmPeak:")[1].split()[0])
print(json.dumps(result))
"""


def run_limited(body: str, limit: int, timeout: float = 120.0) -> dict:
    """Run ``body`` (the statements of a function ``case()``, whose return
    value must be JSON) in a fresh process limited to ``limit`` bytes of
    address space (0: unlimited); returns what happened and how long the
    call took."""
    script = _HARNESS.format(warm=_WARM, body=textwrap.indent(textwrap.dedent(body), "    "))
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", script, str(limit)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)
    assert done.returncode == 0, done.stderr[-2000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def warm_peak() -> int:
    """The address space of a warm process, in bytes."""
    return run_limited("return 0", 0, timeout=1200.0)["vm_peak_kib"] * 1024  # may compile


@pytest.fixture(scope="module")
def limit(warm_peak) -> int:
    """The reproducers' address-space limit."""
    return warm_peak + HEADROOM_MIB * 2**20


def assert_bounded(result: dict, outcome: str, budget: float = TIME_BUDGET) -> None:
    assert result["outcome"] == outcome, result
    assert result["seconds"] < budget, result


# --- cells grow with edge length: banded scan conversion ----------------

ZIGZAG = """
S = {side}
path = br.Path().move_to(0, S)
for i in range(1, {n} + 1):
    path.line_to(i * S / {n}, 0 if i % 2 else S)
path.close()
"""


def zigzag(n: int, side: int) -> br.Path:
    scope = {"br": br}
    exec(ZIGZAG.format(n=n, side=side), scope)
    return scope["path"]


@pytest.mark.parametrize("n", [10_000, 20_000])
def test_a_long_zigzag_is_drawn_in_bounded_memory(limit, n):
    """The issue's reproducer: 10,000 segments across 4096 x 4096 px (41
    million cells; 2.1 GB and 7 s before, 20,000 needed over 6 GB).  Time
    is proportional to the cells (about 25 ns each, README), so 20,000
    segments get twice the budget.  Row r of the teeth covers r + 1/2
    pixels exactly; 8-bit output is within one level per pixel (4096 / 255
    a row); a band drawn twice or missed is off by hundreds."""
    result = run_limited(ZIGZAG.format(n=n, side=4096) + """
canvas = br.Canvas(S, S)
canvas.fill(path, "black")
rows = canvas.to_premultiplied()[..., 3].sum(axis=1, dtype=np.int64) / 255.0
return float(np.abs(rows - (np.arange(S) + 0.5)).max())
""", limit)
    assert_bounded(result, "drawn", budget=TIME_BUDGET * n / 10_000)
    assert result["value"] <= 4096 / 255


def test_banded_coverage_is_the_closed_form():
    """A zigzag big enough to be banded (its cell bound is over BAND_CELLS)
    has the exact coverage r + 1/2 in row r, in float before quantizing."""
    path = zigzag(600, 2048)
    verts, starts = fill.fill_polylines(path.verbs, path.points, 2048.0, 2048.0, 0.01)
    assert scan.cell_bound(verts, starts, 2048.0, 2048.0) > bands.BAND_CELLS
    mask = br.coverage_mask(path, 2048, 2048)
    assert np.abs(mask.sum(axis=1) - (np.arange(2048) + 0.5)).max() < 1e-6


def one_pass(verts, starts, width, height, evenodd, antialias, exact):
    """Coverage of closed polylines in one pass (no bands), as a mask."""
    cells = scan.polylines_to_cells(verts, starts, width, height, antialias)
    if exact:
        pos, cov, _ = fill.resolved_spans(verts, starts, cells, width, height, evenodd,
                                          antialias, np.zeros(0))
    else:
        pos, cov, _, _ = scan.cells_to_spans(cells, width, evenodd, np.zeros(0))
    return spans_mask(pos, cov, width, height)


def spans_mask(pos, cov, width, height):
    mask = np.zeros((int(height), int(width)))
    for (row, x0, x1), c in zip(pos, cov):
        assert not mask[row, x0:x1].any(), "spans overlap"
        mask[row, x0:x1] = c
    return mask


point = st.tuples(st.floats(-10, 50), st.floats(-10, 40))


@pytest.mark.kernels
@settings(deadline=None, max_examples=40, suppress_health_check=[HealthCheck.too_slow])
@given(contours=st.lists(st.lists(point, min_size=3, max_size=12), min_size=1, max_size=3),
       band=st.integers(1, 9), evenodd=st.booleans(), antialias=st.booleans())
def test_bands_make_the_one_pass_coverage(contours, band, evenodd, antialias):
    """Any polygons, any band height: bands give the one-pass coverage, the
    exact overlap cut included when anti-aliased (tests/test_banded_exact.py
    holds the overlapping cases).  The sums differ only in the order of
    additions (dense against sorted sweeps), hence the 1e-12."""
    path = polygon_path(contours)
    verts, starts = fill.fill_polylines(path.verbs, path.points, 40.0, 30.0, 0.01)
    bound = scan.cell_bound(verts, starts, 40.0, 30.0)
    expected = one_pass(verts, starts, 40.0, 30.0, evenodd, antialias, antialias)
    pos, cov, _ = bands.banded_spans(
        verts, starts, 40.0, 30.0, evenodd, antialias, bound, band, 0,
        np.zeros((1, 1), dtype=np.uint32), 0, True, np.zeros(0))
    assert np.abs(spans_mask(pos, cov, 40.0, 30.0) - expected).max() < 1e-12


# --- dashes on far-off curves: culled, measured, counted in closed form ----

FAR_CURVE = "M 10 10 C {s} 0 0 {s} 50 50"


@pytest.mark.parametrize("scale", [1e12, 1e14])
def test_dashes_on_a_far_off_curve_are_drawn(limit, scale):
    """The issue's reproducer: a curve from (10, 10) out to 1e12 and back to
    (50, 50), dashed [s / 10, s / 10] (out of memory in 1.6 s before; at
    1e14, 20 s and 3 GB).  Its visible ends are a horizontal stretch at
    y = 10 and a vertical one at x = 50, y >= 50: each is wholly on or off,
    by the dash phase at arc length 0 and at the curve's length (from
    Bezier.length, an independent quadrature).  So the dashed stroke must
    be the solid stroke with the ends that are off removed, exactly: with
    dash_offset moving through the four on/off combinations."""
    result = run_limited(f"""
import math
s = {scale!r}
path = br.Path.from_svg("{FAR_CURVE.format(s=scale)}")
length = br.Bezier([(10, 10), (s, 0), (0, s), (50, 50)]).length()
solid = br.Canvas(64, 64)
solid.stroke(path, "black", width=2)
solid = solid.to_array()[..., 3]
worst = 0
period = s / 5
for offset in (0.0, 0.4, 0.75, 0.85):
    offset *= period
    canvas = br.Canvas(64, 64)
    canvas.stroke(path, "black", width=2, dash=[s / 10, s / 10], dash_offset=offset)
    expected = solid.copy()
    if offset % period >= period / 2:
        expected[:30] = 0
    if (offset + length) % period >= period / 2:
        expected[30:] = 0
    worst = max(worst, int(np.abs(canvas.to_array()[..., 3].astype(int) - expected).max()))
return [worst, int(solid[:30].sum()), int(solid[30:].sum())]
""", limit)
    assert_bounded(result, "drawn")
    worst, start_ink, end_ink = result["value"]
    assert start_ink > 20 * 255 and end_ink > 10 * 255  # both ends are visible
    assert worst == 0


@pytest.mark.parametrize("scale", [1e12, 3.3e14])
def test_dashes_are_counted_before_they_are_made(limit, scale):
    """The same curve dashed [4, 2]: 2.4e11 dashes, refused, now without
    making any (0.6 s and 336 MB before; 5 s and 2.2 GB at 3.3e14)."""
    result = run_limited(f"""
canvas = br.Canvas(64, 64)
canvas.stroke(br.Path.from_svg("{FAR_CURVE.format(s=scale)}"), "black", dash=[4, 2])
""", limit)
    assert_bounded(result, "refused")
    assert "dashes, over the limit" in result["message"]


# --- outlines within a budget ---------------------------------------------

def test_path_stroked_far_off_is_refused_by_the_budget(limit):
    """Path.stroked has no canvas to cull to: flattening 1e12 px of curve to
    0.01 px is 12 million vertices (11 s and 2.8 GB before).  Refused once
    the centre line passes half the outline budget."""
    result = run_limited("""
br.Path().move_to(10, 10).cubic_to(1e12, 0, 0, 1e12, 50, 50).stroked(1)
""", limit)
    assert_bounded(result, "refused")
    assert result["message"].startswith("Path.stroked: the stroke's flattened centre line")
    assert "MAX_OUTLINE_VERTICES" in result["message"]


MILLION = """
canvas = br.Canvas(100, 100)
canvas.stroke(br.Path.from_svg("M 0 50 L 100 50"), "black", width=100, cap="{cap}",
              dash=[0.0002, 0.0002])
"""


def test_a_quarter_million_round_capped_dashes_are_refused_in_closed_form(limit):
    """250,000 dashes (allowed: under a million) with round caps of radius
    50 (out of memory before): each dash is two vertices a side and two
    half circles of ceil(pi / (2 acos(1 - 0.01 / 50))) = 79 chords, 160
    vertices, 4e7 in all; refused from that count, before any is made."""
    result = run_limited(MILLION.format(cap="round"), limit)
    assert_bounded(result, "refused")
    chords = math.ceil(math.pi / (2 * math.acos(1 - 0.01 / 50)))
    assert chords == 79
    assert f"outline would have at least {250_000 * (4 + 2 * (chords - 1)):.3g} vertices" in \
        result["message"]


def test_a_quarter_million_butt_dashes_are_drawn(limit):
    """The same dashes with butt caps: a million outline vertices, within
    the budget, and 50 million cells, drawn in bands.  On and off are equal
    and the period divides a pixel: every pixel is half covered (alpha
    127.5, Skia's quantization gives 128)."""
    result = run_limited(MILLION.format(cap="butt") + """
alpha = canvas.to_array()[..., 3].astype(int)
return [int(alpha.min()), int(alpha.max())]
""", limit)
    assert_bounded(result, "drawn")
    assert 127 <= result["value"][0] <= result["value"][1] <= 128


# --- very wide pens: bounded by the canvas's reach -------------------------

@pytest.mark.parametrize("width", [1e12, 1e14])
def test_a_pen_wider_than_everything_covers_the_canvas(limit, width):
    """The issue's reproducer: a circle of radius 20 stroked 1e12 wide (out
    of memory in 1 s before; 1e14: 8.9 s and 2.5 GB).  Every canvas point is
    within the pen of the circle: every pixel is covered."""
    result = run_limited(f"""
canvas = br.Canvas(64, 64)
canvas.stroke(br.Path.circle(32, 32, 20), "black", width={width!r})
alpha = canvas.to_array()[..., 3]
return [int(alpha.min()), int(alpha.max())]
""", limit)
    assert_bounded(result, "drawn")
    assert result["value"] == [255, 255]


def covered_by(points, segments, r, cone=None):
    """For each point: inside the union of the segments' rectangles (butt
    ends, half-width r), or of the cone (apex, direction a, direction b)
    between two rays, which is what a miter or bevel of a pen far wider
    than the canvas covers near its corner."""
    inside = np.zeros(len(points), dtype=bool)
    for (x0, y0), (x1, y1) in segments:
        d = np.array([x1 - x0, y1 - y0], dtype=float)
        length = np.hypot(*d)
        d /= length
        rel = points - (x0, y0)
        along = rel @ d
        across = rel @ (-d[1], d[0])
        inside |= (along >= 0) & (along <= length) & (np.abs(across) <= r)
    if cone is not None:
        apex, a, b = (np.asarray(v, dtype=float) for v in cone)
        rel = points - apex
        cross = lambda u, v: u[..., 0] * v[1] - u[..., 1] * v[0]
        inside |= (cross(rel, a) * cross(a, b) <= 0) & (cross(rel, b) * cross(b, a) <= 0)
    return inside


def pixel_truth(width, height, segments, r, cone=None):
    """Pixels wholly inside (True), wholly outside (False), or crossed by the
    boundary (None): corners tested with covered_by."""
    ys, xs = np.mgrid[0:height + 1, 0:width + 1]
    at = covered_by(np.column_stack([xs.ravel(), ys.ravel()]).astype(float), segments, r,
                    cone).reshape(height + 1, width + 1)
    full = at[:-1, :-1] & at[1:, :-1] & at[:-1, 1:] & at[1:, 1:]
    empty = ~(at[:-1, :-1] | at[1:, :-1] | at[:-1, 1:] | at[1:, 1:])
    return full, empty


@pytest.mark.parametrize("join", ["miter", "bevel", "round"])
@pytest.mark.parametrize("width", [1e6, 1e12])
def test_wide_pens_on_open_paths_are_exact(width, join):
    """Pens that do not cover everything.  A butt-capped segment is a strip;
    a corner adds the cone between its normals on the outer side (miter,
    bevel and round alike, seen from a canvas the pen dwarfs).  Pixels
    wholly inside must be full and pixels wholly outside empty; pixels the
    boundary crosses are not judged (the strip's edges are pixel-aligned,
    the cone's are not).  The corner turns 15 degrees between long
    segments: at sharper corners, with a pen wider than its segments, the
    stroker itself (kernels/stroke.py) loses area whatever the bound."""
    canvas = br.Canvas(64, 64)
    canvas.stroke(br.Path.from_svg("M 20 32 L 44 32"), "black", width=width, join=join)
    alpha = canvas.to_array()[..., 3]
    full, empty = pixel_truth(64, 64, [((20, 32), (44, 32))], width / 2)
    assert (alpha[full] == 255).all() and (alpha[empty] == 0).all()
    assert full.sum() == 24 * 64
    corner = [(-100, 32), (32, 32), (164, 67)]
    canvas = br.Canvas(64, 64)
    canvas.stroke(br.Path.from_svg("M -100 32 L 32 32 L 164 67"), "black", width=width,
                  join=join)
    alpha = canvas.to_array()[..., 3]
    a, b = (132.0, 0.0), (132.0, 35.0)  # the segments' directions
    normals = ((a[1], -a[0]), (b[1], -b[0]))  # towards the outer side
    full, empty = pixel_truth(64, 64, list(zip(corner, corner[1:])), width / 2,
                              (corner[1], *normals))
    assert (alpha[full] == 255).all() and (alpha[empty] == 0).all()
    assert full.sum() > 60 * 64 - 1 and empty.sum() == 0


@pytest.mark.parametrize("join", ["miter", "bevel", "round"])
def test_a_bounded_pen_reaches_past_every_join(join):
    """The bounded pen (kernels/outline.py) is at least D / c: D the largest
    distance from the path's control box to the canvas corners, c the
    narrowest join's reach over the pen, cos(t / 2) for a bevel of turn t
    (here 126.9 degrees: 0.447), 1 for miters within the limit and round
    joins; a bound without c leaves the bevel's far edge inside the
    canvas."""
    from bezraster.kernels import outline
    path = br.Path.from_svg("M 20 20 L 44 32 L 20 44")
    canvas_corners = np.array([(-2.0, -2.0), (-2.0, 66.0), (66.0, -2.0), (66.0, 66.0)])
    verts = np.array([(20.0, 20.0), (44.0, 32.0), (20.0, 44.0)])
    corner = np.ones(3, dtype=np.uint8)
    joins = {"miter": 0, "round": 1, "bevel": 2}
    r = outline.bounded_pen(path.points, canvas_corners, verts, corner, np.array([0]),
                            np.array([3]), np.zeros(1, dtype=np.uint8), 1e12, joins[join],
                            4.0, 0.01)
    reach = math.hypot(66 - 20, 66 - 20)
    c = math.sin(math.atan2(12, 24)) if join == "bevel" else 1.0  # cos(t / 2)
    assert round(c, 3) == (0.447 if join == "bevel" else 1.0)
    assert reach / c <= r <= 2.0 * reach / c + 1e-9


# --- fuzzers: far-off and huge geometry, in a memory-limited process --------

@pytest.mark.parametrize("fuzzer", ["far_dashes", "wide_pens", "huge_strokes"])
def test_fuzzers_keep_to_the_budgets(warm_peak, fuzzer):
    """tests/bounded_fuzz.py: each example within its CPU budget, the whole
    run within the address-space limit, checked against a truth made
    without culling or pen bounds where the shape is visible."""
    result = run_limited(f"""
sys.path.insert(0, "tests")
import bounded_fuzz
bounded_fuzz.FUZZERS["{fuzzer}"]()
return 0
""", warm_peak + FUZZ_HEADROOM_MIB * 2**20, timeout=900.0)
    assert result["outcome"] == "drawn", result



def test_thousands_of_dashes_of_a_huge_pen_keep_to_the_case_budget():
    """Found by a random run of huge_strokes: a quadratic and a cubic pushed
    out to about 18,000 px, dashed [1, 3.9] (some 10,000 dashes) with a square
    capped pen 2.4e8 px wide, so that every dash covers the whole canvas.
    The path is banded; every band's pixels hold thousands of pieces, and
    the exact pass resolves them all (docs/bounded-work.md).  It took 0.06 s
    of CPU when banded paths skipped the exact pass, drawing them wrong
    where they overlap, and 6.5 s when they got it: the pieces left of the
    canvas, moved onto x = 0, were swept as pieces of the pixels of column 0.
    They are steps of the winding entering it, reduced to what the pixel's
    own pieces can change (kernels/resolve.py): about 0.7 s."""
    sys.path.insert(0, str(ROOT / "tests"))
    import bounded_fuzz
    k = 10.0 ** 4.254282562572372
    path = (br.Path().move_to(-4.024787207606217e-05, 0.0)
            .quad_to(11.50105428449174 + k * 0.6470894316438156,
                     -11.698964314772711 + k * 0.6340436391316775,
                     -16.504886809653268 + k * -0.006144658738916453,
                     49.68085212824376 + k * -0.7409947048646606)
            .cubic_to(36.80672515424225 - k * 0.9999999999999999, -k * 0.22232184521191978,
                      0.75, k * 0.5, -19.999999999999996, 0.9776467693121695))
    pattern = [1.0, 10.0 ** 0.59]
    bounded_fuzz.timed(lambda: bounded_fuzz.stroked(
        path, width=10.0 ** 8.383702022704076, join="miter", cap="square", dash=pattern,
        dash_offset=0.38929790506499196 * sum(pattern)))


def test_far_dashes_a_phase_found_by_the_fuzzer():
    """Found by far_dashes when the flattener still put tangent stubs (0.0005
    px each) beside curve ends: they counted in the dash length, so the
    dashes after a culled curve moved by 0.001 px and one gained a miter
    join (4/255).  Tangents are data beside the points now."""
    sys.path.insert(0, str(ROOT / "tests"))
    import bounded_fuzz

    def assume(condition):
        assert condition, "the example no longer meets the fuzzer's assumptions"

    bounded_fuzz.check_far_dashes(4.0, 6.0, 32.5, (0.0, -1.0), (-0.5, 1.0), 2.8125, 2.0,
                                  (1.0, 1.0), False, 0.0, "butt", "miter",
                                  assume=assume, event=lambda *_: None)

REPRODUCERS = {
    "dashes on a far-off curve (1e12)":
        f'br.Canvas(64, 64).stroke(br.Path.from_svg("{FAR_CURVE.format(s=1e12)}"), "black", '
        f'dash=[1e11, 1e11])',
    "the same at 1e14":
        f'br.Canvas(64, 64).stroke(br.Path.from_svg("{FAR_CURVE.format(s=1e14)}"), "black", '
        f'dash=[1e13, 1e13])',
    "counting dashes [4, 2] (1e12)":
        f'br.Canvas(64, 64).stroke(br.Path.from_svg("{FAR_CURVE.format(s=1e12)}"), "black", '
        f'dash=[4, 2])',
    "the same at 3.3e14":
        f'br.Canvas(64, 64).stroke(br.Path.from_svg("{FAR_CURVE.format(s=3.3e14)}"), "black", '
        f'dash=[4, 2])',
    "Path.stroked far off": "br.Path().move_to(10, 10).cubic_to(1e12, 0, 0, 1e12, 50, 50)"
                            ".stroked(1)",
    "pen 1e12 on a circle": 'br.Canvas(64, 64).stroke(br.Path.circle(32, 32, 20), "black", '
                            'width=1e12)',
    "pen 1e14 on a circle": 'br.Canvas(64, 64).stroke(br.Path.circle(32, 32, 20), "black", '
                            'width=1e14)',
    "250,000 dashes, round caps": MILLION.format(cap="round"),
    "250,000 dashes, butt caps": MILLION.format(cap="butt"),
    "zigzag of 10,000 segments": ZIGZAG.format(n=10_000, side=4096)
                                 + 'br.Canvas(S, S).fill(path, "black")',
    "zigzag of 20,000 segments": ZIGZAG.format(n=20_000, side=4096)
                                 + 'br.Canvas(S, S).fill(path, "black")',
}


if __name__ == "__main__":  # the figures of docs/bounded-work.md
    import os as _os
    peak = run_limited("return 0", 0, timeout=1200.0)["vm_peak_kib"]
    print(f"load {_os.getloadavg()[0]:.1f}; a warm process: {peak // 1024} MiB of address space")
    print("| case | outcome | CPU s | wall s | MiB over a warm process |\n|---|---|---|---|---|")
    for name, body in REPRODUCERS.items():
        r = run_limited(body, peak * 1024 + HEADROOM_MIB * 2**20)
        print(f"| {name} | {r['outcome']} | {r['seconds']:.2f} | {r['wall']:.2f} | "
              f"{max(0, r['vm_peak_kib'] - peak) // 1024} |")
