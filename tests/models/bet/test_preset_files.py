"""Presets as TOML files: each flies exactly as the Python-defined presets did (regression pins).

``tests/data/preset_summaries_before.json`` holds the flight summaries recorded *before* the
presets moved from Python code to ``boomsim/data/presets/*.toml`` (regression pins of the old
code): each preset through the old ``--preset`` path (every paper-model key written out) for both
models, and the known returning 6-DOF throws. The new path sets only ``boomerang.preset`` and
derives the rest; when the presets moved, the summaries were equal to the last bit (on the
machine that recorded them).

The paper-model entries are still the old code's numbers. The 6-DOF entries (``|bet``) were equal
to the last bit when the presets moved, and were re-recorded once afterwards, when issue 14
changed the 6-DOF physics on purpose (Gauss stations, section moment, Reynolds number, in-plane
lift, docs/bet.md) and so every 6-DOF number, and once more when the default went from 8 to 6
Gauss stations per blade (docs/bet.md, "Span rule"): from then on they pin that the TOML presets
keep flying as they do now. They were re-recorded once more when the inertia inverse and the
release attitude stopped calling BLAS (docs/testing.md), and once more when each arm's lifting
line became an induced angle on the tables' lift (``model.induced_angle``, docs/bet.md).

Here the flights are compared with the per-flight tolerances of ``tests/_pins.py`` (measured by
``scripts/measure_pin_sensitivity.py``), not to the last bit, so that the pins hold on any
machine. Re-record the
6-DOF entries after an intended physics change with
``PYTHONPATH=tests .venv/bin/python tests/models/bet/test_preset_files.py``.
"""

from __future__ import annotations

import json
import tomllib

import pytest

import _pins
from boomsim.config import ConfigError, config_from_dict, default_config, override
from boomsim.presets import (
    RETURNING_THROWS,
    preset_boomerang,
    preset_text,
    presets,
    returning_throw,
)
from boomsim.simulate import simulate

PINS = json.loads((_pins.DATA / "preset_summaries_before.json").read_text())
TOLERANCES = _pins.load_tolerances()


@pytest.mark.parametrize("name", list(presets()))
def test_preset_table_is_derived_as_before(name):
    assert preset_boomerang(name) == PINS[f"{name}|table"]


@pytest.mark.parametrize("model", ["paper", "bet"])
@pytest.mark.parametrize("name", list(presets()))
def test_preset_flies_as_pinned(name, model):
    key = f"{name}|cli-preset|{model}"
    config = override(default_config(), {"boomerang.preset": name, "model.name": model})
    bad = _pins.summary_mismatches(simulate(config).summary(), PINS[key], TOLERANCES.get(key))
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", list(RETURNING_THROWS))
def test_returning_throws_fly_as_pinned(name):
    key = f"{name}|returning_throw|bet"
    summary = simulate(override(default_config(), returning_throw(name))).summary()
    bad = _pins.summary_mismatches(summary, PINS[key], TOLERANCES.get(key))
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", list(presets()))
def test_preset_file_is_a_config_of_the_schema(name):
    # The printed file validates as a config and gives the same planform as the preset name
    # (the preset derives the paper model's mass from the strips, equal to 1e-14).
    data = tomllib.loads(preset_text(name))
    from_file = config_from_dict(data).boomerang
    by_name = config_from_dict({"boomerang": {"preset": name}}).boomerang
    for key in ("blades", "radius_m", "chord_m", "mass_kg", "pitch_deg", "thickness_m"):
        assert getattr(from_file, key) == pytest.approx(getattr(by_name, key), rel=1e-14), key
    assert from_file.iz_kgm2 == by_name.iz_kgm2


def test_arms_with_paper_keys_is_an_error_naming_them():
    data = tomllib.loads(preset_text("paper-v120"))
    data["boomerang"]["radius_m"] = 0.2
    data["boomerang"]["blades"] = 2
    with pytest.raises(
        ConfigError, match=r"boomerang\.arms and boomerang\.blades, boomerang\.radius_m"
    ):
        config_from_dict(data)


@pytest.mark.parametrize(("key", "value"), [("radius_m", 0.1), ("chord_m", 0.08), ("blades", 2)])
def test_a_preset_with_another_paper_key_is_an_error_naming_the_presets_value(key, value):
    """The paper model flew the given value and the 6-DOF model ignored it (the new-user trial
    of 2026-12-25: --preset triblader-52g --set boomerang.radius_m=0.1 moved the paper model's
    miss from 0.39 to 1.97 m and the 6-DOF model's not at all). Oracle: the preset's own derived
    value, which is still taken (the page sends every field)."""
    own = getattr(config_from_dict({"boomerang": {"preset": "triblader-52g"}}).boomerang, key)
    with pytest.raises(ConfigError, match=rf"boomerang\.preset and boomerang\.{key} = "):
        config_from_dict({"boomerang": {"preset": "triblader-52g", key: value}})
    same = config_from_dict({"boomerang": {"preset": "triblader-52g", key: own}}).boomerang
    assert getattr(same, key) == own


def test_a_preset_with_added_masses_takes_the_values_the_page_sends():
    """With added masses the derived radius is measured from the loaded centre of mass, so the
    bare preset's value (what the page's form holds) differed and was refused (the review of
    2026-12-25). Both are the preset's own: taken as not given, derived, and left out of
    ``to_dict`` so that writing the preset's arms out does not clash with them."""
    from boomsim.studies._keys import set_keys

    bare = config_from_dict({"boomerang": {"preset": "triblader-98g"}}).boomerang
    keys = {k: getattr(bare, k) for k in ("blades", "radius_m", "chord_m", "pitch_deg")}
    masses = [{"mass_kg": 0.005, "position_m": [0.2, 0.0]}]
    config = config_from_dict({"boomerang": {"preset": "triblader-98g", **keys, "masses": masses}})
    assert config.boomerang.radius_m != keys["radius_m"]  # derived with the mass
    assert not set(keys) & set(config.to_dict()["boomerang"])
    coned = set_keys(config, {"boomerang.arms[*].coning_deg": 2.0})
    assert all(arm.coning_deg == 2.0 for arm in coned.boomerang.arms)
    with pytest.raises(ConfigError, match=r"boomerang\.preset and boomerang\.radius_m = 0\.1"):
        config_from_dict({"boomerang": {"preset": "triblader-98g", "radius_m": 0.1}})


@pytest.mark.parametrize("key", ["boomerang.radius_m", "boomerang.blades"])
def test_a_study_of_a_key_the_preset_derives_is_refused_before_it_flies(key):
    """A sweep, tune or optimize of it flew every case only to fail it (the review)."""
    from boomsim.studies._keys import key_spec

    config = config_from_dict({"boomerang": {"preset": "triblader-52g"}})
    with pytest.raises(ConfigError, match=rf"^{key}: follows from the boomerang's preset"):
        key_spec(key, config)
    assert key_spec(key, config_from_dict({})).key == key  # radial blades: a key to vary


def test_arms_with_preset_is_an_error():
    data = tomllib.loads(preset_text("paper-v120"))
    data["boomerang"]["preset"] = "azuma-120"
    with pytest.raises(ConfigError, match=r"boomerang\.arms and boomerang\.preset"):
        config_from_dict(data)


def test_bad_arm_value_names_the_arm_and_range():
    data = tomllib.loads(preset_text("paper-v120"))
    data["boomerang"]["arms"][1]["length_m"] = -0.1
    with pytest.raises(ConfigError, match=r"boomerang\.arms\[1\]\.length_m = -0\.1.*\[0\.001, 1\]"):
        config_from_dict(data)
    data["boomerang"]["arms"][1] = {"length_m": 0.1, "root_chord_m": 0.04, "chord": 1}
    with pytest.raises(ConfigError, match=r"boomerang\.arms\[1\]\.chord: unknown key"):
        config_from_dict(data)


def test_round_trip_leaves_derived_keys_out():
    config = config_from_dict(tomllib.loads(preset_text("azuma-120")))
    data = config.to_dict()
    assert "radius_m" not in data["boomerang"] and "blades" not in data["boomerang"]
    assert config_from_dict(data) == config


def test_per_arm_section_is_kept_through_the_dict():
    """An arm's own section validates, is the arm's (not [section]'s) and survives to_dict."""
    data = tomllib.loads(preset_text("paper-v120"))
    data["boomerang"]["arms"][0]["section"] = "naca0012"
    config = config_from_dict(data)
    assert config.arm_sections() == (("naca0012", None), ("standard", None))
    assert config.own_section_arms() == (0,)
    assert config_from_dict(config.to_dict()) == config
    data["section"] = {"name": "naca0012"}
    assert config_from_dict(data).own_section_arms() == ()


@pytest.mark.parametrize("name", list(presets()))
def test_no_preset_sets_an_arm_section(name):
    """A preset names a planform; ``boomerang.preset`` flies the config's sections, so an arm
    ``section`` in a shipped preset file would be silently ignored: none may have one."""
    arms = tomllib.loads(preset_text(name))["boomerang"]["arms"]
    assert all("section" not in arm for arm in arms)


if __name__ == "__main__":  # re-record the 6-DOF entries (only for an intended physics change)
    import sys

    import boomsim

    path = _pins.DATA / "preset_summaries_before.json"
    for key, changes in _pins.preset_flights().items():
        summary = boomsim.simulate(boomsim.override(default_config(), changes)).summary()
        if key.endswith("|bet"):
            PINS[key] = summary
        elif _pins.summary_mismatches(summary, PINS[key], TOLERANCES.get(key)):
            sys.exit(f"{key}: the paper model moved; its entries pin the old code: look first")
    path.write_text(json.dumps(PINS, indent=1, sort_keys=True) + "\n")
    print(f"wrote {path}", file=sys.stderr)
