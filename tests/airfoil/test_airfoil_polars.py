"""Polar sources behind compute_polar: CSV tables, NeuralFoil, XFOIL, the cache."""

from __future__ import annotations

import importlib.util
import os
import warnings

import numpy as np
import pytest

import boomsim.airfoil as af
from boomsim.airfoil._xfoil import parse_xfoil_polar

needs_neuralfoil = pytest.mark.skipif(
    importlib.util.find_spec("neuralfoil") is None, reason="neuralfoil not installed"
)

GOOD = (
    "alpha_deg,cl,cd,cm\n-4,-0.3,0.02,-0.05\n0,0.15,0.018,-0.05\n"
    "4,0.6,0.022,-0.05\n8,0.95,0.04,-0.04\n"
)


def test_csv_polar_loads_and_interpolates(tmp_path):
    p = tmp_path / "pol.csv"
    p.write_text(GOOD)
    pol = af.compute_polar("standard", str(p), None, [-2.0, 2.0])
    np.testing.assert_allclose(pol.cl, [-0.075, 0.375])
    assert pol.source == "table:pol.csv"


def test_forward_only_csv_reversed_flow_is_thin_theory_of_the_mirrored_section(tmp_path):
    """A table without reversed rows and without 180° − α: thin theory on ``section``.

    Oracle: thin-airfoil theory of a flat plate, Cl = 2π·α exactly (either edge first).
    """
    p = tmp_path / "pol.csv"
    p.write_text(GOOD)
    a = np.array([-4.0, 0.0, 3.0])
    with pytest.warns(af.DerivedReversedFlowWarning, match="thin-airfoil theory.*'flat-plate'"):
        rev = af.compute_polar("flat-plate", str(p), None, a, "reversed")
    np.testing.assert_allclose(rev.cl, 2.0 * np.pi * np.deg2rad(a), rtol=1e-12, atol=1e-14)
    assert rev.flow == "reversed" and "thin" in rev.source and rev.meta["derived"] == "thin"


def test_forward_only_360_table_gives_the_reversed_flow_exactly(tmp_path):
    """A 360° forward table holds the reversed flow at 180° − α (the same body, other edge).

    Oracle: the shipped table's own reversed rows (NeuralFoil on the mirrored section), which
    ``extend_360`` placed into the forward rows' back half; the identity is exact, so the only
    error is the file's 6 decimals.
    """
    tables = af.load_standard_polar()
    path = tmp_path / "forward_only.csv"
    af.write_polar_csv([t for t in tables if t.flow == "forward"], path)
    a = np.arange(-15.0, 15.5, 1.0)
    with pytest.warns(af.DerivedReversedFlowWarning, match="forward data at 180 deg - alpha"):
        rev = af.compute_polar("standard", str(path), 5e4, a, "reversed")
    ref = next(t for t in tables if t.flow == "reversed" and t.re == rev.re)
    cl, cd, cm = ref.at(a)
    np.testing.assert_allclose(rev.cl, cl, atol=2e-6)
    np.testing.assert_allclose(rev.cd, cd, atol=2e-6)
    np.testing.assert_allclose(rev.cm, cm, atol=2e-6)
    assert rev.meta["derived"] == "forward-360"


def test_the_6dof_model_takes_a_forward_only_table_too(tmp_path):
    """``section_polar_360`` (the 6-DOF model's polars) derives the reversed flow of a
    forward-only table as ``compute_polar`` does. Oracles: a 360° forward table's reversed flow
    is the shipped reversed rows (the identity above, to the file's 6 decimals); without 180° − α
    it is thin theory on ``name`` (flat plate: Cl = 2π·α); a table that is its own section (an
    arm's ``section = "x.csv"``) with neither is refused, naming the file."""
    tables = af.load_standard_polar()
    path = tmp_path / "forward_only.csv"
    af.write_polar_csv([t for t in tables if t.flow == "forward"], path)
    a = np.arange(-15.0, 15.5, 1.0)
    with pytest.warns(af.DerivedReversedFlowWarning, match="forward data at 180 deg - alpha"):
        _, rev = af.section_polar_360(str(path), 5e4, source=str(path))
    ref = next(t for t in tables if t.flow == "reversed" and t.re == 5e4)
    np.testing.assert_allclose(rev.at(a)[0], ref.at(a)[0], atol=2e-6)
    small = tmp_path / "pol.csv"
    small.write_text(GOOD)
    with pytest.warns(af.DerivedReversedFlowWarning, match="thin-airfoil theory.*'flat-plate'"):
        _, rev = af.section_polar_360("flat-plate", 5e4, source=str(small))
    np.testing.assert_allclose(rev.at([2.0])[0], [2.0 * np.pi * np.deg2rad(2.0)], rtol=1e-12)
    with pytest.raises(af.AirfoilInputError, match=r"^pol\.csv: no rows with flow = 'reversed'"):
        af.section_polar_360(str(small), 5e4, source=str(small))


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("alpha_deg,cl\n0,0.1\n", r"line 1: missing column\(s\) cd"),
        (GOOD.replace("4,0.6,", "x,0.6,"), r"line 4: alpha_deg = 'x' is not a number"),
        (GOOD.replace("8,0.95", "2,0.95"), r"line 5: alpha_deg = 2 does not increase.*line 4"),
        (GOOD.replace("0,0.15,0.018", "0,nan,0.018"), r"line 3: cl = nan is not finite"),
        (GOOD.replace("8,0.95", "200,0.95"), r"line 5: alpha_deg = 200 outside \[-180, 180\]"),
        (GOOD.replace("0.022", "-0.022"), r"line 4: cd = -0.022 is negative"),
    ],
)
def test_csv_errors_name_the_line(text, match):
    with pytest.raises(af.PolarTableError, match=match):
        af.parse_polar_csv(text, source="t.csv")
    assert issubclass(af.PolarTableError, ValueError)


def test_csv_in_radians_gets_a_hint():
    a = np.deg2rad(np.arange(-6, 7, 2.0))
    rows = "\n".join(f"{x:.5f},{2 * np.pi * x + 0.2:.4f},0.02" for x in a)
    with pytest.raises(af.PolarTableError, match="looks like radians"):
        af.parse_polar_csv("alpha_deg,cl,cd\n" + rows, source="rad.csv")


def test_csv_comment_lines_keep_line_numbers():
    text = "# a comment\n" + GOOD.replace("4,0.6,", "4,oops,")
    with pytest.raises(af.PolarTableError, match="line 5: cl = 'oops'"):
        af.parse_polar_csv(text)


def test_bad_source_and_flow_are_clear_errors():
    with pytest.raises(af.AirfoilInputError, match="source: 'magic'"):
        af.compute_polar("standard", "magic", 5e4, [0.0])
    with pytest.raises(af.AirfoilInputError, match="flow: 'sideways'"):
        af.compute_polar("standard", "thin", None, [0.0], "sideways")
    with pytest.raises(af.AirfoilInputError, match=r"re: 10\.0 is outside"):
        af.compute_polar("standard", "neuralfoil", 10.0, [0.0])


def test_xfoil_absent_raises_xfoil_unavailable(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    monkeypatch.delenv("BOOMSIM_XFOIL", raising=False)
    with pytest.raises(af.XfoilUnavailable, match="xfoil executable not found"):
        af.compute_polar("naca0012", "xfoil", 5e4, [0.0, 2.0])


def test_xfoil_if_available():
    try:
        pol = af.compute_polar("naca0012", "xfoil", 1e6, [0.0, 2.0, 4.0], cache=False)
    except af.XfoilUnavailable as exc:
        pytest.skip(str(exc))
    except af.XfoilError as exc:  # e.g. Debian's SIGFPE-trapping build without the shim
        pytest.skip(f"xfoil present but not usable here: {exc}")
    assert pol.source == "xfoil"
    slope = np.polyfit(pol.alpha_rad, pol.cl, 1)[0]
    assert 5.5 < slope < 7.5  # NACA 0012 at Re 1e6: about 6.3 /rad


def test_parse_xfoil_polar_file():
    text = """  XFOIL Version 6.99
   alpha    CL        CD       CDp       CM     Top_Xtr  Bot_Xtr
  ------ -------- --------- --------- -------- -------- --------
   0.000   0.0000   0.02077   0.00826  -0.0000   1.0000   1.0000
   2.000   0.1820   0.02462   0.01205  -0.0105   0.9297   1.0000
"""
    rows = parse_xfoil_polar(text)
    np.testing.assert_allclose(rows, [[0, 0, 0.02077, 0], [2, 0.182, 0.02462, -0.0105]])


@needs_neuralfoil
def test_neuralfoil_forward_slope_is_plausible():
    with warnings.catch_warnings():
        warnings.simplefilter("error", af.LowConfidenceWarning)
        pol = af.compute_polar("standard", "neuralfoil", 5e4, np.arange(1.0, 6.5, 1.0))
    slope = np.polyfit(pol.alpha_rad, pol.cl, 1)[0]
    assert 4.0 < slope < 7.5
    assert pol.confidence is not None and np.all(pol.confidence > 0.5)
    assert pol.re == 5e4 and pol.flow == "forward"


@needs_neuralfoil
def test_neuralfoil_reversed_warns_low_confidence():
    with pytest.warns(af.LowConfidenceWarning, match="reversed flow"):
        pol = af.compute_polar("standard", "neuralfoil", 5e4, [-7.0, -5.0, -3.0], "reversed")
    assert pol.confidence is not None and pol.confidence.min() < 0.5


@needs_neuralfoil
def test_neuralfoil_results_are_cached(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    a = [0.0, 3.0]
    first = af.compute_polar("naca0012", "neuralfoil", 7e4, a)
    files = list((tmp_path / "boomsim" / "polars").glob("*.npz"))
    assert len(files) == 1
    second = af.compute_polar("naca0012", "neuralfoil", 7e4, a)
    np.testing.assert_array_equal(first.cl, second.cl)
    np.testing.assert_array_equal(first.confidence, second.confidence)
    af.compute_polar("naca0012", "neuralfoil", 8e4, a)  # another Re: another entry
    assert len(list(files[0].parent.glob("*.npz"))) == 2
    assert af.cache_dir() == tmp_path / "boomsim" / "polars"


def test_neuralfoil_missing_gives_install_hint(monkeypatch):
    import builtins

    real_import = builtins.__import__

    def fake_import(name, *args, **kwargs):
        if name == "neuralfoil":
            raise ImportError("no neuralfoil")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", fake_import)
    with pytest.raises(af.NeuralFoilUnavailable, match=r"pip install 'boomsim\[airfoil\]'"):
        af.compute_polar("standard", "neuralfoil", 5e4, [0.0], cache=False)


def test_flights_path_does_not_import_neuralfoil():
    code = (
        "import sys, boomsim.airfoil as af; af.section_polar_360('standard', 5e4); "
        "af.section_constants('standard'); assert 'neuralfoil' not in sys.modules; "
        "assert 'matplotlib' not in sys.modules and 'typer' not in sys.modules"
    )
    import subprocess
    import sys

    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=os.environ)
    assert r.returncode == 0, r.stderr
