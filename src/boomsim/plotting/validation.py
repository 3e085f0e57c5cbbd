"""The validation chart: each reference case's band of agreement and boomsim's value.

Takes the outcomes of :func:`boomsim.studies.validation.validate` (read through their attributes
only). Values are drawn relative to the middle of their band, so that cases of different units
share one axis: the band is the grey bar, boomsim's value the dot (green inside, red outside).
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt

__all__ = ["plot_validation"]


def plot_validation(outcomes, ax=None):
    """Horizontal chart of the reference outcomes (invariants are listed, not drawn)."""
    rows = [o for o in outcomes if o.kind == "reference" and math.isfinite(o.low + o.high)]
    if ax is None:
        _, ax = plt.subplots(figsize=(8.0, 0.5 * len(rows) + 1.6))
    for i, o in enumerate(rows):
        mid = 0.5 * (o.low + o.high)
        ax.barh(i, (o.high - o.low) / mid, left=o.low / mid, color="0.85", height=0.6)
        colour = "C2" if o.verdict == "agrees" else "C3"
        ax.plot(o.boomsim / mid, i, "o", color=colour, ms=7, zorder=3)
        ax.annotate(
            f"{o.boomsim:.3g}",
            (o.boomsim / mid, i),
            xytext=(6, 4),
            textcoords="offset points",
            fontsize=8,
        )
    ax.axvline(1.0, color="0.5", lw=0.8, ls=":")
    ax.set_yticks(range(len(rows)), [f"{o.case}\n{o.quantity}" for o in rows], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("boomsim / middle of the published band (grey: the band)")
    held = sum(o.verdict == "holds" for o in outcomes if o.kind == "invariant")
    total = sum(o.kind == "invariant" for o in outcomes)
    agree = sum(o.verdict == "agrees" for o in rows)
    ax.set_title(
        f"boomsim validate: {agree} of {len(rows)} references agree, "
        f"{held} of {total} invariants hold",
        fontsize=10,
    )
    ax.figure.tight_layout()
    return ax
