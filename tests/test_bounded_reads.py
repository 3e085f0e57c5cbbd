"""Every file boomsim reads goes through one bounded reader (issue 19, part 2, item 2).

Oracle: the kind of the file as the operating system reports it (a folder, a FIFO, a device, a
regular file) and its true length; the size a device reports (0 for ``/dev/zero``) is not one.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from _hostile import run_cli
from boomsim._io import read_bounded_bytes, read_bounded_text
from boomsim.airfoil import read_polar_csv
from boomsim.airfoil._dat import load_dat
from boomsim.airfoil._errors import PolarTableError, SectionFileError
from boomsim.config import ConfigError, load_config
from boomsim.models.bet.outline_io import OutlineError, load_outline
from boomsim.studies.track import TrackError, load_track

pytestmark = pytest.mark.skipif(not Path("/dev/zero").exists(), reason="needs /dev/zero")


@pytest.fixture
def specials(tmp_path):
    """A folder, a FIFO, a link to /dev/zero, each under a name that passes the suffix checks."""
    made = {}
    for suffix in (".toml", ".svg", ".csv", ".dat"):
        (tmp_path / f"folder{suffix}").mkdir()
        os.mkfifo(tmp_path / f"fifo{suffix}")
        (tmp_path / f"zero{suffix}").symlink_to("/dev/zero")
        made[suffix] = [tmp_path / f"{k}{suffix}" for k in ("folder", "fifo", "zero")]
    return made


def test_the_reader_reads_a_file_up_to_its_cap_and_refuses_one_byte_more(tmp_path):
    path = tmp_path / "x.txt"
    path.write_bytes(b"a" * 100)
    assert read_bounded_bytes(path, limit=100, what="test file") == b"a" * 100
    with pytest.raises(ValueError, match=r"test file .*x\.txt: .*larger than 99 bytes"):
        read_bounded_bytes(path, limit=99, what="test file")
    path.write_bytes(b"a\r\nb\rc")
    assert read_bounded_text(path, limit=100, what="test file") == "a\nb\nc"


class Refused(ValueError):
    """The caller's own error type, raised by the reader."""


@pytest.mark.parametrize(
    ("name", "kind"),
    [("folder", "a folder"), ("fifo", r"a FIFO"), ("zero", r"a link to /dev/zero\).*a device")],
)
def test_the_reader_refuses_what_is_not_a_regular_file(specials, name, kind):
    path = next(p for p in specials[".toml"] if p.stem == name)
    with pytest.raises(Refused, match=rf"thing .*{name}\.toml.*{kind}.*, not a regular file"):
        read_bounded_bytes(path, limit=10**12, what="thing", error=Refused)


def test_a_missing_file_is_named(tmp_path):
    with pytest.raises(ConfigError, match=r"config file not found: .*nothing\.toml"):
        load_config(tmp_path / "nothing.toml")


@pytest.mark.parametrize(
    ("loader", "suffix", "error", "what"),
    [
        (load_config, ".toml", ConfigError, "config file"),
        (load_outline, ".svg", OutlineError, "outline file"),
        (load_outline, ".csv", OutlineError, "outline file"),
        (load_track, ".csv", TrackError, "track file"),
        (load_dat, ".dat", SectionFileError, "section file"),
        (read_polar_csv, ".csv", PolarTableError, "polar table"),
    ],
)
def test_every_reader_refuses_special_files(specials, loader, suffix, error, what):
    for path in specials[suffix]:
        with pytest.raises(error, match=rf"{what} .*{path.name}.*not a regular file"):
            loader(path)


def test_an_oversize_config_stops_at_the_cap(tmp_path, monkeypatch):
    import boomsim.config

    monkeypatch.setattr(boomsim.config, "MAX_CONFIG_BYTES", 1000)
    path = tmp_path / "big.toml"
    path.write_text("# " + "x" * 2000 + "\n")
    with pytest.raises(ConfigError, match=r"big\.toml: cannot be read: larger than 1,000 bytes"):
        load_config(path)


# ---------------------------------------------------------------------------------------------
# The reports of the issue, as a user meets them: bounded runs that must end in exit 2


def test_assess_dev_zero_exits_2_at_once(tmp_path):
    result = run_cli("assess", "/dev/zero", cwd=tmp_path)
    assert result.returncode == 2, result.stderr[-2000:]
    assert "config file /dev/zero: cannot be read: it is a device" in result.stderr


def test_an_outline_linked_to_dev_zero_exits_2(tmp_path):
    (tmp_path / "x.svg").symlink_to("/dev/zero")
    result = run_cli("planform", "from-outline", "x.svg", "--out", "x.toml", cwd=tmp_path)
    assert result.returncode == 2, result.stderr[-2000:]
    assert "outline file x.svg (a link to /dev/zero): cannot be read" in result.stderr
    assert not (tmp_path / "x.toml").exists()


ARM_CONFIG = """
[boomerang]
mass_kg = 0.05
thickness_m = 0.005
[[boomerang.arms]]
length_m = 0.25
root_chord_m = 0.04
azimuth_deg = 0
section = "{section}"
[[boomerang.arms]]
length_m = 0.25
root_chord_m = 0.04
azimuth_deg = 120
[model]
name = "bet"
"""


@pytest.mark.parametrize("section", ["/dev/zero", "zero.dat", "zero.csv", "fifo.dat"])
def test_an_arm_section_that_is_a_device_or_fifo_exits_2(tmp_path, section):
    (tmp_path / "zero.dat").symlink_to("/dev/zero")
    (tmp_path / "zero.csv").symlink_to("/dev/zero")
    os.mkfifo(tmp_path / "fifo.dat")
    (tmp_path / "arm.toml").write_text(ARM_CONFIG.format(section=section))
    result = run_cli("fly", "arm.toml", "--no-plots", cwd=tmp_path)
    assert result.returncode == 2, result.stderr[-2000:]
    assert f"boomerang.arms[0].section (arm 1) = '{section}'" in result.stderr
    assert "not a regular file" in result.stderr


def _never_decoded(monkeypatch) -> None:
    """pandas is never asked to read the Parquet file (the refusal comes from its metadata)."""
    import pandas as pd

    def refuse(*args, **kwargs):
        raise AssertionError("read_parquet was called")

    monkeypatch.setattr(pd, "read_parquet", refuse)


def test_a_parquet_track_is_refused_by_its_metadata_before_it_is_decompressed(
    tmp_path, monkeypatch
):
    # 300,000 rows of one number: a few kB of run-length encoding. Oracle: the row count the
    # file's own metadata states, and that pandas is never asked to decompress it.
    import numpy as np
    import pandas as pd

    n = 300_000
    frame = pd.DataFrame({"t_s": np.arange(n) * 1e-3, "x_m": np.zeros(n), "y_m": np.zeros(n)})
    path = tmp_path / "long.parquet"
    frame.to_parquet(path)

    _never_decoded(monkeypatch)
    with pytest.raises(TrackError, match=r"long\.parquet: 300,000 samples, at most 200,000"):
        load_track(path)


def test_a_wide_parquet_track_is_refused_by_its_column_count_before_it_is_decoded(
    tmp_path, monkeypatch
):
    # 2,000 zero columns of 190,000 rows: 2.5 MB of zstd pages that decoded to 3 GB (a
    # hostile-input trial; the metadata's byte size counts the pages as encoded). Oracle: the
    # column count the file's schema states, and that pandas is never asked to decode it.
    import numpy as np
    import pandas as pd

    n = 1_000
    columns = {f"c{i}": np.zeros(n) for i in range(65)}
    frame = pd.DataFrame({"t_s": np.arange(n) * 1e-3, "x_m": np.zeros(n), "y_m": np.zeros(n),
                          **columns})  # fmt: skip
    path = tmp_path / "wide.parquet"
    frame.to_parquet(path)

    _never_decoded(monkeypatch)
    with pytest.raises(TrackError, match=r"wide\.parquet: 68 columns, at most 64"):
        load_track(path)


def test_a_parquet_track_reads_only_its_own_columns_and_refuses_text_in_them(tmp_path):
    # A text column outside the track's (a dictionary-encoded string of any length) is never
    # read; a text column among them is refused by its schema type, before it is decoded.
    import numpy as np
    import pandas as pd

    t = np.linspace(0.0, 2.0, 20)
    good = pd.DataFrame({"t_s": t, "x_m": np.sin(t), "y_m": np.cos(t), "note": ["x" * 10_000] * 20})
    path = tmp_path / "noted.parquet"
    good.to_parquet(path)
    track = load_track(path)
    assert track.n_points == 20 and not track.has_z
    np.testing.assert_array_equal(track.t_s, t)
    bad = good.assign(t_s=[f"{v}" for v in t])
    path = tmp_path / "text.parquet"
    bad.to_parquet(path)
    with pytest.raises(TrackError, match=r"text\.parquet: column t_s holds \w*string, not numbers"):
        load_track(path)
    missing = good.drop(columns="y_m")
    path = tmp_path / "missing.parquet"
    missing.to_parquet(path)
    with pytest.raises(TrackError, match=r"missing column y_m .*found t_s, x_m, note"):
        load_track(path)


def test_a_long_csv_track_is_refused_by_its_line_count_before_it_is_parsed(tmp_path, monkeypatch):
    # Ten million samples in 60 MB: pandas had parsed them all (951 MB) before the row cap said
    # so (a hostile-input trial). Oracle: the lines written, and that pandas is never asked.
    import pandas as pd

    path = tmp_path / "long.csv"
    path.write_text("t_s,x_m,y_m\n# a comment\n" + "0,0,0\n" * 200_001)

    def refuse(*args, **kwargs):
        raise AssertionError("read_csv was called")

    monkeypatch.setattr(pd, "read_csv", refuse)
    with pytest.raises(TrackError, match=r"long\.csv: 200,001 samples, at most 200,000"):
        load_track(path)


def test_a_parquet_tracks_text_index_is_not_read(tmp_path, monkeypatch):
    # pandas reads the index its metadata names, whatever the columns asked for: a text index
    # of 200,000 rows grew the process by a gigabyte (a review). Oracle: the columns read.
    import numpy as np
    import pandas as pd
    import pyarrow.parquet as pq

    t = np.linspace(0.0, 2.0, 20)
    frame = pd.DataFrame({"t_s": t, "x_m": np.sin(t), "y_m": np.cos(t)})
    frame.index = pd.Index([f"row{i}" * 100 for i in range(20)], name="junk")
    path = tmp_path / "indexed.parquet"
    frame.to_parquet(path)
    asked = []
    real = pq.read_table

    def read_table(*args, **kwargs):
        asked.append((kwargs.get("columns"), kwargs.get("use_pandas_metadata")))
        return real(*args, **kwargs)

    monkeypatch.setattr(pq, "read_table", read_table)
    track = load_track(path)
    assert track.n_points == 20
    assert asked == [(["t_s", "x_m", "y_m"], False)]
