"""The guarded XML parse: SVG documents come from strangers.

pyexpat reads the bytes with the guards below, and each refusal stops the
parse at once, so a refused document costs only the bytes read up to the
problem:

- ``<!ENTITY>`` declarations and external entities are refused (the
  "billion laughs" expansion bomb, and file disclosure);
- the parse stops as soon as the document passes MAX_ELEMENTS elements or
  MAX_DEPTH levels of nesting;
- ``check_expansion`` then follows every ``use``, memoized, to count the
  document *as expanded*: a chain of ``use`` that multiplies (10 uses of 10
  uses of ... a path) or nests deeper than MAX_DEPTH is refused before
  anything is expanded.  A ``use`` that refers back to one of its own
  ancestors is not refused here: it counts as nothing, and the converter
  skips it with a warning and draws the rest, as browsers do.

A document is refused only when it is not SVG at all (not XML, another root
element) or when a guard trips.  Also here, as facts of the tree: ids,
references, and SVG's conditional processing attributes.
"""

from __future__ import annotations

import os
import xml.parsers.expat as expat
from xml.etree import ElementTree as ET

from ..checks import MAX_INPUT_BYTES, read_limited

#: Most elements a document may have, counted after ``use`` expansion.
MAX_ELEMENTS = 50_000
#: Deepest element nesting, counted after ``use`` expansion (real files stay
#: under 30; the converter walks the tree recursively).
MAX_DEPTH = 128
#: Largest input, in bytes (the same for scenes).
MAX_BYTES = MAX_INPUT_BYTES

SVG_NS = "http://www.w3.org/2000/svg"
XLINK_HREF = "{http://www.w3.org/1999/xlink}href"


def read_source(svg) -> tuple[bytes, str]:
    """(document bytes, a name for messages) of SVG text, bytes or a file path."""
    if isinstance(svg, (bytes, bytearray, memoryview)):
        data, name = bytes(svg), "SVG document"
    elif isinstance(svg, str) and ("<" in svg or not svg.strip()):  # text, not a file name
        data, name = svg.encode("utf-8"), "SVG document"
    elif isinstance(svg, (str, os.PathLike)):
        name = os.fspath(svg)
        data = read_limited(name, MAX_BYTES)
    else:
        raise TypeError(f"render_svg: expected SVG text, bytes or a file path, "
                        f"got {type(svg).__name__}")
    if len(data) > MAX_BYTES:
        raise ValueError(f"{name}: over the limit of {MAX_BYTES >> 20} MiB")
    if not data.strip():
        raise ValueError(f"{name}: empty document (no XML at all)")
    return data, name


class _Refused(Exception):
    """Raised inside expat handlers to stop the parse."""


def parse_xml(data: bytes, name: str = "SVG document") -> ET.Element:
    """The document as an ElementTree, parsed with the guards above."""
    builder = ET.TreeBuilder()
    parser = expat.ParserCreate(namespace_separator="}")
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    depth = count = 0

    def start(tag, attrs):
        nonlocal depth, count
        depth += 1
        count += 1
        if depth > MAX_DEPTH:
            raise _Refused(f"elements nested more than {MAX_DEPTH} deep")
        if count > MAX_ELEMENTS:
            raise _Refused(f"more than {MAX_ELEMENTS} elements")
        builder.start(_clark(tag), {_clark(k): v for k, v in attrs.items()})

    def end(tag):
        nonlocal depth
        depth -= 1
        builder.end(_clark(tag))

    def entity_declaration(entity_name, *_):
        raise _Refused(f"XML entity declarations are refused (<!ENTITY {entity_name} ...>: "
                       "entity expansion is how 'billion laughs' bombs work)")

    def external_entity(*_):
        raise _Refused("external XML entities are refused")

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parser.CharacterDataHandler = builder.data
    parser.EntityDeclHandler = entity_declaration
    parser.ExternalEntityRefHandler = external_entity
    try:
        parser.Parse(data, True)
    except _Refused as exc:
        raise ValueError(f"{name}: refused: {exc}") from None
    except expat.ExpatError as exc:
        raise ValueError(f"{name}: not well-formed XML: {expat.ErrorString(exc.code)} "
                         f"(line {exc.lineno}, column {exc.offset + 1})") from None
    root = builder.close()
    if local(root.tag) != "svg":
        raise ValueError(f"{name}: the root element is <{root.tag}>, not <svg>")
    return root


def _clark(name: str) -> str:
    """expat's "ns}local" to ElementTree's "{ns}local"."""
    return "{" + name if "}" in name else name


def local(tag) -> str | None:
    """The SVG element name of a tag, None for another namespace's element
    (and for comments and processing instructions)."""
    if not isinstance(tag, str):
        return None
    if tag.startswith("{"):
        ns, _, name = tag[1:].partition("}")
        return name if ns == SVG_NS else None
    return tag  # no namespace: read as SVG, as browsers do for .svg files


def href(el: ET.Element) -> str | None:
    """The element's reference (SVG 2's ``href`` wins over ``xlink:href``)."""
    value = el.get("href")
    return el.get(XLINK_HREF) if value is None else value


def local_id(reference: str | None) -> str | None:
    """The id of a same-document reference "#id" (None for anything else)."""
    if reference is None:
        return None
    reference = reference.strip()
    return reference[1:] if reference.startswith("#") and len(reference) > 1 else None


def id_map(root: ET.Element) -> dict[str, ET.Element]:
    """Elements by id; the first of duplicates wins, as getElementById's."""
    ids: dict[str, ET.Element] = {}
    for el in root.iter():
        key = el.get("id")
        if key and key not in ids:
            ids[key] = el
    return ids


#: The user's language, for systemLanguage.
LANGUAGE = "en"


def conditions_hold(el: ET.Element) -> bool:
    """SVG's conditional processing: no extension is supported, every
    feature string is (SVG 2 dropped requiredFeatures), and the user's
    language is LANGUAGE."""
    if el.get("requiredExtensions") is not None:
        return False
    languages = el.get("systemLanguage")
    if languages is not None:
        tags = [t.strip().lower() for t in languages.split(",")]
        return any(t == LANGUAGE or t.startswith(LANGUAGE + "-") for t in tags)
    return True


def check_expansion(root: ET.Element, ids: dict[str, ET.Element], name: str) -> None:
    """Refuse documents whose ``use`` expansion is too large or too deep.

    size(el) = 1 + sizes of its children + (for a use) size of what it
    references; depth likewise.  Memoized, so the work is linear in the
    document even when the expansion is exponential; sizes saturate at the
    limit.  A reference back to an element being measured (a cycle) counts
    as nothing: the converter does not draw it.
    """
    memo: dict[int, tuple[int, int]] = {}
    active: set[int] = set()

    def too_deep():
        return ValueError(f"{name}: refused: elements nested more than {MAX_DEPTH} deep "
                          "once <use> references are expanded")

    def measure(el: ET.Element, level: int) -> tuple[int, int]:
        key = id(el)
        if key in memo:
            return memo[key]
        if level > MAX_DEPTH:
            raise too_deep()
        active.add(key)
        size, depth = 1, 1
        parts = list(el)
        if local(el.tag) == "use":
            target = ids.get(local_id(href(el)) or "")
            if target is not None and id(target) not in active:
                parts.append(target)
        for part in parts:
            s, d = measure(part, level + 1)
            size, depth = min(size + s, MAX_ELEMENTS + 1), max(depth, d + 1)
            if level + depth - 1 > MAX_DEPTH:  # also when d came from the memo
                raise too_deep()
        active.discard(key)
        if size > MAX_ELEMENTS:
            raise ValueError(f"{name}: refused: more than {MAX_ELEMENTS} elements once <use> "
                             "references are expanded (a 'use' bomb?)")
        memo[key] = (size, depth)
        return size, depth

    measure(root, 1)
