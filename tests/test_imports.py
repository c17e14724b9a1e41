"""The import graph of the package: a DAG, each module importable alone, a cheap root.

The graph is read from the source (ast), not from a run: every ``import`` and
``from ... import`` of a bezraster module, at module level (``if`` and
``try`` blocks included, ``if TYPE_CHECKING:`` blocks left out) and, for the
second check, inside functions too.  A cycle held apart by a function-level
import still ties two modules together: a reader cannot understand either
alone, so those are refused as well.  Function-level imports remain only to
defer a cost (the kernels, numba, dask), never to break a cycle.
"""

from __future__ import annotations

import ast
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent / "bezraster"

def module_files() -> dict[str, Path]:
    out = {}
    for f in sorted(PACKAGE.rglob("*.py")):
        parts = list(f.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = f
    return out


def _imported(module: str, is_package: bool, node, known: set[str]) -> set[str]:
    """The bezraster modules an import statement loads."""
    if isinstance(node, ast.Import):
        return {a.name for a in node.names if a.name in known}
    package = module if is_package else module.rpartition(".")[0]
    if node.level:
        base = package.split(".")[:len(package.split(".")) - (node.level - 1)]
        base = ".".join(base + ([node.module] if node.module else []))
    else:
        base = node.module or ""
    out = set()
    for alias in node.names:
        if f"{base}.{alias.name}" in known:
            out.add(f"{base}.{alias.name}")
        elif base in known:
            out.add(base)
    return out


def _statements(body, deep: bool):
    """Import statements of a body; function bodies too when ``deep``."""
    for node in body:
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            continue
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            yield node
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            if deep or isinstance(node, ast.ClassDef):
                yield from _statements(node.body, deep)
        else:  # if, try, with, for, while: their blocks run at this level
            for field in ("body", "orelse", "finalbody"):
                yield from _statements(getattr(node, field, []), deep)
            for handler in getattr(node, "handlers", []):
                yield from _statements(handler.body, deep)


def import_graph(deep: bool) -> dict[str, set[str]]:
    files = module_files()
    known = set(files)
    graph = {}
    for module, f in files.items():
        tree = ast.parse(f.read_text(), str(f))
        deps = set()
        for node in _statements(tree.body, deep):
            deps |= _imported(module, f.name == "__init__.py", node, known)
        deps.discard(module)
        graph[module] = deps
    return graph


def cycles(graph: dict[str, set[str]]) -> list[frozenset[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = set()
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.add(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(frozenset(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_the_graph_reader_sees_imports_of_every_form():
    """The reader finds relative, absolute, nested and submodule imports (so that a
    cycle cannot hide behind a spelling), and skips TYPE_CHECKING blocks."""
    graph = import_graph(deep=True)
    assert "bezraster.svgpath" in graph["bezraster.path"]        # from . import svgpath
    assert "bezraster.kernels.fill" in graph["bezraster.canvas"]  # from .kernels.fill import
    assert "bezraster.checks" in graph["bezraster.svg.viewport"]  # from ..checks import
    assert "bezraster.stroke" in graph["bezraster.path"]          # inside Path.stroked
    assert graph["bezraster"] == set()                            # lazy root, TYPE_CHECKING
    shallow = import_graph(deep=False)
    assert "bezraster.stroke" not in shallow["bezraster.path"]
    # A cycle the reader would report: two modules importing each other.
    assert cycles({"a": {"b"}, "b": {"a"}, "c": {"a"}}) == [frozenset({"a", "b"})]


def test_module_level_imports_form_a_dag():
    found = cycles(import_graph(deep=False))
    assert not found, f"import cycles at module level: {[sorted(c) for c in found]}"


def test_function_level_imports_close_no_cycle():
    found = cycles(import_graph(deep=True))
    assert not found, f"import cycles through function-level imports: {[sorted(c) for c in found]}"


IMPORT_EACH = textwrap.dedent("""
    import importlib, os, sys
    import numpy, numba  # third-party start-up paid once, before the forks
    failed = []
    for name in sys.argv[1:]:
        pid = os.fork()
        if pid == 0:  # a child with no bezraster module loaded yet
            try:
                importlib.import_module(name)
            except BaseException as exc:
                print(f"{name}: {type(exc).__name__}: {exc}", flush=True)
                os._exit(1)
            os._exit(0)
        _, status = os.waitpid(pid, 0)
        if status:
            failed.append(name)
    sys.exit(1 if failed else 0)
""")


@pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="needs os.fork")
def test_every_module_imports_alone():
    """Each module imported first, in a process of its own: an import that only works
    after another module was loaded (a hidden order dependence) fails here."""
    names = [m for m in module_files() if m != "bezraster.__main__"]
    result = subprocess.run([sys.executable, "-c", IMPORT_EACH, *names], capture_output=True,
                            text=True, cwd=PACKAGE.parent, timeout=600)
    assert result.returncode == 0, result.stdout + result.stderr


TOOLS = ("bezraster.tools", "bezraster.figures", "bezraster.compare", "bezraster.svg",
         "bezraster.scene", "bezraster.testing")


def test_nothing_outside_the_tools_imports_them():
    """bezraster/tools/ (the command line, batches, bench) sits on top: no module
    of the pipeline, nor compare/ or figures/, imports from it, even inside a
    function (``python -m bezraster``, the __main__ module, is its entry)."""
    graph = import_graph(deep=True)
    found = {m: sorted(d for d in deps if d.startswith("bezraster.tools"))
             for m, deps in graph.items()
             if not m.startswith("bezraster.tools") and m != "bezraster.__main__"}
    assert graph["bezraster.__main__"] == {"bezraster.tools.cli"}
    assert not {m: d for m, d in found.items() if d}


@pytest.mark.parametrize("module", ["bezraster", "bezraster.canvas", "bezraster.path"])
def test_the_pipeline_does_not_import_the_tools(module):
    code = (f"import sys, {module}; "
            "print(' '.join(m for m in sys.modules if m.startswith('bezraster')))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                            cwd=PACKAGE.parent, timeout=300, check=True)
    loaded = result.stdout.split()
    assert module in loaded
    tools = [m for m in loaded if any(m == t or m.startswith(t + ".") for t in TOOLS)]
    assert not tools, f"import {module} loads {tools}"
    if module == "bezraster":
        assert loaded == ["bezraster"]
