"""When a local search of ``assess`` trails another (issue 22; docs/planform.md, "When a search
trails").

Each design's envelope search (``assess``'s ``tune``: 256 Sobol throws, three local searches
with the stall rule) is flown once in lockstep with the trailing rule switched off, and every
local search's values are kept. A search's throws depend only on its own values, so the rule is
then applied to those values exactly (``_lockstep.Trailing``, the package's own decision): for
each rule, the flights each design's search would save and whether its answer (the best score
of all its searches) would change. The designs: those of ``measure_assess_starts.py`` in the
6-DOF model (sixteen, on which the rule was chosen) and twelve more (the held-out designs, on
which its margin was added; the printed table says which).

    .venv/bin/python scripts/measure_assess_trailing.py          # about 3 minutes on 2 cores
    .venv/bin/python scripts/measure_assess_trailing.py --time   # and assess itself, A/B

``--time``: ``assess`` of ``sport-triblader`` and ``paper-v120`` with the rule and without,
interleaved, best of 3 (wall time on every core; a shared host's noise is about 15 %).
"""

from __future__ import annotations

import functools
import importlib
import itertools
import sys
import time

from measure_assess_starts import designs

from boomsim.config import Config, default_config, override

TUNE = importlib.import_module("boomsim.studies.tune")
ASSESS = importlib.import_module("boomsim.studies.assess")
LOCKSTEP = importlib.import_module("boomsim.studies._lockstep")

#: The held-out designs: (preset, key, value) of each, named "preset, key=value".
_HELD_OUT = [
    ("triblader-98g", "model.inflow_gradient", False),
    ("sport-triblader", "model.span_loading", "elliptic"),
    ("sport-twoblader", "model.span_loading", "elliptic"),
    ("azuma-120", "model.rotational_stall", True),
    ("paper-typical", "section.name", "vassberg-2012"),
    ("triblader-52g", "section.name", "vassberg-2012"),
    ("sport-triblader", "section.name", "naca0012"),
    ("paper-v120", "model.finite_span", False),
    ("sport-triblader", "model.rotational_stall", True),
    ("sport-twoblader", "section.name", "flat-plate"),
    ("triblader-98g", "section.name", "flat-plate"),
    ("azuma-120", "model.spanwise_couple", False),
]
HELD_OUT: dict[str, dict[str, object]] = {
    f"{preset}, {key.split('.')[1]}={value}": {"boomerang.preset": preset, key: value}
    for preset, key, value in _HELD_OUT
}

#: The rules compared: (factor, margin [score units: m for a return], from the flight, lag).
RULES = [
    (factor, margin, after, 3)
    for factor, margin, after in itertools.product((1.5, 2.0), (0.0, 1.0, 2.0), (30, 45, 60))
]


def searched_values(config: Config) -> list[list[float]]:
    """Each local search's values in ``assess``'s search of ``config``, without the rule."""
    logs: list[list[float]] = []
    stalling = TUNE._stalling

    def logged(objective, flights):
        values: list[float] = []
        logs.append(values)

        def recorded(u):  # inside the stall rule: the flight that stalls it is counted too
            value = objective(u)
            values.append(float(value))
            return value

        return stalling(recorded, flights)

    kept = TUNE._stalling, TUNE._Search.overlap, TUNE.TRAIL_AFTER
    TUNE._stalling, TUNE._Search.overlap, TUNE.TRAIL_AFTER = logged, False, 10**9
    try:
        keys = tuple(ASSESS.ENVELOPE)
        TUNE.tune(
            config, keys, bounds=dict(ASSESS.ENVELOPE), target_m=0.5,
            max_flights=ASSESS.MAX_FLIGHTS, unreturned="turned_back",
            global_points=ASSESS.GLOBAL_POINTS[len(keys)], stall_flights=ASSESS.STALL_FLIGHTS,
        )  # fmt: skip
    finally:
        TUNE._stalling, TUNE._Search.overlap, TUNE.TRAIL_AFTER = kept
    return logs


def with_rule(values: list[list[float]], trailing) -> tuple[int, float]:
    """The flights the rule saves on these searches, and the best score they then reach."""
    ends = [len(v) for v in values]
    for i in range(trailing.after, max(ends)):
        seen = [v[:end] for v, end in zip(values, ends, strict=True)]
        behind = [k for k in range(len(values)) if ends[k] > i and trailing.ends(k, seen, i)]
        for k in behind:
            ends[k] = i
    best = min(min(v[:end]) for v, end in zip(values, ends, strict=True) if end)
    return sum(len(v) for v in values) - sum(ends), best


def _timed() -> None:
    ASSESS.assess(override(default_config(), {"model.name": "bet"}), n=2, max_flights=2)
    for name in ("sport-triblader", "paper-v120"):
        config = override(default_config(), {"boomerang.preset": name, "model.name": "bet"})
        best = {"without": float("inf"), "with": float("inf")}
        flights = {}
        kept = TUNE.TRAIL_AFTER
        try:
            for _ in range(3):
                for label, after in (("without", 10**9), ("with", kept)):
                    TUNE.TRAIL_AFTER = after
                    start = time.perf_counter()
                    result = ASSESS.assess(config)
                    best[label] = min(best[label], time.perf_counter() - start)
                    flights[label] = result.tuning.nfev
        finally:
            TUNE.TRAIL_AFTER = kept
        print(
            f"{name}: without the rule {best['without']:.2f} s ({flights['without']} flights), "
            f"with it {best['with']:.2f} s ({flights['with']} flights), best of 3"
        )


def main(argv: list[str]) -> int:
    ASSESS.assess(override(default_config(), {"model.name": "bet"}), n=2, max_flights=2)
    cases = {k: v for k, v in designs().items() if v.model.name == "bet"}
    held = {k: override(default_config(), {"model.name": "bet", **v}) for k, v in HELD_OUT.items()}
    values = {}
    for name, config in [*cases.items(), *held.items()]:
        values[name] = searched_values(config)
        print(f"{name}: local searches of {[len(v) for v in values[name]]} flights", flush=True)
    print()
    print(
        "| factor | margin | from flight | saved (chosen on) | saved (held out) | answers changed |"
    )
    print("| ---: | ---: | ---: | ---: | ---: | --- |")
    for factor, margin, after, lag in RULES:
        rule = functools.partial(TUNE._trails, factor=factor, margin=margin)
        trailing = LOCKSTEP.Trailing(rule, after, lag)
        saved = {"chosen": 0, "held": 0}
        changed = []
        for name, v in values.items():
            n, best = with_rule(v, trailing)
            saved["held" if name in held else "chosen"] += n
            before = min(min(x) for x in v if x)
            if best != before:
                changed.append(f"{name} {before:.3g} → {best:.3g}")
        print(
            f"| {factor:g} | {margin:g} | {after} | {saved['chosen']} | {saved['held']} | "
            f"{'; '.join(changed) or 'none'} |"
        )
    print()
    print("The package's rule (tune.TRAIL_*), design by design (flights of the whole search):")
    print()
    print("| design | flights without the rule | with it | best score without | with it |")
    print("| --- | ---: | ---: | ---: | ---: |")
    rule = LOCKSTEP.Trailing(TUNE._trails, TUNE.TRAIL_AFTER, TUNE.TRAIL_LAG)
    sobol = ASSESS.GLOBAL_POINTS[len(ASSESS.ENVELOPE)]
    for name, v in values.items():
        n, best = with_rule(v, rule)
        total = sobol + sum(len(x) for x in v)
        before = min(min(x) for x in v if x)
        mark = " (held out)" if name in held else ""
        print(f"| {name}{mark} | {total} | {total - n} | {before:.4g} | {best:.4g} |")
    if "--time" in argv:
        print()
        _timed()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
