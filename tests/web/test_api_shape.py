"""Every answer of the server in the API's one error shape (issue 19, part 2, item 7).

Oracle: docs/web.md, "Errors": ``{"detail": [{"loc": KEY, "msg": TEXT}, ...]}`` — for a path
that does not exist (404), a method an endpoint does not take (405, with its ``Allow``), and a
request the HTTP parser refuses (400: a Content-Length that is not a number), which uvicorn
answered in plain text.
"""

from __future__ import annotations

import json
import socket
import threading
import time

import pytest

from boomsim.web import Limits, create_app


def _shape(data) -> list[dict[str, str]]:
    assert isinstance(data["detail"], list) and data["detail"], data
    for entry in data["detail"]:
        assert set(entry) == {"loc", "msg"} and entry["loc"] and entry["msg"], entry
    return data["detail"]


def test_404_is_in_the_error_shape(client):
    response = client.get("/api/nope")
    assert response.status_code == 404
    detail = _shape(response.json())
    assert detail[0]["loc"] == "path" and "/api/nope" in detail[0]["msg"]


def test_405_is_in_the_error_shape_and_keeps_allow(client):
    response = client.get("/api/fly")
    assert response.status_code == 405
    assert response.headers["allow"] == "POST"
    detail = _shape(response.json())
    assert detail[0]["loc"] == "method" and "GET" in detail[0]["msg"] and "POST" in detail[0]["msg"]


@pytest.fixture(scope="module")
def server_port():
    import uvicorn

    from boomsim.web._http import server_options

    sock = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    config = uvicorn.Config(create_app(Limits()), host="127.0.0.1", port=port, **server_options())
    server = uvicorn.Server(config)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started:
        assert thread.is_alive() and time.monotonic() < deadline, "the server did not start"
        time.sleep(0.05)
    yield port
    server.should_exit = True
    thread.join(timeout=10)
    sock.close()


def _raw(port: int, request: bytes) -> tuple[bytes, bytes]:
    with socket.create_connection(("127.0.0.1", port), timeout=10) as conn:
        conn.sendall(request)
        data = b""
        while chunk := conn.recv(65536):
            data += chunk
    head, _, body = data.partition(b"\r\n\r\n")
    return head, body


@pytest.mark.parametrize("length", [b"abc", b"-5", b"1, 2"])
def test_a_bad_content_length_is_a_json_400(server_port, length):
    head, body = _raw(
        server_port,
        b"POST /api/fly HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
        b"Content-Length: " + length + b"\r\n\r\n{}",
    )
    assert head.startswith(b"HTTP/1.1 400"), head
    assert b"content-type: application/json" in head.lower(), head
    detail = _shape(json.loads(body))
    assert detail[0]["loc"] == "body"
