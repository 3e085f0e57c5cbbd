"""``POST /api/optimize``: a small, bounded design optimisation for the page (``boomsim optimize``).

The request is JSON: ``{"config": {...}, "vary": {"throw.spin_hz": [8, 14], ...}, "objective":
"catch-rate", "constraints": ["returned"], "budget": 40, "throws": 4, "seed": 0,
"catch_radius_m": 2}``; ``vary`` and ``objective`` are required (``catch_radius_m``: how near a
return counts as caught, 0.5–20 m, as ``boomsim optimize --catch-radius``). Everything is
bounded before anything flies (:class:`OptimizeLimits`): at most
:attr:`~OptimizeLimits.max_keys` varied keys, a budget of at most
:attr:`~OptimizeLimits.max_budget` designs and :attr:`~OptimizeLimits.max_flights` flights (a
catch rate flies 1 + ``throws`` per design), and a wall-clock deadline checked after every
generation, past which the search stops (HTTP 504). The designs fly one after another in one of
the server's simulation slots, and nothing is written to disk (the search keeps no store). The
answer is :meth:`boomsim.studies.OptimizeResult.to_dict` plus the results table (``columns``,
``rows``), the best design's config (``config``) and its ``best.toml`` text (``toml``). Every
failure is ``{"detail": [{"loc", "msg"}]}`` naming the field, the value and what is allowed.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, Request

from boomsim._config_text import SEED_MAX, short_repr
from boomsim.config import Config, ConfigError
from boomsim.web._errors import ApiError, refuse_twice
from boomsim.web._requests import catch_radius, only_keys, read_json_object

__all__ = ["TABLE_COLUMNS", "OptimizeLimits", "add_optimize_routes"]

_KEYS = (
    "config", "vary", "objective", "constraints", "budget", "throws", "seed", "catch_radius_m"
)  # fmt: skip
#: The columns of the results table in the answer (each varied key comes after ``generation``).
TABLE_COLUMNS = (
    "eval",
    "generation",
    "objective",
    "feasible",
    "catch_rate",
    "mass_kg",
    "returned",
    "miss_distance_m",
    "max_range_m",
    "flight_time_s",
    "end_reason",
)
_MAX_TEXT = 80  # characters of one key or constraint
_MAX_CONSTRAINTS = 4


@dataclass(frozen=True)
class OptimizeLimits:
    """What one optimisation may ask of the server.

    Attributes
    ----------
    max_keys : int
        Most varied keys.
    max_budget : int
        Most designs (the ``budget``).
    max_throws : int
        Most dispersed throws per design for a catch rate.
    max_flights : int
        Most flights of one request: ``budget`` × (1 + ``throws``) for a catch rate, else
        ``budget``.
    timeout_s : float
        Wall-clock limit [s]: checked after each generation (the search stops, HTTP 504).
    """

    max_keys: int = 3
    max_budget: int = 60
    max_throws: int = 6
    max_flights: int = 200
    timeout_s: float = 45.0


class _OutOfTime(Exception):
    """The search ran past the deadline (raised from its progress callback)."""


def _whole(data: dict[str, Any], key: str, default: int, low: int, high: int) -> int:
    value = data.get(key, default)
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise ApiError.one(
            422, key, f"{key} = {short_repr(value)}: a whole number in [{low}, {high}] here"
        )
    return value


#: The tables whose keys the page's optimisation does not vary (this server caps some of them).
_NOT_VARIED = ("solver", "model")


def _vary(value: Any, limits: OptimizeLimits) -> dict[str, tuple[float, float]]:
    shape = 'an object {KEY: [LO, HI]}, e.g. {"throw.spin_hz": [8, 14]}'
    if not isinstance(value, dict) or not value:
        raise ApiError.one(422, "vary", f"vary = {short_repr(value)}: give {shape}")
    if len(value) > limits.max_keys:
        raise ApiError.one(
            422, "vary", f"vary: {len(value)} keys, at most {limits.max_keys} on this server"
        )
    refuse_twice([str(key).strip() for key in value], "vary")  # as the schema reads them
    box: dict[str, tuple[float, float]] = {}
    for given, bounds in value.items():
        key = given.strip()  # as the schema reads it (" model.x" passed the check below)
        ok = (
            len(key) <= _MAX_TEXT
            and isinstance(bounds, list)
            and len(bounds) == 2
            and all(isinstance(v, int | float) and not isinstance(v, bool) for v in bounds)
            and all(math.isfinite(v) for v in bounds)
        )
        if not ok:
            shown = f"vary[{short_repr(key)}] = {short_repr(bounds)}"
            raise ApiError.one(422, "vary", f"{shown}: need [LO, HI], two finite numbers")
        if key.split(".")[0] in _NOT_VARIED:
            # their caps (the flight's duration, steps, elements, samples) hold the config, not
            # the designs the search draws: varied, they went past them (a hostile-input trial)
            raise ApiError.one(
                422,
                "vary",
                f"vary[{short_repr(key)}]: the solver's and the model's settings are not varied on "
                "this server (vary the boomerang, the throw, the section or the air)",
            )
        box[key] = (float(bounds[0]), float(bounds[1]))
    return box


def _constraints(value: Any) -> list[str]:
    if value is None:
        return []
    ok = isinstance(value, list) and len(value) <= _MAX_CONSTRAINTS
    if not ok or not all(isinstance(c, str) and len(c) <= _MAX_TEXT for c in value):
        raise ApiError.one(
            422,
            "constraints",
            f"constraints = {short_repr(value)}: a list of at most {_MAX_CONSTRAINTS} texts "
            "(returned, caught, miss_m<2, ...)",
        )
    return list(value)


#: Where a ``ConfigError`` of the search's own checks points, by the start of its message.
_LOCS = (
    ("--vary", "vary"),
    ("--objective", "objective"),
    ("--constraint", "constraints"),
    ("--budget", "budget"),
    ("--popsize", "budget"),
    ("--throws", "throws"),
    ("--seed", "seed"),
)


def _error(exc: ConfigError) -> ApiError:
    """A ConfigError of ``check_inputs`` as a 422 on the request's field (CLI flags unnamed)."""
    text = str(exc).splitlines()[0]
    for prefix, loc in _LOCS:
        if text.startswith(prefix):
            return ApiError.one(422, loc, text[2:].replace("--", ""))  # no CLI flags here
    return ApiError.one(422, "vary", f"vary: {text}")  # a key that is not one (key_spec's own)


def _request(data: dict[str, Any], limits: OptimizeLimits) -> dict[str, Any]:
    """The checked options of an optimisation (everything but the config)."""
    from boomsim.studies.optimize import OBJECTIVES

    objective = data.get("objective")
    if not isinstance(objective, str) or objective not in OBJECTIVES:
        raise ApiError.one(
            422,
            "objective",
            f"objective = {short_repr(objective)}: allowed {', '.join(OBJECTIVES)}",
        )
    options: dict[str, Any] = {
        "vary": _vary(data.get("vary"), limits),
        "objective": objective,
        "constraints": _constraints(data.get("constraints")),
        "budget": _whole(data, "budget", min(30, limits.max_budget), 1, limits.max_budget),
        "n_throws": _whole(data, "throws", min(4, limits.max_throws), 1, limits.max_throws),
        "seed": _whole(data, "seed", 0, 0, SEED_MAX),
        "catch_radius_m": catch_radius(data),
    }
    dispersed = objective == "catch-rate" or any("catch_rate" in c for c in options["constraints"])
    per_design = 1 + options["n_throws"] if dispersed else 1
    flights = options["budget"] * per_design
    if flights > limits.max_flights:
        raise ApiError.one(
            422,
            "budget",
            f"budget = {options['budget']}: {flights} flights ({per_design} per design), over "
            f"this server's cap of {limits.max_flights} (at most "
            f"{limits.max_flights // per_design} designs)",
        )
    return options


def _table(result: Any) -> dict[str, Any]:
    from boomsim.studies._search import py

    keys = list(result.values)
    columns = [c for c in ("eval", "generation", *keys, *TABLE_COLUMNS[2:]) if c in result.table]
    rows = [[py(v) for v in row] for row in result.table[columns].itertuples(index=False)]
    return {"columns": columns, "rows": rows}


def _optimize(config: Config, options: dict[str, Any], timeout_s: float) -> dict[str, Any]:
    from boomsim.studies.optimize import check_inputs, optimize

    vary, objective, constraints = options["vary"], options["objective"], options["constraints"]
    rest = {k: options[k] for k in ("budget", "n_throws", "seed", "catch_radius_m")}
    try:
        check_inputs(config, vary, objective, constraints, **rest)
    except ConfigError as exc:
        raise _error(exc) from None
    deadline = time.monotonic() + timeout_s

    def progress(done: int, budget: int) -> None:
        if time.monotonic() > deadline:
            raise _OutOfTime(done)

    try:
        result = optimize(
            config, vary, objective, constraints, **rest, backend="serial", progress=progress
        )
    except _OutOfTime as exc:
        raise ApiError.one(
            504,
            "server",
            f"the optimisation ran past {timeout_s:g} s, this server's limit, after "
            f"{exc.args[0]} designs; it was stopped (give a smaller budget, fewer throws or "
            "the paper model)",
        ) from None
    answer = result.to_dict()
    answer.pop("files")
    answer.update(
        table=_table(result),
        config=result.config.to_dict(),
        toml=result.to_toml(),
        warnings=list(result.warnings),
    )
    return answer


def add_optimize_routes(
    app: FastAPI,
    runner: Any,
    validate: Callable[[Any], Config],
    limits: OptimizeLimits | None = None,
) -> None:
    """Add ``POST /api/optimize`` to ``app`` (its caps and objectives go to ``GET /api/limits``).

    ``app``, ``runner`` and ``validate`` are those of
    :func:`boomsim.web.advise.add_advise_routes`; ``limits`` (an :class:`OptimizeLimits`)
    defaults to ``OptimizeLimits()``.
    """
    from dataclasses import asdict

    from boomsim.studies.optimize import OBJECTIVES

    limits = limits or OptimizeLimits()
    objectives = {name: goal.text for name, goal in OBJECTIVES.items()}
    app.state.optimize_limits = {**asdict(limits), "objectives": objectives}  # GET /api/limits

    @app.post("/api/optimize")
    async def optimize_route(request: Request) -> dict[str, Any]:
        """A bounded optimisation: ``{"config", "vary", "objective", ...}`` in (module
        docstring), ``boomsim optimize --json`` with the table, the best config and TOML out."""
        data = await read_json_object(request, app.state.limits)
        only_keys(data, _KEYS)
        options = _request(data, limits)
        config = validate(data.get("config", {}))
        wait_s = limits.timeout_s + 60.0  # the deadline stops it first; a last flight may run on
        return await runner.run(
            _optimize, config, options, limits.timeout_s, timeout_s=wait_s, what="optimisation"
        )
