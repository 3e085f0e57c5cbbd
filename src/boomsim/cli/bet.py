"""CLI commands of the 6-DOF blade-element model: presets, check-averaging, compare."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from boomsim._io import atomic_file
from boomsim.cli._common import (
    EXIT_FAILED,
    ConfigArg,
    KnownThrowOpt,
    PresetOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_report,
    fail,
    note,
    out,
    print_json,
    summary_table,
    user_errors,
    write_report,
    wrote,
)


def presets_command(
    json_out: Annotated[bool, typer.Option("--json", help="Print the presets as JSON.")] = False,
    show: Annotated[
        str | None,
        typer.Option("--show", help="Print the TOML file of preset NAME (copy it, edit it)."),
    ] = None,
    known_throw: Annotated[
        bool,
        typer.Option(
            "--known-throw",
            help="With --show: add the preset's known 6-DOF return (its [throw] and [model], and "
            "[section] where it has one), so that the file flies it.",
        ),
    ] = False,
) -> None:
    """List the reference boomerangs (use one with --preset NAME)."""
    import sys

    from boomsim.presets import (
        IDEALISED,
        KNOWN_RETURN_MODEL,
        RETURNING_THROWS,
        preset_boomerang,
        preset_text,
        presets,
    )

    if known_throw and show is None:
        raise ValueError("--known-throw: give --show NAME (the preset whose file to print)")
    if show is not None:
        extra = _known_return_tables(show) if known_throw else ""  # refused before any output
        sys.stdout.write(preset_text(show) + extra)
        if not known_throw and show in RETURNING_THROWS:  # the planform without its return
            sys.stdout.write(
                f"\n# Its known 6-DOF return is not part of the planform: "
                f"boomsim fly --preset {show} --known-throw (boomsim presets lists it).\n"
            )
        return

    rows = {
        name: {
            "description": d,
            **preset_boomerang(name),
            "returning_throw": RETURNING_THROWS.get(name),
            "returning_throw_model": KNOWN_RETURN_MODEL.get(name),
            "idealised": name in IDEALISED,
        }
        for name, d in presets().items()
    }
    if json_out:
        print_json(rows)
        return
    _print_presets(rows)


def _known_return_tables(name: str) -> str:
    """The TOML tables of a preset's known return (all but ``[boomerang]``), headed by a comment:
    appended to the preset's file, it flies that return (``boomsim fly FILE``)."""
    from boomsim._toml import toml_text
    from boomsim.presets import returning_throw

    tables: dict[str, dict] = {}
    for key, value in returning_throw(name).items():  # a typo or no known throw: named
        table, field = key.split(".", 1)
        if table != "boomerang":  # the preset's own planform is the file above
            tables.setdefault(table, {})[field] = value
    return (
        f"\n# The known 6-DOF return of {name} (boomsim presets lists it): boomsim fly FILE flies"
        " it.\n" + toml_text(tables)
    )


def _print_presets(rows: dict) -> None:
    """The presets as a short table that fits 80 columns, then one plain line per description and
    known throw: readable on a terminal and piped alike (no cell is wrapped or cut short)."""
    from rich import box
    from rich.table import Table

    from boomsim._format import number, throw_words

    table = Table(title="boomsim presets", header_style="bold", box=box.SIMPLE_HEAD, pad_edge=False)
    table.add_column("name", no_wrap=True)
    for column in ("blades", "radius [mm]", "chord [mm]", "mass [g]", "6-DOF return"):
        table.add_column(column, justify="right", overflow="fold")
    for name, row in rows.items():
        table.add_row(
            name,
            str(row["blades"]),
            number(row["radius_m"] * 1000, 3),
            number(row["chord_m"] * 1000, 3),
            number(row["mass_kg"] * 1000, 3),
            "known" if row["returning_throw"] else "—",
        )
    out.print(table)
    from boomsim.presets import IDEALISED_NOTE

    for name, row in rows.items():
        idealised = f" ({IDEALISED_NOTE})" if row.get("idealised") else ""
        out.print(f"{name}: {row['description']}{idealised}", soft_wrap=True)
        if row["returning_throw"]:
            model = row.get("returning_throw_model") or {}
            settings = [
                f'{key} = "{value}"' if isinstance(value, str) else f"{key} = {str(value).lower()}"
                for key, value in model.items()
            ]
            with_model = ""
            if settings:  # "a", "a and b", "a, b and c"
                head = ", ".join(settings[:-1])
                with_model = f", with {head + ' and ' if head else ''}{settings[-1]}"
            out.print(
                f"  known 6-DOF return: {throw_words(row['returning_throw'])}{with_model}"
                f" (boomsim fly --preset {name} --known-throw)",
                soft_wrap=True,
            )


#: Largest relative error of the revolution average against the closed forms that passes.
AVERAGING_BOUND = 5e-3


def check_averaging_command(
    config_path: ConfigArg = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    speed_mps: Annotated[
        float, typer.Option("--speed", help="Flight speed [m/s], in (0, 60].")
    ] = 20.0,
    disk_aoa_deg: Annotated[
        float,
        typer.Option("--aoa-deg", help="Disc incidence (angle of attack) [deg], in [-90, 90]."),
    ] = 3.0,
    json_out: Annotated[bool, typer.Option("--json", help="Print the table as JSON.")] = False,
) -> None:
    """Revolution average of the blade-element loads vs the paper's closed forms, χ = 0.3…3."""
    from rich.table import Table

    from boomsim.models.bet.model import compare_averaging, planform_of

    if not 0.0 < speed_mps <= 60.0:  # NaN too
        raise ValueError(f"--speed {speed_mps:g}: allowed range (0, 60] m/s")
    if not -90.0 <= disk_aoa_deg <= 90.0:  # NaN too; past ±90° the disc flies upside down
        raise ValueError(f"--aoa-deg {disk_aoa_deg:g}: allowed range [-90, 90] degrees")
    config = build_config(config_path, None, sets, preset)
    radius = max(arm.length_m for arm in planform_of(config).arms)
    rows = []
    for chi in (0.3, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0):
        spin_hz = chi * speed_mps / radius / (2 * 3.141592653589793)
        cmp = compare_averaging(config, speed_mps, spin_hz, disk_aoa_deg)
        errors = cmp.relative_errors()
        row = {"chi": chi}
        for name in ("lift_n", "roll_nm", "pitch_nm"):
            row[f"{name}_average"] = getattr(cmp.instantaneous, name)
            row[f"{name}_closed_form"] = getattr(cmp.closed_form, name)
            row[f"{name}_rel_error"] = errors[name]
        rows.append(row)
    if json_out:
        print_json({"rows": rows})
        return
    table = Table(title="revolution average vs closed forms (error relative to load scale)")
    for column in ("χ", "lift [N]", "err", "roll [N·m]", "err", "pitch [N·m]", "err"):
        table.add_column(column, justify="right")
    for row in rows:
        cells = [f"{row['chi']:.2f}"]
        for name in ("lift_n", "roll_nm", "pitch_nm"):
            cells += [f"{row[f'{name}_average']:.5g}", f"{row[f'{name}_rel_error']:.1e}"]
        table.add_row(*cells)
    out.print(table)
    worst = max(max(r[f"{n}_rel_error"] for n in ("lift_n", "roll_nm", "pitch_nm")) for r in rows)
    note(f"worst relative error {worst:.2e} (bound {AVERAGING_BOUND:g})")
    if worst > AVERAGING_BOUND:
        raise fail(
            f"check-averaging: worst relative error {worst:.2e} is over {AVERAGING_BOUND:g}",
            EXIT_FAILED,
        )


def compare_command(
    config_path: ConfigArg = None,
    sets: SetOpt = None,
    preset: PresetOpt = None,
    known_throw: KnownThrowOpt = False,
    out_dir: Annotated[Path, typer.Option("--out", help="Folder for the comparison plot.")] = (
        Path("out")
    ),
    json_out: Annotated[bool, typer.Option("--json", help="Print both summaries as JSON.")] = False,
    report: ReportOpt = None,
) -> None:
    """Fly the same throw with both models; plot them side by side and tabulate the differences."""
    import warnings

    import matplotlib.pyplot as plt

    from boomsim.config import override
    from boomsim.plotting.flight import plot_ground_track, plot_theta
    from boomsim.simulate import simulate

    check_report(report)
    config = build_config(config_path, None, sets, preset, known_throw)
    flights = {}
    for name in ("paper", "bet"):
        if not json_out:
            note(f"flying ({name} model) …")
        with warnings.catch_warnings(record=True):
            warnings.simplefilter("always")
            flights[name] = simulate(override(config, {"model.name": name}))
    summaries = {name: f.summary() for name, f in flights.items()}
    out_dir.mkdir(parents=True, exist_ok=True)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 5))
    labels = ["paper (level flight)", "6-DOF blade element"]
    plot_ground_track(list(flights.values()), labels=labels, ax=ax1)
    plot_theta(list(flights.values()), labels=labels, ax=ax2)
    fig.tight_layout()
    png = out_dir / "compare.png"
    try:
        with atomic_file(png) as tmp:
            fig.savefig(tmp, dpi=110)
    finally:
        plt.close(fig)
    written = [png]
    if report is not None:
        from boomsim.plotting.report import flight_report

        page = flight_report(flights, title="boomsim compare: paper model vs 6-DOF model")
        written.append(write_report(page, report))
    if json_out:
        print_json(summaries)
        wrote(written)
        return
    title = "paper model vs 6-DOF blade-element model"
    columns = ("paper", "bet")
    out.print(summary_table(summaries["paper"], title, summaries["bet"], columns=columns))
    wrote(written)


def register(app: typer.Typer) -> None:
    """Add the commands to the ``boomsim`` app."""
    app.command("presets")(user_errors(presets_command))
    app.command("check-averaging")(user_errors(check_averaging_command))
    # ``compare`` is registered by boomsim.cli.compare: designs, or this model comparison
