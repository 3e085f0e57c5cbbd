"""Drawing of a planform seen from the top: outline, strips, arms, leading edges, centre of mass.

Takes the dict of :func:`boomsim.models.bet.report.planform_report`; every function takes
``ax=None`` and returns the axes. Lengths are drawn in millimetres.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import FancyArrowPatch, Polygon
from matplotlib.transforms import offset_copy

from boomsim._format import number

__all__ = ["plot_planform", "save_planform_plot"]

_MM = 1000.0
#: Where along a dimension line its text sits, from the root (0) to the tip (1).
_LABEL_AT = 0.62
_LEAD = "#c0392b"
_ARM = "#1f4e79"


def _axes(ax):
    if ax is None:
        _, ax = plt.subplots(figsize=(7.0, 6.5))
    return ax


def _spin_arrow(ax, centre: np.ndarray, radius: float, handedness: str) -> None:
    """An arc around ``centre`` in the spin direction (counter-clockwise if right)."""
    sign = 1.0 if handedness == "right" else -1.0
    a = np.radians(np.linspace(200.0, 340.0, 40)) * sign
    xy = centre + radius * np.column_stack([np.cos(a), np.sin(a)])
    ax.plot(xy[:-1, 0], xy[:-1, 1], color="0.25", lw=1.4)
    ax.add_patch(
        FancyArrowPatch(xy[-3], xy[-1], arrowstyle="-|>", mutation_scale=14, color="0.25", lw=1.4)
    )


def _free_corner(ax, drawn: np.ndarray, radius: float) -> np.ndarray:
    """The centre of a circle of ``radius`` in the corner of the axes farthest from everything
    drawn (``drawn``: points [mm] along the outline, strips and dimension lines; the texts' boxes
    are added here), so that the spin arrow crosses no arm, dimension or label."""
    ax.apply_aspect()
    to_data = ax.transData.inverted()
    boxes = [t.get_window_extent() for t in ax.texts]
    u, v = (g.ravel() for g in np.meshgrid(*2 * [np.linspace(0.0, 1.0, 5)]))
    texts = [
        to_data.transform(np.column_stack([b.x0 + u * (b.x1 - b.x0), b.y0 + v * (b.y1 - b.y0)]))
        for b in boxes
    ]
    near = np.concatenate([drawn, *texts]) if texts else drawn
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    inset = 1.5 * radius
    corners = np.array(
        [[x, y] for y in (y1 - inset, y0 + inset) for x in (x1 - inset, x0 + inset)]
    )  # the upper right first: the first of equally free corners
    clear = [float(np.min(np.hypot(*(near - c).T))) for c in corners]
    return corners[int(np.argmax(clear))]


def _dimension(ax, p: np.ndarray, q: np.ndarray, text: str, offset: float) -> np.ndarray:
    """A dimension line from ``p`` to ``q`` shifted sideways by ``offset`` [mm]; its ends."""
    d = q - p
    n = np.array([-d[1], d[0]]) / max(float(np.hypot(*d)), 1e-12)
    a, b = p + offset * n, q + offset * n
    ax.add_patch(
        FancyArrowPatch(
            (float(a[0]), float(a[1])),
            (float(b[0]), float(b[1])),
            arrowstyle="<|-|>",
            mutation_scale=9,
            color="0.4",
            lw=0.8,
        )
    )
    for end, base in ((a, p), (b, q)):
        ax.plot([base[0], end[0]], [base[1], end[1]], color="0.6", lw=0.5)
    mid = a + _LABEL_AT * (b - a)  # toward the tip, away from the hub where the arms crowd
    angle = math.degrees(math.atan2(d[1], d[0]))
    flipped = angle > 90 or angle < -90  # read left to right: the text runs along −d
    if flipped:
        angle += 180
    # the text's up is the line's left normal n (−n when flipped); put it on the side the line
    # was shifted to, away from the arm
    away = (offset > 0) != flipped
    ax.text(*mid, text, rotation=angle, rotation_mode="anchor", ha="center",
            va="bottom" if away else "top", fontsize=8, color="0.3")  # fmt: skip
    return np.array([a, b])


def _draw_arm(ax, arm: dict[str, Any], index: int) -> np.ndarray:
    """One arm's strips, reference line, leading edge, label and dimension; the dimension
    line's ends [mm]."""
    for quad in np.array(arm["strips_m"]) * _MM:
        ax.add_patch(Polygon(quad, closed=True, fill=False, ec="0.55", lw=0.4))
    root, tip = np.array(arm["root_m"]) * _MM, np.array(arm["tip_m"]) * _MM
    ax.plot([root[0], tip[0]], [root[1], tip[1]], ls="--", color=_ARM, lw=1.2)
    # as drawn: the parts on the outline, where one is drawn (planform_report)
    pieces = arm.get("leading_edge_drawn_m", [arm["leading_edge_m"]])
    for k, piece in enumerate(np.array(p) * _MM for p in pieces):
        label = "leading edge" if index == 0 and k == 0 else None
        ax.plot(piece[:, 0], piece[:, 1], color=_LEAD, lw=2.6, solid_capstyle="round", label=label)
    outward = tip - root
    outward /= max(float(np.hypot(*outward)), 1e-12)
    # beyond the tip, its near side toward the tip: centred, a wide label lay over the tip
    ox, oy = outward
    ax.annotate(
        f"arm {index + 1}\n{_bends(arm)}",
        tip,
        xytext=tuple(16 * outward),
        textcoords="offset points",
        ha="left" if ox > 0.35 else "right" if ox < -0.35 else "center",
        va="bottom" if oy > 0.35 else "top" if oy < -0.35 else "center",
        fontsize=9,
        color=_ARM,
    )
    tip_chord = arm.get("tip_chord_m", arm["root_chord_m"])
    chords = f"chord {number(arm['root_chord_m'] * _MM, 3)}→{number(tip_chord * _MM, 3)} mm"
    return _dimension(
        ax,
        root,
        tip,
        f"{number(arm['length_m'] * _MM, 3)} mm, {chords}",
        -0.9 * arm["root_chord_m"] * _MM,
    )


def _bends(arm: dict[str, Any]) -> str:
    """What the top view cannot show: the arm's coning (dihedral) and its pitch, root → tip
    (the twist), as ``coning 2°, pitch 5°→3°``."""
    root = arm.get("root_pitch_deg", 0.0)
    tip = arm.get("tip_pitch_deg", root)
    pitch = f"{number(root, 3)}°" if tip == root else f"{number(root, 3)}°→{number(tip, 3)}°"
    return f"coning {number(arm.get('coning_deg', 0.0), 3)}°, pitch {pitch}"


def plot_planform(report: dict[str, Any], ax=None):
    """Top view of a planform (``planform_report`` dict); returns the axes.

    Draws the outline (if known), the element strips, each arm's reference line (dashed) with its
    length and chords, the leading edges (red), the centre of mass, the spin direction and the
    handedness, and the span.
    """
    ax = _axes(ax)
    if report.get("outline_m"):
        rings = [np.array(r) * _MM for r in report["outline_m"]]
        ax.add_patch(
            Polygon(rings[0], closed=True, fc="#efe3c2", ec="0.15", lw=1.2, label="outline")
        )
        for hole in rings[1:]:
            ax.add_patch(Polygon(hole, closed=True, fc="white", ec="0.15", lw=1.0))
    com = np.array(report["com_m"]) * _MM
    dimensions = [_draw_arm(ax, arm, index) for index, arm in enumerate(report["arms"])]
    (ring,) = ax.plot(*com, marker="o", ms=9, mfc="white", mec="k", mew=1.5, ls="none")
    (cross,) = ax.plot(*com, marker="+", ms=9, color="k", mew=1.5, ls="none")
    ax.plot(0, 0, marker="x", ms=6, color=_ARM, ls="none", label="reference point (body origin)")
    masses = report.get("masses") or []
    if masses:  # [[boomerang.masses]]: coins, lead, tip weights
        xy = np.array([m["position_m"][:2] for m in masses]) * _MM
        ax.plot(*xy.T, marker="X", ms=8, color="#6a1b9a", ls="none", label="added masses")
    points = np.concatenate([np.array(a["strips_m"]).reshape(-1, 2) for a in report["arms"]])
    if report.get("outline_m"):
        points = np.concatenate([points, np.array(report["outline_m"][0])])
    points = points * _MM
    lo, hi = points.min(axis=0), points.max(axis=0)
    size = float(np.max(hi - lo))
    margin = 0.12 * size
    ax.set_xlim(lo[0] - margin, hi[0] + margin)
    ax.set_ylim(lo[1] - margin, hi[1] + margin)
    ax.set_aspect("equal")
    _fit_texts(ax)
    along = np.linspace(0.0, 1.0, 41)[:, None]
    lines = [a + along * (b - a) for a, b in dimensions]
    radius = 0.06 * size
    _spin_arrow(ax, _free_corner(ax, np.concatenate([points, *lines]), radius), radius,
                report["handedness"])  # fmt: skip
    ax.set_xlabel("body x [mm], seen from the top")
    ax.set_ylabel("body y [mm]")
    i = np.array(report["inertia_kgm2"])
    scale = float(np.max(np.abs(np.diag(i))))  # an I_xy of 1e-19 beside it is rounding: 0
    turn = "counter-clockwise" if report["handedness"] == "right" else "clockwise"
    ax.set_title(
        f"{report['description'] or 'planform'}\n{report['handedness']}-handed, seen from the "
        f"top, spins {turn} (arrow)\nspan {number(report['span_m'] * _MM)} mm · "
        f"{number(report['mass_kg'] * 1000)} g · I_z {number(i[2, 2], 3)} kg·m² · "
        f"I_x {number(i[0, 0], 3)}, I_y {number(i[1, 1], 3)}, "
        f"I_xy {number(i[0, 1], 3, scale=scale)} kg·m²",
        fontsize=9,
    )
    # below the axes and their x label, where no arm's label can be
    below = offset_copy(ax.transAxes, fig=ax.figure, y=-38, units="points")
    handles, labels = ax.get_legend_handles_labels()
    at = labels.index("reference point (body origin)")  # the marks together, in one place
    handles.insert(at, (ring, cross))  # the legend's marker as drawn: ⊕
    labels.insert(at, "centre of mass")
    ax.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0),
              bbox_transform=below, ncol=min(len(handles), 3), fontsize=8,
              frameon=False)  # fmt: skip
    ax.grid(True, lw=0.3, alpha=0.5)
    return ax


def _fit_texts(ax, passes: int = 3) -> None:
    """Widen the axes' limits (keeping their centre and equal aspect) until every text (the
    arms' labels beyond their tips, the dimensions) lies inside them with a small pad."""
    for _ in range(passes):
        ax.apply_aspect()  # the box and scale that the equal aspect gives these limits
        to_data = ax.transData.inverted()
        boxes = [t.get_window_extent() for t in ax.texts]  # the figure's own renderer
        if not boxes:
            return
        corners = np.concatenate([to_data.transform([[b.x0, b.y0], [b.x1, b.y1]]) for b in boxes])
        (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
        pad = 0.02 * max(x1 - x0, y1 - y0)
        nx0, ny0 = np.minimum([x0, y0], corners.min(axis=0) - pad)
        nx1, ny1 = np.maximum([x1, y1], corners.max(axis=0) + pad)
        if (nx0, nx1, ny0, ny1) == (x0, x1, y0, y1):
            return
        ax.set_xlim(nx0, nx1)
        ax.set_ylim(ny0, ny1)


def save_planform_plot(report: dict[str, Any], path: str | Path, dpi: int = 130) -> Path:
    """Draw :func:`plot_planform` into ``path`` (PNG, SVG or PDF by its suffix)."""
    path = Path(path)
    fig, ax = plt.subplots(figsize=(7.0, 6.5))
    plot_planform(report, ax=ax)
    fig.tight_layout()
    fig.savefig(path, dpi=dpi, bbox_inches="tight")  # the arms' labels may lie outside the axes
    plt.close(fig)
    return path
