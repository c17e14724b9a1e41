"""``bezraster bench --batch``: render_many on a LocalCluster against --jobs 1,
the per-task overhead, and a big scene as tiles in bounded memory.

1. **Batch.**  240 scenes of 512 x 512, 40 shapes each (random closed
   cubic blobs, half filled, a quarter stroked, a quarter both), written
   as .json files.  Timed: ``render_many(folder, out, jobs=1)`` in this
   process (kernels warm), then the same on a LocalCluster of 2 worker
   processes (started and warmed untimed; its start-up is reported apart).
   Target: dask wall time <= 0.75 x the --jobs 1 wall time.  --jobs 2 is
   timed too, interleaved with both, so that the machine's own parallelism
   at the time (it is shared) can be told from dask's overhead.
2. **Per-task costs.**  The local cost of one scene (the --jobs 1 time
   over the scene count), the cluster's cost per task beyond it
   (workers x dask wall / scenes - local cost), and the round trip of an
   empty task through client and scheduler (240 no-op tasks, mapped and
   gathered as render_many does).  docs/dask.md scales these to 100
   machines.
3. **Tiles.**  A 20000 x 20000 scene (2000 shapes) rendered as 4096 px
   tiles in a fresh process; its peak resident memory (ru_maxrss) against
   the 1.6 GB a single canvas would need (and which the Canvas refuses).
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

TARGET_RATIO = 0.75


def blob(rng, width: float, height: float, radius: float) -> list:
    """A closed chain of 3 to 6 cubics around a random centre."""
    k = int(rng.integers(3, 7))
    centre = rng.uniform(0, 1, 2) * (width, height)
    angles = np.sort(rng.uniform(0, 2 * np.pi, k))
    radii = radius * rng.uniform(0.4, 1.0, k)
    knots = centre + np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])
    curves = []
    for j in range(k):
        a, b = knots[j], knots[(j + 1) % k]
        c1 = a + (b - a) / 3 + rng.normal(0, radius / 5, 2)
        c2 = a + 2 * (b - a) / 3 + rng.normal(0, radius / 5, 2)
        curves.append([a.round(2).tolist(), c1.round(2).tolist(), c2.round(2).tolist(),
                       b.round(2).tolist()])
    return curves


def random_scene(seed: int, width: int = 512, height: int = 512, shapes: int = 40,
                 radius: float = 60.0) -> dict:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(shapes):
        color = "#%02x%02x%02x%02x" % (*rng.integers(0, 256, 3).tolist(), 160)
        shape = {"curves": blob(rng, width, height, radius), "closed": True}
        if i % 4 != 3:
            shape["fill"] = color
        if i % 4 >= 2:
            shape.update(stroke="#202020", stroke_width=float(round(rng.uniform(0.5, 4), 2)),
                         line_join="round")
        out.append(shape)
    return {"width": width, "height": height, "background": "#ffffff", "shapes": out}


def write_scenes(folder: str, count: int, **kwargs) -> str:
    os.makedirs(folder, exist_ok=True)
    for i in range(count):
        with open(os.path.join(folder, f"scene{i:04d}.json"), "w") as fh:
            json.dump(random_scene(i, **kwargs), fh)
    return folder


def _noop(x):
    return x


def run_batch(count: int = 240, workers: int = 2, repeats: int = 3, out=sys.stdout,
              client=None) -> dict:
    """``repeats`` rounds of --jobs 1, --jobs N and dask (N workers), interleaved so
    that a change of load on the machine hits all three; medians.  ``client``:
    an existing cluster's (then its start-up is not measured)."""
    import io
    import statistics

    from .many import render_many
    times: dict[str, list[float]] = {"jobs1": [], "jobsN": [], "dask": []}
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        src = write_scenes(os.path.join(tmp, "in"), count)
        quiet = io.StringIO()

        def timed(key: str, **where) -> None:
            report = render_many([src], os.path.join(tmp, f"{key}{len(times[key])}"),
                                 err=quiet, **where)
            assert report.exit_status == 0, report.failed
            times[key].append(report.seconds)
        render_many([os.path.join(src, "scene0000.json")], os.path.join(tmp, "warm.png"),
                    jobs=1, err=quiet)  # kernels loaded before the clock starts
        started = time.perf_counter()
        with _cluster(client, workers) as client:
            startup = time.perf_counter() - started
            client.run(_warm_worker, os.path.join(src, "scene0000.json"))
            for _ in range(repeats):
                timed("jobs1", jobs=1)
                timed("jobsN", jobs=workers)
                timed("dask", client=client)
            round_trip = _empty_task_round_trip(client, count)
    jobs1, jobs_n, on_dask = (statistics.median(times[k]) for k in ("jobs1", "jobsN", "dask"))
    per_scene = jobs1 / count
    row = {"scenes": count, "size": "512x512", "shapes": 40, "workers": workers,
           "repeats": repeats, "jobs1_s": jobs1, "jobsN_s": jobs_n, "dask_s": on_dask,
           "ratio": on_dask / jobs1, "jobsN_ratio": jobs_n / jobs1,
           "target_ratio": TARGET_RATIO, "cluster_start_s": startup,
           "local_per_scene_ms": 1e3 * per_scene,
           "dask_overhead_per_task_ms": 1e3 * (workers * on_dask / count - per_scene),
           "dask_over_jobsN_per_task_ms": 1e3 * workers * (on_dask - jobs_n) / count,
           "empty_task_round_trip_ms": 1e3 * round_trip, "runs": times}
    if out is not None:
        _print_batch(row, out)
    return row


@contextlib.contextmanager
def _cluster(client, workers: int):
    if client is not None:
        yield client
        return
    import logging

    import distributed
    with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                  dashboard_address=":0", silence_logs=logging.ERROR) \
            as cluster, distributed.Client(cluster) as client:
        yield client


def _print_batch(row: dict, out) -> None:
    n, w = row["scenes"], row["workers"]
    print(f"batch: {n} scenes of 512x512, 40 shapes each; medians of {row['repeats']} "
          f"interleaved rounds", file=out)
    print(f"  --jobs 1                {row['jobs1_s']:7.2f} s  ({row['local_per_scene_ms']:.1f} ms "
          f"a scene)", file=out)
    print(f"  --jobs {w}                {row['jobsN_s']:7.2f} s  = {row['jobsN_ratio']:.2f} x "
          f"--jobs 1", file=out)
    print(f"  dask, {w} workers          {row['dask_s']:7.2f} s  = {row['ratio']:.2f} x --jobs 1 "
          f"(target <= {TARGET_RATIO}); cluster start {row['cluster_start_s']:.2f} s, not "
          f"counted", file=out)
    print(f"  overhead per task       {row['dask_overhead_per_task_ms']:7.2f} ms against a local "
          f"render, {row['dask_over_jobsN_per_task_ms']:.2f} ms against --jobs {w}", file=out)
    print(f"  empty task round trip   {row['empty_task_round_trip_ms']:7.2f} ms (client + "
          f"scheduler + worker, {n} no-op tasks)", file=out)
    print(f"  load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores", file=out)


def _warm_worker(scene_file: str) -> None:
    from ..scene import render
    render(scene_file)


def _empty_task_round_trip(client, count: int) -> float:
    import distributed
    client.gather(client.map(_noop, range(count), pure=False))  # warm
    start = time.perf_counter()
    futures = client.map(_noop, range(count), pure=False)
    for future in distributed.as_completed(futures):
        future.result()
    return (time.perf_counter() - start) / count


TILE_CODE = """
import io, json, resource, sys, time
import bezraster as br
start = time.perf_counter()
report = br.render_many([sys.argv[1]], sys.argv[2], tile=int(sys.argv[3]), jobs=1, err=io.StringIO())
seconds = time.perf_counter() - start
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
print(json.dumps({"status": report.exit_status, "tiles": len(report.rendered),
                  "seconds": seconds, "peak_rss_bytes": peak}))
"""

BASELINE_CODE = """
import io, json, resource, sys
import bezraster as br
br.render_many([sys.argv[1]], sys.argv[2], jobs=1, err=io.StringIO())
print(json.dumps({"peak_rss_bytes": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024}))
"""


def run_tiles(side: int = 20000, tile: int = 4096, shapes: int = 2000, out=sys.stdout,
              baseline: bool = True) -> dict:
    """The big scene as tiles in a fresh process; peak memory against a
    small scene's (the interpreter, numpy, numba and the kernels), unless
    ``baseline`` is False."""
    with tempfile.TemporaryDirectory(prefix="bezraster-bench-") as tmp:
        big = os.path.join(tmp, "big.json")
        with open(big, "w") as fh:
            json.dump(random_scene(1, side, side, shapes, radius=side / 40), fh)
        small = os.path.join(tmp, "small.json")
        with open(small, "w") as fh:
            json.dump(random_scene(1, 64, 64, 4, radius=10), fh)
        tiled = _child(TILE_CODE, big, os.path.join(tmp, "tiles"), str(tile))
        base = _child(BASELINE_CODE, small, os.path.join(tmp, "small.png")) if baseline \
            else {"peak_rss_bytes": float("nan")}
    mib = 1 << 20
    row = {"side": side, "tile": tile, "shapes": shapes, "tiles": tiled["tiles"],
           "seconds": tiled["seconds"], "peak_rss_mib": tiled["peak_rss_bytes"] / mib,
           "baseline_rss_mib": base["peak_rss_bytes"] / mib,
           "tile_rgba_mib": tile * tile * 4 / mib, "canvas_rgba_mib": side * side * 4 / mib}
    if out is not None:
        print(f"tiles: {side} x {side} scene, {shapes} shapes, {tile} px tiles "
              f"({row['tiles']} tiles) in {row['seconds']:.1f} s", file=out)
        print(f"  peak RSS {row['peak_rss_mib']:.0f} MiB (a 64 px render: "
              f"{row['baseline_rss_mib']:.0f} MiB; one tile's RGBA: {row['tile_rgba_mib']:.0f} "
              f"MiB; the whole canvas would be {row['canvas_rgba_mib']:.0f} MiB)", file=out)
    return row


def _child(code: str, *args: str) -> dict:
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    proc = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True,
                          cwd=repo, check=True)
    return json.loads(proc.stdout.strip().splitlines()[-1])


def run(count: int = 240, workers: int = 2, repeats: int = 3, tile_side: int = 20000,
        tiles: bool = True, as_json: bool = False, out=sys.stdout) -> dict:
    """What ``bezraster bench --batch`` prints: the batch (run_batch), then the
    tiled scene (run_tiles, when ``tiles``), as text on ``out`` or as one JSON
    document.  Returns the document."""
    text = None if as_json else out
    result = {"batch": run_batch(count, workers, repeats, text)}
    if tiles:
        result["tiles"] = run_tiles(tile_side, out=text)
    if as_json:
        print(json.dumps(result, indent=2), file=out)
    return result
