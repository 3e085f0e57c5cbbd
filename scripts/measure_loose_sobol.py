"""The Sobol stage of ``assess``'s search flown at a looser tolerance (issue 22; docs/bet.md,
"Issue 22, measured an eleventh time").

The Sobol throws only rank the envelope, to pick where the local searches start; the local
searches and the answer stay at the default tolerances. This script patches a copy of
``tune._Search.run_global`` in memory (boomsim is unchanged): the Sobol throws are flown with
``solver.rtol`` (and ``solver.atol`` ×100 of it, the defaults' ratio) of the command line, counted
as flights, and kept out of the best throw (a loose flight never becomes the answer). Each
design of ``measure_assess_starts.py`` (6-DOF only) is assessed (200 dispersed throws, seed 0)
as shipped and with the loose stage, and the verdict, the flights, the miss of the throw found,
the catch rate and the time are printed as a Markdown table. Then the cost of one flight at each
tolerance: the Sobol stage of ``paper-v120`` flown alone, best of 3, interleaved.

    .venv/bin/python scripts/measure_loose_sobol.py 1e-4     # about 10 minutes on 2 cores
"""

from __future__ import annotations

import importlib
import sys
import time

import numpy as np
from measure_assess_stall import assessed_row
from measure_assess_starts import designs
from scipy.stats import qmc

from boomsim.config import default_config, override
from boomsim.studies._engine import case_rows

TUNE = importlib.import_module("boomsim.studies.tune")
ASSESS = importlib.import_module("boomsim.studies.assess")
SHIPPED = TUNE._Search.run_global


def loose(rtol: float):
    """``run_global`` with its Sobol throws flown at ``rtol`` (module docstring)."""

    def run_global(self, n_points: int) -> None:
        sampler = qmc.Sobol(d=len(self.free), scramble=True, seed=TUNE.GLOBAL_SEED)
        starts = list(sampler.random(n_points))[: self.max_flights]
        config = override(self.config, {"solver.rtol": rtol, "solver.atol": rtol / 100})
        rows = case_rows(config, [self.changes(u) for u in starts], parallel=True)
        scores = [TUNE._score(r, self.min_flight_s, self.unreturned) for r in rows]
        self.flights += len(starts)
        self._landed(len(starts))
        ranked = np.argsort(scores, kind="stable")
        top = [starts[i] for i in ranked[: TUNE.GLOBAL_STARTS]]
        self.search_from(top)  # the shipped local searches, at the default tolerance

    return run_global


def cost(rtol: float, repeat: int = 3) -> None:
    """Seconds of the Sobol stage of ``paper-v120`` (256 throws, both cores) at each tolerance."""
    config = override(default_config(), {"boomerang.preset": "paper-v120", "model.name": "bet"})
    box = {k: ASSESS.ENVELOPE[k] for k in ASSESS.ENVELOPE}
    u = qmc.Sobol(d=len(box), scramble=True, seed=TUNE.GLOBAL_SEED).random(256)
    lo = np.array([b[0] for b in box.values()])
    hi = np.array([b[1] for b in box.values()])
    changes = [dict(zip(box, lo + p * (hi - lo), strict=True)) for p in u]
    configs = {"default": config, f"rtol {rtol:g}": override(
        config, {"solver.rtol": rtol, "solver.atol": rtol / 100})}  # fmt: skip
    best = dict.fromkeys(configs, float("inf"))
    for _ in range(repeat):
        for label, c in configs.items():
            start = time.perf_counter()
            case_rows(c, changes, parallel=True)
            best[label] = min(best[label], time.perf_counter() - start)
    print("; ".join(f"{k}: {v:.2f} s" for k, v in best.items()), flush=True)


def main(argv: list[str]) -> int:
    rtol = float(argv[0]) if argv else 1e-4
    ASSESS.assess(override(default_config(), {"model.name": "bet"}), n=2, max_flights=2)
    cost(rtol)
    print("| design | Sobol stage | comes back | flights | miss of the throw found | "
          "catch rate | time |")  # fmt: skip
    print("| --- | --- | --- | ---: | ---: | ---: | ---: |")
    try:
        for name, config in designs().items():
            if config.model.name != "bet":
                continue
            for label, stage in (("default", SHIPPED), (f"rtol {rtol:g}", loose(rtol))):
                TUNE._Search.run_global = stage
                print(assessed_row(name, label, config), flush=True)
    finally:
        TUNE._Search.run_global = SHIPPED
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
