"""What the 6-DOF model says about throwers' tuning lore, for the example two-blader.

Flies ``examples/classic-two-blader.toml`` as given and with each change of the lore applied to
*every* arm (``boomsim advise`` tries one arm at a time), and prints the Markdown table of
docs/advise.md, "Where the model and throwers' lore disagree". Run it again after a model change:
``python scripts/advise_lore.py``.
"""

from __future__ import annotations

from pathlib import Path

import boomsim
from boomsim.config import config_from_dict, load_config, override
from boomsim.studies.advise import arm_tables, outcome, tip_position, with_arms

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "classic-two-blader.toml"


def every_arm(config, key, delta):
    arms = arm_tables(config)
    for arm in arms:
        start = arm.get(key, arm.get("root_pitch_deg", 0.0) if key == "tip_pitch_deg" else 0.0)
        arm[key] = float(start) + delta
    return with_arms(config, arms)


def tip_weights(config, mass_kg):
    data = config.to_dict()
    masses = list(data["boomerang"].get("masses", []))
    for i, arm in enumerate(arm_tables(config), start=1):
        masses.append(
            {"mass_kg": mass_kg, "position_m": list(tip_position(arm)), "label": f"arm {i}"}
        )
    data["boomerang"]["masses"] = masses
    return config_from_dict(data)


#: The throw the table is flown from: the example's throw before the arms' finite span became
#: the default (docs/advise.md), a thrower's 14 rev/s. Under the default model (each arm's
#: lifting line along its span, since b3be14b) it lands 13.4 m from the thrower, so the table
#: shows what each change does to a flight that does not come back; the example file's own
#: throw (25.0 rev/s) returns.
LORE_THROW = {
    "throw.speed_mps": 27.8,
    "throw.spin_hz": 14.0,
    "throw.launch_angle_deg": 65.2,
    "throw.elevation_deg": 8.5,
    "throw.disc_aoa_deg": 0.4,
}


def main() -> None:
    base = override(load_config(EXAMPLE), LORE_THROW)
    t = base.throw
    changes = {
        "as thrown": base,
        "both tips bent up 3° (more dihedral)": every_arm(base, "coning_deg", 3.0),
        "both tips twisted 2° leading edge up": every_arm(base, "tip_pitch_deg", 2.0),
        "3 g at both tips": tip_weights(base, 0.003),
        "5° more layover": override(base, {"throw.launch_angle_deg": t.launch_angle_deg - 5}),
        "10 % more speed": override(base, {"throw.speed_mps": t.speed_mps * 1.1}),
        "10 % more spin": override(base, {"throw.spin_hz": t.spin_hz * 1.1}),
    }
    print(
        f"boomsim {boomsim.__version__}, {EXAMPLE.name} ({t.speed_mps:g} m/s, {t.spin_hz:g} rev/s, "
        f"launch angle {t.launch_angle_deg:g}°, elevation {t.elevation_deg:g}°)\n"
    )
    print(
        "| change | top [m] | loop [m] | time aloft [s] | disc θ at the end [°] | ends "
        "| from you [m] |"
    )
    print("|---|---:|---:|---:|---:|---|---:|")
    for name, config in changes.items():
        flight = boomsim.simulate(config)
        o = outcome(flight)
        i = flight.returned_index if flight.returned_index is not None else flight.t.size - 1
        theta = float(flight.series["theta_deg"][i])
        print(
            f"| {name} | {o.max_height_m:.1f} | {o.loop_m:.1f} | {o.time_s:.2f} | {theta:.0f} | "
            f"{o.end_reason} | {o.miss_m:.1f} |"
        )


if __name__ == "__main__":
    main()
