"""Fuzzing ``load_config`` with hostile TOML and JSON files (issue 12, item 11).

Oracle: the contract of ``boomsim.config`` — for any file, either a valid ``Config`` or a
``ConfigError`` whose message names the field (or the file); never another exception. 2,000
examples per format; nothing is flown, so the whole file costs a few seconds.
"""

from __future__ import annotations

import json
import os

import tomli_w
from _fuzz_strategies import (
    HUGE_LITERALS,
    ODD_CHARS,
    config_trees,
    huge_number_trees,
    names_a_field,
    with_huge_number,
)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from boomsim.config import Config, ConfigError, load_config

FUZZ = settings(
    max_examples=int(os.environ.get("BOOMSIM_FUZZ_EXAMPLES", "2000")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    database=None,
)


def _load(path) -> None:
    try:
        config = load_config(path)
    except ConfigError as exc:
        message = str(exc)
        assert message and "\n" not in message
        assert names_a_field(message, str(path)), message
    else:
        assert isinstance(config, Config)


def _toml_text(tree) -> str | None:
    try:
        return tomli_w.dumps(tree)
    except (TypeError, ValueError, RecursionError):  # not representable in TOML (e.g. nesting)
        return None


#: Deep TOML as text (tomli_w cannot write it): arrays, inline tables and dotted tables.
DEEP_TOML = st.builds(
    lambda depth, form: {
        "array": "[throw]\nx = " + "[" * depth + "]" * depth,
        "inline": "[throw]\nx = " + "{a = " * depth + "1" + "}" * depth,
        "tables": "[" + ".".join(["throw"] * depth) + "]\n",
    }[form],
    st.integers(10, 1500),  # tomllib is quadratic in a dotted key: 5,000 parts cost 145 ms
    st.sampled_from(["array", "inline", "tables"]),
)


@FUZZ
@given(
    tree=st.one_of(config_trees(surrogates=False, deep=False), huge_number_trees()),
    text=st.one_of(
        st.none(), st.none(), st.none(), DEEP_TOML, st.text(st.sampled_from(ODD_CHARS), max_size=40)
    ),
    huge=HUGE_LITERALS,
)
def test_fuzz_toml_files(tree, text, huge, tmp_path_factory):
    path = tmp_path_factory.getbasetemp() / "fuzz.toml"
    if text is None:
        text = with_huge_number(_toml_text(tree) or "", huge)
    path.write_text(text, encoding="utf-8")
    _load(path)


@FUZZ
@given(
    tree=st.one_of(
        config_trees(surrogates=True), st.lists(st.integers(), max_size=2), huge_number_trees()
    ),
    huge=HUGE_LITERALS,
)
def test_fuzz_json_files(tree, huge, tmp_path_factory):
    path = tmp_path_factory.getbasetemp() / "fuzz.json"
    try:
        text = with_huge_number(json.dumps(tree), huge)
    except RecursionError:
        return
    path.write_text(text, encoding="utf-8")
    _load(path)
