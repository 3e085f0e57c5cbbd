"""Numbers and names as a person reads them: one place for every table, report and message.

* :func:`number` rounds to a few significant digits, shows ``-0`` as ``0``, and shows as ``0`` a
  value that is rounding noise next to the scale of its table (``I_xy 1.156e-19`` beside an
  ``I_zz`` of ``3.7e-4`` kg·m²).
* :func:`layover_deg` is the one relation between the config's launch angle θ and the layover a
  thrower speaks of: ``layover = 90° − θ`` (docs/conventions.md: θ is the angle between the spin
  axis and the vertical, 90° a vertical disc, so the layover is the disc's tilt from vertical).
* :func:`key_label` turns a config or summary key into a label with its unit
  (``throw.speed_mps`` → ``speed [m/s]``) from the unit suffix of its name.
* :func:`name_arms` adds the arm's number, as the tables count arms (from 1), to every
  ``boomerang.arms[i]`` key of a message, keeping the key so it can be found in the TOML.

Nothing here imports a layer of boomsim: the CLI, the studies, the plots and the page may use it.
"""

from __future__ import annotations

import math
import re
from typing import Any

__all__ = [
    "NOISE",
    "counted",
    "key_label",
    "launch_words",
    "layover_deg",
    "name_arms",
    "number",
    "throw_words",
]

#: A value smaller than this share of its table's scale is shown as 0 (float rounding noise).
NOISE = 1e-12

#: Unit suffixes of key names (docs/conventions.md, "Units") and the unit a label shows.
_UNITS = (
    ("_kgm2", "kg·m²"),
    ("_kgpm3", "kg/m³"),
    ("_mps", "m/s"),
    ("_rpm", "rev/min"),
    ("_hz", "rev/s"),
    ("_deg", "°"),
    ("_m2", "m²"),
    ("_kg", "kg"),
    ("_nm", "N·m"),
    ("_mm", "mm"),
    ("_m", "m"),
    ("_s", "s"),
    ("_n", "N"),
)


def counted(count: int, noun: str) -> str:
    """``count`` and ``noun`` as a sentence writes them: ``1 case``, ``2 cases``, ``1,000
    flights`` (``noun`` singular, its plural by ``s``)."""
    return f"{count:,} {noun}" if count == 1 else f"{count:,} {noun}s"


def number(value: Any, digits: int = 4, *, scale: float | None = None) -> str:
    """``value`` rounded to ``digits`` significant digits, as a person reads it.

    Parameters
    ----------
    value : float, int, bool, str or None
        A float is rounded; ``None`` and NaN are shown as ``—``; a bool as ``yes``/``no``; an int
        and a string as they are.
    digits : int
        Significant digits (default 4). A number of more whole digits keeps them all (``12346``);
        one below 1e-4 is written ``3.94e-5``.
    scale : float, optional
        The size of the numbers beside it (the largest of its table): a value within
        :data:`NOISE` of it is shown as ``0``.

    Returns
    -------
    str
        Never ``-0``.
    """
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if not isinstance(value, float):
        try:
            value = float(value)
        except (TypeError, ValueError):
            return str(value)
    if math.isnan(value):
        return "—"
    if math.isinf(value):
        return "∞" if value > 0 else "−∞"
    size = abs(value)
    if size == 0.0 or (scale is not None and size <= NOISE * abs(scale)):
        return "0"
    exponent = math.floor(math.log10(size))
    if exponent >= digits and exponent < 15:
        text = f"{value:.0f}"
    elif exponent < -4 or exponent >= 15:
        mantissa, _, power = f"{value:.{max(digits - 1, 0)}e}".partition("e")
        if "." in mantissa:
            mantissa = mantissa.rstrip("0").rstrip(".")
        text = f"{mantissa}e{int(power)}"
    else:
        text = f"{value:.{digits}g}"
        if "e" in text:  # 9999.6 at 4 digits rounds up to 1e+04
            text = f"{value:.0f}"
    return "0" if text.lstrip("-").strip("0.") == "" else text


#: Summary keys of an angle θ, each followed in a table or a report by the layover a thrower
#: speaks of (docs/conventions.md).
THETA_LAYOVERS = {
    "theta_launch_deg": "layover at launch",
    "theta_return_deg": "layover at the end",
}


def layover_deg(launch_angle_deg):
    """The layover a thrower speaks of: the disc's tilt from vertical, ``90° − θ`` [deg].

    ``launch_angle_deg`` is the config's θ (docs/conventions.md), a number or an array: 90° a
    vertical disc (no layover), 72° is "18° of layover". The relation is its own inverse.
    """
    return 90.0 - launch_angle_deg


def launch_words(launch_angle_deg: float) -> str:
    """``launch angle 72° (layover 18°)``: the config's angle beside the thrower's."""
    theta = float(launch_angle_deg)
    return f"launch angle {number(theta, 3)}° (layover {number(layover_deg(theta), 3)}°)"


#: Keys whose words alone do not say enough, as a thrower or maker names them.
_LABELS = {
    "throw.launch_angle_deg": "launch angle θ [°]",
    "throw.elevation_deg": "elevation above the horizon [°]",
    "throw.disc_aoa_deg": "disc incidence [°]",
    "throw.heading_deg": "heading [°]",
    "throw.spin_hz": "spin [rev/s]",
    # the answer of boomsim assess
    "returned": "comes back",
    "catch_rate": "catch rate (share of the throws caught)",
    "catch_radius_m": "catch radius [m]",
    "turned_back_rate": "share of the throws that turn back at all",
    "miss_p50_m": "miss distance, median of the throws [m]",
    "miss_p95_m": "miss distance, 95th percentile [m]",
    "max_range_m": "farthest from the thrower [m]",
    "max_height_m": "highest above the ground [m]",
    "n": "throws",
    "n_failed": "throws the solver failed on",
}


def key_label(key: str) -> str:
    """A config or summary key as a label with its unit: ``throw.spin_hz`` → ``spin [rev/s]``.

    The table part of a dotted key is dropped (``throw.``, ``boomerang.``); a key with no unit
    suffix keeps its words (``throw.handedness`` → ``handedness``).
    """
    if key in _LABELS:
        return _LABELS[key]
    name = key.rsplit(".", 1)[-1]
    for suffix, unit in _UNITS:
        if name.endswith(suffix) and len(name) > len(suffix):
            words = name[: -len(suffix)].replace("_", " ")
            return f"{words} [{unit}]"
    return name.replace("_", " ")


#: The arrays of tables of a config, and what a table or drawing calls one of their items.
#: The tables' word for one entry of each list of ``boomerang``.
ITEMS = {"arms": "arm", "masses": "added mass"}
#: A ``boomerang.arms[i]…`` key not yet named, and not glued to an ``=`` (``--vary KEY=LO:HI``
#: as the user typed it keeps its form).
_ITEM_KEY = re.compile(
    r"\bboomerang\.(arms|masses)\[(\d+)\]((?:\.[A-Za-z_]\w*)*)(?![.\w\[=]| \((?:arm|added mass) )"
)


def name_arms(message: str) -> str:
    """Every ``boomerang.arms[i]…`` key of ``message`` followed by ``(arm i+1)``, and every
    ``boomerang.masses[i]…`` by ``(added mass i+1)``.

    The tables and drawings number arms and masses from 1 and the TOML lists them as the 1st,
    2nd, … ``[[boomerang.arms]]`` table; the key path stays whole, so it can still be searched
    for: ``boomerang.arms[1].root_chord_m = -1: …`` →
    ``boomerang.arms[1].root_chord_m (arm 2) = -1: …``. Applying it twice changes nothing more.
    """

    def named(match: re.Match) -> str:
        return f"{match.group(0)} ({ITEMS[match.group(1)]} {int(match.group(2)) + 1})"

    return _ITEM_KEY.sub(named, str(message))


def throw_words(throw: dict[str, float]) -> str:
    """A throw in a line: ``31 m/s, 19.4 rev/s, launch angle 74.1° (layover 15.9°), …``.

    ``throw`` maps throw keys, with or without their ``throw.`` table (``speed_mps``,
    ``throw.spin_hz``), to values in each key's unit; keys it does not know are left out.
    """
    values = {key.removeprefix("throw."): value for key, value in throw.items()}
    parts = []
    if "speed_mps" in values:
        parts.append(f"{number(values['speed_mps'], 3)} m/s")
    if "spin_hz" in values:
        parts.append(f"{number(values['spin_hz'], 3)} rev/s")
    if "launch_angle_deg" in values:
        parts.append(launch_words(values["launch_angle_deg"]))
    if "elevation_deg" in values:
        parts.append(f"elevation {number(values['elevation_deg'], 3)}°")
    if "disc_aoa_deg" in values:
        parts.append(f"disc incidence {number(values['disc_aoa_deg'], 3)}°")
    if "heading_deg" in values:
        parts.append(f"heading {number(values['heading_deg'], 3)}°")
    return ", ".join(parts)
