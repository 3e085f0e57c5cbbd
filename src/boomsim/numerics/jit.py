"""The one place that configures numba for boomsim.

Every compiled function in the package is decorated with :func:`jit`. Compiled code is cached
on disk, but numba's own cache invalidation only looks at the source file of the cached
function: when a jitted callee in *another* file changes, the stale machine code is kept. boomsim
therefore keys its cache directory on a hash of every ``.py`` file of the package, so that any
source change starts a fresh cache. A user-set ``NUMBA_CACHE_DIR`` is respected.

The cache folder is the first of ``$XDG_CACHE_HOME/boomsim/numba`` (default ``~/.cache``) and a
private folder of this user in the temporary directory (``boomsim-numba-UID``, mode 0700, used
only when this user owns it and no one else can write it: cached machine code is loaded and
run) that can be written. Without one (no writable home, no temporary directory) nothing is
cached: each run compiles again, and one warning says so — never numba's "no locator available"
error at import. Old caches (of other sources) are removed from that folder past the four
newest, once unused for a day (:func:`_prune`). A cache that cannot be written when a function
is compiled (a full disk, a folder made read-only since) does not fail the call: the compiled
code runs, and one warning says it was not kept (:func:`_kept_or_said`).
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import shutil
import stat
import tempfile
import time
import warnings
from pathlib import Path

import numba
from numba.core.caching import NullCache

from boomsim._version import __version__

_PACKAGE_ROOT = Path(__file__).resolve().parent.parent


def _source_hash() -> str:
    digest = hashlib.sha256(__version__.encode())
    for path in sorted(_PACKAGE_ROOT.rglob("*.py")):
        digest.update(path.relative_to(_PACKAGE_ROOT).as_posix().encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()[:16]


@functools.cache
def sources_hash() -> str:
    """The hash of this installation's sources (every ``.py`` file of the package, read once):
    what keys the compiled cache, and what a study's resume store records (the stored parts of
    other sources are not resumed)."""
    return _source_hash()


def _bases() -> list[Path]:
    """Where the cache may go, in order: the user's cache home, then a private temp folder."""
    bases = []
    try:
        home = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
        bases.append(home / "boomsim" / "numba")
    except RuntimeError:  # no HOME and no passwd entry
        pass
    user = os.getuid() if hasattr(os, "getuid") else os.environ.get("USERNAME", "user")
    bases.append(Path(tempfile.gettempdir()) / f"boomsim-numba-{user}")
    return bases


def _private(folder: Path) -> bool:
    """``folder`` is this user's own and no one else may write it (POSIX; elsewhere: True)."""
    if not hasattr(os, "getuid"):
        return True
    info = folder.stat()
    return info.st_uid == os.getuid() and not info.st_mode & (stat.S_IWGRP | stat.S_IWOTH)


#: Caches of other sources kept beside the one in use, and how long one must have gone unused
#: before it is removed: every source change starts a new cache, and a developer's machine had
#: gathered 316 of them, 2.5 GB (a researcher's trial).
KEEP_CACHES = 4
UNUSED_FOR_S = 86_400.0
_DIGEST = re.compile(r"[0-9a-f]{16}")


def _prune(base: Path, target: Path) -> None:
    """Mark ``target`` as used now and remove the caches of other sources in ``base`` past the
    :data:`KEEP_CACHES` newest, each only when unused for :data:`UNUSED_FOR_S` (another
    process of another version may still be using a recent one). Never fails the import."""
    try:
        os.utime(target)
        others = [p for p in base.iterdir() if p != target and _DIGEST.fullmatch(p.name)]
        others = [p for p in others if p.is_dir() and not p.is_symlink()]
        others.sort(key=lambda p: p.stat().st_mtime, reverse=True)
        now = time.time()
        for old in others[KEEP_CACHES - 1 :]:
            if now - old.stat().st_mtime > UNUSED_FOR_S:
                shutil.rmtree(old, ignore_errors=True)
    except OSError:
        pass


def _first_usable(bases: list[Path], digest: str) -> Path | None:
    """``base / digest`` of the first base where it can be made and written, else None."""
    for base in bases:
        try:
            base.mkdir(parents=True, exist_ok=True, mode=0o700)
            if base.parent == Path(tempfile.gettempdir()) and not _private(base):
                continue  # a shared temp folder someone else made: never load code from it
            target = base / digest
            target.mkdir(exist_ok=True)
            tempfile.TemporaryFile(dir=target).close()  # writable, as numba will check
        except OSError:
            continue
        _prune(base, target)
        return target
    return None


#: Compiled code is cached on disk (False when no folder could be written).
CACHE = True


def _configure_cache() -> None:
    global CACHE
    if os.environ.get("NUMBA_CACHE_DIR"):
        return
    target = _first_usable(_bases(), sources_hash())
    if target is None:
        CACHE = False
        warnings.warn(
            "no writable folder for numba's cache (home and temporary directory): boomsim "
            "compiles again on every run; set NUMBA_CACHE_DIR to a writable folder",
            RuntimeWarning,
            stacklevel=2,
        )
        return
    setattr(numba.config, "CACHE_DIR", str(target))  # noqa: B010 (read at decoration time)


_configure_cache()


#: Whether a failed write of numba's cache has been said in this process (said once).
_UNSAVED_SAID = False


def _kept_or_said(dispatcher):
    """``dispatcher`` whose cache writes, when they fail with an ``OSError`` (numba raises it from
    the call that compiled), warn once instead: the function is compiled and runs, it is only
    not kept for the next run."""
    cache = getattr(dispatcher, "_cache", None)
    save = getattr(cache, "save_overload", None)
    if save is None or isinstance(cache, NullCache):
        return dispatcher

    def save_overload(sig, data):
        global _UNSAVED_SAID
        try:
            save(sig, data)
        except OSError as exc:
            if not _UNSAVED_SAID:
                _UNSAVED_SAID = True
                warnings.warn(
                    f"numba's cache could not be written ({exc.strerror or exc}, in "
                    f"{cache.cache_path}): boomsim goes on, and compiles again in the next run",
                    RuntimeWarning,
                    stacklevel=2,
                )

    cache.save_overload = save_overload
    return dispatcher


def jit(func=None, **options):
    """``numba.njit`` with boomsim's defaults (``cache=True`` where a cache folder could be
    written, ``fastmath=False``); a cache that cannot be written warns (:func:`_kept_or_said`)."""
    options.setdefault("cache", CACHE)
    if func is None:
        return lambda f: _kept_or_said(numba.njit(**options)(f))
    return _kept_or_said(numba.njit(**options)(func))
