"""Regenerate ``boomsim/data/standard_polar.csv`` (needs NeuralFoil).

Run ``python -m boomsim.airfoil._make_standard_table [OUT.csv]``. The table holds, for
Re = 3e4, 5e4 and 1e5, the forward and reversed NeuralFoil polars of the ``standard`` section over
the window −15…15° (1° steps, ``model_size="xlarge"``), each extended to −180…180° by
:func:`~boomsim.airfoil.extend_360` with the other flow's polar as its back half and
``cd_max = 1.2``.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

from boomsim.airfoil._errors import LowConfidenceWarning
from boomsim.airfoil.extend import DEFAULT_CD_MAX, extend_360
from boomsim.airfoil.polar import Polar
from boomsim.airfoil.section import standard_section
from boomsim.airfoil.sources import compute_polar
from boomsim.airfoil.table import write_polar_csv

TABLE_RE = (3.0e4, 5.0e4, 1.0e5)
WINDOW_DEG = np.arange(-15.0, 15.5, 1.0)


def standard_polars_360(re: float, cd_max: float = DEFAULT_CD_MAX) -> tuple[Polar, Polar]:
    """Forward and reversed 360° NeuralFoil polars of the standard section at ``re``."""
    sec = standard_section()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LowConfidenceWarning)
        fwd = compute_polar(sec, "neuralfoil", re, WINDOW_DEG, "forward", cache=False)
        rev = compute_polar(sec, "neuralfoil", re, WINDOW_DEG, "reversed", cache=False)
    return extend_360(fwd, cd_max, back=rev), extend_360(rev, cd_max, back=fwd)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    here = Path(__file__).resolve().parent.parent / "data" / "standard_polar.csv"
    out = Path(args[0]) if args else here
    polars: list[Polar] = []
    for re in TABLE_RE:
        polars.extend(standard_polars_360(re))
    header = (
        "# boomsim standard section (boomsim.airfoil.standard_section()), NeuralFoil xlarge,\n"
        "# window -15..15 deg, extend_360 (Viterna-Corrigan, cd_max = 1.2) to -180..180 deg.\n"
        "# alpha_deg in the frame of the section as the flow meets it; cl up-positive;\n"
        "# cm about that frame's quarter chord. Regenerate: python -m "
        "boomsim.airfoil._make_standard_table\n"
    )
    out.write_text(header + write_polar_csv(polars))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
