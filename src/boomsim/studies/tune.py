"""Throw tuning: launch conditions that bring the boomerang back to the thrower.

The search is a bounded Nelder–Mead (``scipy.optimize.minimize``) on the free keys scaled to
``[0, 1]`` between their bounds, starting from the config's values. Its objective is the miss
distance of a *valid* throw — one that returned after a full flight of at least ``min_flight_s``
— and a penalty above any valid miss otherwise, so a boomerang dropped at the thrower's feet, or
one that never comes back, is never a solution. When the local search from the config's values
fails, a coarse grid over the bounds (flown as one batch) picks new starts.
"""

from __future__ import annotations

import itertools
import math
import threading
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from boomsim._config_text import first_repeated, short_repr, split_list
from boomsim._format import counted
from boomsim.config import Config, ConfigError, override
from boomsim.flight import Flight
from boomsim.models.common import GAVE_UP
from boomsim.studies._engine import case_row, case_rows
from boomsim.studies._keys import key_spec
from boomsim.studies._study import check_key

__all__ = ["DEFAULT_FREE", "TABLE1_BOUNDS", "TuneResult", "tune"]

#: Launch ranges of the paper's Table 1 [unit of each key] (heading: any).
TABLE1_BOUNDS: dict[str, tuple[float, float]] = {
    "throw.speed_mps": (10.0, 35.0),
    "throw.spin_hz": (5.0, 25.0),
    "throw.launch_angle_deg": (45.0, 90.0),
    "throw.heading_deg": (-180.0, 180.0),
}
#: The paper's level-flight model needs θ < 90° (Eq. 21): its upper bound on the launch angle.
PAPER_MAX_LAUNCH_ANGLE_DEG = 89.5
#: The global search (``tune(..., global_points=N)``): the Sobol sequence's seed, and how many
#: of its best points start a local search. Three, chosen by measurement (issue 22;
#: docs/planform.md, "How many local searches"; ``scripts/measure_assess_starts.py``): on
#: eighteen designs three starts give every verdict that five gave and the same throw on
#: fourteen, with 6–32 % fewer 6-DOF flights; two starts leave azuma-120's nearest miss 3 m
#: worse.
GLOBAL_SEED = 20190
GLOBAL_STARTS = 3
#: A local search of the global mode stalls (``tune(..., stall_flights=K)``) when its best
#: improved by less than this share over its last K flights: 1 % of the miss distance of a
#: throw that comes back, else 1 point of the penalty scale (1 % more of the way back, or 0.5 s
#: longer in the air; 0.01 s longer for a flight too short to count).
STALL_FRACTION = 0.01
#: A local search of the global mode with ``stall_flights`` also ends once it **trails**: from
#: its :data:`TRAIL_AFTER`-th flight on, when its best of all but its last :data:`TRAIL_LAG`
#: flights is worse than both :data:`TRAIL_FACTOR` times and :data:`TRAIL_MARGIN` more than the
#: best of another search's as many first flights (``_lockstep.Trailing``; for a miss, 1.5× and
#: 1 m farther; a search with no valid return against one with a return always trails). Chosen
#: by measurement (issue 22; docs/planform.md, "When a search trails";
#: ``scripts/measure_assess_trailing.py``): on 28 designs no answer changed, and the searches
#: that ran longest flew a quarter fewer throws; the rule without the margin, or from the 30th
#: flight, changed an answer.
TRAIL_AFTER = 45
TRAIL_LAG = 3
TRAIL_FACTOR = 1.5
TRAIL_MARGIN = 1.0
#: The lowest penalty of :func:`_score` (a return too short to count starts here): every valid
#: return scores its miss distance [m], below it.
_PENALTY_FLOOR = 1e3
DEFAULT_FREE = (
    "throw.speed_mps",
    "throw.spin_hz",
    "throw.launch_angle_deg",
    "throw.heading_deg",
)


@dataclass(frozen=True)
class TuneResult:
    """The outcome of :func:`tune`.

    Attributes
    ----------
    config : Config
        The tuned config (the best throw found, even when ``success`` is False).
    flight : Flight
        ``simulate(config)``.
    values : dict of str to float
        The tuned value of each free key, in its unit.
    success : bool
        The flight returned, lasted at least ``min_flight_s`` and missed by less than
        ``target_m``, with every value inside its bounds.
    message : str
        What was found, or why it failed.
    bounds : dict of str to (float, float)
        The bounds searched.
    nfev : int
        Flights flown by the search.
    start : dict of str to float
        The values the search started from (the config's).
    """

    config: Config
    flight: Flight
    values: dict[str, float]
    success: bool
    message: str
    bounds: dict[str, tuple[float, float]] = field(default_factory=dict)
    nfev: int = 0
    start: dict[str, float] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """The flight summary followed by each tuned value under its dotted key, then
        ``success``, ``message`` and the search's ``flights`` (``tune --json``: the verdict that
        the exit status and the table's sentence give)."""
        verdict = {"success": self.success, "message": self.message, "flights": self.nfev}
        return {**self.flight.summary(), **self.values, **verdict}

    def _repr_html_(self) -> str:
        """Jupyter's view: the tuned values beside their start and bounds (escaped)."""
        from boomsim.studies._views import tune_view

        return tune_view(self)


def tune_bounds(
    config: Config, free: Sequence[str], bounds: Mapping[str, tuple[float, float]] | None
) -> dict[str, tuple[float, float]]:
    """The bounds :func:`tune` searches for each ``free`` key [its unit], checked: each free key a
    number of the config (its schema range holding the bounds), each bound given for a free key,
    low < high. A ConfigError names the key otherwise. ``boomsim tune`` calls it before it starts.
    """
    given = dict(bounds or {})
    for key in given:
        if key not in free:
            check_key(key)  # an unknown key is named as such
            raise ConfigError(
                f"tune: bounds given for {key}, which is not tuned (free: {', '.join(free)})"
            )
    twice = first_repeated(free)
    if twice is not None:
        raise ConfigError(f"tune: {twice} is given twice in the keys to tune; give it once")
    out = {}
    for key in free:
        if "[" in key:
            raise ConfigError(
                f"tune: {key} is an entry key; tune varies table.key keys (an arm's keys are for "
                "sweep and optimize)"
            )
        check_key(key)
        spec = key_spec(key, config)  # a number of this config, or a ConfigError naming it
        if spec.integer:
            raise ConfigError(
                f"tune: {key} is a whole number; tune searches real-valued keys (sweep it)"
            )
        if key in given:
            lo, hi = _pair(key, given[key])
        elif key in TABLE1_BOUNDS:
            lo, hi = TABLE1_BOUNDS[key]
        else:
            raise ConfigError(
                f"tune: no bounds known for {key}; give them (--bounds {key}=LOW:HIGH, in Python "
                f"bounds={{{key!r}: (low, high)}})"
            )
        if key == "throw.launch_angle_deg" and config.model.name == "paper":
            hi = min(hi, PAPER_MAX_LAUNCH_ANGLE_DEG)
        spec.check_range(lo, hi, f"tune: bounds of {key} = ({lo:g}, {hi:g})")
        out[key] = (lo, hi)
    return out


def _pair(key: str, bound: Any) -> tuple[float, float]:
    """A bound ``(low, high)`` of two real numbers, else a ConfigError naming the key."""
    try:
        lo, hi = bound
        lo, hi = float(lo), float(hi)
    except (TypeError, ValueError):
        raise ConfigError(
            f"tune: bounds of {key} = {short_repr(bound)}: give two numbers (low, high)"
        ) from None
    return lo, hi


def _check_positive(name: str, value: Any, allowed: str, allow_zero: bool = False) -> None:
    """A ValueError naming ``name`` unless ``value`` is a finite number > 0 (or ≥ 0)."""
    ok = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or value < 0 or (value == 0 and not allow_zero):
        raise ValueError(f"{name} = {value!r}: allowed range {allowed}")


def tune(
    config: Config,
    free: str | Sequence[str] = DEFAULT_FREE,
    *,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    target_m: float = 0.5,
    min_flight_s: float = 2.0,
    tol_m: float | None = None,
    max_flights: int = 3000,
    unreturned: str = "distance",
    global_points: int = 0,
    stall_flights: int = 0,
    progress: Callable[[int, int], None] | None = None,
) -> TuneResult:
    """Find values of the ``free`` keys that make the throw come back to the thrower.

    Parameters
    ----------
    config : Config
        The throw to tune; the search starts from its values (clipped into the bounds).
    free : str or sequence of str
        Dotted keys to tune (default speed, spin, launch angle and heading); a comma-separated
        string is split, as ``fit`` and ``boomsim tune --free`` take it.
    bounds : mapping of str to (low, high), optional
        Bounds per key [unit of the key]; default the paper's Table 1 (speed 10–35 m/s, spin
        5–25 Hz, launch angle 45–90°, heading any), the launch angle below 89.5° for the paper
        model. A free key outside Table 1 needs its bounds here.
    target_m : float
        Success: a miss distance below this [m].
    min_flight_s : float
        Success: a flight that returned after at least this long [s].
    tol_m : float, optional
        Stop searching once a valid throw misses by at most this [m] (default ``target_m / 5``).
    max_flights : int
        Budget of flights for the whole search.
    unreturned : {"distance", "turned_back"}
        How throws that do not come back are ranked among themselves (all rank below every
        throw that does): by the distance from the thrower where they end (``"distance"``), or
        by that distance over the farthest distance reached (``"turned_back"``: the throw that
        came back the largest share of the way out; among throws that did not turn back at
        all, the one that stayed up longest: one second counts as 2 % of the way).
    global_points : int
        0 (default): search from the config's values first. Otherwise a search that does not
        depend on them: this many points of a scrambled Sobol sequence (fixed seed) spread over
        the bounds, flown as one batch (the first ``max_flights`` of them when the budget is
        smaller), then local searches from the best :data:`GLOBAL_STARTS` of them (the config's
        values are not used).
    stall_flights : int
        With ``global_points``: a local search ends once its best score improved by less than
        :data:`STALL_FRACTION` over its last ``stall_flights`` flights (1 % of the miss of a
        throw that comes back, else 1 point of the penalty), or once it trails another search
        (:data:`TRAIL_AFTER`, :func:`_trails`); 0 (default): each runs until Nelder–Mead
        converges, a throw is found or the budget is spent. Ignored without ``global_points``.
    progress : callable, optional
        Called as ``progress(flown, max_flights)``: once with 0 before the search, then as the
        flights land (from the worker threads too: it must be thread-safe, as rich's progress
        bars are). ``flown`` counts every flight flown, so it may pass the result's ``nfev`` by
        the few throws an overlapped search flies past its stop and drops
        (:func:`~boomsim.studies._lockstep.run_overlapped`). The search may end before
        ``max_flights``.

    Returns
    -------
    TuneResult
    """
    if not isinstance(config, Config):
        raise TypeError(f"tune expects a boomsim Config, got {type(config).__name__}")
    if unreturned not in ("distance", "turned_back"):
        raise ConfigError(f"tune: unreturned = {unreturned!r} (allowed: distance, turned_back)")
    _check_positive("target_m", target_m, "(0, inf) m, e.g. 0.5")
    _check_positive("min_flight_s", min_flight_s, "[0, inf) s", allow_zero=True)
    if tol_m is not None:
        _check_positive("tol_m", tol_m, "(0, inf) m")
    if isinstance(max_flights, bool) or not isinstance(max_flights, int) or max_flights < 1:
        raise ValueError(f"max_flights = {max_flights!r}: a whole number, allowed range [1, inf)")
    if isinstance(global_points, bool) or not isinstance(global_points, int) or global_points < 0:
        raise ValueError(
            f"global_points = {global_points!r}: a whole number, allowed range [0, inf)"
        )
    if isinstance(stall_flights, bool) or not isinstance(stall_flights, int) or stall_flights < 0:
        raise ValueError(
            f"stall_flights = {stall_flights!r}: a whole number, allowed range [0, inf)"
        )
    if isinstance(free, str):  # as fit takes it: iterated, it was its letters
        free = split_list(free)
    free = list(dict.fromkeys(free))
    if not free:
        raise ConfigError("tune: no free keys")
    box = tune_bounds(config, free, bounds)
    lo = np.array([b[0] for b in box.values()])
    hi = np.array([b[1] for b in box.values()])
    tol = target_m / 5.0 if tol_m is None else float(tol_m)
    data = config.to_dict()
    start = {k: float(data[k.split(".")[0]][k.split(".")[1]]) for k in free}
    u0 = np.clip((np.array(list(start.values())) - lo) / (hi - lo), 0.0, 1.0)
    search = _Search(
        config, free, lo, hi, tol, min_flight_s, max_flights, best_u=u0, unreturned=unreturned,
        stall_flights=stall_flights, progress=progress,
    )  # fmt: skip
    if progress is not None:
        progress(0, max_flights)  # the clock starts here, not at the first batch's end
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        if global_points:
            search.run_global(global_points)
        else:
            search.run(u0)
        values = search.changes(search.best_u)
        tuned = override(config, values)
        from boomsim.simulate import simulate

        flight = simulate(tuned)
    return _result(tuned, flight, values, box, start, search.flights, target_m, min_flight_s)


def _result(
    tuned: Config,
    flight: Flight,
    values: dict[str, float],
    box: dict[str, tuple[float, float]],
    start: dict[str, float],
    flights: int,
    target_m: float,
    min_flight_s: float,
) -> TuneResult:
    """The :class:`TuneResult` of the best throw found, with a message saying how it went."""
    s = flight.summary()
    inside = all(box[k][0] <= v <= box[k][1] for k, v in values.items())
    valid = bool(s["returned"]) and (s["flight_time_s"] or 0.0) >= min_flight_s
    miss = s["miss_distance_m"]
    success = valid and inside and miss is not None and miss < target_m
    if success:
        message = (
            f"returned to {miss:.3f} m of the thrower after {s['flight_time_s']:.2f} s "
            f"({counted(flights, 'flight')} searched)"
        )
    elif not valid:
        message = (
            f"no throw within the bounds returned after ≥ {min_flight_s:g} s "
            f"(best: {s['end_reason']} after {s['flight_time_s']:.2f} s, "
            f"{counted(flights, 'flight')})"
        )
    else:
        message = (
            f"best throw misses by {miss:.3f} m, not below the {target_m:g} m target "
            f"({counted(flights, 'flight')} searched)"
        )
    return TuneResult(
        config=tuned,
        flight=flight,
        values=values,
        success=success,
        message=message,
        bounds=box,
        nfev=flights,
        start=start,
    )


def _score(row: dict[str, Any], min_flight_s: float, unreturned: str = "distance") -> float:
    """Search objective of one flight's row: its miss distance [m] when it is a valid return,
    else a penalty above every valid value (failed case > solver gave up > no return > too short
    a flight).

    Throws that do not come back rank among themselves by ``unreturned`` (see :func:`tune`).
    """
    if row["error"] is not None:
        return 1e4
    if row.get("end_reason") in GAVE_UP:  # stopped where the solver gave up: no miss distance
        return 5e3
    miss = row["miss_distance_m"] if row["miss_distance_m"] is not None else 1e3
    if not row["returned"]:
        if unreturned == "turned_back":  # share of the way out not come back, then time up
            far = row["max_range_m"] or 0.0
            t_up = min(row["flight_time_s"] or 0.0, 10.0)
            return 2e3 + 100.0 * miss / max(far, 1e-6) - 2.0 * t_up
        return 2e3 + miss
    t = row["flight_time_s"] or 0.0
    if t < min_flight_s:
        return _PENALTY_FLOOR + 100.0 * (min_flight_s - t) + miss
    return miss


@dataclass
class _Search:
    """State of one tuning search in the unit box ``u ∈ [0, 1]^n`` of the free keys.

    Local Nelder-Mead searches from the start, then from the best four points of a coarse grid,
    until a throw within ``tol`` [m] is found or ``max_flights`` are spent. Once one is found the
    objective flies no more: it returns the best score, so the optimizer winds down for free.
    """

    config: Config
    free: list[str]
    lo: np.ndarray
    hi: np.ndarray
    tol: float
    min_flight_s: float
    max_flights: int
    best_u: np.ndarray
    best_f: float = math.inf
    flights: int = 0
    unreturned: str = "distance"
    stall_flights: int = 0
    progress: Callable[[int, int], None] | None = None
    _flown: int = 0  # flights landed, for ``progress`` only (the overlapped ones as they land)
    _lock: threading.Lock = field(default_factory=threading.Lock)
    #: The local searches of :meth:`run_global` overlapped (``run_overlapped``); False: in
    #: lockstep rounds (``run_lockstep``, the oracle: the same flights and the same answer).
    overlap: ClassVar[bool] = True

    @property
    def found(self) -> bool:
        return self.best_f <= self.tol

    def changes(self, u: np.ndarray) -> dict[str, float]:
        """The dotted-key changes of the point ``u`` (clipped into the box)."""
        x = self.lo + np.clip(u, 0.0, 1.0) * (self.hi - self.lo)
        return {k: float(v) for k, v in zip(self.free, x, strict=True)}

    def scores(self, us: Sequence[np.ndarray]) -> list[float]:
        """Fly the points ``us`` as one batch (on every core when there are several: the same
        flights as one at a time); keep the best; their scores."""
        rows = case_rows(self.config, [self.changes(u) for u in us], parallel=len(us) > 1)
        out = [_score(r, self.min_flight_s, self.unreturned) for r in rows]
        self.accept(us, out)
        self._landed(len(us))
        return out

    def _landed(self, n: int) -> None:
        """Tell ``progress`` that ``n`` more flights have landed."""
        if self.progress is None:
            return
        with self._lock:
            self._flown += n
            self.progress(self._flown, self.max_flights)

    def accept(self, us: Sequence[np.ndarray], values: Sequence[float]) -> None:
        """Count the points ``us`` flown, with their scores ``values``, and keep the best (the
        first of equal ones)."""
        self.flights += len(us)
        for u, f in zip(us, values, strict=True):
            if f < self.best_f:
                self.best_f, self.best_u = f, np.clip(u, 0.0, 1.0)

    def value(self, u: np.ndarray) -> float:
        """One point's score, flown alone and kept nowhere (``run_overlapped``'s ``value``: the
        bits of :meth:`scores`'s flight of it; warnings silenced by the caller)."""
        row = case_row(self.config, self.changes(u))
        self._landed(1)
        return _score(row, self.min_flight_s, self.unreturned)

    def objective(self, u: np.ndarray) -> float:
        """Nelder-Mead's objective: one flight, or none once a throw has been found."""
        if self.found:
            return self.best_f
        return self.scores([u])[0]

    def local(self, u_start: np.ndarray) -> None:
        """One bounded Nelder-Mead search from ``u_start``, one flight at a time."""
        self._nelder_mead(self.objective, u_start, max(self.max_flights - self.flights, 1))

    def _nelder_mead(self, objective, u_start: np.ndarray, budget: int) -> None:
        """A bounded Nelder-Mead search of ``objective`` from ``u_start`` (initial simplex steps
        of 0.15), at most ``budget`` evaluations."""
        from scipy.optimize import minimize  # here: scipy.optimize is 0.4 s of import

        step = 0.15
        simplex = [u_start.copy()]
        for i in range(len(self.free)):
            v = u_start.copy()
            v[i] = v[i] + step if v[i] + step <= 1.0 else v[i] - step
            simplex.append(v)
        minimize(
            objective,
            u_start,
            method="Nelder-Mead",
            bounds=[(0.0, 1.0)] * len(self.free),
            options={
                "initial_simplex": np.array(simplex),
                "maxfev": min(budget, 150 * len(self.free) + 200),
                "xatol": 1e-5,
                "fatol": 1e-5,
                "adaptive": len(self.free) > 2,
            },
        )

    def run_global(self, n_points: int) -> None:
        """Fly ``n_points`` of a scrambled Sobol sequence over the box (seed
        :data:`GLOBAL_SEED`), then search locally from the best :data:`GLOBAL_STARTS`: the
        outcome depends on the bounds and the budget, never on a starting point.

        The local searches give the flights of lockstep rounds
        (:func:`boomsim.studies._lockstep.run_lockstep`: each round the next throw of every
        search still running, until a throw within ``tol`` is found or ``max_flights`` are
        spent; with ``stall_flights``, a search that stalls (:func:`_stalling`) ends on its own,
        and one that trails another (:func:`_trails`) ends too),
        flown without waiting for the rounds (:func:`~boomsim.studies._lockstep.run_overlapped`;
        ``overlap = False``: in the rounds themselves, the same flights).
        """
        from scipy.stats import qmc

        sampler = qmc.Sobol(d=len(self.free), scramble=True, seed=GLOBAL_SEED)
        starts = list(sampler.random(n_points))[: self.max_flights]  # never past the budget
        ranked = np.argsort(self.scores(starts), kind="stable")
        if self.found or self.flights >= self.max_flights:
            return
        self.search_from([starts[i] for i in ranked[:GLOBAL_STARTS]])

    def search_from(self, local_starts: list[np.ndarray]) -> None:
        """The local searches of :meth:`run_global` from ``local_starts`` (its docstring)."""
        from boomsim.studies._lockstep import Trailing, run_lockstep, run_overlapped

        stall = self.stall_flights
        trailing = Trailing(_trails, TRAIL_AFTER, TRAIL_LAG) if stall > 0 else None

        def search(objective, u):
            self._nelder_mead(_stalling(objective, stall), u, self.max_flights)

        if not self.overlap:  # the oracle of the overlapped searches (tests)
            run_lockstep(
                local_starts,
                search,
                self.scores,
                lambda: 0 if self.found else self.max_flights - self.flights,
                trailing,
            )
            return
        # every search's next flight in the air at once, whatever the cores: while one search's
        # Python (its Nelder–Mead step, a flight's set-up and summary) holds the GIL the other
        # flights keep the cores busy; one flight per core left a core idle as often as the
        # lockstep's rounds did (docs/bet.md, "Issue 22, measured a sixth time")
        with warnings.catch_warnings():  # once, here: a catch_warnings per thread would race
            warnings.simplefilter("ignore")
            rounds = run_overlapped(
                local_starts,
                search,
                self.value,
                budget=self.max_flights - self.flights,
                ends_all=lambda f: f <= self.tol,
                workers=len(local_starts),
                trailing=trailing,
            )
        for batch in rounds:
            self.accept([u for _, u, _ in batch], [f for _, _, f in batch])

    def run(self, u0: np.ndarray) -> None:
        """Search from ``u0``, then (if needed) from the best points of a 5^n grid."""
        self.local(u0)
        if self.found or self.flights >= self.max_flights:
            return
        levels = np.linspace(0.1, 0.9, 5)
        starts = [np.array(p) for p in itertools.product(levels, repeat=len(self.free))]
        starts = starts[: max(self.max_flights // 4, 1)]
        ranked = np.argsort(self.scores(starts), kind="stable")
        for i in ranked[:4]:
            if self.found or self.flights >= self.max_flights:
                break
            self.local(starts[i])


def _improvement_needed(best: float) -> float:
    """The least improvement of a best score ``best`` that is not a stall: 1 %
    (:data:`STALL_FRACTION`) of a miss distance [m] (a valid return, below :data:`_PENALTY_FLOOR`),
    else one point of the penalty scale of :func:`_score` (100·fraction)."""
    return STALL_FRACTION * best if best < _PENALTY_FLOOR else 100.0 * STALL_FRACTION


def _trails(
    mine: float, lead: float, factor: float | None = None, margin: float | None = None
) -> bool:
    """Whether a search whose best score is ``mine`` trails one whose best is ``lead``: worse
    than ``factor`` times it and ``margin`` more (default :data:`TRAIL_FACTOR`,
    :data:`TRAIL_MARGIN`; ``scripts/measure_assess_trailing.py`` compares others)."""
    factor = TRAIL_FACTOR if factor is None else factor
    margin = TRAIL_MARGIN if margin is None else margin
    return mine > max(factor * lead, lead + margin)


def _stalling(objective, flights: int):
    """``objective`` that raises :class:`~boomsim.studies._lockstep.Stop` once its best value
    improved by less than :func:`_improvement_needed` over its last ``flights`` values (0: never).

    The decision depends on this search's own values only, so the searches in lockstep stay
    independent of the threads' timing."""
    if flights <= 0:
        return objective
    from boomsim.studies._lockstep import Stop

    best: list[float] = []  # best[i]: the best of the first i + 1 values

    def stalling(u):
        value = objective(u)
        best.append(min(value, best[-1]) if best else value)
        if len(best) > flights:
            before = best[-1 - flights]
            if before - best[-1] < _improvement_needed(before):
                raise Stop
        return value

    return stalling
