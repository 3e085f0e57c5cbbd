"""Hypothesis strategies for hostile outline files (issue 19, part 2): SVG, DXF and CSV bytes.

Each strategy mixes plausible drawings with the amplifiers of the issue — ``<use>`` fans and
cycles, deep nesting, long paths, huge and non-finite numbers, curves far from the origin, many
vertices — and with plain garbage, all small enough to draw quickly.
"""

from __future__ import annotations

import io
import re

from hypothesis import strategies as st

#: Numbers a drawing may carry: ordinary millimetres, and the extremes.
NUMBERS = st.one_of(
    st.floats(-400, 400, allow_nan=False),
    st.floats(-400, 400, allow_nan=False),
    st.sampled_from([0.0, -0.0, 1e-300, 1e14, -1e14, 1e308, float("inf"), float("nan")]),
)


def _num(x: float) -> str:
    return repr(x) if x == x and abs(x) != float("inf") else ("NaN" if x != x else "1e999")


_SEGMENT = st.one_of(
    st.builds(lambda x, y: f"L {_num(x)} {_num(y)}", NUMBERS, NUMBERS),
    st.builds(lambda x, y: f"M {_num(x)} {_num(y)}", NUMBERS, NUMBERS),
    st.builds(lambda *v: "C " + " ".join(_num(a) for a in v), *[NUMBERS] * 6),
    st.builds(lambda *v: "Q " + " ".join(_num(a) for a in v), *[NUMBERS] * 4),
    st.builds(
        lambda r, big, x, y: f"A {_num(r)} {_num(r)} 0 {big} 1 {_num(x)} {_num(y)}",
        NUMBERS,
        st.sampled_from([0, 1]),
        NUMBERS,
        NUMBERS,
    ),
    st.builds(lambda x: f"H {_num(x)}", NUMBERS),
    st.just("Z"),
    st.sampled_from(["z", "L", "C 1", "X 3", "", "M"]),  # truncated and unknown commands
)

_PATH = st.builds(
    lambda segs, n: "M 10 10 " + " ".join(segs) * n + " Z",
    st.lists(_SEGMENT, min_size=1, max_size=8),
    st.sampled_from([1, 1, 1, 50, 5000]),  # sometimes a long path
)


def _leaf(ids: list[str]) -> st.SearchStrategy[str]:
    ref = st.sampled_from([*ids, "nowhere", ""])
    return st.one_of(
        st.builds(lambda i, d: f'<path id="{i}" d="{d}"/>', st.sampled_from(ids), _PATH),
        st.builds(
            lambda x, y, w, h: (
                f'<rect x="{_num(x)}" y="{_num(y)}" width="{_num(w)}" height="{_num(h)}"/>'
            ),
            NUMBERS,
            NUMBERS,
            NUMBERS,
            NUMBERS,
        ),
        st.builds(lambda r: f'<circle cx="200" cy="200" r="{_num(r)}"/>', NUMBERS),
        st.builds(lambda r: f'<use href="#{r}"/>', ref),
        st.builds(lambda r: f'<use xlink:href="#{r}" x="5"/>', ref),
        st.just('<text x="1">hi</text>'),
        st.just("<![CDATA[ <use> ]]>"),
    )


@st.composite
def svg_documents(draw) -> bytes:
    """An SVG: nested groups of shapes and ``<use>`` references among a few ids."""
    ids = ["a", "b", "c", "d"]
    leaf = _leaf(ids)
    body = draw(st.lists(leaf, max_size=6))
    for _ in range(draw(st.integers(0, 4))):  # wrap in groups, some of them named and used
        gid = draw(st.sampled_from(ids))
        fan = draw(st.sampled_from([1, 2, 10]))
        body = [f'<g id="{gid}">' + "".join(body) + "</g>"] + [f'<use href="#{gid}"/>'] * fan
        body += draw(st.lists(leaf, max_size=2))
    depth = draw(st.sampled_from([0, 0, 0, 3, 70, 2000]))  # deep nesting now and then
    text = "<g>" * depth + "".join(body) + "</g>" * depth
    head = draw(
        st.sampled_from(
            [
                '<svg xmlns="http://www.w3.org/2000/svg" '
                'xmlns:xlink="http://www.w3.org/1999/xlink" width="400mm" height="400mm" '
                'viewBox="0 0 400 400">',
                '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">',
                '<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY a "aaaa">]><svg>',
                "<svg",
            ]
        )
    )
    tail = draw(st.sampled_from(["</svg>", "</svg>", "", "</g>"]))
    return (head + text + tail).encode("utf-8", "surrogatepass")


def _fixed_stamps(text: str) -> str:
    """The DXF with its GUIDs and dates fixed: the same example is the same bytes on a rerun."""
    text = re.sub(r"\{[0-9A-F-]{36}\}", "{00000000-0000-0000-0000-000000000000}", text)
    text = re.sub(r"(?m)^24\d{5}\.\d+$", "2451545.0", text)  # Julian dates
    return re.sub(r"@ \d{4}-\d\d-\d\dT[\d:.+]+", "@ 2000-01-01T00:00:00+00:00", text)


@st.composite
def dxf_documents(draw) -> bytes:
    """A DXF of polylines, circles, splines and block references, maybe cut or corrupted."""
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = draw(st.sampled_from([0, 1, 4, 5, 6, 99]))
    msp = doc.modelspace()
    finite = st.floats(-1e15, 1e15, allow_nan=False)
    point = st.tuples(finite, finite)
    for _ in range(draw(st.integers(0, 4))):
        kind = draw(st.sampled_from(["lw", "lwbulge", "circle", "ellipse", "spline", "insert"]))
        if kind == "lw":
            msp.add_lwpolyline(
                draw(st.lists(point, min_size=1, max_size=12)), close=draw(st.booleans())
            )
        elif kind == "lwbulge":
            bulge = st.sampled_from([0.0, 0.5, -1.0, 1e12])
            pts = draw(st.lists(st.tuples(finite, finite, bulge), min_size=2, max_size=6))
            msp.add_lwpolyline(pts, format="xyb", close=True)
        elif kind == "circle":
            msp.add_circle(draw(point), draw(st.floats(1e-6, 1e15)))
        elif kind == "ellipse":
            major = draw(st.tuples(st.floats(1e-3, 1e12), st.just(0.0)))
            msp.add_ellipse(draw(point), major_axis=(*major, 0.0), ratio=draw(st.floats(0.01, 1)))
        elif kind == "spline":
            msp.add_spline(draw(st.lists(point, min_size=4, max_size=10)))
        else:
            name = f"B{len(doc.blocks)}"
            block = doc.blocks.new(name)
            block.add_lwpolyline([(0, 0), (1, 0), (1, 1)], close=True)
            block.add_blockref(name, (0, 0))  # a block that refers to itself
            msp.add_blockref(name, draw(point))
    stream = io.StringIO()
    doc.write(stream)
    data = _fixed_stamps(stream.getvalue()).encode()
    cut = draw(st.sampled_from([None, None, None, "truncate", "flip"]))
    if cut == "truncate":
        data = data[: draw(st.integers(0, len(data)))]
    elif cut == "flip":
        at = draw(st.integers(0, len(data) - 1))
        data = data[:at] + bytes([data[at] ^ 0x20]) + data[at + 1 :]
    return data


@st.composite
def csv_documents(draw) -> bytes:
    """x,y lines, blank lines between rings, a header, garbage, and sometimes many vertices."""
    line = st.one_of(
        st.builds(lambda x, y: f"{_num(x)},{_num(y)}", NUMBERS, NUMBERS),
        st.just(""),
        st.sampled_from(["x,y", "1;2", "1\t2", "1,2,3", "a,b", "1e999,1", "\ufeff1,2", "0x1,2"]),
    )
    lines = draw(st.lists(line, max_size=40))
    many = draw(st.sampled_from([0, 0, 0, 25_000]))
    lines += [f"{i % 300},{(i * 7) % 40}" for i in range(many)]
    return "\n".join(lines).encode()
