"""What a flight did, and how each symptom of ``boomsim advise`` ranks it (its words too).

Part of :mod:`boomsim.studies.advise`, kept apart so that each module stays short.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from boomsim.flight import Flight
from boomsim.models.common import END_WORDS
from boomsim.studies.assess import CATCH_RADIUS_M

__all__ = [
    "RESOLUTION",
    "SYMPTOMS",
    "Outcome",
    "as_thrown",
    "model_check",
    "outcome",
    "symptom_check",
]

#: Changes smaller than this count as no real change [m, or s for times].
RESOLUTION = 0.05


@dataclass(frozen=True)
class Outcome:
    """What one flight did, in the numbers the advice ranks by (throw frame, metres, seconds).

    Attributes
    ----------
    returned : bool
        It came back (closest approach after a 180° turn) before hitting the ground.
    caught : bool
        It came back to within ``catch_radius_m`` of the thrower.
    miss_m : float
        Distance from the thrower where it came back or ended [m].
    end_x_m, end_y_m, end_z_m : float
        That point: along the throw (> 0: in front of the thrower, short), to the thrower's left
        (> 0: left, facing the throw), and its height (0 on the ground) [m].
    max_height_m : float
        Highest point above the ground [m].
    loop_m : float
        Farthest distance from the thrower [m].
    time_s : float
        Time until it came back or ended [s].
    end_reason : str
        ``returned``, ``ground``, ``time_limit``, … (``boomsim fly``'s).
    catch_radius_m : float
        The catch radius of ``caught`` [m] (:data:`~boomsim.studies.assess.CATCH_RADIUS_M`
        unless ``advise(..., catch_radius_m=)`` says otherwise).
    """

    returned: bool
    caught: bool
    miss_m: float
    end_x_m: float
    end_y_m: float
    end_z_m: float
    max_height_m: float
    loop_m: float
    time_s: float
    end_reason: str
    catch_radius_m: float = CATCH_RADIUS_M

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in self.__dict__.items():
            out[key] = None if isinstance(value, float) and not math.isfinite(value) else value
        return out


def outcome(flight: Flight, catch_radius_m: float = CATCH_RADIUS_M) -> Outcome:
    """The :class:`Outcome` of a flight (its summary's return point, or where it ended), caught
    within ``catch_radius_m`` [m]."""
    s = flight.summary()
    i = flight.returned_index if flight.returned_index is not None else flight.t.size - 1
    x, y, z = (float(flight.series[k][i]) for k in ("x_m", "y_m", "z_m"))
    miss = float(s["miss_distance_m"])
    return Outcome(
        returned=bool(s["returned"]),
        caught=bool(s["returned"]) and miss <= catch_radius_m,
        miss_m=miss,
        end_x_m=x,
        end_y_m=y,
        end_z_m=max(z, 0.0),
        max_height_m=max(float(s["max_height_m"]), 0.0),
        loop_m=float(s["max_range_m"]),
        time_s=float(s["flight_time_s"]),
        end_reason=str(s["end_reason"]),
        catch_radius_m=float(catch_radius_m),
    )


def _along(x: float) -> str:
    if abs(x) < RESOLUTION:
        return "level with you"
    return f"{x:.1f} m short" if x > 0 else f"{-x:.1f} m long"


def _across(y: float) -> str:
    if abs(y) < RESOLUTION:
        return "on the line of the throw"
    return f"{abs(y):.1f} m to your {'left' if y > 0 else 'right'}"


def _verb(o: Outcome) -> str:
    if o.returned:
        return "comes back"
    if o.end_reason == "time_limit":
        return "is still flying at the time limit"
    if o.end_reason == "ground":
        return "lands"
    return f"ends ({END_WORDS.get(o.end_reason, o.end_reason)})"


def as_thrown(o: Outcome) -> str:
    """The base flight in one sentence (where it comes back or lands, when, how high, how far)."""
    where = f"{_along(o.end_x_m)}, {_across(o.end_y_m)}"
    return (
        f"As thrown: it {_verb(o)} {o.miss_m:.1f} m from you ({where}) after {o.time_s:.1f} s; "
        f"top {o.max_height_m:.1f} m, farthest point {o.loop_m:.1f} m out."
    )


def _miss_words(a: Outcome, b: Outcome) -> str:
    d = a.miss_m - b.miss_m
    at = " at the time limit" if b.end_reason == "time_limit" else ""
    verb = "is" if at else _verb(b)
    if abs(d) < RESOLUTION:
        return f"no real change (it {verb} {b.miss_m:.1f} m from you{at})"
    radius = b.catch_radius_m
    caught = f", inside the {radius:g} m catch radius" if b.caught and not a.caught else ""
    way = "closer" if d > 0 else "farther"
    return f"it {verb} {abs(d):.1f} m {way}{at} ({b.miss_m:.1f} m from you{caught})"


def _along_words(a: Outcome, b: Outcome) -> str:
    # the distance to you along the line of the throw, whichever side of you it ends on (a new
    # user read "farther along the throw" as "farther out", of a landing behind the thrower)
    d = abs(a.end_x_m) - abs(b.end_x_m)
    if abs(d) < RESOLUTION:
        return f"no real change (it {_verb(b)} {_along(b.end_x_m)})"
    way = "nearer to" if d > 0 else "farther from"
    return (
        f"it {_verb(b)} {abs(d):.1f} m {way} you along the line of the throw ({_along(b.end_x_m)})"
    )


def _across_words(a: Outcome, b: Outcome) -> str:
    d = abs(a.end_y_m) - abs(b.end_y_m)
    if abs(d) < RESOLUTION:
        return f"no real change (it {_verb(b)} {_across(b.end_y_m)})"
    side = "nearer to" if d > 0 else "farther from"
    return f"it {_verb(b)} {abs(d):.1f} m {side} the line of the throw ({_across(b.end_y_m)})"


def _height_words(a: Outcome, b: Outcome) -> str:
    d = b.max_height_m - a.max_height_m
    if abs(d) < RESOLUTION:
        return f"no real change (top {b.max_height_m:.1f} m)"
    return f"it climbs {abs(d):.1f} m {'higher' if d > 0 else 'less'} (top {b.max_height_m:.1f} m)"


def _ground_words(a: Outcome, b: Outcome) -> str:
    if b.returned:
        instead = " instead of hitting the ground" if not a.returned else ""
        return f"it comes back {b.end_z_m:.1f} m above the ground{instead}"
    if b.end_reason == "ground":
        how = "it still hits the ground"
    else:
        how = f"it still ends first ({END_WORDS.get(b.end_reason, b.end_reason)})"
    d = b.time_s - a.time_s
    if abs(d) < RESOLUTION:
        return f"{how}, no real change in when"
    return f"{how}, {abs(d):.1f} s {'later' if d > 0 else 'sooner'}"


def _loop_words(a: Outcome, b: Outcome) -> str:
    d = a.loop_m - b.loop_m
    if abs(d) < RESOLUTION:
        return f"no real change (farthest point {b.loop_m:.1f} m out)"
    size = "smaller" if d > 0 else "larger"
    return f"its loop is {abs(d):.1f} m {size} (farthest point {b.loop_m:.1f} m out)"


def _time_words(a: Outcome, b: Outcome) -> str:
    d = b.time_s - a.time_s
    if abs(d) < RESOLUTION:
        return f"no real change ({b.time_s:.1f} s)"
    return f"it stays up {abs(d):.1f} s {'longer' if d > 0 else 'shorter'} ({b.time_s:.1f} s)"


@dataclass(frozen=True)
class Goal:
    """How a symptom ranks: ``score(o)`` (larger is better) and the words of a change.

    A ``dispersed`` goal ranks by the catch rate of a thrower's scattered throws
    (:mod:`boomsim.studies._advise_scatter`) instead: its ``score`` and ``words`` are those of
    :class:`~boomsim.studies._advise_scatter.Scatter`, and the nominal flight's are not used.
    """

    what: str
    score: Callable[[Outcome], tuple[float, ...]]
    words: Callable[[Outcome, Outcome], str]
    unit: str = "m"
    dispersed: bool = False


#: The symptoms ``advise`` ranks by; ``None`` (no symptom) ranks by how close it comes back.
SYMPTOMS: dict[str | None, Goal] = {
    None: Goal("how close it comes back", lambda o: (-o.miss_m,), _miss_words),
    "no-return": Goal("how close it comes back", lambda o: (-o.miss_m,), _miss_words),
    "lands-short": Goal(
        "how near it lands along the throw", lambda o: (-abs(o.end_x_m),), _along_words
    ),
    "lands-long": Goal(
        "how near it lands along the throw", lambda o: (-abs(o.end_x_m),), _along_words
    ),
    "lands-left": Goal(
        "how near it lands to the line of the throw", lambda o: (-abs(o.end_y_m),), _across_words
    ),
    "lands-right": Goal(
        "how near it lands to the line of the throw", lambda o: (-abs(o.end_y_m),), _across_words
    ),
    "too-high": Goal(
        "how high it climbs (lower is better)", lambda o: (-o.max_height_m,), _height_words
    ),
    "too-low": Goal(
        "how high it climbs (higher is better)", lambda o: (o.max_height_m,), _height_words
    ),
    "hits-ground": Goal(
        "whether it stays up until it comes back, then its height there",
        # a flight that ends before it comes back ranks by its time aloft, wherever it ended
        # (one that turned upside down ends in the air, not at a height it came back at)
        lambda o: (float(o.returned), o.end_z_m if o.returned else 0.0, o.time_s),
        _ground_words,
    ),
    "too-big-loop": Goal(
        "the size of its loop (smaller is better)", lambda o: (-o.loop_m,), _loop_words
    ),
    "short-flight": Goal(
        "its time aloft (longer is better)", lambda o: (o.time_s,), _time_words, "s"
    ),
    "low-catch-rate": Goal(
        "the catch rate of a thrower's scattered throws (then their median miss)",
        lambda o: (-o.miss_m,),
        _miss_words,
        "throws",
        dispersed=True,
    ),
}


def symptom_check(symptom: str | None, base: Outcome) -> str:
    """A note when the base flight does not show the symptom named (the ranking stands)."""
    if symptom is not None and symptom.startswith("lands-") and base.caught:
        # caught 0.1 m away it lands neither short nor long (a new user's trial: no note)
        return (
            f"The base throw comes back {base.miss_m:.1f} m from you, inside the "
            f"{base.catch_radius_m:g} m catch radius: caught, not {symptom[6:]}."
        )
    if symptom == "lands-short" and base.end_x_m < 0:
        return f"The base throw lands {_along(base.end_x_m)}, not short."
    if symptom == "lands-long" and base.end_x_m > 0:
        return f"The base throw lands {_along(base.end_x_m)}, not long."
    if symptom == "lands-left" and base.end_y_m < 0:
        return f"The base throw lands {_across(base.end_y_m)}, not left."
    if symptom == "lands-right" and base.end_y_m > 0:
        return f"The base throw lands {_across(base.end_y_m)}, not right."
    if symptom == "hits-ground" and base.returned:
        return "The base throw comes back without hitting the ground."
    return ""


#: The symptoms of height, which the paper model (it flies level) cannot answer.
LEVEL_BLIND = ("too-high", "too-low", "hits-ground")


def model_check(symptom: str | None, model: str, planform: bool = False) -> str:
    """A note when the paper model is asked about height (it flies level), and when it flies a
    planform (it ignores coning and twist, so they are not tried)."""
    notes = []
    if model == "paper" and symptom in LEVEL_BLIND:
        notes.append(
            "The paper model flies level (its height never changes), so it cannot answer "
            f"{symptom}: use the 6-DOF model (model bet)."
        )
    if model == "paper" and planform:
        notes.append(
            "The paper model ignores coning, twist and elevation, so they were not tried "
            "(the 6-DOF model, model bet, flies them)."
        )
    return " ".join(notes)
