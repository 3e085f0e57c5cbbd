"""`make bench`: speed of boomsim's compiled paths against plain scipy baselines, same run.

Prints ratios; asserts nothing (timings never live in the test suite). Each section is a module
in this folder with a ``run() -> list[tuple[str, float, float]]`` returning
``(label, boomsim_seconds, baseline_seconds)``.
"""

from __future__ import annotations

import importlib
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

SECTIONS = [
    "bench_coefficients",
    "bench_paper_flight",
    "bench_dop853",
    "bench_bet",
    "bench_element_sum",
    "bench_lanes",
    "measure_bet",
    "bench_studies",
    "bench_fit",
    "bench_assess",
]


def best_of(func, repeat: int = 5, number: int = 1) -> float:
    """Best wall time of ``number`` calls, over ``repeat`` tries [s per call]."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            func()
        best = min(best, (time.perf_counter() - start) / number)
    return best


def main() -> None:
    print(f"{'benchmark':58s} {'boomsim':>12s} {'baseline':>12s} {'ratio':>9s}")
    for name in SECTIONS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:
                continue
            raise
        if not hasattr(module, "run"):
            continue
        for label, ours, base in module.run():
            if base != base:  # nan: a target without a baseline
                print(f"{label:58s} {ours * 1e3:10.3f}ms {'—':>12s} {'—':>9s}")
                continue
            ratio = base / ours if ours > 0 else float("inf")
            print(f"{label:58s} {ours * 1e3:10.3f}ms {base * 1e3:10.3f}ms {ratio:8.1f}x")


if __name__ == "__main__":
    main()
