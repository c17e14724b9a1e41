"""Image metrics of ``bezraster compare``: premultiplied RGBA8 differences, in 1/255.

Per pixel, the difference is its largest premultiplied channel difference
(straight colour is meaningless where alpha is small).  ``max`` and ``mean``
are over pixels, ``over_8`` is the fraction of pixels whose difference
exceeds OVER, ``psnr`` is 10 log10(255^2 / MSE) over all channels (inf when
identical).
"""

from __future__ import annotations

import math

import numpy as np

#: Pixels whose difference exceeds this count in ``over_8``.
OVER = 8


def premultiplied(rgba: np.ndarray) -> np.ndarray:
    """Straight RGBA8 to premultiplied int 0..255, round(c a / 255) (undoes the
    rounding of Canvas.to_array and of Skia's unpremultiply exactly)."""
    rgba = rgba.astype(np.int64)
    alpha = rgba[..., 3:]
    return np.concatenate([(rgba[..., :3] * alpha + 127) // 255, alpha], axis=-1)


def difference(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Per pixel, the largest premultiplied channel difference, (H, W) int."""
    if a.shape != b.shape:
        raise ValueError(f"image shapes differ: {a.shape} and {b.shape}")
    return np.abs(premultiplied(a) - premultiplied(b)).max(axis=-1)


def metrics(a: np.ndarray, b: np.ndarray) -> dict:
    """max, mean, psnr and over_8 of two straight RGBA8 images (module docstring)."""
    diff = difference(a, b)
    mse = float(np.mean((premultiplied(a) - premultiplied(b)).astype(np.float64) ** 2))
    return {"max": int(diff.max()), "mean": float(diff.mean()),
            "psnr": math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse),
            "over_8": float((diff > OVER).mean())}


def unpremultiply(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA8 to straight RGBA8, rounded (as Canvas.to_array)."""
    out = premul.copy()
    a = premul[..., 3:4].astype(np.uint32)
    partial = (a[..., 0] > 0) & (a[..., 0] < 255)
    c = premul[..., :3].astype(np.uint32)
    out[..., :3] = np.where(partial[..., None],
                            np.minimum((c * 255 + a // 2) // np.maximum(a, 1), 255), c)
    out[a[..., 0] == 0] = 0
    return out.astype(np.uint8)


def straight_rgba8(premul: np.ndarray) -> np.ndarray:
    """Premultiplied RGBA floats in 0..255 to straight RGBA8 (rounded)."""
    alpha = premul[..., 3:]
    color = np.where(alpha > 0, premul[..., :3] * 255.0 / np.maximum(alpha, 1e-12), 0.0)
    return np.clip(np.rint(np.concatenate([color, alpha], axis=-1)), 0, 255).astype(np.uint8)
