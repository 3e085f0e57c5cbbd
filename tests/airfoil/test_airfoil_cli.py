"""The ``boomsim airfoil`` command body, registered on a throw-away Typer app."""

from __future__ import annotations

import importlib.util
import json
import math

import pytest
import typer
from typer.testing import CliRunner

from boomsim.cli.airfoil import JSON_KEYS, airfoil_command

KEYS = {
    "cl0_plus",
    "cl0_minus",
    "cla_plus_per_rad",
    "cla_minus_per_rad",
    "cd0_plus",
    "cd0_minus",
    "k0",
    "k_alpha",
    "re",
    "source",
}


@pytest.fixture
def app() -> typer.Typer:
    a = typer.Typer()
    a.command("airfoil")(airfoil_command)

    @a.command("other")
    def _other() -> None:  # a second command so that "airfoil" is a sub-command
        pass

    return a


def run(app, *args):
    return CliRunner().invoke(app, ["airfoil", *args])


def test_json_has_exactly_the_keys(app):
    r = run(app, "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert set(d) == KEYS and tuple(d) == JSON_KEYS
    assert d["source"] == "thin"
    assert d["re"] == pytest.approx(0.04 * 20 / 1.5e-5)
    assert d["k_alpha"] == 1.0
    assert d["cl0_plus"] > d["cl0_minus"]  # pitch 5°: the reversal lowers Cl0−


def test_json_k0_null_for_flat_plate_at_zero_pitch(app):
    r = run(app, "--section", "flat-plate", "--pitch-deg", "0", "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["k0"] is None and d["cl0_plus"] == 0.0


def test_table_output(app):
    r = run(app, "--section", "naca0012", "--pitch-deg", "3")
    assert r.exit_code == 0, r.output
    assert "k0" in r.stdout and "Clα+" in r.stdout


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--pitch-deg", "40"], "pitch_deg: 40.0 is outside [-15, 15]"),
        (["--re", "5"], "re: 5.0 is outside [1000, 1e+08]"),
        (["--section", "bogus"], "section: 'bogus'"),
        (["--source", "magic"], "source: 'magic', allowed: thin, neuralfoil, xfoil"),
    ],
)
def test_bad_input_is_one_line_on_stderr(app, args, needle):
    r = run(app, *args, "--json")
    assert r.exit_code == 2
    assert r.stdout == ""
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in r.stderr


def test_bad_csv_names_the_line(app, tmp_path):
    p = tmp_path / "p.csv"
    p.write_text("alpha_deg,cl,cd\n-2,0.1,0.02\n-1,zz,0.02\n")
    r = run(app, "--source", str(p))
    assert r.exit_code == 2
    assert "line 3: cl = 'zz' is not a number" in r.stderr


def test_forward_only_csv_is_usable(app, tmp_path):
    """The ``flow`` column is optional: a forward-only CSV gives constants, with a warning.

    Oracle: the table is a flat plate (Cl = 2π·α, pitch 5°), so with the reversed flow from thin
    theory on the mirrored flat plate Cl0− = 2π·(−5°) and Clα− = 2π exactly.
    """
    p = tmp_path / "plate.csv"
    rows = "".join(f"{a},{2 * math.pi * math.radians(a)!r},0.02\n" for a in range(-8, 9))
    p.write_text("alpha_deg,cl,cd\n" + rows)
    r = run(app, "--section", "flat-plate", "--source", str(p), "--json")
    assert r.exit_code == 0, r.output
    d = json.loads(r.stdout)
    assert d["cl0_plus"] == pytest.approx(2 * math.pi * math.radians(5.0), rel=1e-9)
    assert d["cl0_minus"] == pytest.approx(-2 * math.pi * math.radians(5.0), rel=1e-9)
    assert d["cla_minus_per_rad"] == pytest.approx(2 * math.pi, rel=1e-9)
    assert d["k0"] == pytest.approx(-1.0, rel=1e-9)
    assert "warning: plate.csv has no reversed-flow rows" in r.stderr


@pytest.mark.skipif(importlib.util.find_spec("neuralfoil") is None, reason="no neuralfoil")
def test_neuralfoil_warnings_go_to_stderr(app):
    r = run(app, "--source", "neuralfoil", "--json")
    assert r.exit_code == 0, r.output
    assert set(json.loads(r.stdout)) == KEYS  # stdout stays pure JSON
    assert "warning: NeuralFoil confidence" in r.stderr


def test_a_misspelt_source_says_nothing_before_its_error(app):
    """No "computing magic polars …" line ahead of the refusal (fresh-user trial, 2026-12-24)."""
    r = run(app, "--source", "magic")  # without --json, where the note would print
    assert r.exit_code == 2
    assert r.stderr.startswith("error: source: 'magic'")


def test_a_missing_xfoil_is_a_setup_to_change_exit_2(app, monkeypatch, tmp_path):
    """XFOIL not installed is not a failed result (exit 1) but an input the user must change."""
    monkeypatch.setenv("PATH", str(tmp_path))  # no xfoil on it
    monkeypatch.delenv("BOOMSIM_XFOIL", raising=False)
    r = run(app, "--source", "xfoil", "--json")
    assert r.exit_code == 2
    assert r.stderr.startswith("error: xfoil executable not found")


def test_a_missing_polar_table_says_nothing_before_its_error(app, tmp_path):
    r = run(app, "--source", str(tmp_path / "nothere.csv"))
    assert r.exit_code == 2
    assert r.stderr.startswith("error: polar table not found")
