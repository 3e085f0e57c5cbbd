"""``--set`` with the entry keys that ``sweep`` and ``optimize`` take (``boomerang.arms[1].
coning_deg``; found by the fresh-user trial of 2026-12-24: ``--set`` refused them, naming the
wrong cause).

Oracle: the config that ``boomsim.studies._keys.set_keys`` builds from the same keys (the one
way the studies set them), and the schema's own bounds.
"""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.cli._common import build_config
from boomsim.config import ConfigError, default_config, override
from boomsim.studies._keys import set_keys


def _preset(name="paper-v120"):
    return override(default_config(), {"boomerang.preset": name})


def test_an_arm_key_sets_that_arm_only():
    config = build_config(None, sets=["boomerang.arms[1].coning_deg=3"], preset="paper-v120")
    assert config == set_keys(_preset(), {"boomerang.arms[1].coning_deg": 3.0})
    arms = config.boomerang.arms
    assert [arm.coning_deg for arm in arms] == [0.0, 3.0]


def test_every_arm_and_a_plain_key_together():
    config = build_config(
        None,
        sets=["boomerang.arms[*].tip_pitch_deg=2", "throw.spin_hz=12"],
        preset="triblader-98g",
    )
    assert [arm.tip_pitch_deg for arm in config.boomerang.arms] == [2.0, 2.0, 2.0]
    assert config.throw.spin_hz == 12.0


@pytest.mark.parametrize(
    ("item", "message"),
    [
        ("boomerang.arms[5].coning_deg=3", r"the config has 2 arms \(index 0 to 1"),
        ("boomerang.arms[1].coning=3", r"unknown key of boomerang.arms \(allowed: length_m"),
        ("boomerang.arms[1].coning_deg=abc", r"= 'abc': expected a number"),
        ("boomerang.arms[1].coning_deg=true", r"= true: expected a number"),
        ("boomerang.arms[1].coning_deg=89", r"allowed range \[-45, 45\]"),
    ],
)
def test_a_bad_entry_key_or_value_is_named(item, message):
    with pytest.raises(ConfigError, match=message):
        build_config(None, sets=[item], preset="paper-v120")


def test_the_command_line_flies_it_and_says_what_is_wrong(tmp_path):
    good = ["fly", "--no-plots", "--preset", "paper-v120", "--out", str(tmp_path / "o")]
    result = CliRunner().invoke(app, [*good, "--set", "boomerang.arms[1].coning_deg=3"])
    assert result.exit_code == 0, result.output
    bad = CliRunner().invoke(app, [*good, "--set", "boomerang.arms[9].coning_deg=3"])
    assert bad.exit_code == 2
    assert bad.stderr.startswith("error: boomerang.arms[9].coning_deg (arm 10): the config has 2")
    assert "Traceback" not in bad.output


def test_the_keys_apply_in_the_order_given_and_the_last_wins():
    """The review of 2026-12-24: entry keys were applied after every plain key, and a repeated
    entry key kept its first place."""
    config = build_config(
        None,
        sets=[
            "boomerang.arms[0].coning_deg=2",
            "boomerang.arms[*].coning_deg=1",
            "boomerang.arms[0].coning_deg=3",
        ],
        preset="paper-v120",
    )
    assert [arm.coning_deg for arm in config.boomerang.arms] == [3.0, 1.0]
    # a later preset replaces the arms bent before it: it is the boomerang flown
    later = build_config(
        None,
        sets=["boomerang.arms[0].coning_deg=3", "boomerang.preset=triblader-98g"],
        preset="paper-v120",
    )
    assert later.boomerang.preset == "triblader-98g" and later.boomerang.arms is None


def test_the_bent_arm_reaches_the_command(tmp_path):
    """Not only exit 0: the planform the command reports has arm 2 coned 3° (its own table)."""
    args = ["planform", "show", "--preset", "paper-v120", "--json"]
    flat = json.loads(CliRunner().invoke(app, args).stdout)
    bent = json.loads(
        CliRunner().invoke(app, [*args, "--set", "boomerang.arms[1].coning_deg=3"]).stdout
    )
    assert flat != bent
    assert flat["mass_kg"] == bent["mass_kg"]  # the same boomerang, one arm bent


def test_an_arms_own_section_is_set_as_text_and_checked_by_its_schema(tmp_path):
    """An arm's ``section`` is text (the new-user trial of 2026-12-25: ``--set
    'boomerang.arms[0].section=naca0012'`` was refused as "not a number to vary", though the
    README says each arm may fly its own section). Oracle: the arm table written out by hand
    with that section; a section the schema refuses, and a number, are named as it names them."""
    from boomsim.studies._keys import expanded_boomerang

    config = build_config(None, sets=["boomerang.arms[0].section=naca0012"], preset="paper-v120")
    table = expanded_boomerang(_preset())
    table["arms"][0]["section"] = "naca0012"
    by_hand = override(_preset(), {f"boomerang.{k}": v for k, v in table.items()})
    assert config == by_hand
    assert [arm.section for arm in config.boomerang.arms] == ["naca0012", None]
    bad = ["fly", "--preset", "paper-v120", "--model", "bet", "--no-plots", "--out", str(tmp_path)]
    # a section is built when the 6-DOF model flies
    result = CliRunner().invoke(app, [*bad, "--set", "boomerang.arms[0].section=nosuch"])
    assert result.exit_code == 2, result.output
    assert "section (arm 1) = 'nosuch': section: 'nosuch' is neither a preset" in result.stderr
    with pytest.raises(ConfigError, match=r"arms\[0\]\.section = 3: Input should be text"):
        build_config(None, sets=["boomerang.arms[0].section=3"], preset="paper-v120")
    # the studies still vary numbers only: a text key is not a number to vary
    from boomsim.studies._keys import key_spec

    with pytest.raises(ConfigError, match="not a number to vary"):
        key_spec("boomerang.arms[0].section", _preset())
