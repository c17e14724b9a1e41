"""bezraster/png.py: the PNG encoder, read back by Pillow (an independent decoder)."""

from __future__ import annotations

import io
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

import bezraster as br
from bezraster import png

ROOT = Path(__file__).resolve().parent.parent


class ArrayCanvas:
    """Anything with to_array() is encodable."""

    def __init__(self, array):
        self.array = array

    def to_array(self):
        return self.array


def decoded(data: bytes) -> Image.Image:
    image = Image.open(io.BytesIO(data))
    image.load()  # checks every chunk's CRC and the zlib stream
    return image


@settings(max_examples=40, deadline=None)
@given(width=st.integers(1, 40), height=st.integers(1, 40), seed=st.integers(0, 2**32 - 1),
       wide=st.booleans())
def test_any_rgba_array_reads_back_exactly(width, height, seed, wide):
    """Random bytes (the worst case for any filter), small chunks so that
    rows cross chunk boundaries, and rows past the Up-filter threshold."""
    rng = np.random.default_rng(seed)
    array = rng.integers(0, 256, (height, width, 4), dtype=np.uint8)
    old = png.CHUNK_BYTES, png.DEFLATE_WINDOW
    try:
        png.CHUNK_BYTES = 3 * width * 4 + 1          # 3 rows a chunk
        png.DEFLATE_WINDOW = 0 if wide else 1 << 15  # every row Up-filtered
        image = decoded(png.encode_png(ArrayCanvas(array)))
    finally:
        png.CHUNK_BYTES, png.DEFLATE_WINDOW = old
    assert image.mode == "RGBA" and image.size == (width, height)
    assert np.array_equal(np.asarray(image), array)


def test_a_render_reads_back_with_its_text_chunks():
    canvas = br.Canvas(300, 120, background="white")
    canvas.fill(br.Path.circle(150, 60, 50), (0.1, 0.5, 0.8, 0.6))
    data = png.encode_png(canvas, {"bezraster:tolerance": "0.01", "source": "ñandú ✓.json"})
    image = decoded(data)
    assert np.array_equal(np.asarray(image), canvas.to_array())
    assert image.text == {"Software": f"bezraster {br.__version__}",
                          "bezraster:tolerance": "0.01", "source": "ñandú ✓.json"}


def test_wide_rows_are_up_filtered_and_read_back():
    array = np.zeros((3, 9000, 4), dtype=np.uint8)
    array[:, ::7] = (10, 200, 30, 255)
    array[1] += 1
    data = png.encode_png(ArrayCanvas(array))
    assert np.array_equal(np.asarray(decoded(data)), array)


@pytest.mark.parametrize("key", ["", "k" * 80, "a\0b", "ключ"])
def test_a_bad_text_key_is_refused_by_name(key):
    with pytest.raises(ValueError, match="PNG text key"):
        png.encode_png(ArrayCanvas(np.zeros((1, 1, 4), np.uint8)), {key: "v"})


def test_saving_does_not_import_pillow(tmp_path):
    """Pillow's import is a tenth of a warm draw-and-save process (module notes)."""
    script = (f"import sys, bezraster as br\n"
              f"c = br.Canvas(8, 8); c.fill(br.Path.circle(4, 4, 3), 'black')\n"
              f"c.save({str(tmp_path / 'out.png')!r})\n"
              f"print('PIL' in sys.modules)\n")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True,
                          text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split()[-1] == "False"
    assert np.asarray(decoded((tmp_path / "out.png").read_bytes()))[4, 4, 3] == 255
