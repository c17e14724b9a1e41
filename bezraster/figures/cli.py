"""``bezraster figure NAME -o FILE [options]``: the figures from the shell.

``figure`` is a click command; bezraster/tools/cli.py registers it as a
subcommand.  Every option is checked, and the figure drawn, before any file
is written; a refused option exits with status 2 and a message naming it,
and leaves no file (writes are atomic).

The file name chooses the format: ``.png`` a still, ``.gif`` or ``.apng``
an animation (motion, easing; ``--animate`` writes an APNG to ``.png``).
``figure all -o DIR`` writes the documentation set (see ``make_docs``).
"""

from __future__ import annotations

import json
import os
import re

import click

NAMES = ("anatomy", "shapes", "motion", "easing", "circle", "all")
ANIMATED = ("motion", "easing")

# Which options each figure takes (the others are refused, not ignored).
OPTIONS = {
    "anatomy": {"points", "t", "ticks", "width", "height"},
    "shapes": {"points", "columns", "width", "height"},
    "motion": {"points", "steps", "frames", "duration", "width", "height", "animate"},
    "easing": {"timing", "frames", "duration", "width", "height", "animate"},
    "circle": {"k", "width", "height"},
    "all": set(),
}
ANIMATION_ONLY = {"frames", "duration"}
STILL_ONLY = {"steps"}


class BadOption(click.ClickException):
    """A refused option: exit status 2 (bad input), message on stderr."""
    exit_code = 2


def _flag(name: str) -> str:
    return "--" + name


def parse_points(text: str, where: str = "--points") -> list[tuple[float, float]]:
    """Control points from "x0,y0 x1,y1 ..." (spaces or semicolons between
    points) or a JSON list of pairs."""
    text = text.strip()
    try:
        if text.startswith("["):
            pts = [tuple(float(v) for v in p) for p in json.loads(text)]
        else:
            pts = [tuple(float(v) for v in p.split(","))
                   for p in re.split(r"[\s;]+", text) if p]
    except (ValueError, TypeError):
        raise BadOption(f"{where}: {text!r} is not a list of x,y points "
                        "(e.g. \"40,50 90,290 330,320 380,70\")") from None
    if any(len(p) != 2 for p in pts):
        raise BadOption(f"{where}: every point needs exactly two numbers x,y")
    if len(pts) < 2:
        raise BadOption(f"{where}: a curve needs at least 2 points, got {len(pts)}")
    return pts


def parse_curves(text: str) -> list[list[tuple[float, float]]]:
    """Cubics for ``shapes``: curves separated by "/" (or a JSON list of curves)."""
    text = text.strip()
    if text.startswith("[["):
        try:
            curves = json.loads(text)
        except ValueError:
            raise BadOption(f"--points: {text!r} is not valid JSON") from None
        return [parse_points(json.dumps(c), f"--points curve {i}") for i, c in enumerate(curves)]
    return [parse_points(part, f"--points curve {i}")
            for i, part in enumerate(text.split("/"))]


def _given(ctx: click.Context) -> set[str]:
    """Names of the options the user typed (not defaults)."""
    src = click.core.ParameterSource
    return {name for name in ctx.params
            if ctx.get_parameter_source(name) not in (src.DEFAULT, src.DEFAULT_MAP)}


def _refuse_foreign(name: str, given: set[str], animated: bool) -> None:
    allowed = OPTIONS[name] | {"output", "scale", "name"}
    for opt in sorted(given - allowed):
        takers = [n for n in NAMES if opt in OPTIONS[n]]
        raise BadOption(f"{_flag(opt)} does not apply to the {name} figure"
                        + (f" (only to {', '.join(takers)})" if takers else ""))
    if name in ANIMATED and not animated:
        for opt in sorted(given & ANIMATION_ONLY):
            raise BadOption(f"{_flag(opt)} applies to animations: write a .gif or .apng "
                            "file, or add --animate")
    if name in ANIMATED and animated:
        for opt in sorted(given & STILL_ONLY):
            raise BadOption(f"{_flag(opt)} applies to the still (a .png file); "
                            "an animation takes --frames")


def _build(name: str, p: dict, animated: bool):
    """The figure (a Canvas or a list of frames) from checked parameters."""
    from . import anatomy, circle, easing, easing_frames, motion, motion_frames, shapes
    size = {k: p[k] for k in ("width", "height") if p.get(k) is not None}
    frames = 48 if p["frames"] is None else p["frames"]
    scale = p["scale"]
    if name == "anatomy":
        kw = {"t": p["t"], "ticks": 0 if p["ticks"] is None else p["ticks"]}
        if p["points"]:
            kw["points"] = parse_points(p["points"])
        return anatomy(scale=scale, **kw, **size)
    if name == "shapes":
        kw = {"columns": p["columns"]} if p["columns"] is not None else {}
        if p["points"]:
            kw["curves"] = parse_curves(p["points"])
        return shapes(scale=scale, **kw, **size)
    if name == "motion":
        kw = {"points": parse_points(p["points"])} if p["points"] else {}
        if animated:
            return motion_frames(frames=frames, scale=scale, **kw, **size)
        return motion(steps=16 if p["steps"] is None else p["steps"], scale=scale, **kw, **size)
    if name == "easing":
        kw = {"timing": p["timing"]} if p["timing"] else {}
        if animated:
            return easing_frames(frames=frames, scale=scale, **kw, **size)
        return easing(scale=scale, **kw, **size)
    kw = {"k": p["k"]} if p["k"] is not None else {}
    return circle(scale=scale, **kw, **size)


@click.command("figure", context_settings={"help_option_names": ["-h", "--help"]})
@click.argument("name", type=click.Choice(NAMES))
@click.option("-o", "--output", required=True, type=click.Path(),
              help="Output file (.png still; .gif or .apng animation); for 'all', a folder.")
@click.option("--points", default=None,
              help='Control points "x0,y0 x1,y1 ..." (user coordinates, y up); '
                   'shapes: cubics separated by "/".')
@click.option("--t", "t", type=float, default=None,
              help="anatomy: draw the de Casteljau construction at this t in [0, 1].")
@click.option("--ticks", type=int, default=None,
              help="anatomy: ticks at t = k / TICKS (0: none).")
@click.option("--steps", type=int, default=None, help="motion still: number of steps (16).")
@click.option("--columns", type=int, default=None, help="shapes: panels per row (3).")
@click.option("--timing", default=None,
              help="easing: a CSS keyword (ease, ease-in, ...) or cubic-bezier(x1, y1, x2, y2).")
@click.option("--k", "k", type=float, default=None,
              help="circle: control-point distance (default 4(sqrt 2 - 1)/3).")
@click.option("--frames", type=int, default=None, help="Animations: number of frames (48).")
@click.option("--duration", type=float, default=None,
              help="Animations: length in seconds (3).")
@click.option("--width", type=float, default=None, help="Width in logical pixels.")
@click.option("--height", type=float, default=None, help="Height in logical pixels.")
@click.option("--scale", type=float, default=1.0, show_default=True,
              help="Pixel density: 2 renders at 2x.")
@click.option("--animate", is_flag=True,
              help="motion, easing: write the animation even to a .png name (as APNG).")
def figure(name, output, **params) -> None:
    """Draw an explanatory figure NAME: anatomy, shapes, motion, easing,
    circle, or all (the documentation set, into the folder -o)."""
    ctx = click.get_current_context()
    given = _given(ctx)
    from .output import check_filename, extension, save
    if name == "all":
        _refuse_foreign(name, given, False)
        from .make_docs import make_docs
        try:
            for path in make_docs(output, scale=params["scale"]):
                click.echo(f"wrote {path}", err=True)
        except ValueError as exc:
            raise BadOption(str(exc)) from None
        return
    ext = extension(output)
    animated = name in ANIMATED and (ext in (".gif", ".apng") or params["animate"])
    _refuse_foreign(name, given, animated)
    try:
        check_filename(output, animated)
        if not os.path.isdir(os.path.dirname(os.path.abspath(output))):
            raise ValueError(f"{output!r}: the folder does not exist")
        duration = params["duration"]
        if duration is not None and not duration > 0:
            raise ValueError(f"--duration={duration!r} must be a positive number of seconds")
        result = _build(name, params, animated)
        save(result, output, duration=duration or 3.0)
    except (ValueError, TypeError) as exc:
        raise BadOption(str(exc)) from None
    frames = f", {len(result)} frames" if isinstance(result, list) else ""
    first = result[0] if isinstance(result, list) else result
    click.echo(f"wrote {output} ({first.width} x {first.height}{frames})", err=True)
    if name == "circle":
        click.echo(first.figure_data["caption"])
