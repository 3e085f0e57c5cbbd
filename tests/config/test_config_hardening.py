"""Config input that used to crash or slip through (issue 12, items 3, 4, 6).

Oracles: the allowed range and type of each field as documented in ``boomsim.config``; a bound
on nesting (a config is 3 deep); Python's own ``TypeError`` convention for wrong argument types.
"""

from __future__ import annotations

import re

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
    with pytest.raises(ConfigError, match=rf"^{key} = true: expected {wanted}, not true/false"):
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
    with pytest.raises(
        ConfigError, match=r"air.wind_mps = .*needs 3 components.*write it as \[3, 0, 0\]"
    ):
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


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("throw.speed_mps", "20"),
        ("air.wind_mps", [0.0, "1", 0.0]),
        ("boomerang.blades", "3"),
        ("solver.rtol", "1e-6"),
    ],
)
def test_a_number_typed_as_text_is_refused_not_guessed(key, value):
    """pydantic's lax mode read "20" as 20 (the web trial of 2026-12-25); a TOML file with
    ``speed_mps = "20"`` is a mistake to name."""
    with pytest.raises(
        ConfigError, match=rf"^{key} = .*expected a number such as 20 or 0.5, got text"
    ):
        boomsim.override(boomsim.default_config(), {key: value})


def test_an_outline_coordinate_typed_as_text_is_refused():
    outline = [[[0.0, 0.0], [0.3, "0"], [0.3, 0.05], [0.0, 0.05]]]
    data = {"boomerang": {"outline_m": outline, "thickness_m": 0.004, "mass_kg": 0.1}}
    with pytest.raises(
        ConfigError, match=r"^boomerang.outline_m = .*expected a number such as 20 or 0.5, got text"
    ):
        config_from_dict(data)


def test_text_fields_still_take_text():
    config = boomsim.override(boomsim.default_config(), {"section.name": "vassberg-2012"})
    assert config.section.name == "vassberg-2012"


def test_a_key_twice_in_one_json_object_is_refused_by_name():
    """The last would silently win (Python's json), while other readers take the first."""
    text = '{"throw": {"speed_mps": 20, "spin_hz": 9, "speed_mps": 25}}'
    with pytest.raises(ConfigError, match=r"^body: the key 'speed_mps' appears twice") as info:
        loads_json(text, "body")
    # which object it is, by its path (the new-user trial: "the object of 'speed_mps'" read as
    # if speed_mps held it)
    assert "appears twice in 'throw';" in str(info.value)
    assert loads_json('{"a": {"b": 1}, "c": {"b": 2}}') == {"a": {"b": 1}, "c": {"b": 2}}
    for text, where in [
        ('{"boomerang": {"arms": [{"x": 1}, {"y": 1, "y": 2}]}}', "in 'boomerang.arms[1]';"),
        ('{"a": 1, "a": 2}', "in the top-level object;"),
        ('{"throw": {"s": 1, "s": 2}, "air": {"rho": 1e999}}', "in 'throw';"),
        # the review: the object is found by the repeated key itself, in the pairs as written
        ('{"t": {"a": {"q": 1, "q": 2}, "a": 3}}', "in 't.a';"),
        ('{"a": {"q": 1, "q": 2}, "a": {"r": 1}}', "in 'a';"),
        ('{"": {"a": 1, "a": 2}}', "in \"['']\";"),
    ]:
        with pytest.raises(ConfigError, match="appears twice") as info:
            loads_json(text)
        assert where in str(info.value), str(info.value)


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_a_config_file_with_a_byte_order_mark_is_read(tmp_path, suffix):
    """Windows Notepad saved UTF-8 with a byte-order mark, which tomllib and json refuse."""
    text = "[throw]\nspeed_mps = 21.5\n" if suffix == ".toml" else '{"throw": {"speed_mps": 21.5}}'
    path = tmp_path / f"c{suffix}"
    path.write_bytes(b"\xef\xbb\xbf" + text.encode())
    assert load_config(path).throw.speed_mps == 21.5
    assert loads_json(b"\xef\xbb\xbf" + b'{"a": 1}') == {"a": 1}


@pytest.mark.parametrize(("text", "value"), [(".5", 0.5), ("5.", 5.0), ("05", 5.0), ("+.5", 0.5)])
def test_a_set_value_written_as_people_write_numbers_is_a_number(text, value):
    """TOML does not read ".5", "5." or "05", so --set handed them on as text, which the config
    now refuses (the review of 2026-12-25); float() reads them."""
    assert parse_value(text) == value
    changed = boomsim.override(boomsim.default_config(), {"throw.spin_hz": parse_value(text)})
    assert changed.throw.spin_hz == value
    assert parse_value("1,5") == "1,5" and parse_value("0.5.1") == "0.5.1"  # still text


@pytest.mark.parametrize(
    ("value", "words"),
    [
        ("1e999", "expected a finite number, got 1e999 (beyond a double's range)"),
        ("12,5", "expected a number with a decimal point (12.5), got 12,5"),
        (["1e999", 0.0, 0.0], "expected a finite number, got 1e999"),
        ("abc", "expected a number such as 20 or 0.5, got text"),
    ],
)
def test_text_for_a_number_says_what_is_wrong_with_it(value, words):
    """The web trial: the page sends a field as typed, and 1e999 (too large) or 12,5 (a decimal
    comma) were both "got text"."""
    key = "air.wind_mps" if isinstance(value, list) else "throw.speed_mps"
    with pytest.raises(ConfigError, match=re.escape(words)):
        boomsim.override(boomsim.default_config(), {key: value})


def test_one_fault_of_every_arm_is_said_once():
    """A value refused for every arm (``--set 'boomerang.arms[*].coning_deg=99'``) is one part
    and "the same for" the other arms (the new-user trial: the part three times on one line);
    two different faults stay two parts. Oracle: the schema's own words, counted."""
    from boomsim.studies._keys import expanded_boomerang

    preset = {"boomerang.preset": "sport-triblader"}
    table = expanded_boomerang(boomsim.override(boomsim.default_config(), preset))
    for arm in table["arms"]:
        arm["coning_deg"] = 99.0
    changes = {f"boomerang.{k}": v for k, v in table.items()}
    with pytest.raises(ConfigError) as info:
        boomsim.override(boomsim.default_config(), changes)
    text = info.value.brief
    assert text.count("Input should be less than or equal to 45") == 1, text
    assert text.endswith(" (the same for boomerang.arms[1] and boomerang.arms[2])"), text
    # the message keeps one part per arm: the web API marks each arm's field
    assert str(info.value).count("Input should be less than or equal to 45") == 3
    table["arms"][2]["coning_deg"] = -99.0  # another fault: its own part
    with pytest.raises(ConfigError) as info:
        boomsim.override(boomsim.default_config(), {f"boomerang.{k}": v for k, v in table.items()})
    text = info.value.brief
    assert "(the same for boomerang.arms[1]);" in text and "arms[2].coning_deg = -99.0" in text
    # an unknown key and a missing one in every arm too (the review: the allowed keys said
    # "as in" from the second arm on, so the parts differed and were not grouped)
    for arm in table["arms"]:
        arm["coning_deg"] = 0.0
        arm["foo"] = 1
        del arm["length_m"]
    with pytest.raises(ConfigError) as info:
        boomsim.override(boomsim.default_config(), {f"boomerang.{k}": v for k, v in table.items()})
    text = info.value.brief
    assert text.count("(the same for boomerang.arms[1] and boomerang.arms[2])") == 2, text
    assert text.count("unknown key") == 1 and text.count("missing") == 1, text
