"""``bezraster compare INPUT -o sheet.png``: the click command (registered by cli.py).

One sheet per reference renderer: the first (skia) is written to the -o
file itself, each other one beside it with the renderer's name appended
(``sheet-cairo.png``, ``sheet-aggdraw.png``).  ``--json`` prints the metrics
(bezraster.compare.Comparison.to_json) on stdout.  Exit status: 0 done, 1 a
renderer failed, 2 bad input or usage (an unreadable or invalid input,
--oracle where it cannot run).  Sheets are written atomically: a failure
leaves no partial file.
"""

from __future__ import annotations

import json
import os
import sys

import click


class _BadInput(click.ClickException):
    """Refused input: exit status 2, message on stderr."""
    exit_code = 2


def sheet_names(output: str, references: list[str]) -> dict[str, str]:
    """The file of each reference's sheet: the first gets ``output`` itself."""
    stem, ext = os.path.splitext(output)
    return {name: output if i == 0 else f"{stem}-{name}{ext or '.png'}"
            for i, name in enumerate(references)}


@click.command()
@click.argument("input", type=click.Path(dir_okay=False))
@click.option("-o", "--output", required=True, type=click.Path(dir_okay=False),
              help="PNG of the first reference's sheet (others get -NAME appended).")
@click.option("--scale", type=float, default=None, help="Render at this scale (default 1).")
@click.option("--tolerance", type=float, default=None,
              help="bezraster's flattening tolerance in pixels.")
@click.option("--reference", "references", multiple=True,
              type=click.Choice(["skia", "cairo", "aggdraw"]),
              help="Reference renderer (repeatable; default: every one installed).")
@click.option("--oracle", is_flag=True,
              help="Also the exact-area image (fill-only inputs; needs shapely).")
@click.option("--repeats", type=click.IntRange(1, 100), default=5, show_default=True,
              help="Timed runs per renderer (the median is reported).")
@click.option("--json", "as_json", is_flag=True, help="Print the metrics as JSON on stdout.")
def compare(input, output, scale, tolerance, references, oracle, repeats, as_json) -> None:
    """Render INPUT (.json scene or .svg) with bezraster and reference renderers;
    write comparison sheets (images, difference heat map, metrics, times)."""
    from .. import compare as cmp
    if scale is not None and not (scale > 0 and scale < float("inf")):
        raise click.BadParameter(f"must be a finite number > 0, got {scale!r}",
                                 param_hint="--scale")
    wanted = list(references) or None
    if wanted:
        missing = [n for n in wanted if n not in cmp.available_references()]
        if missing:
            raise _BadInput(f"reference renderer not installed: {', '.join(missing)}")
    try:
        result = cmp.compare(input, scale=scale, tolerance=tolerance, references=wanted,
                             oracle=oracle, repeats=repeats)
    except cmp.OracleUnavailable as exc:
        raise _BadInput(f"{exc}") from None
    except OSError as exc:
        raise _BadInput(f"{input}: cannot read: {exc.strerror or exc}") from None
    except (ValueError, TypeError) as exc:
        raise _BadInput(str(exc) if str(input) in str(exc) else f"{input}: {exc}") from None
    except ImportError as exc:
        click.echo(f"bezraster compare: {exc}", err=True)
        sys.exit(1)
    written = []
    for name, target in sheet_names(output, result.references()).items():
        try:
            cmp.sheet(result, name).save(target)
        except (OSError, ValueError) as exc:
            click.echo(f"bezraster compare: {target}: {exc}", err=True)
            sys.exit(1)
        written.append(target)
    if as_json:
        doc = result.to_json()
        doc["sheets"] = written
        click.echo(json.dumps(doc, indent=2))
    for target in written:
        click.echo(f"wrote {target}", err=True)
