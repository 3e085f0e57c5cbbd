"""Errors of the JSON API, all in one shape: ``{"detail": [{"loc": KEY, "msg": TEXT}, ...]}``.

``loc`` is the dotted config key the message is about (``"throw.speed_mps"``), a table
(``"section"``), or one of ``"body"`` (the request itself), ``"toml"``, ``"free"`` and
``"server"`` (busy, timed out, not available). ``msg`` is the library's own message, unchanged, so
the page shows the same text as the CLI.
"""

from __future__ import annotations

import logging
import re
from typing import Any

from fastapi import Request
from fastapi.responses import JSONResponse

from boomsim.config import Config

__all__ = [
    "ApiError",
    "config_error_details",
    "handle_api_error",
    "handle_http_error",
    "handle_unexpected_error",
    "internal_error",
    "refuse_twice",
]

_LOG = logging.getLogger("boomsim.web")

_TABLES = tuple(Config.model_fields)
# ConfigError joins several messages with "; ", each starting with its dotted key and then
# " = value: ..." or ": ...", or (a table's own check) with "table.key ...".
# Keys of array items carry their index: ``boomerang.arms[0].length_m``.
_KEY_TEXT = r"[A-Za-z_]\w*(?:\[\d+\])*(?:\.[A-Za-z_]\w*(?:\[\d+\])*)*"
_SPLIT = re.compile(
    r";\s+(?=(?:{t})\.\w|{k}(?: = |: ))".format(t="|".join((*_TABLES, "config")), k=_KEY_TEXT)
)
_KEY = re.compile(rf"^({_KEY_TEXT})(?P<after> = |: | |$)")


class ApiError(Exception):
    """An error answered as JSON with a status code and ``detail`` entries."""

    def __init__(
        self,
        status_code: int,
        details: list[dict[str, str]],
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__("; ".join(d["msg"] for d in details))
        self.status_code = status_code
        self.details = details
        self.headers = headers

    @classmethod
    def one(cls, status_code: int, loc: str, msg: str, **kwargs: Any) -> ApiError:
        """An error with a single ``detail`` entry."""
        return cls(status_code, [{"loc": loc, "msg": msg}], **kwargs)


def refuse_twice(keys: list[str], loc: str) -> None:
    """A 422 on ``loc`` naming the first key given twice in ``keys`` (``/api/fit`` had merged
    them without a word where ``/api/tune`` refused them: a hostile-input trial)."""
    from boomsim._config_text import first_repeated, short_repr

    twice = first_repeated(keys)
    if twice is not None:
        raise ApiError.one(422, loc, f"{loc}: {short_repr(twice)} is given twice")


def config_error_details(message: str) -> list[dict[str, str]]:
    """Split a :class:`boomsim.ConfigError` message into ``{"loc", "msg"}`` entries.

    Parameters
    ----------
    message : str
        The error's text, e.g. ``"throw.spin_hz = -3: Input should be greater than 0 (allowed
        range (0, 60])"``.

    Returns
    -------
    list of dict
        One entry per message; ``loc`` is the dotted key the message starts with, or
        ``"config"`` when it names none.
    """
    details = []
    for part in _SPLIT.split(message.strip()):
        if not part:
            continue
        match = _KEY.match(part)
        key = match.group(1) if match else ""
        known = key.split(".")[0] in (*_TABLES, "config")
        # "thro: unknown key (...)" names a key that is not a table: still that key.
        named = match is not None and match.group("after") in (" = ", ": ")
        loc = key if key and (known or named) else "config"
        details.append({"loc": loc, "msg": part})
    return details or [{"loc": "config", "msg": message}]


async def handle_api_error(request: Request, exc: Exception) -> JSONResponse:
    """FastAPI exception handler for :class:`ApiError`."""
    assert isinstance(exc, ApiError)
    return JSONResponse({"detail": exc.details}, status_code=exc.status_code, headers=exc.headers)


async def handle_http_error(request: Request, exc: Exception) -> JSONResponse:
    """FastAPI handler for the router's own errors (404 no such path, 405 wrong method): in the
    API's shape, ``loc`` ``"path"`` or ``"method"``, the router's headers (``Allow``) kept."""
    from starlette.exceptions import HTTPException

    assert isinstance(exc, HTTPException)
    path, method = request.url.path, request.method
    if exc.status_code == 404:
        detail = {"loc": "path", "msg": f"no such path: {path} (the API is listed at /api/docs)"}
    elif exc.status_code == 405:
        allowed = (exc.headers or {}).get("Allow", "")
        detail = {"loc": "method", "msg": f"{path} does not take {method} (allowed: {allowed})"}
    else:
        text = exc.detail if isinstance(exc.detail, str) else "the request was refused"
        detail = {"loc": "body", "msg": text}
    return JSONResponse({"detail": [detail]}, status_code=exc.status_code, headers=exc.headers)


def internal_error(what: str = "request") -> ApiError:
    """The JSON 500 of a bug: it says so, and keeps the internals (type, text, trace) in the log."""
    return ApiError.one(
        500,
        "server",
        f"the {what} failed: an internal error of boomsim (a bug; the server's log has the "
        "details, please report it)",
    )


async def handle_unexpected_error(request: Request, exc: Exception) -> JSONResponse:
    """FastAPI handler for any other exception: a JSON 500 without internals, logged in full."""
    _LOG.error("%s %s failed", request.method, request.url.path, exc_info=exc)
    error = internal_error("request")
    return JSONResponse({"detail": error.details}, status_code=500)
