"""numba's disk cache is keyed on the package source, so no stale machine code survives an edit
of a jitted callee in another file (numba alone only checks the caller's own file)."""

import os

import numba
import pytest

from boomsim.numerics import jit as _jit


def test_cache_key_changes_with_any_source_file(tmp_path, monkeypatch):
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "b.py").write_text("y = 2\n")
    monkeypatch.setattr(_jit, "_PACKAGE_ROOT", tmp_path)
    first = _jit._source_hash()
    assert _jit._source_hash() == first  # deterministic
    (tmp_path / "sub" / "b.py").write_text("y = 3\n")
    assert _jit._source_hash() != first


@pytest.mark.skipif(bool(os.environ.get("NUMBA_CACHE_DIR")), reason="user-set NUMBA_CACHE_DIR")
def test_numba_caches_under_the_keyed_folder():
    assert _jit._source_hash() in str(numba.config.CACHE_DIR)
