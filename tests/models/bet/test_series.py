"""The compiled series pass (:func:`boomsim.models.bet.series.flight_series`) against the numpy
array operations it replaces (``model._series_numpy``).

Oracle: the array version, the definition of each series before the compiled pass (numpy's
``norm``, ``unwrap``, ``mod``, ``clip`` and ``degrees``). The series without an inverse
trigonometric function are the same bits. θ, φ and the misalignment come from ``acos`` and
``atan2``, which numpy evaluates with its own vectorised routines and the compiled pass with the
C library's: both within an ulp of the exact value, so they differ in the last bits (measured:
at most 1.0e-13°; bound 1e-12°). The flights cover both hands, a wind (the air speed of χ), a
flight whose φ wraps past ±180° (``unwrap``), and states with NaN (NaN must stay NaN).
"""

from __future__ import annotations

import numpy as np
import pytest

import boomsim
from boomsim.models.bet import model as bet_model
from boomsim.models.bet.dynamics import integrate_bet
from boomsim.presets import returning_throw


def _flown(changes: dict):
    config = boomsim.override(boomsim.default_config(), {"model.name": "bet", **changes})
    params, geometry, _ = bet_model._params(config)
    y0 = bet_model._initial_state(config)
    rtol, atol = config.solver.tolerances("bet")
    sol = integrate_bet(params, y0, config.solver.max_time_s, rtol, atol, dt_out=0.01)
    return config, sol, float(geometry.tip_radius_m), params


#: Series from acos/atan2 (numpy's routines against the C library's) and their bound [°].
TRIGONOMETRIC = ("theta_deg", "phi_deg", "misalignment_deg")
ATOL_DEG = 1e-12

CASES = {
    "paper-v120 right": returning_throw("paper-v120"),
    "paper-v120 left, heading 40°": {
        **returning_throw("paper-v120"),
        "throw.handedness": "left",
        "throw.heading_deg": 40.0,
    },
    "wind": {**returning_throw("azuma-120"), "air.wind_mps": [2.0, -3.0, 0.0]},
    "tri-blader, heading -170°": {"boomerang.preset": "triblader-98g", "throw.heading_deg": -170.0},
}


@pytest.mark.parametrize("name", list(CASES))
def test_compiled_series_are_the_array_series(name):
    config, sol, tip, params = _flown(CASES[name])
    got = bet_model._series(config, sol.t, sol.y, tip, params)
    want = bet_model._series_numpy(config, sol.t, sol.y, tip, params)
    assert list(got) == list(want)
    for key in want:
        if key in TRIGONOMETRIC:
            np.testing.assert_allclose(got[key], want[key], rtol=0, atol=ATOL_DEG, err_msg=key)
        else:
            assert np.array_equal(got[key], want[key]), key
    if name == "paper-v120 right":  # its disc turns more than once: φ is unwrapped
        assert np.ptp(want["phi_deg"]) > 360.0


def test_nan_states_stay_nan_and_the_rest_is_unchanged():
    config, sol, tip, params = _flown(CASES["paper-v120 right"])
    y = np.array(sol.y)
    y[5, :] = np.nan  # a NaN row: every derived series NaN there, unwrap's sum NaN after it
    y[2, 6:10] = 0.0  # a zero quaternion: 0/0
    got = bet_model._series(config, sol.t, y, tip, params)
    with np.errstate(invalid="ignore"):  # numpy's 0/0 of the zero quaternion
        want = bet_model._series_numpy(config, sol.t, y, tip, params)
    for key in want:
        if key in TRIGONOMETRIC:
            np.testing.assert_allclose(got[key], want[key], rtol=0, atol=ATOL_DEG, err_msg=key)
        else:
            assert np.array_equal(got[key], want[key], equal_nan=True), key
    assert np.isnan(got["theta_deg"][5]) and np.isnan(got["phi_deg"][-1])
