"""``POST /api/fit``: fit the model to a track uploaded by the page (``boomsim fit`` on the web).

The request is JSON: ``{"track_csv": TEXT, "config": {...}, "free": [...], "frame": ...,
"loss": ..., "sigma_m": ..., "start": ...}``; only ``track_csv`` is required. The track is
untrusted: the body is capped at :attr:`FitLimits.max_track_bytes`, parsed in memory (nothing is
ever written to disk), the samples capped at :attr:`FitLimits.max_track_points`, and every
failure is a JSON error ``{"detail": [{"loc", "msg"}]}`` naming the problem (``loc`` is
``"track"``, ``"free"``, ``"body.KEY"`` or a config key).
"""

from __future__ import annotations

import io
import math
import re
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from fastapi import FastAPI, Request

from boomsim._config_text import short_repr
from boomsim._json import finite_list
from boomsim.config import Config, ConfigError
from boomsim.web._errors import ApiError, config_error_details, refuse_twice
from boomsim.web._requests import only_keys, parse_json_body, read_body

__all__ = ["FitLimits", "add_fit_routes"]

_KEYS = ("track_csv", "config", "free", "frame", "loss", "sigma_m", "start")


@dataclass(frozen=True)
class FitLimits:
    """What one fit request may ask of the server.

    Attributes
    ----------
    max_track_bytes : int
        Largest request body of ``/api/fit`` [bytes] (HTTP 413 above).
    max_track_points : int
        Most samples in the track.
    max_free : int
        Most free keys (each costs two flights per iteration).
    timeout_s : float
        Wall-clock limit of one fit [s] (HTTP 504 above).
    max_iterations : int
        The least-squares budget per start.
    """

    max_track_bytes: int = 2 * 1024 * 1024
    max_track_points: int = 20_000
    max_free: int = 8
    timeout_s: float = 120.0
    max_iterations: int = 40


async def _request_data(request: Request, limits: FitLimits) -> dict[str, Any]:
    body = await read_body(request, None, limits.max_track_bytes)
    data = parse_json_body(body)  # depth- and number-bounded; names the problem
    if not isinstance(data, dict):
        raise ApiError.one(422, "body", "expected a JSON object with track_csv (the CSV text)")
    only_keys(data, _KEYS)
    return data


def _track(data: dict[str, Any], limits: FitLimits):
    import pandas as pd

    from boomsim.studies.track import TrackError, check_fields, sample_lines, track_from_frame

    text = data.get("track_csv")
    if not isinstance(text, str) or not text.strip():
        raise ApiError.one(422, "track", "track_csv: give the track's CSV text (t_s,x_m,y_m[,z_m])")
    _check_samples(sample_lines(text), limits)  # before parsing: bounded work
    try:
        check_fields(text, "track")  # its header too: a column twice, semicolons or tabs
        table = pd.read_csv(io.StringIO(text), comment="#", skipinitialspace=True, low_memory=False)
        _check_samples(len(table), limits)  # as parsed (a quoted field may span lines)
        return track_from_frame(table, source="upload")
    except ApiError:
        raise
    except TrackError as exc:
        raise ApiError.one(422, "track", str(exc)) from None
    except Exception as exc:  # pandas' parser errors: one line, as JSON (never a class name)
        line = str(exc).splitlines()[0][:200] if str(exc).strip() else "unreadable"
        raise ApiError.one(422, "track", f"track: not a CSV table ({line})") from None


def _check_samples(n: int, limits: FitLimits) -> None:
    if n > limits.max_track_points:
        raise ApiError.one(
            422,
            "track",
            f"track: {n} samples, more than this server fits (at most {limits.max_track_points})",
        )


def _options(data: dict[str, Any], limits: FitLimits) -> dict[str, Any]:
    free = data.get("free")
    if free is not None:
        ok = isinstance(free, list) and free and all(isinstance(k, str) for k in free)
        if not ok:
            raise ApiError.one(
                422, "free", f"free must be a non-empty list of keys, got {short_repr(free)}"
            )
        if len(free) > limits.max_free:
            raise ApiError.one(
                422, "free", f"free: {len(free)} keys, at most {limits.max_free} on this server"
            )
        refuse_twice(free, "free")
    frame = data.get("frame")
    if frame is not None and frame != "throw":
        ok = isinstance(frame, dict) and all(
            isinstance(v, int | float) and not isinstance(v, bool) for v in frame.values()
        )
        if not ok:
            raise ApiError.one(422, "body.frame", "frame: null, 'throw' or {key: number}")
    sigma = data.get("sigma_m")
    if sigma is not None and (isinstance(sigma, bool) or not isinstance(sigma, int | float)):
        raise ApiError.one(
            422, "body.sigma_m", f"sigma_m must be a number, got {short_repr(sigma)}"
        )
    options: dict[str, Any] = {"frame": frame, "sigma_m": sigma}
    for key, default in (("loss", "linear"), ("start", "auto")):
        value = data.get(key, default)
        if not isinstance(value, str):
            raise ApiError.one(
                422, f"body.{key}", f"{key} must be a string, got {short_repr(value)}"
            )
        options[key] = value
    if free is not None:
        options["free"] = free
    return options


def _fit_job(track, config: Config, options: dict[str, Any], limits: FitLimits):
    from boomsim.studies.fit import fit

    try:
        return fit(track, config, max_iterations=limits.max_iterations, **options)
    except ConfigError as exc:
        text = str(exc)
        if text.startswith(("fit:", "frame", "loss", "start", "sigma_m", "bounds")):
            # the request's field the message starts with, as the type checks name it
            # (body.frame.x0_m, body.loss, ...: a thrower's trial found both "frame" and
            # "body.frame"); a message of the whole fit is the request's ("body")
            field = re.match(r"[\w.\[\]]+", text).group().rstrip(".")  # type: ignore[union-attr]
            raise ApiError.one(422, "body" if field == "fit" else f"body.{field}", text) from None
        raise ApiError(422, config_error_details(text)) from None


def _answer(result) -> dict[str, Any]:
    track = result.track
    path = result.path_m
    answer = result.to_dict()
    answer["track"] = {
        "t_s": finite_list(track.t_s),
        **{
            name: finite_list(track.positions_m[:, i])
            for i, name in enumerate(("x_m", "y_m", "z_m")[: track.positions_m.shape[1]])
        },
    }
    answer["path"] = {
        "x_m": finite_list(path[:, 0]),
        "y_m": finite_list(path[:, 1]),
        "z_m": finite_list(path[:, 2]),
    }
    answer["residuals_m"] = [finite_list(result.residuals_m[:, i]) for i in range(result.compared)]
    answer["config"] = result.config.to_dict()
    answer["toml"] = result.to_toml()
    return answer


def add_fit_routes(
    app: FastAPI,
    runner: Any,
    validate: Callable[[Any], Config],
    limits: FitLimits | None = None,
) -> None:
    """Add ``POST /api/fit`` to ``app``.

    ``app``, ``runner`` and ``validate`` are those of
    :func:`boomsim.web.advise.add_advise_routes`; ``limits`` (a :class:`FitLimits`) defaults to
    ``FitLimits()``.
    """
    limits = limits or FitLimits()
    app.state.fit_limits = limits

    @app.post("/api/fit")
    async def fit_track(request: Request) -> dict[str, Any]:
        """Fit a track: ``{"track_csv": "t_s,x_m,y_m\\n...", "free": [...], "config": {...}}``."""
        data = await _request_data(request, limits)
        track = _track(data, limits)
        cap = getattr(getattr(app.state, "limits", None), "max_flight_time_s", math.inf)
        duration = float(track.t_s[-1] - min(track.t_s[0], 0.0))
        if duration + 1.0 > cap:  # the fit flies up to the last sample (plus 1 s)
            raise ApiError.one(
                422,
                "track",
                f"track: its samples reach {duration:g} s after t = 0, longer than this server "
                f"flies (at most {cap - 1.0:g} s; the flight cap is {cap:g} s)",
            )
        options = _options(data, limits)
        config = validate(data.get("config", {}))
        result = await runner.run(
            _fit_job, track, config, options, limits, timeout_s=limits.timeout_s, what="fit"
        )
        return _answer(result)
