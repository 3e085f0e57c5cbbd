"""Fitting a measured track (issue 15).

Oracles: synthetic tracks flown by boomsim with known values (the truth), Gaussian noise of known
σ (so the fitted values must fall within their reported error bars at the rates the normal and
χ² laws give), the paper model's dimensional structure (only ρ/m enters, so mass and density
cannot be told apart), an exact rigid transform (closed-form frame), and finite differences for
the analytic Jacobian columns.
"""

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest
from scipy import stats

import boomsim
from boomsim.studies import _fit_model as fm
from boomsim.studies.fit import fit, synthetic_track
from boomsim.studies.track import Track

TRUE = {"throw.speed_mps": 22.0, "throw.spin_hz": 11.0, "throw.launch_angle_deg": 72.0}
CONFIG = boomsim.override(boomsim.default_config(), TRUE)
FRAME = {"x0_m": 3.0, "y0_m": -2.0, "heading_deg": 30.0}
FREE = list(TRUE)


def _times(seed, n, start=0.2, end=4.0, gap=(1.6, 2.3)):
    """Irregular sample times with a dropped segment, after the release, before the catch."""
    rng = np.random.default_rng(seed)
    t = np.sort(rng.uniform(start, end, 2 * n))
    t = t[(t < gap[0]) | (t > gap[1])]
    return np.sort(rng.choice(t, n, replace=False))


def fm_z_note():
    return (
        "the paper's level-flight model keeps the release height: z_m is not compared "
        "(fit with --model bet to use it)"
    )


def _truth(result, config=CONFIG, frame=FRAME):
    values = {k: fm.start_value(config, k) for k in result.fitted if not k.startswith("frame.")}
    values.update({f"frame.{k}": v for k, v in frame.items()})
    values.setdefault("frame.t0_s", 0.0)
    return {k: values[k] for k in result.fitted}


@pytest.mark.parametrize(("sigma", "ground"), [(0.02, True), (0.10, False)])
def test_recovers_every_free_value_within_three_sigma(sigma, ground):
    track = synthetic_track(
        CONFIG, _times(1, 150), sigma_m=sigma, frame=FRAME, seed=2, ground=ground
    )
    result = fit(track, boomsim.default_config(), FREE)
    assert result.converged, result.message
    truth = _truth(result)
    assert set(result.fitted) == {*FREE, "frame.x0_m", "frame.y0_m", "frame.heading_deg"}
    for key, value in result.fitted.items():
        assert abs(value - truth[key]) < 3 * result.stderr[key], (key, value, result.stderr[key])
    # noise-limited: RMS distance of 2-D residuals is σ·√2 (χ² with 2 dof per point), 15 % slack
    assert result.rms_m == pytest.approx(sigma * math.sqrt(2), rel=0.15)
    assert result.dof == 150 * 2 - 6 and result.n_points == 150
    assert result.reduced_chi2 == pytest.approx(1.0, abs=0.25)
    # the only note: a level-flight model does not use the measured height
    assert result.warnings == (() if ground else (fm_z_note(),))


def test_error_bars_are_honest_over_seeds():
    """Over 24 seeds, the recovered values scatter as their reported covariance says.

    Two statistics, both exact for independent seeds: the count of values inside ±2σ is
    binomial(72, 0.9545), and the sum of the Mahalanobis distances Δᵀ C⁻¹ Δ over seeds is χ² with
    72 degrees of freedom (too large error bars show as too small a sum, which the count alone
    cannot catch). Both must fall inside their central 99.9 % ranges.
    """
    seeds, free = 24, ["throw.speed_mps", "throw.launch_angle_deg"]
    inside, mahalanobis, n_values = 0, 0.0, 0
    for seed in range(seeds):
        track = synthetic_track(CONFIG, _times(seed, 40), sigma_m=0.05, frame=FRAME, seed=seed)
        result = fit(track, CONFIG, free, frame={"x0_m": 3.0, "y0_m": -2.0}, start="config")
        truth = _truth(result)
        keys = list(result.fitted)
        delta = np.array([result.fitted[k] - truth[k] for k in keys])
        se = np.array([result.stderr[k] for k in keys])
        cov = result.correlation * np.outer(se, se)
        inside += int(np.sum(np.abs(delta) <= 2 * se))
        mahalanobis += float(delta @ np.linalg.solve(cov, delta))
        n_values += len(keys)
    assert n_values == seeds * 3  # speed, launch angle and the heading of the frame
    p = stats.norm.cdf(2) - stats.norm.cdf(-2)
    lo, hi = stats.binom.ppf([0.0005, 0.9995], n_values, p)
    assert lo <= inside <= hi, (inside, lo, hi)
    lo, hi = stats.chi2.ppf([0.0005, 0.9995], n_values)
    assert lo <= mahalanobis <= hi, (mahalanobis, lo, hi)


def test_release_time_on_the_track_clock_is_estimated_when_free():
    t = _times(3, 120) + 1.7  # the tracker's clock started 1.7 s before the release
    track = synthetic_track(
        CONFIG, t, sigma_m=0.03, frame={**FRAME, "t0_s": 1.7}, seed=4, ground=True
    )
    result = fit(track, CONFIG, [*FREE, "frame.t0_s"], frame={"t0_s": 1.6})
    assert result.converged, result.message
    assert abs(result.fitted["frame.t0_s"] - 1.7) < 3 * result.stderr["frame.t0_s"]
    assert result.stderr["frame.t0_s"] < 0.01


def test_a_robust_loss_shrugs_off_outliers():
    track = synthetic_track(CONFIG, _times(5, 120), sigma_m=0.03, frame=FRAME, seed=6)
    pos = track.positions_m.copy()
    pos[::15, :2] += 3.0  # 8 samples 4 m off: a tracker that jumped to another object
    bad = Track(t_s=track.t_s, positions_m=pos, sigma_m=track.sigma_m)
    plain = fit(bad, CONFIG, FREE, start="config")
    robust = fit(bad, CONFIG, FREE, loss="soft_l1", start="config")
    speed = TRUE["throw.speed_mps"]
    assert abs(robust.fitted["throw.speed_mps"] - speed) < 3 * robust.stderr["throw.speed_mps"]
    assert abs(plain.fitted["throw.speed_mps"] - speed) > abs(
        robust.fitted["throw.speed_mps"] - speed
    )


def test_a_poor_start_is_rescued_by_the_grid():
    track = synthetic_track(CONFIG, _times(7, 100), sigma_m=0.03, frame=FRAME, seed=8)
    poor = boomsim.override(
        CONFIG, {"throw.speed_mps": 12.0, "throw.spin_hz": 24.0, "throw.launch_angle_deg": 50.0}
    )
    result = fit(track, poor, FREE)
    assert result.converged and result.rms_m < 0.1, result.message
    for key in FREE:
        assert abs(result.fitted[key] - TRUE[key]) < 3 * result.stderr[key]


def test_mass_and_density_cannot_be_told_apart():
    """In the paper model forces and moments scale with ρ and the inertias with m (I = m R²/3
    by default), so the path depends on ρ/m only: a flat direction, named in a warning."""
    track = synthetic_track(CONFIG, _times(9, 80), sigma_m=0.03, frame=FRAME, seed=9)
    result = fit(track, CONFIG, ["throw.speed_mps", "boomerang.mass_kg", "air.density_kgpm3"])
    text = " ".join(result.warnings)
    assert "near-singular Jacobian" in text
    assert "boomerang.mass_kg and air.density_kgpm3" in text
    assert math.isinf(result.stderr["boomerang.mass_kg"])
    assert result.to_dict()["stderr"]["boomerang.mass_kg"] is None
    assert math.isfinite(result.stderr["throw.speed_mps"])
    json.dumps(result.to_dict(), allow_nan=False)


def test_a_key_without_effect_is_named():
    """The paper model ignores the disc angle of attack (its level flight assumes α = 0)."""
    track = synthetic_track(CONFIG, _times(10, 60), sigma_m=0.03, frame=FRAME, seed=10)
    result = fit(track, CONFIG, ["throw.speed_mps", "throw.disc_aoa_deg"], start="config")
    assert any("throw.disc_aoa_deg does not change the path" in w for w in result.warnings)
    assert math.isinf(result.stderr["throw.disc_aoa_deg"])


def test_the_paper_model_fitted_to_a_6dof_flight_reports_a_large_rms():
    from boomsim.presets import returning_throw

    bet = boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        flight = boomsim.simulate(bet)
    keep = slice(5, None, 4)
    track = Track(
        t_s=flight.t[keep],
        positions_m=np.column_stack([flight.series[k][keep] for k in ("x_m", "y_m", "z_m")]),
    )
    result = fit(track, boomsim.default_config(), FREE, model="paper")
    assert result.converged, result.message
    assert result.rms_m > 0.5  # the models' paths differ by metres (docs/model.md)
    assert "does not explain this track" in result.message
    assert any("z_m is not compared" in w for w in result.warnings)


def test_frame_in_closed_form_recovers_an_exact_rigid_transform():
    """Noise-free: the closed-form heading and origin are the ones the track was made with."""
    track = synthetic_track(CONFIG, _times(11, 50), frame=FRAME, ground=True)
    problem = fm.Problem(
        user_config=CONFIG,
        config=fm.fit_config(CONFIG, 4.0),
        keys=(),
        frame_keys=fm.FRAME_ESTIMATED,
        frame_fixed=dict.fromkeys(fm.FRAME_KEYS, 0.0),
        track=track,
        dims=2,
        sigma=np.ones((50, 2)),
        bounds_q=(np.zeros(0), np.zeros(0)),
    )
    frame = fm.align_frame(problem, problem.path([]), dict(problem.frame_fixed))
    assert frame["frame.heading_deg"] == pytest.approx(30.0, abs=1e-9)
    assert frame["frame.x0_m"] == pytest.approx(3.0, abs=1e-9)
    assert frame["frame.y0_m"] == pytest.approx(-2.0, abs=1e-9)


def test_analytic_frame_columns_match_finite_differences():
    track = synthetic_track(CONFIG, _times(12, 40), sigma_m=0.05, frame=FRAME, seed=12)
    problem = fm.Problem(
        user_config=CONFIG,
        config=fm.fit_config(CONFIG, 4.0),
        keys=("throw.speed_mps",),
        frame_keys=fm.FRAME_KEYS,
        frame_fixed=dict.fromkeys(fm.FRAME_KEYS, 0.0),
        track=track,
        dims=3,
        sigma=track.sigma_m,
        bounds_q=(np.array([0.0]), np.array([60.0])),
    )
    p = np.array([22.0, 3.0, -2.0, 30.0, 0.05])
    jac = problem.jacobian(p)
    for j, h in zip(range(1, 5), (1e-6, 1e-6, 1e-6, 1e-7), strict=True):
        up, down = p.copy(), p.copy()
        up[j] += h
        down[j] -= h
        fd = (problem.residuals(up) - problem.residuals(down)) / (2 * h)
        np.testing.assert_allclose(jac[:, j], fd, rtol=1e-5, atol=1e-6 * np.abs(fd).max())


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"free": ["throw.heading_deg"]}, "frame.heading_deg"),
        ({"free": ["section.cl0_plus"]}, "model.trim = false"),
        ({"free": ["boomerang.blades"]}, "real numbers"),
        ({"free": ["throw.sped"]}, "unknown key"),
        ({"free": ["frame.z0_m"]}, "unknown frame key"),
        ({"free": ["solver.rtol"]}, "solver settings"),
        ({"free": []}, "no free keys"),
        ({"loss": "l2"}, "loss = 'l2'"),
        ({"start": "best"}, "start = 'best'"),
        ({"frame": {"roll_deg": 1.0}}, "unknown key 'roll_deg'"),
        ({"bounds": {"throw.speed_mps": (30.0, 70.0)}}, "inside the allowed range"),
        ({"sigma_m": -1.0}, r"sigma_m = -1: allowed range \[1e-06, 500\] m"),
    ],
)
def test_bad_fit_arguments_give_one_clear_error(kwargs, match):
    track = synthetic_track(CONFIG, _times(13, 10), frame=FRAME, ground=True)
    with pytest.raises(ValueError, match=match):
        fit(track, CONFIG, **kwargs)


def test_result_exports_a_config_ready_to_fly(tmp_path):
    track = synthetic_track(CONFIG, _times(14, 60), sigma_m=0.03, frame=FRAME, seed=14)
    result = fit(track, boomsim.default_config(), FREE, start="config")
    path = tmp_path / "fitted.toml"
    path.write_text(result.to_toml())
    again = boomsim.load_config(path)
    for key in FREE:
        assert fm.start_value(again, key) == pytest.approx(result.fitted[key], rel=1e-12)
    assert again.solver == boomsim.default_config().solver  # the fit's tolerances stay inside
    table = result.to_pandas()
    assert {"x_fit_m", "y_residual_m"} <= set(table.columns) and len(table) == 60
    files = result.plot(tmp_path)
    assert [p.name for p in files] == ["fit_top.png", "fit_side.png", "fit_residuals.png"]
    assert boomsim.fit is fit


def test_path_interpolation_between_output_times():
    """The local cubic between 0.01 s samples against a flight output every 0.001 s (oracle):
    the error bound h⁴·|x⁗|/24 is below 1e-6 m; measured 4e-8 m."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        coarse = fm.fly_path(CONFIG)
        fine = fm.fly_path(boomsim.override(CONFIG, {"solver.output_step_s": 0.001}))
    tau = np.linspace(0.0, coarse.t_end, 997)
    pos, vel = coarse.at(tau)
    ref, ref_vel = fine.at(tau)
    assert np.abs(pos - ref).max() < 2e-7
    assert np.abs(vel - ref_vel).max() < 1e-4
    beyond, _ = coarse.at(np.array([coarse.t_end + 0.5]))  # straight on past the end
    end, end_vel = coarse.at(np.array([coarse.t_end]))
    np.testing.assert_allclose(beyond, end + 0.5 * end_vel, atol=1e-12)


def test_a_6dof_fit_recovers_the_shipped_example_track():
    """docs/fitting.md's 6-DOF worked example. Oracle: the synthetic track's own truth (its first
    line; ``scripts/make_example_tracks.py``), each fitted value within 3 of its σ and the RMS at
    the noise (√3 · 3 cm for x, y, z). At the 6-DOF default tolerances the path jitters by up to
    0.16 m between nearby throws and this fit stopped at 3.3 times the noise (``no fit``); the
    fit's own tolerances (``FIT_TOLERANCES``) are what this holds."""
    from boomsim.config import load_config
    from boomsim.studies.track import load_track

    root = Path(__file__).resolve().parents[2] / "examples" / "tracks"
    track = load_track(root / "bet_3d.csv")
    config = load_config(root / "bet_start.toml")
    free = [f"throw.{k}" for k in ("speed_mps", "spin_hz", "launch_angle_deg", "elevation_deg")]
    free.append("throw.disc_aoa_deg")
    truth = {
        "throw.speed_mps": 30.0,
        "throw.spin_hz": 19.7,
        "throw.launch_angle_deg": 73.6,
        "throw.elevation_deg": 4.1,
        "throw.disc_aoa_deg": 1.0,
        "frame.x0_m": 4.0,
        "frame.y0_m": -2.5,
        "frame.heading_deg": 35.0,
    }
    header = (root / "bet_3d.csv").read_text(encoding="utf-8").splitlines()[0]
    for key, value in truth.items():
        assert f"{key} = {value}" in header  # the oracle is the file's own
    result = fit(track, config, free)
    assert result.converged and result.success, result.message
    for key, value in truth.items():
        # measured: every value within 1.8 σ (spin 1.7, frame.y0 1.5, disc incidence 1.2)
        assert abs(result.fitted[key] - value) < 3.0 * result.stderr[key], key
    assert result.rms_m == pytest.approx(math.sqrt(3.0) * 0.03, rel=0.15)  # measured 0.0505 m


def test_a_track_whose_clock_starts_late_is_told_to_give_t0(tmp_path):
    """A thrower's trial: a track timed from 12.5 s got "no fit … ends before 101 of the
    samples" and no word of the clock. Oracle: the track's own first time, which the message
    hands back as the value to give."""
    import pandas as pd

    flight = boomsim.simulate(boomsim.default_config())
    s = flight.series
    table = pd.DataFrame({"t_s": s["t_s"] + 12.5, "x_m": s["x_m"], "y_m": s["y_m"]}).iloc[::6]
    result = boomsim.fit(
        table,
        boomsim.default_config(),
        free=["throw.speed_mps"],
        frame={"heading_deg": 0.0, "x0_m": 0.0, "y0_m": 0.0},
    )
    first = f"{table['t_s'].iloc[0]:.2f}"
    assert any(f"--frame t0_s={first}" in w for w in result.warnings), result.warnings
