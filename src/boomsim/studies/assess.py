"""Will it come back? A design judged inside a human thrower's envelope, with a thrower's scatter.

1. **Find a throw.** :func:`boomsim.studies.tune` searches the thrower's envelope
   (:data:`ENVELOPE`: speed 15–30 m/s, spin 5–15 rev/s, launch angle (layover) 55–85°, elevation
   0–20°, disc incidence 0–10°; the paper model has no elevation or incidence and searches the
   first three) for the throw that comes back closest to the thrower after a full flight. The
   search covers the whole envelope and never starts from the config's throw, so one design gets
   one verdict: :data:`GLOBAL_POINTS` throws of a Sobol sequence spread over the envelope, then
   local searches from the best three (``tune.GLOBAL_STARTS``), each until its best improves
   by less than 1 % over its last :data:`STALL_FLIGHTS` flights or it trails another search
   (``tune.TRAIL_AFTER``; ``tuning.nfev`` flights in all, at most ``max_flights``, said in the
   message).
2. **Throw it N times** (default 200) with a thrower's dispersion (:data:`DISPERSION`, 1σ:
   speed and spin 5 % of the throw's, launch angle, elevation and incidence 2°, all normal and
   independent; seed 0), as a Monte Carlo study on every core.
3. **Report** the throw in throwers' words, whether it returns (the found throw comes back to
   within the catch radius, :data:`CATCH_RADIUS_M` = 2 m unless ``catch_radius_m`` says
   otherwise: a competition field's centre circle, docs/validation.md, "How near counts as
   caught"), the catch rate (share of the N throws that come back within that radius), the share
   that turn back at all wherever they end, the 50th/95th percentile of the miss distance over
   the N throws (where a throw that does not come back ends), and the found throw's range,
   height and time.
   A throw the integrator gave up on (:data:`~boomsim.models.common.GAVE_UP`: a solver failure,
   the step budget) has no miss distance: it is counted in ``n_failed``, never caught, and left
   out of the percentiles; when the found throw itself is one, the answer says the solver failed.

A design that cannot return inside the envelope gets its nearest miss — the throw that came back
the largest share of the way it went out (``tune(..., unreturned="turned_back")``), where it
ended — and the bounds that throw pressed against (within 2 % of the range of a bound): the
envelope is never widened.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from boomsim._config_text import short_repr
from boomsim._format import layover_deg, number
from boomsim.config import Config
from boomsim.models.common import CATCH_RADIUS_M, GAVE_UP, came_back_to, said_miss
from boomsim.studies._study import gave_up
from boomsim.studies.distributions import Normal
from boomsim.studies.montecarlo import MonteCarloResult, montecarlo
from boomsim.studies.tune import TuneResult, tune

__all__ = [
    "CATCH_RADIUS_BOUNDS",
    "CATCH_RADIUS_M",
    "DISPERSION",
    "ENVELOPE",
    "AssessResult",
    "Catches",
    "assess",
    "beyond_thrower",
    "catches",
    "dispersion",
]

#: A human thrower's launch envelope [unit of each key].
ENVELOPE: dict[str, tuple[float, float]] = {
    "throw.speed_mps": (15.0, 30.0),
    "throw.spin_hz": (5.0, 15.0),
    "throw.launch_angle_deg": (55.0, 85.0),
    "throw.elevation_deg": (0.0, 20.0),
    "throw.disc_aoa_deg": (0.0, 10.0),
}
#: The thrower's scatter, 1σ: ("relative", fraction of the value) or ("absolute", key's unit).
DISPERSION: dict[str, tuple[str, float]] = {
    "throw.speed_mps": ("relative", 0.05),
    "throw.spin_hz": ("relative", 0.05),
    "throw.launch_angle_deg": ("absolute", 2.0),
    "throw.elevation_deg": ("absolute", 2.0),
    "throw.disc_aoa_deg": ("absolute", 2.0),
}
#: Throws of the global stage of the search, per number of searched keys: 2^8 for the 6-DOF
#: model's five, 2^6 for the paper model's three (a Sobol sequence is balanced at powers of 2).
#: 2^7 missed the example two-blader's narrow return basin (its local searches ended 12 m off);
#: 2^8 found it after 306 flights (measured before finite span and the inflow gradient became the
#: 6-DOF defaults; the example has no return inside the envelope since: docs/planform.md).
GLOBAL_POINTS = {5: 256, 3: 64}
#: Flights the search may fly by default (the CLI's and the page's).
MAX_FLIGHTS = 1000
#: A local search of the envelope search ends once its best improved by less than 1 % over its
#: last this many flights (``tune(..., stall_flights=...)``; chosen by measurement:
#: docs/planform.md, "How long the search searches").
STALL_FLIGHTS = 30
#: Bounds of a catch radius a caller may ask for [m] (``assess(..., catch_radius_m=)``): from a
#: hand's reach to the 20 m circle a competition throw must reach.
CATCH_RADIUS_BOUNDS = (0.5, 20.0)
_PAPER_KEYS = ("throw.speed_mps", "throw.spin_hz", "throw.launch_angle_deg")


#: How a thrower reads each envelope key: its name, unit, and the value as said (the launch
#: angle as the layover from vertical, 90° − θ).
_SAID = {
    "throw.speed_mps": ("speed", " m/s", lambda v: v),
    "throw.spin_hz": ("spin", " rev/s", lambda v: v),
    "throw.launch_angle_deg": ("layover", "° from vertical", lambda v: 90.0 - v),
    "throw.elevation_deg": ("elevation", "°", lambda v: v),
    "throw.disc_aoa_deg": ("disc incidence", "°", lambda v: v),
}


def beyond_thrower(key: str, value: float, digits: int = 1) -> str:
    """``""`` when ``value`` of the throw key lies inside :data:`ENVELOPE` (as rounded to
    ``digits``, the way it is shown), else a thrower's range as a thrower says it: ``"15–30
    m/s"`` (a launch angle as its layover, ``"5–35° from vertical"``)."""
    low, high = ENVELOPE[key]
    if low <= round(value, digits) <= high:
        return ""
    _, unit, said = _SAID[key]
    a, b = sorted((said(low), said(high)))
    return f"{a:g}–{b:g}{unit}"


@dataclass(frozen=True)
class AssessResult:
    """The outcome of :func:`assess`; :meth:`to_dict` has the JSON keys of ``boomsim assess``.

    Attributes
    ----------
    throw : dict of str to float
        The throw found, dotted config keys → values (each key's unit).
    returned : bool
        The throw found comes back to within ``catch_radius_m`` of the thrower.
    catch_rate : float
        Share of the dispersed throws that come back within ``catch_radius_m``.
    miss_p50_m, miss_p95_m : float
        Percentiles of the miss distance over the dispersed throws [m].
    max_range_m, max_height_m, flight_time_s : float
        The found throw's farthest distance [m], greatest height above the ground [m], time [s].
    pressed : list of str
        The envelope bounds the found throw lies on ("throw.speed_mps at its upper bound 30").
    n_failed : int
        Dispersed throws that failed (an error, or the integrator gave up): no miss distance.
    catch_radius_m : float
        The catch radius of ``returned`` and ``catch_rate`` [m] (default
        :data:`CATCH_RADIUS_M`).
    turned_back_rate : float
        Share of the dispersed throws that turn back at all (their heading turns through 180°
        and their distance passes its minimum before the ground), wherever they end.
    message : str
        The answer in throwers' words.
    tuning : TuneResult
    dispersion : MonteCarloResult
    """

    throw: dict[str, float]
    returned: bool
    catch_rate: float
    miss_p50_m: float
    miss_p95_m: float
    max_range_m: float
    max_height_m: float
    flight_time_s: float
    pressed: list[str]
    message: str
    tuning: TuneResult
    dispersion: MonteCarloResult
    n_failed: int = 0
    catch_radius_m: float = CATCH_RADIUS_M
    turned_back_rate: float = math.nan

    def _repr_html_(self) -> str:
        """Jupyter's view: the throw found and the verdict, a compact table (escaped)."""
        from boomsim.studies._views import assess_view

        return assess_view(self)

    def report(self, path: str | Path) -> Path:
        """Write a self-contained HTML report of the assessment (``docs/reports.md``).

        Parameters
        ----------
        path : str or Path
            The ``.html`` file; its folder must exist. Written whole or not at all.
        """
        from boomsim.studies.reports import assess_report

        return assess_report(self).write(path)

    @property
    def miss_distance_m(self) -> float:
        """The throw found's miss distance [m]: where it came back, or ended (its flight's)."""
        value = self.tuning.flight.summary()["miss_distance_m"]
        return math.nan if value is None else float(value)

    @property
    def config(self) -> Config:
        """The design with the throw found (``tuning.config``; ``boomsim assess --out`` writes
        it): give it to ``optimize``, ``simulate`` or ``compare``."""
        return self.tuning.config

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: the keys of the issue plus ``miss_distance_m`` (the throw found's),
        ``model``, ``n``, ``n_failed``,
        ``catch_radius_m``, ``turned_back_rate``, ``pressed``, ``message``."""

        def num(v: float) -> float | None:
            return float(v) if math.isfinite(v) else None

        return {
            "throw": dict(self.throw),
            "returned": self.returned,
            "miss_distance_m": num(self.miss_distance_m),
            "catch_rate": self.catch_rate,
            "miss_p50_m": num(self.miss_p50_m),
            "miss_p95_m": num(self.miss_p95_m),
            "max_range_m": num(self.max_range_m),
            "max_height_m": num(self.max_height_m),
            "flight_time_s": num(self.flight_time_s),
            "model": self.tuning.config.model.name,
            "n": self.dispersion.n,
            "n_failed": self.n_failed,
            "catch_radius_m": self.catch_radius_m,
            "turned_back_rate": num(self.turned_back_rate),
            "envelope": {k: list(v) for k, v in self.tuning.bounds.items()},
            "pressed": list(self.pressed),
            "message": self.message,
        }


def _pressed(values: dict[str, float], bounds: dict[str, tuple[float, float]]) -> list[str]:
    """The bounds the throw ``values`` lies within 2 % of the range from: "at" a bound its value
    shows as (three digits), else "near" it with the value (0.14° of incidence had been "at its
    lower bound 0" beside a table that showed 0.14: the new-user trial)."""
    out = []
    for key, value in values.items():
        lo, hi = bounds[key]
        tol = 0.02 * (hi - lo)
        for side, bound in (("lower", lo), ("upper", hi)):
            if abs(value - bound) <= tol:
                at = number(value, 3) == number(float(bound), 3)
                where = "at" if at else "near"
                shown = "" if at else f" ({number(value, 3)})"
                out.append(f"{key} {where} its {side} bound {bound:g}{shown}")
                break
    return out


def throwers_words(throw: dict[str, float]) -> str:
    """The throw as a thrower says it (speed, spin, layover, elevation, incidence)."""
    parts = []
    if "throw.speed_mps" in throw:
        v = throw["throw.speed_mps"]
        parts.append(f"throw it at {v:.1f} m/s ({v * 3.6:.0f} km/h)")
    if "throw.spin_hz" in throw:
        parts.append(f"with {throw['throw.spin_hz']:.1f} rev/s of spin")
    if "throw.launch_angle_deg" in throw:
        theta = throw["throw.launch_angle_deg"]
        parts.append(
            f"laid over {layover_deg(theta):.0f}° from vertical (launch angle {theta:.0f}°)"
        )
    if "throw.elevation_deg" in throw:
        parts.append(f"aimed {throw['throw.elevation_deg']:.0f}° above the horizon")
    if "throw.disc_aoa_deg" in throw:
        parts.append(f"the disc {throw['throw.disc_aoa_deg']:.0f}° nose-up into the flight")
    return ", ".join(parts)


def dispersion(throw: dict[str, float]) -> dict[str, Normal]:
    """The thrower's scatter (:data:`DISPERSION`) around ``throw`` (dotted throw keys and their
    values, in the keys' units): one normal distribution per key, as ``montecarlo`` takes it."""
    out = {}
    for key, value in throw.items():
        kind, sd = DISPERSION[key]
        out[key] = Normal(value, sd * abs(value) if kind == "relative" else sd)
    return out


@dataclass(frozen=True)
class Catches:
    """What a thrower's scattered throws did (:func:`catches`)."""

    caught: int  #: throws flown that came back within the catch radius
    miss_m: np.ndarray  #: the finite miss distances of the throws flown [m]
    n_failed: int  #: throws that failed or that the solver gave up on (not flown)
    turned_back: int = 0  #: throws flown that came back at all, wherever they ended


def catches(table: Any, radius_m: float = CATCH_RADIUS_M) -> Catches:
    """The :class:`Catches` of a Monte Carlo table of throws (``MonteCarloResult.table``): the
    catch rule of ``assess``, ``advise`` and the scripts, written once; ``radius_m``: the catch
    radius [m]."""
    flown = table["error"].isna() & ~gave_up(table)
    rows = table[flown]
    miss = rows["miss_distance_m"].astype("float64").to_numpy()
    back = rows["returned"].fillna(False).astype(bool).to_numpy()
    caught = back & (miss <= radius_m)
    failed = int(len(table) - flown.sum())
    return Catches(int(np.sum(caught)), miss[np.isfinite(miss)], failed, int(np.sum(back)))


def check_catch_radius(radius_m: float, label: str | None = None) -> float:
    """``radius_m``, a real number (not a bool or a text), as a float inside
    :data:`CATCH_RADIUS_BOUNDS`, or a ValueError naming it (``label``: how the message names the
    value, ``catch_radius_m = …`` by default)."""
    lo, hi = CATCH_RADIUS_BOUNDS
    value = math.nan
    if not isinstance(radius_m, bool | str | bytes):
        try:
            value = float(radius_m)
        except (TypeError, ValueError, OverflowError):  # OverflowError: an int past a float's
            pass
    if not (math.isfinite(value) and lo <= value <= hi):
        label = label or f"catch_radius_m = {short_repr(radius_m)}"
        raise ValueError(f"{label}: allowed {lo:g} to {hi:g} m")
    return value


def _message(returned, throw, flight, catch_rate, pressed, n, n_failed, searched, radius) -> str:
    return _verdict(returned, throw, flight, catch_rate, pressed, n, n_failed, radius) + (
        f" (The search flew {searched} throws spread over the whole envelope.)"
    )


def _verdict(returned, throw, flight, catch_rate, pressed, n, n_failed, radius) -> str:
    words = throwers_words(throw)
    s = flight.summary()
    failed = f" {n_failed} of the {n} failed in the solver." if n_failed else ""
    if returned:
        # a throw on the envelope's edge is one a thrower may not make (the new-user trial: only
        # the nearest miss said so)
        edge = f" The throw presses against {', '.join(pressed)}." if pressed else ""
        return (
            f"It comes back: {words}. It returns {came_back_to(s['miss_distance_m'])} of you after "
            f"{s['flight_time_s']:.1f} s; with a thrower's scatter "
            f"{number(100 * catch_rate, 3)}% of {n} "
            f"throws come back within {radius:g} m.{edge}{failed}"
        )
    if s["end_reason"] in GAVE_UP:  # the tuner ranks these last: every throw it tried failed
        return (
            f"No answer: the solver failed on every throw of the search ({s['end_reason']}: "
            f"{flight.message}) — the nearest was {words}, stopped after {s['flight_time_s']:.2g}"
            f" s; {n_failed} of the {n} dispersed throws failed too. Check the design and the "
            "solver settings (boomsim fly shows one flight)."
        )
    why = f" The best throw presses against {', '.join(pressed)}." if pressed else ""
    miss, t, far = s["miss_distance_m"], s["flight_time_s"], s["max_range_m"]
    if s["returned"]:
        end = f"came back to {said_miss(miss)} from you, beyond the {radius:g} m catch radius,"
    else:
        end = f"ended ({s['end_reason']}) {miss:.1f} m from you"
    return (
        f"It does not come back inside the thrower's envelope. Nearest miss: {words}; it "
        f"{end} after {t:.2g} s (its farthest point {far:.1f} m out).{why}{failed}"
    )


def _after(
    progress: Callable[[int, int], None], searched: int, n: int
) -> Callable[[int, int], None]:
    """The throws' progress counted on after the ``searched`` flights (the search's, and the
    flight of the throw found), told at once that the search is over."""

    def throws(done: int, _total: int) -> None:
        progress(searched + done, searched + n)

    throws(0, n)
    return throws


def assess(
    config: Config,
    n: int = 200,
    seed: int = 0,
    *,
    max_flights: int = MAX_FLIGHTS,
    backend: str | None = None,
    catch_radius_m: float = CATCH_RADIUS_M,
    progress: Callable[[int, int], None] | None = None,
) -> AssessResult:
    """Judge a design for returnability inside :data:`ENVELOPE` (module docstring).

    Parameters
    ----------
    config : Config
        The boomerang and model (``model.name``); its throw is not used: the search covers the
        envelope (module docstring).
    n : int
        Dispersed throws (default 200).
    seed : int
        Seed of the dispersion.
    max_flights : int
        Flights the search may fly (default 1000; a 6-DOF search of 1000 takes 3–8 s on 2
        cores).
    backend : str, optional
        Backend of the dispersed throws (default "parallel": every core).
    catch_radius_m : float
        How near the thrower a return counts as caught [m] (default :data:`CATCH_RADIUS_M`, a
        competition field's centre circle; :data:`CATCH_RADIUS_BOUNDS`). The search is the
        same: it looks for the nearest return whatever the radius.
    progress : callable, optional
        Called as ``progress(flown, total)``: the search's flights, then the ``n`` throws, one
        count that never goes back. ``total`` starts as ``max_flights + n`` and falls to the
        flights the search flew plus ``n`` once it ends (most searches end early). Thread-safe
        callers only.

    Returns
    -------
    AssessResult
    """
    if not isinstance(config, Config):
        raise TypeError(f"assess expects a boomsim Config, got {type(config).__name__}")
    for name, value in (("n", n), ("seed", seed), ("max_flights", max_flights)):
        if isinstance(value, bool) or not isinstance(value, int | np.integer):
            raise TypeError(f"{name} must be a whole number, got {value!r}")  # as montecarlo's
    if int(n) < 1:
        raise ValueError(f"n = {n}: at least 1 throw")
    radius = check_catch_radius(catch_radius_m)
    flown = [0]  # the search's flights told to progress

    def told(done: int, _max_flights: int) -> None:
        flown[0] = done
        assert progress is not None  # only passed to tune when given
        progress(done, max_flights + n)  # the throws are in the total from the start

    keys = _PAPER_KEYS if config.model.name == "paper" else tuple(ENVELOPE)
    bounds = {k: ENVELOPE[k] for k in keys}
    tuning = tune(
        config,
        keys,
        bounds=bounds,
        target_m=0.5,
        max_flights=int(max_flights),
        unreturned="turned_back",
        global_points=GLOBAL_POINTS[len(keys)],
        stall_flights=STALL_FLIGHTS,
        progress=None if progress is None else told,
    )
    throw = {k: float(v) for k, v in tuning.values.items()}
    flight = tuning.flight
    s = flight.summary()
    returned = bool(s["returned"]) and s["miss_distance_m"] <= radius
    # after every flight flown (some overlapped ones past a search's stop are not in nfev),
    # and the flight of the throw found: the count never goes back
    searched = max(flown[0], tuning.nfev) + 1
    throws = None if progress is None else _after(progress, searched, int(n))
    mc = montecarlo(
        tuning.config, dispersion(throw), n=int(n), seed=int(seed), backend=backend,
        progress=throws,
    )  # fmt: skip
    got = catches(mc.table, radius)
    miss = got.miss_m
    p50, p95 = np.percentile(miss, [50, 95]) if miss.size else (math.nan, math.nan)
    pressed = _pressed(throw, tuning.bounds)
    catch_rate = float(got.caught) / int(n)
    n_failed = got.n_failed
    return AssessResult(
        throw=throw,
        returned=returned,
        catch_rate=catch_rate,
        miss_p50_m=float(p50),
        miss_p95_m=float(p95),
        max_range_m=float(s["max_range_m"]),
        max_height_m=float(s["max_height_m"]),
        flight_time_s=float(s["flight_time_s"]),
        pressed=pressed,
        message=_message(
            returned, throw, flight, catch_rate, pressed, int(n), n_failed, tuning.nfev, radius
        ),
        tuning=tuning,
        dispersion=mc,
        n_failed=n_failed,
        catch_radius_m=radius,
        turned_back_rate=float(got.turned_back) / int(n),
    )
