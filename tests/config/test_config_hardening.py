"""Config input that used to crash or slip through (issue 12, items 3, 4, 6).

Oracles: the allowed range and type of each field as documented in ``boomsim.config``; a bound
on nesting (a config is 3 deep); Python's own ``TypeError`` convention for wrong argument types.
"""

from __future__ import annotations

import pytest

import boomsim
from boomsim.config import (
    MAX_DEPTH,
    ConfigError,
    config_from_dict,
    load_config,
    loads_json,
    parse_value,
)


@pytest.mark.parametrize("changes", [["throw.speed_mps", 22.0], "throw.speed_mps=22", None])
def test_override_with_a_non_dict_is_a_type_error_naming_changes(changes):
    with pytest.raises(TypeError, match="override: changes must be a dict"):
        boomsim.override(boomsim.default_config(), changes)


@pytest.mark.parametrize(
    ("key", "wanted"),
    [
        ("model.dynamic_stall", "one of 'none', 'separation-lag'"),
        ("throw.handedness", "one of 'right', 'left'"),
        ("model.name", "one of 'paper', 'bet'"),
        ("section.name", "text"),
        ("throw.speed_mps", "a number"),
    ],
)
def test_a_boolean_for_a_choice_names_the_choices(key, wanted):
    """A text field of fixed choices (a Literal) lists them, not "a number" (the fresh-user
    trial of 2026-12-24)."""
    with pytest.raises(ConfigError, match=rf"^{key} = True: expected {wanted}, not true/false"):
        boomsim.override(boomsim.default_config(), {key: True})


def test_override_of_a_non_config_is_a_type_error():
    with pytest.raises(TypeError, match="override: config must be a boomsim Config"):
        boomsim.override({"throw": {}}, {"throw.speed_mps": 22.0})


@pytest.mark.parametrize(
    "key,value",
    [
        ("throw.speed_mps", True),
        ("boomerang.blades", False),
        ("air.wind_mps", [True, 0.0, 0.0]),
        ("model.drag", 1),
        ("model.drag", "yes"),
        ("boomerang.preset", True),
    ],
)
def test_booleans_are_only_switches(key, value):
    with pytest.raises(ConfigError, match=rf"^{key} = .*(true or false|not true/false)"):
        boomsim.override(boomsim.default_config(), {key: value})


@pytest.mark.parametrize("wind", [[1, 2], [1, 2, 3, 4], "east", 5.0])
def test_wind_needs_three_components(wind):
    with pytest.raises(ConfigError, match=r"air.wind_mps = .*needs 3 components"):
        config_from_dict({"air": {"wind_mps": wind}})


def test_a_5000_level_toml_file_is_a_config_error(tmp_path):
    deep = tmp_path / "deep.toml"
    deep.write_text("a = " + "[" * 5000 + "]" * 5000)
    with pytest.raises(ConfigError, match=rf"deep.toml: nested deeper than {MAX_DEPTH} levels"):
        load_config(deep)
    tables = tmp_path / "tables.toml"
    tables.write_text("[" + ".".join(["a"] * 5000) + "]\n")
    with pytest.raises(ConfigError, match="nested deeper than"):
        load_config(tables)


def test_deep_json_and_set_values_are_config_errors(tmp_path):
    with pytest.raises(ConfigError, match="nested deeper than"):
        loads_json("[" * 100_000 + "]" * 100_000)
    with pytest.raises(ConfigError, match="nested deeper than"):
        parse_value("[" * 5000 + "]" * 5000)
    path = tmp_path / "c.json"
    path.write_text('{"throw": {"speed_mps": 22}}')
    assert load_config(path).throw.speed_mps == 22.0


def test_a_pasted_megabyte_is_not_repeated_back():
    with pytest.raises(ConfigError) as info:
        config_from_dict({"throw": {"speed_mps": "x" * 1_000_000}})
    assert len(str(info.value)) < 300
