"""The standard section at a sport boomerang's own thickness (issue 20, item 3; docs/airfoil.md,
"The standard family at a sport boomerang's thickness").

The sport presets are 4–5 mm thick on 36–52 mm chords, 9–14 % of the chord; the shipped
standard table is the paper's 2 mm blade, 5 %. This script thickens the standard section as a
whole (every ordinate ×2: thickness 0.10, the nose radius ×4 and the trailing edge ×2, so that
the shape is the same one scaled; ``a0`` of ``standard_section`` unchanged), builds its 360°
tables exactly as ``python -m boomsim.airfoil._make_standard_table`` builds the shipped one
(NeuralFoil xlarge, −15…15°, the six Re of ``TABLE_RE``), and prints

* the constants at zero incidence per Re, and NeuralFoil's median confidence (a few seconds);
* the nearest return of each sport preset inside issue 20's envelope with the shipped table and
  with the thick one, and its catch rate under ``assess``'s scatter (``tune`` as in
  ``measure_sport_features.py envelope``; about 4 minutes on 2 cores).

    .venv/bin/python scripts/measure_thick_standard.py            # both parts
    .venv/bin/python scripts/measure_thick_standard.py constants  # the first only

Needs NeuralFoil (``pip install -e '.[airfoil]'``).
"""

from __future__ import annotations

import sys
import tempfile
import warnings
from pathlib import Path

import numpy as np
from measure_sport_features import envelope_return

from boomsim.airfoil._errors import LowConfidenceWarning
from boomsim.airfoil._make_standard_table import TABLE_RE, WINDOW_DEG, standard_polars_360
from boomsim.airfoil.section import standard_section
from boomsim.airfoil.sources import compute_polar
from boomsim.airfoil.table import write_polar_csv
from boomsim.config import default_config, override

#: The standard section's thickness, ×2: a 4 mm blade on a 40 mm chord.
SCALE = 2.0
NAMES = ("sport-triblader", "sport-twoblader")


def thick_section():
    """The standard section with every ordinate scaled by :data:`SCALE` (docstring)."""
    return standard_section(
        thickness=0.05 * SCALE, le_radius=0.01 * SCALE**2, te_thickness=0.0025 * SCALE
    )


def constants() -> None:
    """Cl, Cd and Cm at zero incidence, forward and reversed, per Re, both thicknesses."""
    print("| thickness | Re | Cl0+ | Cd0 | Cm0 | confidence | Cl0 reversed | confidence |")
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    zero = int(np.flatnonzero(WINDOW_DEG == 0.0)[0])
    for section in (standard_section(), thick_section()):
        for re in TABLE_RE:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", LowConfidenceWarning)
                fwd, rev = (
                    compute_polar(section, "neuralfoil", re, WINDOW_DEG, flow, cache=False)
                    for flow in ("forward", "reversed")
                )
            print(
                f"| {section.max_thickness:.2f} | {re:.0e} | {fwd.cl[zero]:.3f} "
                f"| {fwd.cd[zero]:.4f} | {fwd.cm[zero]:.3f} | {np.median(fwd.confidence):.2f} "
                f"| {rev.cl[zero]:.3f} "
                f"| {np.median(rev.confidence):.2f} |",
                flush=True,
            )


def flights() -> None:
    """Each sport preset's nearest return inside the envelope, the shipped table and the thick."""
    polars = [p for re in TABLE_RE for p in standard_polars_360(re, section=thick_section())]
    with tempfile.TemporaryDirectory() as tmp:
        table = Path(tmp) / "standard_thick.csv"
        table.write_text(write_polar_csv(polars))
        for name in NAMES:
            for label, changes in (
                ("shipped (5 %)", {}),
                ("thick (10 %)", {"section.name": "standard", "section.source": str(table)}),
            ):
                base = {"boomerang.preset": name, "model.name": "bet", **changes}
                found, throw, got = envelope_return(override(default_config(), base))
                s = found.flight.summary()
                back = "" if s["returned"] else " (not back)"
                words = ", ".join(f"{v:.1f}" for v in throw.values())
                print(
                    f"| {name} | {label} | {s['miss_distance_m']:.2f} m{back} | "
                    f"{s['flight_time_s']:.1f} s | {words} | {100 * got.caught / 200:.1f} % |",
                    flush=True,
                )


def main(argv: list[str]) -> int:
    constants()
    if "constants" not in argv:
        flights()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
