"""``POST /api/advise``: tuning advice for the page (``boomsim advise`` on the web).

The request is JSON: ``{"config": {...}, "symptom": "lands-short", "only": ["coning", ...],
"model": "bet", "throws": 20, "seed": 0, "catch_radius_m": 2}``; every key is optional (``{}``
advises the default throw, ranked by how close it comes back; ``catch_radius_m``: how near a
return counts as caught, 0.5–20 m, as ``boomsim advise --catch-radius``). ``throws`` and
``seed`` are those of the ``low-catch-rate`` symptom (each throw thrown ``throws`` times with a
thrower's scatter; at most :data:`MAX_THROWS` here) and are refused with another symptom. The
config is validated and checked against the server's caps like a flight's; the work is bounded
by the number of adjustments (at most 5 per arm of at most 8 arms, plus 10 of the throw), by the
throws of each, and by the tuner's wall-clock limit. The answer is the JSON of ``boomsim advise
--json`` plus the tracks (``x_m``, ``y_m``, ``z_m``, ``t_s``, at most :data:`TRACK_POINTS`
samples each) of the base flight (``base_track``) and of each adjustment (``track`` in its row)
for the page's before/after plot. Every failure is ``{"detail": [{"loc", "msg"}]}`` naming the
problem.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from fastapi import FastAPI, Request

from boomsim._config_text import SEED_MAX, short_repr
from boomsim._json import finite_list
from boomsim.config import Config, ConfigError
from boomsim.web._errors import ApiError
from boomsim.web._requests import catch_radius, only_keys, read_json_object

__all__ = ["MAX_THROWS", "TRACK_POINTS", "add_advise_routes"]

#: Most samples of each track in the answer.
TRACK_POINTS = 200
#: Most scattered throws per adjustment of one request (``low-catch-rate``): a tri-blader's 24
#: throws × 31 flights, about 750 flights (seconds on 2 cores; the wall-clock limit bounds it).
MAX_THROWS = 30
_KEYS = ("config", "symptom", "only", "model", "throws", "seed", "catch_radius_m")
#: Whole-number request keys of the catch rate: (default, lowest, highest).
_WHOLE = {"throws": (20, 1, MAX_THROWS), "seed": (0, 0, SEED_MAX)}


def _track(flight: Any) -> dict[str, list[float | None]]:
    end = flight.returned_index if flight.returned_index is not None else flight.t.size - 1
    step = max(1, math.ceil((end + 1) / TRACK_POINTS))
    index = list(range(0, end + 1, step))
    if index[-1] != end:
        index.append(end)
    return {key: finite_list(flight.series[key][index]) for key in ("t_s", "x_m", "y_m", "z_m")}


def _advise(
    config: Config,
    symptom: str | None,
    only: list[str] | None,
    model: str | None,
    scatter: dict[str, int],
    radius: float,
):
    from boomsim.studies.advise import KINDS, advise

    try:
        result = advise(
            config,
            symptom,
            model=model,
            kinds=only or KINDS,
            throws=scatter["throws"],
            seed=scatter["seed"],
            catch_radius_m=radius,
        )
    except ConfigError:
        raise  # the runner names its key
    except ValueError as exc:  # no adjustment applies, the base throw did not fly
        raise ApiError.one(422, "advice", str(exc).splitlines()[0]) from None
    answer = result.to_dict()
    answer["base_track"] = _track(result.base_flight)
    for row, item in zip(answer["advice"], result.advice, strict=True):
        row["track"] = _track(item.flight) if item.flight is not None else None
    return answer  # to_dict is JSON-ready, the tracks finite lists


def _symptom(value: Any) -> str | None:
    from boomsim.studies.advise import SYMPTOMS

    if value is None or (isinstance(value, str) and value in SYMPTOMS):
        return value
    names = ", ".join(k for k in SYMPTOMS if k is not None)
    raise ApiError.one(
        422, "symptom", f"symptom {short_repr(value)}: unknown (allowed: {names}, or null)"
    )


def _only(value: Any) -> list[str] | None:
    from boomsim.studies.advise import KINDS

    if value is None:
        return None
    ok = isinstance(value, list) and value and all(isinstance(k, str) for k in value)
    bad = [k for k in value if k not in KINDS] if ok else []
    if not ok or bad or len(value) > len(KINDS):
        what = f"{short_repr(bad[0])} is not one" if bad else f"got {short_repr(value)}"
        raise ApiError.one(
            422, "only", f"only: a list of adjustments, {what} (allowed: {', '.join(KINDS)})"
        )
    return list(dict.fromkeys(value))


def _scatter(data: dict[str, Any], symptom: str | None) -> dict[str, int]:
    """``throws`` and ``seed``, checked: whole numbers in their range, and only for the
    ``low-catch-rate`` symptom (another symptom flies no scattered throws)."""
    out = {}
    for key, (default, low, high) in _WHOLE.items():
        value = data.get(key, default)
        if key in data and symptom != "low-catch-rate":
            raise ApiError.one(
                422,
                key,
                f"{key}: only with symptom low-catch-rate (got symptom {short_repr(symptom)})",
            )
        if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
            raise ApiError.one(
                422, key, f"{key} = {short_repr(value)}: a whole number, allowed [{low}, {high}]"
            )
        out[key] = value
    return out


def _model(value: Any) -> str | None:
    if value is None or value in ("paper", "bet"):
        return value
    raise ApiError.one(422, "model", f"model {short_repr(value)}: allowed paper, bet, or null")


def add_advise_routes(
    app: FastAPI, runner: Any, validate: Callable[[Any], Config], timeout_s: float
) -> None:
    """Add ``POST /api/advise`` to ``app``.

    Parameters
    ----------
    app : FastAPI
        The web app of :func:`boomsim.web.app.create_app`.
    runner : object
        Its worker pool (``await runner.run(func, *args, timeout_s=..., what=...)``).
    validate : callable
        Config JSON → validated config within the server's caps (422 otherwise).
    timeout_s : float
        Wall-clock limit of one request [s] (HTTP 504 above).
    """

    @app.post("/api/advise")
    async def advise_route(request: Request) -> dict[str, Any]:
        """What to bend or throw differently: ``{"config": {...}, "symptom": "lands-short"}``
        in, ``boomsim advise --json`` and the tracks out (module docstring)."""
        data = await read_json_object(request, app.state.limits)
        only_keys(data, _KEYS)
        config = validate(data.get("config", {}))
        symptom, only = _symptom(data.get("symptom")), _only(data.get("only"))
        model = _model(data.get("model"))
        scatter = _scatter(data, symptom)
        radius = catch_radius(data)
        return await runner.run(
            _advise,
            config,
            symptom,
            only,
            model,
            scatter,
            radius,
            timeout_s=timeout_s,
            what="advice",
        )
