"""Fuzzing every file reader with hostile tracks and special files (issue 19, part 2, item 2).

Oracle: each reader's contract — a value, or its own error (``ConfigError``, ``OutlineError``,
``TrackError``, ``SectionFileError``, ``PolarTableError``, all ``ValueError``) with a message of
one line that names the file; never another exception, never a read past the cap, and never a
wait on a FIFO. The special files (a folder, a FIFO, a link to ``/dev/zero``, a file one byte
over the cap, sparse so that it costs no disk) are drawn for every reader. Budget: a tenth of
``BOOMSIM_FUZZ_EXAMPLES`` (200 by default), a few seconds.
"""

from __future__ import annotations

import contextlib
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import boomsim.airfoil._dat as dat_module
import boomsim.airfoil.table as table_module
import boomsim.config as config_module
import boomsim.models.bet.outline_io as outline_module
import boomsim.studies.track as track_module
from boomsim.airfoil._dat import load_dat
from boomsim.airfoil.table import read_polar_csv
from boomsim.config import load_config
from boomsim.models.bet.outline_io import load_outline
from boomsim.studies.track import Track, TrackError, load_track

pytestmark = pytest.mark.skipif(
    os.name != "posix" or not Path("/dev/zero").exists(), reason="FIFOs and /dev/zero"
)

EXAMPLES = int(os.environ.get("BOOMSIM_FUZZ_EXAMPLES", "2000"))
FUZZ = settings(
    max_examples=max(EXAMPLES // 10, 10),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
    database=None,
)

#: Each reader: its function, a suffix it takes, and the module constant that caps it.
READERS = {
    "config": (load_config, ".toml", config_module, "MAX_CONFIG_BYTES"),
    "outline": (load_outline, ".svg", outline_module, "MAX_OUTLINE_BYTES"),
    "track": (load_track, ".csv", track_module, "MAX_TRACK_BYTES"),
    "section": (load_dat, ".dat", dat_module, "MAX_DAT_BYTES"),
    "polar": (read_polar_csv, ".csv", table_module, "MAX_POLAR_BYTES"),
}
SPECIAL = ("folder", "fifo", "dev-zero", "link-to-fifo", "oversize")


def _make(kind: str, path: Path, cap: int) -> None:
    if kind == "folder":
        path.mkdir()
    elif kind == "fifo":
        os.mkfifo(path)
    elif kind == "dev-zero":
        path.symlink_to("/dev/zero")
    elif kind == "link-to-fifo":
        os.mkfifo(path.with_name(path.name + ".fifo"))
        path.symlink_to(path.with_name(path.name + ".fifo"))
    else:
        with open(path, "wb") as handle:  # sparse: one byte over the cap, no disk used
            handle.truncate(cap + 1)


class _Hang(Exception):
    pass


@contextlib.contextmanager
def _bounded(seconds: int = 20, extra_bytes: int = 2 * 1024**3):
    """A regression must fail, not hang on a FIFO or grow without end on ``/dev/zero``: an
    alarm, and this process's address space capped at its size now plus ``extra_bytes``."""
    import resource
    import signal

    def ring(signum, frame):
        raise _Hang(f"still reading after {seconds} s")

    with open("/proc/self/status", encoding="ascii") as status:
        size = next(int(line.split()[1]) * 1024 for line in status if line.startswith("VmSize"))
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    cap = size + extra_bytes if hard == resource.RLIM_INFINITY else min(size + extra_bytes, hard)
    previous = signal.signal(signal.SIGALRM, ring)
    resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
        signal.signal(signal.SIGALRM, previous)


@FUZZ
@given(reader=st.sampled_from(list(READERS)), kind=st.sampled_from(SPECIAL))
def test_fuzz_special_files_for_every_reader(tmp_path_factory, reader, kind):
    load, suffix, module, cap_name = READERS[reader]
    folder = tmp_path_factory.mktemp("special")
    path = folder / f"input{suffix}"
    _make(kind, path, getattr(module, cap_name, 5_000_000))
    with _bounded(), pytest.raises(ValueError) as info:
        load(path)
    message = str(info.value)
    assert "\n" not in message and path.name in message, message
    expected = "larger than" if kind == "oversize" else "not a regular file"
    assert expected in message, message


_CELL = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.integers(-(10**30), 10**30).map(str),
    st.sampled_from(["", "nan", "inf", "x", '"', "1e999", "0x10", "—", "\x00", "1,2"]),
)
_COLUMNS = st.lists(
    st.sampled_from(["t_s", "x_m", "y_m", "z_m", "sigma_m", "sigma_x_m", "junk", "t_s", ""]),
    min_size=0,
    max_size=6,
)


@FUZZ
@given(
    columns=_COLUMNS,
    rows=st.lists(st.lists(_CELL, max_size=7), max_size=12),
    many=st.sampled_from([0] * 9 + [200_001]),  # now and then one past MAX_POINTS
    comment=st.booleans(),
)
def test_fuzz_track_files(tmp_path_factory, columns, rows, many, comment):
    lines = (["# a track"] if comment else []) + [",".join(columns)]
    lines += [",".join(row) for row in rows]
    lines += [f"{i * 0.001},{i * 1e-4},0" for i in range(many)]
    path = tmp_path_factory.mktemp("track") / "track.csv"
    path.write_text("\n".join(lines), encoding="utf-8", errors="surrogatepass")
    try:
        track = load_track(path)
    except TrackError as exc:
        message = str(exc)
        assert message and "\n" not in message and "track" in message, message
    else:
        assert isinstance(track, Track)


def test_the_caps_are_read_at_call_time(tmp_path):
    # The fuzzer above relies on the readers taking the module's cap when they are called.
    path = tmp_path / "small.toml"
    path.write_text("[throw]\n")
    with contextlib.ExitStack() as stack:
        stack.enter_context(pytest.MonkeyPatch.context()).setattr(
            config_module, "MAX_CONFIG_BYTES", 3
        )
        with pytest.raises(ValueError, match="larger than 3 bytes"):
            load_config(path)
