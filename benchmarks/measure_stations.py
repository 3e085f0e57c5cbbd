"""Span rule: catch points with n Gauss stations per blade against 200 midpoints (docs/bet.md).

A plain script (``python benchmarks/measure_stations.py [--throws N] [--rtol R]``); it prints,
asserts nothing. For N thrower's throws scattered around each known return (the Monte Carlo
scatter of ``measure_bet.SPREAD``, seed 3), at a tight tolerance so that the integration error
is out of the way, it flies the boomerang with 200 midpoint elements per blade (the reference)
and with 5, 6, 7, 8 and 12 Gauss stations, and prints the distance between the catch points
(the returned event, or the end of the flight) [m]: per throw, then the median and the largest.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

STATIONS = (5, 6, 7, 8, 12)


def _catch(flight) -> np.ndarray:
    j = flight.returned_index if flight.returned_index is not None else -1
    return np.array([flight.series["x_m"][j], flight.series["y_m"][j]])


def _throw(name: str, rng: np.random.Generator) -> dict[str, float]:
    from boomsim.presets import RETURNING_THROWS
    from measure_bet import SPREAD

    throw = dict(RETURNING_THROWS[name])
    for key, (kind, sd) in SPREAD.items():
        z = sd * rng.standard_normal()
        throw[key] = throw[key] * (1.0 + z) if kind == "rel" else throw[key] + z
    return {f"throw.{k}": float(v) for k, v in throw.items()}


def main() -> None:
    import boomsim

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--throws", type=int, default=6, help="throws per known return")
    parser.add_argument("--rtol", type=float, default=1e-9)
    args = parser.parse_args()
    rng = np.random.default_rng(3)
    errors: dict[int, list[float]] = {n: [] for n in STATIONS}
    for name in ("paper-v120", "azuma-120"):
        for k in range(args.throws):
            base = boomsim.override(
                boomsim.default_config(),
                {
                    "model.name": "bet",
                    "boomerang.preset": name,
                    **_throw(name, rng),
                    "solver.rtol": args.rtol,
                    "solver.atol": args.rtol * 1e-2,
                },
            )
            midpoints = {"model.elements_per_blade": 200, "model.element_placement": "midpoint"}
            ref = _catch(boomsim.simulate(boomsim.override(base, midpoints)))
            line = []
            for n in STATIONS:
                flight = boomsim.simulate(boomsim.override(base, {"model.elements_per_blade": n}))
                d = float(np.hypot(*(_catch(flight) - ref)))
                errors[n].append(d)
                line.append(f"{n}: {100 * d:.1f} cm")
            print(f"{name} throw {k}: " + ", ".join(line), flush=True)
    for n, values in errors.items():
        print(f"{n} stations: median {100 * np.median(values):.1f} cm, largest "
              f"{100 * np.max(values):.1f} cm")  # fmt: skip


if __name__ == "__main__":
    main()
