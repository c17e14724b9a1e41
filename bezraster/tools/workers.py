"""Worker processes for batch renders, and the signals that stop a batch.

``map_unordered`` runs a function over items in forked worker processes,
one item at a time per worker, each over its own pipe:

- a worker that dies (killed, out of memory, a crash) was working on one
  known item, which is reported as lost (``died(item)``), and the worker is
  replaced by a fresh one, so the batch keeps its parallelism.  (A
  ProcessPoolExecutor breaks as a whole when one worker dies: every item in
  flight fails with it and nothing says whose fault it was.)
- workers never outlive the parent: on Linux the kernel kills a worker
  when its parent dies (``prctl(PR_SET_PDEATHSIG)``), elsewhere a thread in
  the worker polls its parent.  So a parent killed by SIGKILL, which runs
  no clean-up, leaves nothing behind either;
- workers ignore SIGINT (Ctrl-C reaches the whole process group, and only
  the parent acts on it: it ends the workers) and take SIGTERM and SIGHUP
  with the default action, dying at once, whatever handlers the parent had
  when it forked them.  Signals are blocked around each fork, so that none
  lands in the child before it has set that up.

Fork, not spawn: workers start with bezraster imported (0.6 s each
otherwise).  The parent runs no threads of its own here (no pool manager
threads), so forking it again to replace a worker is as safe as the first
fork.

``stop_on_signals`` turns SIGTERM and SIGHUP (what ``timeout``, ``docker
stop``, CI cancellation and a closed terminal send) into ``Interrupted``,
a KeyboardInterrupt, so that they stop a batch the way Ctrl-C does: at
once, cleaning up, with exit status 128 + the signal's number.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from collections import deque
from contextlib import contextmanager

#: Signals that stop a batch as Ctrl-C (SIGINT) does.
STOP_SIGNALS = tuple(getattr(signal, name) for name in ("SIGTERM", "SIGHUP")
                     if hasattr(signal, name))
_WORKER_SIGNALS = (signal.SIGINT, *STOP_SIGNALS)
_PR_SET_PDEATHSIG = 1  # linux/prctl.h


class Interrupted(KeyboardInterrupt):
    """A batch stopped by a signal: ``signum`` (SIGINT for Ctrl-C), and the
    batch's ``summary`` so far once the batch has attached it."""

    def __init__(self, signum: int = signal.SIGINT, summary=None):
        super().__init__(signum)
        self.signum = signum
        self.summary = summary

    @property
    def signal_name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_status(self) -> int:
        return 128 + self.signum


@contextmanager
def stop_on_signals():
    """Within the block, SIGTERM and SIGHUP raise Interrupted in the main
    thread (once: repeats are ignored while the batch cleans up).  Does
    nothing outside the main thread, where Python cannot set handlers."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def stop(signum, frame):
        for s in STOP_SIGNALS:
            signal.signal(s, signal.SIG_IGN)
        raise Interrupted(signum)
    previous = {s: signal.signal(s, stop) for s in STOP_SIGNALS}
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


# ------------------------------------------------------------------ workers
class _Worker:
    """One forked process that calls ``work`` on each item sent to it."""

    def __init__(self, context, work):
        here, there = context.Pipe()
        self.process = context.Process(target=_serve, args=(there, work, os.getpid()),
                                       daemon=True)
        mask = _block_signals()
        try:
            self.process.start()
        finally:
            _restore_signals(mask)
        there.close()
        self.conn = here
        self.item = None  # what it is working on

    def give(self, item) -> None:
        self.item = item
        try:
            self.conn.send(item)
        except OSError:
            pass  # it died between items: take() reports the death

    def take(self):
        """(True, result), or (False, None) when the worker died instead."""
        try:
            return True, self.conn.recv()
        except (EOFError, OSError):  # the pipe closed: the process is gone
            return False, None

    def end(self, kill: bool) -> None:
        """Ask the worker to stop (or kill it), and reap it."""
        try:
            if kill:
                self.process.kill()
            else:
                self.conn.send(None)
        except (OSError, ValueError):
            pass
        self.process.join(None if not kill else 5)
        self.conn.close()


def _serve(conn, work, parent: int) -> None:
    """A worker's life: results for items until told to stop (None) or the
    pipe closes."""
    for s in STOP_SIGNALS:
        signal.signal(s, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _WORKER_SIGNALS)
    _die_with_parent(parent)
    while True:
        try:
            item = conn.recv()
        except (EOFError, OSError):
            return
        if item is None:
            return
        conn.send(work(item))


def _die_with_parent(parent: int) -> None:
    if sys.platform.startswith("linux"):
        try:
            import ctypes
            libc = ctypes.CDLL(None, use_errno=True)
            ok = libc.prctl(_PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) == 0
        except (OSError, AttributeError):
            ok = False
        if ok:
            if os.getppid() != parent:  # the parent died before prctl took effect
                os._exit(1)
            return
    threading.Thread(target=_watch_parent, args=(parent,), daemon=True).start()


def _watch_parent(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(0.5)
    os._exit(1)


def _block_signals():
    """Block the signals a worker sets up for; returns the mask to restore."""
    if not hasattr(signal, "pthread_sigmask"):
        return None
    return signal.pthread_sigmask(signal.SIG_BLOCK, _WORKER_SIGNALS)


def _restore_signals(mask) -> None:
    if mask is not None:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)


def _context():
    import multiprocessing
    if "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    return multiprocessing.get_context()


def map_unordered(work, items, workers: int, done, died) -> None:
    """``done(work(item))`` for every item, computed in ``workers`` worker
    processes, in the order results arrive; ``died(item)`` for an item whose
    worker died while working on it (that worker is then replaced).  On any
    exception (KeyboardInterrupt included) every worker is killed first."""
    context = _context()
    todo = deque(items)
    pool: list[_Worker] = []
    try:
        while todo and len(pool) < workers:
            pool.append(_Worker(context, work))
            pool[-1].give(todo.popleft())
        _drain(pool, todo, context, work, done, died)
    except BaseException:
        for w in pool:
            w.end(kill=True)
        raise
    for w in pool:
        w.end(kill=False)


def _drain(pool: list, todo: deque, context, work, done, died) -> None:
    from multiprocessing.connection import wait
    busy = {w.conn: w for w in pool}
    while busy:
        for conn in wait(list(busy)):
            w = busy.pop(conn)
            alive, result = w.take()
            if alive:
                done(result)
            else:
                w.end(kill=True)
                pool.remove(w)
                died(w.item)
                if not todo:
                    continue
                w = _Worker(context, work)  # the batch keeps its parallelism
                pool.append(w)
            if todo:
                w.give(todo.popleft())
                busy[w.conn] = w
