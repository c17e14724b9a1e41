"""Writing figures: a Canvas to PNG, a list of frames to GIF or APNG.

The format follows the file name: ``.png`` a still (or, for frames, an
APNG: a PNG that animates in browsers and shows its first frame elsewhere),
``.apng`` an APNG, ``.gif`` a GIF.  Files are written atomically (a
temporary file renamed into place), so a failed write leaves nothing.

GIF holds 256 colors per frame and timing in 10 ms units: frames are
flattened onto white, quantised by Pillow (median cut, no dithering: the
figures are flat colors with anti-aliased edges, where dithering only adds
noise), and the frame time is rounded to 10 ms.  APNG keeps full RGBA.
"""

from __future__ import annotations

import os
from ..atomic import write_atomically
from typing import Sequence

STILL_EXTENSIONS = (".png",)
ANIMATION_EXTENSIONS = (".gif", ".apng", ".png")


def extension(filename) -> str:
    return os.path.splitext(os.fspath(filename))[1].lower()


def check_filename(filename, animated: bool) -> str:
    """The lower-case extension, or ValueError naming what is accepted."""
    ext = extension(filename)
    ok = ANIMATION_EXTENSIONS if animated else STILL_EXTENSIONS
    if ext not in ok:
        what = "an animation" if animated else "a still figure"
        raise ValueError(f"{os.fspath(filename)!r}: {what} is written as "
                         f"{' or '.join(ok)}, not {ext or 'a name without extension'!r}")
    return ext


def _flatten_on_white(image):
    from PIL import Image
    rgb = Image.new("RGB", image.size, (255, 255, 255))
    rgb.paste(image, mask=image.getchannel("A"))
    return rgb


def _shared_palette(images, exact: int = 64):
    """All frames quantised to one palette: pixels that do not change
    between frames keep their index, so the GIF encoder stores only the
    changed rectangle of each frame.

    The palette holds the ``exact`` most frequent colors exactly (white,
    panel grey, text and curve colors: the flat areas, which would
    otherwise shift, e.g. white to 252) and median-cut colors for the rest
    (anti-aliased edges), taken from a first, middle and last frame."""
    import numpy as np
    from PIL import Image
    picks = [images[0], images[len(images) // 2], images[-1]]
    w, h = images[0].size
    sheet = Image.new("RGB", (w * len(picks), h), (255, 255, 255))
    for i, im in enumerate(picks):
        sheet.paste(im, (i * w, 0))
    pixels = np.asarray(sheet).reshape(-1, 3)
    packed = (pixels[:, 0].astype(np.int64) << 16) | (pixels[:, 1].astype(np.int64) << 8) \
        | pixels[:, 2]
    values, counts = np.unique(packed, return_counts=True)
    top = values[np.argsort(-counts, kind="stable")[:exact]]
    frequent = [((v >> 16) & 255, (v >> 8) & 255, v & 255) for v in top]
    rest = sheet.quantize(colors=256 - len(frequent), method=Image.Quantize.MEDIANCUT,
                          dither=Image.Dither.NONE).getpalette()[:3 * (256 - len(frequent))]
    palette = [c for rgb in frequent for c in rgb] + rest
    palette += [0] * (768 - len(palette))
    table = np.array(palette, dtype=np.int64).reshape(256, 3)
    return [_map_to_palette(im, table, palette) for im in images]


def _map_to_palette(image, table, palette):
    """Each pixel to its nearest palette entry (exact colors to themselves).
    Done here rather than by Pillow's quantize(palette=), whose lookup is
    approximate (it mapped pure white to 252 grey with white in the palette)."""
    import numpy as np
    from PIL import Image
    rgb = np.asarray(image).reshape(-1, 3).astype(np.int64)
    packed = (rgb[:, 0] << 16) | (rgb[:, 1] << 8) | rgb[:, 2]
    colors, inverse = np.unique(packed, return_inverse=True)
    cols = np.stack([(colors >> 16) & 255, (colors >> 8) & 255, colors & 255], axis=1)
    dist = ((cols[:, None, :] - table[None, :, :]) ** 2).sum(axis=2)
    index = np.argmin(dist, axis=1).astype(np.uint8)
    out = Image.fromarray(index[inverse.reshape(-1)].reshape(image.size[1], image.size[0]), "P")
    out.putpalette(palette)
    return out


def save(figure, filename, duration: float = 3.0) -> None:
    """Write a Canvas (PNG) or a list of Canvas frames (GIF or APNG, by
    extension); ``duration`` is the whole animation's length in seconds."""
    if not isinstance(figure, (list, tuple)):
        check_filename(filename, animated=False)
        figure.save(filename)
        return
    frames: Sequence = figure
    if not frames:
        raise ValueError("save: no frames to write")
    if not (isinstance(duration, (int, float)) and duration > 0):
        raise ValueError(f"save: duration={duration!r} must be a positive number of seconds")
    ext = check_filename(filename, animated=True)
    ms = 1000.0 * duration / len(frames)
    images = [f.to_image() for f in frames]
    if ext == ".gif":
        ms = max(20, int(round(ms / 10.0)) * 10)  # GIF: 10 ms units; < 20 ms is slowed by browsers
        pal = _shared_palette([_flatten_on_white(im) for im in images])

        def write(fh):
            pal[0].save(fh, format="GIF", save_all=True, append_images=pal[1:],
                        duration=ms, loop=0, optimize=False, disposal=1)
    else:
        def write(fh):
            images[0].save(fh, format="PNG", save_all=True, append_images=images[1:],
                           duration=int(round(ms)), loop=0, disposal=0, blend=0)
    write_atomically(filename, write, suffix=extension(filename))
