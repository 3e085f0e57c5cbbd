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
    app = create_app(Limits(max_concurrent=max_concurrent), warm_up=True)
    shown = f"[{host}]" if ":" in host else host
    out.print(f"boomsim web app: http://{shown}:{port}/", highlight=False, soft_wrap=True)
    if not _is_loopback(host):
        warn(
            f"listening on {host}: other machines can reach this server (it has no authentication)"
        )
    err.print("press Ctrl+C to stop", highlight=False)
    from boomsim.web._http import server_options  # a request uvicorn cannot read: JSON 400

    uvicorn.run(app, host=host, port=port, **server_options())


def register(app: typer.Typer) -> None:
    """Add ``boomsim serve`` to the CLI."""
    from boomsim.cli._common import user_errors

    app.command("serve")(user_errors(serve))
