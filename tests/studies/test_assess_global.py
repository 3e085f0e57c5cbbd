"""``assess`` gives one verdict per design: its search covers the envelope and ignores the
config's throw (issue: the same tri-blader was "0 %" from one start and "30 %" from another).

Oracle: invariance — the same design with different starting throws gets the same throw, the
same verdict and the same number of flights searched.
"""

from __future__ import annotations

import pytest

from boomsim import default_config, override
from boomsim.studies.assess import GLOBAL_POINTS, assess
from boomsim.studies.tune import tune

STARTS = (
    {},
    {"throw.speed_mps": 28.0, "throw.spin_hz": 6.0, "throw.launch_angle_deg": 60.0},
    {"throw.speed_mps": 15.0, "throw.spin_hz": 15.0, "throw.launch_angle_deg": 85.0},
)


def test_verdict_does_not_depend_on_the_starting_throw():
    results = [assess(override(default_config(), start), n=8, backend="serial") for start in STARTS]
    first = results[0]
    assert first.tuning.nfev >= GLOBAL_POINTS[3]
    for other in results[1:]:
        assert other.throw == first.throw
        assert other.returned == first.returned
        assert other.catch_rate == first.catch_rate
        assert other.tuning.nfev == first.tuning.nfev
    assert f"flew {first.tuning.nfev} throws" in first.message


def test_global_points_is_checked():
    with pytest.raises(ValueError, match=r"global_points = -1: .*\[0, inf\)"):
        tune(default_config(), global_points=-1)


def test_the_global_stage_stays_inside_the_flight_budget():
    """``max_flights`` below ``global_points``: the search flies the first ``max_flights`` Sobol
    points and no more (it flew all 64 before); a budget above them leaves them whole."""
    keys = ("throw.speed_mps", "throw.spin_hz", "throw.launch_angle_deg")
    small = tune(default_config(), keys, global_points=64, max_flights=10)
    assert small.nfev == 10
    whole = tune(default_config(), keys, global_points=8, max_flights=9)
    assert 8 <= whole.nfev <= 9
