"""The command line's contract with a user (issue 12): text is never markup, exit codes tell the
truth, outputs are whole and named.

Oracles: what the user typed, repeated verbatim; the documented exit statuses (0 done, 1 failed
result, 2 bad input, 70 bug, 130 interrupted); the folder's listing after the command.
"""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from boomsim.cli import app

SHORT = ["--set", "solver.max_time_s=0.3"]


def run(*args: str):
    return CliRunner().invoke(app, list(args))


# ---------------------------------------------------------------------------------------------
# 1. User text is never rich markup


@pytest.mark.parametrize("typed", ["[/x]", "[left]", ":smile:", "[bold red]x[/]"])
def test_user_text_in_errors_is_printed_verbatim(typed):
    result = run("fly", "--set", f"throw.handedness={typed}", "--no-plots")
    assert result.exit_code == 2, result.output
    assert f"throw.handedness = '{typed}'" in result.stderr
    assert "Traceback" not in result.output and "😄" not in result.output


def test_a_file_name_with_markup_is_printed_verbatim(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("fly", "[bold]missing.toml")
    assert result.exit_code == 2
    assert "config file not found: [bold]missing.toml" in result.stderr


def test_vary_text_is_printed_verbatim():
    result = run("sweep", "--vary", "throw.speed_mps=a:smile:c")
    assert result.exit_code == 2
    assert "throw.speed_mps=a:smile:c" in result.stderr and "😄" not in result.stderr


# ---------------------------------------------------------------------------------------------
# 3. Exit codes that tell the truth


def test_a_sweep_where_every_case_failed_exits_1_with_the_reason(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    # valid alone, not with solver.max_time_s = 0.3: 3e6 and 1.5e6 samples (at most 1e6)
    result = run("sweep", "--vary", "solver.output_step_s=1e-7,2e-7", "--no-progress", *SHORT)
    assert result.exit_code == 1, result.output
    assert "every case failed (2)" in result.stderr
    # the two errors differ only in their numbers: one error, both cases (a trial of the CLI
    # found "commonest error (1 case)" where every case had failed alike)
    assert "commonest error (2 cases): solver.output_step_s = 1e-07" in result.stderr


def test_a_sweep_with_some_failures_warns_and_exits_0(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("sweep", "--vary", "solver.output_step_s=0.01,1e-7", "--no-progress", *SHORT)
    assert result.exit_code == 0, result.output
    assert "sweep: 2 cases" in result.stderr  # sized before it starts
    assert "1 of 2 cases failed; commonest error" in result.stderr


def test_a_study_over_the_limit_is_refused_naming_count_and_option(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("sweep", "--vary", "throw.speed_mps=18:22:100000000")
    assert result.exit_code == 2
    assert "100,000,000 cases" in result.stderr and "--max-cases" in result.stderr
    assert list(tmp_path.iterdir()) == []
    result = run(
        "montecarlo", "--disperse", "throw.speed_mps=normal(20,1)", "--n", "50", "--max-cases", "10"
    )
    assert result.exit_code == 2 and "50 cases, over the limit of 10" in result.stderr


@pytest.mark.parametrize(
    "args,named",
    [
        (["figures", "--only", "22-13"], "--only '22-13'"),
        (["figures", "--only", "x"], "--only 'x'"),
        (["tune", "--target", "-1"], "--target -1"),
        (["montecarlo", "--disperse", "throw.speed_mps=normal(20,1)", "--seed", "-1"], "--seed -1"),
        (["fly", "--set", "air.wind_mps=[1,2]"], "3 components"),
        (["fly", "--known-throw"], "--known-throw needs --preset"),
    ],
)
def test_bad_options_exit_2_naming_the_option(args, named):
    result = run(*args)
    assert result.exit_code == 2, result.output
    assert named in result.stderr


def test_an_interrupted_study_says_that_rerunning_resumes(tmp_path, monkeypatch):
    import boomsim.studies

    def interrupted(*args, progress=None, **kwargs):
        progress(0, 4)
        raise KeyboardInterrupt

    monkeypatch.setattr(boomsim.studies, "sweep", interrupted)
    monkeypatch.chdir(tmp_path)
    result = run("sweep", "--vary", "throw.speed_mps=18:22:4", "--no-progress")
    assert result.exit_code == 130
    assert "interrupted after 0 of 4 cases" in result.stderr
    assert "rerun the same command to resume" in result.stderr


def test_a_bug_is_one_line_exit_70_without_traceback(monkeypatch, tmp_path):
    import importlib

    def broken(config):
        raise RuntimeError("kernel exploded")

    monkeypatch.setattr(importlib.import_module("boomsim.simulate"), "simulate", broken)
    monkeypatch.chdir(tmp_path)
    result = run("fly", "--no-plots")
    assert result.exit_code == 70
    assert "internal error: kernel exploded" in result.stderr
    assert "RuntimeError" not in result.stderr  # never a class name (issue 19 part 2 item 7)
    assert "Traceback" not in result.output


# ---------------------------------------------------------------------------------------------
# 5. Outputs whole or not at all, every file named


def test_fly_names_every_file_it_writes(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("fly", "--out", "o", "--json", *SHORT)
    assert result.exit_code == 0, result.output
    written = result.stderr.split("wrote: ", 1)[1].strip().split(", ")
    assert sorted(written) == sorted(f"o/{p.name}" for p in (tmp_path / "o").iterdir())
    assert {"o/flight.csv", "o/flight.json", "o/theta.png"} <= set(written)


def test_fly_that_fails_while_writing_leaves_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "o" / "theta.png").mkdir(parents=True)
    result = run("fly", "--out", "o", *SHORT)
    assert result.exit_code == 2
    assert "o/theta.png: is a folder" in result.stderr
    assert [p.name for p in (tmp_path / "o").iterdir()] == ["theta.png"]


# ---------------------------------------------------------------------------------------------
# 7. The 6-DOF model on the default throw says why it ended at once


def test_bet_on_the_default_throw_gets_a_hint(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("fly", "--model", "bet", "--no-plots")
    assert result.exit_code == 0
    assert "without returning" in result.stderr
    assert "--preset paper-v120 --known-throw" in result.stderr


def test_a_sweep_counts_a_case_the_solver_gave_up_on_as_failed_everywhere(tmp_path, monkeypatch):
    """stdout said "0 failed" and the JSON "errors": 0 while the warning said "1 of 2 cases
    failed; the solver gave up" (the new-user trial of 2026-12-25). Oracle: the table's own
    end_reason."""
    import json

    import pandas as pd

    monkeypatch.chdir(tmp_path)
    result = run("sweep", "--vary", "throw.spin_hz=0.03,10", "--no-progress", "--json")
    assert result.exit_code == 0, result.output
    table = pd.read_parquet(tmp_path / "sweep.parquet")
    gave_up = int(table["end_reason"].isin(["max_steps", "solver_failure"]).sum())
    assert gave_up == 1
    info = json.loads(result.stdout)
    assert (info["errors"], info["gave_up"], info["failed"]) == (0, 1, 1)
    assert "1 of 2 cases failed" in result.stderr and "solver gave up on 1" in result.stderr


def test_a_study_refused_before_its_first_case_leaves_no_empty_progress_bar(tmp_path, monkeypatch):
    """A different study on an existing --out drew "0/?" before its refusal (the new-user trial
    of 2026-12-25)."""
    import boomsim
    from boomsim.studies._store import PartStore, fingerprint

    monkeypatch.chdir(tmp_path)
    base = boomsim.default_config().to_dict()
    store = PartStore("sweep.parquet", fingerprint("sweep", base, [{}]), "sweep", 1)
    store.open()
    store.close()
    (tmp_path / "sweep.parquet.parts" / "part-000000000-1.parquet").touch()  # unfinished work
    result = run("sweep", "--vary", "throw.spin_hz=9,10", *SHORT)
    assert result.exit_code == 2
    assert "holds the parts of a different, unfinished study" in result.stderr
    assert "0/?" not in result.stderr


@pytest.mark.parametrize("json_out", [False, True])
def test_a_monte_carlo_where_every_throw_failed_exits_1_with_json_too(
    tmp_path, monkeypatch, json_out
):
    """With --json it printed the numbers and exited 0 (the review of 2026-12-25), where
    docs/studies.md says 1 when every case failed."""
    monkeypatch.chdir(tmp_path)
    # each draw valid alone, not with solver.max_time_s = 0.3 (over 1e6 samples): every case fails
    args = ["montecarlo", "--disperse", "solver.output_step_s=uniform(1e-7, 2e-7)", "--n", "3"]
    args += ["--no-progress", *SHORT]
    result = run(*args, *(["--json"] if json_out else []))
    assert result.exit_code == 1, result.output
    assert "every case failed (3)" in result.stderr


@pytest.mark.parametrize(
    ("args", "words"),
    [
        (["optimize", "--vary", "throw.spin_hz=8:12", "--objective", "accuracy", "--budget", "0"],
         "Invalid value for '--budget'"),
        (["assess", "--n", "0"], "Invalid value for '--n'"),
        (["fly", "--bogus"], "No such option: --bogus"),
        (["fly", "a.toml", "b.toml"], "unexpected extra argument"),
    ],
)  # fmt: skip
def test_a_mistyped_option_is_one_error_line_and_exit_2(args, words):
    """A new user's trial: click's usage block (Usage:, Try …, a blank line, Error: …) where
    every other bad input is one ``error:`` line (README, "Command line")."""
    result = CliRunner().invoke(app, args)
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and words in lines[0], lines
    assert f"(boomsim {args[0]} --help lists the options)" in lines[0]


def test_no_command_still_prints_the_help():
    result = CliRunner().invoke(app, [])
    assert "Usage: boomsim" in result.output and "fly" in result.output


def test_the_one_line_usage_error_is_this_command_lines_alone():
    """The one-line usage error comes from boomsim's command group (``cli._Group``), not from a
    patch of click's or typer's classes: importing boomsim's command line leaves another click
    program's usage block as click prints it (the last closing note: the patch was process-wide)."""
    import click
    import typer._click.exceptions as vendored

    import boomsim.cli  # noqa: F401

    for cls in (click.exceptions.UsageError, vendored.UsageError):
        assert not cls.show.__module__.startswith("boomsim"), cls

    @click.command()
    def other() -> None:
        """Another program in the same process."""

    from click.testing import CliRunner as ClickRunner

    result = ClickRunner().invoke(other, ["--bogus"])
    assert result.exit_code == 2
    assert "Usage: other" in result.output and "Error: No such option" in result.output


def test_an_embedded_caller_still_gets_a_usage_error():
    """``app([...], standalone_mode=False)`` raises the usage error of the click typer runs on,
    as before the one-line form (the review), with the one line as its message."""
    import importlib

    vendored = importlib.import_module("typer._click.exceptions")
    with pytest.raises(vendored.UsageError) as caught:
        app(["fly", "--bogus"], prog_name="boomsim", standalone_mode=False)
    assert caught.value.exit_code == 2
    assert "No such option: --bogus" in caught.value.format_message()
    assert "(boomsim fly --help lists the options)" in caught.value.format_message()


def test_tune_says_a_tuned_throw_beyond_a_throwers_hand():
    """A thrower's trial: tune answered 21.2 rev/s without the note fly gives such a throw.
    Oracle: assess's envelope (spin 5–15 rev/s), which the bounds here lie beyond."""
    result = run(
        "tune",
        "--free",
        "throw.spin_hz",
        "--bounds",
        "throw.spin_hz=16:25",
        "--json",
        "--no-progress",
    )
    assert "outside a human thrower's envelope" in result.stderr
    assert "(a thrower's 5–15 rev/s)" in result.stderr


def test_assess_of_a_preset_names_the_options_of_its_known_return(capsys):
    """A thrower's trial: ``fly --known-throw`` of sport-twoblader came back, ``assess`` said
    it does not, with no word that the known return flies Vassberg's section. Oracle: the
    preset's own KNOWN_RETURN_MODEL, said as --set takes it, and nothing once it is set."""
    import boomsim
    from boomsim.cli import assess as cli_assess
    from boomsim.presets import KNOWN_RETURN_MODEL

    said = []
    for name, options in KNOWN_RETURN_MODEL.items():
        base = boomsim.override(
            boomsim.default_config(), {"boomerang.preset": name, "model.name": "bet"}
        )
        cli_assess._hint_known_return(base)
        said.append(capsys.readouterr().err)
        cli_assess._hint_known_return(boomsim.override(base, options))
        assert capsys.readouterr().err == ""
    assert "assess it with --set section.name=vassberg-2012" in said[-1]
    assert "--set model.finite_span=false" in said[0]


def test_montecarlo_json_names_its_files_as_sweep_json_does(tmp_path):
    """A studies trial: ``montecarlo --json`` wrote its table and plot without the "wrote:"
    line ``sweep --json`` gives (stderr; the JSON on stdout stays parseable)."""
    out = tmp_path / "mc.parquet"
    result = run(
        "montecarlo",
        "--disperse",
        "throw.speed_mps=normal(20,1)",
        "--n",
        "4",
        "--json",
        "--no-progress",
        "--out",
        str(out),
    )
    assert result.exit_code == 0, result.output
    import json

    assert json.loads(result.stdout)["n"] == 4
    assert f"wrote: {out}" in result.stderr
