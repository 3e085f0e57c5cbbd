"""``boomsim serve``: the browser app on a local web server (needs the ``web`` extra)."""

from __future__ import annotations

import ipaddress
from typing import Annotated

import typer

__all__ = ["register", "serve"]


def _is_loopback(host: str) -> bool:
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


def serve(
    host: Annotated[
        str,
        typer.Option("--host", help="Address to bind; the default serves this machine only."),
    ] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", min=1, max=65535, help="TCP port.")] = 8000,
    max_concurrent: Annotated[
        int, typer.Option("--max-concurrent", min=1, max=64, help="Simulations at once.")
    ] = 2,
) -> None:
    """Serve the browser app: edit a throw, fly it, compare, download TOML and CSV."""
    from boomsim.cli._common import err, out, warn

    try:
        import uvicorn

        from boomsim.web import Limits, create_app
    except ImportError as exc:
        raise ValueError(
            f"boomsim serve needs the web extra (pip install 'boomsim[web]'): {exc}"
        ) from None
    shown = f"[{host}]" if ":" in host else host
    _check_free(host, port, shown)  # before the address is printed as this server's
    app = create_app(Limits(max_concurrent=max_concurrent), warm_up=True)
    out.print(f"boomsim web app: http://{shown}:{port}/", highlight=False, soft_wrap=True)
    if not _is_loopback(host):
        warn(
            f"listening on {host}: other machines can reach this server (it has no authentication)"
        )
    err.print("press Ctrl+C to stop", highlight=False)
    from boomsim.web._http import server_options  # a request uvicorn cannot read: JSON 400

    uvicorn.run(app, host=host, port=port, **server_options())


def _check_free(host: str, port: int, shown: str) -> None:
    """A ValueError (one ``error:`` line) when ``host:port`` cannot be listened on: a thrower's
    trial had the address printed as this server's, then uvicorn's own error and exit 3."""
    import socket

    try:
        family, kind, proto, _, address = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM)[0]
    except socket.gaierror as exc:
        raise ValueError(
            f"--host {host}: not an address of this machine ({exc.strerror})"
        ) from None
    with socket.socket(family, kind, proto) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as uvicorn binds
        try:
            probe.bind(address)
        except OSError as exc:
            raise ValueError(
                f"--port {port}: cannot listen on {shown}:{port} ({exc.strerror}); another "
                "server may be using it: choose another --port"
            ) from None


def register(app: typer.Typer) -> None:
    """Add ``boomsim serve`` to the CLI."""
    from boomsim.cli._common import user_errors

    app.command("serve")(user_errors(serve))
