"""Smoke tests of bezraster.tools.bench on tiny scenes (no timing figures asserted)."""

from __future__ import annotations

import io
import json

import numpy as np
import pytest
from click.testing import CliRunner

import bezraster as br
from bezraster.tools import bench
from bezraster.tools import bench_scenes as scenes
from bezraster.tools.cli import main

skia = pytest.importorskip("skia")


def _tiny(fill_rule: str = "nonzero") -> scenes.BenchScene:
    """A 64 x 48 scene: a curved pentagram (its middle winds twice, so the fill
    rules differ there) and a few glyphs."""
    angles = np.arange(5) * 4 * np.pi / 5
    knots = np.column_stack([32 + 22 * np.cos(angles), 24 + 22 * np.sin(angles)])
    verbs, points = scenes.text_page_arrays(glyphs=6, size=12, width=64, margin=2)
    return scenes.BenchScene("tiny", "tiny test scene", 64, 48, scenes.WHITE,
                            [scenes.fill_op(*scenes.closed_spline(knots), (0.2, 0.3, 0.9, 0.6),
                                           fill_rule),
                             scenes.fill_op(verbs, points, (0.0, 0.0, 0.0, 1.0))])


@pytest.fixture
def tiny_scenes(monkeypatch):
    monkeypatch.setitem(bench.SCENES, "tiny", _tiny)
    monkeypatch.setitem(bench.SCENES, "tiny-eo", lambda: _tiny("evenodd"))


def _images(sc):
    ours = bench._bezraster_runner(sc)().to_array().astype(int)
    theirs = bench._skia_runner(sc)().makeImageSnapshot().toarray(
        colorType=skia.kRGBA_8888_ColorType, alphaType=skia.kUnpremul_AlphaType).astype(int)
    return ours, theirs


def test_both_renderers_draw_the_same_scene():
    ours, theirs = _images(_tiny())
    assert ours.shape == theirs.shape == (48, 64, 4)
    diff = np.abs(ours - theirs)
    assert diff.mean() < 1.0  # edges differ a little (AA methods), nothing else
    assert (ours[..., :3] < 128).any()  # something dark was drawn


def test_fill_rule_reaches_both_renderers():
    for nz, eo in zip(_images(_tiny()), _images(_tiny("evenodd"))):
        assert np.abs(nz - eo).max() > 100  # the spline's doubly wound middle


def test_run_bench_returns_rows_and_prints_a_table(tiny_scenes):
    out = io.StringIO()
    rows = bench.run_bench(["tiny", "tiny-eo"], repeats=2, out=out)
    assert [r["scene"] for r in rows] == ["tiny", "tiny-eo"]
    for r in rows:
        assert r["bezraster_ms"] > 0 and r["skia_ms"] > 0
        assert r["ratio"] == pytest.approx(r["bezraster_ms"] / r["skia_ms"])
        assert len(r["bezraster_runs_ms"]) == len(r["skia_runs_ms"]) == 2
        assert r["paths"] == 2 and r["segments"] > 5
    table = out.getvalue()
    assert "bezraster ms" in table and "tiny-eo" in table
    assert bench.run_bench("tiny", repeats=1, out=None)[0]["scene"] == "tiny"


def test_unknown_scenes_are_refused(tiny_scenes):
    with pytest.raises(ValueError, match="unknown bench scene 'nope'"):
        bench.run_bench("tiny,nope", repeats=1, out=None)
    with pytest.raises(ValueError, match="repeats"):
        bench.run_bench("tiny", repeats=0, out=None)
    result = CliRunner().invoke(main, ["bench", "--scenes", "nope", "--no-cold"])
    assert result.exit_code == 2 and "unknown bench scene 'nope'" in result.output


def test_the_command_prints_json(tiny_scenes):
    result = CliRunner().invoke(main, ["bench", "--scenes", "tiny", "--repeats", "1",
                                       "--no-cold", "--json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.output)
    assert doc["scenes"][0]["scene"] == "tiny" and doc["cold"] is None
    assert doc["repeats"] == 1 and doc["machine"]["cpus"] >= 1


def test_the_command_prints_the_table(tiny_scenes):
    result = CliRunner().invoke(main, ["bench", "--scenes", "tiny,tiny-eo", "--repeats", "1",
                                       "--no-cold"])
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[0].startswith("bezraster bench: median of 1 warm runs")
    assert [line.split()[0] for line in lines[-2:]] == ["tiny", "tiny-eo"]


@pytest.mark.parametrize("argv, message", [
    (["--count", "3"], "--count: only with --batch"),
    (["--no-tiles", "--workers", "1"], "--no-tiles --workers: only with --batch"),
    (["--batch", "--cold"], "--cold: not with --batch"),
    (["--repeats", "0"], "0 is not in the range"),
    (["--cold-repeats", "0", "--cold"], "0 is not in the range"),
])
def test_the_command_refuses_options_that_do_not_go_together(argv, message):
    result = CliRunner().invoke(main, ["bench", *argv])
    assert result.exit_code == 2 and message in result.output, result.output


def test_the_batch_options_reach_the_batch(monkeypatch):
    pytest.importorskip("distributed")
    from bezraster.tools import bench_batch
    calls = []
    monkeypatch.setattr(bench_batch, "run", lambda *a, **k: calls.append((a, k)))
    assert CliRunner().invoke(main, ["bench", "--batch"]).exit_code == 0
    assert CliRunner().invoke(main, ["bench", "--batch", "--count", "4", "--workers", "1",
                                     "--repeats", "2", "--tile-side", "900", "--no-tiles",
                                     "--json"]).exit_code == 0
    assert [(a, k["tiles"], k["as_json"]) for a, k in calls] == [
        ((240, 2, 3, 20000), True, False), ((4, 1, 2, 900), False, True)]


def test_standard_scenes_are_as_described():
    assert set("abcd") <= set(bench.SCENES)
    a, c = bench.SCENES["a"](), bench.SCENES["c"]()
    assert len(a.ops) == 200 and a.segments == 200 * 8 and (a.width, a.height) == (1024, 1024)
    assert len(c.ops) == 1 and c.segments == 10000
    verbs, points = scenes.text_page_arrays()
    assert len(bench.SCENES["b"]().ops) == 1
    assert points.min() >= 0 and points.max() <= 1024
    text = scenes.text_page_text()
    assert sum(not ch.isspace() for ch in text) == 2000
    lines = text.split("\n")
    assert len(lines) > 10 and all(br.text_width(line, 14) <= 1024 - 64 for line in lines)


@pytest.mark.slow
def test_cold_start_snippets_run():
    for code in (bench.COLD_BEZRASTER, bench.COLD_SKIA):
        row = bench._child(code, None)
        assert row["wall_s"] > row["import_s"] > 0 and row["render_s"] > 0


@pytest.mark.parametrize("name", ["p1", "p2", "p3"])
def test_paint_scenes_draw_the_same_picture_on_both_sides(name):
    """The gradient, clip and layer scenes: both renderers do the same work
    (edges differ by anti-aliasing method, interiors agree)."""
    ours, theirs = _images(bench.SCENES[name]())
    assert np.abs(ours - theirs).mean() < 0.5
    assert (ours[..., :3] != 255).mean() > 0.3  # something covers a third of the page


def test_the_stroke_sweep_is_named_and_run_only_when_asked():
    """Issue 9's "every join and cap at widths 1.5-30": 27 scenes, out of the
    default run, all of them under the group name."""
    sweep = bench.select_scenes("strokes")
    assert len(sweep) == 27 and len(set(sweep)) == 27
    assert {"s-miter-butt-1.5", "s-round-round-6", "s-bevel-square-30"} <= set(sweep)
    assert not set(sweep) & set(bench.select_scenes())
    assert bench.select_scenes("a,s-round-butt-6") == ["a", "s-round-butt-6"]
    with pytest.raises(ValueError, match="s-<join>-<cap>-<width>"):
        bench.select_scenes("s-round-butt-7")


@pytest.mark.parametrize("name", ["s-miter-square-30", "s-bevel-butt-6", "s-round-round-1.5"])
def test_sweep_scenes_draw_the_same_strokes_on_both_sides(name):
    """The pen reaches Skia as it reaches bezraster.  Measured (2026-12-24),
    pixels more than 100/255 apart: 59, 44 and 14 for these scenes (anti-
    aliasing at crossings, and holes Skia leaves inside thick pens on tight
    turns), against 106-29,233 when bezraster draws one step off (butt for
    square caps at 30, round for bevel joins at 6, bevel for miter joins at
    1.5, width 6.5 for 6 or 2 for 1.5).  Round against square caps at
    width 1.5 cannot be told apart this way (14 both)."""
    sc = bench.SCENES[name]()
    assert len(sc.ops) == 120 and sc.segments == 480
    ours, theirs = _images(sc)
    far = np.abs(ours - theirs)[..., :3].max(axis=2) > 100
    assert np.count_nonzero(far) <= 80
    assert (ours[..., :3] != 255).mean() > 0.05
