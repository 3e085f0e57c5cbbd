"""The boomerang presets as data: names, descriptions and spin-averaged inertia.

Read from ``data/presets.json``, so that the config can validate ``boomerang.preset`` and give the
paper model a preset's inertia without importing a flight model. The planforms themselves live
in :mod:`boomsim.geometry.planform`; a test checks that this file matches them bit for bit
(``tests/test_catalog.py`` rewrites it when a planform changes).
"""

from __future__ import annotations

import functools
import json
from importlib import resources
from typing import Any

__all__ = ["preset_descriptions", "preset_inertia", "preset_names"]


@functools.cache
def _load() -> dict[str, dict[str, Any]]:
    text = resources.files("boomsim").joinpath("data/presets.json").read_text(encoding="utf-8")
    return json.loads(text)


def preset_names() -> tuple[str, ...]:
    """The preset names, in catalogue order (the first, ``"paper-typical"``, is the default)."""
    return tuple(_load())


def preset_descriptions() -> dict[str, str]:
    """Preset name -> its one-line description."""
    return {name: entry["description"] for name, entry in _load().items()}


def preset_inertia(name: str) -> tuple[float, float]:
    """``(I_z, I_x)`` of a preset [kg m²]: its planform's tensor averaged over a spin.

    Raises
    ------
    ValueError
        For a name not in the catalogue (the message lists the allowed names).
    """
    entries = _load()
    if name not in entries:
        raise ValueError(
            f"boomerang.preset = {name!r}: unknown preset (allowed: {', '.join(entries)})"
        )
    entry = entries[name]
    return float(entry["inertia_z_kgm2"]), float(entry["inertia_x_kgm2"])
