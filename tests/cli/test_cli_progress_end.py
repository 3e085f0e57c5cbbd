"""A study's progress bar ends complete when the work stopped before its budget (optimize's
search converged after 180 of 200 designs: the bar was left at 180/200; the fresh-user trial of
2026-12-24), and stays where it was when the work was interrupted.

Oracle: the bar's own last line, rendered to a text console.
"""

from __future__ import annotations

import contextlib
import io

import pytest
from rich.console import Console

from boomsim.cli import studies


def _run(monkeypatch, steps, fail=False):
    buffer = io.StringIO()
    monkeypatch.setattr(studies, "err", Console(file=buffer, width=100, force_terminal=False))
    with pytest.raises(KeyboardInterrupt) if fail else contextlib.nullcontext():
        with studies._progress_bar("optimize") as progress:
            for done, total in steps:
                progress(done, total)
            if fail:
                raise KeyboardInterrupt
    return buffer.getvalue()


def test_a_search_that_stops_early_ends_complete(monkeypatch):
    text = _run(monkeypatch, [(0, 200), (90, 200), (180, 200)])
    assert "180/180" in text and "180/200" not in text


def test_an_interrupted_study_keeps_its_count(monkeypatch):
    text = _run(monkeypatch, [(0, 200), (90, 200)], fail=True)
    assert "90/200" in text
