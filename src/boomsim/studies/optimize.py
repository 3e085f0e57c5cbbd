"""Design optimisation: the design that best meets an objective, within bounds on some keys.

The search is :func:`scipy.optimize.differential_evolution` (a global, derivative-free method: the
outcomes of a flight jump where a throw stops coming back, so gradients are useless) over the
varied keys — planform keys of one arm or of every arm (``boomerang.arms[*].coning_deg``, see
:mod:`boomsim.studies._keys`), mass, section and throw keys. Each generation's designs go to
``differential_evolution`` through its ``workers=`` map: they are flown together as one batch of
the study engine (:func:`boomsim.studies._engine.execute`), so on every core or on Dask like the
other studies, with the same rows whatever the backend. A design is its nominal flight, plus, for
a catch rate, a thrower's dispersed throws of it (:data:`boomsim.studies.assess.DISPERSION`, the
same standard-normal draws for every design: the designs are compared on the same throws).

Objectives and constraints are in :mod:`boomsim.studies._objectives`. With ``out``, every
evaluated design is stored as it is evaluated (``points/part-NNNNNN.parquet`` next to
``study.json``); ``resume=True`` reads them back, and the search — deterministic for a seed —
asks for the same designs again and is answered from the store instead of flying them.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim._config_text import SEED_MAX, short_repr
from boomsim._format import ITEMS
from boomsim.config import Config, ConfigError, dump_toml, override
from boomsim.studies._engine import default_chunk_size
from boomsim.studies._keys import (
    KeySpec,
    changes_for,
    check_overlaps,
    key_spec,
    set_keys,
    value_of,
)
from boomsim.studies._objectives import (
    OBJECTIVES,
    PENALTY,
    Constraint,
    all_constraints,
    objective_of,
    parse_constraint,
)
from boomsim.studies._search import ROW_KEYS, Evaluator, Runner, Store, atomic, py
from boomsim.studies._study import resolve_backend
from boomsim.studies.assess import CATCH_RADIUS_M, DISPERSION, check_catch_radius

__all__ = [
    "OBJECTIVES",
    "OptimizeResult",
    "check_inputs",
    "optimize",
    "parse_bounds",
    "set_keys",
]

#: Dispersed throws per design for a catch rate (a small sample: the search compares designs on
#: the same throws; ``boomsim assess`` gives the verdict of the best one with 200).
DEFAULT_THROWS = 16
DEFAULT_BUDGET = 200
_PAPER_THROW_KEYS = ("throw.speed_mps", "throw.spin_hz", "throw.launch_angle_deg")


def parse_bounds(text: str) -> tuple[str, tuple[float, float]]:
    """``KEY=LO:HI`` → ``(key, (lo, hi))`` (checked against the schema by :func:`optimize`)."""
    from boomsim._config_text import short_repr

    shown = short_repr(text)
    key, eq, spec = str(text).partition("=")
    parts = spec.split(":")
    if not eq or len(parts) != 2:
        raise ConfigError(f"--vary {shown}: expected KEY=LO:HI, e.g. throw.spin_hz=8:14")
    try:
        low, high = float(parts[0]), float(parts[1])
    except ValueError:
        raise ConfigError(f"--vary {shown}: LO and HI must be numbers") from None
    return key.strip(), (low, high)


@dataclass(frozen=True)
class OptimizeResult:
    """The outcome of :func:`optimize`.

    Attributes
    ----------
    config : Config
        The best design (``best.toml``).
    values : dict of str to float
        Its value of each varied key (the key's unit).
    objective : str
        The objective's name; ``value`` its value for the best design (None when it has none).
    feasible : bool
        The best design meets every constraint.
    metrics : dict
        The best design's nominal flight summary, ``mass_kg``, ``caught`` and ``catch_rate``.
    table : DataFrame
        Every design the search asked for, in order: ``eval``, ``generation``, a column per
        varied key, ``objective``, ``score``, ``violation``, ``feasible``, ``catch_rate``,
        ``mass_kg``, ``caught``, the nominal flight's summary keys, ``x/y_return_m``, ``error``,
        ``warnings``.
    nfev, computed, resumed : int
        Designs evaluated; of them flown in this call, and read back from the store.
    flights : int
        Flights flown in this call (a design is one, or 1 + ``n_throws`` for a catch rate).
    nit : int
        Generations after the first population.
    message : str
    bounds : dict of str to (float, float)
    files : dict of str to Path
        ``results_csv``, ``results_parquet``, ``best_toml``, ``store`` when ``out`` was given.
    warnings : list of str
        Distinct warnings raised while the designs were built and flown.
    catch_radius_m : float
        The catch radius of ``caught`` and of the catch rate [m].
    start : dict of str to float or None
        The design it started from (the config's values of the varied keys), flown first; None
        when it was left out, and then ``start_missing`` says why.
    start_missing : str
    """

    config: Config
    values: dict[str, float]
    objective: str
    value: float | None
    feasible: bool
    metrics: dict[str, Any]
    table: pd.DataFrame
    nfev: int
    computed: int
    resumed: int
    flights: int
    nit: int
    message: str
    bounds: dict[str, tuple[float, float]] = field(default_factory=dict)
    files: dict[str, Path] = field(default_factory=dict)
    warnings: list[str] = field(default_factory=list)
    catch_radius_m: float = CATCH_RADIUS_M
    start: dict[str, float] | None = None
    start_missing: str = ""

    def to_dict(self) -> dict[str, Any]:
        """The answer as JSON-ready numbers (``boomsim optimize --json``, the page's panel):
        ``objective``, ``value``, ``feasible``, ``values``, ``bounds``, ``metrics``, ``nfev``,
        ``computed``, ``resumed``, ``flights``, ``generations``, ``message``, ``files``,
        ``catch_radius_m``, ``start`` and ``start_missing`` (NaN is None)."""
        return {
            "objective": self.objective,
            "value": py(self.value),
            "feasible": self.feasible,
            "values": self.values,
            "bounds": {k: list(v) for k, v in self.bounds.items()},
            "metrics": {k: py(v) for k, v in self.metrics.items()},
            "nfev": self.nfev,
            "computed": self.computed,
            "resumed": self.resumed,
            "flights": self.flights,
            "generations": self.nit + 1,
            "message": self.message,
            "files": {k: str(v) for k, v in self.files.items()},
            "catch_radius_m": self.catch_radius_m,
            "start": self.start,
            "start_missing": self.start_missing or None,
        }

    def to_toml(self) -> str:
        """The best design as TOML (``best.toml``): a header saying the objective, the value
        found and the varied keys' values, then the config."""
        from boomsim._version import __version__

        lines = [
            f"# boomsim {__version__} optimize: the best design found ({self.objective} = "
            f"{_num(self.value)}, {'meets' if self.feasible else 'MISSES'} the constraints).",
            f"# Flown with the {self.config.model.name} model; fly it: boomsim fly best.toml",
        ]
        lines += [f"# {k} = {v:.6g}" for k, v in self.values.items()]
        return "\n".join(lines) + "\n\n" + dump_toml(self.config)


def _draws(config: Config, n: int, seed: int) -> tuple[np.ndarray, tuple[str, ...]]:
    keys = _PAPER_THROW_KEYS if config.model.name == "paper" else tuple(DISPERSION)
    return np.random.default_rng(seed).standard_normal((n, len(keys))), keys


def _stripped(vary: Any) -> Any:
    """``vary`` keyed by its keys as the schema reads them, without the spaces around them
    (``" throw.speed_mps"`` had been a KeyError, an internal error on the page: a review), each
    once."""
    if not isinstance(vary, Mapping):
        return vary
    out: dict[Any, Any] = {}
    for key, bounds in vary.items():
        name = key.strip() if isinstance(key, str) else key
        if name in out:
            raise ConfigError(f"--vary {name}: given twice")
        out[name] = bounds
    return out


def _specs(config: Config, vary: Mapping[str, Sequence[float]]) -> dict[str, KeySpec]:
    if not isinstance(vary, Mapping) or not vary:
        raise ConfigError("--vary: give at least one KEY=LO:HI (e.g. throw.spin_hz=8:14)")
    specs = {}
    for key, bounds in vary.items():
        spec = key_spec(key, config)
        try:
            low, high = (float(v) for v in bounds)
        except (TypeError, ValueError):
            raise ConfigError(f"--vary {key}: bounds are (LO, HI), got {bounds!r}") from None
        spec.check_range(low, high, f"--vary {key}={low:g}:{high:g}")
        specs[spec.key] = spec
    check_overlaps(specs)
    for low_or_high in (0, 1):  # the corners the schema checks as a whole (arms with radius_m …)
        corner = {k: float(vary[k][low_or_high]) for k in vary}
        try:
            override(config, changes_for(config, corner, specs))
        except ConfigError as exc:
            shown = ", ".join(f"{k}={v:g}" for k, v in corner.items())
            raise ConfigError(f"--vary {shown}: {str(exc).splitlines()[0]}") from None
    return specs


def _budgeted(n_keys: int, budget: int, popsize: int | None) -> tuple[int, int]:
    """``(popsize, maxiter)`` of ``differential_evolution`` for at most ``budget`` designs."""
    if isinstance(budget, bool) or not isinstance(budget, int) or budget < 1:
        raise ConfigError(f"--budget {budget!r}: a whole number of designs, allowed [1, inf)")
    chosen = popsize is not None
    if popsize is None:  # scipy's 15 per key, fewer when the budget would give < 6 generations
        popsize = max(4, min(15, budget // (6 * n_keys)))
    if isinstance(popsize, bool) or not isinstance(popsize, int) or popsize < 1:
        raise ConfigError(f"--popsize {popsize!r}: a whole number, allowed [1, inf)")
    population = max(popsize * n_keys, 5)
    if budget < population:
        if population > popsize * n_keys:  # SciPy's population is never smaller than 5
            why = f"SciPy's fewest; raise --budget to {population}"
        elif chosen:
            why = f"{popsize} per varied key; lower --popsize or raise --budget"
        else:  # without --popsize (the API has none) its default is already the fewest
            why = f"{popsize} per varied key, the fewest; raise --budget to {population}"
            why += " or vary fewer keys" if n_keys > 1 else ""
        raise ConfigError(
            f"--budget {budget}: at least one population of {population} designs ({why})"
        )
    return popsize, budget // population - 1


@dataclass(frozen=True)
class _Plan:
    """A checked optimisation: what :func:`check_inputs` validates before anything is flown."""

    goal: Any
    rules: list[Constraint]
    specs: dict[str, KeySpec]
    box: dict[str, tuple[float, float]]
    popsize: int
    maxiter: int
    throws: np.ndarray
    throw_keys: tuple[str, ...]
    definition: dict[str, Any]
    catch_radius_m: float = CATCH_RADIUS_M
    #: The design it starts from, in the first population (:func:`start_of`); None when the
    #: config gives a varied key no value inside its bounds, and then why (``start_missing``).
    start: np.ndarray | None = None
    start_missing: str = ""

    def store(self, out: str | Path) -> Store:
        return _store(out, self.definition, self.popsize)


def _store(out: str | Path, definition: dict[str, Any], popsize: int | None = None) -> Store:
    """The store of the optimisation ``definition`` in ``out`` (its settings: ``popsize``)."""
    from boomsim.studies._store import fingerprint

    settings = {} if popsize is None else {"popsize": popsize}
    return Store(Path(out), fingerprint("optimize", definition, []), definition, settings)


#: The search stops early once every design of a generation meets the constraints and their
#: scores agree to this share of their size (else it runs its whole budget).
CONVERGED = 1e-4


def _converged(intermediate_result: Any) -> bool:
    """``differential_evolution``'s callback (scipy passes the population to a parameter of this
    name): True (stop) once the population has converged."""
    energies = np.asarray(intermediate_result.population_energies, dtype=float)
    if not np.all(energies < PENALTY):
        return False
    return bool(np.ptp(energies) <= CONVERGED * max(float(np.mean(np.abs(energies))), 1e-9))


def start_of(
    config: Config, specs: Mapping[str, KeySpec], box: Mapping[str, tuple[float, float]]
) -> tuple[np.ndarray | None, str]:
    """The config's own values of the varied keys, as ``differential_evolution``'s ``x0`` (it
    takes the first place of the first population, so the design the search starts from is
    flown and the answer is never worse than it), and ``""``; or None and why not: a key has no
    value in ``config`` (unset, or ``[*]`` over arms that differ), or one lies outside its
    bounds. A value on a bound is kept inside SciPy's unit box, which its rounding could leave
    (it refuses such an ``x0``): the design flown first may then differ in the last bit."""
    values = []
    for key, spec in specs.items():
        value = value_of(config, spec)
        low, high = box[key]
        if value is None:
            why = "it is unset"
            if spec.entries:
                why = f"its {ITEMS[spec.entries]}s' values differ or it is unset"
            return None, f"{spec.shown} has no one value in the config ({why})"
        if not low <= value <= high:
            return None, f"{spec.shown} = {value:g} lies outside {low:g}:{high:g}"
        values.append(_inside_unit_box(value, low, high))
    return np.array(values, dtype=float), ""


def _inside_unit_box(value: float, low: float, high: float) -> float:
    """``value`` (in ``[low, high]``) moved toward the middle by as few ulps as make SciPy's
    scaling of it (``(x − (low + high)/2) / |high − low| + 1/2``) land in ``[0, 1]``."""
    middle, width = 0.5 * (low + high), abs(high - low)
    for _ in range(8):
        u = (value - middle) * (1.0 / width) + 0.5
        if 0.0 <= u <= 1.0:
            break
        value = float(np.nextafter(value, middle))
    return value


def check_inputs(
    config: Config,
    vary: Mapping[str, Sequence[float]],
    objective: str,
    constraints: Sequence[str | Constraint] = (),
    *,
    budget: int = DEFAULT_BUDGET,
    popsize: int | None = None,
    seed: int = 0,
    n_throws: int = DEFAULT_THROWS,
    out: str | Path | None = None,
    resume: bool = False,
    catch_radius_m: float = CATCH_RADIUS_M,
) -> _Plan:
    """Check the arguments of :func:`optimize` (same names) without flying; raise ConfigError
    naming the first bad one (the command line calls it before its progress bar)."""
    if not isinstance(config, Config):
        raise TypeError(f"optimize expects a boomsim Config, got {type(config).__name__}")
    goal = objective_of(objective)
    if isinstance(constraints, str):  # iterated, it was its letters ("--constraint 'c'")
        raise TypeError(
            f"constraints must be a sequence of texts, got the text {short_repr(constraints)} "
            f"(write [{short_repr(constraints)}])"
        )
    given = [c if isinstance(c, Constraint) else parse_constraint(c) for c in constraints]
    rules = all_constraints(goal, given)
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= SEED_MAX:
        raise ConfigError(f"--seed {seed!r}: a whole number, allowed range [0, {SEED_MAX}]")
    try:
        radius = check_catch_radius(catch_radius_m)
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    vary = _stripped(vary)
    specs = _specs(config, vary)
    dispersed = goal.needs_dispersion or any(c.metric == "catch_rate" for c in rules)
    if dispersed and (isinstance(n_throws, bool) or not isinstance(n_throws, int) or n_throws < 1):
        raise ConfigError(f"--throws {n_throws!r}: a whole number, allowed [1, inf)")
    throws, throw_keys = _draws(config, n_throws if dispersed else 0, seed)
    box = {k: (float(vary[k][0]), float(vary[k][1])) for k in specs}
    definition = {
        "kind": "optimize",
        "config": config.to_dict(),
        "keys": list(specs),
        "objective": goal.name,
        "constraints": [c.text for c in rules],
        "throws": len(throws),
        "throw_seed": seed if dispersed else None,
    }
    if radius != CATCH_RADIUS_M:  # so that a store written before the option stays resumable
        definition["catch_radius_m"] = radius
    if out is not None:
        stored = _store(out, definition)
        if stored.check(resume) and popsize is None:  # the same optimisation, resumed
            # its population, so that a larger budget goes on along its path (the default
            # population follows the budget: a new one would draw other designs)
            popsize = stored.stored("popsize")
    popsize, maxiter = _budgeted(len(specs), budget, popsize)
    return _Plan(
        goal, rules, specs, box, popsize, maxiter, throws, throw_keys, definition, radius,
        *start_of(config, specs, box),
    )  # fmt: skip


def optimize(
    config: Config,
    vary: Mapping[str, Sequence[float]],
    objective: str,
    constraints: Sequence[str | Constraint] = (),
    *,
    budget: int = DEFAULT_BUDGET,
    popsize: int | None = None,
    seed: int = 0,
    n_throws: int = DEFAULT_THROWS,
    workers: int | None = None,
    scheduler: Any = None,
    backend: str | None = None,
    chunk_size: int | None = None,
    out: str | Path | None = None,
    resume: bool = False,
    progress: Callable[[int, int], None] | None = None,
    catch_radius_m: float = CATCH_RADIUS_M,
) -> OptimizeResult:
    """Search the ``vary`` box for the design that best meets ``objective`` (module docstring).

    Parameters
    ----------
    config : Config
        The base design and throw; its model (``model.name``) and solver settings apply to every
        design.
    vary : mapping of str to (float, float)
        ``{key: (low, high)}`` in each key's unit; keys as in :mod:`boomsim.studies._keys`
        (``boomerang.arms[*].coning_deg`` included), each range inside its schema's.
    objective : str
        ``catch-rate``, ``loop-size``, ``time-aloft``, ``fast-catch``, ``accuracy`` or ``mass``.
    constraints : sequence of str or Constraint
        ``returned``, ``caught`` (within ``catch_radius_m``), ``KEY<VALUE`` …
        (:func:`parse_constraint`).
    budget : int
        Most designs evaluated (default 200; a catch rate flies 1 + ``n_throws`` per design).
    popsize : int, optional
        Designs per generation per varied key (default 15, fewer for a small budget).
    seed : int
        Seed of the search (same seed, same designs); the dispersed throws use it too.
    n_throws : int
        Dispersed throws per design for a catch rate (default 16).
    workers : int, optional
        Run on a local Dask cluster of this many single-threaded worker processes.
    scheduler : str or distributed.Client, optional
        Run on an existing Dask cluster.
    backend : {"serial", "parallel", "dask"}, optional
        Where the flights run, as for :func:`boomsim.studies.sweep` (default ``"parallel"``).
    chunk_size : int, optional
        Flights per task (default as for the other studies).
    out : str or Path, optional
        Folder for ``results.csv``, ``results.parquet``, ``best.toml`` and the store.
    resume : bool
        Re-use the designs stored in ``out`` by an earlier run of the same optimisation.
    progress : callable, optional
        ``progress(done, budget)`` [designs] after each generation.
    catch_radius_m : float
        How near the thrower a return counts as caught [m]: ``caught``, the ``caught``
        constraint, the catch rate (default :data:`~boomsim.studies.assess.CATCH_RADIUS_M`,
        within :data:`~boomsim.studies.assess.CATCH_RADIUS_BOUNDS`, as ``assess`` takes it).

    Returns
    -------
    OptimizeResult

    Raises
    ------
    ConfigError
        A bad key, range, objective, constraint or budget, naming it and what is allowed.
    """
    from scipy.optimize import differential_evolution

    plan = check_inputs(
        config, vary, objective, constraints, budget=budget, popsize=popsize, seed=seed,
        n_throws=n_throws, out=out, resume=resume, catch_radius_m=catch_radius_m,
    )  # fmt: skip
    specs, box, goal = plan.specs, plan.box, plan.goal
    store, cache, previous = None, {}, None
    if out is not None:
        store = plan.store(out)
        previous = store.open(resume)  # its lock held until the search ends (finally below)
    client, owned = None, None
    try:
        for record in [] if previous is None else previous.to_dict("records"):
            point = tuple(float(record[k]) for k in specs)
            cache[point] = {k: py(v) for k, v in record.items()}
        kind = resolve_backend(backend, workers, scheduler)
        size = default_chunk_size(config, kind) if chunk_size is None else int(chunk_size)
        if kind == "dask":
            from boomsim.studies._engine import _dask_client

            client, owned = _dask_client(workers, scheduler)
        runner = Runner(config, kind, size, client)
        evaluator = Evaluator(
            config, specs, goal, plan.rules, plan.throws, plan.throw_keys, runner, store, cache,
            progress, budget, catch_radius_m=plan.catch_radius_m,
        )  # fmt: skip
        evaluator.stored = frozenset(cache)
        if progress is not None:
            progress(0, budget)
        solution = differential_evolution(
            evaluator.one,
            list(box.values()),
            maxiter=plan.maxiter,
            popsize=plan.popsize,
            rng=np.random.default_rng(seed),
            polish=False,
            updating="deferred",
            workers=evaluator,
            init="latinhypercube",
            x0=plan.start,
            integrality=[s.integer for s in specs.values()],
            tol=0.0,  # scipy's relative test would stop at once among penalised designs
            callback=_converged,
        )
    finally:
        if owned is not None and client is not None:
            client.close()
            if owned != "client":
                owned.close()
        if store is not None:
            store.close()
    return _result(config, specs, box, goal, evaluator, solution.nit, out, plan)


def _table(records: list[dict[str, Any]], keys: Sequence[str]) -> pd.DataFrame:
    head = ["eval", "generation", *keys, "objective", "score", "violation", "feasible"]
    head += ["catch_rate", "mass_kg", "caught", *ROW_KEYS]
    frame = pd.DataFrame.from_records(records, columns=head)
    floats = [*keys, "objective", "score", "violation", "catch_rate", "mass_kg"]
    floats += [k for k in ("flight_time_s", "miss_distance_m", "max_range_m") if k in frame]
    return frame.astype({k: "float64" for k in floats} | {"eval": "int64", "generation": "int64"})


def _result(config, specs, box, goal, evaluator, nit, out, plan) -> OptimizeResult:
    table = _table(evaluator.records, list(specs))
    best_i = int(np.argmin(table["score"].to_numpy()))  # the first of equal scores
    best = evaluator.records[best_i]
    values = {k: float(best[k]) for k in specs}
    best_config = override(config, changes_for(config, values, specs))
    metrics = {k: best[k] for k in ("mass_kg", "caught", "catch_rate", *ROW_KEYS)}
    result = OptimizeResult(
        config=best_config,
        values=values,
        objective=goal.name,
        value=best["objective"],
        feasible=bool(best["feasible"]),
        metrics=metrics,
        table=table,
        nfev=len(table),
        computed=evaluator.computed,
        resumed=evaluator.resumed,
        flights=evaluator.runner.flights,
        nit=int(nit),
        message=_message(goal, evaluator, best, len(table)),
        bounds=dict(box),
        warnings=list(evaluator.seen),
        catch_radius_m=evaluator.catch_radius_m,
        start=None if plan.start is None else dict(zip(specs, plan.start.tolist(), strict=True)),
        start_missing=plan.start_missing,
    )
    if out is None:
        return result
    files = _write(Path(out), result)
    return OptimizeResult(**{**result.__dict__, "files": files})


def _message(goal, evaluator, best, n) -> str:
    repeats = n - evaluator.computed - evaluator.resumed  # drawn again, answered from the store
    again = f", {repeats} drawn again and not flown twice" if repeats > 0 else ""
    runs = (
        f"{n} designs ({evaluator.computed} flown, {evaluator.resumed} resumed{again}; "
        f"{evaluator.runner.flights} flights)"
    )
    rules = ", ".join(c.text for c in evaluator.constraints) or "none"
    if best["feasible"]:
        return f"best {goal.name}: {best['objective']:.4g} after {runs}; constraints: {rules}"
    if best["error"]:
        return f"every design failed after {runs}; the first error: {best['error']}"
    return (
        f"no design met the constraints ({rules}) after {runs}; the nearest is in best.toml "
        f"(its {goal.name} {_num(best['objective'])}, end {best['end_reason']})"
    )


def _num(value: float | None) -> str:
    return "—" if value is None else f"{value:.4g}"


def _write(out: Path, result: OptimizeResult) -> dict[str, Path]:
    out.mkdir(parents=True, exist_ok=True)
    files = {
        "results_csv": out / "results.csv",
        "results_parquet": out / "results.parquet",
        "best_toml": out / "best.toml",
        "store": out / "points",
    }
    atomic(files["results_csv"], lambda tmp: result.table.to_csv(tmp, index=False))
    atomic(files["results_parquet"], lambda tmp: result.table.to_parquet(tmp, index=False))
    text = result.to_toml()
    atomic(files["best_toml"], lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return files
