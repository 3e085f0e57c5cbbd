"""The TOML a person edits (``dump_toml``, ``assess --out``, ``best.toml``, ``from-outline``):
the same document as the config, its arrays inline. Oracle: ``tomllib`` reading it back equals
the config's ``to_dict()`` for every preset, an imported outline with added masses and wind, and
the default; the example's outline fits on few lines (``tomli_w`` gave one number a line)."""

import json
import tomllib
from pathlib import Path

import pytest
import tomli_w

import boomsim
from boomsim._toml import toml_text
from boomsim.config import config_from_dict, dump_toml, load_config
from boomsim.presets import presets

EXAMPLE = Path(__file__).parents[2] / "examples" / "classic-two-blader.toml"


def _configs():
    base = boomsim.default_config()
    out = {"default": base, "example": load_config(EXAMPLE)}
    out |= {name: boomsim.override(base, {"boomerang.preset": name}) for name in presets()}
    out["example, masses and wind"] = boomsim.override(
        out["example"],
        {
            "boomerang.masses": [
                {"mass_kg": 0.005, "position_m": [0.1, 0.0], "label": 'tip "weight" [1]'}
            ],
            "air.wind_mps": [1.0, -0.5, 0.0],
            "section.name": "vassberg-2012",
        },
    )
    return out


def _typed(data) -> str:
    """The tree as JSON: ``3`` and ``3.0`` differ here, as they do not in ``==``."""
    return json.dumps(data, sort_keys=True)


@pytest.mark.parametrize("name", list(_configs()))
def test_the_text_reads_back_as_the_config(name):
    config = _configs()[name]
    text = dump_toml(config)
    assert _typed(tomllib.loads(text)) == _typed(config.to_dict())
    assert config_from_dict(tomllib.loads(text)) == config


@pytest.mark.parametrize(
    "data",
    [
        {"b": {"arms": [{"len": 1.0, "sec": {"x": 1, "y": [1.0, 2.0]}}, {"len": 2}]}},
        {"a": {"rows": [[], [1.0]], "e": [], "s": 'a "quote", \\ and \n', "on": [True, False]}},
        {"version": 1, "t": {"my key": [1, 2], "dotted.name": 3}, "x y": {"z": 1}},
        {"t": {"deep": {"deeper": {"v": [1.5, 2]}}}, "u": {}},
        {"t": {"mixed": [1, "a"], "ints": [1, 2, 3], "tiny": [1.0, 2.5e-300, -0.0]}},
        {"t": {"rows": [[0.123456789012345678] * 40, [1e300] * 3]}},
    ],
)
def test_any_tree_of_tables_reads_back_with_its_types(data):
    # the review: a sub-table of an array entry, an empty row, keys to quote, a top-level scalar
    text = toml_text(data)
    assert _typed(tomllib.loads(text)) == _typed(data)
    assert max(len(line) for line in text.splitlines()) <= 100


def test_an_outline_is_a_few_lines_not_one_a_number():
    config = load_config(EXAMPLE)
    compact, spread = dump_toml(config), tomli_w.dumps(config.to_dict())
    points = sum(len(ring) for ring in config.boomerang.outline_m)
    assert len(spread.splitlines()) > 2 * points  # a line per coordinate, and per bracket
    lines = compact.splitlines()
    start = lines.index("outline_m = [")
    block = lines[start : lines.index("]", start) + 1]
    assert len(block) <= points / 3 + 2  # three or more points a line
    assert len(lines) < len(spread.splitlines()) / 3
    assert max(len(line) for line in lines) <= 100
