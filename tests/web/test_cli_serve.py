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


def _free_port() -> int:
    import socket

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_serve_binds_loopback_by_default(runs):
    port = _free_port()
    result = CliRunner().invoke(app, ["serve", "--port", str(port)])
    assert result.exit_code == 0, result.output
    from boomsim.web._http import server_options

    assert runs == [
        {"host": "127.0.0.1", "port": port, "log_level": "warning", "http": runs[0]["http"]}
    ]
    # the protocol that answers an unreadable request in JSON (issue 19 part 2 item 7)
    assert runs[0]["http"].__name__ == server_options()["http"].__name__
    assert f"http://127.0.0.1:{port}/" in result.stdout


def test_serve_warns_off_loopback(runs):
    result = CliRunner().invoke(app, ["serve", "--host", "0.0.0.0", "--port", str(_free_port())])
    assert result.exit_code == 0, result.output
    assert runs[0]["host"] == "0.0.0.0"
    assert "other machines can reach" in result.stderr


def test_a_port_in_use_is_one_error_line_before_any_address_is_printed(runs):
    """A thrower's trial: with the port taken, serve printed the address as its own, then
    uvicorn's "address already in use" and exit 3."""
    import socket

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        result = CliRunner().invoke(app, ["serve", "--port", str(port)])
    assert result.exit_code == 2
    assert f"error: --port {port}: cannot listen on 127.0.0.1:{port}" in result.stderr
    assert "http://" not in result.stdout and runs == []
