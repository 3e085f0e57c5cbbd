"""The compiled batch equals ``simulate(config).summary()`` exactly (oracle: Flight.summary)."""

import itertools
import warnings

import pytest

import boomsim
from boomsim.studies._engine import case_rows, flight_row

BASE = boomsim.default_config()
CHANGES = [
    {
        "throw.speed_mps": v,
        "throw.launch_angle_deg": a,
        "throw.handedness": h,
        "throw.heading_deg": hd,
    }
    for v, a, h, hd in itertools.product(
        [12.0, 20.0, 31.0], [50.0, 75.0, 88.0], ["right", "left"], [0.0, 37.0]
    )
] + [
    {"throw.spin_hz": 2.0},  # spins down
    {"model.trim": False, "section.cl0_plus": 1.0},
    {"solver.max_time_s": 1.0},  # time limit
    {"solver.rtol": 1e-6, "solver.output_step_s": 0.05},
    {"model.pitching_moment_scale": 0.0, "model.drag": False},
]


def test_batch_rows_equal_flight_summary_bit_for_bit():
    rows = case_rows(BASE, CHANGES, parallel=False)
    rows_parallel = case_rows(BASE, CHANGES, parallel=True)
    assert rows == rows_parallel
    reasons = set()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for change, row in zip(CHANGES, rows, strict=True):
            expected = flight_row(boomsim.simulate(boomsim.override(BASE, change)))
            assert row == expected, change  # dict equality: every float identical
            reasons.add(row["end_reason"])
    assert {"returned", "time_limit"} <= reasons


def test_catch_point_is_the_position_at_flight_time():
    flight = boomsim.simulate(BASE)
    row = case_rows(BASE, [{}])[0]
    assert row["x_return_m"] == flight.series["x_m"][-1]
    assert row["y_return_m"] == flight.series["y_m"][-1]
    assert row["miss_distance_m"] == pytest.approx(
        (row["x_return_m"] ** 2 + row["y_return_m"] ** 2) ** 0.5, rel=1e-15
    )


def test_failed_cases_carry_their_error_and_an_empty_summary():
    rows = case_rows(
        BASE,
        [{"throw.speed_mps": -1.0}, {"throw.launch_angle_deg": 95.0}, {"section.k0": 5.0}, {}],
    )
    assert "throw.speed_mps" in rows[0]["error"]
    assert "launch_angle_deg" in rows[1]["error"]
    assert "trim" in rows[2]["error"]
    for row in rows[:3]:
        assert row["returned"] is None and row["miss_distance_m"] is None
    assert rows[3]["error"] is None and rows[3]["returned"] is True


def test_bet_cases_go_through_simulate():
    bet = boomsim.override(BASE, {"model.name": "bet", "solver.max_time_s": 2.0})
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            expected = flight_row(boomsim.simulate(bet))
    except boomsim.ConfigError as exc:  # the blade-element model is not wired in yet
        pytest.skip(str(exc))
    rows = case_rows(bet, [{}, {"throw.speed_mps": -3.0}], parallel=True)
    assert rows[0] == expected and rows[0]["model"] == "bet"
    assert "throw.speed_mps" in rows[1]["error"]
