"""What an SVG would expand to, counted before svgelements expands it (issue 19, part 2, item 1).

An SVG ``<use href="#id">`` copies the element it names; ``<use>`` elements inside the copied
element copy again, so eight nested levels of ten ``<use>`` make 10⁸ elements out of 3 kB — and
svgelements expands them all while it parses (its ``semiparse``), recursively. This module reads
the XML once with the standard library's parser (no DOCTYPE or ENTITY reaches it: the caller
refuses those first), counts for every element what it expands to, with memoisation — the
elements, the numbers in its geometry (``d``, ``points``) and the nesting depth, a ``<use>``
counting its target's again — and refuses, naming the bound, before anything is expanded:

* more than :data:`MAX_SVG_ELEMENTS` elements in the file, or nested deeper than
  :data:`MAX_SVG_DEPTH` (svgelements recurses once per level);
* a ``<use>`` that refers, directly or through others, to itself or to an element that
  contains it (svgelements would recurse until Python's limit);
* more than :data:`MAX_SVG_ELEMENTS` elements, more than :data:`MAX_SVG_NUMBERS` numbers in
  the geometry or a depth past :data:`MAX_SVG_DEPTH` once every ``<use>`` is expanded.

The lookup of a reference follows svgelements' own: the ``href`` (or ``xlink:href``) without its
first character names an ``id``; the last element with that ``id`` wins.
"""

from __future__ import annotations

import re
from collections.abc import Iterator
from typing import Any
from xml.etree import ElementTree

__all__ = ["MAX_SVG_DEPTH", "MAX_SVG_ELEMENTS", "MAX_SVG_NUMBERS", "check_svg_expansion"]

#: Most elements an SVG may hold, ``<use>`` copies counted (a drawn outline has a few dozen).
MAX_SVG_ELEMENTS = 10_000
#: Deepest nesting of elements, ``<use>`` copies counted.
MAX_SVG_DEPTH = 64
#: Most numbers in the geometry attributes (``d``, ``points``), ``<use>`` copies counted: eight
#: per vertex of the largest outline read (:data:`~boomsim.models.bet.outline_io.MAX_VERTICES`).
MAX_SVG_NUMBERS = 160_000

_NUMBER = re.compile(rb"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?")
_HREFS = ("href", "{http://www.w3.org/1999/xlink}href")


def _local(tag: object) -> str:
    return tag.rsplit("}", 1)[-1] if isinstance(tag, str) else ""


def _numbers(element: ElementTree.Element) -> int:
    n = 0
    for key in ("d", "points"):
        value = element.get(key)
        if value:
            n += len(_NUMBER.findall(value.encode("utf-8", "replace")))
    return n


def _events(data: bytes) -> Iterator[tuple[str, Any]]:
    """``(event, element)`` of the XML, fed to the parser 64 kB at a time."""
    parser: ElementTree.XMLPullParser = ElementTree.XMLPullParser(events=("start", "end"))
    for start in range(0, len(data), 1 << 16):
        parser.feed(data[start : start + (1 << 16)])
        yield from parser.read_events()  # type: ignore[misc]
    parser.close()
    yield from parser.read_events()  # type: ignore[misc]


def _read_tree(data: bytes, error: type[Exception]) -> ElementTree.Element:
    """The element tree, refused while it is read once it has too many elements or levels."""
    depth = count = 0
    root: ElementTree.Element | None = None
    try:
        for event, element in _events(data):
            if event == "end":
                depth -= 1
                continue
            root = element if root is None else root
            depth += 1
            count += 1
            if count > MAX_SVG_ELEMENTS:
                raise error(f"SVG: more than {MAX_SVG_ELEMENTS:,} elements (at most that many)")
            if depth > MAX_SVG_DEPTH:
                raise error(f"SVG: elements nested deeper than {MAX_SVG_DEPTH} levels")
    except ElementTree.ParseError as exc:
        raise error(f"SVG: cannot be parsed (not well-formed XML: {exc})") from None
    if root is None:
        raise error("SVG: no element in the file")
    return root


def check_svg_expansion(data: bytes, error: type[Exception] = ValueError) -> None:
    """Raise ``error`` when the SVG in ``data`` expands past a bound (module docstring).

    Parameters
    ----------
    data : bytes
        The SVG file (already free of DOCTYPE and ENTITY declarations).
    error : type
        The exception raised, with a message that names the bound.
    """
    root = _read_tree(data, error)
    by_id: dict[str, ElementTree.Element] = {}
    for element in root.iter():
        _check_transform(element, error)
        if "id" in element.attrib:
            by_id[element.attrib["id"]] = element
    done: dict[int, tuple[int, int, int]] = {}  # id(element) -> (elements, numbers, depth)
    active: set[int] = set()
    stack: list[tuple[ElementTree.Element, bool]] = [(root, False)]
    while stack:  # post-order walk without recursion: children and targets before parents
        element, ready = stack.pop()
        key = id(element)
        if key in done:
            continue
        parts = list(element)
        target = _target(element, by_id)
        if target is not None:
            parts.append(target)
        if not ready:
            active.add(key)
            stack.append((element, True))
            for part in parts:
                if id(part) in active:
                    raise error(
                        f"SVG: <use href={_href(element)!r}> refers to itself or to an element "
                        "that contains it (a reference cycle)"
                    )
                if id(part) not in done:
                    stack.append((part, False))
            continue
        active.discard(key)
        elements, numbers, depth = 1, _numbers(element), 1
        for part in parts:
            e, n, d = done[id(part)]
            elements, numbers, depth = elements + e, numbers + n, max(depth, d + 1)
        done[key] = (elements, numbers, depth)
        _check_totals(elements, numbers, depth, error)


#: SVG's transform functions and the counts of numbers each takes.
_TRANSFORM_ARGS = {
    "matrix": (6,),
    "translate": (1, 2),
    "scale": (1, 2),
    "rotate": (1, 3),
    "skewX": (1,),
    "skewY": (1,),
}
_TRANSFORM_FN = re.compile(r"[\s,]*([A-Za-z]+)\s*\(([^()]*)\)")
#: An SVG number (ASCII digits only: Python's float also takes "1_00" and "２", which svgelements
#: reads otherwise), then, in CSS, an optional unit.
_SVG_NUMBER = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_CSS_UNIT = re.compile(r"(?:deg|grad|rad|turn|px)?")
_SEPARATOR = re.compile(r"\s*,?\s*")
#: A ``transform:`` declaration of CSS, in a ``style`` attribute or a ``<style>`` sheet.
_CSS_TRANSFORM = re.compile(r"(?<![-\w])transform\s*:\s*([^;}]*)")


def _end(pattern: re.Pattern[str], text: str, pos: int) -> int:
    """Where ``pattern`` (one that may match nothing) ends its match at ``pos``."""
    match = pattern.match(text, pos)
    return pos if match is None else match.end()


def _numbers_of(text: str, units: bool) -> int | None:
    """How many numbers ``text`` (a function's arguments) holds, separated by a comma and/or
    spaces or by nothing where the next one starts with a sign or a point (``100-20``,
    ``.5.5``, as SVG's grammar allows); None where it holds anything else."""
    pos, count, text = 0, 0, text.strip()
    while pos < len(text):
        if count:
            pos = _end(_SEPARATOR, text, pos)
        number = _SVG_NUMBER.match(text, pos)
        if number is None:
            return None
        pos = number.end()
        if units:
            pos = _end(_CSS_UNIT, text, pos)
        count += 1
    return count


def _is_transform(text: str, units: bool = False) -> bool:
    """``text`` is a list of SVG's transform functions, each with its count of numbers."""
    pos = 0
    while text[pos:].strip(" \t\r\n,"):
        match = _TRANSFORM_FN.match(text, pos)
        if match is None or match.group(1) not in _TRANSFORM_ARGS:
            return False
        if _numbers_of(match.group(2), units) not in _TRANSFORM_ARGS[match.group(1)]:
            return False
        pos = match.end()
    return True


def _check_transform(element: ElementTree.Element, error: type[Exception]) -> None:
    """Refuse a transform that is not SVG's list of functions, in a ``transform`` attribute, a
    ``style`` attribute or a ``<style>`` sheet: svgelements drops an unknown one without a word
    (``foo(1,2``: the outline read untransformed, a hostile-input trial), reads ``1_00`` as 1
    and fails on a wrong count of numbers with Python's own messages (``matrix(1 0 0 1 0)``)."""
    found: list[tuple[str, str, bool]] = []
    transform = element.get("transform")
    if transform is not None:
        found.append(("transform", transform, False))
    css = [element.get("style") or ""]
    if _local(element.tag) == "style":
        css.append(element.text or "")
    for sheet in css:
        found += [("style transform", m.group(1), True) for m in _CSS_TRANSFORM.finditer(sheet)]
    for where, text, units in found:
        if text.strip().lower() == "none" and units:
            continue
        if not _is_transform(text, units):
            tag = _local(element.tag) or "element"
            ident = element.get("id")
            name = f" id={ident[:40]!r}" if ident else ""
            raise error(
                f"SVG: <{tag}{name}> {where}={text[:60]!r} is not a transform this reader "
                "takes (matrix(a,b,c,d,e,f), translate(x[,y]), scale(s[,t]), rotate(a[,x,y]), "
                "skewX(a), skewY(a), each with its numbers)"
            )


def _href(element: ElementTree.Element) -> str | None:
    url = None
    for name in _HREFS:  # svgelements: href wins over xlink:href
        url = element.get(name, url)
    return url


def _target(element: ElementTree.Element, by_id) -> ElementTree.Element | None:
    if _local(element.tag) != "use":
        return None
    url = _href(element)
    return by_id.get(url[1:]) if url else None


def _check_totals(elements: int, numbers: int, depth: int, error: type[Exception]) -> None:
    if elements > MAX_SVG_ELEMENTS:
        raise error(
            f"SVG: its <use> references expand to more than {MAX_SVG_ELEMENTS:,} elements (at "
            "most that many); draw the outline as one path"
        )
    if numbers > MAX_SVG_NUMBERS:
        raise error(
            f"SVG: the paths hold more than {MAX_SVG_NUMBERS:,} numbers, <use> copies counted "
            "(at most that many); simplify the outline"
        )
    if depth > MAX_SVG_DEPTH:
        raise error(f"SVG: <use> references nest deeper than {MAX_SVG_DEPTH} levels")
