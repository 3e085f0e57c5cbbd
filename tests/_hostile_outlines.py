"""Hostile outline files of issue 19, part 2 (items 1 and 4), as bytes; each is small."""

from __future__ import annotations

import io

import numpy as np

_SVG_HEAD = (
    '<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" '
    'width="400mm" height="400mm" viewBox="0 0 400 400">'
)
_BAR = '<path d="M 10 10 L 310 10 L 310 50 L 10 50 Z"/>'


def use_bomb(levels: int = 8, fan: int = 10) -> bytes:
    """``levels`` nested groups of ``fan`` ``<use href>`` each: ``fan**levels`` paths, 3 kB."""
    parts = [_SVG_HEAD, '<defs><path id="l0" d="M0 0 L1 0 L1 1 Z"/>']
    for level in range(1, levels + 1):
        uses = "".join(f'<use href="#l{level - 1}"/>' for _ in range(fan))
        parts.append(f'<g id="l{level}">{uses}</g>')
    parts.append(f'</defs><use xlink:href="#l{levels}"/>{_BAR}</svg>')
    return "".join(parts).encode()


def use_cycle() -> bytes:
    return (
        _SVG_HEAD + '<g id="a"><use href="#b"/></g><g id="b"><use href="#a"/></g>' + _BAR + "</svg>"
    ).encode()


def use_self() -> bytes:
    return (_SVG_HEAD + '<g id="a"><use href="#a"/></g>' + _BAR + "</svg>").encode()


def deep_nesting(depth: int = 100_000) -> bytes:
    return (_SVG_HEAD + "<g>" * depth + _BAR + "</g>" * depth + "</svg>").encode()


def many_elements(n: int = 150_000) -> bytes:
    return (_SVG_HEAD + '<path d="M0 0 L1 0 L1 1 Z"/>' * n + "</svg>").encode()


def long_path(curves: int = 120_000) -> bytes:
    d = "M0 0 " + " ".join(f"C{i % 100} 1 {i % 100} 2 {i % 100} 3" for i in range(curves))
    return (_SVG_HEAD + f'<path d="{d} Z"/></svg>').encode()


def _dxf(build) -> bytes:
    import ezdxf

    doc = ezdxf.new()
    doc.header["$INSUNITS"] = 4  # millimetres
    build(doc)
    stream = io.StringIO()
    doc.write(stream)
    return stream.getvalue().encode()


def dxf_huge_circle(radius: float = 1e14) -> bytes:
    return _dxf(lambda doc: doc.modelspace().add_circle((0, 0), radius))


def dxf_huge_bulge(bulge: float = 1e12) -> bytes:
    points = [(0, 0, 0), (300, 0, bulge), (300, 40, 0), (0, 40, 0)]
    return _dxf(lambda doc: doc.modelspace().add_lwpolyline(points, format="xyb", close=True))


def dxf_nested_inserts(levels: int = 8, fan: int = 10) -> bytes:
    """Blocks of blocks, ``fan**levels`` copies once expanded, beside one real outline."""

    def build(doc):
        doc.blocks.new("B0").add_lwpolyline([(0, 0), (1, 0), (1, 1)], close=True)
        for level in range(1, levels + 1):
            block = doc.blocks.new(f"B{level}")
            for k in range(fan):
                block.add_blockref(f"B{level - 1}", (k, 0))
        msp = doc.modelspace()
        msp.add_blockref(f"B{levels}", (0, 0))
        msp.add_lwpolyline([(0, 0), (300, 0), (300, 40), (0, 40)], close=True)

    return _dxf(build)


def csv_vertices(n: int = 150_000, wobble: float = 0.0) -> bytes:
    """A ring of ``n`` vertices on a 400 mm circle [mm] (cocircular unless ``wobble`` > 0)."""
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    r = 200.0 * (1.0 + wobble * np.cos(977 * t))
    return "\n".join(
        f"{x:.6f},{y:.6f}" for x, y in zip(r * np.cos(t), r * np.sin(t), strict=True)
    ).encode()
