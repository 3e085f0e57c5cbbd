"""What one request may ask of the server: caps on a flight, and on the server's work.

A config over a cap is *rejected* with a 422 naming the field, never silently changed, so that the
flight a script gets is the flight it asked for.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from boomsim._config_text import short_repr
from boomsim.config import Config

__all__ = ["Limits", "limit_errors", "section_names", "server_caps"]

_NACA4 = re.compile(r"^naca\d{4}$", re.IGNORECASE)


@dataclass(frozen=True)
class Limits:
    """The bounds of one server.

    Attributes
    ----------
    max_concurrent : int
        Simulations (flights or tunes) running at once; one more gets HTTP 429.
    flight_timeout_s : float
        Wall-clock limit of one flight [s]; past it the request gets HTTP 504.
    tune_timeout_s : float
        Wall-clock limit of one tune [s].
    max_tune_flights : int
        The tuner's budget of flights (its ``max_flights``).
    max_flight_time_s : float
        Cap on ``solver.max_time_s``, the simulated duration of a flight [s].
    max_elements_per_blade : int
        Cap on ``model.elements_per_blade`` (the 6-DOF model's cost grows with it).
    max_steps : int
        Cap on ``solver.max_steps``.
    max_samples : int
        Cap on the output samples of one flight, ``solver.max_time_s / solver.output_step_s``.
    max_body_bytes : int
        Largest request body [bytes]; a larger one gets HTTP 413.
    section_sources : tuple of str
        Polar sources a request may name in ``section.source``. Sources that read files or run
        external programs (``FILE.csv``, ``xfoil``) are left out: a web request must not make the
        server read its disk or start processes.
    max_outline_bytes : int
        Largest outline file sent to ``POST /api/outline`` [bytes].
    outline_timeout_s : float
        Wall-clock budget of one outline import [s]; it runs in a worker process that is
        killed past it (HTTP 504).
    outline_memory_bytes : int
        Memory budget of one outline import [bytes]: how much the worker's address space may
        grow (``RLIMIT_AS``); past it the import is stopped (HTTP 422).
    max_assess_n : int
        Cap on the dispersed throws of one ``POST /api/assess`` (its ``n``).
    assess_timeout_s : float
        Wall-clock limit of one assessment (the launch search and the ``n`` throws) [s].
    """

    max_concurrent: int = 2
    flight_timeout_s: float = 30.0
    tune_timeout_s: float = 120.0
    max_tune_flights: int = 1000
    max_flight_time_s: float = 60.0
    max_elements_per_blade: int = 40
    max_steps: int = 1_000_000
    max_samples: int = 20_000
    max_body_bytes: int = 64 * 1024
    section_sources: tuple[str, ...] = ("thin",)
    max_outline_bytes: int = 1_000_000
    outline_timeout_s: float = 30.0
    outline_memory_bytes: int = 1_000_000_000
    max_assess_n: int = 50
    assess_timeout_s: float = 300.0

    def __post_init__(self) -> None:
        counts = ("max_concurrent", "max_elements_per_blade", "max_steps", "max_samples")
        sizes = ("max_outline_bytes", "outline_memory_bytes")
        for name in (*counts, "max_tune_flights", *sizes, "max_assess_n"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"Limits.{name} must be >= 1, got {getattr(self, name)!r}")
        times = ("flight_timeout_s", "tune_timeout_s", "max_flight_time_s", "assess_timeout_s")
        for name in (*times, "outline_timeout_s"):
            if not float(getattr(self, name)) > 0:
                raise ValueError(f"Limits.{name} must be > 0, got {getattr(self, name)!r}")


def section_names() -> tuple[str, ...]:
    """The sections this server flies by name (``/api/presets`` lists them): the shape presets
    and the published polar presets (shipped tables, no file read); also any ``nacaMPTT``."""
    try:
        from boomsim.airfoil.lookup import PRESETS
        from boomsim.airfoil.published import POLAR_PRESETS
    except ImportError:  # pragma: no cover - the airfoil package is part of boomsim
        return ()
    return (*PRESETS, *POLAR_PRESETS)  # the polar presets are shipped tables, no file read


def server_caps(limits: Limits) -> dict[str, str]:
    """The config keys this server caps below the schema's range, each with its cap in words."""
    return {
        "solver.max_time_s": f"{limits.max_flight_time_s:g} s",
        "model.elements_per_blade": f"{limits.max_elements_per_blade}",
        "solver.max_steps": f"{limits.max_steps}",
    }


def limit_errors(config: Config, limits: Limits) -> list[tuple[str, str]]:
    """The ``(dotted key, message)`` of every field of a validated config over a server cap."""
    errors: list[tuple[str, str]] = []
    solver, model, section = config.solver, config.model, config.section
    if solver.max_time_s > limits.max_flight_time_s:
        errors.append(
            (
                "solver.max_time_s",
                f"solver.max_time_s = {solver.max_time_s:g}: over this server's cap on the flight "
                f"duration (at most {limits.max_flight_time_s:g} s)",
            )
        )
    if model.elements_per_blade > limits.max_elements_per_blade:
        errors.append(
            (
                "model.elements_per_blade",
                f"model.elements_per_blade = {model.elements_per_blade}: over this server's cap "
                f"(at most {limits.max_elements_per_blade})",
            )
        )
    if solver.max_steps > limits.max_steps:
        errors.append(
            (
                "solver.max_steps",
                f"solver.max_steps = {solver.max_steps}: over this server's cap "
                f"(at most {limits.max_steps})",
            )
        )
    samples = solver.max_time_s / solver.output_step_s
    if samples > limits.max_samples:
        errors.append(
            (
                "solver.output_step_s",
                f"solver.output_step_s = {solver.output_step_s:g}: {samples:.0f} output samples "
                f"over solver.max_time_s = {solver.max_time_s:g} s, over this server's cap of "
                f"{limits.max_samples} (use a step of at least "
                f"{solver.max_time_s / limits.max_samples:.3g} s)",
            )
        )
    if section.source is not None and section.source not in limits.section_sources:
        allowed = ", ".join(limits.section_sources) or "none"
        errors.append(
            (
                "section.source",
                f"section.source = {section.source!r}: not allowed on this server "
                f"(allowed: {allowed})",
            )
        )
    return errors + section_name_errors(config)


def section_name_errors(config: Config) -> list[tuple[str, str]]:
    """The ``(dotted key, message)`` of ``section.name`` and each arm's ``section`` that is not a
    named section (a file path: this server reads no files)."""
    errors: list[tuple[str, str]] = []
    named = [("section.name", config.section.name)]
    arms = config.boomerang.arms or ()
    named += [(f"boomerang.arms[{i}].section", arm.section) for i, arm in enumerate(arms)]
    names = section_names()
    for key, name in named:
        if name is not None and name not in names and not _NACA4.match(name):
            allowed = ", ".join((*names, "nacaMPTT"))
            errors.append(
                (
                    key,
                    f"{key} = {short_repr(name)}: not a section this server knows (it reads no "
                    f"airfoil file; allowed: {allowed})",
                )
            )
    return errors
