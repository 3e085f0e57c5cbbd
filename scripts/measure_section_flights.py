"""Measure what a section choice does to known 6-DOF returns (docs/airfoil.md, "Held against
published boomerang sections"): the shipped standard table, the low-Re table
``standard_polar_lowre.csv`` flown in its place (every element at its own Re, as the default
``section.reynolds = "element"`` flies the shipped table), and the ``vassberg-2012`` preset.

    python scripts/measure_section_flights.py [PRESET ...]     (default: paper-v120)

The low-Re table is swapped in for this process only, by replacing the shipped table's loader;
nothing in the package changes.
"""

from __future__ import annotations

import functools
import sys
from importlib import resources

import boomsim.airfoil.table as table
from boomsim import simulate
from boomsim.airfoil._make_standard_table import LOW_RE_FILE
from boomsim.config import default_config, override
from boomsim.models.bet import sections
from boomsim.presets import returning_throw

KEYS = ("end_reason", "flight_time_s", "miss_distance_m", "max_range_m", "theta_return_deg")


def fly(preset: str, **changes) -> dict:
    config = override(default_config(), {**returning_throw(preset), **changes})
    summary = simulate(config).summary()
    return {k: summary[k] for k in KEYS}


def use_low_re_table() -> None:
    text = resources.files("boomsim").joinpath("data", LOW_RE_FILE).read_text(encoding="utf-8")
    polars = tuple(table.parse_polar_csv(text, source=LOW_RE_FILE))
    table._standard_polars = functools.lru_cache(maxsize=1)(lambda: polars)
    sections._standard_over_re.cache_clear()


def main(argv: list[str]) -> int:
    for preset in argv or ["paper-v120"]:
        print(preset, "standard", fly(preset), flush=True)
        print(preset, "vassberg-2012", fly(preset, **{"section.name": "vassberg-2012"}), flush=True)
    use_low_re_table()
    for preset in argv or ["paper-v120"]:
        print(preset, "standard low-Re table", fly(preset), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
