"""Readable everywhere on the command line (issue 21, item 6).

Oracles: docs/conventions.md (θ is the angle of the spin axis from the vertical, so a thrower's
layover is 90° − θ; arms are counted from 1 in tables and drawings), STYLE.md ("every parameter
gives its unit", "a message names the field"), and what a reader can check by eye: no number of
more digits than a maker could measure, no ``-0``, no terminal escape code in piped output.
"""

from __future__ import annotations

import io
import re
import typing
from inspect import signature, unwrap
from pathlib import Path
from types import SimpleNamespace

import pytest
import typer
from typer.models import OptionInfo
from typer.testing import CliRunner

from boomsim._format import key_label, layover_deg, name_arms, number
from boomsim.cli import app

runner = CliRunner()

#: A number written with more than 6 significant digits (0.0798281476393296, 109.996012).
LONG_NUMBER = re.compile(r"(?<![\w.])-?(?:\d*\.\d{7,}|\d{8,}|0\.0*[1-9]\d{6,})")
#: A minus zero: -0, -0.0, -0.00 standing alone.
MINUS_ZERO = re.compile(r"(?<![\w.])-0(?:\.0*)?(?![\d.])")
#: A tiny number in exponent form (I_xy 1.156e-19 beside an I_zz of 3.7e-4).
NOISE = re.compile(r"e-1\d|e-[2-9]\d")

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = str(ROOT / "examples" / "classic-two-blader.toml")  # mass_kg = 0.0798281476393296


def assert_readable(text: str) -> None:
    assert not LONG_NUMBER.search(text), LONG_NUMBER.search(text)
    assert not MINUS_ZERO.search(text), MINUS_ZERO.search(text)
    assert not NOISE.search(text), NOISE.search(text)
    assert "\x1b" not in text and "…" not in text


# -- the one formatter ---------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "scale", "shown"),
    [
        (0.0798281476393296, None, "0.07983"),
        (109.996, None, "110"),
        (-0.0, None, "0"),
        (1.156e-19, 3.7e-4, "0"),  # rounding noise beside the table's scale
        (1.156e-19, None, "1.156e-19"),  # alone it is a number like any other
        (-1e-17, 0.2, "0"),
        (12345.6, None, "12346"),
        (None, None, "—"),
        (float("nan"), None, "—"),
        (True, None, "yes"),
    ],
)
def test_number_rounds_and_never_shows_minus_zero(value, scale, shown):
    assert number(value, scale=scale) == shown


def test_layover_is_ninety_less_the_launch_angle():
    # conventions.md: θ = 90° is a vertical disc (no layover); a thrower's "18° layover" is 72°
    assert layover_deg(72.0) == pytest.approx(18.0)
    assert layover_deg(90.0) == 0.0


def test_key_labels_carry_units():
    assert key_label("throw.speed_mps") == "speed [m/s]"
    assert key_label("throw.spin_hz") == "spin [rev/s]"
    assert key_label("flight_time_s") == "flight time [s]"


def test_arm_keys_get_the_tables_number_and_keep_their_path():
    text = name_arms("boomerang.arms[1].root_chord_m = -1: bad; boomerang.masses[0] = 5: bad")
    assert "boomerang.arms[1].root_chord_m (arm 2) = -1" in text
    assert "boomerang.masses[0] (added mass 1) = 5" in text
    assert name_arms(text) == text
    # a key glued to its "=LO:HI" as typed keeps that form (a new user's trial found
    # "--vary boomerang.arms[0].coning_deg (arm 1)=-60:10"); the bare key after it is named
    typed = name_arms("--vary boomerang.arms[0].coning_deg=-60:10: boomerang.arms[0].coning_deg")
    assert typed == (
        "--vary boomerang.arms[0].coning_deg=-60:10: boomerang.arms[0].coning_deg (arm 1)"
    )


# -- planform show -------------------------------------------------------------------------------


@pytest.mark.parametrize("args", [["--preset", "triblader-52g"], [EXAMPLE]])
def test_planform_show_rounds_its_numbers(args):
    result = runner.invoke(app, ["planform", "show", *args])
    assert result.exit_code == 0, result.output
    assert_readable(result.stdout)
    assert "I_xy" in result.stdout and "[mm]" in result.stdout and "coning" in result.stdout


def test_planform_show_example_has_no_raw_config_numbers():
    result = runner.invoke(app, ["planform", "show", EXAMPLE])
    assert "0.0798281476393296" not in result.stdout and "109.996" not in result.stdout
    assert "79.83 g" in result.stdout  # the mass, 4 significant digits


def test_the_drawing_writes_coning_and_pitch_of_each_arm(tmp_path):
    from boomsim.config import load_config
    from boomsim.models.bet.report import planform_report
    from boomsim.plotting.planform import plot_planform

    path = tmp_path / "c.toml"
    source = Path(EXAMPLE).read_text(encoding="utf-8")
    path.write_text(
        source.replace("root_pitch_deg = 5.0", "root_pitch_deg = 5.0\nconing_deg = 3.0", 1)
    )
    ax = plot_planform(planform_report(load_config(path)))
    labels = [t.get_text() for t in ax.texts]
    assert any("arm 1" in t and "coning 3°" in t for t in labels), labels
    assert any("arm 2" in t and "coning 0°" in t for t in labels), labels
    assert "mm" in ax.get_xlabel() and "mm" in ax.get_ylabel()
    assert_readable(ax.get_title())


# -- errors --------------------------------------------------------------------------------------

BAD_ARM = """
[boomerang]
mass_kg = 0.05
thickness_m = 0.004
[[boomerang.arms]]
length_m = 0.2
root_chord_m = 0.04
[[boomerang.arms]]
length_m = 0.2
root_chord_m = -0.04
azimuth_deg = 120
"""


def test_a_bad_arm_is_named_as_the_table_numbers_it(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(BAD_ARM)
    result = runner.invoke(app, ["planform", "show", str(path)])
    assert result.exit_code == 2, result.output
    assert "boomerang.arms[1].root_chord_m (arm 2) = -0.04" in result.stderr, result.stderr
    fixed = BAD_ARM.replace("-0.04", "0.04")
    path.write_text(fixed)
    table = runner.invoke(app, ["planform", "show", str(path)])
    assert re.search(r"│\s+2 │\s+200 │\s+120 │", table.stdout), table.stdout  # "arm 2" there


# -- presets -------------------------------------------------------------------------------------


def test_presets_piped_is_plain_and_whole():
    result = runner.invoke(app, ["presets"])  # CliRunner is not a terminal
    assert result.exit_code == 0, result.output
    text = result.stdout
    assert_readable(text)
    from boomsim.presets import RETURNING_THROWS, presets

    for name, description in presets().items():
        assert f"{name}: {description}" in text  # whole, on one line
        assert re.search(rf"^ ?{re.escape(name)}\s+\d", text, re.M), name  # its table row
    first = next(iter(presets()))
    table = text[: text.index(f"{first}: ")].splitlines()  # the lines above the descriptions
    assert len(table) > len(presets()) and max(len(line.rstrip()) for line in table) <= 80
    assert text.count("layover") == len(RETURNING_THROWS)
    assert "--preset paper-v120 --known-throw" in text
    # the settings a known return is flown with, as a config file would write them
    assert (
        'with model.span_loading = "elliptic" and model.induced_angle = false '
        "(boomsim fly --preset azuma-120" in text
    )
    assert "model.finite_span = false, model.inflow_gradient = false and" in text


# -- fly / tune / assess tables (no flight: the tables' own formatting) ------------------------

RAW_SUMMARY = {
    "returned": True,
    "flight_time_s": 4.50512345678,
    "end_reason": "returned",
    "miss_distance_m": 0.264512345,
    "theta_return_deg": 52.8612345,
    "speed_return_mps": 10.6912345,
    "spin_return_hz": 6.79712345,
    "theta_launch_deg": 72.0,
    "max_range_m": 22.6512345,
    "x_max_m": 11.8512345,
    "x_min_m": -8.38412345,
    "y_max_m": 22.4812345,
    "y_min_m": -1.3e-17,  # rounding noise beside a 22 m loop
    "cl0_plus_used": 0.0798281476393296,
    "max_misalignment_deg": 12.5612345,
    "model": "paper",
}


def _rendered(renderable) -> str:
    from rich.console import Console

    console = Console(width=100, record=True, file=io.StringIO(), markup=False)  # as out
    console.print(renderable)
    return console.export_text()


def test_the_flight_summary_is_labelled_rounded_and_gives_the_layover():
    from boomsim.cli._common import summary_table

    text = _rendered(summary_table(RAW_SUMMARY, "boomsim fly"))
    assert_readable(text)
    assert "cl0_plus_used" not in text and "max_misalignment_deg" not in text
    assert "Cl0+ used" in text and "largest misalignment" in text and "[m/s]" in text
    assert re.search(r"layover at launch.*│\s+18 │", text), text


def test_the_tuned_table_gives_the_layover_beside_the_launch_angle():
    from boomsim.cli.studies import _tuned_table

    result = SimpleNamespace(
        values={"throw.launch_angle_deg": 72.00012345678, "throw.speed_mps": 20.8123456789},
        start={"throw.launch_angle_deg": 75.0, "throw.speed_mps": 20.0},
        bounds={"throw.launch_angle_deg": (45.0, 89.5), "throw.speed_mps": (10.0, 35.0)},
    )
    text = _rendered(_tuned_table(result))
    assert_readable(text)
    assert re.search(r"layover.*│\s+15 │\s+18 │\s+0.5 – 45 │", text), text
    assert "speed [m/s]" in text and "throw.speed_mps" in text  # the label and the key to type


def test_assess_table_is_labelled_rounded_and_gives_the_layover(monkeypatch):
    import boomsim.studies.assess as assess_module

    data = {
        "throw": {
            "throw.speed_mps": 25.0123456789,
            "throw.spin_hz": 10.0987654321,
            "throw.launch_angle_deg": 72.00001234,
            "throw.elevation_deg": 4.99999999,
            "throw.disc_aoa_deg": -0.0,
        },
        "returned": True,
        "miss_distance_m": 0.0312345678,
        "catch_rate": 0.2987654,
        "miss_p50_m": 0.0798281476393296,
        "miss_p95_m": 109.996,
        "max_range_m": 25.9123456,
        "max_height_m": None,
        "flight_time_s": 4.81234567,
        "model": "bet",
        "n": 4,
        "n_failed": 0,
        "catch_radius_m": 2.0,
        "turned_back_rate": 0.7512345,
    }
    fake = SimpleNamespace(to_dict=lambda: data, message="It comes back.", returned=True)
    monkeypatch.setattr(
        assess_module, "assess", lambda config, n, seed, catch_radius_m, progress: fake
    )
    result = runner.invoke(app, ["assess", "--n", "4"])
    assert result.exit_code == 0, result.output
    assert_readable(result.stdout)
    assert re.search(r"layover, 90° − θ \[°\]\s+│\s+18 │", result.stdout), result.stdout
    assert "throw.speed_mps" not in result.stdout and "speed [m/s]" in result.stdout
    assert "29.9 % of 4" in result.stdout and "75.1 % of 4" in result.stdout
    assert "caught within 2 m" in result.stdout
    assert re.search(r"miss distance of the throw found \[m\]\s+│\s+0\.0312 │", result.stdout)


# -- help with units -----------------------------------------------------------------------------

#: A unit as the help texts write it: ``[m/s]``, ``[deg]``, ``[kg/m³]``, …
UNIT = re.compile(r"\[(?:m/s|m|mm|kg|kg/m³|s|deg|°|rev/s|Hz|N|N·m|kg·m²)\]")

#: Numeric options that have no unit, and why.
DIMENSIONLESS = {
    "--n": "a count of throws",
    "--seed": "the seed of a random generator",
    "--max-frames": "a count of animation frames",
    "--workers": "a count of processes",
    "--chunk-size": "a count of cases per task",
    "--max-cases": "a count of cases",
    "--max-concurrent": "a count of simulations",
    "--port": "a TCP port number",
    "--scale": "a factor on the drawing",
    "--re": "the Reynolds number, dimensionless",
    "--budget": "a count of designs (optimize)",
    "--popsize": "a count of designs per generation (optimize)",
    "--throws": "a count of scattered throws (optimize)",
}


def _commands(typer_app: typer.Typer, prefix: tuple[str, ...] = ()):
    for info in typer_app.registered_commands:
        yield (*prefix, info.name or info.callback.__name__), info.callback
    for group in typer_app.registered_groups:
        yield from _commands(group.typer_instance, (*prefix, group.name))


def _numeric_options():
    for path, callback in _commands(app):
        func = unwrap(callback)
        hints = typing.get_type_hints(func, include_extras=True)
        for name in signature(func).parameters:
            hint = hints.get(name)
            if typing.get_origin(hint) is not typing.Annotated:
                continue
            base, *extras = typing.get_args(hint)
            kinds = {a for a in typing.get_args(base) if a is not type(None)} or {base}
            option = next((e for e in extras if isinstance(e, OptionInfo)), None)
            if option is not None and kinds <= {int, float} and bool not in kinds:
                decls = [option.default, *option.param_decls]  # Annotated: the flag is first
                flags = [d for d in decls if isinstance(d, str) and d.startswith("-")]
                flag = flags[0] if flags else f"--{name.replace('_', '-')}"
                yield " ".join(path), flag, option.help or ""


def test_the_walk_finds_the_numeric_options():
    found = {(cmd, flag) for cmd, flag, _ in _numeric_options()}
    assert ("check-averaging", "--speed") in found and ("assess", "--n") in found
    assert ("planform from-outline", "--thickness-m") in found


@pytest.mark.parametrize(("command", "flag", "text"), list(_numeric_options()))
def test_every_numeric_option_names_its_unit(command, flag, text):
    assert UNIT.search(text) or flag in DIMENSIONLESS, (
        f"boomsim {command} {flag}: its help {text!r} names no unit (write it as [m/s], [deg]"
        ", … or justify it in DIMENSIONLESS)"
    )


def _squeezed(text: str) -> str:
    return re.sub(r"\s+", "", text)


@pytest.mark.parametrize(("command", "flag", "text"), list(_numeric_options()))
def test_the_rendered_help_shows_the_unit(command, flag, text):
    # rich markup would read "[m/s]" as a style tag and print "Speed ." (cli/__init__.py)
    unit = UNIT.search(text)
    if unit is None:
        return
    result = runner.invoke(app, [*command.split(), "--help"], env={"COLUMNS": "100"})
    assert result.exit_code == 0, result.output
    assert _squeezed(text[: unit.end()]) in _squeezed(result.stdout), result.stdout


def test_the_rendered_help_shows_the_units_and_ranges():
    result = runner.invoke(app, ["planform", "from-outline", "--help"], env={"COLUMNS": "200"})
    assert result.exit_code == 0
    text = re.sub(r"\s+", " ", result.stdout)
    assert "Plate thickness [m], in [1e-05, 0.03]" in text
    assert "[kg/m³], in [50, 3000]" in text


def test_the_theta_plot_gives_the_layover_on_its_right_axis():
    import matplotlib

    matplotlib.use("Agg")
    import numpy as np

    from boomsim.plotting.flight import plot_theta

    flight = SimpleNamespace(
        series={"t_s": np.array([0.0, 1.0]), "theta_deg": np.array([72.0, 60.0])}
    )
    ax = plot_theta([flight], labels=["a"])  # a list: the Flight check is for one flight
    (right,) = ax.child_axes
    assert "layover 90° − θ" in right.get_ylabel()
    ax.figure.canvas.draw()
    low, high = ax.get_ylim()
    assert sorted(right.get_ylim()) == pytest.approx(sorted((90 - low, 90 - high)))
    assert "layover" in ax.get_title()


def test_the_fit_table_gives_the_layover_beside_a_fitted_launch_angle():
    from boomsim.cli.fit import _table

    result = SimpleNamespace(
        config=SimpleNamespace(model=SimpleNamespace(name="paper")),
        fitted={"throw.launch_angle_deg": 72.00000123456, "frame.x0_m": -0.0},
        start={"throw.launch_angle_deg": 75.0, "frame.x0_m": 0.0},
        stderr={"throw.launch_angle_deg": 0.4123, "frame.x0_m": float("inf")},
    )
    text = _rendered(_table(result))
    assert_readable(text)
    assert re.search(r"layover, 90° − θ \[°\]\s+│\s+15 │\s+18 │\s+0.41 │", text), text
    assert "throw.launch_angle_deg" in text  # the key, as --free names it


def test_the_airfoil_table_shows_rounding_noise_as_zero():
    result = runner.invoke(app, ["airfoil", "--section", "naca0012", "--pitch-deg", "0"])
    assert result.exit_code == 0, result.output
    assert_readable(result.stdout)
    assert re.search(r"Cl0−.*│\s+0 │", result.stdout), result.stdout


def test_fly_prints_a_readable_summary_with_the_layover(tmp_path):
    result = runner.invoke(app, ["fly", "--no-plots", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert_readable(result.stdout)
    assert "layover at launch, 90° − θ [°]" in result.stdout
    assert "cl0_plus_used" not in result.stdout and "flight time [s]" in result.stdout


@pytest.mark.parametrize(
    ("azimuth", "shown"),
    [(359.999, "-0.001"), (359.9, "359.9"), (120.0, "120"), (0.0, "0"), (240.004, "240")],
)
def test_an_arm_just_short_of_a_full_turn_is_not_shown_at_360(azimuth, shown):
    from boomsim.cli.planform import _azimuth_text

    # an outline's arm found at -0.001° is stored as 359.999° (its angle in [0, 360)); the
    # table's 4 significant digits would print "360", an angle no arm is drawn at
    assert _azimuth_text(azimuth) == shown


@pytest.mark.parametrize("name", ["notes", "x.txt", "drawing.jpg"])
def test_planform_show_refuses_a_drawing_name_it_would_not_write(tmp_path, name):
    """Found by a trial of the CLI: ``--out notes`` with notes an existing file printed
    "wrote: notes" while matplotlib wrote notes.png, and ``--out x.txt`` passed matplotlib's list
    of its formats. Oracle: the help's PNG, SVG or PDF; nothing written."""
    target = tmp_path / name
    target.write_text("keep me", encoding="utf-8")
    result = runner.invoke(
        app, ["planform", "show", "--preset", "triblader-52g", "--out", str(target)]
    )
    assert result.exit_code == 2, result.output
    assert ".png, .svg, .pdf file" in result.output
    assert target.read_text(encoding="utf-8") == "keep me"
    assert sorted(p.name for p in tmp_path.iterdir()) == [name]


def test_a_throw_too_slow_for_the_polars_names_the_speed(tmp_path):
    """Found by a trial of the CLI: ``--set throw.speed_mps=0.1`` (inside the key's [0.1, 60])
    was reported as "section.name = 'standard': re: 270.7 is outside [1000, 1e+08]". Oracle:
    Re = ρVc/μ = 1.225 · 0.1 · 0.04 / 1.81e-5 = 271, and 1000 at 0.37 m/s."""
    result = runner.invoke(
        app, ["fly", "--model", "bet", "--set", "throw.speed_mps=0.1", "--out", str(tmp_path / "f")]
    )
    assert result.exit_code == 2, result.output
    assert "throw.speed_mps = 0.1: the blades' launch Reynolds number is 271" in result.output
    assert "at least 0.37 m/s" in result.output and "section.name" not in result.output


@pytest.mark.parametrize("command", ["tune", "fit"])
def test_the_free_keys_default_is_the_studies_and_wraps_between_keys(command):
    """The CLI writes the default free keys without importing the studies: they must be the
    studies' own, and the help (at a narrow width) must break between keys, never inside one."""
    from boomsim.cli._common import FIT_FREE, TUNE_FREE
    from boomsim.studies.fit import DEFAULT_FREE as FIT_DEFAULT
    from boomsim.studies.tune import DEFAULT_FREE as TUNE_DEFAULT

    default = {"tune": (TUNE_FREE, TUNE_DEFAULT), "fit": (FIT_FREE, FIT_DEFAULT)}
    cli, studies = default[command]
    assert tuple(cli.split(",")) == tuple(studies)
    result = runner.invoke(app, [command, "--help"], env={"COLUMNS": "80"})
    assert result.exit_code == 0, result.output
    words = set(re.split(r"[\s,()]+", result.stdout))
    assert set(studies) <= words, result.stdout
