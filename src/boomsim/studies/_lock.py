"""One run at a time per study store: an exclusive lock on ``<store>/.lock`` while a study
writes there (a studies trial: two Monte Carlos started at once into one ``--out`` mixed their
parts, and a later resume served one study's rows under the other's seed).

``fcntl.flock`` (POSIX): the lock goes with the process, so a killed run never leaves a stale
one. Where ``fcntl`` is missing (Windows) nothing is locked, as before.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path
from typing import TypeVar

T = TypeVar("T")

try:
    import fcntl
except ImportError:  # pragma: no cover - Windows
    fcntl = None  # type: ignore[assignment]


class StoreLock:
    """The lock of the store folder ``folder`` (made if missing), for the output ``out``."""

    def __init__(self, folder: Path, out: Path) -> None:
        self.folder, self.out = Path(folder), Path(out)
        self._fd: int | None = None

    def acquire(self) -> None:
        """Take the lock, or refuse at once (ValueError) while another run holds it."""
        if fcntl is None or self._fd is not None:
            return
        self.folder.mkdir(parents=True, exist_ok=True)
        fd = os.open(self.folder / ".lock", os.O_RDWR | os.O_CREAT, 0o644)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(fd)
            raise ValueError(
                f"--out {self.out}: another boomsim run is writing there now; wait for it to "
                "finish, or choose another --out"
            ) from None
        self._fd = fd

    def holding(self, opening: Callable[[], T]) -> T:
        """Take the lock, then ``opening()`` (a store's checks): the lock is kept when it
        returns, released when it raises (a refused study holds nothing)."""
        self.acquire()
        try:
            return opening()
        except BaseException:
            self.release()
            raise

    def release(self) -> None:
        if self._fd is not None:
            os.close(self._fd)  # closing the descriptor releases the lock
            self._fd = None
