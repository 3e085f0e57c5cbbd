"""The HTTP server of ``boomsim serve``: uvicorn, answering even an unreadable request as JSON.

uvicorn's HTTP parser refuses a request it cannot read (a Content-Length that is not a number of
bytes, a broken request line or header) before the app sees it, and answered in plain text
("Invalid HTTP request received."). :func:`server_options` give uvicorn a protocol whose 400 is
in the API's one error shape (:mod:`boomsim.web._errors`), so a client always gets JSON.
"""

from __future__ import annotations

import json
from typing import Any

__all__ = ["BAD_REQUEST", "server_options"]

#: The message of a request the HTTP parser refused.
BAD_REQUEST = (
    "the HTTP request could not be read (a malformed request line or header, such as a "
    "Content-Length that is not a number of bytes)"
)


def _json_400() -> bytes:
    body = json.dumps({"detail": [{"loc": "body", "msg": BAD_REQUEST}]}).encode()
    head = (
        "HTTP/1.1 400 Bad Request\r\ncontent-type: application/json\r\n"
        f"content-length: {len(body)}\r\nconnection: close\r\n\r\n"
    )
    return head.encode("ascii") + body


def _protocol_class() -> type:
    """uvicorn's own HTTP protocol (httptools where installed, else h11), with a JSON 400."""
    try:
        from uvicorn.protocols.http.httptools_impl import HttpToolsProtocol as Base
    except ImportError:
        from uvicorn.protocols.http.h11_impl import H11Protocol as Base  # type: ignore[assignment]

    class JsonBadRequestProtocol(Base):  # type: ignore[misc, valid-type]
        def send_400_response(self, msg: str) -> None:
            # Written directly: the parser's state is broken, and the connection closes.
            self.transport.write(_json_400())
            self.transport.close()

    return JsonBadRequestProtocol


def server_options() -> dict[str, Any]:
    """The keyword arguments of ``uvicorn.run``/``uvicorn.Config`` for this app besides the
    address: the JSON-400 protocol and the log level."""
    return {"log_level": "warning", "http": _protocol_class()}
