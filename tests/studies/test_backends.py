"""Serial = parallel (numba prange) = Dask LocalCluster, bit for bit; Dask resumes too."""

import pandas as pd
import pytest

import boomsim
from boomsim.studies import montecarlo, sweep
from boomsim.studies._engine import warm_up

distributed = pytest.importorskip("distributed")

BASE = boomsim.default_config()
VARY = {
    "throw.speed_mps": [16.0, 20.0, 24.0],
    "throw.launch_angle_deg": [60.0, 70.0, 75.0, 80.0, 95.0],  # 95° fails in the paper model
    "throw.handedness": ["right", "left"],
}


@pytest.fixture(scope="module")
def client():
    warm_up()  # compile here once, the workers load the cache
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_sweep_identical_on_every_backend(client):
    serial = sweep(BASE, VARY, backend="serial", chunk_size=7).table
    parallel = sweep(BASE, VARY, backend="parallel", chunk_size=11).table
    dask = sweep(BASE, VARY, scheduler=client, chunk_size=4).table
    assert len(serial) == 30
    assert serial["error"].notna().sum() == 6  # the 95° cases, recorded not raised
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)
    pd.testing.assert_frame_equal(serial, dask, check_exact=True)


def test_parallel_default_chunks_and_interleaved_threads_equal_serial():
    """The parallel batch (every T-th case per thread, one serial chunk per thread and chunk)
    gives the serial table; a key column's dtype does not depend on where chunks are cut (a
    chunk of only ``None`` would be ``object``, one with numbers ``float64``)."""
    import numba

    from boomsim.studies._engine import DEFAULT_CHUNK, default_chunk_size

    vary = {**VARY, "solver.rtol": [None, 1e-7]}
    parallel = sweep(BASE, vary, backend="parallel").table
    serial = sweep(BASE, vary, backend="serial", chunk_size=1).table
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)
    assert str(serial["solver.rtol"].dtype) == "float64"
    assert serial["solver.rtol"].isna().sum() == 30
    threads = numba.get_num_threads()
    assert default_chunk_size(BASE, "parallel") == DEFAULT_CHUNK["paper"] * threads
    bet = boomsim.override(BASE, {"model.name": "bet"})
    assert default_chunk_size(bet, "parallel") == DEFAULT_CHUNK["bet"] * threads * 2


def test_montecarlo_identical_on_dask_and_resumable(client, tmp_path):
    dist = {"throw.speed_mps": "normal(20, 1)", "throw.spin_hz": "uniform(9, 11)"}
    serial = montecarlo(BASE, dist, n=40, seed=3, backend="serial")
    out = tmp_path / "mc.parquet"
    first = montecarlo(BASE, dist, n=40, seed=3, scheduler=client, chunk_size=8, out=out)
    assert first.computed == 40
    pd.testing.assert_frame_equal(serial.table, first.table, check_exact=True)
    again = montecarlo(BASE, dist, n=40, seed=3, scheduler=client, chunk_size=8, out=out)
    assert (again.computed, again.resumed) == (0, 40)
    pd.testing.assert_frame_equal(serial.table, again.table, check_exact=True)
    pd.testing.assert_frame_equal(serial.table, pd.read_parquet(out), check_exact=True)


def test_bet_cases_on_threads_equal_the_serial_ones():
    """6-DOF cases of the parallel backend fly on a thread per core: same rows as serial, and a
    bad case is still its own row."""
    bet = boomsim.override(BASE, {"model.name": "bet", "solver.max_time_s": 0.3})
    vary = {"throw.speed_mps": [18.0, 20.0, 22.0, -1.0], "throw.spin_hz": [9.0, 11.0]}
    serial = sweep(bet, vary, backend="serial").table
    parallel = sweep(bet, vary, backend="parallel", chunk_size=8).table
    assert serial["error"].notna().sum() == 2 and (serial["model"] == "bet").sum() == 6
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)


def test_a_study_that_varies_the_model_equals_serial():
    """Cases whose change sets ``model.name`` are built where their model is flown (6-DOF
    configs on the worker threads, paper ones for the compiled batch): the same rows as one
    after the other, bad values as error rows in both models."""
    base = boomsim.override(BASE, {"solver.max_time_s": 0.3})
    vary = {"model.name": ["paper", "bet"], "throw.speed_mps": [20.0, -1.0, 22.0]}
    serial = sweep(base, vary, backend="serial", chunk_size=1).table
    parallel = sweep(base, vary, backend="parallel").table
    assert list(serial["model"].fillna("-")) == ["paper", "-", "paper", "bet", "-", "bet"]
    assert serial["error"].notna().sum() == 2
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)


def test_optimize_on_dask_is_the_serial_search(client):
    """optimize's generations on a Dask cluster give the serial search, design for design
    (issue 21: the optimiser runs on all cores and Dask like the other studies)."""
    from boomsim.studies.optimize import optimize

    kwargs = dict(budget=24, seed=3)
    vary = {"throw.launch_angle_deg": (65.0, 80.0), "throw.spin_hz": (8.0, 12.0)}
    serial = optimize(BASE, vary, "accuracy", backend="serial", **kwargs)
    dask = optimize(BASE, vary, "accuracy", scheduler=client, **kwargs)
    assert len(serial.table) == 24
    pd.testing.assert_frame_equal(serial.table, dask.table, check_exact=True)


def test_streamed_bet_chunks_equal_serial_with_chunks_that_set_the_model():
    """A 6-DOF study on the parallel backend streams its cases through one pool (the next
    chunk queued behind the current one): the same rows as serial, in order, also when a chunk
    has a case that sets the model (run as a chunk of its own, after those before it)."""
    bet = boomsim.override(BASE, {"model.name": "bet", "solver.max_time_s": 0.3})
    vary = {"model.name": ["bet", "paper"], "throw.speed_mps": [20.0, -1.0, 22.0]}
    serial = sweep(bet, vary, backend="serial", chunk_size=1).table
    parallel = sweep(bet, vary, backend="parallel", chunk_size=2).table
    assert list(serial["model"].fillna("-")) == ["bet", "-", "bet", "paper", "-", "paper"]
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)
    vary = {"throw.speed_mps": [18.0, 19.0, 20.0, 21.0, 22.0], "throw.spin_hz": [9.0, 11.0]}
    serial = sweep(bet, vary, backend="serial").table
    parallel = sweep(bet, vary, backend="parallel", chunk_size=3).table
    pd.testing.assert_frame_equal(serial, parallel, check_exact=True)


def test_a_failing_chunk_handler_stops_the_streamed_flights():
    """An error while a finished chunk is handed on (here the progress callback) reaches the
    caller, and no worker thread is left flying the queued cases."""
    import re
    import threading

    bet = boomsim.override(BASE, {"model.name": "bet", "solver.max_time_s": 0.3})
    vary = {"throw.speed_mps": [18.0 + 0.5 * i for i in range(12)]}
    calls = []

    def progress(done, total):
        calls.append(done)
        if done > 0:
            raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        sweep(bet, vary, backend="parallel", chunk_size=2, progress=progress)
    assert calls == [0, 2]
    assert not [t for t in threading.enumerate() if re.fullmatch(r"boomsim_\d+", t.name)]
