"""The FastAPI app of ``boomsim serve``: one page and a JSON API over ``simulate``.

Every request is bounded (see :class:`~boomsim.web.Limits`): the config is validated by the same
:func:`boomsim.config.config_from_dict` as the CLI's, then checked against the server's caps;
flights run in a small pool of worker threads behind a non-blocking semaphore (a request over the
limit gets HTTP 429 at once) and with a wall-clock timeout (HTTP 504). No user text is evaluated
as code, and only the files of the static folder (and plotly.js from the plotly package) are
served.
"""

from __future__ import annotations

import asyncio
import contextlib
import inspect
import math
from dataclasses import asdict
from pathlib import Path
from typing import Any

from fastapi import FastAPI, Request
from fastapi.responses import FileResponse, HTMLResponse, Response
from starlette.exceptions import HTTPException as StarletteHTTPException

from boomsim._config_text import short_repr
from boomsim._json import finite_list, json_ready
from boomsim._version import __version__
from boomsim.config import (
    Config,
    ConfigError,
    default_config,
    dump_toml,
    loads_toml,
)
from boomsim.simulate import simulate
from boomsim.web._api_page import api_page
from boomsim.web._design import add_design_routes, preset_planform
from boomsim.web._errors import (
    ApiError,
    config_error_details,
    handle_api_error,
    handle_http_error,
    handle_unexpected_error,
    refuse_twice,
)
from boomsim.web._limits import Limits, section_names
from boomsim.web._requests import only_keys, read_body, read_json_object, validated_config
from boomsim.web._runner import Runner
from boomsim.web._worker import stop_workers

__all__ = ["DEFAULT_TUNE_FREE", "create_app"]

STATIC_DIR = Path(__file__).parent / "static"

#: The launch conditions the tuner changes when a request names none (the tuner's own default
#: when it has one).
DEFAULT_TUNE_FREE = (
    "throw.speed_mps",
    "throw.spin_hz",
    "throw.launch_angle_deg",
    "throw.heading_deg",
)

_SECURITY_HEADERS = {
    "X-Content-Type-Options": "nosniff",
    "Referrer-Policy": "no-referrer",
    "Content-Security-Policy": (
        "default-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
        "script-src 'self'; connect-src 'self'; object-src 'none'; frame-ancestors 'none'"
    ),
}


def _static_files() -> dict[str, Path]:
    """The only files the server sends: the static folder's, and plotly.js (offline)."""
    files = {p.name: p for p in STATIC_DIR.iterdir() if p.is_file()}
    try:
        import plotly
    except ImportError:  # the page then says that plotly is missing
        return files
    plotly_js = Path(plotly.__file__).parent / "package_data" / "plotly.min.js"
    if plotly_js.is_file():
        files["plotly.min.js"] = plotly_js
    return files


# ---------------------------------------------------------------------------------------------
# Request parsing


def _free_keys(free: Any) -> list[str]:
    if free is None:
        try:
            from boomsim.studies import DEFAULT_FREE
        except ImportError:
            return list(DEFAULT_TUNE_FREE)
        return list(DEFAULT_FREE)
    if not isinstance(free, list) or not free or not all(isinstance(k, str) for k in free):
        raise ApiError.one(
            422, "free", f"free must be a non-empty list of dotted keys, got {short_repr(free)}"
        )
    if len(free) > MAX_TUNE_FREE:
        raise ApiError.one(422, "free", f"free: {len(free)} keys, at most {MAX_TUNE_FREE}")
    refuse_twice(free, "free")
    for key in free:
        table, _, name = key.partition(".")
        node = Config.model_fields.get(table)
        fields = getattr(node.annotation, "model_fields", {}) if node else {}
        if name not in fields:
            raise ApiError.one(
                422, "free", f"free: {short_repr(key)} is not a config key (table.key)"
            )
    return free


#: Most keys /api/tune searches at once (a 1,000-key list was accepted and echoed back).
MAX_TUNE_FREE = 8


def _check_tune_free(config: Config, free: list[str]) -> None:
    """Each free key a number with default bounds (the API takes no bounds), before any flight:
    a 422 at ``free`` naming the key (a text key had failed deep inside the search)."""
    try:
        from boomsim.studies._keys import key_spec
        from boomsim.studies.tune import TABLE1_BOUNDS, tune_bounds
    except ImportError:  # no tuner: the endpoint answers 501 first
        return
    try:
        for key in free:
            key_spec(key, config)  # a number of this config, or named
        tune_bounds(config, [k for k in free if k in TABLE1_BOUNDS], None)
    except ConfigError as exc:
        raise ApiError.one(422, "free", str(exc)) from None
    unbounded = [k for k in free if k not in TABLE1_BOUNDS]
    if unbounded:
        raise ApiError.one(
            422,
            "free",
            f"free: {unbounded[0]} has no default bounds, and this API tunes only keys that have "
            f"them: {', '.join(TABLE1_BOUNDS)}",
        )


# ---------------------------------------------------------------------------------------------
# Results


#: Most samples of a flight's ``attitude`` (the animation's frames).
MAX_ATTITUDE_SAMPLES = 400


def _attitude(flight: Any) -> dict[str, Any] | None:
    """The disc normal along a 6-DOF flight, every k-th output sample (None for the paper model).

    ``index`` are the samples' positions in ``trajectory``; ``normal_t`` the unit disc normal
    (the rounded side) in the throw frame.
    """
    if flight.config.model.name != "bet":
        return None
    from boomsim.models.bet.attitude import disc_normal_t

    try:
        normal = disc_normal_t(flight)
    except ValueError:
        return None
    step = max(1, math.ceil(len(normal) / MAX_ATTITUDE_SAMPLES))
    index = list(range(0, len(normal), step))
    if index[-1] != len(normal) - 1:
        index.append(len(normal) - 1)
    return {
        "index": index,
        "t_s": finite_list(flight.series["t_s"][index]),
        "normal_t": [finite_list(row) for row in normal[index]],
    }


def _flight_json(flight: Any) -> dict[str, Any]:
    return {
        "summary": json_ready(flight.summary()),  # NaN/inf are not JSON: None
        "trajectory": {k: finite_list(v) for k, v in flight.series.items()},
        "attitude": _attitude(flight),
        "status": flight.status,
        "message": flight.message,
        "warnings": list(flight.warnings),
        "config": flight.config.to_dict(),
    }


def _fly(config: Config) -> Any:
    return simulate(config)


#: Frames of the page's "Download GIF" (``POST /api/animation.gif``): a bounded render.
ANIMATION_FRAMES = 60


def _animation_gif(config: Config) -> bytes:
    """Fly ``config`` and draw it as a GIF of at most :data:`ANIMATION_FRAMES` frames, written
    in a private temporary folder and answered as bytes (nothing is left on disk)."""
    import tempfile

    flight = simulate(config)
    with tempfile.TemporaryDirectory(prefix="boomsim-gif-") as tmp:
        path = flight.animate(Path(tmp) / "flight.gif", max_frames=ANIMATION_FRAMES, dpi=80)
        return path.read_bytes()


def _tune(config: Config, free: list[str], max_flights: int) -> Any:
    from boomsim.studies import tune

    options: dict[str, Any] = {}
    if "max_flights" in inspect.signature(tune).parameters:
        options["max_flights"] = max_flights
    return tune(config, free=free, **options)


def _tune_available() -> bool:
    try:
        from boomsim.studies import tune  # noqa: F401
    except ImportError:
        return False
    return True


def _planform_geometry(shape: Any) -> dict[str, Any] | None:
    """Blades, radius, chord, thickness and mass of a planform (before ``preset_boomerang``)."""
    arms = getattr(shape, "arms", None)
    if not arms:
        return None
    geometry = {
        "blades": len(arms),
        "radius_m": max(arm.length_m for arm in arms),
        "chord_m": arms[0].root_chord_m,
        "thickness_m": shape.thickness_m,
    }
    if getattr(shape, "mass_kg", None) is not None:
        geometry["mass_kg"] = shape.mass_kg
    return geometry


def _presets() -> list[dict[str, Any]]:
    """Preset boomerangs, with the ``boomerang`` table each one sets, and the dotted-key changes
    of its known returning 6-DOF throw where it has one (``known_throw``,
    ``boomsim.presets.returning_throw``).

    Uses ``boomsim.presets()`` and ``boomsim.preset_boomerang(name)`` where this boomsim has them,
    else the planforms of ``boomsim.geometry.planform``.
    """
    import boomsim
    from boomsim.presets import returning_throw

    planforms: dict[str, Any] = {}
    descriptions: dict[str, str] = {}
    with contextlib.suppress(ImportError):
        from boomsim.geometry import planform

        planforms = dict(getattr(planform, "PRESETS", {}))
        descriptions = dict(getattr(planform, "PRESET_DESCRIPTIONS", {}))
    if callable(getattr(boomsim, "presets", None)):
        descriptions = dict(boomsim.presets())
    table_of = getattr(boomsim, "preset_boomerang", None)
    out = []
    for name, description in descriptions.items():
        entry: dict[str, Any] = {"name": name, "description": description}
        table = None
        if callable(table_of):
            with contextlib.suppress(ValueError, KeyError):
                table = json_ready(dict(table_of(name)))
        if table is None:
            table = _planform_geometry(planforms.get(name))
        if table is not None:
            table.pop("preset", None)
            entry["boomerang"] = table
        planform_table = preset_planform(name)
        if planform_table is not None:
            entry["planform"] = planform_table  # the preset's own table, arms and all
        with contextlib.suppress(ValueError, KeyError):  # a preset without a known return
            entry["known_throw"] = json_ready(dict(returning_throw(name)))
        out.append(entry)
    return out


def _download(text: str, media_type: str, filename: str) -> Response:
    return Response(
        text,
        media_type=media_type,
        headers={"Content-Disposition": f'attachment; filename="{filename}"'},
    )


# ---------------------------------------------------------------------------------------------
# The app


def create_app(
    limits: Limits | None = None, warm_up: bool = False, optimize_limits: Any = None
) -> FastAPI:
    """The web app: the page at ``/`` and the JSON API under ``/api``.

    Parameters
    ----------
    limits : Limits, optional
        The server's bounds; default ``Limits()``.
    warm_up : bool
        Fly the default throw once at start-up, so that the compiled kernels are loaded (or
        compiled, after a source change: seconds) before the first visitor throws.
    optimize_limits : boomsim.web.optimize.OptimizeLimits, optional
        The caps of ``POST /api/optimize``; default ``OptimizeLimits()``.

    Returns
    -------
    FastAPI
        The app, for ``uvicorn`` or FastAPI's ``TestClient``.
    """
    limits = limits or Limits()
    runner = Runner(limits.max_concurrent)
    files = _static_files()

    async def _warm_up() -> None:
        with contextlib.suppress(ApiError):
            await runner.run(_fly, default_config(), timeout_s=600.0, what="warm-up flight")

    @contextlib.asynccontextmanager
    async def lifespan(app: FastAPI):
        task = asyncio.create_task(_warm_up()) if warm_up else None
        yield
        if task is not None:
            task.cancel()
        runner.shutdown()
        stop_workers()  # outline imports still running in their worker processes

    app = FastAPI(
        title="boomsim",
        version=__version__,
        summary="Boomerang flight simulation: the page and its JSON API.",
        lifespan=lifespan,
        docs_url=None,  # FastAPI's page needs a CDN and inline script: _api_page's instead
        redoc_url=None,
        openapi_url="/api/openapi.json",
    )
    app.state.limits = limits
    app.add_exception_handler(ApiError, handle_api_error)
    app.add_exception_handler(StarletteHTTPException, handle_http_error)  # 404, 405
    app.add_exception_handler(Exception, handle_unexpected_error)
    add_design_routes(app, runner, limits)

    @app.middleware("http")
    async def security_headers(request: Request, call_next):
        response = await call_next(request)
        for key, value in _SECURITY_HEADERS.items():
            response.headers.setdefault(key, value)
        return response

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC_DIR / "index.html", media_type="text/html")

    @app.get("/static/{name}", include_in_schema=False)
    def static(name: str) -> FileResponse:
        path = files.get(name)  # a fixed table of names: nothing else, no path is ever joined
        if path is None:
            raise ApiError.one(404, "path", f"no such file: {short_repr(name)}")
        return FileResponse(path)

    @app.get("/api/docs", include_in_schema=False)
    def api_docs() -> HTMLResponse:
        return HTMLResponse(api_page(app.openapi()))

    @app.get("/api/schema")
    def schema() -> dict[str, Any]:
        """The config's JSON schema (the same pydantic model the CLI validates with)."""
        return Config.model_json_schema()

    @app.get("/api/defaults")
    def defaults() -> dict[str, Any]:
        """The default config as nested JSON (the TOML's structure)."""
        return default_config().to_dict()

    @app.get("/api/limits")
    def get_limits() -> dict[str, Any]:
        """This server's caps and the tuner's availability."""
        optimize = app.state.optimize_limits  # web/optimize.py's caps and objectives
        return {**asdict(limits), "tune_available": _tune_available(), "optimize": optimize}

    @app.get("/api/labels")
    def labels() -> dict[str, Any]:
        """How a designer's table labels the summary's keys, with their units (the CLI's own)."""
        from boomsim.flight import SUMMARY_LABELS

        return {"summary": SUMMARY_LABELS}

    @app.get("/api/presets")
    def presets() -> dict[str, Any]:
        """Preset boomerangs (name, description and, where known, their geometry)."""
        return {"presets": _presets(), "sections": list(section_names())}

    @app.post("/api/fly")
    async def fly(request: Request) -> dict[str, Any]:
        """Fly a config (nested JSON, missing keys take the defaults; ``{}`` is the default)."""
        config = validated_config(await read_json_object(request, limits), limits)
        flight = await runner.run(_fly, config, timeout_s=limits.flight_timeout_s, what="flight")
        return _flight_json(flight)

    @app.post("/api/flight.csv")
    async def flight_csv(request: Request) -> Response:
        """Fly a config and answer the flight table as CSV (the CLI's ``flight.csv``)."""
        config = validated_config(await read_json_object(request, limits), limits)
        flight = await runner.run(_fly, config, timeout_s=limits.flight_timeout_s, what="flight")
        return _download(flight.to_dataframe().to_csv(index=False), "text/csv", "flight.csv")

    @app.post("/api/animation.gif")
    async def animation_gif(request: Request) -> Response:
        """Fly a config and answer it as a GIF (``boomsim fly --animate``, at most
        :data:`ANIMATION_FRAMES` frames; the tuner's wall-clock limit, drawing takes longer
        than flying)."""
        config = validated_config(await read_json_object(request, limits), limits)
        data = await runner.run(
            _animation_gif, config, timeout_s=limits.tune_timeout_s, what="animation"
        )
        return Response(
            data,
            media_type="image/gif",
            headers={"Content-Disposition": 'attachment; filename="flight.gif"'},
        )

    @app.post("/api/config.toml")
    async def config_toml(request: Request) -> Response:
        """The validated config (nested JSON in) as TOML text."""
        config = validated_config(await read_json_object(request, limits), None)
        return _download(dump_toml(config), "application/toml", "boomsim.toml")

    @app.post("/api/toml")
    async def from_toml(request: Request) -> dict[str, Any]:
        """TOML text in (the body), the validated config out as nested JSON."""
        body = await read_body(request, limits)
        try:
            data = loads_toml(body.decode("utf-8"), "toml")
        except UnicodeDecodeError as exc:
            raise ApiError.one(422, "toml", f"not UTF-8 text: {exc}") from None
        except ConfigError as exc:  # "toml: not valid TOML (...)", or a bad number's key
            raise ApiError(422, config_error_details(str(exc))) from None
        return {"config": validated_config(data, None).to_dict()}

    @app.post("/api/tune")
    async def tune(request: Request) -> dict[str, Any]:
        """Tune the launch: ``{"config": {...}, "free": ["throw.speed_mps", ...]}``."""
        if not _tune_available():
            raise ApiError.one(
                501,
                "server",
                "throw tuning is not available in this boomsim (boomsim.studies.tune is missing)",
            )
        data = await read_json_object(request, limits)
        only_keys(data, ("config", "free"))
        config = validated_config(data.get("config", {}), limits)
        free = _free_keys(data.get("free"))
        _check_tune_free(config, free)
        result = await runner.run(
            _tune,
            config,
            free,
            limits.max_tune_flights,
            timeout_s=limits.tune_timeout_s,
            what="tune",
        )
        answer: dict[str, Any] = {
            "values": json_ready(dict(getattr(result, "values", {}) or {})),
            "success": bool(getattr(result, "success", False)),
            "message": str(getattr(result, "message", "")),
            "free": free,
        }
        tuned = getattr(result, "config", None)
        if isinstance(tuned, Config):
            answer["config"] = tuned.to_dict()
        flight = getattr(result, "flight", None)
        if flight is not None:
            answer.update(
                {k: v for k, v in _flight_json(flight).items() if k in ("summary", "trajectory")}
            )
        return answer

    from boomsim.web.fit import add_fit_routes  # POST /api/fit (its own module)

    add_fit_routes(app, runner, lambda data: validated_config(data, limits))
    from boomsim.web.advise import add_advise_routes  # POST /api/advise (its own module)

    validate = lambda data: validated_config(data, limits)  # noqa: E731
    add_advise_routes(app, runner, validate, limits.tune_timeout_s)
    from boomsim.web.optimize import add_optimize_routes  # POST /api/optimize (its own module)

    add_optimize_routes(app, runner, validate, optimize_limits)
    return app
