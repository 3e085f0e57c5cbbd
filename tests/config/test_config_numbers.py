"""Numbers a config text may hold (issue 19, part 2, item 3): bounded, finite, and named.

Oracle: Python's own limits — an int of more than 4,300 digits cannot even be read
(``int(str)`` raises), and a float literal past 1.8e308 reads as ``inf``. Every such number is
refused as a :class:`ConfigError` that names its dotted key, the number (cut short) and the
bound, whether it comes from JSON, TOML, a ``--set`` value or a Python dict.
"""

from __future__ import annotations

import pytest

from boomsim.config import (
    MAX_NUMBER_DIGITS,
    ConfigError,
    config_from_dict,
    load_config,
    loads_json,
    loads_toml,
    parse_value,
)

HUGE = "1" * 5000  # written where a case has "@"


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ('{"throw": {"speed_mps": @}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": -@}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": 0.@}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": 1e999}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": -1e999}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": NaN}}', "throw.speed_mps"),
        ('{"throw": {"speed_mps": Infinity}}', "throw.speed_mps"),
        ('{"air": {"wind_mps": [0, @, 0]}}', "air.wind_mps[1]"),
        (HUGE, "body"),
    ],
)
def test_json_numbers_are_bounded_and_name_their_key(text, key):
    with pytest.raises(ConfigError) as info:
        loads_json(text.replace("@", HUGE), "body")
    message = str(info.value)
    assert message.startswith(f"{key} = "), message
    assert len(message) < 300 and "\n" not in message
    assert "digits" in message or "finite" in message


def test_json_numbers_within_the_bound_read_as_numbers():
    digits = "1" * MAX_NUMBER_DIGITS
    fraction = "0." + digits[1:]  # the leading 0 is a digit
    assert loads_json(f'{{"a": {digits}, "b": {fraction}, "c": 1e300}}') == {
        "a": int(digits),
        "b": float(fraction),
        "c": 1e300,
    }


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("[throw]\nspeed_mps = @\n", "throw.speed_mps"),
        ("[throw]\nspeed_mps = " + "1" * 200 + "\n", "throw.speed_mps"),
        ("throw.speed_mps = @\n", "throw.speed_mps"),
        ("[air]\nwind_mps = [0, @, 0]\n", "air.wind_mps[1]"),
        ("[throw]\nspeed_mps = 1e999\n", "throw.speed_mps"),
        ("[throw]\nspeed_mps = 0.@\n", "throw.speed_mps"),
    ],
)
def test_toml_numbers_are_bounded_and_name_their_key(text, key):
    with pytest.raises(ConfigError) as info:
        loads_toml(text.replace("@", HUGE), "config.toml")
    message = str(info.value)
    assert message.startswith(f"{key} = "), message
    assert len(message) < 300


def test_a_huge_number_in_a_toml_file_names_its_key(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text(f"[throw]\nspeed_mps = {HUGE}\n")
    with pytest.raises(ConfigError, match=r"^throw\.speed_mps = "):
        load_config(path)


def test_a_huge_set_value_names_its_option():
    with pytest.raises(ConfigError, match=r"^--set throw\.speed_mps = .*digits"):
        parse_value(HUGE, "--set throw.speed_mps")


def test_a_huge_python_int_names_its_key():
    with pytest.raises(ConfigError, match=r"^throw\.speed_mps = .*digits"):
        config_from_dict({"throw": {"speed_mps": 10**5000}})
