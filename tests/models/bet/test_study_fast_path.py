"""The study fast path (issue 22): a throw's change validates only its node, the planform's
elements and mass properties are reused between flights of one boomerang node, and so are the
packed kernel parameters between throws.

Oracle: the same flight set up from scratch (the whole tree validated from its dict, so a new
``boomerang`` node and a cache miss). Bit-for-bit is right here: both flights run on this
machine, in this process, through the same compiled kernel.
"""

import numpy as np
import pytest

import boomsim
from boomsim.config import config_from_dict
from boomsim.models.bet import model as bm


@pytest.mark.parametrize("preset", ["triblader-98g", "azuma-120"])
def test_a_flight_through_the_shared_node_is_the_flight_set_up_from_scratch(preset):
    base = config_from_dict(
        {"boomerang": {"preset": preset}, "model": {"name": "bet"}, "solver": {"max_time_s": 1.0}}
    )
    boomsim.simulate(base)  # fills the cache for base.boomerang
    changes = {"throw.speed_mps": 23.0, "throw.spin_hz": 11.0, "throw.handedness": "left"}
    shared = boomsim.override(base, changes)
    assert shared.boomerang is base.boomerang
    data = base.to_dict()
    data["throw"].update(speed_mps=23.0, spin_hz=11.0, handedness="left")
    fresh = config_from_dict(data)
    assert fresh.boomerang is not base.boomerang
    a, b = boomsim.simulate(shared), boomsim.simulate(fresh)
    np.testing.assert_array_equal(a.state, b.state)
    assert a.summary() == b.summary()


def test_the_cached_elements_are_read_only():
    """The cache hands one geometry to every flight of a node: nothing may write it."""
    config = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    _, geometry = bm._geometry(config, None)
    assert bm._geometry(config, None)[1] is geometry
    with pytest.raises(ValueError, match="read-only"):
        geometry.r_b[0, 0] = 1.0


def test_the_cache_is_bounded():
    for i in range(bm._GEOMETRY_CACHE_SIZE + 3):
        config = config_from_dict({"boomerang": {"radius_m": 0.15 + 0.001 * i}})
        bm._geometry(config, None)
    assert len(bm._GEOMETRY_CACHE) <= bm._GEOMETRY_CACHE_SIZE


def test_the_cache_survives_threads_that_fill_it_at_once():
    """Worker threads fly 6-DOF cases at once: evicting while another thread inserts must not
    raise (a dict changed during iteration), and the cache stays bounded."""
    from concurrent.futures import ThreadPoolExecutor

    configs = [config_from_dict({"boomerang": {"radius_m": 0.14 + 0.0005 * i}}) for i in range(64)]
    with ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(lambda c: bm._geometry(c, None), configs))
    assert len(results) == 64 and all(g.r_b.shape[1] == 3 for _, g in results)
    assert len(bm._GEOMETRY_CACHE) <= bm._GEOMETRY_CACHE_SIZE


def test_the_throws_of_one_node_share_one_packed_params():
    """The packed kernel parameters are reused between throws (a throw does not change them),
    and packed again for whatever does: the air, the model's options, the hand (the mirrored
    twin's zero wind is -0.0, and a zero's sign can reach the last bit of a flight)."""
    base = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    params = bm._params(base)[0]
    throw = boomsim.override(base, {"throw.speed_mps": 21.5, "throw.launch_angle_deg": 70.0})
    assert bm._params(throw)[0] is params
    for other in (
        {"air.density_kgpm3": 1.1},
        {"model.inflow_gradient": False},
        {"throw.handedness": "left"},
    ):
        assert bm._params(boomsim.override(base, other))[0] is not params, other
    fresh = bm._packed(*bm._geometry(base, None), *_pack_inputs(base))
    assert fresh is params  # the same key: the cache's entry
    bm._PARAMS_CACHE.clear()
    repacked = bm._params(base)[0]
    assert repacked is not params
    for field, value in params._asdict().items():
        np.testing.assert_array_equal(getattr(repacked, field), value, err_msg=field)


def _pack_inputs(config):
    """The section, air, wind and options that ``bm._params`` packs for ``config``."""
    captured = {}
    original = bm._packed

    def spy(mass, geometry, section, air, wind, options):
        captured.update(section=section, air=air, wind=wind, options=options)
        return original(mass, geometry, section, air, wind, options)

    bm._packed = spy
    try:
        bm._params(config)
    finally:
        bm._packed = original
    return captured["section"], captured["air"], captured["wind"], captured["options"]


def test_the_params_cache_is_bounded_under_threads():
    from concurrent.futures import ThreadPoolExecutor

    base = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    configs = [boomsim.override(base, {"air.density_kgpm3": 1.0 + 0.01 * i}) for i in range(40)]
    with ThreadPoolExecutor(max_workers=8) as pool:
        packed = list(pool.map(lambda c: bm._params(c)[0], configs))
    assert [p.rho for p in packed] == [c.air.density_kgpm3 for c in configs]
    assert len(bm._PARAMS_CACHE) <= bm._PARAMS_CACHE_SIZE


def test_params_of_hands_out_copies_that_cannot_reach_the_cache():
    """``params_of`` is public: what a caller writes into its arrays must not reach the packed
    parameters the flights share."""
    config = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    before = boomsim.simulate(config)
    mine = bm.params_of(config)
    assert mine.elements is not bm._params(config)[0].elements
    mine.elements[:, 9] *= 2.0  # doubled chords in the caller's copy only
    after = boomsim.simulate(config)
    np.testing.assert_array_equal(before.state, after.state)


def test_threads_that_fly_one_shared_params_at_once_fly_the_serial_flights():
    """The element sums write a scratch (``Params.work``): each call of ``integrate_bet`` gets
    its own, so flights that share one ``Params`` on several threads at once (as a study's share
    the cache's) are the flights flown one after the other, bit for bit, and the shared scratch
    is never written (a ``params_of`` copy: no other test can have written its scratch)."""
    from concurrent.futures import ThreadPoolExecutor

    from boomsim.models.bet.dynamics import integrate_bet

    base = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    params = bm.params_of(base)
    starts = [
        bm._initial_state(boomsim.override(base, {"throw.speed_mps": 20.0 + k})) for k in range(6)
    ]

    def fly(y0):
        return integrate_bet(params, y0, 1.5, 1e-5, 1e-7).y

    serial = [fly(y0) for y0 in starts]
    with ThreadPoolExecutor(max_workers=3) as pool:
        threaded = list(pool.map(fly, starts))
    for a, b in zip(serial, threaded, strict=True):
        np.testing.assert_array_equal(a, b)
    assert not params.work.any()


def test_a_scratch_fits_the_element_table_it_is_made_for():
    """``with_scratch`` sizes the scratch from the element table (a ``Params`` whose table was
    replaced by a longer one gets one that fits), and an element sum handed a scratch too small
    for its table makes its own: the loads equal those with a fitting scratch, bit for bit."""
    from boomsim.models.bet import aero
    from boomsim.models.bet.layout import WORK_ROWS
    from boomsim.models.bet.params import with_scratch

    config = config_from_dict({"boomerang": {"preset": "triblader-98g"}, "model": {"name": "bet"}})
    params = bm.params_of(config)
    n = params.elements.shape[0]
    longer = params._replace(elements=np.vstack([params.elements, params.elements]))
    assert with_scratch(longer).work.shape == (WORK_ROWS, 2 * n)
    inflow = (0.4, 0.0, 0.0, (1.0, 0.0), (0.0, 1.0), 0.2)
    state = (-20.0, 1.0, 2.0, 0.5, -0.3, 60.0)
    fitting = aero._element_sum_phased(with_scratch(params), *state, inflow)
    for shape in ((WORK_ROWS, 1), (1, n)):  # too few columns, too few rows
        small = aero._element_sum_phased(params._replace(work=np.zeros(shape)), *state, inflow)
        assert fitting == small, shape
