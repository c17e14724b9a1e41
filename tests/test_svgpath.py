"""SVG path data: grammar, reflections, arcs, errors, speed, other parsers."""

import math
import time
from math import comb

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from bezraster import svgpath
from bezraster.path import CLOSE, CUBIC, LINE, MOVE, QUAD, Path, parse_svg_path
from bezraster.svgpath import SVGPathError, arc_to_cubics


def svg(d):
    return Path.from_svg(d).to_svg(12)


def token_parse(d):
    """The token parser alone (the fast path bypassed)."""
    out = svgpath._Builder()
    svgpath._Parser(d, out).run()
    return Path._from_trusted_arrays(np.array(out.verbs, dtype=np.uint8),
                                     np.array(out.coords, dtype=float).reshape(-1, 2),
                                     out.verbs, out.coords)


def bezier_samples(ctrl, n=64):
    """n points on the Bezier with control points ``ctrl`` (Bernstein form)."""
    ctrl = np.asarray(ctrl, dtype=float)
    d = len(ctrl) - 1
    t = np.linspace(0, 1, n)[:, None]
    return sum(comb(d, i) * t ** i * (1 - t) ** (d - i) * ctrl[i] for i in range(d + 1))


def path_samples(path, n=64):
    return np.concatenate([bezier_samples(c, n) for _, c in path.segments()])


def hausdorff(a, b):
    d = np.hypot(*(a[:, None, :] - b[None, :, :]).transpose(2, 0, 1))
    return max(d.min(axis=0).max(), d.min(axis=1).max())


@pytest.mark.parametrize("d, expected", [
    ("M 10 20 L 30 40", "M 10 20 L 30 40"),
    ("m 10 20 l 30 40", "M 10 20 L 40 60"),
    ("M 10 20 H 5 h 2 V 1 v 3", "M 10 20 L 5 20 L 7 20 L 7 1 L 7 4"),
    ("M 1 1 C 2 2 3 3 4 4 c 1 0 2 0 3 1", "M 1 1 C 2 2 3 3 4 4 C 5 4 6 4 7 5"),
    ("M 1 1 Q 2 2 3 1 q 1 1 2 0", "M 1 1 Q 2 2 3 1 Q 4 2 5 1"),
    ("M 1 1 L 2 2 Z", "M 1 1 L 2 2 Z"),
    ("M 1 1 L 2 2 z l 1 0", "M 1 1 L 2 2 Z M 1 1 L 2 1"),
    ("M 1 1 L 2 2 z m 1 0 l 1 1", "M 1 1 L 2 2 Z M 2 1 L 3 2"),
    ("M 0 0 A 5 5 0 0 1 10 0", None),  # arcs are checked below
])
def test_every_command_absolute_and_relative(d, expected):
    if expected is not None:
        assert svg(d) == expected
    assert token_parse(d) == Path.from_svg(d)


@pytest.mark.parametrize("d, expected", [
    ("M 0 0 1 1 2 2", "M 0 0 L 1 1 L 2 2"),
    ("m 1 1 1 1 1 1", "M 1 1 L 2 2 L 3 3"),
    ("M 0 0 L 1 1 2 2", "M 0 0 L 1 1 L 2 2"),
    ("M 0 0 h 1 2 v 3 4", "M 0 0 L 1 0 L 3 0 L 3 3 L 3 7"),
    ("M 0 0 c 1 1 2 2 3 3 1 1 2 2 3 3", "M 0 0 C 1 1 2 2 3 3 C 4 4 5 5 6 6"),
    ("M 0 0 q 1 1 2 0 1 1 2 0", "M 0 0 Q 1 1 2 0 Q 3 1 4 0"),
])
def test_implicit_repeats(d, expected):
    assert svg(d) == expected


@pytest.mark.parametrize("d, expected", [
    ("M-.5.5", "M -0.5 0.5"),
    ("M10-5", "M 10 -5"),
    ("M1e-3 1E+2", "M 0.001 100"),
    ("M+3 .5e1", "M 3 5"),
    ("M1. 2.", "M 1 2"),
    ("M0.5.5.5.5", "M 0.5 0.5 L 0.5 0.5"),
    ("M1,2L3,4", "M 1 2 L 3 4"),
    ("M 1 , 2 L\t3\n4\r\n5\f6", "M 1 2 L 3 4 L 5 6"),
    ("M1 2l3-4-5 6", "M 1 2 L 4 -2 L -1 4"),
    ("  M 1 2  ", "M 1 2"),
    ("M 1 2 L 3 4, 5 6,", "M 1 2 L 3 4 L 5 6"),  # trailing comma tolerated
    ("", ""),
])
def test_number_formats_and_separators(d, expected):
    assert svg(d) == expected
    assert token_parse(d) == Path.from_svg(d)


def test_smooth_cubic_reflects_only_after_c_or_s():
    assert svg("M 0 0 C 1 2 3 4 5 5 S 9 9 10 10") == "M 0 0 C 1 2 3 4 5 5 C 7 6 9 9 10 10"
    assert svg("M 0 0 C 1 2 3 4 5 5 s 4 4 5 5") == "M 0 0 C 1 2 3 4 5 5 C 7 6 9 9 10 10"
    # S after S reflects the previous S's second control point
    assert svg("M 0 0 S 1 1 2 0 S 4 4 5 5") == "M 0 0 C 0 0 1 1 2 0 C 3 -1 4 4 5 5"
    # S after L or Q: first control point is the current point
    assert svg("M 0 0 L 5 5 S 9 9 10 10") == "M 0 0 L 5 5 C 5 5 9 9 10 10"
    assert svg("M 0 0 Q 3 3 5 5 S 9 9 10 10") == "M 0 0 Q 3 3 5 5 C 5 5 9 9 10 10"


def test_smooth_quadratic_reflects_only_after_q_or_t():
    assert svg("M 0 0 Q 1 1 2 0 T 4 0") == "M 0 0 Q 1 1 2 0 Q 3 -1 4 0"
    assert svg("M 0 0 Q 1 1 2 0 t 2 0 t 2 0") == "M 0 0 Q 1 1 2 0 Q 3 -1 4 0 Q 5 1 6 0"
    # T after C: the control point is the current point
    assert svg("M 0 0 C 1 1 2 1 3 0 T 5 0") == "M 0 0 C 1 1 2 1 3 0 Q 3 0 5 0"
    # T after T whose control was the current point: reflect that point
    assert svg("M 0 0 T 2 0 T 4 2") == "M 0 0 Q 0 0 2 0 Q 4 0 4 2"


def arc_ctrl(x1, y1, arc):
    """The control points (with start) of each cubic of an SVG arc."""
    out, start = [], (x1, y1)
    for c in arc_to_cubics(x1, y1, *arc):
        pts = [start] + [(c[i], c[i + 1]) for i in range(0, len(c), 2)]
        out.append(np.array(pts))
        start = pts[-1]
    return out


def on_ellipse_error(points, cx, cy, rx, ry, phi_deg):
    """| (x'/rx)^2 + (y'/ry)^2 - 1 | in the ellipse's own frame."""
    phi = math.radians(phi_deg)
    dx, dy = points[:, 0] - cx, points[:, 1] - cy
    xp = math.cos(phi) * dx + math.sin(phi) * dy
    yp = -math.sin(phi) * dx + math.cos(phi) * dy
    return np.abs(np.hypot(xp / rx, yp / ry) - 1)


@settings(deadline=None, max_examples=200)
@given(st.floats(0.5, 100), st.floats(0.5, 100), st.floats(-360, 360),
       st.floats(0, 2 * math.pi), st.floats(0.01, 2 * math.pi - 0.01), st.booleans(),
       st.floats(-50, 50), st.floats(-50, 50))
def test_arc_points_lie_on_the_ellipse(rx, ry, phi_deg, t1, dt, sweep, cx, cy):
    """An arc between two points of a known ellipse is drawn on that ellipse."""
    phi = math.radians(phi_deg)

    def at(t):
        ex, ey = rx * math.cos(t), ry * math.sin(t)
        return (cx + math.cos(phi) * ex - math.sin(phi) * ey,
                cy + math.sin(phi) * ex + math.cos(phi) * ey)

    t2 = t1 + (dt if sweep else -dt)
    (x1, y1), (x2, y2) = at(t1), at(t2)
    large = dt > math.pi
    pieces = arc_ctrl(x1, y1, (rx, ry, phi_deg, large, sweep, x2, y2))
    assert pieces[-1][-1].tolist() == [x2, y2]  # endpoint exact
    assert len(pieces) == max(1, math.ceil(dt / (math.pi / 2) - 1e-9))
    samples = np.concatenate([bezier_samples(c, 33) for c in pieces])
    assert on_ellipse_error(samples, cx, cy, rx, ry, phi_deg).max() < 1e-3
    # and it goes the right way round: the sampled angles advance monotonically
    phis = []
    for x, y in samples:
        dx, dy = x - cx, y - cy
        xp = math.cos(phi) * dx + math.sin(phi) * dy
        yp = -math.sin(phi) * dx + math.cos(phi) * dy
        phis.append(math.atan2(yp / ry, xp / rx))
    steps = np.angle(np.exp(1j * np.diff(phis)))
    assert (steps >= -1e-9).all() if sweep else (steps <= 1e-9).all()
    assert abs(steps.sum() - (t2 - t1)) < 1e-6


def test_arc_flags_choose_among_four_arcs():
    # the circle of radius 5 through (0,0) and (5,5): centers (5,0) or (0,5)
    results = {}
    for large in (0, 1):
        for sweep in (0, 1):
            pieces = arc_ctrl(0, 0, (5, 5, 0, large, sweep, 5, 5))
            mid = bezier_samples(pieces[len(pieces) // 2], 3)[1]
            results[large, sweep] = (len(pieces), np.round(mid, 6).tolist())
    assert results[0, 0][0] == 1 and results[0, 1][0] == 1   # 90 degrees
    assert results[1, 0][0] == 3 and results[1, 1][0] == 3   # 270 degrees
    # small arcs bulge on opposite sides of the chord; sweep=1 is clockwise on screen
    (_, m00), (_, m01) = results[0, 0], results[0, 1]
    assert m01[0] > m01[1] and m00[0] < m00[1]
    assert len({tuple(r[1]) for r in results.values()}) == 4


def test_arc_radii_scaled_when_too_small():
    # rx = ry = 1 cannot span a chord of 10: scaled to 5, a half circle about (5, 0)
    pieces = arc_ctrl(0, 0, (1, 1, 0, 0, 1, 10, 0))
    samples = np.concatenate([bezier_samples(c, 33) for c in pieces])
    assert len(pieces) == 2
    assert on_ellipse_error(samples, 5, 0, 5, 5, 0).max() < 1e-3
    assert samples[:, 1].min() == pytest.approx(-5, abs=1e-9)  # sweep=1: up on screen
    # an ellipse 2:1 rotated 30 degrees, radii too small: keeps the ratio
    pieces = arc_ctrl(0, 0, (2, 1, 30, 0, 0, 30, 10))
    samples = np.concatenate([bezier_samples(c, 33) for c in pieces])
    chord = np.array([30, 10]) / 2
    c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
    xp, yp = c * chord[0] + s * chord[1], -s * chord[0] + c * chord[1]
    scale = math.hypot(xp / 2, yp / 1)
    assert on_ellipse_error(samples, 15, 5, 2 * scale, scale, 30).max() < 1e-3


def test_arc_degenerate_cases():
    assert svg("M 1 1 A 0 5 0 0 1 10 10") == "M 1 1 L 10 10"   # zero radius: a line
    assert svg("M 1 1 A 5 0 0 0 1 10 10") == "M 1 1 L 10 10"
    assert svg("M 1 1 A 5 5 0 0 1 1 1 L 2 2") == "M 1 1 L 2 2"   # same endpoints: omitted
    # negative radii are taken as absolute values
    assert svg("M 0 0 A -5 -5 0 0 1 10 0") == svg("M 0 0 A 5 5 0 0 1 10 0")


def test_arc_packed_flags():
    ref = svg("M 0 0 a 1 1 0 0 0 1 1")
    assert svg("M0 0a1 1 0 00 1 1") == ref
    assert svg("M0 0a1 1 0 001 1") == ref
    assert svg("M0 0a1,1,0,0,0,1,1") == ref
    assert svg("M 0 0 A 1 2 30 0110 10") == svg("M 0 0 A 1 2 30 0 1 10 10")
    assert svg("M 0 0 a 1 1 0 0 0 1 1 1 1 0 0 0 1 1") == svg("M0 0a1 1 0 001 1 1 1 0 001 1")


def test_arcs_match_skia_arc_to():
    skia = pytest.importorskip("skia")
    rng = np.random.default_rng(3)
    for _ in range(200):
        x1, y1, x2, y2 = rng.uniform(-100, 100, 4)
        rx, ry = rng.uniform(1, 120, 2)
        phi = rng.uniform(-180, 180)
        large, sweep = rng.integers(0, 2, 2)
        d = f"M {x1} {y1} A {rx} {ry} {phi} {large} {sweep} {x2} {y2}"
        ours = Path.from_svg(d).tight_bounds()
        sk = skia.Path()
        sk.moveTo(x1, y1)
        sk.arcTo(rx, ry, phi, skia.Path.kLarge_ArcSize if large else skia.Path.kSmall_ArcSize,
                 skia.PathDirection.kCW if sweep else skia.PathDirection.kCCW, x2, y2)
        b = sk.computeTightBounds()
        theirs = (b.left(), b.top(), b.right(), b.bottom())
        size = max(ours[2] - ours[0], ours[3] - ours[1])
        np.testing.assert_allclose(ours, theirs, atol=1e-3 * size, err_msg=d)


COMPLEX = [
    "M 10 10 C 20 0 40 0 50 10 S 80 20 90 10 Q 100 50 60 60 T 20 80 Z",
    "m 5 5 h 30 v 20 h -30 z m 40 0 l 10 10 -10 10 z",
    "M20,20 A30,20 20 1,0 80,60 a 10 10 0 0 1 -20 0 Z",
    "M0 0a1 1 0 00 50 50l-.5.5 10-5c10 0 20 10 20 20s10 10 20-20q5 5 10 0t10 0t10 10z",
    "M 10 90 Q 50 10 90 90 M 20 50 H 80 V 60 H 20 Z",
]


@pytest.mark.parametrize("d", COMPLEX)
def test_matches_fonttools_svg_parser(d):
    """fontTools.svgLib draws SVG path data into a pen: sample both curves."""
    from fontTools.pens.recordingPen import RecordingPen
    from fontTools.svgLib.path import parse_path
    rec = RecordingPen()
    parse_path(d, rec)
    pieces, cur, start = [], None, None
    for op, args in rec.value:
        if op == "moveTo":
            cur = start = args[0]
        elif op in ("lineTo", "curveTo", "qCurveTo"):
            pieces.append(bezier_samples([cur, *args], 64))
            cur = args[-1]
        elif op == "closePath" and cur != start:
            pieces.append(bezier_samples([cur, start], 64))
    theirs = np.concatenate(pieces)
    ours = path_samples(Path.from_svg(d), 64)
    assert hausdorff(ours, theirs) < 1e-6 * 100 + 0.05  # arcs: both are approximations


def skia_alpha(path_or_data, size=100):
    """Alpha channel of a black even-odd fill drawn by Skia: from SVG path
    data through Skia's own parser (SVGDOM), or from one of our Paths."""
    skia = pytest.importorskip("skia")
    surface = skia.Surface(size, size)
    if isinstance(path_or_data, str):
        doc = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{size}" height="{size}">'
               f'<path d="{path_or_data}" fill="black" fill-rule="evenodd"/></svg>').encode()
        skia.SVGDOM.MakeFromStream(skia.MemoryStream(doc)).render(surface.getCanvas())
    else:
        sk = skia.Path()
        sk.setFillType(skia.PathFillType.kEvenOdd)
        for contour in path_or_data.contours():
            sk.moveTo(*contour.start)
            for verb, c in contour.segments:
                if verb == LINE:
                    sk.lineTo(*c[1])
                elif verb == QUAD:
                    sk.quadTo(*c[1], *c[2])
                else:
                    sk.cubicTo(*c[1], *c[2], *c[3])
            if contour.closed:
                sk.close()
        surface.getCanvas().drawPath(sk, skia.Paint(AntiAlias=True, Color=skia.ColorBLACK))
    return surface.makeImageSnapshot().toarray()[..., 3].astype(int)


def mean_edge_offset(ours, ref, path):
    """Area between the two fills (px^2) per pixel of outline length."""
    pts = path_samples(path, 64)
    perimeter = np.hypot(*np.diff(pts, axis=0).T).sum()
    return np.abs(ours - ref).sum() / 255 / perimeter


@pytest.mark.parametrize("d", COMPLEX)
def test_matches_skia_svg_renderer(d):
    """Skia's SVG path parser (via SVGDOM) and ours, both filled by Skia."""
    ref = skia_alpha(d)
    ours = skia_alpha(Path.from_svg(d))
    assert ref.sum() > 255 * 100  # something was drawn
    if "a" not in d.lower():
        assert np.abs(ours - ref).max() <= 2  # same geometry up to Skia's float32
    else:
        # Skia draws SVG arcs as conics, flattened within 1/4 px; ours are
        # cubics within 2.7e-4 of the radius: the outlines differ slightly.
        assert mean_edge_offset(ours, ref, Path.from_svg(d)) < 0.15


def test_skia_comparison_detects_a_wrong_arc_flag():
    d = COMPLEX[2]
    wrong = d.replace("1,0 80,60", "1,1 80,60")
    ours = skia_alpha(Path.from_svg(wrong))
    assert mean_edge_offset(ours, skia_alpha(d), Path.from_svg(wrong)) > 1.0


@pytest.mark.parametrize("d, message, offset", [
    ("L 1 2", "must start with M or m, got 'L'", 0),
    ("  10 10", "unexpected number '10'", 2),
    ("M 1", "expected a number for 'M', got the end", 3),
    ("M 1 2 L 3 x", "expected a number for 'L', got 'x'", 10),
    ("M 1 2 X 3 4", "unexpected 'X'", 6),
    ("M 10 10 L 20 20 # 3", "unexpected '#'", 16),
    ("M 1 2 Z 3", "unexpected number '3' after 'Z'", 8),
    ("M,1 2", "unexpected ',' after 'M'", 1),
    ("M 1 2 ,, 3 4", "unexpected ','", 7),
    ("M 1 2 A 1 1 0 2 0 3 3", "arc flag must be 0 or 1, got '2'", 14),
    ("M 1 2 A 1 1 0 0 .5 3 3", "arc flag must be 0 or 1, got '.5'", 16),
    ("M 1 2 A 1 1 0 0 0.5 3 3", "expected a number for 'A', got the end", 23),  # 0 .5 3 3
    ("M 1e999 0", "number '1e999' is not finite", 2),
    ("M 1 2 C 1 2 3", "expected a number for 'C', got the end", 13),
    ("M 1e 2", "expected a number for 'M', got 'e'", 3),
    ("M 1 2 l 1e308 0 1e308 0", "overflow", 16),
    ("M 0 0 L 1 inf", "got 'i'", 10),
])
def test_errors_name_token_and_offset(d, message, offset):
    with pytest.raises(SVGPathError, match="SVG path data: .*" + message.replace("(", r"\(")) as e:
        Path.from_svg(d)
    assert e.value.offset == offset
    assert str(e.value).endswith(f"at offset {offset}")
    assert isinstance(e.value, ValueError)


def test_non_strict_returns_path_up_to_the_error():
    p = parse_svg_path("M 0 0 L 10 0 L 10 10 L 5 x Z", strict=False)
    assert p.to_svg() == "M 0 0 L 10 0 L 10 10"
    with pytest.raises(TypeError):
        parse_svg_path(b"M 0 0")


separator = st.sampled_from([" ", ",", " , ", "\n", "\t ", ""])
number = st.one_of(st.integers(-999, 999).map(str),
                   st.floats(-1e3, 1e3, allow_nan=False).map(lambda v: f"{v:.3g}"),
                   st.floats(0, 1).map(lambda v: f"{v:.2f}".lstrip("0") or "0"))


@st.composite
def path_data(draw):
    parts = ["M", draw(number), " ", draw(number)]
    for _ in range(draw(st.integers(0, 12))):
        cmd = draw(st.sampled_from("MmLlHhVvCcSsQqTtAaZz"))
        parts.append(draw(st.sampled_from([" ", ""])) + cmd)
        if cmd in "Zz":
            continue
        for _ in range(draw(st.integers(1, 2))):
            for k in range(svgpath._ARITY[cmd.upper()]):
                if cmd in "Aa" and k in (3, 4):
                    v = draw(st.sampled_from(["0", "1"]))
                elif cmd in "Aa" and k < 2:
                    v = str(draw(st.integers(0, 50)))
                else:
                    v = draw(number)
                sep = draw(separator) if k or parts[-1][-1].isdigit() else " "
                if not sep and not v.startswith("-"):
                    sep = " "
                parts.append(sep + v)
    return "".join(parts)


@settings(deadline=None, max_examples=300)
@given(path_data())
def test_fast_and_token_parsers_agree(d):
    fast = svgpath._parse_fast(d)
    assert fast is not None, d
    fast = Path._from_trusted_arrays(np.array(fast[0], dtype=np.uint8),
                                     np.array(fast[1], dtype=float).reshape(-1, 2), *fast)
    assert fast == token_parse(d)
    # The token parser's builder state is what the Path rebuilds from the arrays.
    builder = svgpath._Builder()
    svgpath._Parser(d, builder).run()
    assert fast._current == builder._current and fast._needs_move == builder._needs_move


@settings(deadline=None, max_examples=300)
@given(st.text(alphabet="MmLlCcAaZzHh0123456789.,- eE+", max_size=40))
def test_any_garbage_gives_a_path_or_a_located_error(d):
    try:
        p = Path.from_svg(d)
    except SVGPathError as e:
        assert 0 <= e.offset <= len(d)
        with pytest.raises(SVGPathError):
            token_parse(d)
        return
    assert p == token_parse(d)
    assert np.isfinite(p.points).all()


def test_100k_commands_parse_in_well_under_a_second():
    rng = np.random.default_rng(0)
    cmds = []
    for i in range(100_000):
        c = "LlCcQqSsTtHhVv"[i % 14]
        vals = rng.uniform(-100, 100, svgpath._ARITY[c.upper()])
        cmds.append(c + " ".join(f"{v:.3f}" for v in vals))
    d = "M 0 0 " + " ".join(cmds)
    best = math.inf
    for _ in range(3):
        t0 = time.perf_counter()
        p = Path.from_svg(d)
        best = min(best, time.perf_counter() - t0)
    print(f"\n100k commands ({len(d) / 1e6:.1f} MB): {best * 1e3:.0f} ms")
    assert len(p) == 100_001
    assert best < 1.0
    # the error path (a token parser plus an offset scan) is linear too
    t0 = time.perf_counter()
    with pytest.raises(SVGPathError, match=f"at offset {len(d) + 1}"):
        Path.from_svg(d + " #")
    print(f"with an error at the end: {(time.perf_counter() - t0) * 1e3:.0f} ms")
    assert time.perf_counter() - t0 < 10.0
