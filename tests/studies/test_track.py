"""Reading and validating measured tracks: one clear error per bad track, never a NaN passed on."""

import numpy as np
import pandas as pd
import pytest

from boomsim.studies.track import (
    MAX_SPAN_M,
    MIN_POINTS,
    Track,
    TrackError,
    as_track,
    load_track,
    track_from_frame,
)


def _table(n=20, **extra):
    t = np.linspace(0.0, 2.0, n)
    data = {"t_s": t, "x_m": 10 * np.sin(t), "y_m": 5 * (1 - np.cos(t)), "z_m": 1.5 + 0 * t}
    data.update(extra)
    return pd.DataFrame(data)


def test_a_good_track_round_trips_through_csv_and_parquet(tmp_path):
    table = _table(sigma_m=0.05)
    for name in ("track.csv", "track.parquet"):
        path = tmp_path / name
        table.to_csv(path, index=False) if name.endswith("csv") else table.to_parquet(path)
        track = load_track(path)
        assert track.n_points == 20 and track.has_z
        np.testing.assert_array_equal(track.t_s, table["t_s"])
        np.testing.assert_array_equal(track.positions_m[:, 2], table["z_m"])
        assert track.sigma_m.shape == (20, 3) and np.all(track.sigma_m == 0.05)
        assert not track.positions_m.flags.writeable


def test_ground_track_per_axis_sigma_and_extra_columns():
    table = _table().drop(columns="z_m")
    table["sigma_x_m"] = 0.02
    table["sigma_y_m"] = 0.04
    table["frame_number"] = np.arange(20)
    track = track_from_frame(table)
    assert not track.has_z and track.positions_m.shape == (20, 2)
    np.testing.assert_array_equal(track.sigma_m[0], [0.02, 0.04])


def test_irregular_times_and_gaps_are_fine():
    t = np.array([0.31, 0.32, 0.40, 0.41, 1.9, 1.95, 2.5])  # a gap of 1.5 s
    track = as_track({"t_s": t, "x_m": t, "y_m": 2 * t})
    assert track.n_points == 7 and isinstance(track, Track)


@pytest.mark.parametrize(
    ("change", "match"),
    [
        (lambda d: d.iloc[: MIN_POINTS - 1], "4 samples, a fit needs at least 5"),
        (lambda d: d.assign(x_m=d["x_m"].where(d.index != 7)), "x_m in row 8 is not a finite"),
        (lambda d: d.assign(y_m=d["y_m"].astype(object).where(d.index != 3, "abc")), "'abc'"),
        (lambda d: d.assign(z_m=d["z_m"].where(d.index != 2, np.inf)), "z_m in row 3"),
        (
            lambda d: d.assign(t_s=d["t_s"].where(d.index != 5, 0.1)),
            "row 6 .* does not come after row 5",
        ),
        (lambda d: d.assign(x_m=1000 * d["x_m"]), "millimetres"),
        (lambda d: d.assign(t_s=1000 * d["t_s"] + 1.0), "milliseconds"),
        (lambda d: d.drop(columns="y_m"), "missing column y_m"),
        (lambda d: d.assign(sigma_m=-0.1), r"sigma_m in row 1 = -0.1: .* \[1e-06, 500\]"),
        (lambda d: d.assign(sigma_x_m=0.1), "sigma_y_m, sigma_z_m too"),
    ],
)
def test_bad_tracks_give_one_clear_error(change, match):
    with pytest.raises(TrackError, match=match) as info:
        track_from_frame(change(_table()), source="f.csv")
    assert "\n" not in str(info.value) and "track f.csv" in str(info.value)


def test_units_check_is_at_the_documented_span():
    ok = _table().assign(x_m=np.linspace(0, MAX_SPAN_M, 20))
    track_from_frame(ok)  # exactly the limit: accepted
    with pytest.raises(TrackError, match=r"spans 500\.1 m"):
        track_from_frame(ok.assign(x_m=np.linspace(0, MAX_SPAN_M + 0.1, 20)))


def test_unreadable_files_give_one_line(tmp_path):
    missing = tmp_path / "nope.csv"
    with pytest.raises(TrackError, match="not found"):
        load_track(missing)
    junk = tmp_path / "junk.parquet"
    junk.write_bytes(b"not parquet at all")
    with pytest.raises(TrackError, match=r"junk\.parquet: cannot be read as a table"):
        load_track(junk)
    other = tmp_path / "track.xlsx"
    other.write_text("x")
    with pytest.raises(TrackError, match="unknown file type"):
        load_track(other)
    with pytest.raises(TrackError, match="expected a Track"):
        as_track(42)


def test_a_track_file_with_a_line_of_too_many_fields_is_refused(tmp_path):
    from boomsim.studies.track import MAX_FIELDS, TrackError, load_track

    path = tmp_path / "wide.csv"
    path.write_text("t_s,x_m,y_m\n" + ",".join(["0"] * (MAX_FIELDS + 1)) + "\n", encoding="utf-8")
    with pytest.raises(TrackError, match=rf"wide.csv: a line has {MAX_FIELDS + 1} fields, at most"):
        load_track(path)


def test_a_track_that_does_not_move_is_refused():
    """A thrower's trial: a tracker stuck on one point gave a "converged" fit at the speed's
    bound (0.1 m/s) and the spin's (60 rev/s). Oracle: the samples' largest distance from the
    first, against MIN_MOVE_M (1 m)."""
    table = _table()
    table["x_m"], table["y_m"], table["z_m"] = 1.0, 1.0, 1.5 + 0.001 * table["t_s"]
    with pytest.raises(
        TrackError,
        match=r"the track does not move: every sample lies within "
        r"0\.002 m of the first .* at least 1 m",
    ):
        track_from_frame(table)
    table["x_m"] += np.where(table["t_s"] > 1.0, 1.0, 0.0)  # one metre: a track
    assert track_from_frame(table).n_points == len(table)


@pytest.mark.parametrize(
    ("raw", "match"),
    [
        ("t_s;x_m;y_m\n0;0;0\n".encode("utf-16"), "UTF-16 text; save the track as CSV in UTF-8"),
        (b"t_s,x_m,y_m\n0,0,0\n" + b"\xe9\n", r"not UTF-8 text \(byte 18\)"),
        (b"t_s;x_m;y_m\n0;0;0\n0.1;1;0\n", "separated by semicolons; a track's columns are"),
        (b"# note\nt_s\tx_m\ty_m\n0\t0\t0\n", "separated by tabs"),
    ],
)
def test_a_spreadsheets_other_csv_is_named(tmp_path, raw, match):
    """A thrower's trial: UTF-16 read as Python's codec error, a semicolon-separated file as
    "missing column t_s, x_m, y_m … found t_s;x_m;y_m"."""
    path = tmp_path / "track.csv"
    path.write_bytes(raw)
    with pytest.raises(TrackError, match=match):
        load_track(path)
