"""What every ``boomsim`` command shares: the consoles, the one-line error exit, config options.

Results go to stdout, warnings and progress to stderr, so ``--json`` output always parses.
A bad input ends the command with one clear line on stderr and exit status 2, never a traceback.

User text is never rich markup: both consoles are made with ``markup=False, emoji=False``, so a
``[/x]`` or ``:smile:`` that a user typed is printed as typed, in messages and in table cells
alike. Style comes only from :class:`rich.text.Text` objects (:func:`styled`). A command adds
itself with ``app.command(NAME)(user_errors(func))`` and reports with :func:`fail`,
:func:`warn`, :func:`note` and :func:`wrote`; it writes its files through
:class:`boomsim._io.StagedOutputs` or :func:`boomsim._io.atomic_file`.

Exit status (README, "Command line"): 0 done; 1 done but the result is a failure (every case of
a study failed, the tuner missed); 2 bad input; 70 an internal error (a bug: one line, the
traceback with ``BOOMSIM_DEBUG=1``); 130 interrupted.
"""

from __future__ import annotations

import functools
import json
import math
import os
import sys
import warnings
from collections.abc import Iterable
from pathlib import Path
from typing import Annotated

import click
import typer
from rich.console import Console
from rich.text import Text

from boomsim._format import name_arms

#: Exit statuses of every command (module docstring).
EXIT_FAILED, EXIT_USAGE, EXIT_INTERNAL, EXIT_INTERRUPTED = 1, 2, 70, 130

out = Console(markup=False, emoji=False, highlight=False)
err = Console(stderr=True, markup=False, emoji=False, highlight=False)


def styled(label: str, style: str, message: str) -> Text:
    """``label`` in ``style``, then ``message`` as plain text (never read as markup)."""
    return Text.assemble((label, style), " ", one_line(message))


def one_line(message: str) -> str:
    """The first line of ``message`` (an error is one line on the terminal)."""
    text = str(message)
    return text.splitlines()[0] if text.strip() else text


def _show_warning(message, category, filename, lineno, file=None, line=None):
    warn(str(message))


def warn(message: str) -> None:
    """One ``warning:`` line on stderr."""
    err.print(styled("warning:", "yellow", name_arms(message)), soft_wrap=True)


def note(message: str) -> None:
    """One plain line on stderr (progress, notes, hints)."""
    err.print(Text(str(message)), soft_wrap=True)


def wrote(paths: Iterable[Path | str]) -> None:
    """Name every file a command wrote, on stderr (stdout stays for results)."""
    names = [str(p) for p in paths]
    if names:
        note(f"wrote: {', '.join(names)}")


def fail(message: str, code: int = EXIT_USAGE) -> typer.Exit:
    """Print one ``error:`` line on stderr and return the exit to raise (status 2: bad input).

    An arm's key is followed by its number as the tables count arms:
    ``boomerang.arms[1].root_chord_m (arm 2) = -1: …`` (:func:`boomsim._format.name_arms`)."""
    err.print(styled("error:", "red", name_arms(message)), soft_wrap=True)
    return typer.Exit(code=code)


def user_errors(func):
    """Every way a command can end, as one line and a truthful exit status (never a traceback).

    The library's input errors (``ValueError`` incl. ``ConfigError``, ``TypeError``,
    ``OSError``, ``KeyError``, ``RecursionError``) exit 2, Ctrl-C exits 130, anything else is a
    bug: one line, exit 70, the traceback only with ``BOOMSIM_DEBUG=1``. No line shows an
    exception's class name.
    """

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        previous, warnings.showwarning = warnings.showwarning, _show_warning
        try:
            return func(*args, **kwargs)
        except (typer.Exit, typer.Abort, click.exceptions.Exit, click.ClickException, click.Abort):
            raise
        except KeyboardInterrupt:
            raise fail("interrupted", EXIT_INTERRUPTED) from None
        except RecursionError:
            raise fail("the input is too deeply nested to read") from None
        except OSError as exc:
            raise fail(one_line(_os_message(exc))) from None
        except (ValueError, TypeError, KeyError) as exc:
            text = str(getattr(exc, "brief", exc))  # a ConfigError's one-line form
            raise fail(one_line(text) if text.strip() else "bad input") from None
        except Exception as exc:
            if os.environ.get("BOOMSIM_DEBUG"):
                raise
            raise fail(_internal(exc), EXIT_INTERNAL) from None
        finally:  # the command's warnings only: an embedding program keeps its own printer
            warnings.showwarning = previous

    return wrapper


def _os_message(exc: OSError) -> str:
    """An operating-system error as the path and what is wrong with it (``README.md/x: not a
    directory``), not Python's ``[Errno 20] Not a directory: 'README.md/x'``; boomsim's own
    messages (no errno) as they are."""
    if exc.errno is None or not isinstance(exc.strerror, str) or not exc.strerror:
        return str(exc) if str(exc).strip() else "bad input"
    first = exc.strerror.split(" ", 1)[0]
    lower = first.lower() if first[1:].islower() else first  # "Not" → "not", "EOF" stays
    reason = lower + exc.strerror[len(first) :]
    if exc.filename is None:
        return reason
    if exc.filename2 is not None:
        return f"{exc.filename} → {exc.filename2}: {reason}"
    return f"{exc.filename}: {reason}"


def _internal(exc: BaseException) -> str:
    """The line of a bug: what it said, never its class name (a library's own exception type
    means nothing to a user; BOOMSIM_DEBUG=1 shows the traceback with it)."""
    text = one_line(str(exc)).strip()
    tail = "a bug in boomsim; BOOMSIM_DEBUG=1 shows the traceback, please report it"
    return f"internal error: {text} ({tail})" if text else f"internal error ({tail})"


def parse_int_list(text: str | None, option: str = "--only") -> list[int] | None:
    """Parse ``"13,14,22"`` (ranges ``8-11`` allowed) into integers.

    Raises
    ------
    ValueError
        Naming ``option`` and the item: not a whole number, a range whose end is below its start
        (``22-13``), or nothing at all.
    """
    if text is None:
        return None
    from boomsim._config_text import short_repr

    shown = short_repr(text)  # a pasted megabyte is not repeated back
    numbers: list[int] = []
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        lo, dash, hi = part.partition("-")
        try:
            first, last = (int(lo), int(hi)) if dash else (int(part), int(part))
        except ValueError:
            raise ValueError(
                f"{option} {shown}: {short_repr(part)} is not a figure number or a range like 8-11"
            ) from None
        if last < first:
            raise ValueError(f"{option} {shown}: the range {part} is empty (write {last}-{first})")
        if last - first > 1000:
            raise ValueError(f"{option} {shown}: the range {part} is too long")
        numbers.extend(range(first, last + 1))
    if not numbers:
        raise ValueError(f"{option} {shown}: no figure numbers")
    return numbers


def build_config(
    config_path: Path | None,
    model: str | None = None,
    sets: list[str] | None = None,
    preset: str | None = None,
    known_throw: bool = False,
):
    """Config from an optional TOML file, ``--preset``, ``--known-throw``, ``--model`` and
    ``--set key=value``, applied in that order (a later one wins). An entry key
    (``--set boomerang.arms[1].coning_deg=3``) writes the boomerang's arms out in full, so the
    config has them instead of its ``boomerang.preset``."""
    from boomsim.config import (
        Config,
        ConfigError,
        default_config,
        load_config,
        override,
        parse_value,
    )

    config = load_config(config_path) if config_path is not None else default_config()
    changes: dict = {}
    if preset is not None:
        # the preset alone, as boomsim.presets.returning_throw and the Python API set it: the
        # config derives the rest, so --preset flies exactly what override() flies
        changes["boomerang.preset"] = preset
    if known_throw:
        from boomsim.presets import RETURNING_THROWS, returning_throw

        if preset is None:
            raise ConfigError(
                f"--known-throw needs --preset NAME (known for: {', '.join(RETURNING_THROWS)})"
            )
        changes.update(returning_throw(preset))
    if model is not None:
        changes["model.name"] = model
    # in the order given: a run of plain keys is one override, an entry key
    # (boomerang.arms[I].key, the keys sweep and optimize take) is set on what came before it
    steps: list[tuple[str, dict]] = [("plain", changes)]
    for item in sets or []:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected dotted.key=value, e.g. model.drag=false")
        key, value = (part.strip() for part in item.split("=", 1))
        table, dot, name = key.partition(".")
        if table == "boomerang" and "[" in name:
            steps.append(("entry", {key: parse_value(value, f"--set {key}")}))
            continue
        if table not in Config.model_fields or not dot or not name or "." in name:
            raise ConfigError(
                f"--set {item!r}: the key must be <table>.<key> with table one of "
                f"{', '.join(Config.model_fields)}, or an entry key such as "
                "boomerang.arms[0].coning_deg"
            )
        if steps[-1][0] != "plain":
            steps.append(("plain", {}))
        steps[-1][1].pop(key, None)  # a repeated key: the later one wins, in its place
        steps[-1][1][key] = parse_value(value, f"--set {key}")
    for kind, step in steps:
        if kind == "plain" and step:
            config = override(config, step)
        elif kind == "entry":
            from boomsim.studies._keys import set_keys

            config = set_keys(config, step)
    return config


ConfigArg = Annotated[
    Path | None, typer.Argument(help="TOML config file (default: the built-in default throw).")
]
ModelOpt = Annotated[
    str | None,
    typer.Option(
        "--model",
        help="The paper's level-flight model or the 6-DOF blade-element model bet "
        "(shorthand for --set model.name=X).",
    ),
]
SetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override a config key: --set throw.speed_mps=22 (repeatable)."),
]
#: ``--set`` of the commands about the boomerang itself (``planform show``, ``export``): a
#: boomerang key as the example.
BoomerangSetOpt = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override a config key: --set boomerang.mass_kg=0.09 (repeatable)."),
]
PresetOpt = Annotated[
    str | None, typer.Option("--preset", help="Boomerang preset (see boomsim presets).")
]
KnownThrowOpt = Annotated[
    bool,
    typer.Option(
        "--known-throw",
        help="With --preset: fly the preset's known returning 6-DOF throw (boomsim presets).",
    ),
]


#: ``assess.CATCH_RADIUS_M``, written here so that the commands' options do not import the
#: studies (tests/studies/test_catch_radius.py holds them equal).
CATCH_RADIUS = 2.0
CatchRadiusOpt = Annotated[
    float,
    typer.Option(
        "--catch-radius",
        help="How near you a return counts as caught [m], 0.5–20 (2: the centre circle).",
    ),
]


#: The free keys of ``tune`` and ``fit`` by default (``studies.tune.DEFAULT_FREE`` and
#: ``studies.fit.DEFAULT_FREE``), written here for the same reason
#: (tests/cli/test_cli_readability.py holds them equal).
TUNE_FREE = "throw.speed_mps,throw.spin_hz,throw.launch_angle_deg,throw.heading_deg"
FIT_FREE = "throw.speed_mps,throw.spin_hz,throw.launch_angle_deg"


def shown_list(text: str) -> str:
    """A comma-separated default as ``--help`` shows it: a space after each comma, so that the
    help wraps between keys, not inside one."""
    return ", ".join(text.split(","))


ReportOpt = Annotated[
    Path | None,
    typer.Option(
        "--report",
        help="Also write one self-contained HTML report (plots, summary, config; opens offline).",
        metavar="FILE.html",
    ),
]


def check_out_dir(path: Path, option: str = "--out") -> None:
    """Refuse an output folder that cannot be one before anything is flown: the path, or a
    folder above it, is a file."""
    for place in (path, *path.parents):
        if os.path.lexists(place):  # a broken link too: it is in the way
            if not place.is_dir():
                what = "a broken link" if not place.exists() else "a file"
                where = f"is {what}" if place == path else f"is inside {place}, {what}"
                raise ValueError(f"{option} {path}: {where}, not a folder")
            return


def check_report(path: Path | None) -> None:
    """Refuse a ``--report`` path that is not ``.html``, or cannot be written, before anything
    is flown."""
    from boomsim._html import HTML_SUFFIXES

    if path is None:
        return
    if path.suffix.lower() not in HTML_SUFFIXES:
        raise ValueError(f"--report {path}: the report is an HTML file, its name ends in .html")
    check_output_file(path, "--report")


def check_output_file(path: Path, flag: str) -> None:
    """Refuse, before anything is flown, an output file that names a folder or lies under a
    file (its missing folders are made when it is written)."""
    if path.is_dir():
        raise ValueError(f"{flag} {path}: is a folder; give the file's name")
    check_out_dir(path.parent, flag)


def make_out_dir(path: Path, option: str = "--out") -> None:
    """:func:`check_out_dir`, then make the folder (and those above it), before anything is
    flown or drawn: a folder that cannot be made (``--out /proc/x``) was found only after the
    flight, and said without its option. Every command that writes into a folder makes it."""
    check_out_dir(path, option)
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"{option} {path}: cannot be made ({_os_message(exc)})") from None


def make_parent(path: Path, option: str = "--out") -> None:
    """:func:`check_output_file`, then make the file's folder: every command makes the folders
    of the files it writes (``planform show``, ``export`` and ``from-outline`` had refused a
    missing one, each in its own words)."""
    check_output_file(path, option)
    make_out_dir(path.parent, option)  # (the parent of a bare name is ".")


def write_report(report, path: Path) -> Path:
    """Write a :class:`boomsim.plotting.report.Report` to ``path`` (its folder made if missing)."""
    path.parent.mkdir(parents=True, exist_ok=True)
    return report.write(path)


#: A flight's end in the words of a title (the table's "how it ended" row keeps the code, as
#: the JSON and the study tables have it).
def ending(summary: dict, height_m: float | None = None) -> str:
    """How the flight of ``summary`` ended, for a table's title: a return said as the catch it
    is or is not (``returned`` counts any closest approach after a 180° turn), with its height
    ``height_m`` where that is above a thrower's reach, any other end in words
    (``models.common.END_WORDS``)."""
    from boomsim.models.common import END_WORDS, above_reach, at_thrower, came_back_to, said_miss

    reason, miss = summary["end_reason"], summary["miss_distance_m"]
    if reason != "returned" or miss is None:
        return END_WORDS.get(reason, str(reason))
    if at_thrower(miss):
        return f"came back {came_back_to(miss)}{above_reach(height_m)}"
    return f"turned back, {said_miss(miss)} from the thrower"


def note_beyond_thrower(config) -> None:
    """Say so when the throw's speed or spin lies outside a human thrower's (``assess``'s
    envelope): the model flies it, but no hand throws it (``fly``, and ``tune``'s answer)."""
    from boomsim.studies.assess import beyond_thrower

    beyond = []
    for key, name, unit in (
        ("throw.speed_mps", "speed", "m/s"),
        ("throw.spin_hz", "spin", "rev/s"),
    ):
        value = getattr(config.throw, key.split(".")[1])
        range_ = beyond_thrower(key, value, digits=6)
        if range_:
            beyond.append(f"{name} {value:g} {unit} (a thrower's {range_})")
    if beyond:
        note(
            f"outside a human thrower's envelope (boomsim assess's): {'; '.join(beyond)}. The "
            "model flies it; no hand throws it"
        )


def return_height(flight) -> float | None:
    """The height of a flight's return [m] (None when it did not come back)."""
    i = flight.returned_index
    return None if i is None else float(flight.series["z_m"][i])


def summary_table(summary: dict, title: str, *others: dict, columns: tuple[str, ...] = ()):
    """A flight's summary as a designer reads it: labels with units (``SUMMARY_LABELS``), numbers
    rounded (:func:`boomsim._format.number`), and the layover ``90° − θ`` beside each θ.

    With ``others`` (summaries of the same keys) a column each, headed by ``columns`` (the first
    summary's header first), and a last column with the difference of the last from the first
    (``boomsim compare`` of the two models)."""
    from rich.table import Table

    from boomsim._format import THETA_LAYOVERS, key_label, layover_deg, number
    from boomsim.flight import SUMMARY_LABELS

    rows = [summary, *others]
    if others and len(columns) != len(rows):
        raise ValueError(f"summary_table: {len(rows)} summaries need as many columns")
    table = Table(title=title, show_header=True, header_style="bold")
    table.add_column("quantity")
    for name in columns or ("value",):
        table.add_column(name, justify="right")
    if others:
        table.add_column(f"{columns[-1]} − {columns[0]}", justify="right")
    values = [v for row in rows for v in row.values()]
    sizes = [abs(v) for v in values if isinstance(v, float) and math.isfinite(v)]
    scale = max(sizes, default=None)  # a y_min of -1e-17 m beside a 22 m loop is 0

    def cells(of) -> list[str]:
        got = [of(row) for row in rows]
        if not others:
            return [number(v, scale=scale) for v in got]
        both = all(isinstance(v, float) and math.isfinite(v) for v in (got[0], got[-1]))
        diff = number(got[-1] - got[0], scale=scale) if both else ""
        if diff and not diff.startswith("-") and diff != "0":
            diff = "+" + diff
        return [*(number(v, scale=scale) for v in got), diff]

    for key in summary:
        table.add_row(SUMMARY_LABELS.get(key, key_label(key)), *cells(lambda r, k=key: r[k]))
        if key in THETA_LAYOVERS and isinstance(summary[key], float):

            def layover(row, k=key):
                return layover_deg(row[k]) if isinstance(row[k], float) else row[k]

            table.add_row(f"{THETA_LAYOVERS[key]}, 90° − θ [°]", *cells(layover))
    return table


def print_json(data: dict) -> None:
    """Write ``data`` as JSON on stdout (no rich markup, no NaN)."""
    sys.stdout.write(json.dumps(data, indent=2, allow_nan=False) + "\n")
