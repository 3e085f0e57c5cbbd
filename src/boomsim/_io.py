"""Files in and out: inputs read through one bounded reader, outputs whole or not at all.

Every file boomsim reads (configs, outlines, tracks, ``.dat`` sections, polar tables, saved
flights) goes through :func:`read_bounded_bytes` or :func:`read_bounded_text`: the path is
resolved (symlinks followed), anything but a regular file (a folder, a FIFO, a device such as
``/dev/zero``, a socket) is refused, and the reading stops one byte past the cap — the size the
file system reports is never trusted (``/dev/zero`` and ``/proc`` files report 0).

Every writer of boomsim (``Flight.save``, the CLI's ``--out`` folders, the figures, the studies'
tables) goes through :func:`atomic_file` or :class:`StagedOutputs`, so that a failure while
writing (a full disk, ``out/theta.png`` being a folder, Ctrl-C) leaves the previous files or
nothing — never a truncated table or half of a set — and the caller knows every file written.
"""

from __future__ import annotations

import codecs
import contextlib
import os
import secrets
import shutil
import stat
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path

__all__ = ["StagedOutputs", "atomic_file", "read_bounded_bytes", "read_bounded_text"]

_CHUNK = 1 << 20


def _kind_of(mode: int) -> str:
    """What a file that is not a regular file is, in words."""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bounded_bytes(
    path: str | Path, *, limit: int, what: str, error: Callable[[str], Exception] = ValueError
) -> bytes:
    """The bytes of a regular file of at most ``limit`` bytes (module docstring).

    Parameters
    ----------
    path : str or Path
        The file; a symlink is followed and its target must be a regular file.
    limit : int
        Largest size accepted [bytes]; reading stops at ``limit + 1`` bytes.
    what : str
        What the file is, for the messages ("config file", "outline file").
    error : callable
        The exception type raised (the caller's own user-facing error, a ``ValueError``
        subclass, so that the CLI exits 2 and the web answers 4xx).

    Returns
    -------
    bytes

    Raises
    ------
    error
        Missing file, not a regular file, larger than ``limit`` or unreadable; the message names
        the file, what it is and the cap.
    """
    p = Path(path)
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOCTTY", 0)
    flags |= getattr(os, "O_BINARY", 0)
    try:
        fd = os.open(p, flags)  # non-blocking: a FIFO opens at once (and is refused below)
    except FileNotFoundError:
        raise error(f"{what} not found: {p}") from None
    except IsADirectoryError:
        raise error(f"{what} {p}: cannot be read: it is a folder, not a regular file") from None
    except OSError as exc:
        raise error(f"{what} {p}: cannot be read ({exc.strerror or exc})") from None
    try:
        mode = os.fstat(fd).st_mode  # of what was opened, not of what the name pointed to
        if not stat.S_ISREG(mode):
            link = f" (a link to {os.path.realpath(p)})" if p.is_symlink() else ""
            raise error(
                f"{what} {p}{link}: cannot be read: it is {_kind_of(mode)}, not a regular file "
                "(boomsim reads only regular files)"
            )
        chunks: list[bytes] = []
        size = 0
        while size <= limit:
            chunk = os.read(fd, min(_CHUNK, limit + 1 - size))
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        if size > limit:
            raise error(
                f"{what} {p}: cannot be read: larger than {limit:,} bytes, the cap on a {what}"
            )
        return b"".join(chunks)
    except OSError as exc:
        raise error(f"{what} {p}: cannot be read ({exc.strerror or exc})") from None
    finally:
        os.close(fd)


def read_bounded_text(
    path: str | Path,
    *,
    limit: int,
    what: str,
    error: Callable[[str], Exception] = ValueError,
    errors: str = "strict",
) -> str:
    """The UTF-8 text of a file read with :func:`read_bounded_bytes` (same parameters).

    ``errors`` is that of :meth:`bytes.decode`; with ``"strict"`` a file that is not UTF-8 raises
    ``error`` naming it. Line ends are translated as :meth:`Path.read_text` does (``\\r\\n``
    and ``\\r`` become ``\\n``); a leading byte-order mark (Windows Notepad writes one) is dropped.
    """
    data = read_bounded_bytes(path, limit=limit, what=what, error=error)
    try:
        mark = len(codecs.BOM_UTF8) if data.startswith(codecs.BOM_UTF8) else 0
        text = data[mark:].decode("utf-8", errors=errors)  # without a leading byte-order mark
    except UnicodeDecodeError as exc:
        raise error(f"{what} {path}: not UTF-8 text (byte {mark + exc.start:,})") from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


def _check_target(target: Path) -> None:
    if target.is_dir():
        raise IsADirectoryError(f"{target}: is a folder, cannot write a file there")
    if not target.parent.is_dir():
        raise NotADirectoryError(f"{target.parent}: is not a folder, cannot write {target.name}")


@contextlib.contextmanager
def atomic_file(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path``; renamed to ``path`` when the block ends without error.

    Parameters
    ----------
    path : str or Path
        The final file. Its folder must exist.

    Yields
    ------
    Path
        Where to write (same folder, same suffix, so writers that look at it still work).
    """
    target = Path(path)
    _check_target(target)
    # A fresh name, not a file: the writer creates it with the usual permissions (mkstemp's
    # would be 0600).
    tmp = target.with_name(f".{target.stem}.{secrets.token_hex(6)}.tmp{target.suffix}")
    try:
        yield tmp
        _check_target(target)
        os.replace(tmp, target)
    except OSError as exc:
        raise _named(exc, {tmp: target}) from None
    finally:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()


def _named(
    exc: OSError,
    names: dict[Path, Path],
    staging: Path | None = None,
    out_dir: Path | None = None,
) -> OSError:
    """``exc`` naming the output, not its temporary file: a full disk said only "file too
    large", and a folder that cannot hold the file named ``.x.578095ee9804.tmp.toml`` (a
    hostile-input trial). ``names`` maps a temporary path to its target; a path inside
    ``staging`` is named as the same place in ``out_dir``; an error that names no file is given
    the target (or ``out_dir``). Errors of boomsim's own (no errno) are kept."""
    if exc.errno is None or not exc.strerror:
        return exc
    given = None if exc.filename is None else Path(os.fsdecode(exc.filename))
    shown: Path | None
    if given is not None and given in names:
        shown = names[given]
    elif given is not None and staging is not None and out_dir is not None:
        try:
            shown = out_dir / given.relative_to(staging)
        except ValueError:
            return exc
    elif given is None:
        shown = next(iter(names.values()), out_dir)
        if shown is None:
            return exc
    else:
        return exc
    return OSError(exc.errno, exc.strerror, str(shown))


class StagedOutputs:
    """Files written into a hidden staging folder inside ``out_dir``, moved in together at the end.

    Use as a context manager: write into :attr:`folder`; on a clean exit every file is moved to
    the same relative place in ``out_dir`` (each target is checked first, so a folder in the way
    stops the move before any file lands) and :attr:`written` lists the final paths. On an error
    nothing reaches ``out_dir`` and the staging folder is removed.

    Parameters
    ----------
    out_dir : str or Path
        The output folder; created if missing.
    """

    def __init__(self, out_dir: str | Path) -> None:
        self.out_dir = Path(out_dir)
        self.folder = self.out_dir  # replaced on enter
        self.written: list[Path] = []

    def __enter__(self) -> StagedOutputs:
        if self.out_dir.exists() and not self.out_dir.is_dir():
            raise NotADirectoryError(f"{self.out_dir}: is not a folder")
        self.out_dir.mkdir(parents=True, exist_ok=True)
        self.folder = Path(tempfile.mkdtemp(prefix=".boomsim-staging-", dir=self.out_dir))
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        try:
            if exc_type is None:
                self._move_in()
            elif isinstance(exc, OSError):
                named = _named(exc, {}, self.folder, self.out_dir)
                if named is not exc:
                    raise named from None
        finally:
            shutil.rmtree(self.folder, ignore_errors=True)

    def _move_in(self) -> None:
        files = sorted(p for p in self.folder.rglob("*") if p.is_file())
        moves = [(p, self.out_dir / p.relative_to(self.folder)) for p in files]
        for _, target in moves:
            if target.is_dir():
                raise IsADirectoryError(f"{target}: is a folder, cannot write a file there")
        for source, target in moves:
            target.parent.mkdir(parents=True, exist_ok=True)
            os.replace(source, target)
            self.written.append(target)
