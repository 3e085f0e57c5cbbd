"""``boomsim sweep``, ``boomsim montecarlo`` and ``boomsim tune``: parsing and I/O only.

Results go to stdout (tables or ``--json``), progress and notes to stderr. Registered by
``boomsim.cli`` through :func:`register`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any

import typer

from boomsim._config_text import SEED_MAX, split_list
from boomsim._format import counted
from boomsim._json import json_ready
from boomsim.cli._common import (
    EXIT_FAILED,
    EXIT_INTERRUPTED,
    TUNE_FREE,
    ConfigArg,
    KnownThrowOpt,
    ModelOpt,
    PresetOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_report,
    ending,
    err,
    fail,
    note,
    note_beyond_thrower,
    out,
    print_json,
    return_height,
    shown_list,
    summary_table,
    user_errors,
    warn,
    write_report,
    wrote,
)

WorkersOpt = Annotated[
    int | None,
    typer.Option(
        "--workers", help="Run on a local Dask cluster of N single-threaded processes.", min=1
    ),
]
SchedulerOpt = Annotated[
    str | None, typer.Option("--scheduler", help="Run on an existing Dask scheduler (ADDRESS).")
]
ChunkOpt = Annotated[
    int | None,
    typer.Option("--chunk-size", help="Cases per task (default: ≥ 100 ms of work).", min=1),
]
JsonOpt = Annotated[bool, typer.Option("--json", help="Print only the results as JSON.")]
NoProgressOpt = Annotated[bool, typer.Option("--no-progress", help="No progress bar on stderr.")]
MaxCasesOpt = Annotated[
    int | None,
    typer.Option("--max-cases", help="Refuse a study of more cases (default 1,000,000).", min=1),
]


class _Counter:
    """The progress callback's view of a running study: cases done of the total."""

    def __init__(self, inner: Callable[[int, int], None] | None) -> None:
        self.inner = inner
        self.done = self.total = 0

    def __call__(self, done: int, total: int) -> None:
        self.done, self.total = done, total
        if self.inner is not None:
            self.inner(done, total)


@contextmanager
def _study_run(kind: str, count: int, out_path: Path, show_progress: bool):
    """Say the study's size, show its progress; on Ctrl-C say how to resume (exit 130)."""
    from boomsim._format import counted

    note(
        f"{kind}: {counted(count, 'case')}; finished chunks go to {out_path}.parts/ (rerun resumes)"
    )
    with _progress_bar(kind, show_progress) as progress:
        counter = _Counter(progress)
        try:
            yield counter
        except KeyboardInterrupt:
            err.print()
            raise fail(
                f"{kind} interrupted after {counter.done:,} of {count:,} cases; the finished "
                f"chunks are kept in {out_path}.parts/: rerun the same command to resume",
                EXIT_INTERRUPTED,
            ) from None


def _failed_words(result) -> str:
    """ "N failed", with how many of them the solver gave up on (the warning's count)."""
    if result.n_gave_up:
        return f"{result.n_failed} failed ({result.n_gave_up} where the solver gave up)"
    return f"{result.n_failed} failed"


def _report_failures(kind: str, result) -> None:
    """Warn how many cases failed (an error, or the solver gave up: max_steps, solver_failure)
    and why most did; exit 1 when every case failed."""
    from boomsim._format import counted
    from boomsim.studies._study import gave_up as gave_up_rows

    table = result.table
    gave_up = result.n_gave_up
    failed = result.n_failed
    if failed == 0:
        return
    total = len(table)
    why = []
    if result.n_errors:
        text, count = result.commonest_error()
        why.append(f"commonest error ({counted(count, 'case')}): {text}")
    if gave_up:
        reasons = table.loc[gave_up_rows(table)]
        top = reasons["end_reason"].value_counts().index[0]
        why.append(
            f"the solver gave up on {gave_up:,} ({top}: raise solver.max_steps, or check the throw)"
        )
    if failed == total:
        raise fail(f"{kind}: every case failed ({total:,}); {'; '.join(why)}", EXIT_FAILED)
    warn(f"{kind}: {failed:,} of {total:,} cases failed; {'; '.join(why)}")


@contextmanager
def _progress_bar(label: str, enabled: bool = True, unit: str = "cases"):
    """A rich progress bar on stderr (``unit`` done, rate, ETA); yields the callback."""
    if not enabled:
        yield None
        return
    from rich.progress import (
        BarColumn,
        MofNCompleteColumn,
        Progress,
        ProgressColumn,
        TextColumn,
        TimeElapsedColumn,
        TimeRemainingColumn,
    )
    from rich.text import Text

    class RateColumn(ProgressColumn):
        def render(self, task):
            speed = task.finished_speed or task.speed
            return Text("" if speed is None else f"{speed:,.0f} {unit}/s")

    bar = Progress(
        TextColumn(label, markup=False),
        BarColumn(),
        MofNCompleteColumn(),
        RateColumn(),
        TimeElapsedColumn(),
        TextColumn("eta"),
        TimeRemainingColumn(),
        console=err,
        transient=False,
    )
    task = bar.add_task(label, total=None)
    state: dict[str, int | None] = {"start": None}

    def update(done: int, total: int) -> None:
        if state["start"] is None:  # resumed cases do not count toward the rate
            state["start"] = done
            bar.reset(task, total=total, completed=done)
            return
        bar.update(task, completed=done, total=total)

    with bar:
        try:
            yield update
        except BaseException:
            if not bar.tasks[0].completed:  # refused before any work: no "0/?" bar left behind
                bar.update(task, visible=False)
            raise
        # the work ended without an error: a search that stopped before its budget (optimize's)
        # is complete at what it did, not left at 180/200
        done = bar.tasks[0].completed
        if bar.tasks[0].total is not None and done < bar.tasks[0].total:
            bar.update(task, total=done)


def _check_out(path: Path) -> Path:
    if path.suffix not in (".parquet", ".csv"):
        raise ValueError(f"--out {path}: the study table must end in .parquet or .csv")
    return path


def sweep(
    config_path: ConfigArg = None,
    vary: Annotated[
        list[str] | None,
        typer.Option(
            "--vary",
            help="key=start:stop:n (n values, ends included) or key=a,b,c, in the key's unit "
            "(repeatable); an arm's key too: boomerang.arms[1].coning_deg=0:4:3 (arm 2), "
            "boomerang.arms[*].root_pitch_deg=3:7:3 (every arm).",
        ),
    ] = None,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    known_throw: KnownThrowOpt = False,
    workers: WorkersOpt = None,
    scheduler: SchedulerOpt = None,
    chunk_size: ChunkOpt = None,
    max_cases: MaxCasesOpt = None,
    out_path: Annotated[
        Path, typer.Option("--out", help="Table of results: .parquet or .csv (resumable).")
    ] = Path("sweep.parquet"),
    plot: Annotated[
        str | None,
        typer.Option("--plot", help="Metric to plot (e.g. miss_distance_m): png next to --out."),
    ] = None,
    json_out: JsonOpt = False,
    no_progress: NoProgressOpt = False,
    report: ReportOpt = None,
) -> None:
    """Fly the full grid of the --vary values: one row per case in --out."""
    from boomsim._format import counted
    from boomsim.studies import grid as make_grid
    from boomsim.studies import parse_vary
    from boomsim.studies import sweep as run_sweep
    from boomsim.studies._study import check_case_count
    from boomsim.studies.sweep import check_values

    if not vary:
        raise ValueError("--vary: give at least one key=start:stop:n or key=a,b,c")
    config = build_config(config_path, model, sets, preset, known_throw)
    grid = _keyed(vary, parse_vary, "--vary")
    _check_out(out_path)
    check_report(report)
    if plot is not None:
        _check_metric(plot)
    count = check_case_count("sweep", len(make_grid(grid)), max_cases)
    check_values(config, grid)  # before the study says its size: nothing starts
    with _study_run("sweep", count, out_path, not no_progress) as progress:
        result = run_sweep(
            config,
            grid,
            workers=workers,
            scheduler=scheduler,
            chunk_size=chunk_size,
            out=out_path,
            progress=progress,
            max_cases=max_cases,
        )
    png = None
    if plot is not None:
        from boomsim.studies.plots import save_axes

        png = save_axes(result.plot(plot), out_path.with_name(f"{out_path.stem}_{plot}.png"))
    page = _report(report, "sweep_report", result, metric=plot or "miss_distance_m")
    table = result.table
    info: dict[str, Any] = {
        "out": str(result.out),
        "cases": len(table),
        "computed": result.computed,
        "resumed": result.resumed,
        "errors": result.n_errors,
        "gave_up": result.n_gave_up,
        "failed": result.n_failed,
        "returned": int(table["returned"].fillna(False).astype(bool).sum()),
        "plot": None if png is None else str(png),
    }
    if json_out:
        print_json(info)
    else:  # the result, on stdout: the table itself is the file
        out.print(
            f"{counted(info['cases'], 'case')} ({info['computed']} computed, "
            f"{info['resumed']} resumed): "
            f"{info['returned']} returned, {_failed_words(result)}",
            markup=False,
            highlight=False,
        )
    wrote([p for p in (result.out, png, page) if p is not None])  # stderr, as every command
    _report_failures("sweep", result)


def _report(path: Path | None, builder: str, result, **options) -> Path | None:
    """Write the study's ``--report`` page with ``boomsim.studies.reports.<builder>``."""
    if path is None:
        return None
    from boomsim.studies import reports as pages

    return write_report(getattr(pages, builder)(result, **options), path)


def _keyed(items: list[str], parse: Callable[[str], tuple[str, Any]], option: str) -> dict:
    """``{key: value}`` of repeated ``option`` items parsed by ``parse``; a key given twice is an
    error."""
    parsed: dict[str, Any] = {}
    for item in items:
        key, value = parse(item)
        if key in parsed:
            raise ValueError(f"{option} {key}: given twice")
        parsed[key] = value
    return parsed


def _check_metric(metric: str) -> None:
    from boomsim.studies import result_columns

    allowed = [
        c
        for c in result_columns([])
        if c not in ("case", "end_reason", "model", "error", "warnings")
    ]
    if metric not in allowed:
        raise ValueError(f"--plot {metric!r}: not a summary key (allowed: {', '.join(allowed)})")


def montecarlo(
    config_path: ConfigArg = None,
    disperse: Annotated[
        list[str] | None,
        typer.Option(
            "--disperse",
            help="key=normal(mean,sd), uniform(low,high) or triangular(low,mode,high); repeatable.",
        ),
    ] = None,
    n: Annotated[int, typer.Option("--n", help="Number of throws.")] = 1000,
    seed: Annotated[
        int,
        typer.Option("--seed", help=f"Random seed, 0 to {SEED_MAX} (same seed, same table)."),
    ] = 0,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    known_throw: KnownThrowOpt = False,
    workers: WorkersOpt = None,
    scheduler: SchedulerOpt = None,
    chunk_size: ChunkOpt = None,
    max_cases: MaxCasesOpt = None,
    out_path: Annotated[
        Path, typer.Option("--out", help="Table of throws: .parquet or .csv (resumable).")
    ] = Path("mc.parquet"),
    json_out: JsonOpt = False,
    no_progress: NoProgressOpt = False,
    report: ReportOpt = None,
) -> None:
    """Throw --n times with dispersed inputs: percentiles, catch-point scatter and ellipse (png)."""
    from boomsim.studies import montecarlo as run_mc
    from boomsim.studies import parse_disperse
    from boomsim.studies.plots import save_axes

    if not disperse:
        raise ValueError("--disperse: give at least one key=normal(mean,sd) or similar")
    from boomsim.studies._study import check_case_count

    if n < 1:
        raise ValueError(f"--n {n}: at least 1 throw (allowed range [1, --max-cases])")
    if not 0 <= seed <= SEED_MAX:  # the value and the range named, as typer's check does not
        raise ValueError(f"--seed {seed}: allowed range [0, {SEED_MAX}]")
    config = build_config(config_path, model, sets, preset, known_throw)
    dists = _keyed(disperse, parse_disperse, "--disperse")
    from boomsim.studies.montecarlo import check_dispersions

    for message in check_dispersions(config, dists):
        warn(message)
    _check_out(out_path)
    check_report(report)
    check_case_count("montecarlo", n, max_cases)
    with _study_run("montecarlo", n, out_path, not no_progress) as progress:
        result = run_mc(
            config,
            dists,
            n,
            seed,
            workers=workers,
            scheduler=scheduler,
            chunk_size=chunk_size,
            out=out_path,
            progress=progress,
            max_cases=max_cases,
        )
    png = save_axes(result.plot(), out_path.with_name(f"{out_path.stem}_catch.png"))
    page = _report(report, "montecarlo_report", result)
    data = result.to_dict()
    data["plot"] = str(png)
    if json_out:
        print_json(data)
        wrote([p for p in (result.out, png, page) if p is not None])  # stderr, as sweep's
        _report_failures("montecarlo", result)  # the exit status, as without --json (1: all)
        return
    from rich.console import Console

    Console(width=max(out.width, 112)).print(_percentile_table(result))  # 9 columns: keep wide
    ellipse = result.ellipse
    if ellipse is not None:
        out.print(
            f"catch ellipse ({ellipse.coverage:.0%}, {counted(ellipse.n_points, 'throw')}): centre "
            f"({ellipse.center_m[0]:.2f}, {ellipse.center_m[1]:.2f}) m, semi-axes "
            f"{ellipse.semi_axes_m[0]:.2f} × {ellipse.semi_axes_m[1]:.2f} m at "
            f"{ellipse.angle_deg:.0f}°",
            soft_wrap=True,  # one line, however narrow the terminal (no lone "at 76°")
        )
    out.print(  # the result, on stdout as sweep's (README: results to stdout)
        f"{counted(result.n, 'throw')} ({result.computed} computed, {result.resumed} resumed): "
        f"{result.n_returned} returned, {_failed_words(result)}",
        soft_wrap=True,
    )
    wrote([p for p in (result.out, png, page) if p is not None])
    _report_failures("montecarlo", result)


def _percentile_table(result):
    from rich import box
    from rich.table import Table

    from boomsim._format import number

    pct = result.percentiles
    table = Table(
        title=f"boomsim montecarlo: {counted(result.n, 'throw')}, seed {result.seed}",
        box=box.SIMPLE_HEAD,
        pad_edge=False,
    )
    table.add_column("key", no_wrap=True)
    for column in pct.columns:
        table.add_column(column, justify="right", no_wrap=True)
    for key, row in pct.iterrows():
        cells = [f"{int(row['n'])}"]
        cells += [number(v) for v in row.drop("n")]  # NaN: —
        table.add_row(str(key), *cells)
    return table


def _parse_bounds(items: list[str] | None) -> dict[str, tuple[float, float]]:
    bounds = {}
    for item in items or []:
        key, _, spec = item.partition("=")
        parts = spec.split(":")
        try:
            if len(parts) != 2:
                raise ValueError
            bounds[key.strip()] = (float(parts[0]), float(parts[1]))
        except ValueError:
            raise ValueError(f"--bounds {item!r}: expected key=low:high") from None
    return bounds


def tune(
    config_path: ConfigArg = None,
    free: Annotated[
        str,
        typer.Option(
            "--free",
            help=f"Comma-separated keys to tune (default: {shown_list(TUNE_FREE)}).",
            show_default=False,
        ),
    ] = TUNE_FREE,
    bounds: Annotated[
        list[str] | None,
        typer.Option("--bounds", help="key=low:high (default: the paper's Table 1 ranges)."),
    ] = None,
    target: Annotated[
        float, typer.Option("--target", help="Success: miss distance below this [m], > 0.")
    ] = 0.5,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    known_throw: KnownThrowOpt = False,
    json_out: JsonOpt = False,
    no_progress: NoProgressOpt = False,
) -> None:
    """Find launch conditions that bring the boomerang back to the thrower (scipy.optimize)."""
    from boomsim.studies import tune as run_tune

    keys = split_list(free)
    if not keys:
        raise ValueError("--free: give at least one key")
    if not (math.isfinite(target) and target > 0):
        raise ValueError(f"--target {target}: a miss distance in metres, allowed range (0, inf)")
    config = build_config(config_path, model, sets, preset, known_throw)
    from boomsim.studies.tune import tune_bounds

    box = tune_bounds(config, keys, _parse_bounds(bounds))  # bad keys and bounds: before any note
    if not json_out:
        note(f"tuning {', '.join(keys)} ({config.model.name} model) …")
    with _progress_bar("tune", not no_progress, "flights") as progress:
        result = run_tune(config, keys, bounds=box, target_m=target, progress=progress)
    if json_out:
        print_json({k: json_ready(v) for k, v in result.summary().items()})
    else:
        out.print(_tuned_table(result))
        summary = result.flight.summary()
        title = f"boomsim tune: {ending(summary, return_height(result.flight))}"
        out.print(summary_table(summary, title))
        out.print(result.message, soft_wrap=True)  # a result: stdout (README)
    note_beyond_thrower(result.flight.config)  # a tuned 21 rev/s had gone unsaid (a trial)
    if not result.success:
        raise typer.Exit(code=EXIT_FAILED)


def _tuned_table(result):
    """The tuned keys, labelled with their units, and the layover beside a launch angle."""
    from rich.table import Table

    from boomsim._format import key_label, layover_deg, number

    table = Table(title="tuned values", header_style="bold")
    for column, justify in (("", "left"), ("start", "right"), ("tuned", "right")):
        table.add_column(column, justify=justify)
    table.add_column("bounds", justify="right")
    table.add_column("key (--free, --bounds)")
    for key, value in result.values.items():
        lo, hi = result.bounds[key]
        start = result.start[key]
        table.add_row(
            key_label(key), number(start), number(value), f"{number(lo)} – {number(hi)}", key
        )
        if key == "throw.launch_angle_deg":
            span = f"{number(layover_deg(hi))} – {number(layover_deg(lo))}"
            row = ("layover, 90° − θ [°]", number(layover_deg(start)), number(layover_deg(value)))
            table.add_row(*row, span, "")
    return table


def register(app: typer.Typer) -> None:
    """Add the study commands to the ``boomsim`` app."""
    app.command("sweep")(user_errors(sweep))
    app.command("montecarlo")(user_errors(montecarlo))
    app.command("tune")(user_errors(tune))
