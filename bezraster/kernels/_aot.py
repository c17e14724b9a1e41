"""Kernels compiled ahead of time into an extension module (numba.pycc).

Why
---
numba compiles kernels on first use and caches the machine code, but even
a warm process must import numba (0.3-0.45 s, some 50,000 objects that
Python's shutdown then collects over again, 0.1-0.2 s) before it can load
that code.  A CPython extension module made by numba.pycc holds the same
machine code and needs only numpy: a process that fills, strokes, dashes,
draws a hairline and saves takes about a quarter of a second, and the
"empty kernel cache" case is no case at all.  setup.py builds the module
when ``pip install .`` builds the wheel (bezraster.tools.warmup's
``build_compiled_module``).

What it holds, and when it is used
----------------------------------
The kernels that Python calls while ``bezraster.tools.warmup`` runs (the
fill, stroke, hairline, dash, mask and outline entry points), each for the
argument types it was called with: the calls between kernels are inside
their machine code.  A kernel not in it, or a call with other argument
types, goes to numba as before (kernels/_jit.py), and from then on numba
serves every kernel it is asked for.

The module is used only where its machine code is valid:

* for the kernel sources it was built from (``source_digest``: an
  edited kernel makes it stale, so a source checkout never uses one);
* on the CPU it was built for (it is compiled for the build machine's CPU,
  like numba's cache: on another, its instructions may not exist), and for
  the same Python;
* not under NUMBA_DISABLE_JIT or NUMBA_BOUNDSCHECK (the kernels then run as
  plain Python, or with bounds checks: CI's two extra runs), nor with
  BEZRASTER_AOT=0.

Each call checks its array arguments first: type, dtype, dimensions,
C-contiguity and, where the kernel writes, writability.  The compiled
wrapper takes the data pointer of whatever it is given (an int64 array
where uint8 was compiled is read as bytes, a list crashes), so this check
is what keeps a wrong call an error rather than a crash: a mismatch goes to
numba, whose dispatcher types the call and raises its TypeError.  Scalars
are converted as int() and float() convert them.

BEZRASTER_AOT may also name another folder to load the module from (the
tests build a small one), or be ``record``: no module is used and the
kernels Python calls are recorded, which is how ``build`` learns
what to compile.
"""

from __future__ import annotations

import hashlib
import json
import os
import platform
import sys
from pathlib import Path

#: Where setup.py puts the module: the kernels package.
FOLDER = Path(__file__).parent
#: The extension module's name and its description beside it.
MODULE = "_aot_kernels"
META = MODULE + ".json"


def cpu_fingerprint() -> str | None:
    """The machine, the CPU model and its feature flags (Linux), or None
    where they cannot be read: then no module is built or used."""
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return None
    first = text.split("\n\n", 1)[0]
    fields = {key.strip(): value for key, value in
              (line.split(":", 1) for line in first.splitlines() if ":" in line)}
    flags = fields.get("flags", fields.get("Features", "")).split()
    model = fields.get("model name", fields.get("CPU part", "")).strip()
    if not flags:
        return None
    return f"{platform.machine()}|{model}|{' '.join(sorted(flags))}"


def source_digest() -> str:
    """A digest of the kernel sources (the loaders, which change no kernel's
    machine code, left out; numba's options are in __init__.py, which
    counts): names numba's cache and checks the compiled module."""
    skip = {"_aot.py", "_dispatch.py", "_fastload.py", "_jit.py"}
    sources = sorted(p for p in FOLDER.glob("*.py") if p.name not in skip)
    return hashlib.sha1(b"".join(p.read_bytes() for p in sources)).hexdigest()[:16]


def _python_tag() -> str:
    return f"{sys.implementation.name}-{sys.version_info[0]}.{sys.version_info[1]}"


def _off(name: str) -> bool:
    return os.environ.get(name, "0").strip() not in ("", "0")


def usable():
    """The compiled module's kernels (Compiled), a Recorder under
    BEZRASTER_AOT=record, or None (numba serves every kernel)."""
    setting = os.environ.get("BEZRASTER_AOT", "")
    if setting == "0" or _off("NUMBA_DISABLE_JIT") or _off("NUMBA_BOUNDSCHECK"):
        return None
    if setting == "record":
        return Recorder()
    folder = Path(setting) if setting else FOLDER
    try:
        meta = json.loads((folder / META).read_text())
    except (OSError, ValueError):
        return None
    if (meta.get("digest") != source_digest() or meta.get("python") != _python_tag()
            or meta.get("cpu") != cpu_fingerprint()):
        return None
    path = folder / meta.get("file", "")
    return Compiled(path, meta["exports"]) if path.is_file() else None


class Recorder:
    """BEZRASTER_AOT=record: the kernels Python called (kernels/_dispatch.py
    notes them), by key ("module:name") -> numba's dispatcher."""

    def __init__(self):
        self.called = {}


class Compiled:
    """The compiled module, loaded on the first call that uses it."""

    def __init__(self, path: Path, exports: dict):
        self.path = path
        self.exports = exports
        self._module = None

    def module(self):
        if self._module is None:
            import importlib.util
            spec = importlib.util.spec_from_file_location(f"bezraster.kernels.{MODULE}", self.path)
            module = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(module)
            self._module = module
        return self._module

    def entry(self, key, dispatcher):
        """A checked caller of kernel ``key``'s compiled variants that hands
        any other call to ``dispatcher()`` (numba); None if the module lacks
        the kernel.  Generated code: a call's checks cost 0.1-0.2 us an
        array (a generic loop over the arguments cost 1 us a call)."""
        variants = self.exports.get(key)
        if not variants or len({n for _, n, _ in variants}) != 1:
            return None  # build() makes one arity per kernel
        import numpy as np
        module = self.module()
        namespace = {"ndarray": np.ndarray, "numba_kernel": dispatcher}
        params = ", ".join(f"a{i}" for i in range(variants[0][1]))
        lines = [f"def call({params}, **kw):", "    if not kw:"]
        for v, (name, _, arrays) in enumerate(variants):
            namespace[f"fn{v}"] = getattr(module, name)
            tests = []
            for i, dtype, ndim, contiguous, writable in arrays:
                namespace[f"d{v}_{i}"] = np.dtype(dtype)
                test = (f"type(a{i}) is ndarray and a{i}.ndim == {ndim} and "
                        f"(a{i}.dtype is d{v}_{i} or a{i}.dtype == d{v}_{i})")
                flags = [f"f{i}.c_contiguous"] * contiguous + [f"f{i}.writeable"] * writable
                if flags:
                    test += f" and (f{i} := a{i}.flags) is not None and " + " and ".join(flags)
                tests.append(f"({test})")
            lines += [f"        if {' and '.join(tests) or 'True'}:",
                      f"            return fn{v}({params})"]
        lines.append(f"    return numba_kernel()({params}, **kw)")
        exec("\n".join(lines), namespace)
        return namespace["call"]


def _array_spec(index, t):
    from numba.np.numpy_support import as_dtype
    return [index, as_dtype(t.dtype).str, t.ndim, t.layout == "C", t.mutable]


def _exportable(types, sig, restype) -> bool:
    plain = (types.Array, types.Integer, types.Float, types.Boolean)
    return all(isinstance(t, plain) and (not isinstance(t, types.Array) or t.layout in "CA")
               for t in sig) and not isinstance(restype, (types.Optional, types.Literal))


def _forwarder(dispatcher, nargs: int):
    """A function that calls ``dispatcher``: what is exported.  numba.pycc
    compiles an exported function in a typing context of its own, where some
    kernels do not type as they do under the JIT (numba-level inlining); a
    call to the dispatcher makes it link the JIT's own compile of the kernel,
    the machine code numba would run."""
    names = ", ".join(f"a{i}" for i in range(nargs))
    namespace = {"kernel": dispatcher}
    exec(f"def forward({names}):\n    return kernel({names})\n", namespace)
    return namespace["forward"]


def build(out_dir, workload, recorder, digest: str, cpu: str = "host") -> Path:
    """Run ``workload`` in a process started with BEZRASTER_AOT=record (its
    ``recorder``: kernels/_jit.py's _COMPILED), then compile every kernel it
    called from Python, for each argument type it was called with, into
    ``out_dir``, for sources of ``digest``.  Returns the module's path."""
    if not isinstance(recorder, Recorder):
        raise RuntimeError("build() needs a process started with BEZRASTER_AOT=record")
    fingerprint = cpu_fingerprint()
    if fingerprint is None:
        raise RuntimeError("this machine's CPU cannot be identified: no module is built")
    workload()
    import warnings
    from numba.core import types
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # numba.pycc's pending deprecation
        from numba.pycc import CC
    cc = CC(MODULE)
    cc.output_dir = str(out_dir)
    cc.target_cpu = cpu
    exports = {}
    for key, dispatcher in sorted(recorder.called.items()):
        for sig in dispatcher.signatures:
            restype = dispatcher.overloads[sig].signature.return_type
            if not _exportable(types, sig, restype):
                continue
            name = f"k{sum(map(len, exports.values()))}"
            cc.export(name, restype(*sig))(_forwarder(dispatcher, len(sig)))
            arrays = [_array_spec(i, t) for i, t in enumerate(sig) if isinstance(t, types.Array)]
            exports.setdefault(key, []).append([name, len(sig), arrays])
    cc.compile()
    built = [p for p in Path(out_dir).glob(MODULE + ".*") if p.suffix in (".so", ".pyd")]
    meta = {"digest": digest, "python": _python_tag(), "cpu": fingerprint,
            "file": built[0].name, "exports": exports}
    (Path(out_dir) / META).write_text(json.dumps(meta, indent=1))
    return built[0]
