"""``boomsim optimize``: the design that best meets an objective (parsing and I/O only).

The search is :func:`boomsim.studies.optimize.optimize`; results go to stdout (a table, or
``--json``), progress and notes to stderr, the files to ``--out`` (docs/optimize.md).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from boomsim._config_text import SEED_MAX
from boomsim.cli._common import (
    CATCH_RADIUS,
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    CatchRadiusOpt,
    ConfigArg,
    ModelOpt,
    PresetOpt,
    SetOpt,
    build_config,
    err,
    fail,
    note,
    out,
    print_json,
    user_errors,
    warn,
    wrote,
)
from boomsim.cli.studies import JsonOpt, NoProgressOpt, WorkersOpt, _progress_bar

__all__ = ["register"]

_OBJECTIVE_HELP = (
    "Required. catch-rate (share of a thrower's scattered throws caught within --catch-radius, "
    "maximised), "
    "loop-size (farthest distance [m], max), time-aloft (flight time [s], max), "
    "fast-catch (time to the catch [s], min; must come back within --catch-radius), "
    "accuracy (miss distance at the return [m], min; must return), "
    "mass (the mass that flies [kg], min)."
)


def optimize_command(
    config_path: ConfigArg = None,
    vary: Annotated[
        list[str] | None,
        typer.Option(
            "--vary",
            help="KEY=LO:HI in the key's unit, repeatable: throw.spin_hz=8:14, boomerang.mass_kg="
            "0.03:0.08, boomerang.arms[1].coning_deg=0:5 (arm 2), boomerang.arms[*].tip_pitch_deg"
            "=0:8 (every arm).",
        ),
    ] = None,
    objective: Annotated[
        str | None, typer.Option("--objective", help=_OBJECTIVE_HELP, metavar="NAME")
    ] = None,
    constraint: Annotated[
        list[str] | None,
        typer.Option(
            "--constraint",
            help="returned, caught (back within --catch-radius) or KEY<VALUE / KEY>VALUE in the "
            "key's unit "
            "(miss_m<2, flight_time_s>3, mass_kg<0.06, catch_rate>0.5); repeatable.",
        ),
    ] = None,
    budget: Annotated[
        int, typer.Option("--budget", help="Most designs evaluated.", min=1, max=1_000_000)
    ] = 200,
    popsize: Annotated[
        int | None,
        typer.Option(
            "--popsize", help="Designs per generation per varied key (default ≤ 15).", min=1
        ),
    ] = None,
    seed: Annotated[
        int, typer.Option("--seed", help="Seed (same seed, same search).", min=0, max=SEED_MAX)
    ] = 0,
    throws: Annotated[
        int,
        typer.Option("--throws", help="Scattered throws per design for a catch rate.", min=1),
    ] = 16,
    catch_radius: CatchRadiusOpt = CATCH_RADIUS,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    workers: WorkersOpt = None,
    scheduler: Annotated[
        str | None,
        typer.Option(
            "--scheduler",
            "--dask",
            help="Run on an existing Dask scheduler (ADDRESS); --dask: the same.",
        ),
    ] = None,
    out_dir: Annotated[
        Path,
        typer.Option(
            "--out", help="Folder: results.csv, results.parquet, best.toml, points/ (resumable)."
        ),
    ] = Path("optimize"),
    resume: Annotated[
        bool, typer.Option("--resume", help="Re-use the designs already evaluated in --out.")
    ] = False,
    json_out: JsonOpt = False,
    no_progress: NoProgressOpt = False,
) -> None:
    """Search the --vary box for the design that best meets --objective (differential evolution).

    Exit status 1 when no design meets the constraints (the nearest is still written)."""
    from boomsim.studies.assess import check_catch_radius
    from boomsim.studies.optimize import check_inputs, optimize, parse_bounds

    check_catch_radius(catch_radius, f"--catch-radius {catch_radius:g}")
    if not vary:
        raise ValueError("--vary: give at least one KEY=LO:HI, e.g. throw.spin_hz=8:14")
    box: dict[str, tuple[float, float]] = {}
    for item in vary:
        key, bounds = parse_bounds(item)
        if key in box:
            raise ValueError(f"--vary {key}: given twice")
        box[key] = bounds
    config = build_config(config_path, model, sets, preset)
    options: dict[str, Any] = dict(
        budget=budget, popsize=popsize, seed=seed, n_throws=throws, catch_radius_m=catch_radius
    )
    if objective is None:  # the other inputs first: a missing objective hid a bad --vary range
        from boomsim.studies.optimize import OBJECTIVES  # (the new-user trial)

        check_inputs(config, box, "mass", constraint or (), out=None, **options)
        raise ValueError(f"--objective: give one of {', '.join(OBJECTIVES)} (required)")
    plan = check_inputs(
        config, box, objective, constraint or (), out=out_dir, resume=resume, **options
    )
    if not json_out:
        note(
            f"optimize: {objective} over {', '.join(box)} ({config.model.name} model), "
            f"at most {budget} designs; evaluated designs go to {out_dir}/points/"
        )
        if plan.start_missing:
            note(
                f"the design in the file is not flown first: {plan.start_missing}; the first "
                "designs are all drawn, so the answer may be worse than the file's own"
            )
    with _progress_bar("optimize", not no_progress, "designs") as progress:
        try:
            result = optimize(
                config,
                box,
                objective,
                constraint or (),
                **options,
                workers=workers,
                scheduler=scheduler,
                out=out_dir,
                resume=resume,
                progress=progress,
            )
        except KeyboardInterrupt:
            err.print()
            raise fail(
                f"optimize interrupted; the designs evaluated so far are kept in {out_dir}/points/"
                ": rerun the same command with --resume to go on",
                EXIT_INTERRUPTED,
            ) from None
    for text in result.warnings:
        warn(text)
    if json_out:
        print_json(result.to_dict())
    else:
        _print(result)
    wrote(result.files[k] for k in ("best_toml", "results_csv", "results_parquet"))
    if not result.feasible:
        raise typer.Exit(code=EXIT_FAILED)


def _num(value) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    return f"{value:.4g}" if isinstance(value, float) else str(value)


_SHOWN = (
    ("mass that flies [g]", "mass_kg", 1000.0),
    ("returned", "returned", None),
    ("caught (within the catch radius)", "caught", None),
    ("catch rate", "catch_rate", None),
    ("miss distance [m]", "miss_distance_m", None),
    ("flight time [s]", "flight_time_s", None),
    ("loop size (farthest) [m]", "max_range_m", None),
    ("end", "end_reason", None),
)


def _arm_label(key: str) -> str:
    """``boomerang.arms[1].x (arm 2)``: an arm also as the tables number it."""
    import re

    match = re.match(r"^boomerang\.arms\[(\d+)\]", key)
    return f"{key} (arm {int(match.group(1)) + 1})" if match else key


def _print(result) -> None:
    from rich.table import Table

    table = Table(title=f"boomsim optimize: best {result.objective}", header_style="bold")
    table.add_column("key")
    table.add_column("best", justify="right")
    table.add_column("searched", justify="right")
    for key, value in result.values.items():
        lo, hi = result.bounds[key]
        table.add_row(_arm_label(key), f"{value:.4g}", f"{lo:g} – {hi:g}")
    table.add_row(result.objective, _num(result.value), "objective")
    m = result.metrics
    for label, key, scale in _SHOWN:
        if key == "caught":
            label = f"caught (within {result.catch_radius_m:g} m)"
        value = m.get(key)
        if key == "catch_rate" and value is None:
            continue
        if scale is not None and value is not None:
            value = value * scale
        table.add_row(label, _num(value), "")
    out.print(table)
    out.print(result.message, soft_wrap=True)


def register(app: typer.Typer) -> None:
    """Add ``optimize`` to the ``boomsim`` app."""
    app.command("optimize")(user_errors(optimize_command))
