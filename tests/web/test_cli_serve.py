"""``boomsim serve``: registered in the CLI, loopback by default, prints its address."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from boomsim.cli import app


@pytest.fixture
def runs(monkeypatch):
    import uvicorn

    calls = []
    monkeypatch.setattr(uvicorn, "run", lambda app, **kwargs: calls.append(kwargs))
    return calls


def test_serve_binds_loopback_by_default(runs):
    result = CliRunner().invoke(app, ["serve", "--port", "8123"])
    assert result.exit_code == 0, result.output
    from boomsim.web._http import server_options

    assert runs == [
        {"host": "127.0.0.1", "port": 8123, "log_level": "warning", "http": runs[0]["http"]}
    ]
    # the protocol that answers an unreadable request in JSON (issue 19 part 2 item 7)
    assert runs[0]["http"].__name__ == server_options()["http"].__name__
    assert "http://127.0.0.1:8123/" in result.stdout


def test_serve_warns_off_loopback(runs):
    result = CliRunner().invoke(app, ["serve", "--host", "0.0.0.0"])
    assert result.exit_code == 0, result.output
    assert runs[0]["host"] == "0.0.0.0"
    assert "other machines can reach" in result.stderr
