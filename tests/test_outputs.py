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


def test_an_error_names_the_output_not_its_temporary_file(tmp_path):
    """A full disk said only "file too large", and a folder that cannot hold the file named the
    temporary ``.x.578095ee9804.tmp.toml`` (a hostile-input trial). Oracle: the paths given."""
    import errno

    target = tmp_path / "x.toml"
    with pytest.raises(OSError) as caught, atomic_file(target) as tmp:
        raise OSError(errno.EFBIG, "File too large")  # as write() raises it: no file name
    assert caught.value.filename == str(target) and caught.value.errno == errno.EFBIG
    with pytest.raises(OSError) as caught, atomic_file(target) as tmp:
        raise FileNotFoundError(errno.ENOENT, "No such file or directory", str(tmp))
    assert caught.value.filename == str(target)
    assert isinstance(caught.value, FileNotFoundError)  # the errno's own class
    with pytest.raises(OSError) as caught, StagedOutputs(tmp_path / "out") as staged:
        raise OSError(errno.ENOSPC, "No space left", str(staged.folder / "sub" / "a.csv"))
    assert caught.value.filename == str(tmp_path / "out" / "sub" / "a.csv")
    with pytest.raises(OSError, match=r"^boomsim's own$"), atomic_file(target):
        raise OSError("boomsim's own")  # no errno: kept as it is
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
    assert list((tmp_path / "out").iterdir()) == []
