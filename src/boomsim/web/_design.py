"""The designer's endpoints of the JSON API: planform report, outline import, assessment.

* ``POST /api/planform``: a config's ``boomerang`` table in, the JSON of
  ``boomsim planform show --json`` out (:func:`boomsim.models.bet.report.planform_report`);
  ``?handedness=left`` draws the left-handed boomerang, ``?density_kgpm3=700`` makes the mass the
  plate's (area × thickness × density, answered in ``mass_kg``) instead of ``mass_kg``.
* ``POST /api/outline``: an outline file (the raw bytes of an ``.svg``, ``.dxf`` or ``.csv``) in,
  the config tables of ``boomsim planform from-outline`` out, with the planform report. The file
  is untrusted: bounded in size (``Limits.max_outline_bytes``), an SVG with a DOCTYPE or ENTITY
  declaration is refused before any XML parser sees it, it is parsed from memory (nothing is
  written to disk) in a worker process the server kills past ``Limits.outline_timeout_s`` or
  ``Limits.outline_memory_bytes`` (:mod:`boomsim.web._worker`), and every failure is a 422
  that names the problem (a 504 past the time budget).
* ``POST /api/template?format=svg``: the same ``boomerang`` table (and ``handedness``,
  ``density_kgpm3``) in, the 1:1 cutting template of ``boomsim planform export`` out as a file
  (``svg``, ``dxf``, ``pdf`` or ``stl``), made in memory (nothing is written to disk) in one of
  the simulation slots, within the flight's wall-clock limit.
* ``POST /api/assess``: ``{"config": {...}, "n": N}`` in (``N`` at most ``Limits.max_assess_n``),
  the JSON of ``boomsim assess --json`` out.
"""

from __future__ import annotations

import math
import tomllib
from typing import Any

from fastapi import FastAPI, Request
from fastapi.responses import Response
from starlette.concurrency import run_in_threadpool

from boomsim._config_text import short_repr
from boomsim.web._errors import ApiError
from boomsim.web._limits import Limits, section_name_errors
from boomsim.web._requests import (
    catch_radius,
    only_keys,
    read_body,
    read_json_object,
    validated_config,
)

__all__ = ["DENSITY_RANGE_KGPM3", "OUTLINE_PARAMS", "add_design_routes", "preset_planform"]

#: Query parameters of ``POST /api/outline`` (the options of ``planform from-outline``).
OUTLINE_PARAMS = (
    "filename",
    "units",
    "scale",
    "thickness_m",
    "mass_kg",
    "pitch_deg",
    "handedness",
)
_NUMBER_PARAMS = ("scale", "thickness_m", "mass_kg", "pitch_deg")


def preset_planform(name: str) -> dict[str, Any] | None:
    """A preset's ``boomerang`` table as its TOML file has it (arms, mass, thickness)."""
    try:
        from boomsim.presets import preset_text

        return tomllib.loads(preset_text(name)).get("boomerang")
    except (ImportError, ValueError, KeyError, tomllib.TOMLDecodeError):
        return None


#: Densities a plate may have on ``POST /api/planform?density_kgpm3=`` [kg/m³] (as the outline
#: import's ``--density``).
DENSITY_RANGE_KGPM3 = (50.0, 3000.0)


def _report(boomerang: Any, handedness: str, density_kgpm3: float | None) -> dict[str, Any]:
    """The planform report; with a density the mass is the plate's, area × thickness × density."""
    from boomsim.models.bet.report import planform_report

    if not isinstance(boomerang, dict):
        raise ApiError.one(
            422,
            "boomerang",
            f"the boomerang table must be a JSON object, got {short_repr(boomerang)}",
        )
    if density_kgpm3 is not None:
        boomerang = {**boomerang, "mass_kg": 0.05}  # a stand-in: the area does not depend on it
    throw = {"handedness": handedness}
    config = validated_config({"boomerang": boomerang, "throw": throw}, None)
    named = section_name_errors(config)  # the drawing needs no section, a flight would refuse it
    if named:
        raise ApiError(422, [{"loc": loc, "msg": msg} for loc, msg in named])
    if config.boomerang.arms is None and config.boomerang.preset is None:
        raise ApiError.one(
            422,
            "boomerang.arms",
            "boomerang.arms: a planform needs arms (or a preset); radial blades have no drawing",
        )
    report = planform_report(config)
    if density_kgpm3 is None:
        return report
    mass_kg = report["area_m2"] * config.boomerang.thickness_m * density_kgpm3
    if not 1e-5 <= mass_kg <= 1.0:
        raise ApiError.one(
            422,
            "density_kgpm3",
            f"density_kgpm3 = {density_kgpm3:g}: gives a plate of {mass_kg:.3g} kg, outside "
            "boomerang.mass_kg's allowed range [1e-05, 1] kg",
        )
    config = validated_config(
        {"boomerang": {**boomerang, "mass_kg": mass_kg}, "throw": throw}, None
    )
    return {**planform_report(config), "density_kgpm3": density_kgpm3}


def _density(request: Request) -> float | None:
    text = request.query_params.get("density_kgpm3")
    if text is None:
        return None
    lo, hi = DENSITY_RANGE_KGPM3
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not lo <= value <= hi:
        raise ApiError.one(
            422,
            "density_kgpm3",
            f"density_kgpm3 = {short_repr(text)}: allowed range [{lo:g}, {hi:g}] kg/m³",
        )
    return value


def _handedness(request: Request) -> str:
    value = request.query_params.get("handedness", "right")
    if value not in ("right", "left"):
        raise ApiError.one(
            422, "handedness", f"handedness = {short_repr(value)}: allowed right or left"
        )
    return value


def _outline_options(request: Request) -> dict[str, Any]:
    """The query parameters of ``POST /api/outline``, checked (numbers finite)."""
    params = dict(request.query_params)
    unknown = sorted(set(params) - set(OUTLINE_PARAMS))
    if unknown:
        raise ApiError.one(
            422,
            unknown[0],
            f"{unknown[0]}: unknown parameter (allowed: {', '.join(OUTLINE_PARAMS)})",
        )
    options: dict[str, Any] = {}
    for key in _NUMBER_PARAMS:
        if key in params:
            try:
                value = float(params[key])
            except ValueError:
                value = math.nan
            if not math.isfinite(value):
                raise ApiError.one(422, key, f"{key} = {params[key]!r}: must be a finite number")
            options[key] = value
    filename = params.get("filename", "outline.svg")
    kind = filename.rsplit(".", 1)[-1].lower() if "." in filename else ""
    if kind not in ("svg", "dxf", "csv"):
        raise ApiError.one(
            422,
            "filename",
            f"filename = {short_repr(filename)}: outline files are .svg, .dxf or .csv",
        )
    options.update(kind=kind, units=params.get("units") or None)
    options["handedness"] = params.get("handedness", "right")
    return options


def _import_outline(
    data: bytes, options: dict[str, Any], max_table_bytes: int, limits: Limits
) -> dict[str, Any]:
    """Parse an outline and build its config tables and report, in a worker process."""
    from boomsim.web._outline_job import import_outline
    from boomsim.web._worker import WorkerFailed, run_in_worker

    budget_s, budget_bytes = limits.outline_timeout_s, limits.outline_memory_bytes
    try:
        kind, body = run_in_worker(
            import_outline,
            data,
            options,
            max_table_bytes,
            timeout_s=budget_s,
            memory_bytes=budget_bytes,
        )
    except WorkerFailed as exc:
        if exc.reason == "timeout":
            raise ApiError.one(
                504,
                "body",
                f"the outline import did not finish within {budget_s:g} s, this server's limit "
                "(Limits.outline_timeout_s); it was stopped. Simplify the drawing",
            ) from None
        raise ApiError.one(
            422,
            "body",
            f"the outline import {exc} and was stopped (this server allows it "
            f"{budget_bytes / 1e6:.0f} MB, Limits.outline_memory_bytes); simplify the drawing",
        ) from None
    if kind != "ok":
        raise ApiError(422, body)
    return body


#: Query parameters of ``POST /api/template``.
TEMPLATE_PARAMS = ("format", "handedness", "density_kgpm3")


def _template_format(request: Request) -> str:
    from boomsim.plotting.template import EXPORT_FORMATS

    unknown = sorted(set(request.query_params) - set(TEMPLATE_PARAMS))
    if unknown:
        allowed = ", ".join(TEMPLATE_PARAMS)
        raise ApiError.one(422, unknown[0], f"{unknown[0]}: unknown parameter (allowed: {allowed})")
    fmt = request.query_params.get("format", "svg")
    if fmt not in EXPORT_FORMATS:
        raise ApiError.one(
            422, "format", f"format = {short_repr(fmt)}: allowed {', '.join(EXPORT_FORMATS)}"
        )
    return fmt


def _template(table: Any, handedness: str, density: float | None, fmt: str) -> bytes:
    """The cutting template of a ``boomerang`` table as the contents of a ``fmt`` file."""
    from boomsim.models.bet.template import cutting_template
    from boomsim.plotting.template import template_bytes

    report = _report(table, handedness, density)
    thickness_m = validated_config({"boomerang": table}, None).boomerang.thickness_m
    return template_bytes(cutting_template(report, thickness_m), fmt)


def _assess(config: Any, n: int, max_flights: int, radius: float) -> dict[str, Any]:
    from boomsim.studies.assess import assess

    result = assess(config, n=n, max_flights=max_flights, catch_radius_m=radius)
    return {**result.to_dict(), "config": result.tuning.config.to_dict()}


def _assess_n(value: Any, limits: Limits) -> int:
    cap = limits.max_assess_n
    if value is None:
        return cap
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= cap:
        raise ApiError.one(
            422,
            "n",
            f"n = {short_repr(value)}: dispersed throws, an integer in [1, {cap}] on this server",
        )
    return value


def add_design_routes(app: FastAPI, runner: Any, limits: Limits) -> None:
    """Add ``/api/planform``, ``/api/template``, ``/api/outline`` and ``/api/assess`` to ``app``.

    Parameters
    ----------
    app : FastAPI
    runner : boomsim.web._runner.Runner
        The app's pool of simulation slots (outline import and assessment run there).
    limits : Limits
    """

    @app.post("/api/planform")
    async def planform(request: Request) -> dict[str, Any]:
        """The ``boomerang`` table in, ``planform show --json`` out (module docstring)."""
        handedness, density = _handedness(request), _density(request)
        unknown = sorted(set(request.query_params) - {"handedness", "density_kgpm3"})
        if unknown:
            raise ApiError.one(
                422,
                unknown[0],
                f"{unknown[0]}: unknown parameter (allowed: handedness, density_kgpm3)",
            )
        table = await read_json_object(request, limits)
        return await run_in_threadpool(_report, table, handedness, density)

    @app.post("/api/template")
    async def template(request: Request) -> Response:
        """The ``boomerang`` table in, its cutting template out (``?format=svg|dxf|pdf|stl``,
        ``&handedness=left`` for a left-hander's mirror image)."""
        from boomsim.plotting.template import MEDIA_TYPES

        fmt, handedness, density = (
            _template_format(request),
            _handedness(request),
            _density(request),
        )
        table = await read_json_object(request, limits)
        data = await runner.run(
            _template, table, handedness, density, fmt,
            timeout_s=limits.flight_timeout_s, what="template",
        )  # fmt: skip
        name = f"template-{handedness}.{fmt}"
        return Response(
            data,
            media_type=MEDIA_TYPES[fmt],
            headers={"Content-Disposition": f'attachment; filename="{name}"'},
        )

    @app.post("/api/outline")
    async def outline(request: Request) -> dict[str, Any]:
        """An outline file's bytes in (``?filename=x.svg&units=mm&...``), config tables out."""
        options = _outline_options(request)
        data = await read_body(request, limits, max_bytes=limits.max_outline_bytes)
        if not data.strip():
            raise ApiError.one(422, "body", "the outline file is empty")
        room = limits.max_body_bytes - 8 * 1024
        wait_s = limits.outline_timeout_s + 10.0  # the worker's own budget answers first
        return await runner.run(
            _import_outline, data, options, room, limits, timeout_s=wait_s, what="import"
        )

    @app.post("/api/assess")
    async def assess(request: Request) -> dict[str, Any]:
        """Will it come back? ``{"config": {...}, "n": N, "catch_radius_m": 2}`` in (each but the
        config optional), ``boomsim assess --json`` out."""
        data = await read_json_object(request, limits)
        only_keys(data, ("config", "n", "catch_radius_m"))
        config = validated_config(data.get("config", {}), limits)
        n = _assess_n(data.get("n"), limits)
        radius = catch_radius(data)
        from boomsim.studies.assess import MAX_FLIGHTS

        # the CLI's search (the same verdict), unless the server's limit is lower
        max_flights = min(MAX_FLIGHTS, limits.max_tune_flights)
        return await runner.run(
            _assess,
            config,
            n,
            max_flights,
            radius,
            timeout_s=limits.assess_timeout_s,
            what="assessment",
        )
