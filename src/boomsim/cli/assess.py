"""``boomsim assess``: will this boomerang come back inside a human thrower's envelope?"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from boomsim._config_text import SEED_MAX
from boomsim._format import counted
from boomsim.cli._common import (
    CATCH_RADIUS,
    EXIT_FAILED,
    CatchRadiusOpt,
    ConfigArg,
    ModelOpt,
    PresetOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_output_file,
    check_report,
    err,
    note,
    out,
    print_json,
    write_report,
    wrote,
)
from boomsim.cli.studies import NoProgressOpt, _progress_bar


def assess_command(
    config_path: ConfigArg = None,
    model: ModelOpt = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    n: Annotated[int, typer.Option("--n", help="Dispersed throws.", min=1, max=100_000)] = 200,
    seed: Annotated[
        int, typer.Option("--seed", help="Seed of the dispersion.", min=0, max=SEED_MAX)
    ] = 0,
    catch_radius: CatchRadiusOpt = CATCH_RADIUS,
    json_out: Annotated[bool, typer.Option("--json", help="Print the answer as JSON.")] = False,
    report: ReportOpt = None,
    out_path: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help="Write the design with the throw found as a config file (.toml, or .json): "
            "give it to optimize, fly or compare.",
        ),
    ] = None,
    no_progress: NoProgressOpt = False,
) -> None:
    """Find a throw inside the thrower's envelope, throw it N times with a thrower's scatter.

    Exit status 1 when no throw inside the envelope comes back (README, "Command line")."""
    from boomsim.studies.assess import assess, check_catch_radius

    check_catch_radius(catch_radius, f"--catch-radius {catch_radius:g}")
    check_report(report)
    if out_path is not None:
        if out_path.suffix.lower() not in (".toml", ".json"):
            raise ValueError(f"--out {out_path}: the config file's name ends in .toml or .json")
        check_output_file(out_path, "--out")
    config = build_config(config_path, model, sets, preset)
    if not json_out:
        err.print(
            f"assessing ({config.model.name} model): searching the envelope, then "
            f"{counted(n, 'throw')} …",
            highlight=False,
        )
    with _progress_bar("assess", not no_progress, "flights") as progress:
        result = assess(config, n=n, seed=seed, catch_radius_m=catch_radius, progress=progress)
    if json_out:
        print_json(result.to_dict())
    else:
        _print(result)
    written: list[Path] = []
    try:
        if report is not None:
            from boomsim.studies.reports import assess_report

            written.append(write_report(assess_report(result), report))
        if out_path is not None:
            written.append(_write_found(result, out_path))
    finally:  # a file already written is announced even when the next one fails
        if written:
            wrote(written)
    if not result.returned:  # README: exit 1 when the command ran but found no return
        _hint_known_return(config)
        raise typer.Exit(code=EXIT_FAILED)


def _hint_known_return(config) -> None:
    """A preset whose known return flies with other model options or section than these: say
    which (a thrower's trial: ``fly --known-throw`` came back, ``assess`` said it does not)."""
    from boomsim.presets import KNOWN_RETURN_MODEL

    preset = config.boomerang.preset
    if preset not in KNOWN_RETURN_MODEL or config.model.name != "bet":
        return
    differ = []
    for key, value in KNOWN_RETURN_MODEL[preset].items():
        table, name = key.split(".")
        if getattr(getattr(config, table), name) != value:  # a flat key of a table
            said = str(value).lower() if isinstance(value, bool) else value  # as --set takes it
            differ.append(f"--set {key}={said}")
    if differ:
        note(
            f"{preset}'s known return (fly --known-throw) flies with other options than these: "
            f"assess it with {' '.join(differ)}"
        )


def _write_found(result, path: Path) -> Path:
    """The design with the throw found, as a config file (its folder made if missing, as the
    report's is; written whole or not at all)."""
    from boomsim._io import atomic_file
    from boomsim.config import dump_toml

    if path.suffix.lower() == ".json":  # a JSON config has no comments: the tree alone
        import json

        text = json.dumps(result.config.to_dict(), indent=2) + "\n"
    else:
        verdict = "comes back" if result.returned else "does not come back: the nearest miss"
        name = "".join(c if c.isprintable() else "?" for c in path.name)  # one comment line
        rate = f"{100 * result.catch_rate:.1f} % of {result.dispersion.n}"
        text = (
            f"# boomsim assess: the design with the throw found inside the thrower's envelope\n"
            f"# (it {verdict}; catch rate {rate}).\n"
            f"# Fly it: boomsim fly {name}; search its bends: boomsim optimize {name} --vary ...\n"
        ) + dump_toml(result.config)
    path.parent.mkdir(parents=True, exist_ok=True)
    with atomic_file(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return path


#: The answer's keys the table shows after the catch rate, each labelled by ``key_label``.
_KEYS = ("miss_p50_m", "miss_p95_m", "max_range_m", "max_height_m", "flight_time_s")


def _print(result) -> None:
    from rich.table import Table

    from boomsim._format import key_label, layover_deg, number

    data = result.to_dict()
    table = Table(title=f"boomsim assess ({data['model']} model)", header_style="bold")
    table.add_column("the throw found (above), how it flies (below)")
    table.add_column("value", justify="right")
    for key, value in data["throw"].items():
        table.add_row(key_label(key), number(value, 3))
        if key == "throw.launch_angle_deg":
            table.add_row("layover, 90° − θ [°]", number(layover_deg(value), 3))
    table.add_section()
    radius = number(data["catch_radius_m"])
    # "comes back" is assess's verdict: within the catch radius (a flight that turns back
    # farther out is "turned back" in fly's table; the new user's trial read the two as one)
    table.add_row(f"comes back within {radius} m", number(data["returned"]))
    table.add_row("miss distance of the throw found [m]", number(data["miss_distance_m"], 3))
    rate = data["catch_rate"]
    caught = "—" if rate is None else f"{number(100 * rate, 3)} % of {data['n']}"
    table.add_row(f"caught within {radius} m, with a thrower's scatter", caught)
    back = data["turned_back_rate"]
    turned = "—" if back is None else f"{number(100 * back, 3)} % of {data['n']}"
    table.add_row("turned back at all, with a thrower's scatter", turned)
    for key in _KEYS:
        table.add_row(key_label(key), number(data[key], 3))  # None: no value
    if data["n_failed"]:
        table.add_row(key_label("n_failed"), str(data["n_failed"]))
    out.print(table)
    out.print(result.message, soft_wrap=True)
