"""The one place that decides how kernels are compiled, cached and loaded.

Two ways a kernel reaches machine code
--------------------------------------
* **A compiled module** (kernels/_aot.py).  ``pip install .`` compiles the
  kernels Python calls into an extension module beside this file, ahead of
  time, for this machine's CPU.  A process whose kernels all come from it
  never imports numba: a fill, a stroke and a save start in about a quarter
  of a second, and an empty numba cache costs nothing.  It is used only for
  the sources it was built from (a digest of this folder) and on the CPU it
  was built for, and only for calls whose arrays have the types it was
  compiled for (each call checks them; any other call goes to numba).
* **numba, just in time** (kernels/_dispatch.py).  ``numba.njit`` with a
  disk cache, so that a second process loads machine code instead of
  compiling again.  The cache directory is named after a digest of all
  kernel sources: the fill pipeline (fill.py) links kernels of scan.py,
  flatten.py and composite.py, and numba checks a cached function against
  its own file only, so after an edit of scan.py it would load a stale fill
  kernel.  The base directory is ``NUMBA_CACHE_DIR`` when set, else the
  package's ``kernels/__pycache__`` when writable, else a per-user cache
  directory; when none is writable, kernels compile each run.  A wheel built
  by setup.py also carries numba's cache (``kernels/_prebuilt``), which an
  empty cache starts from.

With a usable compiled module, ``kernel`` returns a LazyKernel: numba is
imported when the first call needs it, and at that moment every kernel
becomes a numba dispatcher (their module globals are rebound, so kernels
calling kernels compile as before).  Without one (a source checkout, an
edited kernel, another CPU, NUMBA_DISABLE_JIT or NUMBA_BOUNDSCHECK set,
BEZRASTER_AOT=0), ``kernel`` returns numba's dispatcher at once, as it
always did (under BEZRASTER_AOT=record, one that notes the calls Python
makes: what to compile into the module).

Under ``NUMBA_DISABLE_JIT=1`` numba returns the plain Python functions, which
is how CI keeps the kernels honest as ordinary Python.
"""

from __future__ import annotations

import sys

from . import _aot

#: The compiled module's kernels (kernels/_aot.py), a Recorder of the calls
#: to compile into one (BEZRASTER_AOT=record), or None: numba only.
_COMPILED = _aot.usable()
#: Kernels made while numba was not yet needed, to turn into dispatchers.
_LAZY: list["LazyKernel"] = []
_MATERIALIZED = not isinstance(_COMPILED, _aot.Compiled)


class LazyKernel:
    """A kernel before numba is needed.  A kernel the compiled module holds
    is its checked caller (``fast``, kernels/_aot.py) instead; calls to
    this one, and calls the checked caller does not take, import numba and
    go to the dispatcher, and from then on every kernel is one.  Attributes
    other than calls (``signatures``, ``py_func``...) are the dispatcher's."""

    def __init__(self, fn, inline: bool):
        self.py_func = fn
        self.inline = inline
        self.key = f"{fn.__module__}:{fn.__qualname__}"
        self.__name__, self.__qualname__ = fn.__name__, fn.__qualname__
        self.__module__, self.__doc__ = fn.__module__, fn.__doc__
        self.fast = None  # the compiled module's checked caller, if it has the kernel
        self._dispatcher = None

    def __call__(self, *args, **kwargs):
        return self.dispatcher()(*args, **kwargs)

    def dispatcher(self):
        """numba's dispatcher for this kernel (imports numba)."""
        if self._dispatcher is None:
            materialize()
        return self._dispatcher

    def __getattr__(self, name):
        if name.startswith("__"):
            raise AttributeError(name)
        return getattr(self.dispatcher(), name)

    def __repr__(self):
        return f"<bezraster kernel {self.key}>"


def materialize() -> None:
    """Make every kernel defined so far a numba dispatcher, and rebind the
    module globals that held them (so that kernels calling kernels compile
    against dispatchers)."""
    global _MATERIALIZED
    if _MATERIALIZED:
        return
    _MATERIALIZED = True
    from . import _dispatch
    for lazy in _LAZY:
        lazy._dispatcher = _dispatch.make(lazy.py_func, lazy.inline, _COMPILED)
        module = sys.modules.get(lazy.py_func.__module__)
        if getattr(module, lazy.__name__, None) in (lazy, lazy.fast):
            setattr(module, lazy.__name__, lazy._dispatcher)
    _LAZY.clear()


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
    if _MATERIALIZED:
        from . import _dispatch
        return _dispatch.make(fn, inline, _COMPILED)
    lazy = LazyKernel(fn, inline)
    _LAZY.append(lazy)
    lazy.fast = _COMPILED.entry(lazy.key, lazy.dispatcher)
    return lazy if lazy.fast is None else lazy.fast


def cache_dir() -> str | None:
    """Where numba keeps compiled kernels (None: nowhere, they compile each run)."""
    from . import _dispatch
    return _dispatch.CACHE_DIR


def __getattr__(name: str):
    # numba's side, for the warm-up command and the tests.
    if name in ("_Kernel", "notice", "NOTICE"):
        from . import _dispatch
        return getattr(_dispatch, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
