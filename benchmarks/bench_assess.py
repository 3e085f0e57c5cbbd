"""Speed of ``boomsim assess`` for a preset (issue 13: an answer in under a minute on 2 cores).

A plain script (``python benchmarks/bench_assess.py``, or a section of ``make bench``): it prints,
it asserts nothing about time. The case: ``paper-v120`` in the 6-DOF model, which cannot return
inside the thrower's envelope, so the search runs until its local searches stall (at most
``assess.MAX_FLIGHTS``, 1,000 flights; 495 since the stall rule, issue 22) before the 200
dispersed throws. The baseline
is the same assessment with the dispersed throws flown on one thread (``backend="serial"``); the
two are interleaved, best of 5.
"""

from __future__ import annotations

import time

from boomsim.config import default_config, override
from boomsim.studies.assess import MAX_FLIGHTS, assess

CONFIG = override(default_config(), {"boomerang.preset": "paper-v120", "model.name": "bet"})


def _timed(backend: str) -> float:
    start = time.perf_counter()
    assess(CONFIG, backend=backend)
    return time.perf_counter() - start


def run(repeat: int = 5) -> list[tuple[str, float, float]]:
    """``(label, seconds all cores, seconds one thread)``, best of ``repeat`` interleaved."""
    assess(CONFIG, n=2, max_flights=2)  # compile
    ours, base = float("inf"), float("inf")
    for _ in range(repeat):
        ours = min(ours, _timed("parallel"))
        base = min(base, _timed("serial"))
    label = f"assess paper-v120 (bet): search (<= {MAX_FLIGHTS} flights) + 200 throws (<= 3 s)"
    return [(label, ours, base)]


if __name__ == "__main__":
    for label, t_ours, t_base in run():
        print(f"{label}: {t_ours:.1f} s on all cores, {t_base:.1f} s with serial throws")
