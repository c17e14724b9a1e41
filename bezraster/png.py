"""PNG encoding of a canvas: the one encoder (Canvas.save, batch renders, tiles).

Every PNG carries a ``Software`` chunk naming bezraster and its version, and
the caller's text chunks (tEXt when ASCII, else iTXt, which holds UTF-8: a
file name in any script).
"""

from __future__ import annotations

import io

#: zlib level for PNGs. Measured on 512-1280 px renders: level 9 is 3 to 9
#: times slower than 6 for 2 to 4 % smaller files; level 6 is Pillow's default.
PNG_COMPRESS_LEVEL = 6


def encode_png(canvas, text: dict[str, str] | None = None) -> bytes:
    """PNG bytes of a canvas (anything with ``to_image()``), with the text chunks."""
    from PIL.PngImagePlugin import PngInfo

    from . import __version__
    info = PngInfo()
    info.add_text("Software", f"bezraster {__version__}")
    for key, value in (text or {}).items():
        if value.isascii():
            info.add_text(key, value)
        else:
            info.add_itxt(key, value)
    buf = io.BytesIO()
    canvas.to_image().save(buf, format="PNG", pnginfo=info, compress_level=PNG_COMPRESS_LEVEL)
    return buf.getvalue()
