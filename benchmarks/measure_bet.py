"""Cost of real 6-DOF returns (issues 14, 22): steps, rejections, rhs evaluations, time, flights/s.

A plain script (``python benchmarks/measure_bet.py [--mc N]``), also a ``make bench`` section
(:func:`run`). It asserts nothing about time. For each known return of
``boomsim.presets.RETURNING_THROWS`` (default tolerances, the standard section's polars) it
prints the accepted and rejected steps, rhs evaluations, miss distance and the wall time (best of
5), interleaved with the default paper-model flight in the same process, and the ratio. With
``--mc N`` it also runs ``boomsim.studies.montecarlo`` of the paper-v120 throw with a thrower's
dispersion (:data:`ISSUE_SPREAD`, issue 22's: speed and spin 5 %, angles 1°) end to end on every
core, and prints flights/s. The ``make bench`` section also flies the settings before issue 22
(:data:`BEFORE`) in the same run, interleaved, for the ratios.

Rejected steps come from the evaluation count: Dormand–Prince 5(4) with FSAL costs 6 rhs
evaluations per attempted step plus 2 at the start (``nfev = 2 + 6·(accepted + rejected)``).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

#: A thrower's release scatter around a known return (one standard deviation: 3 % speed, 3 %
#: spin, 1.5° launch angle, 1° elevation, 0.5° disc incidence), centred on ``RETURNING_THROWS``.
SPREAD = {
    "speed_mps": ("rel", 0.03),
    "spin_hz": ("rel", 0.03),
    "launch_angle_deg": ("abs", 1.5),
    "elevation_deg": ("abs", 1.0),
    "disc_aoa_deg": ("abs", 0.5),
}


#: The scatter of issue 22's Monte Carlo target (1σ: speed and spin 5 %, every angle 1°).
ISSUE_SPREAD = {
    "speed_mps": ("rel", 0.05),
    "spin_hz": ("rel", 0.05),
    "launch_angle_deg": ("abs", 1.0),
    "elevation_deg": ("abs", 1.0),
    "disc_aoa_deg": ("abs", 1.0),
}

#: The 6-DOF solver settings before issue 22 (3 fixed-point inflow iterations, rtol 1e-6), the
#: same-run baseline of the settings chosen then (the defaults: secant inflow, rtol 1e-5).
BEFORE = {"model.inflow_solver": "fixed-point", "solver.rtol": 1e-6, "solver.atol": 1e-8}


def dispersion(name: str = "paper-v120", spread: dict | None = None) -> dict[str, str]:
    """``montecarlo`` dispersion of a thrower around the known return of preset ``name``."""
    from boomsim.presets import RETURNING_THROWS

    spread = SPREAD if spread is None else spread
    out = {}
    for key, mean in RETURNING_THROWS[name].items():
        kind, sd = spread[key]
        out[f"throw.{key}"] = f"normal({mean}, {sd * mean if kind == 'rel' else sd:.3g})"
    return out


def _interleaved_best(funcs, repeat: int = 5, clock=time.perf_counter) -> list[float]:
    """Best time of each function [s] on ``clock``, calls interleaved ``repeat`` times.

    ``time.perf_counter`` is wall time; ``time.thread_time`` the CPU time of this thread, which
    leaves out the time the thread waits for a core on a shared machine.
    """
    best = [float("inf")] * len(funcs)
    for _ in range(repeat):
        for i, func in enumerate(funcs):
            start = clock()
            func()
            best[i] = min(best[i], clock() - start)
    return best


def steps_of(config) -> dict[str, float]:
    """Accepted and rejected steps, rhs evaluations and miss of a 6-DOF flight of ``config``."""
    import boomsim
    from boomsim.models.bet.dynamics import integrate_bet
    from boomsim.models.bet.model import _initial_state, _params

    params, _, _ = _params(config)
    rtol, atol = config.solver.tolerances("bet")
    sol = integrate_bet(
        params, _initial_state(config), config.solver.max_time_s, rtol, atol,
        max_steps=config.solver.max_steps,
    )  # fmt: skip
    accepted = sol.t.size - 1
    flight = boomsim.simulate(config)
    summary = flight.summary()
    return {
        "accepted": accepted,
        "rejected": (sol.nfev - 2) // 6 - accepted,
        "nfev": sol.nfev,
        "returned": summary["returned"],
        "miss_m": summary["miss_distance_m"],
        "time_s": summary["flight_time_s"],
        "spin_return_hz": summary["spin_return_hz"],
    }


def measure_returns(repeat: int = 5, settings: dict | None = None) -> list[dict]:
    """One row per known return: step counts, miss, best time and ratio to the paper flight
    (``settings``: dotted-key changes to the 6-DOF flight, e.g. :data:`BEFORE`)."""
    import boomsim
    from boomsim.presets import RETURNING_THROWS, returning_throw

    paper = boomsim.default_config()
    boomsim.simulate(paper)
    rows = []
    for name in RETURNING_THROWS:
        config = boomsim.override(boomsim.default_config(), returning_throw(name))
        config = boomsim.override(config, settings or {})
        row = {"preset": name, **steps_of(config)}
        bet_s, paper_s = _interleaved_best(
            [lambda c=config: boomsim.simulate(c), lambda: boomsim.simulate(paper)], repeat
        )
        flights = [lambda c=config: boomsim.simulate(c), lambda: boomsim.simulate(paper)]
        bet_cpu, paper_cpu = _interleaved_best(flights, repeat, time.thread_time)
        row.update(bet_ms=1e3 * bet_s, paper_ms=1e3 * paper_s, ratio=bet_s / paper_s)
        row.update(us_per_eval=1e6 * bet_s / row["nfev"])
        row.update(bet_cpu_ms=1e3 * bet_cpu, paper_cpu_ms=1e3 * paper_cpu)
        rows.append(row)
    return rows


def measure_montecarlo(
    n: int, repeat: int = 1, spread: dict | None = None, settings_list: tuple = ({},)
) -> list[dict[str, float]]:
    """End-to-end Monte Carlo of the paper-v120 return, one dict per entry of
    ``settings_list`` (dotted-key changes to the flight): flights/s (the best of ``repeat``
    runs of ``n`` throws, the settings interleaved, and each run's), and the returned
    fraction."""
    import tempfile

    import boomsim
    from boomsim.presets import returning_throw
    from boomsim.studies import montecarlo

    base = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    configs = [boomsim.override(base, s) for s in settings_list]
    disperse = dispersion("paper-v120", spread)
    for config in configs:
        montecarlo(config, disperse, n=4, seed=1)  # warm-up (compile or cache load)
    rates: list[list[float]] = [[] for _ in configs]
    returned = [0.0] * len(configs)
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(repeat):
            for i, config in enumerate(configs):
                start = time.perf_counter()
                out = Path(tmp) / f"mc{k}_{i}.parquet"
                result = montecarlo(config, disperse, n=n, seed=0, out=out)
                rates[i].append(n / (time.perf_counter() - start))
                returned[i] = float(result.table["returned"].fillna(False).astype(bool).mean())
    return [
        {
            "n": n,
            "wall_s": n / max(r),
            "flights_per_s": max(r),
            "runs": r,
            "returned_fraction": f,
        }
        for r, f in zip(rates, returned, strict=True)
    ]


def measure_cli(n: int = 2000, repeat: int = 3) -> dict[str, object]:
    """The issue's end-to-end measure: ``boomsim montecarlo --model bet --preset paper-v120
    --known-throw`` with the issue's scatter (:data:`ISSUE_SPREAD`) as a new process, start-up,
    table and plot included; the best of ``repeat`` runs of ``n`` throws, and the fixed cost (the
    same command with 10 throws)."""
    import shutil
    import subprocess
    import tempfile

    exe = shutil.which("boomsim", path=str(Path(sys.executable).parent)) or "boomsim"
    args = [exe, "montecarlo", "--model", "bet", "--preset", "paper-v120", "--known-throw"]
    for key, spec in dispersion("paper-v120", ISSUE_SPREAD).items():
        args += ["--disperse", f"{key}={spec.replace(' ', '')}"]

    def once(throws: int) -> float:
        with tempfile.TemporaryDirectory() as tmp:
            out = ["--n", str(throws), "--out", str(Path(tmp) / "mc.parquet"), "--json"]
            start = time.perf_counter()
            subprocess.run([*args, *out, "--no-progress"], check=True, capture_output=True)
            return time.perf_counter() - start

    once(10)  # the numba cache warm
    runs = [once(n) for _ in range(repeat)]
    fixed = min(once(10) for _ in range(repeat))
    return {"n": n, "flights_per_s": n / min(runs), "runs": [n / r for r in runs], "fixed_s": fixed}


def run():
    """``make bench`` section (issue 22's targets): the known returns under the settings
    before (:data:`BEFORE`) and now, against the paper flight; the Monte Carlo of the
    paper-v120 return with the issue's scatter, before and now (n = 400, interleaved, best of
    5), and now at the target's n = 2,000 (best of 3)."""
    out = []
    now_rows = measure_returns()
    before_rows = measure_returns(settings=BEFORE)
    for now, before in zip(now_rows, before_rows, strict=True):
        for tag, row in (("before", before), ("now", now)):
            label = (
                f"6-DOF {row['preset']} return, {tag}: {row['nfev']} evals x "
                f"{row['us_per_eval']:.2f} us = {row['ratio']:.0f}x paper (<= 20x)"
            )
            out.append((label, row["bet_ms"] / 1e3, row["paper_ms"] / 1e3))
        out.append(
            (f"6-DOF {now['preset']} return: now against before", now["bet_ms"] / 1e3,
             before["bet_ms"] / 1e3)
        )  # fmt: skip
    now_mc, before_mc = measure_montecarlo(400, 5, ISSUE_SPREAD, ({}, BEFORE))
    out.append(
        (
            f"6-DOF Monte Carlo paper-v120 n=400: now {now_mc['flights_per_s']:.1f}, before "
            f"{before_mc['flights_per_s']:.1f} flights/s",
            1.0 / now_mc["flights_per_s"],
            1.0 / before_mc["flights_per_s"],
        )
    )
    (mc,) = measure_montecarlo(2000, 3, ISSUE_SPREAD)
    out.append(
        (
            f"6-DOF Monte Carlo paper-v120 n=2000, best of 3: {mc['flights_per_s']:.1f} "
            "flights/s (target >= 150)",
            1.0 / mc["flights_per_s"],
            1.0 / 150.0,
        )
    )
    cli = measure_cli()
    out.append(
        (
            f"the same as `boomsim montecarlo`, process start-up included, best of 3: "
            f"{cli['flights_per_s']:.1f} flights/s (fixed cost {cli['fixed_s']:.1f} s)",
            1.0 / cli["flights_per_s"],
            1.0 / 150.0,
        )
    )
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mc", type=int, default=0, help="Monte Carlo throws (0: none)")
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    for row in measure_returns(args.repeat):
        print(
            f"{row['preset']:12s} returned={row['returned']} miss={row['miss_m']:.3f} m "
            f"t={row['time_s']:.2f} s spin_ret={row['spin_return_hz']:.2f} Hz  "
            f"steps={row['accepted']} rejected={row['rejected']} nfev={row['nfev']}  "
            f"bet={row['bet_ms']:.2f} ms paper={row['paper_ms']:.3f} ms ratio={row['ratio']:.0f}x "
            f"(CPU: {row['bet_cpu_ms']:.2f} / {row['paper_cpu_ms']:.3f} ms = "
            f"{row['bet_cpu_ms'] / row['paper_cpu_ms']:.0f}x)"
        )
    if args.mc:
        (mc,) = measure_montecarlo(args.mc, args.repeat, ISSUE_SPREAD)
        runs = ", ".join(f"{r:.1f}" for r in mc["runs"])
        print(
            f"montecarlo paper-v120 n={mc['n']}: best {mc['wall_s']:.2f} s, "
            f"{mc['flights_per_s']:.1f} flights/s (runs: {runs}), "
            f"returned {100 * mc['returned_fraction']:.0f} %"
        )
        cli = measure_cli(args.mc, args.repeat)
        runs = ", ".join(f"{r:.1f}" for r in cli["runs"])
        print(
            f"boomsim montecarlo (a new process) n={cli['n']}: {cli['flights_per_s']:.1f} "
            f"flights/s (runs: {runs}), fixed cost {cli['fixed_s']:.2f} s"
        )


if __name__ == "__main__":
    main()
