"""The adjustments a boomerang maker and a thrower can make, as changed configs (for ``advise``).

Each :class:`Adjustment` is one change of the base config: an arm bent up or down (coning), its
tip twisted, a tip weight taped on, the throw laid over more or less, aimed higher or lower or off
the wind, spun more or less, thrown harder or softer. Arm changes work on a copy of the config's
``[[boomerang.arms]]`` tables (a preset is first written out as its arms, with its mass and
thickness), so that the rest of the boomerang table — a measured ``com_m`` and ``inertia_kgm2``,
the added ``masses``, the outline — is kept: ``override(config, {"boomerang.arms": ...})`` would
drop it with the old planform.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from boomsim.config import Config, ConfigError, config_from_dict, override

__all__ = [
    "KINDS",
    "STEPS",
    "Adjustment",
    "adjustments",
    "arm_tables",
    "has_planform",
    "tip_position",
    "with_arms",
]

#: The size of each kind of adjustment [its unit]: degrees for the angles, kg for the tip weight,
#: a fraction of the throw's value for spin and speed.
STEPS: dict[str, float] = {
    "coning": 3.0,
    "twist": 2.0,
    "pitch": 1.0,
    "tip-weight": 0.003,
    "layover": 5.0,
    "elevation": 3.0,
    "aim": 15.0,
    "spin": 0.10,
    "speed": 0.10,
}
#: Every kind, in the order they are tried (and listed in the docs).
KINDS = tuple(STEPS)


@dataclass(frozen=True)
class Adjustment:
    """One change to try.

    Attributes
    ----------
    kind : str
        One of :data:`KINDS`.
    action : str
        What to do, in a maker's words ("bend arm 2's tip up 3°").
    build : callable
        ``build(config) -> Config``: the changed config (raises ``ConfigError`` when the change
        leaves a key's allowed range).
    arm : int or None
        The arm (1-based, as the tables number them) for per-arm adjustments.
    """

    kind: str
    action: str
    build: Callable[[Config], Config]
    arm: int | None = None


def has_planform(config: Config) -> bool:
    """The boomerang is arms or a preset (a designer's planform), not radial blades."""
    return config.boomerang.arms is not None or config.boomerang.preset is not None


def arm_tables(config: Config) -> list[dict[str, Any]]:
    """Copies of the ``[[boomerang.arms]]`` tables of a config with a planform (a preset's own)."""
    b = config.boomerang
    if b.arms is not None:
        return [dict(arm) for arm in config.to_dict()["boomerang"]["arms"]]
    if b.preset is not None:
        from boomsim.geometry.planform import preset_table

        return [dict(arm) for arm in preset_table(b.preset)["arms"]]
    raise ConfigError("boomerang: radial blades have no arms to adjust (give [[boomerang.arms]])")


def with_arms(config: Config, arms: list[dict[str, Any]]) -> Config:
    """``config`` with its planform's arms replaced by ``arms``, everything else kept.

    A preset is written out as its arms, its mass and its thickness (unless the config sets
    them; :func:`~boomsim.studies._keys.expanded_boomerang`), so that the result flies the
    preset's planform with the changes.
    """
    from boomsim.studies._keys import expanded_boomerang

    data = config.to_dict()
    data["boomerang"] = {**expanded_boomerang(config), "arms": arms}
    return config_from_dict(data)


def _arm_change(index: int, key: str, delta: float) -> Callable[[Config], Config]:
    def build(config: Config) -> Config:
        arms = arm_tables(config)
        arm = arms[index]
        if key == "tip_pitch_deg":
            arm[key] = float(arm.get("tip_pitch_deg", arm.get("root_pitch_deg", 0.0))) + delta
        else:
            arm[key] = float(arm.get(key, 0.0)) + delta
        return with_arms(config, arms)

    return build


def tip_position(arm: Mapping[str, Any]) -> tuple[float, float, float]:
    """The tip of an arm table's reference line, body frame of the right-handed twin [m].

    The direction is the arm's azimuth, swept back against the spin by ``sweep_deg`` and coned
    up by ``coning_deg`` (as :mod:`boomsim.geometry.elements` lays out the elements).
    """
    a = math.radians(float(arm.get("azimuth_deg", 0.0)))
    sweep = math.radians(float(arm.get("sweep_deg", 0.0)))
    cone = math.radians(float(arm.get("coning_deg", 0.0)))
    b = (math.cos(a), math.sin(a))
    lead = (-b[1], b[0])  # z × b
    dx = math.cos(cone) * (math.cos(sweep) * b[0] - math.sin(sweep) * lead[0])
    dy = math.cos(cone) * (math.cos(sweep) * b[1] - math.sin(sweep) * lead[1])
    dz = math.sin(cone)
    root = arm.get("root_offset_m", (0.0, 0.0))
    length = float(arm["length_m"])
    return (root[0] + length * dx, root[1] + length * dy, length * dz)


def _with_mass(position: tuple[float, ...], mass_kg: float, label: str) -> Callable:
    def build(config: Config) -> Config:
        data = config.to_dict()
        masses = list(data["boomerang"].get("masses", []))
        masses.append({"mass_kg": mass_kg, "position_m": [*position], "label": label})
        data["boomerang"]["masses"] = masses
        return config_from_dict(data)

    return build


def _throw(key: str, value: float) -> Callable[[Config], Config]:
    return lambda config: override(config, {key: value})


def _arm_adjustments(config: Config, steps: Mapping[str, float], kinds) -> list[Adjustment]:
    out = []
    for i, arm in enumerate(arm_tables(config)):
        n = i + 1
        if "coning" in kinds:
            d = steps["coning"]
            out.append(
                Adjustment(
                    "coning", f"bend arm {n}'s tip up {d:g}°", _arm_change(i, "coning_deg", d), n
                )
            )
            out.append(
                Adjustment(
                    "coning", f"bend arm {n}'s tip down {d:g}°", _arm_change(i, "coning_deg", -d), n
                )
            )
        if "twist" in kinds:
            d = steps["twist"]
            for sign, words in ((1.0, "up"), (-1.0, "down")):
                out.append(
                    Adjustment(
                        "twist",
                        f"twist arm {n}'s tip {d:g}° leading edge {words}",
                        _arm_change(i, "tip_pitch_deg", sign * d),
                        n,
                    )
                )
        if "tip-weight" in kinds:
            grams = steps["tip-weight"] * 1000.0
            label = f"tip weight arm {n}"
            build = _with_mass(tip_position(arm), steps["tip-weight"], label)
            out.append(Adjustment("tip-weight", f"tape {grams:g} g at arm {n}'s tip", build, n))
    return out


def _blade_adjustments(config: Config, steps: Mapping[str, float], kinds) -> list[Adjustment]:
    b = config.boomerang
    out = []
    if "pitch" in kinds:
        d = steps["pitch"]
        for sign, words in ((1.0, "up"), (-1.0, "down")):
            value = b.pitch_deg + sign * d
            action = f"pitch the blades {d:g}° more leading edge {words} ({value:.1f}°)"
            out.append(Adjustment("pitch", action, _throw("boomerang.pitch_deg", value)))
    if "tip-weight" in kinds:
        grams = steps["tip-weight"] * 1000.0
        build = _with_mass((b.radius_m, 0.0), steps["tip-weight"], "tip weight blade 1")
        out.append(Adjustment("tip-weight", f"tape {grams:g} g at a blade tip", build, 1))
    return out


def _beyond(key: str, value: float) -> str:
    """``", beyond a human thrower's …"`` for a throw a hand cannot make, else ``""``."""
    from boomsim.studies.assess import beyond_thrower

    range_ = beyond_thrower(key, value)
    return f", beyond a human thrower's {range_}" if range_ else ""


def _throw_adjustments(config: Config, model: str, steps: Mapping[str, float], kinds) -> list:
    t = config.throw
    out = []
    if "layover" in kinds:
        d = steps["layover"]
        for sign, words in ((-1.0, "more"), (1.0, "less")):
            theta = t.launch_angle_deg + sign * d
            beyond = _beyond("throw.launch_angle_deg", theta)
            action = f"lay it over {d:g}° {words} ({90 - theta:.0f}° from vertical{beyond})"
            out.append(Adjustment("layover", action, _throw("throw.launch_angle_deg", theta)))
    if "elevation" in kinds and model == "bet":  # the paper model has no elevation
        d = steps["elevation"]
        for sign, words in ((1.0, "higher"), (-1.0, "lower")):
            value = t.elevation_deg + sign * d
            where = "above" if value >= 0 else "below"
            beyond = _beyond("throw.elevation_deg", value)
            action = f"aim {d:g}° {words} ({abs(value):.0f}° {where} the horizon{beyond})"
            out.append(Adjustment("elevation", action, _throw("throw.elevation_deg", value)))
    windy = any(config.air.wind_mps) or any(config.air.wind_profile_mps)
    if "aim" in kinds and model == "bet" and windy:  # no wind: the heading changes nothing
        d = steps["aim"]
        for sign, words in ((1.0, "left"), (-1.0, "right")):
            value = t.heading_deg + sign * d
            action = f"aim {d:g}° further {words}, off the wind (heading {value:.0f}°)"
            out.append(Adjustment("aim", action, _throw("throw.heading_deg", value)))
    for kind, key, value0, unit, up, down in (
        ("spin", "throw.spin_hz", t.spin_hz, "rev/s", "spin it {:.0%} more", "spin it {:.0%} less"),
        (
            "speed",
            "throw.speed_mps",
            t.speed_mps,
            "m/s",
            "throw it {:.0%} harder",
            "throw it {:.0%} softer",
        ),
    ):
        if kind not in kinds:
            continue
        f = steps[kind]
        for sign, words in ((1.0, up), (-1.0, down)):
            value = value0 * (1.0 + sign * f)
            action = f"{words.format(f)} ({value:.1f} {unit}{_beyond(key, value)})"
            out.append(Adjustment(kind, action, _throw(key, value)))
    return out


def adjustments(
    config: Config,
    model: str,
    kinds: tuple[str, ...] = KINDS,
    steps: Mapping[str, float] | None = None,
) -> list[Adjustment]:
    """The adjustments to try on ``config`` flown by ``model`` (``"paper"`` or ``"bet"``).

    With a planform: each arm's coning and twist (6-DOF only: the paper model ignores both) and a
    tip weight; radial blades: the blades' pitch (6-DOF only) and a tip weight. Then the throw:
    layover, the elevation (6-DOF), the aim off the wind (6-DOF, only with wind), spin and speed.
    """
    size = {**STEPS, **dict(steps or {})}
    wanted = set(kinds)
    if has_planform(config):
        arm_kinds = wanted - ({"coning", "twist"} if model == "paper" else set())
        out = _arm_adjustments(config, size, arm_kinds)
    else:
        # the paper model flies [section]'s coefficients whatever the pitch (a thrower's trial:
        # "pitch the blades 1° more: no real change" answered what the model cannot see)
        out = _blade_adjustments(config, size, wanted - ({"pitch"} if model == "paper" else set()))
    return out + _throw_adjustments(config, model, size, wanted)
