"""numba's cache without a writable home (issue 19, part 2, item 7).

Oracle: the README's promise that a command ends with its result or one line, never a
traceback. A user whose HOME cannot be written (a service account, a read-only container) and
whose boomsim is installed read-only (a system install: numba cannot write ``__pycache__``
beside the sources) had every command fail at import with numba's "cannot cache function ...:
no locator available". The read-only install is emulated by making numba's in-tree cache
locator refuse, exactly as a PermissionError from the package folder does.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from boomsim.numerics import jit

READ_ONLY_INSTALL = """
import sys
import numba.core.caching as caching

def read_only(self):  # the package folder of a system install cannot be written
    raise PermissionError(13, "Permission denied", self.get_cache_path())

caching.InTreeCacheLocator.ensure_cache_path = read_only
from boomsim.cli import app
sys.argv = ["boomsim", *sys.argv[1:]]
app()
"""


@pytest.mark.slow
def test_fly_without_a_writable_home_runs_with_at_most_one_warning(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("NUMBA_CACHE_DIR", "XDG_CACHE_HOME")}
    env["HOME"] = "/proc/boomsim-no-home"  # no one, not even root, can create this folder
    args = ["fly", "--no-plots", "--json", "--out", str(tmp_path / "out")]
    done = subprocess.run(
        [sys.executable, "-c", READ_ONLY_INSTALL, *args],
        env=env,
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert "Traceback" not in done.stderr and "RuntimeError" not in done.stderr
    assert json.loads(done.stdout)["model"] == "paper"
    assert sum("warning" in line for line in done.stderr.splitlines()) <= 1, done.stderr


def test_no_usable_folder_means_no_cache(tmp_path):
    blocked = tmp_path / "file"
    blocked.write_text("")
    assert jit._first_usable([blocked / "a", Path("/proc/boomsim-no-home")], "h") is None
    assert jit._first_usable([blocked / "a", tmp_path / "ok"], "h") == tmp_path / "ok" / "h"


def test_a_shared_temp_folder_of_another_owner_is_not_used(tmp_path):
    shared = tmp_path / "shared"
    shared.mkdir(mode=0o777)
    os.chmod(shared, 0o777)  # writable by everyone: someone else's code could be planted there
    assert not jit._private(shared)


def test_old_caches_are_pruned_past_the_newest_once_unused(tmp_path):
    """Every source change starts a new cache folder; a developer's machine had gathered 316 of
    them, 2.5 GB (a researcher's trial). Oracle: the folders on disk, their times set by hand:
    the one in use, the newest others up to KEEP_CACHES, and any used within a day are kept;
    older ones beyond them go; a folder whose name is not a digest is never touched."""
    import time

    now = time.time()
    names = [f"{i:016x}" for i in range(8)]
    for age_days, name in zip(range(8), names, strict=True):
        folder = tmp_path / name
        folder.mkdir()
        (folder / "x.nbi").write_bytes(b"")
        os.utime(folder, (now - age_days * 2 * 86_400.0,) * 2)
    recent = tmp_path / f"{99:016x}"
    recent.mkdir()
    os.utime(recent, (now - 3600.0,) * 2)  # an hour ago: another version may be running
    mine = tmp_path / "notadigest"
    mine.mkdir()
    os.utime(mine, (now - 100 * 86_400.0,) * 2)
    target = tmp_path / names[7]  # the oldest, now in use
    jit._prune(tmp_path, target)
    left = sorted(p.name for p in tmp_path.iterdir())
    # kept: the target, the recent one, and the newest others up to KEEP_CACHES in all others
    expected = {target.name, recent.name, mine.name, *names[: jit.KEEP_CACHES - 2]}
    assert set(left) == expected, left
    assert target.stat().st_mtime >= now - 1.0  # marked as used


def _plus_one(x):
    return x + 1


def _full_disk(monkeypatch, tmp_path):
    """numba's cache in ``tmp_path``, whose every data write fails as on a full disk."""
    import errno

    import numba
    import numba.core.caching as caching

    def no_space(self, name, data):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(numba.config, "CACHE_DIR", str(tmp_path))
    monkeypatch.setattr(caching.IndexDataCacheFile, "_save_data", no_space)
    monkeypatch.setattr(jit, "_UNSAVED_SAID", False)


def test_a_cache_that_cannot_be_written_fails_the_call_in_plain_numba(tmp_path, monkeypatch):
    """The premise of the next test: numba raises from the call that compiled."""
    import numba

    _full_disk(monkeypatch, tmp_path)
    with pytest.raises(OSError, match="No space left"):
        numba.njit(cache=True)(_plus_one)(1)


def test_a_cache_that_cannot_be_written_warns_once_and_the_call_runs(tmp_path, monkeypatch):
    _full_disk(monkeypatch, tmp_path)
    with pytest.warns(RuntimeWarning, match="cache could not be written .No space left") as said:
        assert jit.jit(cache=True)(_plus_one)(1) == 2
        assert jit.jit(_plus_one, cache=True)(2.5) == 3.5  # the other form; said once
    assert len([w for w in said if "could not be written" in str(w.message)]) == 1
