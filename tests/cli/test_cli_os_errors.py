"""An operating-system error is the path and what is wrong with it, never Python's
``[Errno 20] Not a directory: '…'``; ``fly --out`` that cannot be a folder is refused before
anything flies (the fresh-user trial of 2026-12-24).

Oracle: the strerror that the operating system gives for each errno (``os.strerror``) and the
files on disk (nothing written).
"""

from __future__ import annotations

import errno
import os

import pytest
from typer.testing import CliRunner

from boomsim.cli import app
from boomsim.cli._common import _os_message

runner = CliRunner()


@pytest.mark.parametrize(
    ("exc", "message"),
    [
        (NotADirectoryError(errno.ENOTDIR, "Not a directory", "a.md/x"), "a.md/x: not a directory"),
        (FileNotFoundError(errno.ENOENT, "No such file", "g"), "g: no such file"),
        (PermissionError(errno.EACCES, "Denied", "/x", None, "/y"), "/x → /y: denied"),
        (OSError(errno.EIO, "EOF on the device"), "EOF on the device"),  # no path; an acronym kept
    ],
)  # fmt: skip
def test_an_os_error_names_the_path_and_the_reason(exc, message):
    assert _os_message(exc) == message


def test_the_command_line_says_it_in_one_line(tmp_path, monkeypatch):
    """Through the commands' error handler: an OSError raised inside a command."""
    import boomsim.cli.flight as flight

    def broken(*args, **kwargs):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES), str(tmp_path / "o"))

    monkeypatch.setattr(flight, "StagedOutputs", broken)
    result = runner.invoke(app, ["fly", "--no-plots", "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert result.stderr.endswith(f"error: {tmp_path / 'o'}: permission denied\n")


def test_boomsims_own_os_errors_keep_their_words():
    assert _os_message(NotADirectoryError("out: is not a folder")) == "out: is not a folder"


def test_fly_refuses_a_broken_link_as_its_out(tmp_path):
    link = tmp_path / "o"
    link.symlink_to(tmp_path / "gone")
    result = runner.invoke(app, ["fly", "--no-plots", "--out", str(link)])
    assert result.exit_code == 2
    assert result.stderr == f"error: --out {link}: is a broken link, not a folder\n"


@pytest.mark.parametrize("inside", [False, True])
def test_fly_refuses_an_out_that_is_a_file_before_it_flies(tmp_path, inside):
    blocker = tmp_path / "notes.md"
    blocker.write_text("x")
    target = blocker / "o" if inside else blocker
    result = runner.invoke(app, ["fly", "--no-plots", "--out", str(target)])
    assert result.exit_code == 2
    words = f"is inside {blocker}, a file" if inside else "is a file"
    assert result.stderr == f"error: --out {target}: {words}, not a folder\n"  # nothing flown
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.md"]


@pytest.mark.parametrize(
    "args",
    [
        ["planform", "show", "--out", "{d}/p.png"],
        ["planform", "export", "examples/classic-two-blader.toml", "--out", "{d}/p.svg"],
        ["planform", "from-outline", "examples/classic-two-blader.svg", "--out", "{d}/m.toml"],
        ["fly", "--no-plots", "--out", "{d}"],
    ],
)
def test_every_command_makes_the_folders_of_what_it_writes(tmp_path, monkeypatch, args):
    """``planform show``, ``export`` and ``from-outline`` refused a missing folder, each in its
    own words, where ``fly``, ``assess`` and the studies made it (a new user's trial). Oracle:
    the files on disk."""
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    monkeypatch.chdir(root)
    folder = tmp_path / "new" / "deeper"
    argv = [a.format(d=folder) for a in args]
    result = runner.invoke(app, argv)
    assert result.exit_code == 0, result.output
    assert folder.is_dir() and any(folder.iterdir())


def test_a_folder_that_cannot_be_made_is_refused_by_its_option_before_the_flight(monkeypatch):
    """``fly --out /proc/x`` flew the whole throw and then said "/proc/x: no such file or
    directory" without its option (a new user's trial)."""
    import importlib

    def never(*args, **kwargs):
        raise AssertionError("flown")

    module = importlib.import_module("boomsim.simulate")  # the package's name is the function
    monkeypatch.setattr(module, "simulate", never)  # fly imports it when it runs
    result = runner.invoke(app, ["fly", "--no-plots", "--out", "/proc/boomsim-x/y"])
    assert result.exit_code == 2
    assert "--out /proc/boomsim-x/y: cannot be made" in result.output


def test_a_bad_config_leaves_no_folder(tmp_path):
    """``fly`` made its --out before it read the config, so a bad one left empty folders (a
    review)."""
    bad = tmp_path / "bad.toml"
    bad.write_text('[throw]\nspeed_mps = "fast"\n')
    folder = tmp_path / "flyout" / "a"
    result = runner.invoke(app, ["fly", str(bad), "--no-plots", "--out", str(folder)])
    assert result.exit_code == 2 and "speed_mps" in result.output
    assert not (tmp_path / "flyout").exists()
