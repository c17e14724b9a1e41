"""Where the golden cases live (resvg style, one folder per kind):

    goldens/cases/<kind>/<name>.json           the scene (docs/usage.md's format)
    goldens/cases/<kind>/<name>.png            skia-python's image of it
    goldens/cases/<kind>/<name>.exact.png      the exact-area reference, where made
    goldens/cases/<kind>/<name>.accumulated.png  the ideal accumulator's, where it differs

A case's kind is the first word of its name (``stroke_join_round_curves`` is
a ``stroke`` case), so a name alone finds its files.  The ``paint`` kind
has a test harness of its own (paint_support.py); ``case_paths`` leaves it
out unless asked.  A leaf module: it imports nothing of the project, so
every script and test can share it.
"""

from __future__ import annotations

from pathlib import Path

CASES_DIR = Path(__file__).resolve().parent / "cases"

#: Kinds with their own harness, left out of the fill and stroke goldens.
SEPARATE_KINDS = ("paint",)


def kind(name: str) -> str:
    """The kind of a case: its name's first word (lines, quad, glyph, stroke, ...)."""
    return name.split("_", 1)[0]


def case_file(name: str, suffix: str = ".json") -> Path:
    """The file of case ``name`` with ``suffix`` (".json", ".png", ".exact.png", ...)."""
    return CASES_DIR / kind(name) / f"{name}{suffix}"


def case_paths(kinds=None) -> list[Path]:
    """The scene files of every case of ``kinds`` (default: all but SEPARATE_KINDS), sorted
    by name."""
    files = [f for f in CASES_DIR.glob("*/*.json")
             if (f.parent.name in kinds if kinds else f.parent.name not in SEPARATE_KINDS)]
    return sorted(files, key=lambda f: f.stem)


def named_paths(names, kinds=None) -> list[Path]:
    """The scene files of the named cases (a ".json" suffix is allowed), or of every case of
    ``kinds`` when no name is given; exits naming any that does not exist or is of another
    harness's kind."""
    if not names:
        return case_paths(kinds)
    names = [n.removesuffix(".json") for n in names]
    other = [n for n in names if (kind(n) not in kinds if kinds else kind(n) in SEPARATE_KINDS)]
    if other:
        raise SystemExit(f"not a case of this script's kinds: {', '.join(other)}")
    files = [case_file(n) for n in names]
    missing = [str(f) for f in files if not f.exists()]
    if missing:
        raise SystemExit(f"no such case: {', '.join(missing)}")
    return files


def write_scene(name: str, text: str) -> Path:
    """Write a case's scene file, making its kind's folder; returns its path."""
    f = case_file(name)
    f.parent.mkdir(parents=True, exist_ok=True)
    f.write_text(text)
    return f


def write_scenes(cases: dict, to_json, what: str = "scenes") -> int:
    """The main of the make_*cases scripts: write every case (name -> scene dict) as
    ``to_json`` spells it, say how many, return 0."""
    for name, sc in cases.items():
        write_scene(name, to_json(sc))
    print(f"wrote {len(cases)} {what} to {CASES_DIR}/<kind>/")
    return 0
