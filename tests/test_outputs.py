"""Outputs whole or not at all, and every file written named.

Oracle: the file system after the call — the listing of the folder, compared with what the call
says it wrote.
"""

from __future__ import annotations

import pytest

import boomsim
from boomsim._io import StagedOutputs, atomic_file


@pytest.fixture(scope="module")
def flight():
    config = boomsim.override(boomsim.default_config(), {"solver.max_time_s": 0.5})
    return boomsim.simulate(config)


@pytest.mark.parametrize("name", ["f.parquet", "f.csv"])
def test_save_names_both_files_it_writes(flight, tmp_path, name):
    saved = flight.save(tmp_path / name)
    assert saved.table == tmp_path / name
    assert saved.metadata == tmp_path / "f.json"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([name, "f.json"])
    assert len(boomsim.load_flight(saved.table).series["t_s"]) == len(flight.series["t_s"])


def test_save_over_a_folder_leaves_nothing(flight, tmp_path):
    (tmp_path / "f.json").mkdir()
    with pytest.raises(IsADirectoryError, match=r"f\.json"):
        flight.save(tmp_path / "f.csv")
    assert [p.name for p in tmp_path.iterdir()] == ["f.json"]  # the folder, nothing else


def test_atomic_file_keeps_the_old_file_on_failure(tmp_path):
    target = tmp_path / "a.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError), atomic_file(target) as tmp:
        tmp.write_text("half")
        raise RuntimeError("disk full")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_staged_outputs_move_all_or_none(tmp_path):
    (tmp_path / "b.png").mkdir()
    with pytest.raises(IsADirectoryError, match=r"b\.png"), StagedOutputs(tmp_path) as staged:
        (staged.folder / "a.csv").write_text("1")
        (staged.folder / "b.png").write_text("2")
    assert [p.name for p in tmp_path.iterdir()] == ["b.png"]
    with StagedOutputs(tmp_path / "new") as staged:
        (staged.folder / "a.csv").write_text("1")
    assert staged.written == [tmp_path / "new" / "a.csv"]
    assert [p.name for p in (tmp_path / "new").iterdir()] == ["a.csv"]
