"""`boomsim optimize`: JSON on stdout, best.toml that `boomsim fly` re-flies to the reported
value, resume through --resume, exit 1 when no design meets the constraints, one clear line for
bad input. Paper model (a flight ~1 ms): the point is the command, not the physics."""

import json

import pytest
from typer.testing import CliRunner

from boomsim.cli import app

runner = CliRunner()
VARY = ["--vary", "throw.launch_angle_deg=65:80"]


def _optimize(tmp_path, *extra):
    args = ["optimize", *VARY, "--out", str(tmp_path / "run"), "--json", "--no-progress"]
    return runner.invoke(app, [*args, *extra])


def test_optimize_json_best_toml_and_resume(tmp_path):
    result = _optimize(tmp_path, "--objective", "accuracy", "--budget", "30")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["feasible"] is True and data["objective"] == "accuracy"
    assert 65 <= data["values"]["throw.launch_angle_deg"] <= 80
    assert data["metrics"]["miss_distance_m"] == data["value"]
    best = tmp_path / "run" / "best.toml"
    fly = runner.invoke(app, ["fly", str(best), "--json", "--no-plots", "--out", str(tmp_path)])
    assert fly.exit_code == 0, fly.output
    assert json.loads(fly.stdout)["miss_distance_m"] == pytest.approx(data["value"], abs=1e-9)
    for name in ("results.csv", "results.parquet"):
        assert (tmp_path / "run" / name).stat().st_size > 0

    again = _optimize(tmp_path, "--objective", "accuracy", "--budget", "30")
    assert again.exit_code == 2 and "--resume" in again.output
    resumed = _optimize(tmp_path, "--objective", "accuracy", "--budget", "30", "--resume")
    assert resumed.exit_code == 0, resumed.output
    redo = json.loads(resumed.stdout)
    assert redo["flights"] == 0 and redo["resumed"] == data["computed"]
    assert redo["values"] == data["values"]


def test_optimize_table_and_exit_1_when_no_design_meets_the_constraints(tmp_path):
    result = runner.invoke(
        app,
        [
            "optimize",
            *VARY,
            "--objective",
            "time-aloft",
            "--constraint",
            "flight_time_s>100",
            "--budget",
            "10",
            "--out",
            str(tmp_path / "none"),
            "--no-progress",
        ],
    )
    assert result.exit_code == 1, result.output
    assert "no design met the constraints" in result.output
    assert (tmp_path / "none" / "best.toml").exists()  # the nearest design, to look at


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["--vary", "throw.spin_hz=8", "--objective", "mass"], ["KEY=LO:HI"]),
        (["--vary", "throw.spin_hz=-1:8", "--objective", "mass"], ["throw.spin_hz", "(0, 60]"]),
        (["--vary", "throw.spinhz=8:9", "--objective", "mass"], ["unknown key", "spin_hz"]),
        (
            [
                "--vary",
                "boomerang.arms[0].dihedral_deg=0:5",
                "--objective",
                "mass",
                "--preset",
                "triblader-52g",
            ],
            ["boomerang.arms[0].dihedral_deg", "coning_deg"],
        ),
        (["--vary", "throw.spin_hz=8:9", "--objective", "fastest"], ["allowed", "fast-catch"]),
        (
            ["--vary", "throw.spin_hz=8:9", "--objective", "mass", "--constraint", "miss<2"],
            ["unknown key miss", "miss_m"],
        ),
        (["--objective", "mass"], ["--vary"]),
        (["--vary", "throw.spin_hz=8:9"], ["--objective", "catch-rate"]),
    ],
)
def test_bad_input_is_one_clear_line(tmp_path, args, words):
    result = runner.invoke(app, ["optimize", *args, "--out", str(tmp_path / "x")])
    assert result.exit_code == 2, result.output
    line = result.output.strip()
    assert line.startswith("error:") and len(line.splitlines()) == 1, line
    for word in words:
        assert word in line
    assert "Traceback" not in result.output


def test_optimize_scheduler_spelled_as_the_other_studies():
    """`--scheduler ADDRESS` as montecarlo and sweep spell it; `--dask` (the earlier name) is
    the same option."""
    import typer

    commands = typer.main.get_command(app).commands
    opts = {n: next(p.opts for p in commands[n].params if p.name == "scheduler") for n in commands
            if any(p.name == "scheduler" for p in commands[n].params)}  # fmt: skip
    assert opts["optimize"] == ["--scheduler", "--dask"]
    assert {tuple(v[:1]) for v in opts.values()} == {("--scheduler",)}
    assert len(opts) >= 3
