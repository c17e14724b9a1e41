"""render_many with ``tile=``: each scene drawn as tiles (bezraster.tools.tiles).

1. Each scene is planned where the work runs (on a Dask worker, or in this
   process for a local run), which also checks it: a refused scene is one
   failure, named, and makes no tiles.
2. The tiles of every scene are jobs like any other (TileJob, kind "tile",
   rendered by batch.render_job) and run through many.run_jobs: locally in
   processes (forked workers inherit the planned scenes), or as Dask tasks
   (each worker plans a scene once and keeps it for its next tiles).
3. A scene's index (tiles.json) is written last, and only if all its tiles
   were: its presence means the set is complete.
"""

from __future__ import annotations

import os

from . import batch, storage, tiles
from .batch import Job, Options, Outcome, UsageError


def run_tiles(work: list[Job], output: str, tile, opts: Options, client, jobs, run_id: str,
              report, progress, err, targets: list[str], run_jobs) -> None:
    """Plan each scene's grid, render its tiles with ``run_jobs`` (many.run_jobs)
    and write its index; what is refused goes to ``report``."""
    try:
        tile = tiles.check_tile(tile)
    except ValueError as exc:
        raise UsageError(f"--tile: {exc}") from None
    folders = _folders(work, output)
    grids = _plan(work, opts, tile, client, run_id)
    tile_work, planned = [], []
    for job, folder, grid in zip(work, folders, grids):
        if isinstance(grid, Outcome):
            _refused(grid, report, err)
            continue
        planned.append((job, folder, grid))
        tile_work.extend(tiles.tile_jobs(job.name, job.kind, folder, grid, run_id))
    targets.extend(j.target for j in tile_work)
    targets.extend(storage.join(f, tiles.INDEX_NAME) for _, f, _ in planned)
    if tile_work:
        run_jobs(tile_work, opts, client, jobs, run_id, report, progress, err)
    failed = {f.input for f in report.failed}
    tolerance = _tolerance(opts)
    for job, folder, grid in planned:
        if job.name in failed:
            continue
        index = storage.join(folder, tiles.INDEX_NAME)
        try:
            storage.write_atomic(index, tiles.index_bytes(job.name, grid, tolerance), run_id)
        except OSError as exc:
            _refused(Outcome(Job(job.name, job.kind, index),
                             error=f"cannot write {index}: {exc.strerror or exc}"), report, err)


def _folders(work: list[Job], output: str) -> list[str]:
    """The tile folder of each input: ``output`` for one, ``output/<name>`` for several."""
    if output.lower().endswith(".png"):
        raise UsageError(f"-o {output}: --tile writes a folder of tiles, not a .png file")
    if not storage.is_url(output) and os.path.isfile(output):
        raise UsageError(f"-o {output}: --tile writes a folder of tiles, and this is a file")
    for job in work:
        if job.kind == "svg":
            raise UsageError(f"{job.name}: --tile draws .json scenes; SVG documents are "
                             f"rendered whole")
    if len(work) == 1:
        return [output]
    return [storage.join(output, os.path.splitext(os.path.basename(j.target))[0]) for j in work]


def _plan(work: list[Job], opts: Options, tile: int, client, run_id: str) -> list:
    """A Grid (or a failure Outcome) for each input, planned where work runs."""
    if client is None:
        return [plan_grid(job, opts, tile, run_id) for job in work]
    futures = client.map(plan_grid, work, opts=opts, tile=tile, run_id=run_id, pure=False)
    return client.gather(futures)


def plan_grid(job: Job, opts: Options, tile: int, run_id: str):
    """The tile grid of a scene (planning it, here), or an Outcome saying why not."""
    try:
        return tiles.tiled(job.name, job.kind, opts, tile, run_id).grid
    except (ValueError, TypeError) as exc:  # the scene is refused (SceneError)
        return Outcome(job, error=batch._explain(exc, job.name), refused=True)
    except OSError as exc:
        return Outcome(job, error=f"cannot read: {exc.strerror or exc}")


def _refused(outcome: Outcome, report, err) -> None:
    """Count and report a failure that is not a tile's (planning, the index)."""
    summary = report.summary
    summary.refused += outcome.refused
    summary.failed += not outcome.refused
    message = f"bezraster: {outcome.job.name}: {outcome.error}"
    summary.messages.append(message)
    print(message, file=err, flush=True)
    report.add(outcome)


def _tolerance(opts: Options) -> float:
    from ..flatten import check_tolerance
    return check_tolerance(opts.tolerance)
