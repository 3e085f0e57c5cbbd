"""The 6-DOF solver settings' error budget on whole flights (issue 22; docs/bet.md, "The
defaults chosen by the whole flight's error budget").

For each known return (``azuma-120``, ``paper-v120``, the example two-blader) and N throws
scattered around it (``benchmarks/measure_bet.SPREAD``, seed 1), flies a reference — the inflow
iterated to convergence (25 fixed-point iterations), rtol 1e-9 — and each candidate setting,
and prints the distance of the catch point (the ``returned`` event, else the end) from the
reference's, whether ``returned`` changed, and the rhs evaluations. Then the thrower's own
catch-point scatter (30 throws per case, seed 7, at the default settings).

    .venv/bin/python scripts/measure_error_budget.py [N]      # N = 6 (docs/bet.md): ~5 minutes
    .venv/bin/python scripts/measure_error_budget.py N --span

``--span`` measures the span rule instead (docs/bet.md, "Gauss stations by the error budget"):
the reference is also flown with :data:`REFERENCE_STATIONS` Gauss stations per blade, and the
candidates are the default settings with each of :data:`SPAN_CANDIDATES` stations, so that the
distance is the whole error of the flight a user gets: span rule, inflow and integrator.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

import boomsim
from boomsim.config import load_config
from boomsim.models.bet import kernel as bet_kernel
from boomsim.models.bet import model as bet_model
from boomsim.presets import returning_throw

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from measure_bet import SPREAD  # noqa: E402

#: (inflow solver, rtol, the wobble's tolerance factor); atol is rtol / 100 as in
#: the defaults. Factor 1 holds every component to rtol (the settings before the wobble's
#: tolerance was chosen), 10 is the default (``kernel.WOBBLE_TOLERANCE``).
CANDIDATES = [
    ("fixed-point", 1e-6, 1.0),
    ("secant", 1e-6, 1.0),
    ("secant", 1e-5, 1.0),
    ("secant", 3e-5, 1.0),
    ("secant", 1e-6, 10.0),
    ("secant", 1e-5, 10.0),
    ("secant", 1e-5, 30.0),
]
REFERENCE_ITERATIONS = 25
#: ``--span``: Gauss stations per blade of the reference (within 0.3–0.9 cm of 200 midpoints,
#: docs/bet.md "Span rule"), and of the candidates (default settings otherwise).
REFERENCE_STATIONS = 12
SPAN_CANDIDATES = (4, 5, 6)
_iterations = {"n": None}
_params = bet_model._params


def _params_with_iterations(config, n_elements=None):
    params, geometry, cl0 = _params(config, n_elements)
    if _iterations["n"] is not None:
        params = params._replace(inflow_iterations=_iterations["n"])
    return params, geometry, cl0


bet_model._params = _params_with_iterations


def cases() -> dict[str, boomsim.Config]:
    known = {
        name: boomsim.override(boomsim.default_config(), returning_throw(name))
        for name in ("azuma-120", "paper-v120")
    }
    example = load_config(ROOT / "examples" / "classic-two-blader.toml")
    return {"azuma-120": known["azuma-120"], "example": example, "paper-v120": known["paper-v120"]}


def scattered(rng, config, n: int) -> list[boomsim.Config]:
    """``config`` and ``n`` throws scattered around it."""
    out = [config]
    for _ in range(n):
        changes = {}
        for key, (kind, sd) in SPREAD.items():
            mean = getattr(config.throw, key)
            changes[f"throw.{key}"] = float(rng.normal(mean, sd * mean if kind == "rel" else sd))
        out.append(boomsim.override(config, changes))
    return out


def fly(
    config,
    solver: str,
    rtol: float,
    wobble: float,
    iterations: int | None = None,
    stations: int | None = None,
):
    _iterations["n"] = iterations
    default_wobble = bet_kernel.WOBBLE_TOLERANCE
    bet_kernel.WOBBLE_TOLERANCE = wobble  # read by integrate_bet at each call
    changes = {"model.inflow_solver": solver, "solver.rtol": rtol, "solver.atol": rtol * 1e-2}
    if stations is not None:
        changes["model.elements_per_blade"] = stations
    try:
        flight = boomsim.simulate(boomsim.override(config, changes))
    finally:
        _iterations["n"] = None
        bet_kernel.WOBBLE_TOLERANCE = default_wobble
    returned = bool(flight.returned)
    i = flight.returned_index if returned and flight.returned_index is not None else -1
    return np.asarray(flight.state[i, 0:3]), returned, int(flight.nfev)


def span_budget(n: int) -> None:
    """``--span``: the default settings with each of :data:`SPAN_CANDIDATES` stations against
    the reference with :data:`REFERENCE_STATIONS`."""
    rng = np.random.default_rng(1)
    wobble = bet_kernel.WOBBLE_TOLERANCE
    rows: dict[int, list[tuple[str, float, bool, int]]] = {k: [] for k in SPAN_CANDIDATES}
    for name, config in cases().items():
        for throw in scattered(rng, config, n):
            p_ref, ret_ref, _ = fly(
                throw, "fixed-point", 1e-9, 1.0, REFERENCE_ITERATIONS, REFERENCE_STATIONS
            )
            for k in SPAN_CANDIDATES:
                p, ret, nfev = fly(throw, "secant", 1e-5, wobble, stations=k)
                rows[k].append((name, float(np.linalg.norm(p - p_ref)), ret != ret_ref, nfev))
    print(
        f"stations (reference: {REFERENCE_STATIONS}, inflow converged, rtol 1e-9): catch-point "
        "distance (median, 90 %, worst), verdict changes, mean rhs evaluations; worst per case"
    )
    for k, found in rows.items():
        print(_summary_line(f"{k} stations", found))


def _summary_line(label: str, found: list[tuple[str, float, bool, int]]) -> str:
    """One candidate's line: the catch-point distances' median, 90 % and worst, the verdicts
    changed, the mean evaluations and the worst per case."""
    d = np.array([r[1] for r in found])
    per_case = ", ".join(
        f"{name} {max(r[1] for r in found if r[0] == name):.2f} m"
        for name in dict.fromkeys(r[0] for r in found)
    )
    return (
        f"{label}: {np.median(d):.3f} / {np.quantile(d, 0.9):.3f} / {d.max():.3f} m, "
        f"{sum(r[2] for r in found)}/{len(found)}, "
        f"{np.mean([r[3] for r in found]):.0f} evaluations; {per_case}"
    )


def main() -> None:
    args = [a for a in sys.argv[1:] if a != "--span"]
    n = int(args[0]) if args else 6
    if "--span" in sys.argv[1:]:
        span_budget(n)
        return
    rng = np.random.default_rng(1)
    rows: dict[tuple, list[tuple[str, float, bool, int]]] = {c: [] for c in CANDIDATES}
    for name, config in cases().items():
        for throw in scattered(rng, config, n):
            p_ref, ret_ref, _ = fly(throw, "fixed-point", 1e-9, 1.0, REFERENCE_ITERATIONS)
            for solver, rtol, wobble in CANDIDATES:
                p, ret, nfev = fly(throw, solver, rtol, wobble)
                rows[(solver, rtol, wobble)].append(
                    (name, float(np.linalg.norm(p - p_ref)), ret != ret_ref, nfev)
                )
    print("inflow, rtol, wobble factor: catch-point distance from the reference (median, 90 %, "
          "worst), verdict changes, mean rhs evaluations; worst per case")  # fmt: skip
    for (solver, rtol, wobble), found in rows.items():
        print(_summary_line(f"{solver:11s} {rtol:.0e} {wobble:4g}", found))
    rng = np.random.default_rng(7)
    for name, config in cases().items():
        throws = scattered(rng, config, 30)[1:]
        points = np.array(
            [fly(t, "secant", 1e-5, bet_kernel.WOBBLE_TOLERANCE)[0][:2] for t in throws]
        )
        rms = np.sqrt(((points - points.mean(axis=0)) ** 2).sum(axis=1).mean())
        print(f"thrower's catch-point scatter, {name}: {rms:.2f} m rms")


if __name__ == "__main__":
    main()
