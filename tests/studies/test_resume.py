"""Interrupted studies resume without recomputing; outputs readable by pandas."""

import pandas as pd
import pytest

import boomsim
from boomsim.studies import sweep

BASE = boomsim.default_config()
VARY = {"throw.speed_mps": [15.0, 18.0, 21.0, 24.0, 27.0], "throw.spin_hz": [8.0, 10.0, 12.0, 14.0]}


class Stop(Exception):
    pass


def test_resume_after_interruption_computes_only_the_rest(tmp_path):
    full = sweep(BASE, VARY, backend="serial", chunk_size=3).table
    out = tmp_path / "r.parquet"
    calls = []

    def killer(done, total):
        calls.append(done)
        if len(calls) == 3:  # after two chunks (the first call is the start)
            raise Stop

    with pytest.raises(Stop):
        sweep(BASE, VARY, backend="serial", chunk_size=3, out=out, progress=killer)
    parts = sorted((tmp_path / "r.parquet.parts").glob("part-*.parquet"))
    assert len(parts) == 2 and not out.exists()
    seen = []
    resumed = sweep(
        BASE, VARY, backend="parallel", chunk_size=5, out=out, progress=lambda d, t: seen.append(d)
    )
    assert (resumed.resumed, resumed.computed) == (6, 14)
    assert seen[0] == 6 and seen[-1] == 20
    pd.testing.assert_frame_equal(resumed.table, full, check_exact=True)
    pd.testing.assert_frame_equal(pd.read_parquet(out), full, check_exact=True)
    # a finished study reruns without computing anything
    again = sweep(BASE, VARY, out=out)
    assert (again.resumed, again.computed) == (20, 0)


def _unfinished(out, vary):
    """A sweep into ``out`` interrupted after its first chunk (its parts left, no table)."""
    calls = []

    def killer(done, total):
        calls.append(done)
        if len(calls) == 2:
            raise Stop

    with pytest.raises(Stop):
        sweep(BASE, vary, backend="serial", chunk_size=1, out=out, progress=killer)
    assert not out.exists()


TWO = {"throw.speed_mps": [18.0, 20.0]}


def test_a_different_study_on_the_parts_of_an_unfinished_one_is_refused(tmp_path):
    out = tmp_path / "r.parquet"
    _unfinished(out, TWO)
    with pytest.raises(ValueError, match="different, unfinished study"):
        sweep(BASE, {"throw.speed_mps": [18.0, 21.0]}, out=out)
    assert len(list((tmp_path / "r.parquet.parts").glob("part-*"))) == 1  # its work is kept


def test_a_different_study_replaces_a_finished_ones_store(tmp_path):
    """The docs audit: the README's Monte Carlo, then docs/studies.md's on the same --out, was
    refused ("holds a different study") though the first had finished. A finished study's store
    is replaced, as its output file is; the new study computes every case and resumes none."""
    import json

    out = tmp_path / "r.parquet"
    sweep(BASE, TWO, out=out)
    other = {"throw.speed_mps": [18.0, 21.0, 24.0]}
    replaced = sweep(BASE, other, out=out)
    assert (replaced.resumed, replaced.computed) == (0, 3)
    pd.testing.assert_frame_equal(replaced.table, sweep(BASE, other).table, check_exact=True)
    assert len(list((tmp_path / "r.parquet.parts").glob("part-*"))) == 1  # the new study's
    meta = json.loads((tmp_path / "r.parquet.parts" / "study.json").read_text())
    assert meta["finished"] is True and meta["n_cases"] == 3
    assert sweep(BASE, other, out=out).resumed == 3  # and it resumes as before


def test_parts_flown_at_other_default_tolerances_are_not_resumed(tmp_path, monkeypatch):
    """The config says ``rtol = None`` (the model's default): a changed default is another study."""
    from boomsim.config import Solver

    out = tmp_path / "r.parquet"
    _unfinished(out, TWO)
    old = {**Solver.DEFAULT_TOLERANCES, "paper": (1e-8, 1e-10)}
    monkeypatch.setattr(Solver, "DEFAULT_TOLERANCES", old)
    with pytest.raises(ValueError, match="different, unfinished study"):
        sweep(BASE, TWO, out=out)


def test_parts_stored_with_other_summary_keys_are_not_resumed(tmp_path, monkeypatch):
    """The review: parts stored before ``max_height_m`` was a summary key resumed with that
    column empty (NaN in the table and in a Monte Carlo's percentiles)."""
    from boomsim.studies import _store

    out = tmp_path / "r.parquet"
    older = [k for k in boomsim.SUMMARY_KEYS if k != "max_height_m"]
    monkeypatch.setattr(_store, "_columns", lambda: older)  # as the parts were stored
    _unfinished(out, TWO)
    monkeypatch.undo()
    with pytest.raises(ValueError, match="different, unfinished study"):
        sweep(BASE, TWO, out=out)
    sweep(BASE, TWO, out=tmp_path / "done.parquet")  # finished with the older keys ...
    monkeypatch.setattr(_store, "_columns", lambda: older)
    sweep(BASE, TWO, out=tmp_path / "old.parquet")
    monkeypatch.undo()
    again = sweep(BASE, TWO, out=tmp_path / "old.parquet")  # ... is flown again, not resumed
    assert (again.resumed, again.computed) == (0, 2)
    assert again.table["max_height_m"].notna().all()


def test_csv_output_and_columns(tmp_path):
    out = tmp_path / "r.csv"
    result = sweep(
        BASE, {"throw.speed_mps": [18.0, 20.0], "throw.launch_angle_deg": [75, 99]}, out=out
    )
    table = pd.read_csv(out)
    assert list(table.columns) == list(result.table.columns)
    assert list(table.columns[:3]) == ["case", "throw.speed_mps", "throw.launch_angle_deg"]
    for key in (*boomsim.SUMMARY_KEYS, "x_return_m", "y_return_m", "error"):
        assert key in table.columns
    assert table["error"].notna().tolist() == [False, True, False, True]
    assert table["miss_distance_m"].isna().tolist() == [False, True, False, True]
    assert result.configs[1].throw.launch_angle_deg == 99  # a valid config the model refuses
    assert result.configs[2].throw.speed_mps == 20.0


def test_bad_inputs_are_value_errors():
    with pytest.raises(ValueError, match=r"throw\.sped"):
        sweep(BASE, {"throw.sped": [1.0]})
    with pytest.raises(ValueError, match="no values"):
        sweep(BASE, {"throw.speed_mps": []})
    with pytest.raises(ValueError, match=r"\.parquet or \.csv"):
        sweep(BASE, {"throw.speed_mps": [20.0]}, out="r.txt")


def test_a_second_run_on_a_store_in_use_is_refused_at_once(tmp_path):
    """A studies trial: two studies started at once into one --out mixed their parts. Oracle:
    the lock a first run holds (taken here as a run takes it), refused for a second one, the
    same study or another; free again once the first has closed."""
    from boomsim.studies._store import PartStore

    out = tmp_path / "r.parquet"
    first = PartStore(out, "study-a", "sweep", 2)
    first.open()
    with pytest.raises(ValueError, match="another boomsim run is writing there now"):
        sweep(BASE, TWO, out=out)
    first.close()
    assert sweep(BASE, TWO, out=out).computed == 2  # "study-a" left no part: replaced


def test_an_out_that_is_a_folder_is_refused_before_any_flight(tmp_path):
    out = tmp_path / "r.parquet"
    out.mkdir()
    flown = []
    with pytest.raises(ValueError, match="is a folder; the study table is a file"):
        sweep(BASE, TWO, out=out, progress=lambda d, t: flown.append(d))
    assert flown == [] and not list(tmp_path.glob("*.tmp"))


def test_a_damaged_study_json_is_named_with_the_way_out(tmp_path):
    out = tmp_path / "r.parquet"
    (tmp_path / "r.parquet.parts").mkdir()
    (tmp_path / "r.parquet.parts" / "study.json").write_text("garbage")
    with pytest.raises(ValueError, match=r"study.json is not a study's metadata .* remove"):
        sweep(BASE, TWO, out=out)


def test_parts_of_other_sources_are_not_resumed(tmp_path, monkeypatch):
    """A studies trial: the fingerprint had only the version, which stays 0.1.0 while the
    models change, so parts flown by other code resumed into a new table."""
    from boomsim.numerics import jit

    out = tmp_path / "r.parquet"
    monkeypatch.setattr(jit, "sources_hash", lambda: "other sources")
    _unfinished(out, TWO)
    monkeypatch.undo()
    with pytest.raises(ValueError, match="different, unfinished study"):
        sweep(BASE, TWO, out=out)
