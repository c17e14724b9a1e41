"""First use: what ``import bezraster`` and the CLI load, the compile notice,
``bezraster warm-up``, one specialisation per argument type, ``bench --cold``.

Start-up figures are benchmarks (``bezraster bench --cold``), not timed
tests; these tests check the mechanisms behind them.
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import textwrap

import numba.core.config
import pytest
from click.testing import CliRunner

import bezraster as br
from bezraster.tools import bench, warmup
from bezraster.tools.cli import main
from bezraster.kernels import _jit

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
JIT = not numba.core.config.DISABLE_JIT
needs_jit = pytest.mark.skipif(not JIT, reason="nothing compiles under NUMBA_DISABLE_JIT=1")

#: Modules a plain ``import bezraster`` must not load (numba alone is ~0.3 s).
HEAVY = ("numba", "bezraster.canvas", "bezraster.kernels", "bezraster.figures",
         "bezraster.svg", "bezraster.scene", "bezraster.compare", "bezraster.tools.bench",
         "jsonschema", "PIL", "fontTools", "skia")


def _python(code: str, env: dict | None = None, check: bool = True, root: str = ROOT):
    """Run ``code`` in a fresh interpreter, importing bezraster from ``root``."""
    full_env = {**os.environ, "PYTHONPATH": str(root), **(env or {})}
    full_env = {k: v for k, v in full_env.items() if v is not None}  # None: unset
    proc = subprocess.run([sys.executable, "-c", textwrap.dedent(code)], cwd=root,
                          env=full_env, capture_output=True, text=True, timeout=900)
    if check:
        assert proc.returncode == 0, proc.stderr[-3000:]
    return proc


def _loaded_after(code: str) -> set[str]:
    probe = "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"
    out = _python(textwrap.dedent(code) + probe).stdout
    loaded = set(json.loads(out.strip().splitlines()[-1]))
    return {m for m in HEAVY if any(x == m or x.startswith(m + ".") for x in loaded)}


def test_import_loads_nothing_heavy():
    assert _loaded_after("import bezraster") == set()


def test_cli_help_and_schema_load_nothing_heavy():
    code = """
        import sys
        from bezraster.tools.cli import main
        for argv in (["--help"], ["schema"]):
            try:
                main(argv, prog_name="bezraster")
            except SystemExit as exc:
                assert not exc.code, exc.code
    """
    assert _loaded_after(code) == set()


def test_cli_lists_the_lazy_commands_with_their_help():
    out = _python("from bezraster.tools.cli import main; main(['--help'], prog_name='bezraster')",
                  check=False).stdout
    for name, words in (("figure", "explanatory figure"), ("compare", "with bezraster"),
                        ("warm-up", "Compile the numba kernels"), ("render", "Render JSON")):
        line = next((ln for ln in out.splitlines() if ln.strip().startswith(name + " ")), "")
        assert words in line, out


def test_figure_command_still_runs(tmp_path):
    from click.testing import CliRunner

    from bezraster.tools.cli import main
    target = tmp_path / "circle.png"
    result = CliRunner().invoke(main, ["figure", "circle", "-o", str(target)])
    assert result.exit_code == 0, result.output
    assert target.stat().st_size > 0


def test_lazy_names_resolve_and_are_listed():
    for name in br.__all__:
        assert getattr(br, name) is not None
        assert name in dir(br)
    assert br.Canvas is __import__("bezraster.canvas", fromlist=["Canvas"]).Canvas
    assert br.shapes.__name__ == "bezraster.shapes"  # submodules stay attributes
    with pytest.raises(AttributeError, match="no attribute 'nope'"):
        br.nope  # noqa: B018


# ---------------------------------------------------------------- compiling

COUNTER = """
def add(n, k):
    return n + k

def count(m):
    n = 0
    for _ in range(m):
        n = add(n, 1)  # n is the constant 0 on the first pass; 1 is a constant
    return n
"""


def _fresh_kernels(dispatcher):
    """add and count compiled by a new ``dispatcher`` (class) each, no disk cache."""
    namespace = {}
    exec(COUNTER, namespace)
    for name in ("add", "count"):
        namespace[name] = dispatcher(py_func=namespace[name], locals={},
                                     targetoptions={"nopython": True})
    return namespace["add"], namespace["count"]


@needs_jit
def test_constant_arguments_compile_no_extra_specialisation():
    add, count = _fresh_kernels(_jit._Kernel)
    assert count(5) == 5
    # numba's own dispatcher (registry.CPUDispatcher) makes two here:
    # (Literal[int](0), Literal[int](1)) and (int64, Literal[int](1)).
    assert [str(sig) for sig in add.signatures] == ["(int64, int64)"]


NOTICE_PROBE = """
    import json, sys
    import numpy as np
    from bezraster.kernels import _dispatch, _jit
    _dispatch.NOTICE_AFTER = float(sys.argv[1]) if len(sys.argv) > 1 else {after}
    from bezraster.kernels.fill import first_bad_point
    from bezraster.kernels.scan import cell_extent
    first_bad_point(np.zeros((3, 2)), 1.0)
    cell_extent(np.zeros((2, 4)))
    print(json.dumps({{"compiles": _jit.notice.compiles}}))
"""


@needs_jit
def test_compile_notice_shows_once_and_only_while_compiling(tmp_path):
    env = {"NUMBA_CACHE_DIR": str(tmp_path)}
    first = _python(NOTICE_PROBE.format(after=0.0), env)
    assert first.stderr.count(_jit.NOTICE) == 1, first.stderr  # two kernels, one notice
    assert json.loads(first.stdout)["compiles"] >= 2
    again = _python(NOTICE_PROBE.format(after=0.0), env)  # now cached: nothing to say
    assert _jit.NOTICE not in again.stderr
    assert json.loads(again.stdout)["compiles"] == 0


@needs_jit
def test_a_short_compile_shows_no_notice(tmp_path):
    quick = _python(NOTICE_PROBE.format(after=1e9), {"NUMBA_CACHE_DIR": str(tmp_path)})
    assert json.loads(quick.stdout)["compiles"] >= 2
    assert _jit.NOTICE not in quick.stderr


@needs_jit
def test_kernels_compiled_at_build_time_are_used_elsewhere(tmp_path):
    # setup.py compiles into the built package's kernels/_prebuilt; installed
    # somewhere else (numba names its cache after the source folder), an
    # empty cache starts from those kernels and nothing compiles.
    def copy_package(into):
        shutil.copytree(os.path.join(ROOT, "bezraster"), into / "bezraster",
                        ignore=shutil.ignore_patterns("__pycache__", "_prebuilt"))
    build, site = tmp_path / "build", tmp_path / "site"
    copy_package(build)
    prebuilt = build / "bezraster" / "kernels" / "_prebuilt"
    built = _python(NOTICE_PROBE.format(after=1e9), {"NUMBA_CACHE_DIR": str(prebuilt)},
                    root=build)
    assert json.loads(built.stdout)["compiles"] >= 2
    copy_package(site)
    shutil.copytree(prebuilt, site / "bezraster" / "kernels" / "_prebuilt")
    installed = _python(NOTICE_PROBE.format(after=1e9), {"NUMBA_CACHE_DIR": None}, root=site)
    assert json.loads(installed.stdout)["compiles"] == 0, installed.stderr
    assert list((site / "bezraster" / "kernels" / "__pycache__").glob("bezraster-kernels-*"))
    # Sources that differ from the build's: the copy is not taken, kernels compile.
    fill = site / "bezraster" / "kernels" / "fill.py"
    fill.write_text(fill.read_text() + "\n# edited\n")
    shutil.rmtree(site / "bezraster" / "kernels" / "__pycache__")
    edited = _python(NOTICE_PROBE.format(after=1e9), {"NUMBA_CACHE_DIR": None}, root=site)
    assert json.loads(edited.stdout)["compiles"] >= 2


# Everything the public API draws with, in the types real calls pass.
AFTER_WARM_UP = """
    import json
    import numpy as np
    import bezraster as br
    from bezraster.kernels import _jit
    from bezraster.flatten import flatten_path
    wave = br.Path.from_svg("M 5 30 C 20 0 40 60 60 30 Q 70 10 75 30")
    c = br.Canvas(80, 60, background="white")
    for rule in ("nonzero", "evenodd"):
        for aa in (True, False):
            c.fill(br.Path.circle(40, 30, 20), "#336699aa", fill_rule=rule, antialias=aa)
    c.fill(wave, (1, 0, 0, 0.5), transform=(1, 0, 0.2, 1, 0, 0), tolerance=0.05)
    c.fill_many([br.Path.circle(20, 20, 9), wave], ["red", (0, 0, 1, 0.5)],
                fill_rule=["nonzero", "evenodd"], antialias=False)
    for join, cap in (("miter", "butt"), ("round", "round"), ("bevel", "square")):
        c.stroke(wave, "black", width=3, join=join, cap=cap, antialias=join != "bevel")
    c.stroke(wave, "navy", width=2, dash=[4, 2, 1], dash_offset=-1)
    c.stroke(wave, "red", width=0)
    c.stroke(wave, "red", width=0.5, dash=[3, 3])
    c.stroke(br.Path.circle(0, 0, 5), "green", width=1, transform=(3, 0, 0, 1.5, 40, 30))
    br.coverage_mask(wave, 80, 60, fill_rule="evenodd")
    wave.stroked(4, join="round")
    flatten_path(np.asarray(wave.verbs), np.asarray(wave.points), 0.01, (0, 0, 80, 60))
    br.Bezier([(0, 0), (1, 2), (3, 3), (4, 0), (5, 1)]).flatten()
    br.render({"width": 32, "height": 32, "shapes": [
        {"path": "M 4 4 L 28 4 L 16 28 Z", "fill": "red", "stroke": "blue",
         "stroke_width": 2, "dash": [3, 1]}]})
    br.render_svg('<svg xmlns="http://www.w3.org/2000/svg" width="20" height="20">'
                  '<circle cx="10" cy="10" r="6" fill="none" stroke="black"/></svg>')
    print(json.dumps({"compiles": _jit.notice.compiles}))
"""


@needs_jit
def test_warm_up_compiles_what_the_api_uses():
    # The shared cache of this checkout: warm-up fills whatever is missing
    # (and other tests then find it); afterwards nothing compiles, whatever
    # the API is asked to draw.
    warm = subprocess.run([sys.executable, "-m", "bezraster", "warm-up"], cwd=ROOT,
                          env={**os.environ, "PYTHONPATH": ROOT}, capture_output=True,
                          text=True, timeout=1800)
    assert warm.returncode == 0, warm.stderr
    lines = warm.stderr.splitlines()
    assert lines[0].startswith("bezraster warm-up: kernels are cached in ")
    steps = len(warmup.STEPS)
    assert [ln.split("]")[0].strip() for ln in lines[1:-1]] == [
        f"[{i}/{steps}" for i in range(1, steps + 1)]
    assert lines[-1].startswith("bezraster warm-up: done in ")
    assert _jit.NOTICE not in warm.stderr  # it says what it does itself
    again = _python("from bezraster.tools.warmup import warm_up; "
                    "assert all(s.compiled == 0 for s in warm_up(None))")
    assert again.stderr == ""
    after = _python(AFTER_WARM_UP)
    assert json.loads(after.stdout.strip().splitlines()[-1])["compiles"] == 0, after.stderr


# ---------------------------------------------------------------- bench --cold

def test_run_cold_compiles_in_fresh_caches_then_reuses_one(monkeypatch):
    calls = []

    def fake_child(code, cache_dir, output=None):
        calls.append((code, cache_dir))
        return {"wall_s": 1.0, "import_s": 0.1, "render_s": 0.5, "cpu_s": 0.9, "peak_mb": 99.0}

    monkeypatch.setattr(bench, "_child", fake_child)
    rows = bench.run_cold(repeats=2, out=None, compile_repeats=2)
    assert [(r["job"], r["cache"], r["runs"]) for r in rows][:4] == [
        ("example", "empty", 2), ("example", "warm", 2),
        ("strokes", "empty", 2), ("strokes", "warm", 2)]
    for job, (_, code) in bench.COLD_JOBS.items():
        dirs = [d for c, d in calls if c == code]
        empty, warm = dirs[:2], dirs[2:]
        assert len(set(empty)) == 2 and warm == [empty[0]] * 2
    assert all(r["peak_mb"] == 99.0 for r in rows)


def test_cold_and_no_cold_exclude_each_other():
    result = CliRunner().invoke(main, ["bench", "--cold", "--no-cold"])
    assert result.exit_code == 2 and "exclude each other" in result.output


@pytest.mark.slow
def test_cold_jobs_run_and_report(tmp_path):
    # The checkout's own cache (warm after the other tests): the children run
    # the real jobs and report every figure.
    for _, code in bench.COLD_JOBS.values():
        png = tmp_path / "out.png"
        row = bench._child(code, None, str(png))
        assert row["wall_s"] > row["import_s"] > 0 and row["render_s"] > 0
        assert row["cpu_s"] > 0 and 20 < row["peak_mb"] < 10_000
        assert png.read_bytes().startswith(b"\x89PNG")
        png.unlink()
    # Without an output the child writes into a temporary folder: never onto
    # os.devnull, which an atomic write (a file renamed over it) would replace.
    bench._child(bench.COLD_BEZRASTER, None)
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)


@needs_jit
def test_loading_kernels_does_not_import_scipy_linalg():
    """numba's array-math module imports scipy.linalg to look for BLAS when
    the first cached kernel loads (0.33 s of a 0.6 s warm start); bezraster
    hides it for that import only, and numba's own linear algebra still
    finds BLAS afterwards."""
    pytest.importorskip("scipy.linalg")
    out = _python("""
        import sys
        import bezraster as br
        br.Canvas(8, 8).fill(br.Path.circle(4, 4, 2), "red")
        print("scipy.linalg" in sys.modules)
        import numba, numpy as np, scipy.linalg
        dot = numba.njit(lambda a, b: np.dot(a, b))
        print(dot(np.eye(2), np.full((2, 2), 3.0))[0, 0])
    """).stdout
    assert out.split()[-2:] == ["False", "3.0"]


def _build_modules() -> set[str]:
    """Top-level modules of pyproject's build requirements and of what they
    require in turn (as pip installs them into the build environment)."""
    import re
    import tomllib
    from importlib import metadata
    with open(os.path.join(ROOT, "pyproject.toml"), "rb") as fh:
        todo = list(tomllib.load(fh)["build-system"]["requires"])
    seen: set[str] = set()
    while todo:
        name = re.split(r"[<>=!~ ;\[]", todo.pop())[0].strip().lower().replace("_", "-")
        if name in seen:
            continue
        seen.add(name)
        try:
            todo += [r for r in metadata.requires(name) or [] if "extra ==" not in r]
        except metadata.PackageNotFoundError:
            pass
    return {module for module, dists in metadata.packages_distributions().items()
            if any(d.lower().replace("_", "-") in seen for d in dists)}


@needs_jit
def test_the_build_time_warm_up_needs_only_the_build_requirements():
    """setup.py runs bezraster.tools.warmup in pip's build environment, which has
    only pyproject's build requirements; a module it imports from elsewhere
    made the build hook fail silently (tinycss2, once: the wheel carried no
    kernels and the first render compiled for 37 s)."""
    allowed = sorted(_build_modules())
    out = _python(f"""
        import sys
        allowed = {allowed!r}

        class Refuse:
            def find_spec(self, name, path=None, target=None):
                top = name.split(".")[0]
                if (top in sys.stdlib_module_names or top in ("bezraster", "_distutils_hack")
                        or top in allowed or top.startswith("_")):
                    return None
                raise ImportError(f"{{name}} is not a build requirement")
        sys.meta_path.insert(0, Refuse())
        import bezraster.tools.warmup as w
        w.warm_up(out=None)
        print("ok")
    """).stdout
    assert out.split()[-1] == "ok"


# Kernels of a module of its own, for the warm-load tests: a caller, a callee,
# an allocation (numba's runtime) and an exception raised in compiled code.
TINY_KERNELS = '''
import numpy as np
from bezraster.kernels._jit import kernel

@kernel
def twice(x):
    return 2.0 * x

@kernel
def calls_twice(x):
    return twice(x) + 1.0

@kernel
def ramp(n):
    out = np.empty(n)
    for i in range(n):
        out[i] = twice(float(i))
    return out

@kernel
def positive(x):
    if x < 0:
        raise ValueError("must be positive")
    return x
'''

#: The same kernels used again in a new process, then a kernel compiled
#: there that calls one of them: numba links the loaded kernel's code.
TINY_WARM = '''
import json, sys
import numba
import tiny
from bezraster.kernels import _jit
out = {"twice": tiny.twice(1.5), "calls": tiny.calls_twice(1.0),
       "ramp": tiny.ramp(3).tolist()}
try:
    tiny.positive(-1.0)
except ValueError as exc:
    out["raised"] = str(exc)
out["hits"] = sum(tiny.twice.stats.cache_hits.values())
out["set_up"] = "numba.cpython.listobj" in sys.modules  # imported by numba's context set-up
out["array_modules"] = "numba.np.arrayobj" in sys.modules  # named by ramp's environments
out["compiles_before"] = _jit.notice.compiles
out["linked"] = _jit.kernel(lambda x: tiny.twice(x) * 10.0)(2.0)
out["compiles_after"] = _jit.notice.compiles
print(json.dumps(out))
'''


@needs_jit
def test_warm_loads_skip_numba_set_up_and_still_link(tmp_path):
    """A process that only loads cached kernels does not set numba's
    compiler up (0.2-0.3 s) nor parse the kernels' bitcode (needed only to
    link them into a new kernel, which still works: kernels/_fastload.py)."""
    from bezraster.kernels import _fastload
    if not _fastload.AVAILABLE:
        pytest.skip("numba's internals differ: its own cache load is used")
    (tmp_path / "tiny.py").write_text(TINY_KERNELS)
    env = {"NUMBA_CACHE_DIR": str(tmp_path / "cache"),
           "PYTHONPATH": os.pathsep.join((ROOT, str(tmp_path)))}
    cold = json.loads(_python(TINY_WARM, env).stdout.strip().splitlines()[-1])
    warm = json.loads(_python(TINY_WARM, env).stdout.strip().splitlines()[-1])
    for run in (cold, warm):
        assert (run["twice"], run["calls"], run["ramp"]) == (3.0, 3.0, [0.0, 2.0, 4.0])
        assert run["raised"] == "must be positive"
        assert run["linked"] == 40.0
    assert cold["hits"] == 0 and cold["compiles_before"] >= 4
    assert warm["hits"] == 1 and warm["compiles_before"] == 0, warm
    assert not warm["set_up"] and not warm["array_modules"]
    assert warm["compiles_after"] == 1  # the new kernel, linked with the loaded one


def test_a_malformed_scene_is_refused_without_numba(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text('{"width": 10, "height": 10, "shapes": [{"path": "M0 0 L5 5", "fill": 3}]}')
    code = f"""
        import json, sys
        from bezraster.tools.cli import main
        try:
            main(["render", {str(bad)!r}, "-o", {str(tmp_path / "bad.png")!r}],
                 prog_name="bezraster")
        except SystemExit as exc:
            print(json.dumps({{"status": exc.code, "numba": "numba" in sys.modules}}))
    """
    proc = _python(code)
    assert json.loads(proc.stdout.strip().splitlines()[-1]) == {"status": 2, "numba": False}
    assert "shapes[0].fill: 3 is not a color" in proc.stderr
    assert _loaded_after("import bezraster.scene") == {"bezraster.scene"}
