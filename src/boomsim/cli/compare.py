"""``boomsim compare``: two or more designs side by side, or one throw with both models.

With two or more designs (config files and ``--preset`` names together) it compares the designs
(:func:`boomsim.studies.designs.compare_designs`); with one or none it is the model comparison
of :func:`boomsim.cli.bet.compare_command`, unchanged.
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Any

import typer

from boomsim.cli._common import (
    KnownThrowOpt,
    ReportOpt,
    SetOpt,
    build_config,
    check_report,
    note,
    out,
    print_json,
    user_errors,
    warn,
    write_report,
    wrote,
)

__all__ = ["register"]


def compare(
    configs: Annotated[
        list[Path] | None,
        typer.Argument(
            help="TOML config files. Two or more (with --preset names): compare the designs. "
            "One or none: fly that throw with both models.",
            show_default=False,
        ),
    ] = None,
    presets: Annotated[
        list[str] | None,
        typer.Option(
            "--preset", help="Boomerang preset (see boomsim presets); repeatable: each a design."
        ),
    ] = None,
    sets: SetOpt = None,
    known_throw: KnownThrowOpt = False,
    model: Annotated[
        str | None,
        typer.Option(
            "--model",
            help="Designs only: fly all with this model (default bet when any has arms or a "
            "preset).",
        ),
    ] = None,
    out_dir: Annotated[
        Path | None,
        typer.Option(
            "--out",
            help="Folder: compare.png (and, for designs, compare.csv). Models: default out/; "
            "designs: nothing written without it.",
        ),
    ] = None,
    json_out: Annotated[bool, typer.Option("--json", help="Print the results as JSON.")] = False,
    report: ReportOpt = None,
) -> None:
    """Compare designs side by side (2+ configs/presets), or one throw in both models.

    Designs: each flown with its own throw and one model; a table of mass [g], span [mm],
    inertia [kg m²], section, coning and pitch [°], the throw (with its layover, 90° − launch
    angle), returned, miss [m], flight time [s], greatest height [m] and loop size (farthest
    distance) [m]; --out DIR adds the overlaid top and side views (compare.png) and the table
    (compare.csv). Models: the paper and 6-DOF models fly the same throw (out/compare.png)."""
    files, names = list(configs or []), list(presets or [])
    if len(files) + len(names) >= 2:
        _designs(files, names, sets, known_throw, model, out_dir, json_out, report)
        return
    if model is not None:
        raise ValueError(
            "--model: the model comparison (one config) flies both models; --model picks the "
            "model for comparing two or more designs"
        )
    from boomsim.cli.bet import compare_command

    compare_command(
        config_path=files[0] if files else None,
        sets=sets,
        preset=names[0] if names else None,
        known_throw=known_throw,
        out_dir=Path("out") if out_dir is None else out_dir,
        json_out=json_out,
        report=report,
    )


def _designs(files, presets, sets, known_throw, model, out_dir, json_out, report) -> None:
    from boomsim.studies.designs import compare_designs, write_designs

    check_report(report)
    if known_throw and not presets:
        raise ValueError("--known-throw: give --preset names (it sets each preset's known throw)")
    designs = [(p.stem, _file_config(p, sets)) for p in files]
    designs += [(n, build_config(None, None, sets, n, known_throw)) for n in presets]
    names = _unique([n for n, _ in designs])
    if not json_out:
        note(f"flying {len(designs)} designs …")
    result = compare_designs([c for _, c in designs], names, model=model)
    for text in result.warnings:
        warn(text)
    written = write_designs(result, out_dir) if out_dir is not None else []
    if report is not None:
        from boomsim.plotting.report import flight_report

        page = flight_report(
            dict(zip(result.names, result.flights, strict=True)),
            title=f"boomsim compare: {len(designs)} designs ({result.model} model)",
        )
        written.append(write_report(page, report))
    if json_out:
        print_json({"model": result.model, "designs": _records(result.table)})
    else:
        out.print(_table(result))
    wrote(written)


def _file_config(path: Path, sets) -> Any:
    """One design's config, its faults named with its file: of several files, a bare
    ``boomerang.mass_kg = 5: ...`` did not say which (a hostile-input trial)."""
    from boomsim.config import ConfigError

    try:
        return build_config(path, None, sets)
    except ConfigError as exc:
        text = str(getattr(exc, "brief", exc))
        if text.startswith((str(path), path.name)):
            raise
        raise ConfigError(f"{path}: {text}") from None


def _unique(names: list[str]) -> list[str]:
    """The names, a repeated one numbered (``a``, ``a #2``)."""
    seen: dict[str, int] = {}
    out_names = []
    for name in names:
        seen[name] = seen.get(name, 0) + 1
        out_names.append(name if seen[name] == 1 else f"{name} #{seen[name]}")
    return out_names


def _records(table) -> list[dict]:
    import math

    rows = []
    for record in table.to_dict("records"):
        clean = {}
        for key, value in record.items():
            value = value.item() if hasattr(value, "item") else value
            clean[key] = None if isinstance(value, float) and not math.isfinite(value) else value
        rows.append(clean)
    return rows


#: The rows of the side-by-side table: label and how a value is shown.
_ROWS = (
    ("blades", "blades", "{:d}"),
    ("mass [g]", "mass_g", "{:.1f}"),
    ("span [mm]", "span_mm", "{:.0f}"),
    ("I_z [kg m²]", "inertia_z_kgm2", "{:.3g}"),
    ("I_x = (I_xx + I_yy)/2 [kg m²]", "inertia_x_kgm2", "{:.3g}"),  # the in-plane mean
    ("section", "section", None),
    ("coning [°]", "coning_deg", "{:.1f}"),
    ("root pitch [°]", "root_pitch_deg", "{:.1f}"),
    ("tip pitch [°]", "tip_pitch_deg", "{:.1f}"),
    ("speed [m/s]", "speed_mps", "{:.1f}"),
    ("spin [rev/s]", "spin_hz", "{:.1f}"),
    ("launch angle [°]", "launch_angle_deg", "{:.1f}"),
    ("layover [°]", "layover_deg", "{:.1f}"),  # 90° − launch angle, as a thrower says it
    ("elevation [°]", "elevation_deg", "{:.1f}"),
    ("disc incidence [°]", "disc_aoa_deg", "{:.1f}"),
    ("returned", "returned", None),
    ("miss distance [m]", "miss_distance_m", "{:.2f}"),
    ("flight time [s]", "flight_time_s", "{:.2f}"),
    ("max height [m]", "max_height_m", "{:.2f}"),
    ("loop size [m]", "loop_size_m", "{:.1f}"),
    ("end", "end_reason", None),
)


def _cell(value, fmt) -> str:
    import math

    if value is None or (isinstance(value, float) and not math.isfinite(value)):
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    return fmt.format(value) if fmt else str(value)


def _table(result):
    from rich.table import Table

    table = Table(title=f"boomsim compare: designs ({result.model} model)", header_style="bold")
    table.add_column("")
    for name in result.names:
        table.add_column(name, justify="right")
    records = result.table.to_dict("records")
    for label, key, fmt in _ROWS:
        table.add_row(label, *(_cell(_plain(r[key]), fmt) for r in records))
    return table


def _plain(value):
    return value.item() if hasattr(value, "item") else value


def register(app: typer.Typer) -> None:
    """Add ``compare`` (designs and models) to the ``boomsim`` app."""
    app.command("compare")(user_errors(compare))
