"""Plotting leaf package: functions take ``ax=None`` and return it; never ``plt.show()``."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg", force=False)
