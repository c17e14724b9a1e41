"""Command line: ``bezraster`` (also ``python -m bezraster``).

Exit status: 0 done, 1 a render failed, 2 bad input or usage.  A failed or
refused render leaves no file behind (PNGs are written atomically: see
bezraster/tools/batch.py, which does the work of ``render``).
"""

from __future__ import annotations

import gc
import importlib.util
import math
import sys

import click


class BadInput(click.ClickException):
    """A refused input: exit status 2, message on stderr."""
    exit_code = 2


class _LazyGroup(click.Group):
    """A group whose heavier subcommands are imported when they run: the
    figures pull in the whole drawing pipeline (and numba), which
    ``bezraster --help`` or ``schema`` have no use for."""

    #: name -> (module, command, its help: --help lists it without importing)
    lazy = {
        "figure": ("..figures.cli", "figure", "Draw an explanatory figure NAME: anatomy, shapes, "
                   "motion, easing, circle, or all (the documentation set, into the folder -o)."),
        "compare": ("..compare.cli", "compare", "Render INPUT (.json scene or .svg) with "
                    "bezraster and reference renderers; write comparison sheets (images, "
                    "difference heat map, metrics, times)."),
    }

    def list_commands(self, ctx):
        return sorted(set(super().list_commands(ctx)) | set(self.lazy))

    def get_command(self, ctx, name):
        if name not in self.commands and name in self.lazy:
            module, command, _ = self.lazy[name]
            self.add_command(getattr(importlib.import_module(module, __package__), command), name)
        return super().get_command(ctx, name)

    def format_commands(self, ctx, formatter):
        rows = []
        for name in self.list_commands(ctx):
            if name in self.commands:
                rows.append((name, self.commands[name]))
            else:  # not imported: a stand-in with the same help
                rows.append((name, click.Command(name, help=self.lazy[name][2])))
        limit = formatter.width - 6 - max(len(name) for name, _ in rows)
        with formatter.section("Commands"):
            formatter.write_dl([(name, cmd.get_short_help_str(limit)) for name, cmd in rows
                                if not cmd.hidden])


@click.group(cls=_LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="bezraster", prog_name="bezraster")  # looked up when asked
def main() -> None:
    """bezraster: exact-area anti-aliased rendering of Bezier curves."""


def run() -> None:
    """The ``bezraster`` program: main(), then a quick exit.

    Python's shutdown collects garbage two or three times over every object
    still alive, numba's 50,000 among them: 0.1-0.2 s after the last file
    was written.  The command's files are complete and closed by then (and
    no code but bezraster's ran), so everything is frozen first
    (gc.freeze): the shutdown passes skip it.  A library cannot do this for
    its caller, whose own objects may need those passes."""
    try:
        main()
    finally:
        gc.freeze()


@main.command()
@click.argument("inputs", nargs=-1, type=click.Path())
@click.option("-o", "--output", required=True, type=click.Path(),
              help="PNG file (one input) or folder (several inputs, or a folder of them).")
@click.option("--example", is_flag=True, help="Render the built-in example scene.")
@click.option("--scale", type=float, default=None,
              help="Render at this many times the size (canvas, geometry, pen widths).")
@click.option("--width", type=click.IntRange(min=1), default=None,
              help="SVG inputs: width in pixels (scenes have their own).")
@click.option("--height", type=click.IntRange(min=1), default=None,
              help="SVG inputs: height in pixels (scenes have their own).")
@click.option("--background", default=None,
              help='Background color for every input ("none": transparent).')
@click.option("--tolerance", type=float, default=None,
              help="Flattening tolerance in pixels, 0.0001 to 10 (default: "
                   "bezraster.DEFAULT_TOLERANCE, 0.01).")
@click.option("-j", "--jobs", type=click.IntRange(min=1), default=None,
              help="Worker processes (default: one per core; 1 renders in this process).")
@click.option("--dask", "dask_address", metavar="ADDRESS", default=None,
              help="Run on a Dask cluster: a scheduler address (tcp://host:8786), or local[:N] "
                   "for a local cluster of N worker processes.")
@click.option("--tile", type=int, default=None, metavar="PIXELS",
              help="Draw each scene as PNG tiles of this size ({z}/{x}/{y}.png and tiles.json "
                   "in the -o folder), for canvases of any size.")
def render(inputs, output, example, scale, width, height, background, tolerance, jobs,
           dask_address, tile) -> None:
    """Render JSON scenes and SVG files (or folders of them) to PNG files.

    Inputs and -o may be fsspec URLs (s3://, gs://, file://, ...).  Exit
    status: 0 all rendered; 1 some input failed; 2 usage errors (bad
    options, missing inputs, two inputs writing the same PNG, an output that
    is an input, an unreachable Dask scheduler) or every input refused as
    invalid; 128 + n when stopped by signal n (Ctrl-C, SIGTERM, SIGHUP),
    after a summary line.  A failed or interrupted render leaves no file
    behind.
    """
    from . import batch
    from .dask_backend import DaskError  # (dask itself is imported only for --dask)
    from .many import render_many
    from .workers import Interrupted, stop_on_signals
    options = dict(scale=_positive(scale, "--scale"), width=width, height=height,
                   background=_color(background), tolerance=_tolerance(tolerance))
    try:
        with stop_on_signals():  # SIGTERM, SIGHUP: as Ctrl-C
            report = render_many(inputs, output, client=dask_address, jobs=jobs, tile=tile,
                                 example=example, **options)
    except DaskError as exc:  # no cluster to run on: no usage text, exit status 2
        raise BadInput(str(exc)) from None
    except batch.UsageError as exc:
        raise click.UsageError(str(exc)) from None
    except Interrupted as stop:
        click.echo(f"bezraster: interrupted by {stop.signal_name}; no partial files were left",
                   err=True)
        click.echo(stop.summary.line(), err=True)
        sys.exit(stop.exit_status)
    click.echo(report.line(), err=True)
    sys.exit(report.exit_status)


def _positive(value, option: str):
    if value is not None and not (math.isfinite(value) and value > 0):
        raise click.BadParameter(f"must be a positive number, got {value!r}", param_hint=option)
    return value


def _color(value):
    if value is None or value.strip().lower() == "none":
        return value
    from ..color import parse_color
    try:
        parse_color(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--background") from None
    return value


def _tolerance(value):
    if value is None:  # the default: no need to import the flattener (and numba) yet
        return None
    from ..flatten import check_tolerance
    try:
        return check_tolerance(value)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--tolerance") from None


@main.command()
def schema() -> None:
    """Print the JSON Schema of the scene format."""
    from ..scene_schema import schema_text
    click.echo(schema_text(), nl=False)


@main.command("warm-up")
@click.option("--profile", type=click.IntRange(min=0), default=0, metavar="N",
              help="Also list the N kernels that took longest to compile.")
def warm_up(profile) -> None:
    """Compile the numba kernels now, with progress (else the first fill and
    the first stroke wait for it); later processes load them from disk."""
    from .warmup import warm_up as run
    run(profile=profile)


@main.command()
@click.option("--repeats", type=click.IntRange(min=1), default=None,
              help="Timed runs per scene, median (default 7); with --batch, rounds (default 3).")
@click.option("--scenes", default=None, help="Comma-separated scene names (default: all).")
@click.option("--no-cold", is_flag=True, help="Skip the cold-start processes.")
@click.option("--cold", is_flag=True,
              help="Only the cold-start processes: start-up time and memory with the kernel "
                   "cache empty and warm.")
@click.option("--cold-repeats", type=click.IntRange(min=1), default=3, show_default=True,
              help="Runs of the warm-cache and skia cold-start cases.")
@click.option("--compile-repeats", type=click.IntRange(min=1), default=1, show_default=True,
              help="Runs of the empty-cache (compiling) cold-start case.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON instead of tables.")
@click.option("--batch", is_flag=True,
              help="Instead: 240 scenes on a 2-worker LocalCluster against --jobs 1, per-task "
                   "costs, and a 20000 px scene as tiles (bezraster.tools.bench_batch).")
@click.option("--count", type=click.IntRange(min=1), default=None,
              help="--batch: scenes in the batch (default 240).")
@click.option("--workers", type=click.IntRange(min=1), default=None,
              help="--batch: LocalCluster worker processes (default 2).")
@click.option("--tile-side", type=click.IntRange(min=1), default=None,
              help="--batch: the tiled scene's side in pixels (default 20000).")
@click.option("--no-tiles", is_flag=True, help="--batch: skip the tiled scene.")
@click.pass_context
def bench(ctx, repeats, scenes, no_cold, cold, cold_repeats, compile_repeats, as_json, batch,
          count, workers, tile_side, no_tiles) -> None:
    """Time bezraster against skia-python on standard scenes."""
    given = {p.name for p in ctx.command.params
             if ctx.get_parameter_source(p.name) is not click.core.ParameterSource.DEFAULT}
    other = given & ({"count", "workers", "tile_side", "no_tiles"} if not batch else
                     {"scenes", "no_cold", "cold", "cold_repeats", "compile_repeats"})
    if other:
        names = " ".join(sorted("--" + name.replace("_", "-") for name in other))
        raise click.UsageError(f"{names}: not with --batch" if batch else
                               f"{names}: only with --batch")
    if batch:
        if importlib.util.find_spec("distributed") is None:
            raise BadInput("bench --batch needs dask.distributed: pip install 'bezraster[dask]'")
        from .bench_batch import run as run_batch
        run_batch(count or 240, workers or 2, repeats or 3, tile_side or 20000,
                  tiles=not no_tiles, as_json=as_json, out=sys.stdout)
        return
    if cold and no_cold:
        raise click.UsageError("--cold and --no-cold exclude each other")
    try:
        import skia  # noqa: F401
    except ImportError:
        if not cold:  # the cold start needs skia only for its reference row
            raise BadInput("bench needs skia-python: pip install 'bezraster[test]'") from None
    from .bench import run as run_bench, select_scenes
    try:
        select_scenes(scenes)
    except ValueError as exc:
        raise click.BadParameter(str(exc), param_hint="--scenes") from None
    run_bench(scenes, repeats or 7, warm=not cold, cold=not no_cold, cold_repeats=cold_repeats,
              compile_repeats=compile_repeats, as_json=as_json, out=sys.stdout)
