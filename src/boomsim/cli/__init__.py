r"""The ``boomsim`` command line: parsing and I/O only, no physics (one module per command group).

Each module ``register(app)``\ s its commands; a new command group is a new module here plus one
line in :func:`_register_commands`.
"""

from __future__ import annotations

import gc
import importlib
import importlib.util
from pathlib import PurePath
from typing import Annotated, Any, get_args, get_origin

import typer
from typer.core import TyperGroup

from boomsim._version import __version__

__all__ = ["app", "main"]


def _usage_errors() -> tuple[type[Exception], ...]:
    """The usage-error classes the command line raises: typer's own copy of click (typer 0.20
    and later vendor it as ``typer._click``), and click's."""
    import click

    found = [click.exceptions.UsageError]
    vendored = importlib.util.find_spec("typer._click")
    if vendored is not None:
        found.append(importlib.import_module("typer._click.exceptions").UsageError)
    return tuple(found)


class _OneLineUsageError(_usage_errors()[-1]):  # type: ignore[misc]
    """A usage error said as one ``error:`` line, as every other bad input is (README, "Command
    line"), not click's usage block; exit status 2 still. A usage error of the click that typer
    runs on (``app(..., standalone_mode=False)`` raises it as it raised click's)."""

    def show(self, file: Any = None) -> None:
        typer.echo(f"error: {self.format_message()}", file=file, err=True)


def _one_line(exc: Any) -> Exception:
    """``exc`` as a :class:`_OneLineUsageError` naming the command whose ``--help`` lists the
    options; a usage error with a ``show`` of its own (the help printed for a group without
    arguments) is left as it is."""
    classes = _usage_errors()
    own: Any = next(c for c in type(exc).__mro__ if c in classes)
    if type(exc).show is not own.show:
        return exc
    ctx = getattr(exc, "ctx", None)
    where = ctx.command_path if ctx is not None else "boomsim"
    return _OneLineUsageError(f"{exc.format_message()} ({where} --help lists the options)")


#: What ``--help`` shows for an option's value, by the command and the option's name or by the
#: option's name alone (the others by their type, :data:`_TYPE_METAVARS`): typer's own
#: placeholders are Python's types, "<list[str]>".
_METAVARS = {
    "--set": "KEY=VALUE",
    "--vary": "KEY=VALUES",
    "--disperse": "KEY=DIST",
    "--bounds": "KEY=LO:HI",
    "--constraint": "RULE",
    "--model": "paper|bet",
    "--preset": "NAME",
    "--section": "NAME",
    "--source": "SOURCE",
    "--scheduler": "ADDRESS",
    "--symptom": "SYMPTOM",
    "--only": "NAMES",
    "--free": "KEYS",
    "--frame": "VALUES",
    "--plot": "METRIC",
    "--loss": "LOSS",
    "--start": "START",
    "--show": "WHAT",
    "--objective": "NAME",
    "--host": "HOST",
    "--format": "FORMAT",
    "--catch-radius": "M",
    "--sigma": "M",
    "--target": "M",
    "--re": "RE",
    "--pitch-deg": "DEG",
    "--units": "mm|cm|m|in|px",
    "--handedness": "right|left",
    "--out": "PATH",
    # a command's own (its name first), where the same option takes other values
    "optimize --vary": "KEY=LO:HI",
    "presets --show": "NAME",
    "figures --only": "NUMBERS",
    "validate --only": "NAMES",
}
_TYPE_METAVARS = {"integer": "N", "float": "NUMBER", "text": "TEXT", "path": "PATH"}


def _name_values(group: Any) -> None:
    """Give every option of ``group``'s commands (and of its groups' commands) a placeholder
    from :data:`_METAVARS`, or from its type, where it has none of its own (an argument keeps
    its name and type: "config_path <path>")."""
    for command in group.commands.values():
        if hasattr(command, "commands"):
            _name_values(command)
        else:
            _refuse_repeats(command)
        for param in command.params:
            if param.param_type_name != "option" or param.metavar is not None or param.is_flag:
                continue
            names = [f"{command.name} {o}" for o in param.opts] + list(param.opts)
            named = next((_METAVARS[o] for o in names if o in _METAVARS), None)
            param.metavar = named or _TYPE_METAVARS.get(_kind(param), "VALUE")


def _refuse_repeats(command: Any) -> None:
    """Make ``command`` refuse an option of one value given twice (a thrower's trial: ``fly
    --preset a --preset b`` flew b without a word, ``fit --free x --free y`` fitted y alone);
    the options that collect (``--set``, ``--vary``, …) are taken as often as given."""
    single = {
        opt: param.opts[0]
        for param in command.params
        if param.param_type_name == "option" and not param.multiple and not param.is_flag
        for opt in param.opts
    }
    parse = command.parse_args

    def parse_args(ctx: Any, args: list[str]) -> Any:
        seen: dict[str, str] = {}
        for token in args:
            if token == "--":
                break
            name = token.split("=", 1)[0] if token.startswith("--") else token
            if name not in single:
                continue
            first = single[name]
            if first in seen:
                import click

                also = "" if seen[first] == name else f" (also as {seen[first]})"
                raise click.UsageError(f"{name} is given twice{also}; give it once", ctx)
            seen[first] = name
        return parse(ctx, args)

    command.parse_args = parse_args


def _kind(param: Any) -> str:
    """An option's value type, "integer", "float", "text" or "path" (or ""), from typer's
    annotation (typer ≥ 0.25) or click's parameter type (earlier typer)."""
    desc = getattr(param, "type_descriptor", None)
    if desc is not None:
        annotation = desc.annotation
        if get_origin(annotation) is list:
            annotation = get_args(annotation)[0]
        if isinstance(annotation, type) and issubclass(annotation, PurePath):
            return "path"
        return {int: "integer", float: "float", str: "text"}.get(annotation, "")
    name = str(getattr(getattr(param, "type", None), "name", ""))
    return next((k for k in _TYPE_METAVARS if k in name), "")


class _Group(TyperGroup):
    """boomsim's command group: a mistyped option or a value out of an option's range, in the
    group's own options or any command's, is one ``error:`` line (:func:`_one_line`). Only this
    command line's errors are changed, not click's or typer's classes. Its options' values have
    placeholders that say what they are (:func:`_name_values`)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        _name_values(self)

    def make_context(self, *args: Any, **kwargs: Any) -> Any:
        try:
            return super().make_context(*args, **kwargs)
        except _usage_errors() as exc:
            raise _one_line(exc) from None

    def invoke(self, ctx: Any) -> Any:
        try:
            return super().invoke(ctx)
        except _usage_errors() as exc:
            raise _one_line(exc) from None


app = typer.Typer(
    name="boomsim",
    help="Simulate the flight of boomerangs (Gudem, Schütz & Holland's model and beyond).",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # help text as written: rich markup would eat every "[m/s]"
    cls=_Group,
)


def _print_version(value: bool) -> None:
    if value:
        typer.echo(__version__)
        raise typer.Exit()


@app.callback()
def _options(
    version: Annotated[
        bool,
        typer.Option(
            "--version",
            help="Print the boomsim version and exit (as boomsim version does).",
            callback=_print_version,
            is_eager=True,
        ),
    ] = False,
) -> None:
    """Simulate the flight of boomerangs (Gudem, Schütz & Holland's model and beyond)."""


#: Command-group modules, in the order their commands appear in ``boomsim --help``.
COMMAND_MODULES = (
    "boomsim.cli.flight",
    "boomsim.cli.airfoil",
    "boomsim.cli.bet",
    "boomsim.cli.compare",
    "boomsim.cli.planform",
    "boomsim.cli.advise",
    "boomsim.cli.studies",
    "boomsim.cli.optimize",
    "boomsim.cli.fit",
    "boomsim.cli.validate",
    "boomsim.cli.serve",
)


def main() -> None:
    """The console script ``boomsim``: :data:`app` with the cyclic collector kept off the imports.

    Everything imported so far lives to the process's end, so it is frozen (``gc.freeze``): the
    collections that the command's own imports (pandas, scipy through numba, matplotlib) set
    off no longer trace it. Frozen again when the command ends, the objects are not traced
    once more by the interpreter's last collection. Together about 0.8 s of a study command's
    3.3 s fixed cost (docs/bet.md, "Issue 22, measured an eighth time"). Embedded use
    (``app()``, the tests' runner) is unchanged.
    """
    gc.freeze()
    try:
        app()
    finally:
        gc.freeze()


def _register_commands() -> None:
    """Commands whose bodies live in their own modules (``register(app)`` each)."""
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:  # an optional dependency of that group is missing
            if exc.name != name:
                raise
            continue
        module.register(app)


_register_commands()
