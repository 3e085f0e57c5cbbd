"""Monte Carlo: seeded reproducibility, failed draws isolated, percentiles and the ellipse."""

import numpy as np
import pandas as pd
import pytest

import boomsim
from boomsim.studies import (
    Normal,
    Triangular,
    Uniform,
    catch_ellipse,
    montecarlo,
    parse_disperse,
    parse_distribution,
)

BASE = boomsim.default_config()
DISPERSE = {"throw.speed_mps": "normal(20, 1)", "throw.spin_hz": Uniform(9.0, 11.0)}


def test_same_seed_same_table_other_seed_other_table():
    a = montecarlo(BASE, DISPERSE, n=30, seed=1)
    b = montecarlo(BASE, DISPERSE, n=30, seed=1, backend="serial", chunk_size=7)
    c = montecarlo(BASE, DISPERSE, n=30, seed=2)
    pd.testing.assert_frame_equal(a.table, b.table, check_exact=True)
    pd.testing.assert_frame_equal(a.percentiles, b.percentiles, check_exact=True)
    assert not np.array_equal(a.table["throw.speed_mps"], c.table["throw.speed_mps"])
    assert not np.array_equal(a.table["miss_distance_m"], c.table["miss_distance_m"])
    # the draws are numpy's default_rng(seed), keys in the given order
    rng = np.random.default_rng(1)
    np.testing.assert_array_equal(a.table["throw.speed_mps"], rng.normal(20, 1, 30))
    np.testing.assert_array_equal(a.table["throw.spin_hz"], rng.uniform(9, 11, 30))


def test_percentiles_ellipse_and_json():
    result = montecarlo(BASE, DISPERSE, n=60, seed=5)
    pct = result.percentiles
    assert {"n", "mean", "std", "p5", "p50", "p95"} <= set(pct.columns)
    assert pct.loc["returned", "mean"] == result.n_returned / 60
    miss = result.table["miss_distance_m"].to_numpy()
    assert pct.loc["miss_distance_m", "p50"] == np.percentile(miss, 50)
    ellipse = result.ellipse
    assert ellipse is not None and ellipse.n_points == result.n_returned
    xy = result.table[["x_return_m", "y_return_m"]].to_numpy()
    np.testing.assert_allclose(ellipse.center_m, xy.mean(axis=0), rtol=1e-12)
    # the 95 % ellipse of a Gaussian cloud holds about 95 % of its points
    d = xy - np.array(ellipse.center_m)
    a = np.radians(ellipse.angle_deg)
    u = d @ np.array([np.cos(a), np.sin(a)])
    v = d @ np.array([-np.sin(a), np.cos(a)])
    inside = (u / ellipse.semi_axes_m[0]) ** 2 + (v / ellipse.semi_axes_m[1]) ** 2 <= 1
    assert 0.85 <= inside.mean() <= 1.0
    data = result.to_dict()
    assert data["seed"] == 5 and data["percentiles"]["miss_distance_m"]["p50"] > 0
    count = data["percentiles"]["miss_distance_m"]["n"]  # a count, not 200.0 (a studies trial)
    assert isinstance(count, int) and count == result.percentiles.loc["miss_distance_m", "n"]


def test_draws_outside_the_allowed_range_are_recorded():
    result = montecarlo(BASE, {"throw.spin_hz": Normal(1.0, 2.0)}, n=40, seed=0)
    failed = result.table["error"].notna()
    assert failed.any() and (~failed).any()
    assert (result.table.loc[failed, "throw.spin_hz"] <= 0).all()
    assert result.table.loc[failed, "error"].str.contains("throw.spin_hz").all()
    gave_up = ~failed & result.table["end_reason"].isin(["max_steps", "solver_failure"])
    assert gave_up.any()  # a slow spin the paper model cannot fly to the end
    # a throw the solver gave up on ended where the integrator did: out of the percentiles, and
    # counted as failed everywhere (the new-user trial of 2026-12-25: the percentiles held a
    # 290 m "miss" of one, and the stdout line, the warning and the JSON gave three counts)
    assert result.percentiles.loc["miss_distance_m", "n"] == (~failed & ~gave_up).sum()
    assert (result.n_errors, result.n_gave_up) == (failed.sum(), gave_up.sum())
    data = result.to_dict()
    assert data["n_failed"] == result.n_failed == failed.sum() + gave_up.sum()
    assert result.configs[int(np.flatnonzero(failed)[0])] is None
    assert catch_ellipse(result.table.iloc[:0]) is None


def test_distribution_text():
    assert parse_distribution("normal(20,1)") == Normal(20.0, 1.0)
    assert parse_distribution(" uniform( 9 , 11 ) ") == Uniform(9.0, 11.0)
    assert parse_distribution("triangular(60, 75, 85)") == Triangular(60.0, 75.0, 85.0)
    assert parse_disperse("throw.spin_hz=uniform(9,11)") == ("throw.spin_hz", Uniform(9.0, 11.0))
    for bad in ("gauss(1,2)", "normal(1)", "normal(1,-1)", "uniform(3,1)", "normal(a,b)"):
        with pytest.raises(ValueError):
            parse_distribution(bad)
    with pytest.raises(ValueError, match="unknown key"):
        parse_disperse("throw.spinn=normal(1,1)")
