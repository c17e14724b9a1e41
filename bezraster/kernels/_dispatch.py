"""The numba side of kernels/_jit.py: dispatchers, the kernel cache, the
compile notice.  Imported only when a kernel runs through numba (no
compiled module, kernels/_aot.py, serves it), so a process whose kernels
all come from that module never imports numba."""

from __future__ import annotations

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

from . import OPTIONS, _aot, _fastload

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
    digest = _aot.source_digest()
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


CACHE_DIR = None if numba.core.config.DISABLE_JIT else _cache_dir()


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


class _Recorded(_Kernel):
    """BEZRASTER_AOT=record: a kernel that notes each call from Python in
    its ``recorder`` (what kernels/_aot.py compiles into the module; calls
    between kernels are inside their machine code and never come here)."""

    recorder = None

    def __call__(self, *args, **kwargs):
        key = f"{self.py_func.__module__}:{self.py_func.__qualname__}"
        self.recorder.called.setdefault(key, self)
        return super().__call__(*args, **kwargs)


def make(fn, inline: bool, recorder=None):
    """numba's dispatcher for kernel ``fn`` (``fn`` itself under
    NUMBA_DISABLE_JIT=1: the kernels run as plain Python); one that notes
    its calls from Python in ``recorder``, an _aot.Recorder, if given."""
    if numba.core.config.DISABLE_JIT:
        return fn
    options = {**OPTIONS, "inline": "always" if inline else "never"}
    recording = isinstance(recorder, _aot.Recorder)
    dispatcher = (_Recorded if recording else _Kernel)(py_func=fn, locals={},
                                                       targetoptions=options)
    if recording:
        dispatcher.recorder = recorder
    dispatcher.cache_pending = CACHE_DIR is not None
    return dispatcher


def _enable_cache(dispatcher: _Kernel) -> None:
    # numba picks a function's cache location when caching is enabled, from
    # config.CACHE_DIR; set it for our kernels only and put it back.
    saved = numba.core.config.CACHE_DIR
    numba.core.config.CACHE_DIR = CACHE_DIR
    try:
        if _fastload.AVAILABLE:
            dispatcher._cache = _fastload.FastLoadCache(dispatcher.py_func)
        else:
            dispatcher.enable_caching()
    except Exception:  # no usable cache locator after all: compile each run
        pass
    finally:
        numba.core.config.CACHE_DIR = saved


