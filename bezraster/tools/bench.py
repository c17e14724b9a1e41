"""Speed benchmark: bezraster against skia-python on standard scenes.

Both renderers draw the same geometry in the same process, warm: every
scene's ``bezraster.Path`` and ``skia.Path`` objects (and Skia's paints) are
built beforehand, each renderer draws the scene once untimed (numba compiles
or loads its kernels, caches fill), then ``repeats`` timed runs give the
median.  A timed run is the same work on both sides: create the canvas,
clear it to the background, fill every path.  Nothing is encoded or copied
out afterwards.  The garbage collector is paused during a timed run.

The cold start is measured apart, in fresh ``python -c`` processes: the
user's first command (``bezraster render --example``, fills only) and a
small drawing that also strokes, dashes, draws a hairline and saves, each
with numba's kernel cache empty (every kernel it uses compiles) and warm
(the cache the empty run filled): wall time, CPU time and peak memory; and
skia-python importing and drawing three fills, for reference.

The scenes are in bench_scenes.py (a-k) and bench_paint.py (p1-p3), run by
default; bench_strokes.py's sweep of every join and cap at widths 1.5-30
(``s-<join>-<cap>-<width>``, the group name ``strokes`` for all of them)
runs when named.  ``SCENES`` here holds all (name -> builder).

Entry points: ``run_bench(scenes=None, repeats=7, out=sys.stdout)``,
``run_cold(repeats=3, out=sys.stdout, compile_repeats=1)``, and ``run(...)``,
both with their report, which the command ``bezraster bench [--repeats N]
[--scenes a,b] [--no-cold | --cold] [--cold-repeats N] [--compile-repeats N]
[--json]`` calls.
"""

from __future__ import annotations

import gc
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from . import bench_paint, bench_scenes, bench_strokes
from .bench_scenes import BLEND2D_TOLERANCE, BenchScene, _blend2d, _skia

#: name -> builder of every scene the benchmark can run.
SCENES = {**bench_scenes.SCENES, **bench_paint.SCENES, **bench_strokes.SCENES}
#: The scenes run when none are named.
DEFAULT_SCENES = (*bench_scenes.SCENES, *bench_paint.SCENES)
#: Group name -> the scenes it stands for.
GROUPS = {bench_strokes.GROUP: tuple(bench_strokes.SCENES)}


# ----------------------------------------------------------------- timing

def _timed(fn, repeats: int) -> list[float]:
    """``fn`` once untimed, then ``repeats`` timed runs (seconds), gc paused."""
    fn()
    times = []
    for _ in range(repeats):
        was_enabled = gc.isenabled()
        gc.disable()
        try:
            t0 = time.perf_counter()
            fn()
            times.append(time.perf_counter() - t0)
        finally:
            if was_enabled:
                gc.enable()
    return times


def _runner(sc: BenchScene, begin, draw: str, end=None):
    """A function that draws every op of ``sc`` with its ``draw`` attribute (draw_bezraster,
    draw_skia, draw_blend2d) on the canvas ``begin()`` makes: begin returns (result, canvas);
    ``end(canvas)`` finishes it, where the renderer needs that."""
    def run():
        result, canvas = begin()
        for op in sc.ops:
            getattr(op, draw)(canvas)
        if end is not None:
            end(canvas)
        return result
    return run


def _bezraster_runner(sc: BenchScene):
    from ..canvas import Canvas

    def begin():
        canvas = Canvas(sc.width, sc.height, sc.background)
        return canvas, canvas
    return _runner(sc, begin, "draw_bezraster")


def _skia_runner(sc: BenchScene):
    skia = _skia()
    background = skia.Color4f(*sc.background)

    def begin():
        surface = skia.Surface(sc.width, sc.height)  # N32 premultiplied, as bezraster's
        canvas = surface.getCanvas()
        canvas.clear(background)
        return surface, canvas
    return _runner(sc, begin, "draw_skia")


def _blend2d_runner(sc: BenchScene):
    """Blend2D drawing the scene, or None when it cannot draw every op."""
    blend2d = _blend2d()
    if blend2d is None or any(op.draw_blend2d is None for op in sc.ops):
        return None
    rgba = tuple(int(round(255 * c)) for c in sc.background)

    def begin():
        image = blend2d.Image(sc.width, sc.height)
        context = blend2d.Context(image)
        context.set_fill_style_rgba(*rgba)
        context.fill_all()
        return image, context
    return _runner(sc, begin, "draw_blend2d", end=lambda context: context.end())


def machine_info() -> dict:
    """Where the figures come from: load, cores, versions."""
    import numba
    info = {"python": platform.python_version(), "numba": numba.__version__,
            "numpy": np.__version__, "cpus": os.cpu_count(), "platform": platform.platform()}
    skia = _skia()
    info["skia"] = getattr(skia, "__version__", None) if skia else None
    blend2d = _blend2d()
    info["blend2d"] = blend2d.version() if blend2d else None
    try:
        info["load_average"] = [round(v, 2) for v in os.getloadavg()]
    except OSError:
        info["load_average"] = None
    return info


def run_bench(scenes=None, repeats: int = 7, out=sys.stdout) -> list[dict]:
    """Time the named scenes (default: all, in name order); print a table to ``out``.

    ``scenes``: iterable of names from SCENES, or a comma-separated string.
    ``out=None`` prints nothing.  Returns one dict per scene: name,
    description, notes, width, height, paths, segments, bezraster_ms and
    skia_ms (medians; skia_ms None without skia-python), ratio
    (bezraster / skia), and the individual runs (bezraster_runs_ms,
    skia_runs_ms); blend2d_ms and blend2d_ratio (Blend2D / skia) where
    blend2d-py is importable and can draw the scene (see blend2d_path), else
    None.
    """
    names = select_scenes(scenes)
    if repeats < 1:
        raise ValueError(f"run_bench: repeats must be >= 1, got {repeats}")
    have_skia = _skia() is not None
    if out is not None:
        info = machine_info()
        print(f"bezraster bench: median of {repeats} warm runs after one untimed run; load "
              f"average {info['load_average']} on {info['cpus']} CPUs; skia-python "
              f"{info['skia']}, numba {info['numba']}; ratio = bezraster ms / skia ms", file=out)
        if info["blend2d"]:
            print(f"Blend2D {info['blend2d']} (blend2d-py: lines and nonzero fills only, curves "
                  f"flattened to {BLEND2D_TOLERANCE} px beforehand; '-' where it cannot draw "
                  f"the scene); b2d ratio = Blend2D ms / skia ms", file=out)
        print(f"{'scene':6}{'bezraster ms':>13}{'skia ms':>10}{'ratio':>8}"
              f"{'blend2d ms':>12}{'b2d ratio':>10}  description", file=out)
    results = []
    for name in names:
        sc = SCENES[name]()
        br_runs = _timed(_bezraster_runner(sc), repeats)
        sk_runs = _timed(_skia_runner(sc), repeats) if have_skia else None
        br_ms = statistics.median(br_runs) * 1e3
        sk_ms = statistics.median(sk_runs) * 1e3 if sk_runs else None
        bl_run = _blend2d_runner(sc)
        bl_ms = statistics.median(_timed(bl_run, repeats)) * 1e3 if bl_run else None
        row = {"scene": name, "description": sc.description, "notes": sc.notes,
               "width": sc.width, "height": sc.height, "paths": len(sc.ops),
               "segments": sc.segments, "bezraster_ms": br_ms, "skia_ms": sk_ms,
               "ratio": br_ms / sk_ms if sk_ms else None,
               "bezraster_runs_ms": [t * 1e3 for t in br_runs],
               "skia_runs_ms": [t * 1e3 for t in sk_runs] if sk_runs else None,
               "blend2d_ms": bl_ms,
               "blend2d_ratio": bl_ms / sk_ms if bl_ms and sk_ms else None}
        results.append(row)
        if out is not None:
            sk = f"{sk_ms:10.2f}{row['ratio']:8.2f}" if sk_ms else f"{'-':>10}{'-':>8}"
            bl = (f"{bl_ms:12.2f}{row['blend2d_ratio']:10.2f}" if row["blend2d_ratio"]
                  else f"{'-':>12}{'-':>10}")
            print(f"{name:6}{br_ms:13.2f}{sk}{bl}  {sc.description}", file=out)
            if sc.notes:
                print(f"{'':37}  note: {sc.notes}", file=out)
            out.flush()
    return results


def select_scenes(scenes=None) -> list[str]:
    """Scene names to run, checked against SCENES (ValueError names the
    unknown one); None gives DEFAULT_SCENES, a group name its scenes."""
    if scenes is None:
        return sorted(name for name in DEFAULT_SCENES if name in SCENES)
    if isinstance(scenes, str):
        scenes = [s.strip() for s in scenes.split(",") if s.strip()]
    names = []
    for name in scenes:
        if name in GROUPS:
            names += GROUPS[name]
        elif name in SCENES:
            names.append(name)
        else:
            known = sorted(n for n in SCENES if n not in GROUPS[bench_strokes.GROUP])
            raise ValueError(f"unknown bench scene {name!r}; known: {', '.join(known)}, and "
                             f"{bench_strokes.GROUP!r} (s-<join>-<cap>-<width>: joins "
                             f"{'/'.join(bench_strokes.JOINS)}, caps "
                             f"{'/'.join(bench_strokes.CAPS)}, widths "
                             f"{'/'.join(f'{w:g}' for w in bench_strokes.WIDTHS)})")
    if not names:
        raise ValueError("no bench scene selected")
    return names


# ------------------------------------------------------------- cold start

#: Appended to every cold-start child: its own figures, as one JSON line.
_REPORT = """
import resource as _r
_u = _r.getrusage(_r.RUSAGE_SELF)
_peak = _u.ru_maxrss / (2 ** 20 if sys.platform == "darwin" else 2 ** 10)  # bytes on macOS
try:  # Linux keeps ru_maxrss across exec (the parent's size at fork); VmHWM starts anew
    _peak = [int(l.split()[1]) / 1024 for l in open("/proc/self/status") if l.startswith("VmHWM")][0]
except (OSError, IndexError, ValueError):
    pass
print(json.dumps({"import_s": t1 - t0, "render_s": t2 - t1,
                  "cpu_s": _u.ru_utime + _u.ru_stime, "peak_mb": _peak,
                  "numba": "numba" in sys.modules}))  # False: the compiled module served
"""

#: What a user's first command does: ``bezraster render --example`` (fills
#: only: blobs, a star, lettering), run in the child as the CLI runs it.
COLD_EXAMPLE = """
import json, runpy, sys, time
t0 = time.perf_counter()
import bezraster.tools.cli
t1 = time.perf_counter()
sys.argv = ["bezraster", "render", "--example", "-o", OUTPUT]
try:
    runpy.run_module("bezraster", run_name="__main__")
except SystemExit as exc:
    if exc.code:
        raise
t2 = time.perf_counter()
""" + _REPORT

#: A small drawing that also strokes: fills (both rules), a round-joined
#: stroke, a dashed one and a hairline, then a PNG.
COLD_BEZRASTER = """
import json, sys, time
t0 = time.perf_counter()
import bezraster as br
br.Canvas  # the drawing pipeline, numba with it, loads on first use
t1 = time.perf_counter()
c = br.Canvas(256, 256, (1.0, 1.0, 1.0, 1.0))
c.fill(br.Path.circle(128, 128, 90), (0.2, 0.4, 0.8, 0.7))
c.fill(br.Path().move_to(20, 200).cubic_to(80, 10, 180, 10, 236, 200).close(),
       (0.8, 0.2, 0.2, 0.6), fill_rule="evenodd")
wave = br.Path().move_to(30, 30).quad_to(128, 250, 226, 30).line_to(128, 90)
c.stroke(wave, "black", width=4, join="round", cap="round")
c.stroke(wave, "navy", width=2, dash=[8, 4])
c.stroke(wave, "red", width=0)
c.save(OUTPUT)
t2 = time.perf_counter()
""" + _REPORT

#: name -> (what it does, child code)
COLD_JOBS = {
    "example": ("render --example (fills)", COLD_EXAMPLE),
    "strokes": ("fill, stroke, dash, hairline, save", COLD_BEZRASTER),
}

COLD_SKIA = """
import json, sys, time
t0 = time.perf_counter()
import skia
t1 = time.perf_counter()
s = skia.Surface(256, 256)
c = s.getCanvas()
c.clear(skia.Color4f(1, 1, 1, 1))
def paint(r, g, b, a):
    return skia.Paint(Color4f=skia.Color4f(r, g, b, a), AntiAlias=True)
p = skia.Path(); p.addCircle(128, 128, 90)
c.drawPath(p, paint(0.2, 0.4, 0.8, 0.7))
p = skia.Path(); p.moveTo(20, 200); p.cubicTo(80, 10, 180, 10, 236, 200); p.close()
p.setFillType(skia.PathFillType.kEvenOdd)
c.drawPath(p, paint(0.8, 0.2, 0.2, 0.6))
p = skia.Path(); p.moveTo(30, 30); p.quadTo(128, 250, 226, 30); p.lineTo(128, 90); p.close()
c.drawPath(p, paint(0.1, 0.6, 0.3, 0.5))
t2 = time.perf_counter()
""" + _REPORT


def _child(code: str, cache_dir: str | None, output: str | None = None) -> dict:
    """Run ``code`` in a fresh interpreter (OUTPUT bound to ``output``, else
    to a file in a temporary folder): wall time of the whole process, and
    the child's own figures."""
    env = dict(os.environ)
    package_root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    env["PYTHONPATH"] = os.pathsep.join(p for p in (package_root, env.get("PYTHONPATH")) if p)
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = cache_dir
    # Never os.devnull: PNGs are written atomically, a temporary file renamed
    # over the target, and that would replace the device itself.
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        target = output or os.path.join(tmp, "out.png")
        t0 = time.perf_counter()
        proc = subprocess.run([sys.executable, "-c", f"OUTPUT = {target!r}\n{code}"], env=env,
                              capture_output=True, text=True)
        wall = time.perf_counter() - t0
    if proc.returncode != 0:
        raise RuntimeError(f"cold-start child failed ({proc.returncode}): {proc.stderr[-2000:]}")
    inner = json.loads(proc.stdout.strip().splitlines()[-1])
    return {"wall_s": wall, **inner}


def _median_runs(runs: list[dict]) -> dict:
    return {k: any(r[k] for r in runs) if isinstance(runs[0][k], bool)
            else statistics.median(r[k] for r in runs) for k in runs[0]}


def run_cold(repeats: int = 3, out=sys.stdout, compile_repeats: int = 1) -> list[dict]:
    """Start-up figures of fresh processes (medians), for each of COLD_JOBS.

    Rows per job: numba's kernel cache empty (a new directory per run, so
    every kernel the job needs compiles; ``compile_repeats`` runs), then
    warm (the directory the first empty run filled; ``repeats`` runs); and
    skia-python drawing three fills (``repeats`` runs) for reference.
    wall_s is the whole process, interpreter start included; import_s and
    render_s are timed inside it; cpu_s is its CPU time (steadier than
    wall time on a loaded machine); peak_mb its peak resident memory.
    """
    if repeats < 1 or compile_repeats < 1:
        raise ValueError(f"run_cold: repeats and compile_repeats must be >= 1, "
                         f"got {repeats} and {compile_repeats}")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        png = os.path.join(tmp, "out.png")
        for name, (what, code) in COLD_JOBS.items():
            dirs = [os.path.join(tmp, f"{name}-cache{i}") for i in range(compile_repeats)]
            runs = [_child(code, d, png) for d in dirs]
            rows.append({"job": name, "case": f"{what}, cache empty", "cache": "empty",
                         "runs": compile_repeats, **_median_runs(runs)})
            runs = [_child(code, dirs[0], png) for _ in range(repeats)]
            rows.append({"job": name, "case": f"{what}, cache warm", "cache": "warm",
                         "runs": repeats, **_median_runs(runs)})
    if _skia() is not None:
        runs = [_child(COLD_SKIA, None) for _ in range(repeats)]
        rows.append({"job": "skia", "case": "skia-python, 3 fills", "cache": "-",
                     "runs": repeats, **_median_runs(runs)})
    if out is not None:
        print("\ncold start: fresh processes (medians); process s includes the interpreter; "
              "empty = every kernel the job uses compiles", file=out)
        print(f"{'':46}{'runs':>5}{'process s':>10}{'cpu s':>8}{'import s':>9}{'render s':>9}"
              f"{'peak MB':>8}  kernels", file=out)
        for r in rows:
            kernels = "-" if r["job"] == "skia" else "numba" if r["numba"] else "compiled module"
            print(f"{r['case']:46}{r['runs']:5d}{r['wall_s']:10.2f}{r['cpu_s']:8.2f}"
                  f"{r['import_s']:9.2f}{r['render_s']:9.2f}{r['peak_mb']:8.0f}  {kernels}",
                  file=out)
    return rows


# ----------------------------------------------------------------- report

def run(scenes=None, repeats: int = 7, warm: bool = True, cold: bool = True,
        cold_repeats: int = 3, compile_repeats: int = 1, as_json: bool = False,
        out=sys.stdout) -> dict:
    """What ``bezraster bench`` prints: the warm table (``warm``), then the
    cold start (``cold``), as tables on ``out``, or as one JSON document
    (machine, repeats, scenes, cold; a part not run is null).  Returns the
    document.  Arguments are checked before anything runs (ValueError)."""
    names = select_scenes(scenes)
    if min(repeats, cold_repeats, compile_repeats) < 1:
        raise ValueError("repeats, cold_repeats and compile_repeats must be >= 1")
    tables = None if as_json else out
    scenes = run_bench(names, repeats, tables) if warm else None
    cold = run_cold(cold_repeats, tables, compile_repeats) if cold else None
    doc = {"machine": machine_info(),  # after the runs: the load average they ran under
           "repeats": repeats, "scenes": scenes, "cold": cold}
    if as_json:
        json.dump(doc, out, indent=2)
        print(file=out)
    return doc
