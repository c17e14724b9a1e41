"""``render_many``: many inputs (or one big scene as tiles), on this machine's
processes or on a Dask cluster; what ``bezraster render`` calls.

    report = br.render_many(["scenes/", "icon.svg"], "out/", jobs=2, scale=2)
    report = br.render_many(["s3://bucket/scenes/"], "s3://bucket/png/", client=client)
    report = br.render_many(["big.json"], "tiles/", tile=4096)

The work is batch.py's: the same job planning (planning.plan_jobs, which is
batch.plan_jobs for plain paths), rendering and encoding (batch.render_job),
summary line and exit status (batch.Summary).  What differs is where it runs
and who writes:

- ``client=None``, plain paths: batch.run, the parent process writes;
- ``client=None`` with URLs, or a Dask client: each task reads its input,
  renders, and writes its PNG to the store itself (storage.write_atomic),
  returning only a small Outcome, so neither inputs nor images pass through
  the client.

Temporary files are named with the run's id; whatever a worker that died
mid-write left behind is removed when the run ends, however it ends.
"""

from __future__ import annotations

import contextlib
import signal
import sys
import time
from dataclasses import dataclass, field
from functools import partial

from . import batch, planning, storage
from .batch import Job, Options, Outcome, Summary
from .workers import Interrupted


@dataclass
class Failure:
    input: str
    reason: str
    refused: bool          # the input is invalid (exit status 2 if nothing else failed)
    target: str = ""


@dataclass
class Report:
    """What a render_many call did: the files written, what failed and why."""
    rendered: list[str] = field(default_factory=list)   # targets written
    failed: list[Failure] = field(default_factory=list)
    seconds: float = 0.0
    summary: Summary = field(default_factory=Summary)

    @property
    def exit_status(self) -> int:
        """0 all rendered; 1 some input failed; 2 every input refused (or usage)."""
        return self.summary.exit_status

    def line(self) -> str:
        """``"132 rendered, 0 failed, 0.60 s"``."""
        return self.summary.line()

    def add(self, outcome: Outcome) -> None:
        if outcome.error is None:
            self.rendered.append(outcome.job.target)
        else:
            self.failed.append(Failure(outcome.job.name, outcome.error, outcome.refused,
                                       outcome.job.target))


def render_many(inputs, output: str, *, client=None, jobs: int | None = None,
                tile: int | None = None, example: bool = False,
                progress: bool | None = None, err=None, **options) -> Report:
    """Render ``inputs`` (scene .json and .svg files, folders of them, paths
    or fsspec URLs) into ``output``, as ``bezraster render`` does.

    ``client``: a dask.distributed Client to run on, or an address for one
    (``"tcp://host:8786"``, or ``"local:N"`` for a LocalCluster of N worker
    processes for this call); None: this machine, in ``jobs`` processes
    (default one per core).  ``tile``: draw each scene as
    tiles of this many pixels a side (bezraster.tools.tiles) into the folder
    ``output`` (several inputs: a folder each).  ``options``: scale, width,
    height, background, tolerance, as for the command line.  Usage errors
    (missing inputs, clashing outputs, bad options) raise batch.UsageError
    before anything is rendered; every other failure is in the report.
    Interrupted (Ctrl-C; SIGTERM and SIGHUP under workers.stop_on_signals):
    the run's tasks are cancelled, its temporary files removed, and
    workers.Interrupted is raised with the summary so far.
    """
    opts = _options(options)
    err = err or sys.stderr
    work = planning.plan_jobs([str(i) for i in inputs], str(output), example)
    if (opts.width or opts.height) and any(j.kind != "svg" for j in work):
        print("bezraster: --width/--height apply to SVG inputs only; scenes keep their "
              "own size (use --scale)", file=err)
    run_id = storage.new_run_id()
    report, start = Report(), time.perf_counter()
    targets: list[str] = []
    try:
        with _connected(client) as client:
            if tile is not None:
                from .tile_run import run_tiles
                run_tiles(work, str(output), tile, opts, client, jobs, run_id, report,
                          progress, err, targets, run_jobs)
            else:
                targets.extend(j.target for j in work)
                run_jobs(work, opts, client, jobs, run_id, report, progress, err)
    except KeyboardInterrupt as exc:  # Ctrl-C, or SIGTERM/SIGHUP under stop_on_signals
        if isinstance(exc, Interrupted) and exc.summary is not None:
            raise  # batch.run's, with its summary
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        raise Interrupted(signum, report.summary) from None
    finally:  # after a local cluster is closed: its workers are gone by now
        storage.sweep(targets, run_id)
        report.seconds = report.summary.seconds = time.perf_counter() - start
    return report


def _connected(client):
    """``client`` itself, or a Client for an address string (closed after the run)."""
    if isinstance(client, str):
        from .dask_backend import connect
        return connect(client)
    return contextlib.nullcontext(client)


def _options(options: dict) -> Options:
    try:
        return Options(**options)
    except TypeError:
        known = ", ".join(Options.__dataclass_fields__)
        unknown = ", ".join(sorted(set(options) - set(Options.__dataclass_fields__)))
        raise TypeError(f"render_many: unknown option(s) {unknown} (known: {known})") from None


def run_jobs(work: list[Job], opts: Options, client, jobs, run_id: str, report: Report,
             progress, err) -> None:
    """Render ``work`` where it was asked, feeding ``report``."""
    if client is not None:
        from .dask_backend import run_on_dask
        run_on_dask(client, work, opts, run_id, report, progress, err)
        return
    urls = any(storage.is_url(j.name) or storage.is_url(j.target) for j in work)
    render = partial(batch.render_and_store, run_id=run_id) if urls else None
    summary = batch.run(work, opts, workers=jobs, progress=progress, err=err,
                        render=render, on_outcome=report.add)
    _merge(report.summary, summary)


def _merge(into: Summary, summary: Summary) -> None:
    into.rendered += summary.rendered
    into.refused += summary.refused
    into.failed += summary.failed
    into.messages.extend(summary.messages)
