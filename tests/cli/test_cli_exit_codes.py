"""Exit statuses that tell the truth (issue 19, part 2, item 6, the rest of its kind): a flight
the integrator gave up on is a failed result, exit 1 (README: the command ran, its result is a
failure), its files written all the same; a flight that simply does not return is a result.

Oracle: the end reasons of models/common.py (GAVE_UP: max_steps, solver_failure) and the README.
"""

from __future__ import annotations

import json

from typer.testing import CliRunner

from boomsim.cli import app

GIVES_UP = [
    "--set",
    "solver.max_steps=100",
    "--set",
    "solver.rtol=1e-12",
    "--set",
    "solver.atol=1e-12",
]


def test_fly_that_the_solver_gives_up_on_exits_1(tmp_path):
    args = ["fly", "--no-plots", "--json", "--out", str(tmp_path / "o"), *GIVES_UP]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 1, result.output
    assert json.loads(result.stdout)["end_reason"] == "max_steps"
    assert (tmp_path / "o" / "flight.csv").is_file()
    warnings = [line for line in result.stderr.splitlines() if line.startswith("warning: ")]
    assert len(warnings) == 1 and "solver.max_steps" in warnings[0], result.stderr


def test_fly_that_does_not_return_is_a_result(tmp_path):
    args = ["fly", "--no-plots", "--out", str(tmp_path / "o"), "--set", "solver.max_time_s=0.5"]
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 0, result.output


def test_a_sweep_the_solver_gives_up_on_entirely_exits_1(tmp_path):
    args = ["sweep", "--vary", "throw.speed_mps=18,22", "--out", str(tmp_path / "s.parquet")]
    result = CliRunner().invoke(app, [*args, *GIVES_UP])
    assert result.exit_code == 1, result.output
    assert "every case failed (2)" in result.stderr and "solver gave up on 2" in result.stderr
