"""Tuning advice: what to bend, weight or throw differently, found by flying each change.

:func:`advise` flies the base config, then each adjustment a maker or a thrower can make
(:mod:`boomsim.studies._advise_adjust`: per-arm coning and twist, a tip weight on each arm, the
layover, elevation, aim off the wind, spin and speed), and ranks them by what they do to the
outcome the user cares about (:data:`SYMPTOMS`): how close it comes back, where it lands along
and across the line of the throw, how high it climbs, whether it stays up until it comes back,
the size of its loop, its time aloft, or the catch rate of a thrower's scattered throws
(``low-catch-rate``: each throw thrown ``throws`` times with the scatter of ``boomsim assess``,
:mod:`boomsim.studies._advise_scatter`). Nothing is looked up: every effect is the difference of
two flights, or of two sets of scattered throws. The 6-DOF model answers for a boomerang with a
planform (arms or a preset) unless ``model="paper"`` asks otherwise; radial blades fly the
config's model.
"""

from __future__ import annotations

import math
import threading
import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

from boomsim._config_text import split_list
from boomsim._json import json_ready
from boomsim.config import Config, ConfigError, override
from boomsim.flight import Flight
from boomsim.models.common import GAVE_UP
from boomsim.studies._advise_adjust import (
    KINDS,
    STEPS,
    Adjustment,
    adjustments,
    arm_tables,
    has_planform,
    tip_position,
    with_arms,
)
from boomsim.studies._advise_goals import (
    LEVEL_BLIND,
    SYMPTOMS,
    Goal,
    Outcome,
    as_thrown,
    model_check,
    outcome,
    symptom_check,
)
from boomsim.studies._advise_scatter import (
    MAX_THROWS,
    SCATTER_KEYS,
    THROWS,
    Scatter,
    check_throws,
    scatter,
    scatter_note,
    scatter_words,
)
from boomsim.studies.assess import CATCH_RADIUS_M, check_catch_radius

__all__ = [
    "KINDS",
    "MAX_THROWS",
    "STEPS",
    "SYMPTOMS",
    "THROWS",
    "Advice",
    "AdviceResult",
    "Outcome",
    "Scatter",
    "advise",
    "arm_tables",
    "outcome",
    "tip_position",
    "with_arms",
]


@dataclass(frozen=True)
class Advice:
    """One adjustment, flown.

    Attributes
    ----------
    kind, action : str
        The adjustment (:data:`KINDS`) and what to do ("bend arm 2's tip up 3°").
    arm : int or None
        The arm it changes (1-based), for the per-arm adjustments.
    effect : str
        What it does to the outcome ranked by ("it lands 2.1 m nearer along the throw (…)"), or
        why it could not be flown.
    gain : float
        The change of the ranked outcome, positive when better [m, or s for time aloft]; NaN
        when it could not be flown.
    after : Outcome or None
        The adjusted flight's outcome.
    config : Config or None
        The adjusted config (None when the change leaves a key's range).
    flight : Flight or None
    error : str or None
        Why it could not be flown (a key's range, the solver gave up).
    scatter : Scatter or None
        The adjusted throw's scattered throws (``low-catch-rate`` only).
    """

    kind: str
    action: str
    arm: int | None
    effect: str
    gain: float
    after: Outcome | None
    config: Config | None = field(repr=False, default=None)
    flight: Flight | None = field(repr=False, default=None)
    error: str | None = None
    scatter: Scatter | None = None

    @property
    def sentence(self) -> str:
        """``"<action>: <effect>"``, one plain sentence."""
        return f"{self.action}: {self.effect}"


@dataclass(frozen=True)
class AdviceResult:
    """The outcome of :func:`advise`; :meth:`to_dict` has the JSON keys of ``boomsim advise``.

    Attributes
    ----------
    symptom : str or None
        What the user wants fixed (:data:`SYMPTOMS`), None for "comes back closer".
    ranked_by : str
        The outcome ranked by, in words.
    model : str
        The model that flew every throw ("bet" or "paper").
    model_note : str
        Why that model (a planform answered by the 6-DOF model), or "".
    base : Outcome
    base_flight : Flight
    advice : tuple of Advice
        Best first; those that could not be flown last.
    note : str
        When the base throw does not show the symptom (the ranking stands), else "".
    base_scatter : Scatter or None
        The base throw's scattered throws (``low-catch-rate`` only).
    catch_radius_m : float
        The catch radius of every ``caught`` and catch [m].
    """

    symptom: str | None
    ranked_by: str
    model: str
    model_note: str
    base: Outcome
    base_flight: Flight
    advice: tuple[Advice, ...]
    note: str = ""
    base_scatter: Scatter | None = None
    catch_radius_m: float = CATCH_RADIUS_M

    @property
    def scatter_note(self) -> str:
        """The scatter and the base throw's catches in one sentence ("" unless scattered)."""
        s = self.base_scatter
        return "" if s is None else scatter_note(s, self.model)

    @property
    def as_thrown(self) -> str:
        """The base flight in one sentence ("As thrown: it lands 21.3 m from you (…)")."""
        return as_thrown(self.base)

    @property
    def unit(self) -> str:
        """The unit of every ``gain``: "m", "s" for time aloft (``short-flight``), "throws" for
        the catch rate (``low-catch-rate``: the change in throws caught of ``throws``)."""
        return SYMPTOMS[self.symptom].unit

    @property
    def flights(self) -> int:
        """Flights flown: the base and each adjustment that could be built, and the scattered
        throws of each."""
        nominal = 1 + sum(a.flight is not None for a in self.advice)
        scattered = [self.base_scatter, *(a.scatter for a in self.advice)]
        return nominal + sum(s.n for s in scattered if s is not None)

    def rows(self) -> list[dict[str, Any]]:
        """One row per adjustment, best first: rank, kind, arm, action, gain, unit, effect,
        sentence, the adjusted flight's outcome (``miss_m``, …; None where not flown), error and
        its scattered throws (``throws``, ``caught_throws``, ``catch_rate``,
        ``scatter_miss_p50_m``, ``failed_throws``; None unless ``low-catch-rate``)."""
        out = []
        for rank, a in enumerate(self.advice, start=1):
            after = (
                a.after.to_dict() if a.after is not None else dict.fromkeys(Outcome.__annotations__)
            )
            gain = a.gain if math.isfinite(a.gain) else None
            spread = a.scatter.to_dict() if a.scatter is not None else dict.fromkeys(SCATTER_KEYS)
            out.append(
                {
                    "rank": rank,
                    "kind": a.kind,
                    "arm": a.arm,
                    "action": a.action,
                    "gain": gain,
                    "unit": self.unit,
                    "effect": a.effect,
                    "sentence": a.sentence,
                    **after,
                    "error": a.error,
                    **spread,
                }
            )
        return out

    def to_pandas(self):
        """The table of :meth:`rows` as a DataFrame."""
        import pandas as pd

        return pd.DataFrame(self.rows())

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready (NaN as None): symptom, ranked_by, model, model_note, note, as_thrown,
        flights, catch_radius_m, base, scatter (the base's scattered throws, or None),
        scatter_note, advice (the rows)."""
        return json_ready(
            {
                "symptom": self.symptom,
                "ranked_by": self.ranked_by,
                "model": self.model,
                "model_note": self.model_note,
                "note": self.note,
                "as_thrown": self.as_thrown,
                "flights": self.flights,
                "catch_radius_m": self.catch_radius_m,
                "base": self.base.to_dict(),
                "scatter": None if self.base_scatter is None else self.base_scatter.to_dict(),
                "scatter_note": self.scatter_note,
                "advice": self.rows(),
            }
        )


def choose_model(config: Config, model: str | None) -> tuple[str, str]:
    """The model that answers, and why (the 6-DOF model for a planform unless asked)."""
    if model is not None:
        if model not in ("paper", "bet"):
            raise ConfigError(f"model = {model!r}: allowed paper, bet")
        return model, ""
    if has_planform(config) and config.model.name != "bet":
        return "bet", (
            "the boomerang has a planform (arms or a preset), so the 6-DOF model answered, "
            "which flies its coning, twist and tip weights (ask for model paper to use the "
            "paper's averaged model, which ignores them)"
        )
    return config.model.name, ""


def _check(symptom: Any, kinds: Any, steps: Any) -> tuple[str, ...]:
    if symptom not in SYMPTOMS:
        names = ", ".join(k for k in SYMPTOMS if k is not None)
        raise ValueError(f"symptom {symptom!r}: unknown (allowed: {names})")
    if isinstance(kinds, str):
        kinds = tuple(split_list(kinds))
    kinds = tuple(kinds)
    bad = [k for k in kinds if k not in KINDS]
    if bad:
        raise ValueError(f"adjustment {bad[0]!r}: unknown (allowed: {', '.join(KINDS)})")
    if not kinds:
        raise ValueError(f"adjustments: none given (allowed: {', '.join(KINDS)})")
    for key, value in dict(steps or {}).items():
        if key not in STEPS:
            raise ValueError(f"steps: {key!r} is not an adjustment (allowed: {', '.join(KINDS)})")
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        if not ok or not math.isfinite(value) or value <= 0:
            raise ValueError(f"steps[{key!r}] = {value!r}: allowed range (0, inf)")
    return kinds


def _fly_all(configs: Sequence[Config | None], progress) -> list[Flight | Exception | None]:
    """Fly each config on a thread per core (the compiled flights release the GIL)."""
    import numba

    from boomsim.simulate import simulate

    total = len(configs)
    done = [0]
    lock = threading.Lock()  # the progress is told from every thread, in order
    if progress is not None:
        progress(0, total)

    def fly(config: Config | None) -> Flight | Exception | None:
        try:
            return None if config is None else simulate(config)
        except Exception as exc:  # a case never stops the advice (as in a study)
            return exc
        finally:
            with lock:
                done[0] += 1
                if progress is not None:
                    progress(done[0], total)

    with warnings.catch_warnings():  # the flights' warnings stay on each Flight
        warnings.simplefilter("ignore")
        threads = min(numba.get_num_threads(), total)
        if threads < 2:
            return [fly(c) for c in configs]
        from concurrent.futures import ThreadPoolExecutor

        with ThreadPoolExecutor(max_workers=threads, thread_name_prefix="boomsim-advise") as pool:
            return list(pool.map(fly, configs))


def _built(adjustment: Adjustment, base: Config) -> Config | str:
    try:
        return adjustment.build(base)
    except ValueError as exc:  # ConfigError: the change leaves a key's range
        return str(exc).splitlines()[0]


def _advice(
    adj: Adjustment, built: Config | str, flown: Any, base: Outcome, goal: Goal, radius: float
) -> Advice:
    if isinstance(built, str) or not isinstance(flown, Flight):
        why = built if isinstance(built, str) else str(flown).splitlines()[0]
        return Advice(
            adj.kind, adj.action, adj.arm, f"not possible ({why})", math.nan, None, error=why
        )
    after = outcome(flown, radius)
    if after.end_reason in GAVE_UP:
        why = f"the solver gave up ({after.end_reason})"
        return Advice(
            adj.kind, adj.action, adj.arm, f"no answer: {why}", math.nan, after, built, flown, why
        )
    gain = _gain(goal, base, after)
    return Advice(adj.kind, adj.action, adj.arm, goal.words(base, after), gain, after, built, flown)


def _gain(goal: Goal, base: Outcome, after: Outcome) -> float:
    """The change of the ranked outcome [m or s], positive when better: for ``hits-ground``
    the change of the height where it comes back (0 on the ground: two flights that both come
    down have a gain of 0 and rank by their time aloft), else of the one score."""
    a, b = goal.score(base), goal.score(after)
    return float(b[1] - a[1]) if len(a) > 1 else float(b[0] - a[0])


def advise(
    config: Config,
    symptom: str | None = None,
    *,
    model: str | None = None,
    kinds: Sequence[str] | str = KINDS,
    steps: Mapping[str, float] | None = None,
    progress: Callable[[int, int], None] | None = None,
    throws: int = THROWS,
    seed: int = 0,
    catch_radius_m: float = CATCH_RADIUS_M,
) -> AdviceResult:
    """Fly each adjustment of ``config`` and rank them by ``symptom`` (module docstring).

    Parameters
    ----------
    config : Config
        The boomerang and the throw as the user throws it.
    symptom : str, optional
        What is wrong (:data:`SYMPTOMS`): ``lands-short``, ``lands-long``, ``lands-left``,
        ``lands-right``, ``too-high``, ``too-low``, ``hits-ground``, ``too-big-loop``,
        ``short-flight``, ``no-return``, ``low-catch-rate`` (each throw also thrown ``throws``
        times with a thrower's scatter, ranked by the catches, then their median miss); default:
        rank by how close it comes back.
    model : {"paper", "bet"}, optional
        The model; default the 6-DOF model for a planform, else the config's.
    kinds : sequence of str
        The kinds of adjustment to try (default all of :data:`KINDS`).
    steps : mapping of str to float, optional
        Sizes of the adjustments, per kind (default :data:`STEPS`: degrees, kg, fractions).
    progress : callable, optional
        ``progress(done, total)`` after every flight (after each chunk of scattered throws).
    throws : int
        Scattered throws of the base and of each adjustment for ``low-catch-rate`` (default
        :data:`THROWS`, at most :data:`MAX_THROWS`); unused by the other symptoms.
    seed : int
        Seed of the scatter, the same for every throw (common draws), in [0, 2**32 − 1].
    catch_radius_m : float
        How near the thrower a return counts as caught [m] (each flight's ``caught``, the
        scattered throws' catches; default :data:`~boomsim.studies.assess.CATCH_RADIUS_M`,
        within :data:`~boomsim.studies.assess.CATCH_RADIUS_BOUNDS`, as ``assess`` takes it).

    Returns
    -------
    AdviceResult
    """
    if not isinstance(config, Config):
        raise TypeError(f"advise expects a boomsim Config, got {type(config).__name__}")
    kinds = _check(symptom, kinds, steps)
    throws, seed = check_throws(throws, seed)
    radius = check_catch_radius(catch_radius_m)
    name, model_note = choose_model(config, model)
    if name == "paper" and symptom in LEVEL_BLIND:
        # refused before anything flies: a table of "no real change" had answered it (a new
        # user's trial), the note saying why only at its end
        raise ValueError(model_check(symptom, name))
    base_config = override(config, {"model.name": name}) if name != config.model.name else config
    goal = SYMPTOMS[symptom]
    todo = adjustments(base_config, name, kinds, steps)
    if not todo:
        raise ValueError(
            f"adjustments {', '.join(kinds)}: none applies to this boomerang with the {name} "
            "model (coning and twist need [[boomerang.arms]] or a preset and the 6-DOF model, "
            "pitch radial blades and the 6-DOF model, elevation the 6-DOF model, aim the 6-DOF "
            "model and a wind)"
        )
    built = [_built(a, base_config) for a in todo]
    configs = [base_config, *(b if isinstance(b, Config) else None for b in built)]
    nominal = len(configs)
    total = nominal + (throws * sum(c is not None for c in configs) if goal.dispersed else 0)
    told = None if progress is None else (lambda done, _: progress(done, total))
    flown = _fly_all(configs, told)
    base_flight = flown[0]
    if not isinstance(base_flight, Flight):
        raise ValueError(f"the base throw could not be flown: {base_flight}")
    base = outcome(base_flight, radius)
    if base.end_reason in GAVE_UP:
        raise ValueError(
            f"the base throw did not fly: the solver gave up ({base.end_reason}: "
            f"{base_flight.message}); check the design and the solver settings"
        )
    items = [
        _advice(a, b, f, base, goal, radius) for a, b, f in zip(todo, built, flown[1:], strict=True)
    ]
    base_scatter = None
    if goal.dispersed:
        base_scatter, items = _scattered(configs, items, throws, seed, nominal, told, radius)
    order = sorted(
        range(len(items)),
        key=lambda i: (items[i].after is None or items[i].error is not None, *_neg(goal, items[i])),
    )
    return AdviceResult(
        symptom=symptom,
        ranked_by=goal.what,
        model=name,
        model_note=model_note,
        base=base,
        base_flight=base_flight,
        advice=tuple(items[i] for i in order),
        base_scatter=base_scatter,
        catch_radius_m=radius,
        note=" ".join(
            n
            for n in (
                symptom_check(symptom, base),
                model_check(symptom, name, has_planform(base_config)),
                _all_caught(base_scatter),
            )
            if n
        ),
    )


def _neg(goal: Goal, item: Advice) -> tuple[float, ...]:
    if item.after is None or item.error is not None:
        return (0.0,)
    if item.scatter is not None:
        return tuple(-v for v in item.scatter.score())
    return tuple(-v for v in goal.score(item.after))


def _all_caught(base: Scatter | None) -> str:
    if base is None or base.caught < base.n:
        return ""
    return f"As thrown it is caught {base.n} of {base.n} times: the ranking keeps it so."


def _scattered(
    configs: list[Config | None],
    items: list[Advice],
    throws: int,
    seed: int,
    done: int,
    progress: Callable[[int, int], None] | None,
    radius: float,
) -> tuple[Scatter, list[Advice]]:
    """Throw the base and each adjustment that flew ``throws`` times with a thrower's scatter
    (the same seed for all); each item's gain is then the change of the throws caught."""
    out: list[Advice] = []
    count = [done]

    def thrown(config: Config) -> Scatter:
        start = count[0]
        tell = None if progress is None else (lambda d, _: progress(start + d, 0))
        result = scatter(config, throws, seed, tell, radius)
        count[0] = start + throws
        return result

    base = thrown(configs[0])  # type: ignore[arg-type]
    for config, item in zip(configs[1:], items, strict=True):
        if config is None:  # not built: nothing was flown for it
            out.append(item)
            continue
        if item.error is not None:  # the nominal flight gave up: it ranks last, unscattered
            count[0] += throws
            if progress is not None:
                progress(count[0], 0)
            out.append(item)
            continue
        s = thrown(config)
        words = scatter_words(base, s)
        out.append(replace(item, scatter=s, gain=float(s.caught - base.caught), effect=words))
    return base, out
