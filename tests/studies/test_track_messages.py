"""A track's error is one line even when the file's own text has line breaks (found by the
file fuzzer: a quoted CSV header cell holding a newline).

Oracle: the message itself — one line, the odd name shown escaped.
"""

from __future__ import annotations

import pytest

from boomsim.studies.track import TrackError, load_track


def test_a_column_name_with_a_line_break_is_shown_escaped(tmp_path):
    path = tmp_path / "track.csv"
    path.write_text('"a\nb",x_m\n0.0,1.0\n1.0,2.0\n')
    with pytest.raises(TrackError) as info:
        load_track(path)
    message = str(info.value)
    assert "\n" not in message
    assert "'a\\nb'" in message and "missing column t_s" in message


def test_a_long_file_with_a_text_cell_is_refused_without_a_pandas_warning(tmp_path):
    """pandas reads a long CSV in chunks and warns when one chunk's column holds text and another's
    numbers (DtypeWarning, found by the file fuzzer); read whole, the column is text, refused."""
    import warnings

    rows = [f"{0.01 * i:.2f},{i * 0.1:.1f},{i * 0.05:.2f},1.0" for i in range(200_000)]
    rows[150_000] = "0.5,not-a-number,0.0,1.0"
    path = tmp_path / "track.csv"
    path.write_text("t_s,x_m,y_m,z_m\n" + "\n".join(rows) + "\n")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(TrackError, match="x_m") as info:
            load_track(path)
    assert "mixed types" not in str(info.value)  # the warning itself, raised as an error


@pytest.mark.parametrize(
    ("cell", "shown"),
    [("nan", "(empty or nan)"), ("", "(empty or nan)"), ("inf", "(inf)"), ("-inf", "(-inf)")],
)
def test_a_value_that_is_not_finite_is_shown_as_written(tmp_path, cell, shown):
    """pandas reads an empty cell and "nan" alike, and "inf" as numpy's ``np.float64(inf)``,
    which the message showed (the web trial of 2026-12-25)."""
    path = tmp_path / "track.csv"
    rows = ["0,0,0", f"0.1,{cell},0"] + [f"{0.1 * i:.1f},{i},{0.1 * i:.1f}" for i in range(2, 7)]
    path.write_text("t_s,x_m,y_m\n" + "\n".join(rows) + "\n")
    with pytest.raises(TrackError) as info:
        load_track(path)
    assert f"x_m in row 2 is not a finite number {shown};" in str(info.value)
    assert "np." not in str(info.value)


def test_a_column_given_twice_is_refused(tmp_path):
    """pandas had renamed the second x_m to x_m.1 and the track was read from the first, without
    a word (a hostile-input trial)."""
    path = tmp_path / "twice.csv"
    path.write_text("t_s,x_m,y_m,x_m\n" + "".join(f"{i * 0.1},{i},{i},{-i}\n" for i in range(10)))
    with pytest.raises(TrackError, match=r"twice\.csv: column x_m is given twice"):
        load_track(path)
