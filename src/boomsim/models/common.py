"""What both flight models share: end reasons and messages, handedness, throw frame, angle wrap,
and the assembly of a :class:`~boomsim.flight.Flight`.

Conventions (frames, the mirror image of a left-handed throw) are in ``docs/conventions.md``.
:func:`wrap_angle` and :func:`throw_frame` are ``register_jitable``: the same definition runs as
NumPy from Python (arrays) and compiled inside the paper model's batch kernel (scalars).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numba.extending import register_jitable

from boomsim.config import Config, Throw
from boomsim.flight import Flight
from boomsim.numerics.dopri5 import STATUS_EVENT, STATUS_MAX_STEPS, STATUS_T_END

__all__ = [
    "CATCH_RADIUS_M",
    "END_WORDS",
    "GAVE_UP",
    "MESSAGES",
    "REACH_M",
    "end_reason",
    "flight_of",
    "handedness_sign",
    "right_handed_heading",
    "throw_frame",
    "wrap_angle",
]

#: Messages of the end reasons both models share (each model adds those of its own events; a
#: return's says how near it came, :func:`returned_message`).
MESSAGES: dict[str, str] = {
    "time_limit": "The time limit (solver.max_time_s) was reached before the boomerang came back.",
    "max_steps": "The integrator hit solver.max_steps.",
    "solver_failure": "The integrator failed (non-finite state or step-size underflow).",
}

#: Every end but a return in a few words, for titles and sentences (``boomsim fly``'s title,
#: ``advise``'s effects): never the reason's code.
END_WORDS: dict[str, str] = {
    "time_limit": "still flying at the time limit (solver.max_time_s)",
    "max_steps": "stopped at solver.max_steps",
    "solver_failure": "the integrator failed",
    "ground": "hit the ground before it came back",
    "speed_too_low": "too slow before it came back",
    "spin_stopped": "its spin stopped",
    "upside_down": "the disc turned upside down",
    "disc_flat": "the disc laid over flat",
}


#: A throw is caught when it comes back within this distance of the thrower [m]: a return's
#: message says so, and ``assess`` counts catches by it (``boomsim.studies.assess`` takes it
#: from here: the models do not import the studies).
CATCH_RADIUS_M = 2.0


def said_miss(miss_m: float) -> str:
    """A miss distance as the messages say it [m]: to the centimetre under 10 m (2.03 m beyond a
    2 m catch radius had read "2.0 m"), else to the decimetre."""
    return f"{miss_m:.2f} m" if miss_m < 10.0 else f"{miss_m:.1f} m"


def came_back_to(miss_m: float) -> str:
    """ "to 0.26 m", or "within 0.01 m" for a catch under 5 mm (it had read "to 0.00 m")."""
    return f"to {miss_m:.2f} m" if miss_m >= 0.005 else "within 0.01 m"


def at_thrower(miss_m: float) -> bool:
    """Whether a return's closest approach ``miss_m`` [m] is within :data:`CATCH_RADIUS_M` of the
    thrower: a catch, said "came back"; beyond it, "turned back"."""
    return miss_m <= CATCH_RADIUS_M


#: Above this height a return at the thrower passes out of a standing thrower's reach [m] (an
#: adult reaches about 2.2–2.4 m with raised arms): the return is horizontal (the closest
#: approach after the turn, at whatever height), and its message says the height above this.
REACH_M = 2.5


def above_reach(height_m: float | None) -> str:
    """ ", 4.7 m up" for a return above :data:`REACH_M`, else ""."""
    if height_m is None or not height_m > REACH_M:
        return ""
    return f", {height_m:.1f} m up"


def returned_message(miss_m: float, height_m: float | None = None) -> str:
    """The message of a flight that came back: its closest approach after the 180° turn, and
    whether that is at the thrower (a return 51 m off had been "came back"); a return at the
    thrower above :data:`REACH_M` says its height (the flight ends at that pass)."""
    if at_thrower(miss_m):
        high = ""
        if above_reach(height_m):
            high = (
                f" It passes {height_m:.1f} m up, above a thrower's reach; the flight ends at "
                "that pass and does not follow it down."
            )
        return (
            f"The boomerang came back {came_back_to(miss_m)} of the thrower: its closest "
            f"approach after a 180° turn.{high}"
        )
    return (
        f"The boomerang turned back, but its closest approach after the 180° turn was "
        f"{said_miss(miss_m)} from the thrower, beyond the {CATCH_RADIUS_M:g} m catch radius."
    )


#: End reasons where the integrator gave up: the flight's last point is where the solver stopped,
#: not where the boomerang went, so it is no landing point and no miss distance.
GAVE_UP: tuple[str, ...] = ("max_steps", "solver_failure")


def end_reason(returned: bool, status: int, event_reason: Mapping[int, str], event: int) -> str:
    """The ``end_reason`` of a flight from the integrator's status and terminal event.

    Parameters
    ----------
    returned : bool
        The flight came back (its last sample is the closest approach).
    status : int
        ``STATUS_*`` of :mod:`boomsim.numerics.dopri5`.
    event_reason : mapping of int to str
        The model's end reason of each terminal event index.
    event : int
        Index of the event that ended the flight (read only when ``status == STATUS_EVENT``).
    """
    if returned:
        return "returned"
    if status == STATUS_EVENT:
        return event_reason[int(event)]
    if status == STATUS_T_END:
        return "time_limit"
    if status == STATUS_MAX_STEPS:
        return "max_steps"
    return "solver_failure"


def handedness_sign(throw: Throw) -> float:
    """+1 for a right-handed throw, −1 for a left-handed one (the mirror image ``y → −y``)."""
    return 1.0 if throw.handedness == "right" else -1.0


def right_handed_heading(throw: Throw) -> float:
    """Initial heading [rad] of the right-handed twin both models fly (``−heading`` if left)."""
    return throw.heading_rad if throw.handedness == "right" else -throw.heading_rad


@register_jitable
def wrap_angle(angle):
    """``angle`` [rad] wrapped into [−π, π)."""
    return (angle + np.pi) % (2 * np.pi) - np.pi


@register_jitable
def throw_frame(x_e, y_e, cos_heading, sin_heading, sign):
    """Earth-frame ``(x_e, y_e)`` [m] of the right-handed twin -> the throw frame of the throw.

    The throw frame has x along the initial heading and y to the thrower's left; ``sign`` (−1 for
    a left hand) mirrors it, so a left-handed flight is the mirror image of its twin.
    """
    return (
        cos_heading * x_e + sin_heading * y_e,
        sign * (-sin_heading * x_e + cos_heading * y_e),
    )


class IgnoredInputWarning(UserWarning):
    """A config value the flight's model has no use for was set."""


def changed(node: Any, name: str) -> bool:
    """Whether a config node's field ``name`` differs from its schema's default (a value the
    user set: the warnings of an unused input say only those)."""
    return getattr(node, name) != type(node).model_fields[name].default


class PlanformWarning(UserWarning):
    """The arms lie in a way no boomerang is cut (apart, or on top of each other); flown as
    given."""


def unflown_section(config: Config) -> str | None:
    """The warning for a ``section.name`` or ``section.source`` that ``section.mode =
    "constants"`` leaves unflown (both models fly the linear constants then), else None."""
    sec = config.section
    if sec.mode != "constants":
        return None
    keys = [f"section.{k} = {getattr(sec, k)!r}" for k in ("name", "source") if getattr(sec, k)]
    if not keys:
        return None
    # the paper model flies the constants in every mode: only the 6-DOF model flies a name
    fix = "section.mode = 'auto'" if config.model.name == "bet" else (
        "model.name = 'bet' and section.mode = 'auto' (the paper model flies the constants in "
        "every mode)"
    )  # fmt: skip
    return (
        f"{' and '.join(keys)} {'is' if len(keys) == 1 else 'are'} not flown with section.mode "
        f"= 'constants', which flies the linear constants (section.cl0_plus, ...): set {fix} "
        "to fly the named section"
    )


def flight_of(
    config: Config,
    *,
    t: np.ndarray,
    series: dict[str, np.ndarray],
    state: np.ndarray,
    reason: str,
    messages: Mapping[str, str],
    cl0_plus_used: float,
    nfev: int,
    state_columns: Sequence[str],
    warnings: Sequence[str] = (),
) -> Flight:
    """The :class:`Flight` of a finished integration (events: the release and the end)."""
    returned = reason == "returned"
    if returned:  # how near it came: the last sample is the closest approach
        miss = float(np.hypot(series["x_m"][-1], series["y_m"][-1]))
        message = returned_message(miss, float(series["z_m"][-1]))
    else:
        message = messages[reason]
    return Flight(
        series=series,
        state=state,
        status=reason,
        message=message,
        events=(("release", 0.0), (reason, float(t[-1]))),
        config=config,
        cl0_plus_used=cl0_plus_used,
        returned_index=(t.size - 1) if returned else None,
        nfev=int(nfev),
        warnings=tuple(warnings),
        extra={"state_columns": list(state_columns)},
    )
