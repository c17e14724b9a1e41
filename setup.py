"""Build hook: a wheel carries its compiled kernels.

``pip install .`` builds a wheel first.  This hook then compiles the numba
kernels into it (``bezraster/kernels/_prebuilt``, by ``bezraster.tools.warmup``:
about a minute of CPU, where an install is expected to take a while), so
that the first render after installing loads them instead of compiling.
At run time kernels/_jit.py starts an empty kernel cache from them; numba
uses an entry only for its own version and this CPU, so a wheel taken to
another machine just compiles on first use, as without the hook.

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
        # pip's isolated build environment is on PYTHONPATH: keep it.
        path = os.pathsep.join(filter(None, (lib, os.environ.get("PYTHONPATH"))))
        env.update(PYTHONPATH=path, NUMBA_CACHE_DIR=prebuilt, PYTHONDONTWRITEBYTECODE="1")
        try:
            done = subprocess.run([sys.executable, "-c", "import bezraster.tools.warmup as w; w.warm_up()"],
                                  env=env, timeout=3600).returncode == 0
        except (OSError, subprocess.SubprocessError):
            done = False
        if not done:
            shutil.rmtree(prebuilt, ignore_errors=True)
            self.warn("compiling bezraster's kernels failed; they will compile on first use")


setup(cmdclass={"build_py": BuildPyWithKernels})
