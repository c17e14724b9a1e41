"""Running render_many's jobs on a dask.distributed cluster.

Imported only when a cluster is asked for (``--dask``, ``client=``), so that
``import bezraster`` and plain renders never import dask.

- ``connect(address)``: a Client for ``tcp://host:port`` (any address
  dask.distributed accepts), or a LocalCluster of N worker processes for
  ``local[:N]``, as a context manager that closes what it opened.  An
  unreachable scheduler is a DaskError within CONNECT_TIMEOUT seconds.
- ``run_on_dask``: a task per batch of jobs (batch.render_and_store_batch:
  the worker reads each input, renders, writes the PNG atomically, returns
  small Outcomes), reported as tasks complete, in the order they complete.
  Small scenes go up to MAX_BATCH to a task, because a task's own cost is
  about that of rendering one (docs/dask.md).  A worker that
  dies mid-task is dask's to handle: its tasks are run again elsewhere, and
  the atomic write means the dead one left no file in place (its temporary
  file is swept at the end of the run).  A task that kills every worker it
  runs on (more than distributed's ``allowed-failures``) fails as its own
  job, as with ``--jobs``.  Ctrl-C cancels every task of the run.
"""

from __future__ import annotations

import contextlib
import logging
import re
import time

from . import batch
from .batch import DIED, Outcome, UsageError

#: Seconds to wait for a scheduler before giving up.
CONNECT_TIMEOUT = 3.0
_LOCAL = re.compile(r"^local(?::(\d+))?$")


class DaskError(UsageError):
    """No cluster to run on: a bad address, an unreachable scheduler (exit status 2)."""


def _distributed():
    try:
        import distributed
    except ImportError:
        raise DaskError("--dask needs dask.distributed: pip install 'bezraster[dask]'") from None
    return distributed


@contextlib.contextmanager
def connect(address: str, timeout: float = CONNECT_TIMEOUT):
    """A Client for ``address`` (``local[:N]`` or a scheduler address)."""
    distributed = _distributed()
    local = _LOCAL.match(address.strip())
    if local:
        workers = int(local.group(1) or batch.default_workers())
        if workers < 1:
            raise DaskError(f"--dask {address}: a local cluster needs at least 1 worker")
        with distributed.LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                      dashboard_address=":0", silence_logs=logging.CRITICAL,
                                      preload=[__name__]) \
                as cluster, distributed.Client(cluster) as client:
            yield client
        return
    if address.startswith("local"):
        raise DaskError(f"--dask {address}: expected local or local:N (N worker processes)")
    start = time.perf_counter()
    try:
        client = distributed.Client(address, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as exc:
        raise DaskError(f"--dask {address}: cannot reach a Dask scheduler there "
                        f"(gave up after {time.perf_counter() - start:.1f} s: "
                        f"{_first_line(exc)})") from None
    with client:
        yield client


def dask_setup(worker) -> None:
    """Worker preload (local clusters): Ctrl-C reaches the whole process
    group, and only this process acts on it (it cancels the run and closes
    the cluster), so that no worker prints a traceback meanwhile."""
    import signal
    import threading
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.SIG_IGN)


def _first_line(exc: Exception) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


#: Most jobs in one task.  A task's round trip through client, scheduler and
#: worker costs about as much as rendering a small scene (docs/dask.md), so
#: small scenes go several to a task ...
MAX_BATCH = 16
#: ... but few enough that every worker gets this many tasks: the work stays
#: balanced and the progress bar moves.
TASKS_PER_WORKER = 4


def batch_size(jobs: int, workers: int) -> int:
    """Jobs per task for ``jobs`` jobs on ``workers`` workers."""
    return max(1, min(MAX_BATCH, jobs // (max(workers, 1) * TASKS_PER_WORKER)))


def run_on_dask(client, work, options, run_id: str, report, progress, err) -> None:
    """Render ``work`` on ``client``'s cluster, a batch of jobs a task.

    A batch whose task killed every worker it ran on (KilledWorker) is run
    again one job a task, so that only the job that kills workers fails."""
    distributed = _distributed()
    if progress is None:
        progress = len(work) > 1 and hasattr(err, "isatty") and err.isatty()
    summary = report.summary
    reporter = batch._Reporter(summary, len(work), progress, err)
    size = batch_size(len(work), len(client.scheduler_info().get("workers", {})))
    batches = [work[i:i + size] for i in range(0, len(work), size)]
    futures = client.map(batch.render_and_store_batch, batches,
                         key=[f"bezraster-{run_id}-{i}" for i in range(len(batches))],
                         options=options, run_id=run_id)
    jobs_of = {f.key: jobs for f, jobs in zip(futures, batches)}
    pending = distributed.as_completed(futures)
    retried = []
    finished = 0
    try:
        for future in pending:
            jobs = jobs_of.pop(future.key)
            outcomes = _outcomes(future, jobs, distributed)
            future.release()
            if outcomes is None:  # a batch killed its workers: find the job that does
                singles = client.map(batch.render_and_store_batch, [[job] for job in jobs],
                                     key=[f"{future.key}-{k}" for k in range(len(jobs))],
                                     options=options, run_id=run_id)
                retried += singles
                for single, job in zip(singles, jobs):
                    jobs_of[single.key] = [job]
                    pending.add(single)
                continue
            for outcome in outcomes:
                reporter.outcome(outcome)
                report.add(outcome)
            finished += len(outcomes)
    except BaseException:
        pending.clear()
        client.cancel(futures + retried, force=True)
        summary.not_done += len(work) - finished
        raise
    finally:
        reporter.close()


def _outcomes(future, jobs, distributed) -> list[Outcome] | None:
    """The Outcomes of a batch task, or None when a batch of several jobs
    killed its workers (to be run again one job a task)."""
    try:
        return future.result()
    except distributed.KilledWorker:
        if len(jobs) > 1:
            return None
        return [Outcome(jobs[0], error=DIED)]
    except Exception as exc:  # noqa: BLE001 (a bug, or the cluster went away: report it)
        return [Outcome(job, error=f"task failed on the cluster: {type(exc).__name__}: {exc}")
                for job in jobs]
