"""Reference boomerangs (``docs/reference-boomerangs.md``) as named presets for both models: TOML
files of the config's schema in ``boomsim/data/presets``."""

from __future__ import annotations

from typing import Any

from boomsim.catalog import preset_descriptions, preset_inertia

__all__ = [
    "RETURNING_THROWS",
    "preset_boomerang",
    "preset_inertia",
    "preset_text",
    "presets",
    "returning_throw",
]

#: Thrower's launches that bring a preset back to the thrower in the 6-DOF model (default
#: tolerances and options: uniform induced inflow, 360° polars of the standard section at each
#: element's Reynolds number, with its pitching moment), found with :func:`boomsim.studies.tune`
#: over speed, spin, launch angle, elevation and disc incidence (docs/model.md). Values are
#: rounded as printed; each returns within 0.5 m (tested).
RETURNING_THROWS: dict[str, dict[str, float]] = {
    "paper-v120": {
        "speed_mps": 31.0,
        "spin_hz": 19.4,
        "launch_angle_deg": 74.1,
        "elevation_deg": 4.0,
        "disc_aoa_deg": 1.4,
    },
    "azuma-120": {
        "speed_mps": 32.3,
        "spin_hz": 10.4,
        "launch_angle_deg": 76.0,
        "elevation_deg": 17.8,
        "disc_aoa_deg": 0.0,
    },
}


def presets() -> dict[str, str]:
    """Preset names and one-line descriptions (``boomsim presets``)."""
    return preset_descriptions()


def preset_text(name: str) -> str:
    """The TOML file of a preset, to copy and edit (``boomsim presets --show NAME``)."""
    from boomsim.geometry.planform import preset_text as text

    return text(name)


def preset_boomerang(name: str) -> dict[str, Any]:
    """The paper model's numbers of a preset: ``preset`` plus :func:`planform_keys`.

    Setting ``boomerang.preset`` alone derives the same numbers; this table is for listings.
    """
    from boomsim.geometry.planform import PRESETS

    if name not in PRESETS:
        raise ValueError(
            f"boomerang.preset = {name!r}: unknown preset (allowed: {', '.join(PRESETS)})"
        )
    from boomsim.geometry.boomerang import planform_keys

    return {"preset": name, **planform_keys(PRESETS[name])}


def returning_throw(name: str) -> dict[str, Any]:
    """The dotted-key changes of a preset's known returning 6-DOF throw (``RETURNING_THROWS``).

    ``boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))`` is the flight
    that docs/model.md describes.
    """
    if name not in RETURNING_THROWS:
        raise ValueError(
            f"preset {name!r}: no known returning 6-DOF throw "
            f"(known for: {', '.join(RETURNING_THROWS)})"
        )
    throw = {f"throw.{key}": value for key, value in RETURNING_THROWS[name].items()}
    return {"model.name": "bet", "boomerang.preset": name, **throw}
