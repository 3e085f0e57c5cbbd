"""Regenerate ``boomsim/data/standard_polar.csv`` (needs NeuralFoil).

Run ``python -m boomsim.airfoil._make_standard_table [OUT.csv]``. The table holds, for each Re
of :data:`TABLE_RE` (5e3 to 1e5: down to the Re that a blade's inner elements see), the forward
and reversed NeuralFoil polars of the ``standard`` section over the window −15…15° (1° steps,
``model_size="xlarge"``), each extended to −180…180° by :func:`~boomsim.airfoil.extend_360` with
the other flow's polar as its back half and ``cd_max = 1.2``; NeuralFoil's confidence per Re is
written in its header (docs/airfoil.md, "Low Re").
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

from boomsim.airfoil._errors import LowConfidenceWarning
from boomsim.airfoil.extend import DEFAULT_CD_MAX, POST_STALL, extend_360
from boomsim.airfoil.polar import Polar
from boomsim.airfoil.section import Section, standard_section
from boomsim.airfoil.sources import compute_polar
from boomsim.airfoil.table import write_polar_csv

#: Reynolds numbers of the table: a blade's tip to its inner elements (docs/airfoil.md, "Low Re").
TABLE_RE = (5.0e3, 1.0e4, 2.0e4, 3.0e4, 5.0e4, 1.0e5)
WINDOW_DEG = np.arange(-15.0, 15.5, 1.0)


def standard_polars_360(
    re: float,
    cd_max: float = DEFAULT_CD_MAX,
    post_stall: str = POST_STALL[0],
    section: Section | None = None,
) -> tuple[Polar, Polar]:
    """Forward and reversed 360° NeuralFoil polars of the standard section (or ``section``) at
    ``re`` (``post_stall``: :func:`~boomsim.airfoil.extend_360`'s form past the window)."""
    sec = standard_section() if section is None else section
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LowConfidenceWarning)
        fwd = compute_polar(sec, "neuralfoil", re, WINDOW_DEG, "forward", cache=False)
        rev = compute_polar(sec, "neuralfoil", re, WINDOW_DEG, "reversed", cache=False)
    return (
        extend_360(fwd, cd_max, back=rev, post_stall=post_stall),
        extend_360(rev, cd_max, back=fwd, post_stall=post_stall),
    )


def window_confidence(re: float) -> tuple[float, float, float, float]:
    """NeuralFoil's ``analysis_confidence`` over the table's window at ``re``: ``(forward min,
    forward median, reversed min, reversed median)``."""
    sec = standard_section()
    out: list[float] = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", LowConfidenceWarning)
        for flow in ("forward", "reversed"):
            conf = compute_polar(sec, "neuralfoil", re, WINDOW_DEG, flow, cache=False).confidence
            assert conf is not None
            out.extend((float(np.min(conf)), float(np.median(conf))))
    return out[0], out[1], out[2], out[3]


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    data = Path(__file__).resolve().parent.parent / "data"
    out = Path(args[0]) if args else data / "standard_polar.csv"
    polars: list[Polar] = []
    for re in TABLE_RE:
        polars.extend(standard_polars_360(re))
    conf = "# NeuralFoil confidence over the window, per Re "
    conf += "(forward min/median, reversed min/median):\n"
    for re in TABLE_RE:
        c = window_confidence(re)
        conf += f"#   Re {re:.0e}: {c[0]:.2f}/{c[1]:.2f}, {c[2]:.2f}/{c[3]:.2f}\n"
    header = (
        "# boomsim standard section (boomsim.airfoil.standard_section()), NeuralFoil xlarge,\n"
        "# window -15..15 deg, extend_360 (normal-force, cd_max = 1.2) to -180..180 deg.\n"
        "# alpha_deg in the frame of the section as the flow meets it; cl up-positive;\n"
        "# cm about that frame's quarter chord. Regenerate: python -m "
        "boomsim.airfoil._make_standard_table\n" + conf
    )
    out.write_text(header + write_polar_csv(polars))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
