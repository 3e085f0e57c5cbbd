"""`boomsim compare A.toml B.toml`: a row per design, identical files give identical rows, the
model follows the designs, --out writes the plot and the table; one config still compares the
two models. Oracle: the config files themselves (their masses and throws) and `boomsim fly` of
each design alone. No 6-DOF outcome is pinned (that model is being revised): only relations."""

import json

import pandas as pd
import pytest
from typer.testing import CliRunner

from boomsim.cli import app

runner = CliRunner()

LIGHT = """[boomerang]
mass_kg = 0.045

[throw]
launch_angle_deg = 74.0
"""
HEAVY = """[boomerang]
mass_kg = 0.06

[throw]
launch_angle_deg = 72.0
"""


@pytest.fixture
def designs(tmp_path):
    light, heavy = tmp_path / "light.toml", tmp_path / "heavy.toml"
    light.write_text(LIGHT)
    heavy.write_text(HEAVY)
    return light, heavy


def _json(*args):
    result = runner.invoke(app, ["compare", *map(str, args), "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_two_designs_give_a_row_each_that_matches_flying_each_alone(designs, tmp_path):
    light, heavy = designs
    data = _json(light, heavy)
    assert data["model"] == "paper"  # radial blades and no model named: the paper model
    rows = {row["design"]: row for row in data["designs"]}
    assert list(rows) == ["light", "heavy"]
    assert rows["light"]["mass_g"] == 45.0 and rows["heavy"]["mass_g"] == 60.0
    assert rows["light"]["launch_angle_deg"] == 74.0 and rows["heavy"]["launch_angle_deg"] == 72.0
    assert rows["heavy"]["inertia_z_kgm2"] > rows["light"]["inertia_z_kgm2"]
    for name, path in (("light", light), ("heavy", heavy)):
        fly = runner.invoke(app, ["fly", str(path), "--json", "--no-plots", "--out", str(tmp_path)])
        alone = json.loads(fly.stdout)
        assert rows[name]["flight_time_s"] == alone["flight_time_s"]
        assert rows[name]["loop_size_m"] == alone["max_range_m"]
        assert rows[name]["returned"] == alone["returned"]


def test_identical_files_give_identical_rows(designs, tmp_path):
    light, _ = designs
    twin = tmp_path / "twin" / "light.toml"
    twin.parent.mkdir()
    twin.write_text(LIGHT)
    first, second = _json(light, twin)["designs"]
    assert second["design"] == "light #2"
    first.pop("design"), second.pop("design")
    assert first == second


def test_table_and_out_files(designs, tmp_path):
    light, heavy = designs
    result = runner.invoke(app, ["compare", str(light), str(heavy), "--out", str(tmp_path / "o")])
    assert result.exit_code == 0, result.output
    for label in ("mass [g]", "span [mm]", "returned", "miss distance [m]", "loop size [m]"):
        assert label in result.stdout
    assert "light" in result.stdout and "heavy" in result.stdout
    table = pd.read_csv(tmp_path / "o" / "compare.csv")
    assert table["design"].tolist() == ["light", "heavy"]
    assert (tmp_path / "o" / "compare.png").stat().st_size > 10_000


def test_a_design_with_arms_flies_all_with_the_6dof_model(designs):
    light, _ = designs
    short = ["--set", "solver.max_time_s=0.3"]  # a short flight: only the model is checked
    data = _json(light, "--preset", "triblader-52g", *short)
    assert data["model"] == "bet"
    assert [row["model"] for row in data["designs"]] == ["bet", "bet"]
    assert data["designs"][1]["blades"] == 3 and data["designs"][1]["mass_g"] == 52.0
    paper = _json(light, "--preset", "triblader-52g", "--model", "paper", *short)
    assert [row["model"] for row in paper["designs"]] == ["paper", "paper"]


def test_one_config_still_compares_the_models(designs, tmp_path):
    light, _ = designs
    result = runner.invoke(app, ["compare", str(light), "--json", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data) == {"paper", "bet"}
    assert data["paper"]["model"] == "paper" and data["bet"]["model"] == "bet"
    assert (tmp_path / "compare.png").exists()
    bad = runner.invoke(app, ["compare", str(light), "--model", "bet"])
    assert bad.exit_code == 2 and "two or more designs" in bad.output


def test_each_throw_shows_its_layover(designs):
    """The layover a thrower speaks of, 90° − the launch angle (docs/conventions.md), beside the
    launch angle: 74° is 16° of layover, 72° is 18°, in the JSON and in the table."""
    light, heavy = designs
    rows = {row["design"]: row for row in _json(light, heavy)["designs"]}
    assert rows["light"]["layover_deg"] == 16.0 and rows["heavy"]["layover_deg"] == 18.0
    table = runner.invoke(app, ["compare", str(light), str(heavy)])
    assert table.exit_code == 0, table.output
    (line,) = [row for row in table.stdout.splitlines() if "layover" in row]
    assert "16.0" in line and "18.0" in line
    assert line.index("16.0") < line.index("18.0")  # light's column first


def test_the_model_comparison_shows_the_layover_of_each_theta(tmp_path):
    """One throw in both models: θ at the launch (75°, the default throw) with its layover, as
    the summary table of `fly` labels them, and their difference 0."""
    result = runner.invoke(app, ["compare", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    (line,) = [row for row in result.stdout.splitlines() if "layover at launch" in row]
    cells = [c.strip() for c in line.split("│")[1:-1]]
    assert cells == ["layover at launch, 90° − θ [°]", "15", "15", "0"]
    (line,) = [row for row in result.stdout.splitlines() if "launch angle θ" in row]
    assert [c.strip() for c in line.split("│")[2:-1]] == ["75", "75", "0"]  # no +1.4e-14


def test_each_design_shows_its_section_and_bends(tmp_path):
    # Oracle: the configs' own keys (the arms' mean; a tip pitch left out is the root's; the
    # paper model's radial blades: no coning, their pitch, the linear constants).
    bent = tmp_path / "bent.toml"
    bent.write_text(
        "[boomerang]\nmass_kg = 0.05\nthickness_m = 0.003\n"
        + "".join(
            f"[[boomerang.arms]]\nlength_m = 0.15\nroot_chord_m = 0.04\nazimuth_deg = {az}\n"
            f"coning_deg = {cone}\nroot_pitch_deg = 2.0\n{tip}\n"
            for az, cone, tip in ((0, 1.0, "tip_pitch_deg = 4.0"), (180, 3.0, ""))
        )
        + '[section]\nname = "vassberg-2012"\n'
    )
    flat = tmp_path / "flat.toml"
    flat.write_text(LIGHT)
    rows = {row["design"]: row for row in _json(bent, flat)["designs"]}
    assert (rows["bent"]["coning_deg"], rows["bent"]["root_pitch_deg"]) == (2.0, 2.0)
    assert rows["bent"]["tip_pitch_deg"] == 3.0  # (4 + 2) / 2
    assert rows["bent"]["section"] == "vassberg-2012"
    assert rows["flat"]["section"] == "standard"  # flown in 6-DOF beside the arms: its polars
    assert rows["flat"]["coning_deg"] == 0.0
    assert rows["flat"]["root_pitch_deg"] == rows["flat"]["tip_pitch_deg"] == 5.0  # the default
    heavy = tmp_path / "heavy.toml"
    heavy.write_text(HEAVY)
    rows = {row["design"]: row for row in _json(flat, heavy)["designs"]}  # the paper model
    assert rows["heavy"]["section"] == "constants"


def test_arms_of_their_own_sections_show_each():
    # the review: the column showed [section] alone where an arm flies its own section
    from boomsim.config import config_from_dict
    from boomsim.studies.designs import _section

    arms = [
        {"length_m": 0.15, "root_chord_m": 0.04, "azimuth_deg": 0.0},
        {"length_m": 0.15, "root_chord_m": 0.04, "azimuth_deg": 180.0, "section": "vassberg-2012"},
    ]
    boomerang = {"mass_kg": 0.05, "thickness_m": 0.003, "arms": arms}
    mixed = config_from_dict({"boomerang": boomerang, "model": {"name": "bet"}})
    assert _section(mixed) == "standard / vassberg-2012"
    arms[1]["section"] = "standard"
    same = config_from_dict({"boomerang": boomerang, "model": {"name": "bet"}})
    assert _section(same) == "standard"


def test_a_bad_design_file_is_named(tmp_path):
    """Of several files, a bare "boomerang.mass_kg = 5: ..." did not say which (a hostile-input
    trial): the file is named once, before its fault."""
    bad = tmp_path / "bad.toml"
    bad.write_text("[boomerang]\nmass_kg = 5\n")
    result = runner.invoke(app, ["compare", str(bad), "examples/classic-two-blader.toml"])
    assert result.exit_code == 2
    assert f"error: {bad}: boomerang.mass_kg = 5" in result.output
    assert result.output.count(str(bad)) == 1
