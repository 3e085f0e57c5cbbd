"""Fuzzing the command line in-process (``typer.testing.CliRunner``) with hostile config files
and ``--set`` items (issue 12, item 11).

Oracle: the CLI's contract — exit 0 or 2, never a traceback or exit 70 (a bug), and every error
one ``error:`` line naming the field, the file or the option. Cost: the fuzzed config is flown
only when valid, and then for at most ``solver.max_time_s = 0.05`` s (a ``--set`` after the
file), without plots, so 2,000 examples stay within seconds of CPU.
"""

from __future__ import annotations

import os

import tomli_w
import typer
from _fuzz_strategies import (
    HUGE_LITERALS,
    KEYS,
    ODD_CHARS,
    TABLES,
    config_trees,
    huge_number_trees,
    names_a_field,
    with_huge_number,
)
from click.testing import CliRunner
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from boomsim.cli import app

FUZZ = settings(
    max_examples=int(os.environ.get("BOOMSIM_FUZZ_EXAMPLES", "2000")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
    database=None,
)
RUNNER = CliRunner()
#: The click command, built once: typer's runner rebuilds it on every call (20 ms, 10x the cost
#: of a rejected config).
COMMAND = typer.main.get_command(app)
FAST = ["--set", "solver.max_time_s=0.05", "--set", "model.name=paper"]

DOTTED = st.one_of(
    st.sampled_from([f"{t}.{k}" for t in TABLES for k in KEYS[t]]),
    st.text(st.sampled_from(ODD_CHARS), max_size=15),
)
SET_VALUE = st.one_of(
    st.sampled_from(["true", "1e999", "-0.0", "nan", "[1,2]", "{a=1}", "[/x]", ":smile:", ""]),
    st.text(st.sampled_from(ODD_CHARS), max_size=15),
    st.integers(10, 1500).map(lambda d: "[" * d + "]" * d),
    HUGE_LITERALS,  # a 5000-digit number, 1e999 (issue 19, part 2, item 3)
)


def _toml(tree) -> str:
    try:
        return tomli_w.dumps(tree) if isinstance(tree, dict) else ""
    except (TypeError, ValueError, RecursionError):
        return ""


@FUZZ
@given(
    tree=st.one_of(config_trees(surrogates=False, nan=True, deep=False), huge_number_trees()),
    sets=st.lists(st.tuples(DOTTED, SET_VALUE), max_size=2),
    huge=HUGE_LITERALS,
)
def test_fuzz_cli_fly(tree, sets, huge, tmp_path_factory):
    base = tmp_path_factory.getbasetemp()
    path = base / "fuzz.toml"
    path.write_text(with_huge_number(_toml(tree), huge), encoding="utf-8")
    args = ["fly", str(path), "--no-plots", "--json", "--out", str(base / "out")]
    for key, value in sets:
        args += ["--set", f"{key}={value}"]
    result = RUNNER.invoke(COMMAND, args + FAST)
    assert result.exit_code in (0, 1, 2), (args, result.output)
    assert "Traceback" not in result.output
    if result.exit_code == 1:  # a flight the solver gave up on (max_steps, solver_failure)
        assert "warning: the solver gave up" in result.stderr, result.stderr
    if result.exit_code == 2:
        lines = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
        assert len(lines) == 1, result.stderr
        message = lines[0].removeprefix("error: ")
        assert names_a_field(message, str(path)) or message.startswith("--set "), message
