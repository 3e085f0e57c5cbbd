"""`boomsim fit`: the table or JSON on stdout, the fitted TOML flies, a bad track is one line.

Oracle of the worked example: the shipped track was flown by boomsim with the values in its first
comment line (23.5 m/s, 11.5 rev/s, 72°, frame 4 m, −2.5 m, 35°) and 3 cm noise.
"""

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from boomsim.cli import app

runner = CliRunner()
EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "tracks" / "paper_ground.csv"
TRUTH = {
    "throw.speed_mps": 23.5,
    "throw.spin_hz": 11.5,
    "throw.launch_angle_deg": 72.0,
    "frame.x0_m": 4.0,
    "frame.y0_m": -2.5,
    "frame.heading_deg": 35.0,
}


def test_fit_of_the_shipped_example_json_files_and_fly(tmp_path):
    result = runner.invoke(app, ["fit", str(EXAMPLE), "--json", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert {"fitted", "stderr", "rms_m", "n_points", "converged", "message"} <= set(data)
    assert {"correlation", "dof", "warnings"} <= set(data)
    assert data["converged"] is True and data["n_points"] == 300 and data["dof"] == 594
    for key, value in TRUTH.items():
        assert abs(data["fitted"][key] - value) < 3 * data["stderr"][key], key
    assert data["rms_m"] == pytest.approx(0.03 * 2**0.5, rel=0.15)  # 2-D noise of 3 cm
    names = {p.name for p in tmp_path.iterdir()}
    assert {"fitted.toml", "fit.json", "fit_residuals.csv", "fit_top.png"} <= names
    assert {"fit_side.png", "fit_residuals.png"} <= names
    fly = runner.invoke(
        app,
        [
            "fly",
            str(tmp_path / "fitted.toml"),
            "--json",
            "--no-plots",
            "--out",
            str(tmp_path / "fly"),
        ],
    )
    assert fly.exit_code == 0, fly.output
    assert json.loads(fly.stdout)["returned"] is True


def test_table_output_names_every_free_value(tmp_path):
    args = ["fit", str(EXAMPLE), "--free", "throw.speed_mps,throw.launch_angle_deg"]
    # the spin held at the track's own (11.5 rev/s): held at the default 10 the residuals are
    # 4x the noise, no fit (exit 1, issue 19 part 2 item 6)
    args += ["--set", "throw.spin_hz=11.5"]
    result = runner.invoke(
        app, [*args, "--frame", "heading_deg=35", "--no-plots", "--out", str(tmp_path)]
    )
    assert result.exit_code == 0, result.output
    for key in ("throw.speed_mps", "throw.launch_angle_deg", "frame.x0_m", "frame.y0_m"):
        assert key in result.stdout
    assert "frame.heading_deg" not in result.stdout  # fixed by --frame
    assert "converged" in result.stdout  # the verdict is a result (README: stdout)
    assert f"wrote: {tmp_path / 'fitted.toml'}" in result.stderr  # as every command names files
    assert "fly it: boomsim fly" in result.stderr
    held = [a if a != "throw.spin_hz=11.5" else "throw.spin_hz=10" for a in args]
    no_fit = runner.invoke(app, [*held, "--no-plots", "--out", str(tmp_path / "no")])
    assert no_fit.exit_code == 1 and "no fit" in no_fit.stdout
    assert "fly it" not in no_fit.stderr  # no throw to fly (a thrower's trial)


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ("t_s,x_m,y_m\n0,0,0\n0.1,1,0\n0.2,2,0\n", "3 samples, a fit needs at least 5"),
        ("t_s,x_m,y_m\n" + "".join(f"{i / 10},{i * 1000},0\n" for i in range(8)), "millimetres"),
        ("t_s,x_m,y_m\n0,0,0\n0.1,nan,0\n0.2,2,0\n0.3,3,0\n0.4,4,0\n", "x_m in row 2"),
        ("t_s,x_m,y_m\n0,0,0\n0.2,1,0\n0.1,2,0\n0.3,3,0\n0.4,4,0\n", "must increase strictly"),
    ],
)
def test_a_bad_track_is_one_line_and_exit_2(tmp_path, content, match):
    path = tmp_path / "[bold]track.csv"  # user text: shown as typed, never as markup
    path.write_text(content)
    result = runner.invoke(app, ["fit", str(path), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.output
    assert match in result.stderr.replace("\n", "")
    assert "[bold]track.csv" in result.stderr
    assert not (tmp_path / "out").exists()  # nothing half-written


def test_bad_options_are_one_line(tmp_path):
    for extra, match in (
        (["--free", "throw.heading_deg"], "frame.heading_deg"),
        (["--frame", "heading"], "expected 'throw' or key=value"),
        (["--loss", "l3"], "loss = 'l3'"),
    ):
        result = runner.invoke(app, ["fit", str(EXAMPLE), *extra, "--out", str(tmp_path)])
        assert result.exit_code == 2, result.output
        assert match in result.stderr.replace("\n", "") and "Traceback" not in result.output


def test_markup_in_the_keys_is_text_not_a_crash(tmp_path):
    """The status line repeats the user's --free keys: rich's spinner parsed them as markup and
    a closing tag crashed the command (exit 70; the review of 2026-12-24)."""
    result = runner.invoke(
        app, ["fit", str(EXAMPLE), "--free", "[/x]", "--no-plots", "--out", str(tmp_path)]
    )
    assert result.exit_code == 2, result.output
    assert result.stderr.startswith("error: [/x]: keys are <table>.<key>")


def test_a_failure_while_writing_leaves_no_file(tmp_path, monkeypatch):
    """A full disk had left fit.json cut short beside a whole fitted.toml (a hostile-input
    trial): the files are staged and moved in together, or none is."""
    from boomsim.studies._fit_result import FitResult

    def full_disk(self, out_dir):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(FitResult, "plot", full_disk)
    out = tmp_path / "fit"
    result = runner.invoke(app, ["fit", str(EXAMPLE), "--out", str(out)])
    assert result.exit_code != 0
    assert "no space left on device" in result.output and "Traceback" not in result.output
    assert not out.exists() or list(out.iterdir()) == []


def test_an_option_given_twice_and_a_free_key_given_twice_are_refused(tmp_path):
    """A thrower's trial: ``--free x --free y`` fitted y alone, ``--free x,x`` fitted x once
    (the web API refused it), ``fly --preset a --preset b`` flew b; all said nothing."""
    track = "examples/tracks/paper_ground.csv"
    twice = runner.invoke(
        app, ["fit", track, "--free", "throw.speed_mps", "--free", "throw.spin_hz"]
    )
    assert twice.exit_code == 2
    assert "error: --free is given twice; give it once" in twice.stderr
    dup = runner.invoke(
        app,
        [
            "fit",
            track,
            "--free",
            "throw.speed_mps,throw.speed_mps",
            "--no-plots",
            "--out",
            str(tmp_path),
        ],
    )
    assert dup.exit_code == 2
    assert "'throw.speed_mps' is given twice in the free keys" in dup.stderr
    fly = runner.invoke(app, ["fly", "--preset", "paper-v120", "--preset=azuma-120", "--no-plots"])
    assert fly.exit_code == 2 and "--preset is given twice" in fly.stderr
    kept = runner.invoke(
        app,
        [
            "fly",
            "--set",
            "throw.speed_mps=21",
            "--set",
            "throw.spin_hz=9",
            "--no-plots",
            "--out",
            str(tmp_path / "f"),
        ],
    )
    assert kept.exit_code == 0, kept.output  # the options that collect take each one
