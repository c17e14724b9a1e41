"""Build hook: a wheel carries its compiled kernels.

``pip install .`` builds a wheel first.  This hook then compiles the numba
kernels into it (``bezraster/kernels/_prebuilt``, by ``bezraster.tools.warmup``:
about a minute of CPU, where an install is expected to take a while), so
that the first render after installing loads them instead of compiling.
At run time kernels/_jit.py starts an empty kernel cache from them; numba
uses an entry only for its own version and this CPU, so a wheel taken to
another machine just compiles on first use, as without the hook.

It then compiles the kernels Python calls into an extension module
(``bezraster/kernels/_aot_kernels``, by ``bezraster.kernels._aot``: numba.pycc
and the machine's C compiler), which a process imports without numba: a
render then starts in a quarter of a second.  It is used only on this CPU,
for these sources; elsewhere numba serves the kernels as before.

Skipped for editable installs and when BEZRASTER_PREBUILT=0 (a wheel meant
for other machines).  A failure here never fails the build.  The project's
metadata is in pyproject.toml.
"""

import os
import shutil
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildPyWithKernels(build_py):
    def run(self):
        super().run()
        if getattr(self, "editable_mode", False) or os.environ.get("BEZRASTER_PREBUILT") == "0":
            return
        lib = os.path.abspath(self.build_lib)
        prebuilt = os.path.join(lib, "bezraster", "kernels", "_prebuilt")
        env = {key: value for key, value in os.environ.items() if key != "NUMBA_DISABLE_JIT"}
        # pip's isolated build environment is on PYTHONPATH: keep it.  The
        # children run in the build folder: `python -c` puts its working
        # folder first on sys.path, and in the source tree that would import
        # (and write the compiled module into) the sources, not the build.
        path = os.pathsep.join(filter(None, (lib, os.environ.get("PYTHONPATH"))))
        env.update(PYTHONPATH=path, NUMBA_CACHE_DIR=prebuilt, PYTHONDONTWRITEBYTECODE="1")
        if not _warmup_call("warm_up()", env, lib):
            shutil.rmtree(prebuilt, ignore_errors=True)
            self.warn("compiling bezraster's kernels failed; they will compile on first use")
            return
        # The compiled module (kernels/_aot.py): the same kernels, importable
        # without numba.  The warm-up's calls load from the cache just made.
        if not _warmup_call("build_compiled_module()", env | {"BEZRASTER_AOT": "record"}, lib):
            kernels = os.path.join(lib, "bezraster", "kernels")
            for name in os.listdir(kernels):
                if name.startswith("_aot_kernels."):
                    os.remove(os.path.join(kernels, name))
            self.warn("compiling bezraster's kernel module failed; numba loads them instead")


def _warmup_call(call: str, env: dict, cwd: str) -> bool:
    """Run ``bezraster.tools.warmup.<call>`` in a child; did it succeed?"""
    code = f"import bezraster.tools.warmup as w; w.{call}"
    try:
        return subprocess.run([sys.executable, "-c", code], env=env, cwd=cwd,
                              timeout=3600).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False

setup(cmdclass={"build_py": BuildPyWithKernels})
