"""Measure what a section choice does to known 6-DOF returns (docs/airfoil.md, "Held against
published boomerang sections"): the shipped standard table and the ``vassberg-2012`` preset.

    python scripts/measure_section_flights.py [PRESET ...]     (default: paper-v120)
"""

from __future__ import annotations

import sys

from boomsim import simulate
from boomsim.config import default_config, override
from boomsim.presets import returning_throw

KEYS = ("end_reason", "flight_time_s", "miss_distance_m", "max_range_m", "theta_return_deg")


def fly(preset: str, **changes) -> dict:
    config = override(default_config(), {**returning_throw(preset), **changes})
    summary = simulate(config).summary()
    return {k: summary[k] for k in KEYS}


def main(argv: list[str]) -> int:
    for preset in argv or ["paper-v120"]:
        print(preset, "standard", fly(preset), flush=True)
        print(preset, "vassberg-2012", fly(preset, **{"section.name": "vassberg-2012"}), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
