"""The ``boomsim`` command line: parsing and I/O only, no physics.

Results go to stdout, warnings and progress to stderr, so ``--json`` output always parses.
A bad input ends the command with one clear line on stderr and exit status 2, never a traceback.
"""

from __future__ import annotations

import functools
import json
import sys
import warnings
from pathlib import Path
from typing import Annotated

import typer
from rich.console import Console

from boomsim._version import __version__

app = typer.Typer(
    name="boomsim",
    help="Simulate the flight of boomerangs (Gudem, Schütz & Holland's model and beyond).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
out = Console()
err = Console(stderr=True)


def _show_warning(message, category, filename, lineno, file=None, line=None):
    err.print(f"[yellow]warning:[/yellow] {message}", highlight=False)


def fail(message: str) -> typer.Exit:
    """Print one line on stderr and return the exit to raise."""
    err.print(f"[red]error:[/red] {message}", highlight=False, soft_wrap=True)
    return typer.Exit(code=2)


def user_errors(func):
    """Turn the library's input errors into one line on stderr and exit status 2."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        warnings.showwarning = _show_warning
        try:
            return func(*args, **kwargs)
        except (ValueError, FileNotFoundError, KeyError) as exc:
            raise fail(str(exc).splitlines()[0] if str(exc) else type(exc).__name__) from None

    return wrapper


def parse_int_list(text: str | None) -> list[int] | None:
    """Parse ``"13,14,22"`` (ranges ``8-11`` allowed) into integers."""
    if text is None:
        return None
    numbers: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        if "-" in part:
            lo, hi = part.split("-", 1)
            numbers.extend(range(int(lo), int(hi) + 1))
        else:
            numbers.append(int(part))
    return numbers


@app.command()
@user_errors
def figures(
    out_dir: Annotated[Path, typer.Option("--out", help="Folder for figNN.png and figNN.csv.")] = (
        Path("figures")
    ),
    only: Annotated[
        str | None, typer.Option("--only", help="Comma-separated figure numbers, e.g. 13,14,22.")
    ] = None,
) -> None:
    """Reproduce the paper's figures: each as figNN.png with its data in figNN.csv."""
    from boomsim.paper import available_figures

    registry = available_figures()
    try:
        wanted = parse_int_list(only)
    except ValueError:
        raise fail(f"--only must be comma-separated figure numbers, got {only!r}") from None
    numbers = list(registry) if wanted is None else wanted
    unknown = [n for n in numbers if n not in registry]
    if unknown:
        allowed = ", ".join(str(n) for n in registry)
        raise fail(f"--only: no figure {unknown[0]} (available: {allowed})")
    for number in numbers:
        err.print(f"drawing Fig. {number} …", highlight=False)
        png = registry[number](out_dir)
        out.print(str(png), highlight=False)


@app.command()
def version() -> None:
    """Print the boomsim version."""
    out.print(__version__)


def main() -> None:  # pragma: no cover - entry point
    app()


def _print_json(data: dict) -> None:
    sys.stdout.write(json.dumps(data, indent=2, allow_nan=False) + "\n")
