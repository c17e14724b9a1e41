"""The command line: the Quick start's main job and its failure modes."""

from __future__ import annotations

import json

import numpy as np
from click.testing import CliRunner
from PIL import Image

from bezraster.tools.cli import main


def test_render_example_writes_a_png(tmp_path):
    out = tmp_path / "example.png"
    result = CliRunner().invoke(main, ["render", "--example", "-o", str(out)])
    assert result.exit_code == 0, result.output
    image = Image.open(out)
    assert image.size == (640, 360) and image.mode == "RGBA"
    assert image.info.get("Software", "").startswith("bezraster")
    pixels = np.asarray(image)
    assert len(np.unique(pixels.reshape(-1, 4), axis=0)) > 50  # shapes, text, edges


def test_render_scene_file(tmp_path):
    scene = {"width": 32, "height": 16, "background": "white",
             "shapes": [{"path": "M 2 2 L 30 2 L 16 14 Z", "fill": "#ff0000"}]}
    src = tmp_path / "tri.json"
    src.write_text(json.dumps(scene))
    out = tmp_path / "tri.png"
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert tuple(np.asarray(Image.open(out))[5, 16]) == (255, 0, 0, 255)


def test_bad_scene_exits_2_and_writes_nothing(tmp_path):
    src = tmp_path / "bad.json"
    src.write_text(json.dumps({"width": -3, "height": 16, "shapes": []}))
    out = tmp_path / "bad.png"
    result = CliRunner().invoke(main, ["render", str(src), "-o", str(out)])
    assert result.exit_code == 2
    assert "width" in result.output
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [src]  # no temporary file left behind


def test_no_input_is_a_usage_error(tmp_path):
    result = CliRunner().invoke(main, ["render", "-o", str(tmp_path / "x.png")])
    assert result.exit_code == 2


def test_saved_png_has_ordinary_permissions(tmp_path):
    import os
    import bezraster as br
    out = tmp_path / "p.png"
    br.Canvas(4, 4, "white").save(out)
    umask = os.umask(0)
    os.umask(umask)
    assert (out.stat().st_mode & 0o777) == (0o666 & ~umask)
