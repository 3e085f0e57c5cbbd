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
