"""The CSS cascade of an SVG document, by tinycss2 and cssselect2.

tinycss2 parses the ``<style>`` sheets and ``style`` attributes; cssselect2
matches each rule's selectors (any CSS 3 selector: ``g#g1 * rect``,
attribute selectors, ``:first-child``, ``:not()``) against the tree, with
their specificity.  Each element's declared values then come from, lowest
priority first (SVG 2, "Presentation attributes"; CSS Cascade 4):

``@media`` rules apply when their query list holds for a screen; other
at-rules are reported and skipped.

1. presentation attributes (``fill="red"``), as author rules of specificity
   zero that precede every style sheet;
2. style sheet rules, by specificity, then by order in the document;
3. the ``style`` attribute;
4. ``!important`` declarations of the sheets, by specificity and order;
5. ``!important`` declarations of the ``style`` attribute.

An invalid declaration (values.py) is dropped, so the one below it applies.
Inheritance is not done here: style.py computes values along the rendered
tree, since a ``use`` instance inherits from the ``use``, not from where
its content is defined, while selectors match the content where it is
defined (SVG 2, "The use element").
"""

from __future__ import annotations

from xml.etree import ElementTree as ET

import cssselect2
import tinycss2

from .guard import local
from .report import Report
from .values import CSS_ONLY, INVALID, PROPERTIES, SHORTHANDS, parse_declaration

_NO_DECLARATIONS: dict = {}


class Cascade:
    """The declared (cascaded, not yet inherited) values of every element."""

    def __init__(self, root: ET.Element, report: Report):
        self.report = report
        self.matcher = self._style_sheets(root)
        self.declared: dict[int, dict] = {}
        wrapper = cssselect2.ElementWrapper.from_xml_root(root)
        for w in wrapper.iter_subtree():
            values = self._cascade(w)
            if values:
                self.declared[id(w.etree_element)] = values

    def of(self, el: ET.Element) -> dict:
        return self.declared.get(id(el), _NO_DECLARATIONS)

    # ------------------------------------------------------------ sheets

    def _style_sheets(self, root: ET.Element):
        """A Matcher of every rule of the document's ``<style>`` elements
        (None without any)."""
        matcher = cssselect2.Matcher()
        count = 0
        for el in root.iter():
            if local(el.tag) != "style" or (el.get("type") or "text/css").strip() != "text/css":
                continue
            rules = tinycss2.parse_stylesheet("".join(el.itertext()), skip_comments=True,
                                              skip_whitespace=True)
            count += self._add_rules(matcher, rules)
        return matcher if count else None

    def _add_rules(self, matcher, rules) -> int:
        count = 0
        for rule in rules:
            if rule.type == "at-rule":
                if rule.lower_at_keyword == "media" and rule.content is not None:
                    if _for_the_screen(rule.prelude):
                        count += self._add_rules(matcher, tinycss2.parse_rule_list(
                            rule.content, skip_comments=True, skip_whitespace=True))
                else:
                    self.report.add(f"CSS @{rule.lower_at_keyword} rule")
                continue
            if rule.type != "qualified-rule":
                continue  # a parse error: CSS skips the rule
            declarations = _declarations(rule.content)
            try:
                selectors = cssselect2.compile_selector_list(rule.prelude)
            except cssselect2.SelectorError:
                continue  # CSS drops a rule whose selector it cannot read
            for selector in selectors:
                if selector.pseudo_element is None:
                    matcher.add_selector(selector, declarations)
                    count += 1
        return count

    # ------------------------------------------------------------ cascade

    def _cascade(self, wrapper) -> dict:
        el = wrapper.etree_element
        values: dict = {}
        for name, text in el.attrib.items():
            if name in PROPERTIES and name not in CSS_ONLY:
                _set(values, name, text)
        rules = sorted(self.matcher.match(wrapper), key=lambda r: (r[0], r[1])) \
            if self.matcher is not None else []
        style = _declarations(tinycss2.parse_component_value_list(el.get("style") or ""))
        for important in (False, True):
            for _specificity, _order, _pseudo, declarations in rules:
                for name, text, weight in declarations:
                    if weight == important:
                        _set(values, name, text)
            for name, text, weight in style:
                if weight == important:
                    _set(values, name, text)
        return values


def _for_the_screen(prelude) -> bool:
    """Whether an @media query list holds for a screen: a query holds when
    its media type is all or screen (or none), "not" reversing it; media
    features (min-width, ...) are not evaluated, and hold."""
    text = tinycss2.serialize(prelude).strip().lower()
    for query in (text.split(",") if text else ["all"]):
        words = query.replace("(", " (").split()
        negated = bool(words) and words[0] == "not"
        words = words[1:] if negated or (words and words[0] == "only") else words
        kind = words[0] if words and not words[0].startswith("(") else "all"
        if (kind in ("all", "screen")) != negated:
            return True
    return False


def _declarations(tokens) -> list[tuple[str, str, bool]]:
    """(name, value text, important) of a declaration block's declarations."""
    out = []
    for decl in tinycss2.parse_declaration_list(tokens, skip_comments=True,
                                                skip_whitespace=True):
        if decl.type == "declaration":
            out.append((decl.lower_name, tinycss2.serialize(decl.value).strip(),
                        decl.important))
    return out


def _set(values: dict, name: str, text: str) -> None:
    """Apply one declaration (later calls win); invalid ones are dropped."""
    for longhand in SHORTHANDS.get(name, (name,)):
        value = parse_declaration(longhand, text)
        if value is not INVALID:
            values[longhand] = value
