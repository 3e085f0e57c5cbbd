"""The console script's entry point (``boomsim.cli:main``, issue 22's fixed cost).

Oracles: the exit status of the command it runs (click's), the collector's documented state
(``gc.get_freeze_count``, ``gc.isenabled``) and the installed script's target in pyproject.toml.
"""

from __future__ import annotations

import gc
import sys
import tomllib
from pathlib import Path

import pytest

from boomsim import cli

ROOT = Path(__file__).resolve().parents[2]


def test_the_console_script_is_main():
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    assert scripts["boomsim"] == "boomsim.cli:main"


def test_main_freezes_before_the_command_and_again_after(monkeypatch):
    """The review of 2026-12-24: one freeze alone passed the count test. Here the command is a
    stub that allocates tracked objects: the count when it starts shows the first freeze, the
    count after it the second (its objects frozen too)."""
    seen = {}
    made = []

    def command():
        seen["start"] = gc.get_freeze_count()
        made.extend([] for _ in range(5_000))  # 5,000 tracked lists, alive after the command

    monkeypatch.setattr(cli, "app", command)
    gc.unfreeze()
    try:
        cli.main()
        end = gc.get_freeze_count()
    finally:
        gc.unfreeze()
    assert seen["start"] > 10_000  # what was imported, frozen before the command
    assert end >= seen["start"] + 5_000  # and the command's objects after it


@pytest.mark.parametrize(("argv", "code"), [(["--version"], 0), (["fly", "--no-such"], 2)])
def test_main_keeps_the_exit_status_and_freezes_what_was_imported(monkeypatch, argv, code):
    monkeypatch.setattr(sys, "argv", ["boomsim", *argv])
    gc.unfreeze()
    try:
        with pytest.raises(SystemExit) as exit_:
            cli.main()
        frozen = gc.get_freeze_count()
    finally:
        gc.unfreeze()  # the test process's own collections trace everything again
    assert (exit_.value.code or 0) == code
    assert frozen > 10_000  # the imported modules' objects, not a handful
    assert gc.isenabled()  # frozen, not switched off: the command's cycles are still collected
