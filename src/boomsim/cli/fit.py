"""``boomsim fit``: fit the model to a measured track. Parsing and I/O only.

The fit table goes to stdout (or ``--json``), notes and warnings to stderr. The fitted config
(TOML, ready for ``boomsim fly``), the result (JSON), the residuals (CSV) and the plots go into
``--out``. Registered by ``boomsim.cli`` through :func:`register`, inside the shared
:func:`~boomsim.cli._common.user_errors`. A bad input is one ``error:`` line and nothing else:
the progress is a transient spinner (nothing on a non-terminal), and the warnings raised while
fitting (numpy's, the fit's) are held back and shown, once each, only with a result.
"""

from __future__ import annotations

import contextlib
import json
import warnings
from pathlib import Path
from typing import Annotated, Any, cast

import typer
from rich.text import Text

from boomsim.cli._common import (
    FIT_FREE,
    ConfigArg,
    ModelOpt,
    PresetOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_report,
    err,
    note,
    out,
    print_json,
    shown_list,
    user_errors,
    warn,
    write_report,
    wrote,
)
from boomsim.cli.studies import NoProgressOpt


def parse_frame(text: str | None) -> str | dict[str, float] | None:
    """``--frame``: ``throw`` or ``key=value[,key=value]`` with frame keys (``heading_deg=0``)."""
    if text is None or text.strip() == "":
        return None
    if text.strip() == "throw":
        return "throw"
    values: dict[str, float] = {}
    for item in text.split(","):
        if "=" not in item:
            raise ValueError(
                f"--frame {text!r}: expected 'throw' or key=value items, e.g. heading_deg=0,x0_m=0"
            )
        key, value = (part.strip() for part in item.split("=", 1))
        try:
            values[key] = float(value)
        except ValueError:
            raise ValueError(f"--frame {key} = {value!r}: not a number") from None
    return values


def _table(result):
    from rich.table import Table

    from boomsim._format import layover_deg, number

    table = Table(title=f"boomsim fit ({result.config.model.name} model)", header_style="bold")
    table.add_column("key")
    table.add_column("start", justify="right")
    table.add_column("fitted", justify="right")
    table.add_column("± 1σ", justify="right")
    for key, value in result.fitted.items():
        start = result.start.get(key)
        se = result.stderr[key]
        sigma = "not determined" if se == float("inf") else number(se, 2)
        table.add_row(key, "" if start is None else number(start, 5), number(value, 5), sigma)
        if key == "throw.launch_angle_deg":  # the thrower's words; the same σ
            before = "" if start is None else number(layover_deg(start), 5)
            table.add_row("  layover, 90° − θ [°]", before, number(layover_deg(value), 5), sigma)
    return table


def _write(result, out_dir: Path, plots: bool) -> list[Path]:
    """The fit's files, all or none (staged, then moved in: a full disk had left fit.json cut
    short beside a whole fitted.toml, a hostile-input trial)."""
    from boomsim._io import StagedOutputs

    with StagedOutputs(out_dir) as staged:
        folder = staged.folder
        (folder / "fitted.toml").write_text(result.to_toml(), encoding="utf-8")
        text = json.dumps(result.to_dict(), indent=2, allow_nan=False) + "\n"
        (folder / "fit.json").write_text(text, encoding="utf-8")
        result.to_pandas().to_csv(folder / "fit_residuals.csv", index=False)
        if plots:
            result.plot(folder)
    first = ("fitted.toml", "fit.json", "fit_residuals.csv")  # the results, then the plots
    return sorted(staged.written, key=lambda p: (*first, p.name).index(p.name))


def fit_command(
    track_path: Annotated[
        Path, typer.Argument(help="The measured track: CSV or Parquet with t_s, x_m, y_m[, z_m].")
    ],
    config_path: ConfigArg = None,
    free: Annotated[
        str,
        typer.Option(
            "--free",
            help="Comma-separated keys to fit, e.g. throw.speed_mps,section.k0 (default: "
            f"{shown_list(FIT_FREE)}).",
            show_default=False,
        ),
    ] = FIT_FREE,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    frame: Annotated[
        str | None,
        typer.Option(
            "--frame",
            help="Fix frame values (heading_deg=0,x0_m=0,y0_m=0,t0_s=0) or 'throw' for all; "
            "the rest are estimated.",
        ),
    ] = None,
    sigma: Annotated[
        float | None,
        typer.Option(
            "--sigma", help="Uncertainty of every coordinate [m] (replaces sigma columns)."
        ),
    ] = None,
    loss: Annotated[
        str, typer.Option("--loss", help="linear | soft_l1 | huber | cauchy | arctan (outliers).")
    ] = "linear",
    start: Annotated[
        str, typer.Option("--start", help="auto | config | grid: where the search starts.")
    ] = "auto",
    out_dir: Annotated[
        Path, typer.Option("--out", help="Folder for fitted.toml, fit.json, residuals and plots.")
    ] = Path("out"),
    json_out: Annotated[
        bool, typer.Option("--json", help="Print only the result as JSON.")
    ] = False,
    no_plots: Annotated[bool, typer.Option("--no-plots", help="Do not draw the plots.")] = False,
    report: ReportOpt = None,
    no_progress: NoProgressOpt = False,
) -> None:
    """Fit launch conditions and section numbers to a measured track, with error bars."""
    from boomsim.studies.fit import fit
    from boomsim.studies.track import load_track

    check_report(report)
    with warnings.catch_warnings(record=True) as caught:  # shown only with a result
        warnings.simplefilter("always")
        config = build_config(config_path, model, sets, preset)
        track = load_track(track_path)
        # a Text, not a str: rich's status spinner parses markup in a str, and the keys and the
        # file name are the user's
        status = Text(f"fitting {free} to {track_path.name} ({config.model.name} model) …")
        # --no-progress as the other studies take it (a new user's trial: fit had none)
        with contextlib.nullcontext() if no_progress else err.status(status):
            result = fit(
                track,
                config,
                free,
                frame=parse_frame(frame),
                sigma_m=sigma,
                loss=cast(Any, loss),  # checked by fit: one clear line for a bad name
                start=start,
            )
        written = _write(result, out_dir, plots=not no_plots)
        if report is not None:
            from boomsim.studies.reports import fit_report

            written.append(write_report(fit_report(result), report))
    if json_out:
        print_json(result.to_dict())
    else:
        out.print(_table(result))
        out.print(result.message, soft_wrap=True)  # a result: stdout (README)
        shown = list(result.warnings)
        shown += [str(w.message) for w in caught if str(w.message) not in shown]
        for message in dict.fromkeys(shown):
            warn(message)
        wrote(written)
        if result.success:  # a "no fit" is no throw to fly (a thrower's trial)
            note(f"fly it: boomsim fly {out_dir / 'fitted.toml'}")
    if not result.success:  # no fit: not converged, or residuals far above the noise
        raise typer.Exit(code=1)


def register(app: typer.Typer) -> None:
    """Add ``boomsim fit`` to the ``boomsim`` app."""
    app.command("fit")(user_errors(fit_command))
