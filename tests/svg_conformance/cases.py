"""The conformance cases: each a small document testing one rule of SVG 1.1/2,
CSS Cascade, Selectors or CSS Color (see harness.py for the expectations).

Written from the specifications; the references use only plain shapes and
colours.  A rule is stated so that getting it wrong changes many pixels
(a whole square's colour, a shape's place or size), never only an edge.
"""

from __future__ import annotations

from harness import Case, doc

G = "#008000"           # the colour of success
R = "#ff0000"           # what a wrong reading paints
SQUARE = '<rect x="10" y="10" width="40" height="40" fill="#008000"/>'
PLAIN = doc(SQUARE)

CASES: list[Case] = []


def case(name, category, svg, ref=None, probes=(), needs=(), note=""):
    CASES.append(Case(name, category, svg, ref, tuple(probes), tuple(needs), note))


def square(fill_attrs: str, extra: str = "", body_before: str = "") -> str:
    return doc(f'{body_before}<rect x="10" y="10" width="40" height="40" {fill_attrs}/>{extra}')


# ------------------------------------------------------------------ css
css = "css"
case("descendant_and_universal_selector", css,
     doc('<style>g#g1 * rect { fill: #008000 }</style><g id="g1"><g>'
         '<rect x="10" y="10" width="40" height="40" fill="red"/></g></g>'
         '<g id="g1b"><rect x="0" y="0" width="5" height="5" fill="#008000"/></g>'),
     doc(SQUARE + '<rect x="0" y="0" width="5" height="5" fill="#008000"/>'))
case("child_selector_does_not_match_grandchild", css,
     doc('<style>#g1 > rect { fill: red }</style><g id="g1"><g>'
         '<rect x="10" y="10" width="40" height="40" fill="#008000"/></g></g>'), PLAIN)
case("attribute_selector", css,
     doc('<style>rect[data-kind="ok"] { fill: #008000 } rect[data-kind^="n"] { fill: blue }'
         '</style><rect data-kind="ok" x="10" y="10" width="40" height="40" fill="red"/>'
         '<rect data-kind="no" x="0" y="0" width="5" height="5" fill="red"/>'),
     doc(SQUARE + '<rect x="0" y="0" width="5" height="5" fill="blue"/>'))
case("id_beats_class_beats_type", css,
     doc('<style>#r { fill: #008000 } rect.c { fill: red } rect { fill: blue }</style>'
         '<rect id="r" class="c" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("later_rule_wins_at_equal_specificity", css,
     doc('<style>.a { fill: red } .b { fill: #008000 }</style>'
         '<rect class="b a" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("important_beats_style_attribute", css,
     doc('<style>rect { fill: #008000 !important }</style>'
         '<rect style="fill: red" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("style_attribute_beats_sheet", css,
     doc('<style>#r { fill: red }</style>'
         '<rect id="r" style="fill: #008000" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("sheet_beats_presentation_attribute", css,
     doc('<style>rect { fill: #008000 }</style>'
         '<rect fill="red" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("important_style_attribute_beats_important_sheet", css,
     doc('<style>#r { fill: red !important }</style>'
         '<rect id="r" style="fill: #008000 !important" x="10" y="10" width="40" height="40"/>'),
     PLAIN)
case("invalid_declaration_is_dropped", css,
     doc('<rect style="fill: #008000; fill: bogus" x="10" y="10" width="40" height="40"/>'),
     PLAIN)
case("invalid_presentation_attribute_is_ignored", css,
     doc('<g fill="#008000"><rect fill="#zz0000" x="10" y="10" width="40" height="40"/></g>'),
     PLAIN)
case("inherit_keyword", css,
     doc('<g fill="#008000"><rect fill="red" style="fill: inherit" x="10" y="10" width="40" '
         'height="40"/></g>'), PLAIN)
case("pseudo_classes_first_child_and_not", css,
     doc('<style>rect:first-child { fill: #008000 } rect:not(:first-child) { fill: blue }'
         '</style><g><rect x="10" y="10" width="40" height="40" fill="red"/>'
         '<rect x="0" y="0" width="5" height="5" fill="red"/></g>'),
     doc(SQUARE + '<rect x="0" y="0" width="5" height="5" fill="blue"/>'))
case("selector_list_and_compound_classes", css,
     doc('<style>circle, .a.b { fill: #008000 } .a { fill: red }</style>'
         '<rect class="a b" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("geometry_properties_in_css", css,
     doc('<style>rect { x: 10px; y: 10px; width: 40px; height: 40px }</style>'
         '<rect width="5" height="5" fill="#008000"/>'), PLAIN)
case("style_sheet_font_size_for_em", css,
     doc('<style>g { font-size: 20px }</style><g>'
         '<rect x="0.5em" y="0.5em" width="2em" height="2em" fill="#008000"/></g>'), PLAIN)
case("selectors_match_use_content_where_defined", css,
     doc('<style>#d rect { fill: #008000 } use rect { fill: red }</style>'
         '<defs><g id="d"><rect x="10" y="10" width="40" height="40" fill="red"/></g></defs>'
         '<use href="#d"/>'), PLAIN)
case("currentcolor_inherits_as_keyword", css,
     doc('<g fill="currentColor" color="red"><rect color="#008000" x="10" y="10" width="40" '
         'height="40"/></g>'), PLAIN,
     note="CSS Color 4: currentColor computes to itself and is resolved per element")
case("media_rules_for_the_screen", css,
     doc('<style>@media print { rect { fill: red } } @media screen, print { .a { fill: #008000 }'
         ' } @media not screen { .a { fill: blue } }</style>'
         '<rect class="a" x="10" y="10" width="40" height="40" fill="red"/>'), PLAIN)
case("comments_and_cdata_in_style", css,
     doc('<style><![CDATA[ /* a comment */ rect { fill: #008000 } ]]></style>'
         '<rect x="10" y="10" width="40" height="40" fill="red"/>'), PLAIN)

# ------------------------------------------------------------------ colour
color = "color"
for name, value in [("rgb_space_separated", "rgb(0 128 0)"),
                    ("rgb_percentages", "rgb(0%, 50.2%, 0%)"),
                    ("hsl_commas", "hsl(120, 100%, 25.1%)"),
                    ("hsl_space_separated", "hsl(120 100% 25.1%)"),
                    ("hwb", "hwb(120 0% 49.8%)"),
                    ("rgb_out_of_range_is_clamped", "rgb(-20, 128, -5)"),
                    ("named_color_any_case", "Green"),
                    ("hex_rgba_opaque", "#008000ff")]:
    case(f"{name}", color, square(f'fill="{value}"'), PLAIN)
for name, value in [("rgba_alpha_in_0_1", "rgba(0, 128, 0, 0.5)"),
                    ("rgb_slash_alpha_percentage", "rgb(0 128 0 / 50%)"),
                    ("hsla_alpha", "hsla(120, 100%, 25.1%, 0.5)"),
                    ("hex_rrggbbaa", "#00800080")]:
    case(name, color, square(f'fill="{value}"'), square('fill="#008000" fill-opacity="0.5"'))
case("transparent_keyword", color,
     square('fill="#008000"', '<rect x="10" y="10" width="40" height="40" fill="transparent" '
                              'stroke="transparent"/>'), PLAIN)
RING = doc('<path fill-rule="evenodd" fill="#008000" d="M 10 10 H 50 V 50 H 10 Z M 20 20 H 40 '
           'V 40 H 20 Z"/>')
case("currentcolor_on_stroke", color,
     doc('<g color="#008000"><rect x="15" y="15" width="30" height="30" fill="none" '
         'stroke="currentColor" stroke-width="10"/></g>'), RING)
case("stop_color_current_color", color,
     doc('<linearGradient id="g" color="#008000"><stop offset="0" stop-color="currentColor"/>'
         '<stop offset="1" stop-color="currentColor"/></linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'), PLAIN,
     needs=("gradients",))

# ------------------------------------------------------------------ units
units = "units"
case("percent_of_viewport_width_and_height", units,
     doc('<rect x="10%" y="20%" width="40%" height="60%" fill="#008000"/>', 100, 50),
     doc('<rect x="10" y="10" width="40" height="30" fill="#008000"/>', 100, 50))
case("percent_of_viewbox", units,
     doc('<rect x="25%" y="25%" width="50%" height="50%" fill="#008000"/>', 60, 60,
         'viewBox="0 0 30 30"'),
     doc('<rect x="15" y="15" width="30" height="30" fill="#008000"/>'))
case("percent_radius_is_of_normalized_diagonal", units,
     doc('<circle cx="50%" cy="50%" r="25%" fill="#008000"/>', 80, 40),
     doc(f'<circle cx="40" cy="20" r="{0.25 * ((80 ** 2 + 40 ** 2) / 2) ** 0.5}" '
         'fill="#008000"/>', 80, 40))
case("percent_stroke_width", units,
     doc('<line x1="0" y1="30" x2="60" y2="30" stroke="#008000" stroke-width="20%"/>'),
     doc('<rect x="0" y="24" width="60" height="12" fill="#008000"/>'))
case("absolute_units", units,
     doc('<rect x="0.1in" y="2.54mm" width="30pt" height="1cm" fill="#008000"/>'
         '<rect x="3pc" y="40" width="10" height="10" fill="#008000"/>'),
     doc('<rect x="9.6" y="9.6" width="40" height="37.795" fill="#008000"/>'
         '<rect x="48" y="40" width="10" height="10" fill="#008000"/>'))
case("em_and_ex", units,
     doc('<g font-size="20"><rect x="0.5em" y="1ex" width="2em" height="4ex" '
         'fill="#008000"/></g>'), PLAIN)
case("font_size_percent_and_nested_em", units,
     doc('<g font-size="40px"><g font-size="25%"><rect x="1em" y="1em" width="4em" '
         'height="4em" fill="#008000"/></g></g>'), PLAIN)
case("em_in_stroke_width_inherits_computed", units,
     doc('<g font-size="10" stroke-width="1em" stroke="#008000" fill="none">'
         '<line font-size="40" x1="0" y1="30" x2="60" y2="30"/></g>'),
     doc('<rect x="0" y="25" width="60" height="10" fill="#008000"/>'),
     note="CSS: em is resolved where declared; the inherited value is 10px")
case("nested_svg_percentages_are_of_its_viewport", units,
     doc('<svg x="10" y="10" width="40" height="20"><rect width="100%" height="200%" '
         'fill="#008000" /></svg>'),
     doc('<rect x="10" y="10" width="40" height="20" fill="#008000"/>'), needs=("clip",))

# ------------------------------------------------------------------ shapes
shapes = "shapes"
case("rect_negative_width_not_rendered", shapes,
     square('fill="#008000"', '<rect x="10" y="10" width="-40" height="40" fill="red"/>'),
     PLAIN)
case("rect_missing_height_not_rendered", shapes,
     square('fill="#008000"', '<rect x="0" y="0" width="60" fill="red"/>'), PLAIN)
case("rect_rx_alone_sets_ry", shapes,
     doc('<rect x="10" y="10" width="40" height="40" rx="20" fill="#008000"/>'),
     doc('<circle cx="30" cy="30" r="20" fill="#008000"/>'))
case("rect_radii_clamped_to_half", shapes,
     doc('<rect x="10" y="10" width="40" height="40" rx="100" ry="100" fill="#008000"/>'),
     doc('<circle cx="30" cy="30" r="20" fill="#008000"/>'))
case("rect_negative_rx_is_auto", shapes,
     doc('<rect x="10" y="10" width="40" height="40" rx="-5" ry="20" fill="#008000"/>'),
     doc('<circle cx="30" cy="30" r="20" fill="#008000"/>'))
case("circle_zero_or_negative_r_not_rendered", shapes,
     square('fill="#008000"', '<circle cx="30" cy="30" r="0" stroke="red" stroke-width="20"/>'
                              '<circle cx="30" cy="30" r="-10" fill="red"/>'), PLAIN)
case("ellipse_rx_alone_sets_ry", shapes,
     doc('<ellipse cx="30" cy="30" rx="20" fill="#008000"/>'),
     doc('<circle cx="30" cy="30" r="20" fill="#008000"/>'), note="SVG 2: ry auto")
case("ellipse_auto_radius", shapes,
     doc('<ellipse cx="30" cy="30" rx="auto" ry="20" fill="#008000"/>'),
     doc('<circle cx="30" cy="30" r="20" fill="#008000"/>'), note="SVG 2: rx auto")
case("ellipse_negative_radius_not_rendered", shapes,
     square('fill="#008000"', '<ellipse cx="30" cy="30" rx="-20" ry="20" fill="red"/>'), PLAIN)
case("polyline_odd_coordinate_dropped", shapes,
     doc('<polygon points="10 10 50 10 50 50 10 50 30" fill="#008000"/>'), PLAIN)
case("points_drawn_up_to_the_error", shapes,
     doc('<polygon points="10 10 50 10 50 50 10 50 x 0,0 60,0" fill="#008000"/>'), PLAIN)
case("line_missing_coordinates_are_zero", shapes,
     doc('<line x2="60" stroke="#008000" stroke-width="20" transform="translate(0 30)"/>'),
     doc('<rect x="0" y="20" width="60" height="20" fill="#008000"/>'))

# ------------------------------------------------------------------ structure
structure = "structure"
case("symbol_viewbox_scales_to_use_size", structure,
     doc('<symbol id="s" viewBox="0 0 4 4"><rect width="4" height="4" fill="#008000"/>'
         '</symbol><use href="#s" x="10" y="10" width="40" height="40"/>'), PLAIN)
case("symbol_default_size_is_100_percent", structure,
     doc('<symbol id="s" viewBox="0 0 6 6"><rect x="1" y="1" width="4" height="4" '
         'fill="#008000"/></symbol><use href="#s"/>'), PLAIN)
case("symbol_preserve_aspect_ratio", structure,
     doc('<symbol id="s" viewBox="0 0 10 10" preserveAspectRatio="xMaxYMid meet">'
         '<rect width="10" height="10" fill="#008000"/></symbol>'
         '<use href="#s" x="0" y="10" width="50" height="40"/>'), PLAIN)
case("use_on_nested_svg_overrides_size", structure,
     doc('<defs><svg id="v" viewBox="0 0 2 2" width="10" height="10"><rect width="2" '
         'height="2" fill="#008000"/></svg></defs><use href="#v" x="10" y="10" width="40" '
         'height="40"/>'), PLAIN)
case("nested_svg_clips_to_its_viewport", structure,
     doc('<svg x="10" y="10" width="40" height="40"><rect x="-10" y="-10" width="60" '
         'height="60" fill="#008000"/></svg>'), PLAIN, needs=("clip",))
case("nested_svg_overflow_visible", structure,
     doc('<svg x="20" y="20" width="20" height="20" overflow="visible"><rect x="-10" '
         'y="-10" width="40" height="40" fill="#008000"/></svg>'), PLAIN)
case("use_content_inherits_from_use", structure,
     doc('<defs><rect id="r" x="10" y="10" width="40" height="40"/></defs>'
         '<use href="#r" fill="#008000"/>'), PLAIN)
case("href_beats_xlink_href", structure,
     doc('<defs><rect id="a" x="10" y="10" width="40" height="40" fill="#008000"/>'
         '<rect id="b" width="60" height="60" fill="red"/></defs>'
         '<use href="#a" xlink:href="#b"/>'), PLAIN)
case("switch_system_language", structure,
     doc('<switch><rect systemLanguage="xx" width="60" height="60" fill="red"/>'
         f'<g systemLanguage="en-US,fr">{SQUARE}</g><rect width="60" height="60" '
         'fill="blue"/></switch>'), PLAIN)
case("switch_skips_required_extensions", structure,
     doc('<switch><rect requiredExtensions="http://example.org/x" width="60" height="60" '
         f'fill="red"/>{SQUARE}</switch>'), PLAIN)
case("conditional_attribute_outside_switch", structure,
     square('fill="#008000"', '<rect systemLanguage="xx" width="60" height="60" fill="red"/>'),
     PLAIN)
case("display_none_hides_subtree", structure,
     square('fill="#008000"', '<g style="display: none"><rect width="60" height="60" '
                              'fill="red" style="display: inline"/></g>'), PLAIN)
case("first_duplicate_id_wins", structure,
     doc('<defs><rect id="a" x="10" y="10" width="40" height="40" fill="#008000"/>'
         '<rect id="a" width="60" height="60" fill="red"/></defs><use href="#a"/>'), PLAIN)
case("transform_list_with_commas", structure,
     doc('<rect width="4" height="4" fill="#008000" '
         'transform="translate(10, 10) , scale(10)"/>'), PLAIN)

case("css_transform_property_wins_over_attribute", structure,
     doc('<style>#r { transform: translate(10px, 10px) scale(10) }</style>'
         '<rect id="r" width="4" height="4" fill="#008000" transform="translate(30 30)"/>'),
     PLAIN)
_HALF = '<rect x="20" y="20" width="20" height="20" fill="#008000" transform="scale(2)" '
case("transform_origin_attribute", structure,
     doc(_HALF + 'transform-origin="30 30"/>'), PLAIN, note="CSS Transforms 1")
case("transform_origin_keywords_of_the_viewport", structure,
     doc(_HALF + 'transform-origin="center"/>'), PLAIN, note="CSS Transforms 1")
case("transform_origin_in_a_style_sheet", structure,
     doc('<style>rect { transform-origin: 50% 3em }</style>' + _HALF + 'font-size="10"/>'),
     PLAIN, note="CSS Transforms 1")
case("transform_origin_without_a_transform_moves_nothing", structure,
     doc('<rect x="10" y="10" width="40" height="40" fill="#008000" '
         'transform-origin="100 100"/>'), PLAIN)
case("transform_on_the_root_svg", structure,
     doc('<rect width="4" height="4" fill="#008000"/>', 60, 60,
         'transform="translate(10 10) scale(10)"'), PLAIN, note="SVG 2")

# ------------------------------------------------------------------ recovery
recovery = "recovery"
case("use_cycle_skipped_rest_drawn", recovery,
     doc(f'<g id="a">{SQUARE}<use href="#a"/></g>'), PLAIN)
case("mutual_use_cycle_skipped", recovery,
     doc(f'<g id="a"><use href="#b"/></g><g id="b"><use href="#a"/>{SQUARE}</g>'), PLAIN)
case("use_of_missing_element_skipped", recovery,
     doc(f'<use href="#nothing"/>{SQUARE}'), PLAIN)
case("missing_paint_server_uses_fallback", recovery,
     square('fill="url(#nothing) #008000"'), PLAIN)
case("missing_paint_server_without_fallback_is_none", recovery,
     square('fill="#008000"', '<rect x="10" y="10" width="40" height="40" '
                              'fill="url(#nothing)"/>'), PLAIN)
case("missing_clip_path_ignored", recovery,
     square('fill="#008000" clip-path="url(#nothing)"'), PLAIN)
case("clip_path_to_non_clippath_ignored", recovery,
     square('fill="#008000" clip-path="url(#g)"', body_before='<linearGradient id="g"/>'),
     PLAIN)
case("missing_marker_ignored", recovery,
     doc('<line x1="0" y1="30" x2="60" y2="30" stroke="#008000" stroke-width="20" '
         'marker-end="url(#nothing)"/>'),
     doc('<rect x="0" y="20" width="60" height="20" fill="#008000"/>'))
case("negative_stroke_width_is_invalid", recovery,
     doc('<g stroke-width="20"><line x1="0" y1="30" x2="60" y2="30" stroke="#008000" '
         'stroke-width="-5"/></g>'),
     doc('<rect x="0" y="20" width="60" height="20" fill="#008000"/>'))
case("negative_dasharray_is_invalid", recovery,
     doc('<line x1="0" y1="30" x2="60" y2="30" stroke="#008000" stroke-width="20" '
         'stroke-dasharray="5 -5"/>'),
     doc('<rect x="0" y="20" width="60" height="20" fill="#008000"/>'))
case("gradient_href_cycle", recovery,
     doc('<linearGradient id="a" href="#b"><stop offset="0" stop-color="#008000"/>'
         '<stop offset="1" stop-color="#008000"/></linearGradient>'
         '<linearGradient id="b" href="#a"/>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#b)"/>'), PLAIN,
     needs=("gradients",))

# ------------------------------------------------------------------ painting
painting = "painting"
case("paint_order_stroke_first", painting,
     doc('<rect x="10" y="10" width="40" height="40" fill="#008000" stroke="red" '
         'stroke-width="10" paint-order="stroke"/>'),
     doc('<rect x="5" y="5" width="50" height="50" fill="red"/>' + SQUARE))
case("paint_order_css_property", painting,
     doc('<style>rect { paint-order: stroke fill }</style><rect x="10" y="10" width="40" '
         'height="40" fill="#008000" stroke="red" stroke-width="10"/>'),
     doc('<rect x="5" y="5" width="50" height="50" fill="red"/>' + SQUARE))
case("stroke_linejoin_miter_clip_falls_back_to_miter", painting,
     doc('<rect x="15" y="15" width="30" height="30" fill="none" stroke="#008000" '
         'stroke-width="10" stroke-linejoin="miter-clip"/>'), RING)
case("dasharray_percentages", painting,
     doc('<line x1="0" y1="30" x2="60" y2="30" stroke="#008000" stroke-width="20" '
         'stroke-dasharray="50%"/>', 60, 60, 'viewBox="0 0 60 60"'),
     doc('<rect x="0" y="20" width="30" height="20" fill="#008000"/>'),
     note="50% of the diagonal (60): on 30, off 30")
case("visibility_hidden_child_visible", painting,
     doc(f'<g visibility="hidden"><rect width="60" height="60" fill="red"/>'
         f'<rect x="10" y="10" width="40" height="40" fill="#008000" visibility="visible"/>'
         '</g>'), PLAIN)

# ------------------------------------------------------------------ markers
markers = "markers"
ARROW = ('<marker id="m" markerWidth="20" markerHeight="20" refX="0" refY="10" '
         'markerUnits="userSpaceOnUse" orient="auto">'
         '<path d="M 0 0 L 20 10 L 0 20 Z" fill="#008000"/></marker>')
case("marker_end_orient_auto", markers,
     doc(ARROW + '<line x1="10" y1="10" x2="30" y2="30" stroke="black" stroke-width="2" '
         'marker-end="url(#m)"/>'),
     doc('<line x1="10" y1="10" x2="30" y2="30" stroke="black" stroke-width="2"/>'
         '<path d="M 0 0 L 20 10 L 0 20 Z" fill="#008000" '
         'transform="translate(30 30) rotate(45) translate(0 -10)"/>'))
case("marker_start_auto_start_reverse", markers,
     doc(ARROW.replace('orient="auto"', 'orient="auto-start-reverse"')
         + '<line x1="30" y1="30" x2="55" y2="30" stroke="black" stroke-width="2" '
         'marker-start="url(#m)"/>'),
     doc('<line x1="30" y1="30" x2="55" y2="30" stroke="black" stroke-width="2"/>'
         '<path d="M 0 0 L 20 10 L 0 20 Z" fill="#008000" '
         'transform="translate(30 30) rotate(180) translate(0 -10)"/>'))
DOT = ('<marker id="d" markerWidth="10" markerHeight="10" refX="5" refY="5" '
       'markerUnits="userSpaceOnUse"><rect width="10" height="10" fill="#008000"/></marker>')
case("marker_mid_on_every_inner_vertex", markers,
     doc(DOT + '<polyline points="10 10 30 50 50 10" fill="none" stroke="black" '
         'marker-mid="url(#d)"/>'),
     doc('<polyline points="10 10 30 50 50 10" fill="none" stroke="black"/>'
         '<rect x="25" y="45" width="10" height="10" fill="#008000"/>'))
case("marker_mid_not_inside_an_arc", markers,
     doc(DOT + '<path d="M 10 30 A 20 20 0 0 1 50 30 L 50 50" fill="none" stroke="black" '
         'marker-mid="url(#d)"/>'),
     doc('<path d="M 10 30 A 20 20 0 0 1 50 30 L 50 50" fill="none" stroke="black"/>'
         '<rect x="45" y="25" width="10" height="10" fill="#008000"/>'),
     note="an arc is one segment, however it is drawn")
case("marker_units_stroke_width_scales", markers,
     doc('<marker id="s" markerWidth="4" markerHeight="4" refX="2" refY="2">'
         '<rect width="4" height="4" fill="#008000"/></marker>'
         '<path d="M 30 30 L 31 30" stroke="black" stroke-width="10" '
         'marker-start="url(#s)"/>'),
     doc('<path d="M 30 30 L 31 30" stroke="black" stroke-width="10"/>'
         '<rect x="10" y="10" width="40" height="40" fill="#008000"/>'))
case("marker_not_on_a_path_of_movetos_alone", markers,
     doc(SQUARE + '<marker id="r" markerWidth="20" markerHeight="20" refX="10" refY="10" '
         'markerUnits="userSpaceOnUse"><rect width="20" height="20" fill="red"/></marker>'
         '<path d="M 30 30 M 40 40" stroke="black" marker-start="url(#r)" '
         'marker-end="url(#r)"/>'), PLAIN,
     note="markers mark the vertices of drawn segments; a moveto draws none")
case("marker_viewbox_and_ref_point", markers,
     doc('<marker id="v" viewBox="0 0 2 2" markerWidth="40" markerHeight="40" refX="1" '
         'refY="1" markerUnits="userSpaceOnUse"><rect width="2" height="2" fill="#008000"/>'
         '</marker><line x1="30" y1="30" x2="30" y2="45" stroke="none" '
         'marker-start="url(#v)"/>'), PLAIN)
case("marker_on_closed_path_start_uses_bisector", markers,
     doc(ARROW + '<path d="M 30 10 L 50 50 L 10 50 Z" fill="none" stroke="black" '
         'marker-start="url(#m)"/>'),
     doc('<path d="M 30 10 L 50 50 L 10 50 Z" fill="none" stroke="black"/>'
         '<path d="M 0 0 L 20 10 L 0 20 Z" fill="#008000" '
         'transform="translate(30 10) rotate(0) translate(0 -10)"/>'),
     note="in: 10,50 -> 30,10 (-63.4 deg); out: 30,10 -> 50,50 (63.4 deg); bisector 0")
case("marker_fixed_orient_angle", markers,
     doc(ARROW.replace('orient="auto"', 'orient="90deg"')
         + '<line x1="10" y1="10" x2="50" y2="10" stroke="black" stroke-width="2" '
         'marker-end="url(#m)"/>'),
     doc('<line x1="10" y1="10" x2="50" y2="10" stroke="black" stroke-width="2"/>'
         '<path d="M 0 0 L 20 10 L 0 20 Z" fill="#008000" '
         'transform="translate(50 10) rotate(90) translate(0 -10)"/>'))
case("marker_shorthand_in_css", markers,
     doc('<style>polyline { marker: url(#d) }</style>' + DOT
         + '<polyline points="10 10 30 10 50 10" fill="none" stroke="black"/>'),
     doc('<polyline points="10 10 30 10 50 10" fill="none" stroke="black"/>'
         '<rect x="5" y="5" width="10" height="10" fill="#008000"/>'
         '<rect x="25" y="5" width="10" height="10" fill="#008000"/>'
         '<rect x="45" y="5" width="10" height="10" fill="#008000"/>'))
case("marker_content_clipped_to_viewport", markers,
     doc('<marker id="c" markerWidth="10" markerHeight="10" markerUnits="userSpaceOnUse">'
         '<rect x="-20" y="-20" width="50" height="50" fill="#008000"/></marker>'
         '<line x1="20" y1="20" x2="40" y2="20" stroke="none" marker-start="url(#c)"/>'),
     doc('<rect x="20" y="20" width="10" height="10" fill="#008000"/>'), needs=("clip",))
case("paint_order_markers_below_stroke", markers,
     doc(DOT + '<line x1="10" y1="30" x2="50" y2="30" stroke="#00f" stroke-width="20" '
         'marker-end="url(#d)" paint-order="markers stroke"/>'),
     doc('<line x1="10" y1="30" x2="50" y2="30" stroke="#00f" stroke-width="20"/>'
         '<rect x="50" y="25" width="5" height="10" fill="#008000"/>'))
case("context_fill_in_marker", markers,
     doc('<marker id="k" markerWidth="10" markerHeight="10" refX="5" refY="5" '
         'markerUnits="userSpaceOnUse"><rect width="10" height="10" fill="context-stroke"/>'
         '</marker><line x1="10" y1="30" x2="50" y2="30" stroke="#008000" stroke-width="2" '
         'marker-end="url(#k)"/>'),
     doc('<line x1="10" y1="30" x2="50" y2="30" stroke="#008000" stroke-width="2"/>'
         '<rect x="45" y="25" width="10" height="10" fill="#008000"/>'))

# ------------------------------------------------------------------ paint servers
servers = "paint-servers"
need = ("gradients",)
STOPS = '<stop offset="0" stop-color="#0000ff"/><stop offset="1" stop-color="#ff0000"/>'
USER_GRADIENT = ('<linearGradient id="u" gradientUnits="userSpaceOnUse" x1="10" y1="0" x2="50" '
                 f'y2="0">{STOPS}</linearGradient>')
case("linear_object_bounding_box_default", servers,
     doc(f'<linearGradient id="g">{STOPS}</linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     doc(USER_GRADIENT + '<rect x="10" y="10" width="40" height="40" fill="url(#u)"/>'),
     needs=need)
case("linear_href_inherits_stops_and_attributes", servers,
     doc(f'<linearGradient id="base" x1="0" x2="1">{STOPS}</linearGradient>'
         '<linearGradient id="g" href="#base"/>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     doc(USER_GRADIENT + '<rect x="10" y="10" width="40" height="40" fill="url(#u)"/>'),
     needs=need)
case("radial_inherits_units_from_linear", servers,
     doc(f'<linearGradient id="base" gradientUnits="userSpaceOnUse">{STOPS}</linearGradient>'
         '<radialGradient id="g" href="#base" cx="30" cy="30" r="20"/>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     doc(f'<radialGradient id="u" gradientUnits="userSpaceOnUse" cx="30" cy="30" r="20">'
         f'{STOPS}</radialGradient><rect x="10" y="10" width="40" height="40" fill="url(#u)"/>'),
     needs=need)
case("gradient_transform_rotates", servers,
     doc(f'<linearGradient id="g" gradientTransform="rotate(90 0.5 0.5)">{STOPS}'
         '</linearGradient><rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     doc('<linearGradient id="u" gradientUnits="userSpaceOnUse" x1="0" y1="10" x2="0" y2="50">'
         f'{STOPS}</linearGradient><rect x="10" y="10" width="40" height="40" '
         'fill="url(#u)"/>'), needs=need)
case("single_stop_is_flat", servers,
     doc('<linearGradient id="g"><stop offset="0.5" stop-color="#008000"/></linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'), PLAIN)
case("no_stops_paints_nothing", servers,
     square('fill="#008000"', '<linearGradient id="g"/><rect x="10" y="10" width="40" '
                              'height="40" fill="url(#g) red"/>'), PLAIN)
case("stop_offsets_clamped_and_monotonic", servers,
     doc('<linearGradient id="g"><stop offset="-1" stop-color="#008000"/><stop offset="2" '
         'stop-color="#008000"/><stop offset="0.5" stop-color="red"/></linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     PLAIN, needs=need, note="offsets become 0, 1, 1: red only at t >= 1, past the rect")
case("stop_opacity_and_fill_opacity_multiply", servers,
     doc('<linearGradient id="g"><stop offset="0" stop-color="#008000" stop-opacity="0.5"/>'
         '<stop offset="1" stop-color="#008000" stop-opacity="0.5"/></linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)" fill-opacity="0.5"/>'),
     square('fill="#008000" fill-opacity="0.25"'), needs=need)
case("radial_zero_radius_is_last_stop", servers,
     doc(f'<radialGradient id="g" r="0">{STOPS}</radialGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     square('fill="#ff0000"'))
case("gradient_on_zero_height_box_paints_nothing", servers,
     doc(f'<linearGradient id="g">{STOPS}</linearGradient>'
         '<line x1="10" y1="30" x2="50" y2="30" stroke="url(#g)" stroke-width="20"/>'),
     doc(''), note="objectBoundingBox of a horizontal line has no height: no gradient")
# Browsers take a server that cannot paint the shape for an invalid one: the
# fallback colour applies (a gradient without stops is valid: see above).
case("gradient_on_zero_height_box_uses_the_fallback", servers,
     doc(f'<linearGradient id="g">{STOPS}</linearGradient>'
         '<line x1="10" y1="30" x2="50" y2="30" stroke="url(#g) #008000" stroke-width="40"/>'),
     PLAIN)
case("zero_size_pattern_uses_the_fallback", servers,
     square('fill="url(#p) #008000"', body_before='<pattern id="p" width="0" height="10" '
            'patternUnits="userSpaceOnUse"><rect width="10" height="10" fill="red"/></pattern>'),
     PLAIN)
case("pattern_without_content_uses_the_fallback", servers,
     square('fill="url(#p) #008000"', body_before='<pattern id="p" width="10" height="10" '
            'patternUnits="userSpaceOnUse"/>'), PLAIN)
case("spread_reflect", servers,
     doc(f'<linearGradient id="g" x2="0.5" spreadMethod="reflect">{STOPS}</linearGradient>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#g)"/>'),
     doc('<linearGradient id="u" gradientUnits="userSpaceOnUse" x1="10" x2="30">'
         '<stop offset="0" stop-color="#0000ff"/><stop offset="1" stop-color="#ff0000"/>'
         '</linearGradient><linearGradient id="v" gradientUnits="userSpaceOnUse" x1="50" '
         'x2="30"><stop offset="0" stop-color="#0000ff"/><stop offset="1" stop-color="#ff0000"/>'
         '</linearGradient><rect x="10" y="10" width="20" height="40" fill="url(#u)"/>'
         '<rect x="30" y="10" width="20" height="40" fill="url(#v)"/>'), needs=need)
case("gradient_on_stroke_uses_fill_box", servers,
     doc(f'<linearGradient id="g">{STOPS}</linearGradient>'
         '<rect x="20" y="20" width="20" height="20" fill="none" stroke="url(#g)" '
         'stroke-width="20"/>'),
     doc('<linearGradient id="u" gradientUnits="userSpaceOnUse" x1="20" x2="40">'
         f'{STOPS}</linearGradient><rect x="10" y="10" width="40" height="40" '
         'fill="url(#u)"/>'), needs=need)
case("pattern_fallback_not_used_for_valid_pattern", servers,
     doc('<pattern id="p" width="10" height="10" patternUnits="userSpaceOnUse">'
         '<rect width="10" height="10" fill="#008000"/></pattern>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#p) red"/>'), PLAIN,
     needs=("clip",))
CHECKER = ('<path fill="#008000" d="M 10 10 h 10 v 10 h -10 z M 30 10 h 10 v 10 h -10 z '
           'M 20 20 h 10 v 10 h -10 z M 40 20 h 10 v 10 h -10 z M 10 30 h 10 v 10 h -10 z '
           'M 30 30 h 10 v 10 h -10 z M 20 40 h 10 v 10 h -10 z M 40 40 h 10 v 10 h -10 z"/>')
TILE = '<rect width="10" height="10" fill="#008000"/><rect x="10" y="10" width="10" height="10" fill="#008000"/>'
case("pattern_user_space_tiles", servers,
     doc(f'<pattern id="p" x="10" y="10" width="20" height="20" patternUnits="userSpaceOnUse">'
         f'{TILE}</pattern><rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'),
     doc(CHECKER), needs=("clip",))
case("pattern_object_bounding_box_units", servers,
     doc(f'<pattern id="p" width="0.5" height="0.5">{TILE}</pattern>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'),
     doc(CHECKER), needs=("clip",), note="tile 20 x 20 at the box's corner (x, y default 0)")
case("pattern_content_units", servers,
     doc('<pattern id="p" width="0.5" height="0.5" patternContentUnits="objectBoundingBox">'
         '<rect width="0.25" height="0.25" fill="#008000"/><rect x="0.25" y="0.25" '
         'width="0.25" height="0.25" fill="#008000"/></pattern>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'), doc(CHECKER),
     needs=("clip",))
case("pattern_viewbox", servers,
     doc('<pattern id="p" width="0.5" height="0.5" viewBox="0 0 2 2"><rect width="1" '
         'height="1" fill="#008000"/><rect x="1" y="1" width="1" height="1" fill="#008000"/>'
         '</pattern><rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'),
     doc(CHECKER), needs=("clip",))
case("pattern_href_and_transform", servers,
     doc(f'<pattern id="base" width="20" height="20" patternUnits="userSpaceOnUse">{TILE}'
         '</pattern><pattern id="p" href="#base" patternTransform="translate(10 10)"/>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'),
     doc(CHECKER), needs=("clip",))
case("pattern_on_stroke", servers,
     doc('<pattern id="p" width="60" height="60" patternUnits="userSpaceOnUse">'
         '<rect width="60" height="60" fill="#008000"/></pattern>'
         '<rect x="15" y="15" width="30" height="30" fill="none" stroke="url(#p)" '
         'stroke-width="10"/>'), RING, needs=("clip",))
case("pattern_tile_content_clipped", servers,
     doc('<pattern id="p" width="20" height="20" patternUnits="userSpaceOnUse" x="10" y="10">'
         '<rect width="10" height="30" fill="#008000"/></pattern>'
         '<rect x="10" y="10" width="40" height="40" fill="url(#p)"/>'),
     doc('<path fill="#008000" d="M 10 10 h 10 v 40 h -10 z M 30 10 h 10 v 40 h -10 z"/>'),
     needs=("clip",), note="each tile is clipped to its 20 x 20 rect")

# ------------------------------------------------------------------ masking
masking = "masking"
case("clip_path_basic", masking,
     doc('<clipPath id="c"><rect x="10" y="10" width="40" height="40"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'), PLAIN,
     needs=("clip",))
case("clip_path_units_object_bounding_box", masking,
     doc('<clipPath id="c" clipPathUnits="objectBoundingBox"><rect x="0.25" y="0.25" '
         'width="0.5" height="0.5"/></clipPath>'
         '<rect x="-10" y="-10" width="80" height="80" fill="#008000" clip-path="url(#c)"/>'),
     PLAIN, needs=("clip",))
case("clip_rule_evenodd", masking,
     doc('<clipPath id="c"><path clip-rule="evenodd" d="M 0 0 H 60 V 60 H 0 Z M 10 10 H 50 '
         'V 50 H 10 Z"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'),
     doc('<path fill-rule="evenodd" d="M 0 0 H 60 V 60 H 0 Z M 10 10 H 50 V 50 H 10 Z" '
         'fill="#008000"/>'), needs=("clip",))
case("clip_path_union_of_children", masking,
     doc('<clipPath id="c"><rect x="10" y="10" width="20" height="40"/>'
         '<rect x="30" y="10" width="20" height="40"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'), PLAIN,
     needs=("clip", "layer"))
case("clip_path_on_clip_path_intersects", masking,
     doc('<clipPath id="a"><rect x="10" y="0" width="40" height="60"/></clipPath>'
         '<clipPath id="c" clip-path="url(#a)"><rect x="0" y="10" width="60" height="40"/>'
         '</clipPath><rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'),
     PLAIN, needs=("clip",))
case("clip_path_transform_and_child_transform", masking,
     doc('<clipPath id="c" transform="translate(10 10)"><rect width="20" height="20" '
         'transform="scale(2)"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'), PLAIN,
     needs=("clip",))
case("clip_path_hidden_child_contributes_nothing", masking,
     doc('<clipPath id="c"><rect x="10" y="10" width="40" height="40"/>'
         '<rect width="60" height="10" visibility="hidden"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'), PLAIN,
     needs=("clip",))
case("empty_clip_path_clips_everything", masking,
     square('fill="#008000"', '<clipPath id="c"/><rect width="60" height="60" fill="red" '
                              'clip-path="url(#c)"/>'), PLAIN)
# A reference that closes a cycle is dropped (browsers break resource cycles
# so): the element inside draws as if it had no such reference.
case("self_recursive_clip_path_reference_ignored", masking,
     doc('<clipPath id="c" clip-path="url(#c)"><rect x="10" y="10" width="40" height="40"/>'
         '</clipPath><rect width="60" height="60" fill="#008000" clip-path="url(#c)"/>'), PLAIN)
case("mutually_recursive_clip_paths_intersect_once", masking,
     doc('<clipPath id="a" clip-path="url(#b)"><rect x="10" width="40" height="60"/></clipPath>'
         '<clipPath id="b" clip-path="url(#a)"><rect y="10" width="60" height="40"/></clipPath>'
         '<rect width="60" height="60" fill="#008000" clip-path="url(#a)"/>'), PLAIN)
case("mask_child_referencing_its_mask_draws_unmasked", masking,
     doc('<mask id="m"><rect x="10" y="10" width="40" height="40" fill="white" '
         'mask="url(#m)"/></mask><rect width="60" height="60" fill="#008000" mask="url(#m)"/>'),
     PLAIN)
case("clip_path_css_circle", masking,
     doc('<rect x="10" y="10" width="40" height="40" fill="#008000" '
         'style="clip-path: circle(40%)"/>'),
     doc('<circle cx="30" cy="30" r="16" fill="#008000"/>'), needs=("clip",),
     note="40% of the box's normalized diagonal (40)")
case("clip_path_css_inset_and_polygon", masking,
     doc('<rect width="60" height="60" fill="#008000" style="clip-path: inset(10px 10px 30px)"/>'
         '<rect width="60" height="60" fill="#008000" '
         'style="clip-path: polygon(10px 30px, 50px 30px, 50px 50px, 10px 50px)"/>'), PLAIN,
     needs=("clip",))
case("mask_luminance_white_and_black", masking,
     doc('<mask id="m" maskUnits="userSpaceOnUse" x="0" y="0" width="60" height="60">'
         '<rect width="60" height="60" fill="black"/>'
         '<rect x="10" y="10" width="40" height="40" fill="white"/></mask>'
         '<rect width="60" height="60" fill="#008000" mask="url(#m)"/>'), PLAIN,
     needs=("layer",))
case("mask_default_region_is_bbox_plus_ten_percent", masking,
     doc('<mask id="m"><rect x="-100" y="-100" width="300" height="300" fill="white"/></mask>'
         '<rect x="15" y="15" width="30" height="30" fill="#008000" stroke="#008000" '
         'stroke-width="20" mask="url(#m)"/>'),
     doc('<rect x="12" y="12" width="36" height="36" fill="#008000"/>'), needs=("layer",),
     note="the region: 30 x 30 box grown 10% each way, 12..48")
case("mask_type_alpha", masking,
     doc('<mask id="m" mask-type="alpha" maskUnits="userSpaceOnUse" x="0" y="0" width="60" '
         'height="60"><rect x="10" y="10" width="40" height="40" fill="black"/></mask>'
         '<rect width="60" height="60" fill="#008000" mask="url(#m)"/>'), PLAIN,
     needs=("layer",))
case("mask_with_opacity_content", masking,
     doc('<mask id="m" maskUnits="userSpaceOnUse" x="0" y="0" width="60" height="60">'
         '<rect x="10" y="10" width="40" height="40" fill="white" fill-opacity="0.5"/></mask>'
         '<rect width="60" height="60" fill="#008000" mask="url(#m)"/>'),
     square('fill="#008000" fill-opacity="0.5"'), needs=("layer",))

# ------------------------------------------------------------------ compositing
compositing = "compositing"
case("group_opacity_is_one_layer", compositing,
     doc('<g opacity="0.5"><rect x="10" y="10" width="30" height="40" fill="#008000"/>'
         '<rect x="20" y="10" width="30" height="40" fill="#008000"/></g>'),
     square('fill="#008000" fill-opacity="0.5"'))
case("opacity_on_shape_with_fill_and_stroke", compositing,
     doc('<rect x="15" y="15" width="30" height="30" fill="#008000" stroke="#008000" '
         'stroke-width="10" opacity="0.5"/>'),
     square('fill="#008000" fill-opacity="0.5"'))
case("mix_blend_mode_multiply", compositing,
     doc('<rect width="60" height="60" fill="#ffff00"/><rect x="10" y="10" width="40" '
         'height="40" fill="#00ffff" style="mix-blend-mode: multiply"/>'),
     doc('<rect width="60" height="60" fill="#ffff00"/>'
         '<rect x="10" y="10" width="40" height="40" fill="#00ff00"/>'), needs=("layer",))
case("isolation_isolate_keeps_blend_inside", compositing,
     doc('<rect width="60" height="60" fill="#ffff00"/><g style="isolation: isolate">'
         '<rect x="10" y="10" width="40" height="40" fill="#00ffff" '
         'style="mix-blend-mode: multiply"/></g>'),
     doc('<rect width="60" height="60" fill="#ffff00"/>'
         '<rect x="10" y="10" width="40" height="40" fill="#00ffff"/>'),
     note="the group's backdrop is transparent: multiply over nothing is the colour "
          "(a renderer that blends with what is below the group fails)")
case("group_blend_mode_screen", compositing,
     doc('<rect width="60" height="60" fill="#800000"/><g style="mix-blend-mode: screen">'
         '<rect x="10" y="10" width="40" height="40" fill="#008000"/></g>'),
     doc('<rect width="60" height="60" fill="#800000"/>'
         '<rect x="10" y="10" width="40" height="40" fill="#808000"/>'), needs=("layer",))
