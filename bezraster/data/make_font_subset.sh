#!/bin/sh
# Rebuild DejaVuSans-subset.ttf, the font bezraster lays text out with.
#
# Source: DejaVu Sans 2.37 (Debian package fonts-dejavu-core).  Usage, from the
# repository root with fontTools installed:
#     sh bezraster/data/make_font_subset.sh [/path/to/DejaVuSans.ttf]
#
# Ranges kept: Basic Latin, Latin-1, spacing modifiers (^ ~ ring ...), Greek,
# general punctuation (dashes, quotes, primes, ellipsis), super- and subscripts
# (P0 -> P with subscript digits), letterlike symbols, arrows, mathematical
# operators (plus-minus, times, minus, <=, >=, ...), geometric shapes (legend
# markers) and U+FFFD.  The legacy 'kern' table is kept (text.py reads its
# pairs; pyftsubset drops it by default when GPOS exists).  Hinting is dropped
# (bezraster renders outlines unhinted); .notdef keeps its outline so that a
# missing character shows as a box.
set -eu
src=${1:-/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf}
out=$(dirname "$0")/DejaVuSans-subset.ttf
pyftsubset "$src" \
    --output-file="$out" \
    --unicodes="U+0020-007E,U+00A0-00FF,U+02B9-02FF,U+0370-03FF,U+2000-206F,U+2070-209F,U+2100-214F,U+2190-21FF,U+2200-22FF,U+25A0-25FF,U+FFFD" \
    --layout-features='kern' \
    --legacy-kern \
    --no-hinting \
    --notdef-outline \
    --name-IDs='*' \
    --name-languages='*'
ls -l "$out"
