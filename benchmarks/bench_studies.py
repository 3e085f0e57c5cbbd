"""Study throughput: flights per second of the batch engine against serial ``simulate()``.

The baseline is the plain way to run a study — ``simulate(override(base, case))`` in a Python
loop, one core. Measured: the compiled paper-model batch on one core (``backend="serial"``) and
on every core (``"parallel"``, numba prange), the same on a Dask LocalCluster of 1 and 2 workers
(cluster started and warmed before timing; its start-up is reported on its own), and BET flights
(through ``simulate`` on each backend) when the blade-element model runs.
"""

from __future__ import annotations

import time
import warnings

import numba
import numpy as np

import boomsim
from boomsim.presets import returning_throw
from boomsim.studies import sweep
from boomsim.studies._engine import warm_up

N_PAPER = 600
N_BET = 24


def _paper_grid(n: int) -> dict[str, list[float]]:
    side = int(np.ceil(np.sqrt(n)))
    return {
        "throw.speed_mps": [float(v) for v in np.linspace(17.0, 23.0, side)],
        "throw.spin_hz": [float(v) for v in np.linspace(8.0, 12.0, side)],
    }


def _n_cases(vary: dict[str, list[float]]) -> int:
    return int(np.prod([len(v) for v in vary.values()]))


def _baseline(base, vary) -> float:
    return _timed(lambda: _baseline_once(base, vary), repeat=2)


def _baseline_once(base, vary) -> None:
    cases = [
        {"throw.speed_mps": v, "throw.spin_hz": s}
        for v in vary["throw.speed_mps"]
        for s in vary["throw.spin_hz"]
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for case in cases:
            boomsim.simulate(boomsim.override(base, case)).summary()


def _timed(func, repeat: int = 3) -> float:
    """Best wall time of ``repeat`` runs [s] (the machine may be shared: best-of filters noise)."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        func()
        best = min(best, time.perf_counter() - start)
    return best


def _rate(n: int, seconds: float) -> str:
    return f"{n / seconds:,.0f}/s"


def run():
    from distributed import Client, LocalCluster

    rows = []
    cores = numba.get_num_threads()
    warm_up()
    for label, base in (
        ("default rtol 1e-6", boomsim.default_config()),
        (
            "rtol 1e-8",
            boomsim.override(boomsim.default_config(), {"solver.rtol": 1e-8, "solver.atol": 1e-10}),
        ),
    ):
        vary = _paper_grid(N_PAPER)
        n = _n_cases(vary)
        base_s = _baseline(base, vary)
        serial = _timed(lambda b=base, v=vary: sweep(b, v, backend="serial"), repeat=5)
        parallel = _timed(lambda b=base, v=vary: sweep(b, v, backend="parallel"), repeat=5)
        rows.append((f"paper {label}: {n} flights, 1 core ({_rate(n, serial)})", serial, base_s))
        rows.append(
            (f"paper {label}: {n} flights, {cores} cores ({_rate(n, parallel)})", parallel, base_s)
        )

    base = boomsim.default_config()
    vary = _paper_grid(N_PAPER)
    n = _n_cases(vary)
    base_s = _baseline(base, vary)
    dask_s = {}
    for workers in (1, 2):
        started = time.perf_counter()
        cluster = LocalCluster(
            n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
        )
        client = Client(cluster)
        sweep(base, {"throw.speed_mps": [20.0] * 2 * workers}, scheduler=client, chunk_size=1)
        up = time.perf_counter() - started
        dask_s[workers] = _timed(lambda c=client: sweep(base, vary, scheduler=c, chunk_size=50))
        rows.append(
            (
                f"paper: {n} flights, Dask {workers} worker(s) ({_rate(n, dask_s[workers])}, "
                f"start-up {up:.1f} s)",
                dask_s[workers],
                base_s,
            )
        )
        if workers == 2:
            rows.extend(_bet_rows(client))
        client.close()
        cluster.close()
    print(f"Dask scaling 1 → 2 workers: {dask_s[1] / dask_s[2]:.2f}x")
    return rows


def _bet_rows(client):
    bet = boomsim.override(boomsim.default_config(), {"model.name": "bet"})
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            boomsim.simulate(bet)
    except boomsim.ConfigError:
        return []
    cores = numba.get_num_threads()
    vary = {
        "throw.speed_mps": [float(v) for v in np.linspace(18.0, 22.0, N_BET // 4)],
        "throw.spin_hz": [9.0, 10.0, 11.0, 12.0],
    }
    n = _n_cases(vary)
    base_s = _baseline(bet, vary)
    sweep(bet, {"throw.speed_mps": [20.0] * 4}, scheduler=client, chunk_size=1)  # warm workers
    serial = _timed(lambda: sweep(bet, vary, backend="serial"))
    threads = _timed(lambda: sweep(bet, vary, backend="parallel"))
    dask = _timed(lambda: sweep(bet, vary, scheduler=client, chunk_size=3))
    rows = [
        (f"bet default throw: {n} flights, 1 core ({_rate(n, serial)})", serial, base_s),
        (f"bet default throw: {n} flights, {cores} threads ({_rate(n, threads)})", threads, base_s),
        (f"bet default throw: {n} flights, Dask 2 workers ({_rate(n, dask)})", dask, base_s),
    ]
    v120 = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    speeds = {"throw.speed_mps": [31.0, 31.2, 31.4, 31.6]}
    n = len(speeds["throw.speed_mps"])
    base_s = _timed(lambda: _baseline_cases(v120, speeds), repeat=2)
    serial = _timed(lambda: sweep(v120, speeds, backend="serial"), repeat=2)
    threads = _timed(lambda: sweep(v120, speeds, backend="parallel"), repeat=2)
    rows += [
        (f"bet paper-v120 known return: {n} flights, 1 core ({_rate(n, serial)})", serial, base_s),
        (
            f"bet paper-v120 known return: {n} flights, {cores} threads ({_rate(n, threads)})",
            threads,
            base_s,
        ),
    ]
    return rows


def _baseline_cases(base, vary) -> None:
    key, values = next(iter(vary.items()))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for value in values:
            boomsim.simulate(boomsim.override(base, {key: value})).summary()


if __name__ == "__main__":
    for label, ours, base in run():
        print(f"{label:72s} {ours:8.3f} s vs serial simulate() {base:8.3f} s = {base / ours:.2f}x")
