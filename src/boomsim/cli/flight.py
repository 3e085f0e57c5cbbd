"""``boomsim fly``, ``boomsim figures`` and ``boomsim version``: one throw, the paper's figures."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from boomsim._io import StagedOutputs
from boomsim._version import __version__
from boomsim.cli._common import (
    EXIT_FAILED,
    ConfigArg,
    KnownThrowOpt,
    ModelOpt,
    PresetOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_out_dir,
    check_report,
    ending,
    fail,
    make_out_dir,
    note,
    note_beyond_thrower,
    out,
    parse_int_list,
    print_json,
    return_height,
    summary_table,
    user_errors,
    warn,
    write_report,
    wrote,
)

__all__ = ["register"]


def figures(
    out_dir: Annotated[Path, typer.Option("--out", help="Folder for figNN.png and figNN.csv.")] = (
        Path("figures")
    ),
    only: Annotated[
        str | None, typer.Option("--only", help="Comma-separated figure numbers, e.g. 13,14,22.")
    ] = None,
) -> None:
    """Reproduce the paper's figures: each as figNN.png with its data in figNN.csv."""
    from boomsim.figures import available_figures

    registry = available_figures()
    wanted = parse_int_list(only, "--only")
    numbers = list(registry) if wanted is None else wanted
    unknown = [n for n in numbers if n not in registry]
    if unknown:
        allowed = ", ".join(str(n) for n in registry)
        raise fail(f"--only: no figure {unknown[0]} (available: {allowed})")
    for number in numbers:
        note(f"drawing Fig. {number} …")
        png = registry[number](out_dir)
        wrote([png, png.with_suffix(".csv")])  # stderr: stdout stays for results


def fly(
    config_path: ConfigArg = None,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    known_throw: KnownThrowOpt = False,
    out_dir: Annotated[
        Path, typer.Option("--out", help="Folder for plots and the flight table.")
    ] = (Path("out")),
    json_out: Annotated[
        bool, typer.Option("--json", help="Print only the summary as JSON.")
    ] = False,
    no_plots: Annotated[bool, typer.Option("--no-plots", help="Do not draw the plots.")] = False,
    animate: Annotated[
        Path | None,
        typer.Option(
            "--animate",
            help="Also write an animation of the flight: FILE.gif, or FILE.mp4 with"
            " pip install 'boomsim[video]'.",
            metavar="FILE",
        ),
    ] = None,
    max_frames: Annotated[
        int, typer.Option("--max-frames", help="Most frames of the --animate file.", min=2)
    ] = 150,
    report: ReportOpt = None,
) -> None:
    """Fly one throw: summary table, plots and the flight table (CSV + JSON metadata) in --out.

    The files appear together when all are written (none when the command stops on an error);
    stderr names each. Exit status 1 when the solver gave up (max_steps, solver_failure): the
    flight up to there is written all the same.
    """
    from boomsim.models.common import GAVE_UP
    from boomsim.simulate import simulate

    if animate is not None:
        _check_animate(animate)
    check_report(report)
    check_out_dir(out_dir)  # a file in the way, before the config is read
    config = build_config(config_path, model, sets, preset, known_throw)
    make_out_dir(out_dir)  # before the flight, not before a bad config (a review)
    if not json_out:
        note(f"flying ({config.model.name} model) …")
    note_beyond_thrower(config)  # on stderr, so with --json too (README: warnings to stderr)
    flight = simulate(config)
    summary = flight.summary()
    outside: list[Path] = []
    with StagedOutputs(out_dir) as staged:
        flight.save(staged.folder / "flight.csv")
        if not no_plots:
            from boomsim.plotting.flight import save_flight_plots

            save_flight_plots(flight, staged.folder)
        if animate is not None:
            outside += _write_animation(flight, animate, out_dir, staged.folder, max_frames)
    if report is not None:
        from boomsim.plotting.report import flight_report

        title = f"boomsim fly ({flight.config.model.name} model): {flight.status}"
        outside.append(write_report(flight_report({"flight": flight}, title=title), report))
    if json_out:
        print_json(summary)
    else:
        out.print(summary_table(summary, f"boomsim fly: {ending(summary, return_height(flight))}"))
        out.print(flight.message, soft_wrap=True)  # a result: stdout (README)
    gave_up = flight.status in GAVE_UP  # where the solver stopped, not where it flew
    if gave_up:
        warn(f"the solver gave up after {summary['flight_time_s']:.2f} s: {flight.message}")
    else:
        _hint_short_flight(flight, preset, known_throw)
    wrote([*staged.written, *outside])
    if gave_up:  # README: the command ran, its result is a failure
        raise typer.Exit(code=EXIT_FAILED)


def _check_animate(path: Path) -> None:
    """Refuse an ``--animate`` file that cannot be written before the flight is flown."""
    from boomsim.plotting.animation import check_animation_path

    try:
        check_animation_path(path)
    except (ValueError, ImportError) as exc:
        raise fail(f"--animate {path}: {exc}") from None


def _write_animation(
    flight, path: Path, out_dir: Path, staged: Path, max_frames: int
) -> list[Path]:
    """The animation: into the staged ``--out`` folder when it lies there (it then appears with
    the other files), else written whole beside them; returns the path written outside."""
    try:
        inside = path.resolve().relative_to(out_dir.resolve())
    except ValueError:
        path.parent.mkdir(parents=True, exist_ok=True)
        flight.animate(path, max_frames=max_frames)
        return [path]
    target = staged / inside
    target.parent.mkdir(parents=True, exist_ok=True)
    flight.animate(target, max_frames=max_frames)
    return []


#: A flight that ends sooner than this without returning gets a hint beside its summary [s].
SHORT_FLIGHT_S = 1.0


def _hint_short_flight(flight, preset: str | None, known_throw: bool) -> None:
    """Say so when a flight ends at once (the default throw on the 6-DOF model tumbles)."""
    summary = flight.summary()
    time_s = summary["flight_time_s"]
    if flight.returned or time_s is None or time_s >= SHORT_FLIGHT_S:
        return
    from boomsim.presets import RETURNING_THROWS

    message = f"the flight ended after {time_s:.2f} s ({summary['end_reason']}) without returning"
    if flight.config.model.name == "bet" and not known_throw:
        name = preset if preset in RETURNING_THROWS else next(iter(RETURNING_THROWS))
        message += (
            "; the built-in throw is the paper model's, the 6-DOF model needs its own launch:"
            f" try boomsim fly --preset {name} --known-throw (boomsim presets lists them)"
        )
    warn(message)


def version() -> None:
    """Print the boomsim version."""
    out.print(__version__)


def register(app: typer.Typer) -> None:
    """Add ``figures``, ``fly`` and ``version`` to ``app``."""
    app.command("figures")(user_errors(figures))
    app.command("fly")(user_errors(fly))
    app.command("version")(version)
