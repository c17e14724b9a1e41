"""Command line: ``bezraster`` (also ``python -m bezraster``).

Exit status: 0 done, 1 a render failed, 2 bad input or usage.  A failed or
refused render leaves no file behind (Canvas.save writes atomically).
"""

from __future__ import annotations

import os
import sys
import time

import click

from . import __version__


class BadInput(click.ClickException):
    """A refused input: exit status 2, message on stderr."""
    exit_code = 2


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="bezraster")
def main() -> None:
    """bezraster: exact-area anti-aliased rendering of Bezier curves."""


@main.command()
@click.argument("inputs", nargs=-1, type=click.Path(dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(),
              help="PNG file (one input) or folder (several inputs).")
@click.option("--example", is_flag=True, help="Render the built-in example scene.")
@click.option("--tolerance", type=float, default=None,
              help="Flattening tolerance in pixels (default: bezraster.DEFAULT_TOLERANCE).")
def render(inputs, output, example, tolerance) -> None:
    """Render JSON scenes to PNG files."""
    from .scene import render as render_scene
    jobs = []
    if example:
        from .example import scene
        jobs.append(("example", scene()))
    jobs.extend((name, name) for name in inputs)
    if not jobs:
        raise click.UsageError("give one or more scene files, or --example")
    if len(jobs) > 1 and not os.path.isdir(output):
        raise click.UsageError(f"several inputs need an existing folder for -o, got {output!r}")
    failed = 0
    start = time.perf_counter()
    for name, source in jobs:
        target = output
        if os.path.isdir(output):
            base = os.path.splitext(os.path.basename(name))[0]
            target = os.path.join(output, base + ".png")
        try:
            canvas = render_scene(source, tolerance=tolerance)
            canvas.save(target, tolerance=tolerance)
        except (ValueError, TypeError, OSError) as exc:
            failed += 1
            click.echo(f"bezraster: {name}: {exc}", err=True)
            continue
        click.echo(f"wrote {target} ({canvas.width} x {canvas.height})", err=True)
    elapsed = time.perf_counter() - start
    click.echo(f"{len(jobs) - failed} rendered, {failed} failed, {elapsed:.2f} s", err=True)
    if failed:
        sys.exit(2 if len(jobs) == 1 else 1)


@main.command()
@click.option("--repeats", type=int, default=7, show_default=True, help="Timed runs per scene.")
@click.option("--scenes", default=None, help="Comma-separated scene names (default: all).")
@click.option("--no-cold", is_flag=True, help="Skip the cold-start processes.")
@click.option("--json", "as_json", is_flag=True, help="Print JSON instead of tables.")
def bench(repeats, scenes, no_cold, as_json) -> None:
    """Time bezraster against skia-python on standard scenes."""
    try:
        import skia  # noqa: F401
    except ImportError:
        raise BadInput("bench needs skia-python: pip install 'bezraster[test]'") from None
    from .bench import main as bench_main
    argv = ["--repeats", str(repeats)]
    if scenes:
        argv += ["--scenes", scenes]
    if no_cold:
        argv.append("--no-cold")
    if as_json:
        argv.append("--json")
    sys.exit(bench_main(argv))
