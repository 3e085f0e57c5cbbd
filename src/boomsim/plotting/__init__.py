"""Plotting leaf package: functions take ``ax=None`` and return it; never ``plt.show()``.

Importing it selects matplotlib's Agg backend (files, no window), unless a backend was chosen
through ``MPLBACKEND`` — as Jupyter's kernel does, so that a notebook keeps its inline figures.
"""

from __future__ import annotations

import os

import matplotlib

if not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg", force=False)
