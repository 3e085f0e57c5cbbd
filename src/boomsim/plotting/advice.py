"""Before/after plots of ``boomsim advise``: the base flight and adjusted ones, overlaid.

Every function takes ``ax=None`` and returns the axes; :func:`save_advice_plot` draws the top
and the side view side by side into one PNG.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt

from boomsim.flight import Flight

__all__ = ["plot_before_after_side", "plot_before_after_top", "save_advice_plot"]

_BEFORE = {"color": "k", "ls": "--", "lw": 1.6}


def _axes(ax):
    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 5.0))
    return ax


def _end(flight: Flight) -> int:
    return flight.returned_index if flight.returned_index is not None else flight.t.size - 1


def plot_before_after_top(before: Flight, after: Sequence[Flight], labels: Sequence[str], ax=None):
    """Top view in the throw frame, seen from above with the thrower facing up the page (as
    :func:`boomsim.plotting.flight.plot_ground_track`): the base flight dashed, each adjusted
    one solid, a dot where each comes back or ends."""
    ax = _axes(ax)
    s = before.series
    i = _end(before)
    ax.plot(s["y_m"][: i + 1], s["x_m"][: i + 1], label="as thrown", **_BEFORE)
    ax.plot(s["y_m"][i], s["x_m"][i], "o", color="k", ms=5)
    for flight, label in zip(after, labels, strict=True):
        s, i = flight.series, _end(flight)
        (line,) = ax.plot(s["y_m"][: i + 1], s["x_m"][: i + 1], lw=1.5, label=label)
        ax.plot(s["y_m"][i], s["x_m"][i], "o", color=line.get_color(), ms=5)
    ax.plot(0.0, 0.0, marker="*", color="#c62828", ms=14, ls="none", label="thrower")
    ax.set_xlabel("y: to the thrower's left [m]")
    ax.set_ylabel("x: along the throw [m]")
    ax.invert_xaxis()  # seen from above, facing the throw: left is left
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.set_title("Top view (thrower facing up the page)", fontsize=9)
    return ax


def plot_before_after_side(before: Flight, after: Sequence[Flight], labels: Sequence[str], ax=None):
    """Side view: the height against time, the base flight dashed, each adjusted one solid."""
    ax = _axes(ax)
    s, i = before.series, _end(before)
    ax.plot(s["t_s"][: i + 1], s["z_m"][: i + 1], label="as thrown", **_BEFORE)
    for flight, label in zip(after, labels, strict=True):
        s, i = flight.series, _end(flight)
        ax.plot(s["t_s"][: i + 1], s["z_m"][: i + 1], lw=1.5, label=label)
    ax.axhline(0.0, color="0.4", lw=0.8)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("height z [m]")
    ax.grid(alpha=0.3)
    ax.set_title("Side view: height along the flight", fontsize=9)
    return ax


def save_advice_plot(
    before: Flight, after: Sequence[Flight], labels: Sequence[str], path: str | Path
) -> Path:
    """The top and side views side by side, with one legend, written to ``path`` (PNG)."""
    fig, (top, side) = plt.subplots(1, 2, figsize=(11.0, 5.0))
    plot_before_after_top(before, after, labels, ax=top)
    plot_before_after_side(before, after, labels, ax=side)
    handles, names = top.get_legend_handles_labels()
    fig.legend(handles, names, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0.0, 0.05 + 0.03 * ((len(names) + 1) // 2), 1.0, 1.0))
    path = Path(path)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
