"""The one place that decides how kernels are compiled and cached.

Kernels are compiled with ``numba.njit(cache=True)`` so that a second process
loads machine code from disk instead of compiling again (seconds saved on
every cold start).

Where the cache lives, and why not numba's default
-------------------------------------------------
numba validates a cached function against a hash of *its own* source file
only.  The fill pipeline (fill.py) calls kernels in scan.py, flatten.py and
composite.py, whose machine code is linked into it; after an edit of
scan.py, numba would happily load a stale fill kernel.  So the cache
directory is named after a digest of all kernel sources: any change to any
kernel means a fresh directory, and nothing stale can be loaded.

The base directory is ``NUMBA_CACHE_DIR`` when set, else the package's own
``kernels/__pycache__`` when writable, else a per-user cache directory.
When none is writable (a read-only install with a read-only home),
compiling without a cache is the fallback: slower starts, but import never
fails.  A wheel built by setup.py carries the kernels compiled at build
time (``kernels/_prebuilt``); an empty cache starts as a copy of them.

Under ``NUMBA_DISABLE_JIT=1`` numba returns the plain Python functions, which
is how CI keeps the kernels honest as ordinary Python.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import sys
import time
from pathlib import Path

import numba
import numba.core.caching
import numba.core.config
import numba.core.event
from numba.core import types
from numba.core.registry import CPUDispatcher

from . import _fastload


_HERE = Path(__file__).parent
_PREFIX = "bezraster-kernels-"
#: Kernels compiled when the wheel was built (setup.py), absent otherwise.
_PREBUILT = _HERE / "_prebuilt"


def _writable(folder: Path) -> bool:
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe = folder / f".probe-{os.getpid()}"
        probe.write_bytes(b"")
        probe.unlink()
        return True
    except OSError:
        return False


def _cache_dir() -> str | None:
    """This source version's cache directory, or None when none is writable."""
    # _fastload.py only loads what numba compiled: it changes no kernel code.
    sources = sorted(p for p in _HERE.glob("*.py") if p.name != "_fastload.py")
    digest = hashlib.sha1(b"".join(p.read_bytes() for p in sources)).hexdigest()[:16]
    bases = []
    if os.environ.get("NUMBA_CACHE_DIR"):
        bases.append(Path(os.environ["NUMBA_CACHE_DIR"]))
    bases.append(_HERE / "__pycache__")
    bases.append(Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "bezraster")
    for base in bases:
        if _writable(base):
            for old in base.glob(_PREFIX + "*"):  # other source versions
                if old.name != _PREFIX + digest:
                    shutil.rmtree(old, ignore_errors=True)
            _adopt_prebuilt(base / (_PREFIX + digest))
            return str(base / (_PREFIX + digest))
    return None


def _adopt_prebuilt(target: Path) -> None:
    """Start an empty cache from the kernels compiled when the wheel was
    built (see setup.py), if it holds them for these sources.

    numba files a function's cache under a name made from its source
    folder's path, which differs between the build and the install, so the
    files are copied under this install's name.  numba still checks its
    version, the CPU and each function's source before using an entry.
    """
    source = _PREBUILT / target.name
    if target.exists() or target.parent == _PREBUILT or not source.is_dir():
        return
    folders = [d for d in source.iterdir() if d.is_dir()]
    locator = getattr(numba.core.caching, "UserProvidedCacheLocator", None) or \
        getattr(numba.core.caching, "_UserProvidedCacheLocator", None)
    if len(folders) != 1 or locator is None:
        return
    subpath = locator.get_suitable_cache_subpath(str(_HERE / "fill.py"))
    staging = target.parent / f".{target.name}.{os.getpid()}"  # complete, then renamed
    try:
        shutil.copytree(folders[0], staging / subpath)
        os.rename(staging, target)
    except OSError:  # another process was quicker, or no room: compile as usual
        shutil.rmtree(staging, ignore_errors=True)


_CACHE_DIR = None if numba.core.config.DISABLE_JIT else _cache_dir()


class _Kernel(CPUDispatcher):
    """A dispatcher that compiles one specialisation per plain argument type.

    When a kernel calls another, numba types constant arguments (``0``, a
    counter's first value, ``False``) as literals and compiles the callee
    for those too: a callee in a loop that threads a counter through it is
    compiled twice, once for ``Literal[int](0)`` and once for ``int64``
    (measured: 155 specialisations of 84 kernels, 128 without).  Widening
    literals to their type first costs nothing at run time: the constant is
    passed as a value.
    """

    #: Caching is set up on the first compile, not at import: a process with
    #: a warm cache only ever loads the few kernels Python calls (the others
    #: are linked into those), and setting up each cache touches the disk.
    cache_pending = False

    def compile(self, sig):
        if self.cache_pending:
            self.cache_pending = False
            _enable_cache(self)
        if not isinstance(self._cache, _fastload.FastLoadCache):
            _fastload.import_array_math()  # numba's own load, or a compile, sets up numba
        return super().compile(sig)

    def get_call_template(self, args, kws):
        args = tuple(types.unliteral(a) for a in args)
        kws = {k: types.unliteral(v) for k, v in kws.items()}
        return super().get_call_template(args, kws)


class _CompileNotice(numba.core.event.Listener):
    """Counts kernel compiles, and says once on stderr that kernels are being
    compiled when one has been going on for NOTICE_AFTER seconds (the first
    fill or stroke with an empty cache takes tens of seconds; silence that
    long looks like a hang)."""

    def __init__(self):
        self.compiles = 0
        self.shown = False
        self._outer = []  # per nested compile event: is it inside one of ours?
        self._started = 0.0

    def on_start(self, event):
        ours = bool(self._outer and self._outer[-1]) or \
            isinstance(event.data.get("dispatcher"), _Kernel)
        if ours and not any(self._outer):
            self._started = time.perf_counter()
        self._outer.append(ours)
        self.compiles += ours
        self._check()

    def on_end(self, event):
        self._check()
        self._outer.pop()

    def _check(self):
        if (not self.shown and any(self._outer)
                and time.perf_counter() - self._started > NOTICE_AFTER):
            self.shown = True
            print(NOTICE, file=sys.stderr, flush=True)


#: Seconds of compiling before the notice is shown.
NOTICE_AFTER = 2.0
NOTICE = ("bezraster: compiling kernels (first use only; cached afterwards; "
          "`bezraster warm-up` does it ahead)…")
notice = _CompileNotice()
numba.core.event.register("numba:compile", notice)


def kernel(fn=None, *, inline: bool = False):
    """Compile ``fn`` as a numba kernel, cached on disk where possible.

    ``inline=True`` (as ``@kernel(inline=True)``) inlines the function into
    its callers at numba's level: no call, and no reference counting of the
    array arguments (a helper that stays a call pays an atomic increment and
    decrement per array argument).  It costs compile time: every inlined
    call site is typed and compiled again, so inlined helpers that inline
    others at several call sites multiply (the stroker's two _pass_join
    calls per pass, each with _join twice, and scan.add_edge's four
    _walk_edge calls were over half of all compile time).  So: inline a
    helper that runs per cell, edge or vertex, where a call would show in
    the warm timings (_walk_edge as a call made text and long paths 4-5%
    slower); otherwise keep it a call with few array arguments (_join takes
    one).  LLVM inlines small helpers by itself and prunes their reference
    counts.  docs/first-use.md has the figures.
    """
    if fn is None:
        return lambda f: kernel(f, inline=inline)
    if numba.core.config.DISABLE_JIT:
        return fn
    options = {"nopython": True, "nogil": True, "inline": "always" if inline else "never"}
    dispatcher = _Kernel(py_func=fn, locals={}, targetoptions=options)
    dispatcher.cache_pending = _CACHE_DIR is not None
    return dispatcher


def _enable_cache(dispatcher: _Kernel) -> None:
    # numba picks a function's cache location when caching is enabled, from
    # config.CACHE_DIR; set it for our kernels only and put it back.
    saved = numba.core.config.CACHE_DIR
    numba.core.config.CACHE_DIR = _CACHE_DIR
    try:
        if _fastload.AVAILABLE:
            dispatcher._cache = _fastload.FastLoadCache(dispatcher.py_func)
        else:
            dispatcher.enable_caching()
    except Exception:  # no usable cache locator after all: compile each run
        pass
    finally:
        numba.core.config.CACHE_DIR = saved


def cache_dir() -> str | None:
    """Where compiled kernels are kept (None: nowhere, they compile each run)."""
    return _CACHE_DIR
