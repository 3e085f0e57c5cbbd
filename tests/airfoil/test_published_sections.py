"""Published boomerang sections: the ``vassberg-2012`` polar preset, the low-Re standard table and
the comparison script of docs/airfoil.md, "Held against published boomerang sections"."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import boomsim.airfoil as af
from boomsim.airfoil.published import VASSBERG_2012, polar_preset_file, polar_preset_polars
from boomsim.config import default_config, override

ROOT = Path(__file__).resolve().parents[2]
needs_neuralfoil = pytest.mark.skipif(
    importlib.util.find_spec("neuralfoil") is None, reason="NeuralFoil not installed"
)


def _line(polar: af.Polar, values: np.ndarray, half_width_deg: float) -> tuple[float, float]:
    """Intercept and slope [1/rad] of the least-squares line through |α| ≤ half_width_deg."""
    keep = np.abs(polar.alpha_deg) <= half_width_deg + 1e-9
    slope, intercept = np.polyfit(np.deg2rad(polar.alpha_deg[keep]), values[keep], 1)
    return float(intercept), float(slope)


@pytest.mark.parametrize("flow", [0, 1], ids=["forward", "reversed"])
def test_vassberg_preset_holds_the_published_constants(flow: int) -> None:
    # Oracle: Vassberg (2012), Cl = 0.3484 + 5.7α, Cm = −0.09 − 0.29α; the table is linear on a
    # 0.5° grid inside ±10°, so interpolation is exact to the CSV's six decimals. The reversed
    # flow is the same section (k0 = kα = +1, the stated assumption).
    polar = af.section_polar_360("vassberg-2012", re=5e4)[flow]
    cl0, cla = _line(polar, polar.cl, 3.0)
    cm0, cma = _line(polar, polar.cm, 3.0)
    assert cl0 == pytest.approx(VASSBERG_2012.cl0, abs=2e-6)
    assert cla == pytest.approx(5.7, abs=1e-4)
    assert cm0 == pytest.approx(-0.09, abs=2e-6)
    assert cma == pytest.approx(-0.29, abs=1e-4)
    cl, cd, _ = polar.at(0.0)
    assert float(cl) == pytest.approx(0.3484, abs=1e-6)
    assert float(cd) == pytest.approx(0.02, abs=1e-6)
    # Post-stall and beyond: the Viterna–Corrigan flat plate at 90° (Cl = 0, Cd = Cd_max).
    cl90, cd90, _ = polar.at(90.0)
    assert abs(float(cl90)) < 1e-6
    assert float(cd90) == pytest.approx(af.DEFAULT_CD_MAX, abs=1e-6)


def test_vassberg_table_matches_a_fresh_build(tmp_path: Path) -> None:
    from boomsim.airfoil._make_published_tables import main

    assert main([str(tmp_path)]) == 0
    shipped = polar_preset_file("vassberg-2012")
    assert (tmp_path / shipped.name).read_text() == shipped.read_text()
    fwd, rev = polar_preset_polars("vassberg-2012")
    t_fwd, t_rev = af.section_polar_360("vassberg-2012")
    np.testing.assert_allclose(t_fwd.cl, fwd.cl, atol=1e-6)
    np.testing.assert_allclose(t_rev.cm, rev.cm, atol=1e-6)


def test_vassberg_constants_and_refusals() -> None:
    c = af.section_constants("vassberg-2012", pitch_deg=0.0)
    assert c.cl0_plus == pytest.approx(0.3484, abs=1e-6)
    assert c.k0 == pytest.approx(1.0) and c.k_alpha == pytest.approx(1.0)
    with pytest.raises(af.AirfoilInputError, match="polar preset"):
        af.get_section("vassberg-2012")
    with pytest.raises(af.AirfoilInputError, match="cannot analyse section 'vassberg-2012'"):
        af.section_constants("vassberg-2012", "neuralfoil", re=5e4)


def test_vassberg_flies_through_the_config() -> None:
    from boomsim import simulate

    config = override(
        default_config(),
        {
            "model.name": "bet",
            "boomerang.preset": "paper-v120",
            "section.name": "vassberg-2012",
            "solver.max_time_s": 0.3,
        },
    )
    flight = simulate(config)
    summary = flight.summary()
    # Oracle: the Cl0+ the flight reports is the preset's forward Cl at the blade pitch (5°).
    assert summary["cl0_plus_used"] == pytest.approx(0.3484 + 5.7 * np.deg2rad(5.0), abs=1e-5)
    assert summary["end_reason"] == "time_limit"
    assert flight.t[-1] == pytest.approx(0.3, abs=1e-9)


@needs_neuralfoil
def test_shipped_table_reaches_down_to_the_inner_elements_re() -> None:
    from boomsim.airfoil._make_standard_table import TABLE_RE, standard_polars_360

    shipped = af.load_standard_polar()
    assert sorted({p.re for p in shipped}) == list(TABLE_RE)
    assert min(TABLE_RE) <= 5e3  # docs/airfoil.md: inner elements fly at Re 1e4 and below
    # Oracle: NeuralFoil at the lowest Re, recomputed (the table's own generator).
    fwd, _ = standard_polars_360(TABLE_RE[0])
    table = {(p.flow, p.re): p for p in shipped}["forward", TABLE_RE[0]]
    np.testing.assert_allclose(table.cl, fwd.cl, atol=2e-3)


@needs_neuralfoil
def test_comparison_script_reports_neuralfoil_cl0() -> None:
    import neuralfoil as nf

    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "compare_sections.py"), "--json"],
        capture_output=True,
        text=True,
        check=True,
        timeout=300,
    )
    data = json.loads(out.stdout)
    row = next(
        r
        for r in data["standard"]
        if r["source"] == "neuralfoil" and r["re"] == 5e4 and r["flow"] == "forward"
    )
    # Oracle: NeuralFoil called directly on the standard section, least-squares line over ±2°.
    alpha = np.arange(-2.0, 2.5, 1.0)
    direct = nf.get_aero_from_coordinates(
        coordinates=af.standard_section().coordinates, alpha=alpha, Re=5e4, model_size="xlarge"
    )
    cla, cl0 = np.polyfit(np.deg2rad(alpha), np.asarray(direct["CL"]), 1)
    assert row["cl0"] == pytest.approx(float(cl0), abs=1e-6)
    assert row["cla"] == pytest.approx(float(cla), abs=1e-5)
    assert row["confidence_min"] == pytest.approx(
        float(np.min(direct["analysis_confidence"])), abs=1e-6
    )
    published = {r["source"].split()[0]: r for r in data["published"]}
    assert published["Vassberg"]["cl0"] == 0.3484
