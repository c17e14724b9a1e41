"""``bezraster render``: scene (.json) and SVG files to PNGs, many at once.

The work is split so that nothing half-done ever reaches the output folder:

- a *job* (one input, one target) is rendered and encoded to PNG bytes by
  ``render_job``, in a worker process (or in-process for ``--jobs 1``).  It
  never raises for bad input: it returns an Outcome saying what went wrong;
- the parent process alone writes files, each atomically (a temporary file
  in the target's folder, renamed over the target only when complete).  A
  worker that dies, or Ctrl-C at any moment, leaves at worst a target that
  was never written: never a partial PNG, never a good one overwritten
  with garbage.

Workers (bezraster/tools/workers.py) take one job at a time, so a worker that
dies (killed, out of memory, a crash) fails exactly the job it was
rendering; it is replaced, and the rest of the batch keeps its
parallelism.  Workers die with the parent, however it ends.  Ctrl-C,
SIGTERM and SIGHUP (the CLI runs it under workers.stop_on_signals) end the
workers at once and raise ``Interrupted`` with the summary so far.

Exit status (``run`` returns it): 0 every input rendered; 1 some input
failed; 2 usage errors (bad options, missing inputs, unsupported file
types, two inputs that would write the same PNG, an output that is one of
the inputs: all found before anything is rendered), or every input refused
as invalid.
"""

from __future__ import annotations

import functools
import os
import signal
import sys
import time
from dataclasses import dataclass, field

from . import storage
from ..atomic import write_atomically
from .errors import UsageError
from ..png import encode_png
from .workers import Interrupted, map_unordered

INPUT_TYPES = {".json": "scene", ".svg": "svg"}


@dataclass(frozen=True)
class Options:
    """What applies to every input."""
    scale: float | None = None
    width: float | None = None        # SVG only
    height: float | None = None       # SVG only
    background: object = None         # None: each input's own
    tolerance: float | None = None


@dataclass(frozen=True)
class Job:
    name: str      # as the user named it (a path, or "example")
    kind: str      # "scene", "svg" or "example"
    target: str    # the PNG to write


@dataclass
class Outcome:
    job: Job
    png: bytes | None = None
    size: tuple[int, int] = (0, 0)
    error: str | None = None
    refused: bool = False            # the input itself is invalid (not a failure to render it)
    seconds: float = 0.0


@dataclass
class Summary:
    rendered: int = 0
    refused: int = 0
    failed: int = 0
    not_done: int = 0                # interrupted before these were finished
    seconds: float = 0.0
    messages: list[str] = field(default_factory=list)

    @property
    def exit_status(self) -> int:
        if self.failed or (self.refused and self.rendered):
            return 1
        return 2 if self.refused else 0

    def line(self) -> str:
        bad = self.refused + self.failed
        left = f", {self.not_done} not rendered" if self.not_done else ""
        return f"{self.rendered} rendered, {bad} failed{left}, {self.seconds:.2f} s"


# ------------------------------------------------------------------- the jobs
def plan_jobs(inputs, output: str, example: bool = False) -> list[Job]:
    """One Job per input file (folders expanded), or UsageError."""
    named: list[tuple[str, str]] = [("example", "example")] if example else []
    any_folder = False
    for given in inputs:
        if os.path.isdir(given):
            any_folder = True
            found = sorted(e.path for e in os.scandir(given)
                           if e.is_file() and _input_kind(e.name) is not None)
            if not found:
                raise UsageError(f"{given}: no .json or .svg files in this folder")
            named.extend((p, _input_kind(p)) for p in found)
        elif not os.path.exists(given):
            raise UsageError(f"{given}: no such file or folder")
        elif _input_kind(given) is None:
            raise UsageError(f"{given}: not a .json scene or an .svg file")
        else:
            named.append((given, _input_kind(given)))
    if not named:
        raise UsageError("give one or more .json or .svg files (or folders of them), or --example")
    to_folder = len(named) > 1 or any_folder or os.path.isdir(output) or output.endswith(os.sep)
    if to_folder and os.path.exists(output) and not os.path.isdir(output):
        raise UsageError(f"-o {output}: several inputs need a folder, and this is a file")
    if to_folder and output.lower().endswith(".png"):
        raise UsageError(f"-o {output}: several inputs need a folder, not a .png name")
    jobs = [Job(name, kind, _target(name, output) if to_folder else output) for name, kind in named]
    _refuse_clashes(jobs)
    _refuse_overwriting_inputs(jobs)
    return jobs


def _input_kind(name: str) -> str | None:
    return INPUT_TYPES.get(os.path.splitext(name)[1].lower())


def _target(name: str, folder: str) -> str:
    return os.path.join(folder, os.path.splitext(os.path.basename(name))[0] + ".png")


def _refuse_clashes(jobs: list[Job]) -> None:
    seen: dict[str, Job] = {}
    for job in jobs:
        key = os.path.normcase(os.path.abspath(job.target))
        if key in seen:
            raise UsageError(f"{seen[key].name} and {job.name} would both write {job.target}")
        seen[key] = job


def _refuse_overwriting_inputs(jobs: list[Job]) -> None:
    """An output that is one of the inputs would destroy it.  Files are
    compared by device and inode, so the same file reached by another name
    (a symlink, "..", a hard link, another case) is caught too; a target
    that does not exist yet cannot be an input."""
    inputs: dict[tuple[int, int], Job] = {}
    for job in jobs:
        if job.kind != "example":
            st = os.stat(job.name)
            inputs[(st.st_dev, st.st_ino)] = job
    for job in jobs:
        try:
            st = os.stat(job.target)
        except OSError:
            continue
        source = inputs.get((st.st_dev, st.st_ino))
        if source is not None:
            raise UsageError(f"-o {job.target}: this is the input {source.name}; writing the PNG "
                             "there would destroy it")


# --------------------------------------------------------- rendering one job
def render_job(job: Job, options: Options) -> Outcome:
    """Render and encode one job; every error becomes the Outcome's."""
    start = time.perf_counter()
    try:
        canvas, tolerance = _render(job, options)
        png = encode_png(canvas, {"bezraster:tolerance": repr(tolerance),
                                  "bezraster:source": os.path.basename(job.name)})
        return Outcome(job, png, (canvas.width, canvas.height),
                       seconds=time.perf_counter() - start)
    except (ValueError, TypeError) as exc:  # the input is invalid (SceneError is a ValueError)
        return Outcome(job, error=_explain(exc, job.name), refused=True)
    except MemoryError:
        return Outcome(job, error="out of memory")
    except RecursionError:
        return Outcome(job, error="input nested too deeply")
    except OSError as exc:
        return Outcome(job, error=f"cannot read: {exc.strerror or exc}")
    except ImportError as exc:
        return Outcome(job, error=str(exc))
    except Exception as exc:  # a bug: report it, and carry on with the others
        return Outcome(job, error=f"internal error: {type(exc).__name__}: {exc}")


def _render(job: Job, options: Options):
    if job.kind in ("scene", "example"):  # the scene is checked before numba is imported
        from ..scene import render
        if job.kind == "example":
            from .example import scene
            source = scene()
        else:
            source = job.name
        canvas = render(source, tolerance=options.tolerance, scale=options.scale,
                        background=options.background)
        from ..flatten import check_tolerance
        return canvas, check_tolerance(options.tolerance)
    from ..flatten import check_tolerance
    tolerance = check_tolerance(options.tolerance)
    if job.kind == "tile":  # one tile of a big scene: a bezraster.tools.tiles.TileJob draws itself
        return job.render(options, tolerance), tolerance
    if job.kind == "svg":
        from ..svg import render_svg
        canvas = render_svg(job.name, options.width, options.height, tolerance=tolerance,
                            background=options.background, scale=options.scale)
        return canvas, tolerance
    raise ValueError(f"unknown job kind {job.kind!r}")


def _explain(exc: Exception, name: str) -> str:
    """The reason, without the input's name (the report puts it first)."""
    from ..scene_schema import SceneError
    if isinstance(exc, SceneError):
        return exc.describe()
    return str(exc).removeprefix(f"{name}: ")


def write_atomic(filename: str, data: bytes) -> None:
    """Write ``data`` to ``filename`` atomically (bezraster.atomic): on any
    failure (Ctrl-C included) the temporary file goes."""
    write_atomically(filename, lambda fh: fh.write(data), suffix=".png.part")


# ------------------------------------------ on a worker: one task (many.py, dask_backend.py)
def render_and_store(job: Job, options: Options, run_id: str) -> Outcome:
    """Read the input where this runs, render it (batch.render_job) and write
    the PNG to its target atomically; the Outcome carries no PNG bytes."""
    with storage.scratch_folder() as scratch:
        try:
            local = job if job.kind == "tile" else _local_job(job, scratch)
        except OSError as exc:
            return Outcome(job, error=f"cannot read: {exc.strerror or exc}")
        except ValueError as exc:  # over the size limit
            return Outcome(job, error=_explain(exc, job.name), refused=True)
        outcome = render_job(local, options)
    outcome.job = job
    if local is not job and outcome.error:
        outcome.error = outcome.error.replace(local.name, job.name)
    if outcome.png is not None:
        try:
            storage.write_atomic(job.target, outcome.png, run_id)
        except OSError as exc:
            outcome.error = f"cannot write {job.target}: {exc.strerror or exc}"
        outcome.png = None
    return outcome


def render_and_store_batch(jobs: list[Job], options: Options, run_id: str) -> list[Outcome]:
    """render_and_store for each of ``jobs``: one dask task for several scenes."""
    return [render_and_store(job, options, run_id) for job in jobs]


def _local_job(job: Job, scratch: str) -> Job:
    """The job with a URL input replaced by a local copy under the same base name."""
    if job.kind == "example" or not storage.is_url(job.name):
        return job
    return Job(storage.local_copy(job.name, scratch), job.kind, job.target)


# -------------------------------------------------------------- the batch run
def run(jobs: list[Job], options: Options, workers: int | None = None,
        progress: bool | None = None, err=None, *, render=None, on_outcome=None) -> Summary:
    """Render every job, write the PNGs, report on ``err`` (stderr).

    ``render(job, options) -> Outcome`` (default render_job) renders one job
    (in the worker processes); an Outcome that comes back without PNG bytes
    is only reported (its render wrote it, or failed).  ``on_outcome(outcome)``
    is called for each job once it is written or has failed.

    Interrupted (Ctrl-C, or SIGTERM/SIGHUP under ``stop_on_signals``): the
    workers are ended at once and ``Interrupted`` is raised with the summary
    so far (``not_done``: the jobs that were not finished)."""
    err = err or sys.stderr
    render = render or render_job
    workers = max(1, min(workers or default_workers(), len(jobs)))
    if progress is None:
        progress = len(jobs) > 1 and hasattr(err, "isatty") and err.isatty()
    summary = Summary()
    start = time.perf_counter()
    report = _Reporter(summary, len(jobs), progress, err)

    def done(outcome: Outcome) -> None:
        report.outcome(_save(outcome))
        if on_outcome is not None:
            on_outcome(outcome)
    try:
        if workers == 1:
            for job in jobs:
                done(render(job, options))
        else:
            map_unordered(functools.partial(render, options=options), jobs, workers,
                          done=done, died=lambda job: done(Outcome(job, error=DIED)))
    except KeyboardInterrupt as exc:
        summary.not_done = len(jobs) - summary.rendered - summary.refused - summary.failed
        signum = exc.signum if isinstance(exc, Interrupted) else signal.SIGINT
        raise Interrupted(signum, summary) from None
    finally:
        report.close()
        summary.seconds = time.perf_counter() - start
    return summary


def default_workers() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _save(outcome: Outcome) -> Outcome:
    if outcome.png is not None:
        try:
            os.makedirs(os.path.dirname(os.path.abspath(outcome.job.target)), exist_ok=True)
            write_atomic(outcome.job.target, outcome.png)
        except OSError as exc:
            outcome.error = f"cannot write {outcome.job.target}: {exc.strerror or exc}"
        outcome.png = None
    return outcome


class _Reporter:
    """Messages and the progress bar (tqdm, when stderr is a terminal)."""

    def __init__(self, summary: Summary, total: int, progress: bool, err):
        self.summary, self.err = summary, err
        self.bar = None
        if progress:
            self.bar = _quiet_tqdm()(total=total, unit="file", file=err, leave=False,
                                     dynamic_ncols=True)

    def outcome(self, o: Outcome) -> None:
        s = self.summary
        if o.error is None:
            s.rendered += 1
            if self.bar is None:
                self._say(f"wrote {o.job.target} ({o.size[0]} x {o.size[1]})")
        else:
            s.refused += o.refused
            s.failed += not o.refused
            self._say(f"bezraster: {o.job.name}: {o.error}")
        if self.bar is not None:
            self.bar.update(1)

    def _say(self, text: str) -> None:
        self.summary.messages.append(text)
        if self.bar is not None:
            self.bar.write(text, file=self.err)
        else:
            print(text, file=self.err, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def _quiet_tqdm():
    """tqdm without its monitor thread: worker processes are forked after the
    bar exists, and forking a process that has threads can deadlock the
    child (Python 3.12 warns of it).  The bar is updated on every file, so
    the monitor (which wakes up stalled bars) has nothing to do."""
    from tqdm import tqdm

    class Bar(tqdm):
        monitor_interval = 0
    return Bar


DIED = "the worker process died while rendering it (killed, out of memory, or a crash)"
