"""Speed of ``boomsim assess`` for a preset (issue 13: an answer in under a minute on 2 cores).

A plain script (``python benchmarks/bench_assess.py``, or a section of ``make bench``): it prints,
it asserts nothing about time. The case: ``paper-v120`` in the 6-DOF model, which cannot return
inside the thrower's envelope, so the search runs until its local searches stall (at most
``assess.MAX_FLIGHTS``, 1,000 flights; 477 since the stall and trailing rules, issue 22)
before the 200 dispersed throws. The baseline is the same assessment with the dispersed
throws flown on one thread (``backend="serial"``); the two are interleaved, best of 5. The same
assessment with the local searches overlapped (the default, ``tune._Search.overlap``) against
their lockstep rounds (the same flights), interleaved, best of 5. Then every other preset once
per round, best of 2 (issue 22's target is any preset's ``assess`` in 3 s; they have no
baseline: ``nan``).
"""

from __future__ import annotations

import importlib
import time

from boomsim.config import default_config, override
from boomsim.studies.assess import MAX_FLIGHTS, assess

_SEARCH = importlib.import_module("boomsim.studies.tune")._Search

CONFIG = override(default_config(), {"boomerang.preset": "paper-v120", "model.name": "bet"})
#: The other presets, each assessed too (issue 22: "assess of a preset ... <= 3 s").
OTHER_PRESETS = (
    "paper-typical",
    "azuma-120",
    "triblader-98g",
    "triblader-52g",
    "sport-triblader",
    "sport-twoblader",
)


def _timed(backend: str, config=CONFIG, overlap: bool = True) -> float:
    _SEARCH.overlap = overlap
    try:
        start = time.perf_counter()
        assess(config, backend=backend)
        return time.perf_counter() - start
    finally:
        _SEARCH.overlap = True


def run(repeat: int = 5) -> list[tuple[str, float, float]]:
    """``(label, seconds all cores, seconds one thread)``, best of ``repeat`` interleaved."""
    assess(CONFIG, n=2, max_flights=2)  # compile
    ours, base = float("inf"), float("inf")
    for _ in range(repeat):
        ours = min(ours, _timed("parallel"))
        base = min(base, _timed("serial"))
    label = f"assess paper-v120 (bet): search (<= {MAX_FLIGHTS} flights) + 200 throws (<= 3 s)"
    rows = [(label, ours, base)]
    overlapped, lockstep = float("inf"), float("inf")
    for _ in range(repeat):
        overlapped = min(overlapped, _timed("parallel"))
        lockstep = min(lockstep, _timed("parallel", overlap=False))
    rows.append(("assess paper-v120 (bet), local searches overlapped", overlapped, lockstep))
    others = {name: float("inf") for name in OTHER_PRESETS}
    for _ in range(2):
        for name in OTHER_PRESETS:
            config = override(default_config(), {"boomerang.preset": name, "model.name": "bet"})
            others[name] = min(others[name], _timed("parallel", config))
    for name, seconds in others.items():
        rows.append((f"assess {name} (bet), best of 2 (<= 3 s)", seconds, float("nan")))
    return rows


if __name__ == "__main__":
    for label, t_ours, t_base in run():
        other = "in lockstep rounds" if "overlapped" in label else "with serial throws"
        serial = f", {t_base:.1f} s {other}" if t_base == t_base else ""
        print(f"{label}: {t_ours:.1f} s on all cores{serial}")
