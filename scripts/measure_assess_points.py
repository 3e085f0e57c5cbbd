"""How many Sobol throws ``assess``'s global stage flies for the 6-DOF model (issue 22;
docs/planform.md, "How many Sobol throws").

Each design of ``measure_assess_starts.py`` is assessed (200 dispersed throws, seed 0) once for
each number of Sobol throws (``boomsim.studies.assess.GLOBAL_POINTS[5]``, a power of 2), with
the default local searches (``tune.GLOBAL_STARTS``), and the verdict, the flights searched, the
miss of the throw found, the catch rate and the time are printed as a Markdown table.

    .venv/bin/python scripts/measure_assess_points.py 256 128     # about 8 minutes on 2 cores
"""

from __future__ import annotations

import importlib
import sys

from measure_assess_stall import assessed_row
from measure_assess_starts import designs

from boomsim.config import default_config, override

ASSESS = importlib.import_module("boomsim.studies.assess")
BET_KEYS = len(ASSESS.ENVELOPE)


def main(argv: list[str]) -> int:
    points = [int(a) for a in argv] or [ASSESS.GLOBAL_POINTS[BET_KEYS]]
    ASSESS.assess(override(default_config(), {"model.name": "bet"}), n=2, max_flights=2)
    print("| design | Sobol throws | comes back | flights | miss of the throw found | "
          "catch rate | time |")  # fmt: skip
    print("| --- | ---: | --- | ---: | ---: | ---: | ---: |")
    kept = ASSESS.GLOBAL_POINTS[BET_KEYS]
    try:
        for name, config in designs().items():
            if config.model.name != "bet":
                continue
            for n in points:
                ASSESS.GLOBAL_POINTS[BET_KEYS] = n
                print(assessed_row(name, n, config), flush=True)
    finally:
        ASSESS.GLOBAL_POINTS[BET_KEYS] = kept
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
