"""Loading cached kernels without numba's compile-time set-up (kernels/_jit.py uses it).

A process with a warm cache compiles nothing, yet numba's own cache load
does two things only a compile needs, measured at 0.4-0.6 s of a 1.0-1.5 s
warm start (fill, stroke, dash, hairline, save; docs/first-use.md):

- ``target_context.refresh()`` before the first load: it imports numba's
  lowering and typing modules (lists, sets, unicode, random, typed
  containers, jitclass...) and installs their registries, 0.15-0.3 s.
  Loaded machine code uses none of them; when a kernel does compile,
  numba's compiler refreshes the context itself.
- For each loaded kernel it parses the LLVM bitcode stored beside the
  machine code and records every symbol in it (0.2-0.3 s for the two entry
  kernels, each a linked copy of the whole pipeline).  That bitcode is only
  needed to link the kernel into another one being compiled, so it is
  parsed then (``_get_module_for_linking``), not before.
- Unpickling an entry rebuilds the environment of every function it links
  in, and numba rebuilds one by importing the module that function came
  from, for that module's globals: ``np.empty`` and ``.max()`` bring
  numba's array modules (``arrayobj`` with ``unicode``, ``arraymath``:
  0.1-0.3 s).  Only object-mode code reads an environment's globals
  (numba's pylowering); nopython code reads its constants, which the entry
  carries.  So a module not imported yet gets an environment of its name
  alone (``_environment_of_name``), and an entry that holds object-mode
  code is loaded again the numba way.

What the loaded code does need is done as numba does it: the runtime's
reference-counting functions (``rtsys.initialize``, which the machine code
links against), the object code handed to the execution engine, and the
entry point and its Python wrapper recorded as defined symbols (numba looks
them up there).  Anything else (object mode, lifted loops, entries with
re-run initialisers, or a numba whose internals differ: ``AVAILABLE``) goes
through numba's own load, unchanged.
"""

from __future__ import annotations

import sys

from contextlib import contextmanager

import llvmlite.binding as ll
import numba.core.caching
import numba.core.codegen
import numba.core.compiler
import numba.core.environment
from numba.core.runtime import rtsys


def import_array_math() -> None:
    """Import numba.np.arraymath with scipy.linalg hidden, where scipy is
    installed but not yet imported; called before numba's own cache load
    and before a compile.

    numba imports its array-math module when it sets up (``refresh``, on a
    compile or its own cache load) and when a cached kernel's environment
    names the module (unpickling it imports the module).  That module checks
    for BLAS by importing scipy.linalg: 0.33 s with scipy installed (measured), for BLAS that no
    kernel here uses.  With scipy.linalg hidden the check finds none, and the
    only effect is that np.correlate and np.convolve in numba code use their
    plain-loop inner product; np.dot and the linear algebra look for BLAS
    again when they are compiled, and find it, since scipy.linalg is
    importable as usual as soon as this returns.
    """
    if "numba.np.arraymath" in sys.modules or "scipy.linalg" in sys.modules:
        return
    sys.modules["scipy.linalg"] = None  # an import of it raises ImportError
    try:
        import numba.np.arraymath  # noqa: F401
    finally:
        del sys.modules["scipy.linalg"]


def _has_internals() -> bool:
    lib = numba.core.codegen.CPUCodeLibrary
    return (all(hasattr(lib, name) for name in (
        "enable_object_caching", "_set_compiled_object", "_finalize_final_module",
        "_get_module_for_linking"))
        and hasattr(numba.core.codegen.JitEngine, "_load_defined_symbols")
        and hasattr(numba.core.caching.Cache, "_index_key")
        and hasattr(numba.core.environment, "_rebuild_env")
        and hasattr(numba.core.environment.Environment, "_memo"))


#: The numba releases this loader was checked against (its tests in
#: tests/test_first_use.py).  The internals it relies on are private, so a
#: release outside these gets numba's own load, which is slower but right.
TESTED_NUMBA = ((0, 68),)


def _tested_release() -> bool:
    import numba
    try:
        major, minor = (int(part) for part in numba.__version__.split(".")[:2])
    except ValueError:  # a development build
        return False
    return (major, minor) in TESTED_NUMBA


#: False where numba's internals are not the ones this module was written
#: against (numba 0.68): numba's own cache load is used then.
AVAILABLE = _tested_release() and _has_internals()


class _LinkLater:
    """Mixed into numba's code library class: the bitcode for linking is
    parsed when something links against the library, not when it loads."""

    _link_bitcode = None

    def _get_module_for_linking(self):
        bitcode, self._link_bitcode = self._link_bitcode, None
        if bitcode is not None:
            self._shared_module = ll.parse_bitcode(bitcode)
            self._codegen._engine._load_defined_symbols(self._shared_module)
        return super()._get_module_for_linking()


_classes: dict[type, type] = {}


def _library(codegen, state, fndesc):
    """numba's CPUCodeLibrary._unserialize for object code, minus the bitcode parse."""
    name, kind, data = state
    if kind != "object":
        return codegen.unserialize_library(state)
    base = codegen._library_class
    cls = _classes.get(base)
    if cls is None:
        cls = _classes[base] = type("LinkLater" + base.__name__, (_LinkLater, base), {})
    object_code, link_bitcode = data
    library = cls(codegen, name)
    library.enable_object_caching()
    library._set_compiled_object(object_code)
    library._link_bitcode = link_bitcode
    defined = codegen._engine._defined_symbols
    defined.add(fndesc.llvm_func_name)
    defined.add(fndesc.llvm_cpython_wrapper_name)
    library._finalize_final_module()  # hands the object code to the engine
    return library


@contextmanager
def _environments_by_name(made: list):
    """While unpickling an entry, environments of modules not imported yet
    are made from the module's name alone (see the module docstring); their
    names are appended to ``made``."""
    environment = numba.core.environment
    rebuild = environment._rebuild_env

    def of_name(modname, consts, env_name):
        env = environment.lookup_environment(env_name)
        if env is not None or modname in sys.modules:
            return rebuild(modname, consts, env_name)
        env = environment.Environment({"__name__": modname})
        env.consts[:] = consts
        env.env_name = env_name
        environment.Environment._memo[env_name] = env
        made.append(env_name)
        return env

    environment._rebuild_env = of_name  # pickle finds it by module and name
    try:
        yield
    finally:
        environment._rebuild_env = rebuild


def _forget(env_names) -> None:
    for name in env_names:
        numba.core.environment.Environment._memo.pop(name, None)


class FastLoadCache(numba.core.caching.FunctionCache):
    """numba's FunctionCache, loading entries as described above."""

    def load_overload(self, sig, target_context):
        if not self._enabled:
            return None
        rtsys.initialize(target_context)  # once per process; loaded code calls NRT_incref
        key = self._index_key(sig, target_context.codegen())
        made: list[str] = []
        with _environments_by_name(made):
            data = self._cache_file.load(key)
        if data is None:
            import_array_math()
            return None  # numba compiles (and refreshes its context for that)
        if len(data) != 9 or data[4] or data[5] or data[7]:
            # another numba's payload, or object mode, lifted loops or
            # re-run initialisers: loaded again with real environments
            del data
            _forget(made)
            import_array_math()  # an environment may name it: unpickling imports it
            data = self._cache_file.load(key)
            return None if data is None else self._rebuild_as_numba_does(target_context, data)
        (libdata, fndesc, env, signature, objectmode, lifted, typeann,
         reload_init, referenced_envs) = data
        library = _library(target_context.codegen(), libdata, fndesc)
        cres = numba.core.compiler.CompileResult(
            target_context=target_context, typing_context=target_context.typing_context,
            library=library, environment=env,
            entry_point=target_context.get_executable(library, fndesc, env),
            fndesc=fndesc, type_annotation=typeann, signature=signature,
            objectmode=objectmode, lifted=lifted, typing_error=None, call_helper=None,
            metadata=None, reload_init=reload_init, referenced_envs=referenced_envs)
        for referenced in referenced_envs:
            library.codegen.set_env(referenced.env_name, referenced)
        return cres

    def _rebuild_as_numba_does(self, target_context, data):
        import_array_math()
        target_context.refresh()
        return self._impl.rebuild(target_context, data)
