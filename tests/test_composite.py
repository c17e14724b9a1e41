"""kernels/composite.py against Skia's 8-bit source-over written in numpy.

The reference: the premultiplied colour scaled by (cov8 + 1) / 256 per
channel, truncating (opaque coverage: the colour itself), then
dst' = src + (dst * (256 - src_alpha)) >> 8 per channel.  Every scale is
drawn (coverage 0..1 in 1/255 steps) over random premultiplied pixels,
in spans of every length class (one pixel, short, long).
"""

from __future__ import annotations

import numpy as np
import pytest

from bezraster.kernels.composite import composite_spans, premultiplied_color

pytestmark = pytest.mark.kernels


def _reference(dst: np.ndarray, color: int, cov: float) -> np.ndarray:
    c8 = int(cov * 255.0 + 0.5)
    src = np.array([(color >> s) & 255 for s in (0, 8, 16, 24)], dtype=np.uint64)
    if c8 < 255:
        src = (src * np.uint64(c8 + 1)) >> np.uint64(8)
    d = np.stack([(dst.astype(np.uint64) >> np.uint64(s)) & np.uint64(255)
                  for s in (0, 8, 16, 24)], axis=-1)
    out = src + ((d * (np.uint64(256) - src[3])) >> np.uint64(8))
    return (out[:, 0] | (out[:, 1] << np.uint64(8)) | (out[:, 2] << np.uint64(16))
            | (out[:, 3] << np.uint64(24))).astype(np.uint32)


@pytest.mark.parametrize("alpha", [1.0, 0.6, 0.003])
def test_every_coverage_over_random_pixels_is_skias_source_over(alpha):
    rng = np.random.default_rng(7)
    width = 300
    rows = 256
    straight = rng.integers(0, 256, (rows, width, 4)).astype(np.int64)
    straight[..., :3] = (straight[..., :3] * straight[..., 3:] + 127) // 255  # premultiplied
    dst = (straight[..., 0] | (straight[..., 1] << 8) | (straight[..., 2] << 16)
           | (straight[..., 3] << 24)).astype(np.uint32)
    color = premultiplied_color(0.9, 0.35, 0.1, alpha)
    covs = np.arange(256) / 255.0
    lengths = rng.choice([1, 2, 7, 15, 16, 17, 64, 299], rows)
    pos = np.array([(r, 1, 1 + lengths[r]) for r in range(rows)], dtype=np.int64)
    cov = covs[rng.permutation(rows)]
    pixels = dst.copy()
    composite_spans(pixels, pos, cov, color)
    for r in range(rows):
        x1 = pos[r, 2]
        # (a source that scales to zero is skipped; the reference leaves d then too)
        np.testing.assert_array_equal(pixels[r, 1:x1], _reference(dst[r, 1:x1], color, cov[r]),
                                      err_msg=f"row {r}")
        assert pixels[r, 0] == dst[r, 0] and (pixels[r, x1:] == dst[r, x1:]).all()
