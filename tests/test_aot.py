"""The compiled kernel module (kernels/_aot.py): built from what Python
calls, used without numba, and never used where its machine code or its
argument types would be wrong.

A small kernel module of its own is compiled here (the package's own module
is built by ``pip install .``; .ci/run checks that install renders without
numba)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import numba.core.config
import pytest

from bezraster.kernels import _aot
from test_first_use import TINY_KERNELS

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
pytestmark = pytest.mark.skipif(
    numba.core.config.DISABLE_JIT or _aot.cpu_fingerprint() is None,
    reason="nothing compiles under NUMBA_DISABLE_JIT=1, or the CPU cannot be identified")

#: test_first_use's tiny kernels (a caller, a callee, an allocation, an
#: exception raised in compiled code) and one that writes into an array.
TINY = TINY_KERNELS + '''
@kernel
def paint(pixels, value):
    for i in range(pixels.shape[0]):
        pixels[i] = value
    return pixels.shape[0]
'''

BUILD = '''
import sys
import numpy as np
import tiny
from bezraster.kernels import _aot, _jit
def work():
    tiny.twice(1.5)
    tiny.ramp(3)
    tiny.paint(np.zeros(4, np.uint8), 7)
    tiny.positive(2.0)
print(_aot.build(sys.argv[1], work, _jit._COMPILED, _aot.source_digest()))
'''

USE = '''
import json, sys
import numpy as np
import tiny
out = {"twice": tiny.twice(1.5), "ramp": tiny.ramp(3).tolist()}
pixels = np.zeros(4, np.uint8)
out["painted"] = [tiny.paint(pixels, 7), pixels.tolist()]
try:
    tiny.positive(-1.0)
except ValueError as exc:
    out["raised"] = str(exc)
out["numba_before_mismatch"] = "numba" in sys.modules
wide = np.zeros(3, np.int64)  # compiled for uint8: numba must take this call
out["wide"] = [tiny.paint(wide, 300), wide.tolist()]
frozen = np.zeros(2, np.uint8)
frozen.setflags(write=False)  # the kernel writes: never handed to the module
try:
    tiny.paint(frozen, 1)
except Exception as exc:
    out["frozen"] = type(exc).__name__
out["frozen_after"] = frozen.tolist()
out["numba_after_mismatch"] = "numba" in sys.modules
print(json.dumps(out))
'''


def _run(code, tmp_path, **env):
    full = {**os.environ, "PYTHONPATH": os.pathsep.join((ROOT, str(tmp_path))),
            "NUMBA_CACHE_DIR": str(tmp_path / "cache"), **env}
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code), str(tmp_path / "aot")],
                          env=full, capture_output=True, text=True, timeout=900, cwd=tmp_path)
    assert proc.returncode == 0, proc.stderr[-3000:]
    return proc.stdout.strip().splitlines()[-1]


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    tmp_path = tmp_path_factory.mktemp("aot")
    (tmp_path / "tiny.py").write_text(TINY)
    (tmp_path / "aot").mkdir()
    _run(BUILD, tmp_path, BEZRASTER_AOT="record")
    return tmp_path


def test_the_module_serves_calls_without_numba(built):
    meta = json.loads((built / "aot" / _aot.META).read_text())
    assert sorted(meta["exports"]) == ["tiny:paint", "tiny:positive", "tiny:ramp", "tiny:twice"]
    out = json.loads(_run(USE, built, BEZRASTER_AOT=str(built / "aot")))
    assert out["twice"] == 3.0 and out["ramp"] == [0.0, 2.0, 4.0]
    assert out["painted"] == [4, [7, 7, 7, 7]]
    assert out["raised"] == "must be positive"
    assert out["numba_before_mismatch"] is False


def test_other_argument_types_go_to_numba(built):
    out = json.loads(_run(USE, built, BEZRASTER_AOT=str(built / "aot")))
    assert out["wide"] == [3, [300, 300, 300]]  # not 300 cast to a byte in 8 bytes
    assert out["frozen"] and out["frozen_after"] == [0, 0]
    assert out["numba_after_mismatch"] is True


@pytest.mark.parametrize("field, value", [("digest", "0" * 16), ("cpu", "another-cpu"),
                                          ("python", "cpython-2.7")])
def test_a_module_for_other_sources_or_machines_is_not_used(built, tmp_path, field, value):
    stale = tmp_path / "stale"
    stale.mkdir()
    meta = json.loads((built / "aot" / _aot.META).read_text())
    os.link(built / "aot" / meta["file"], stale / meta["file"])
    meta[field] = value
    (stale / _aot.META).write_text(json.dumps(meta))
    probe = "import sys, json, tiny; tiny.twice(1.0); print(json.dumps('numba' in sys.modules))"
    (tmp_path / "tiny.py").write_text(TINY)
    assert json.loads(_run(probe, tmp_path, BEZRASTER_AOT=str(stale))) is True
    good = built / "aot"
    assert json.loads(_run(probe, tmp_path, BEZRASTER_AOT=str(good))) is False


def test_no_module_under_numba_checks(built, tmp_path):
    (tmp_path / "tiny.py").write_text(TINY)
    probe = "import sys, json, tiny; tiny.twice(1.0); print(json.dumps('numba' in sys.modules))"
    for flag in ("NUMBA_BOUNDSCHECK", "NUMBA_DISABLE_JIT"):
        env = {"BEZRASTER_AOT": str(built / "aot"), flag: "1"}
        assert json.loads(_run(probe, tmp_path, **env)) is True
