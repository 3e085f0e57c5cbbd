"""``boomsim planform``: import a drawn outline, show a planform, export a cutting template;
``boomsim assess``."""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Annotated

import typer

from boomsim._io import atomic_file
from boomsim.cli._common import (
    BoomerangSetOpt,
    ConfigArg,
    PresetOpt,
    build_config,
    fail,
    make_out_dir,
    make_parent,
    out,
    print_json,
    user_errors,
    warn,
    wrote,
)

planform_app = typer.Typer(
    help="Your own boomerang: import a drawn outline, look at a planform, export a template.",
    no_args_is_help=True,
)

_HEADER = """# boomsim config of a boomerang imported from a drawn outline ({source}).
# The arms were found from the outline's centreline; mass_kg, com_m and inertia_kgm2 are the exact
# values of a uniform plate of the outline (they, not the arm strips, are the boomerang's own).
# Look at it: boomsim planform show THIS.toml --out planform.png
# Will it come back? boomsim assess THIS.toml
"""


def _write_atomic(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file in the same folder (all or nothing),
    with the permissions of any new file (``0o666`` less the umask), as every output has."""
    make_parent(path)
    with atomic_file(path) as tmp:
        tmp.write_text(text, encoding="utf-8")


def from_outline_command(
    file: Annotated[Path, typer.Argument(help="Outline: .svg path, .dxf polyline or .csv of x,y.")],
    out_path: Annotated[Path, typer.Option("--out", help="The config file to write (.toml).")],
    scale: Annotated[
        float,
        typer.Option(
            "--scale", help="Factor on the drawing, no unit (2 for a 50 % print), in (0, 1e6]."
        ),
    ] = 1.0,
    units: Annotated[
        str | None,
        typer.Option("--units", help="One drawing unit: mm, cm, m, in, px (default: the file's)."),
    ] = None,
    thickness_m: Annotated[
        float, typer.Option("--thickness-m", help="Plate thickness [m], in [1e-05, 0.03].")
    ] = 0.005,
    mass_kg: Annotated[
        float | None,
        typer.Option(
            "--mass-kg", help="Measured mass [kg], in [1e-05, 1] (default: plywood, 700 kg/m³)."
        ),
    ] = None,
    density: Annotated[
        float | None,
        typer.Option("--density", help="Material density [kg/m³], in [50, 3000] (no --mass-kg)."),
    ] = None,
    pitch_deg: Annotated[
        float,
        typer.Option(
            "--pitch-deg", help="Blade pitch of every arm [deg], leading edge up, in [-20, 20]."
        ),
    ] = 5.0,
    handedness: Annotated[
        str, typer.Option("--handedness", help="right or left (the outline as drawn).")
    ] = "right",
    json_out: Annotated[bool, typer.Option("--json", help="Print the report as JSON.")] = False,
) -> None:
    """Make a config file of a boomerang from a drawn outline (nothing written on an error)."""
    from boomsim.config import config_from_dict
    from boomsim.models.bet.from_outline import config_toml, outline_boomerang
    from boomsim.models.bet.outline_io import OutlineError, load_outline
    from boomsim.models.bet.report import planform_report

    if mass_kg is not None and density is not None:
        raise OutlineError("--mass-kg and --density: give one of them")
    if out_path.suffix.lower() != ".toml":
        raise OutlineError(f"--out {out_path}: the config file must end in .toml")
    try:
        polygon = load_outline(file, units=units, scale=scale)
        imported = outline_boomerang(
            polygon,
            thickness_m=thickness_m,
            mass_kg=mass_kg,
            density_kgpm3=density,
            pitch_deg=pitch_deg,
            handedness=handedness,
        )
    except OutlineError as exc:  # options named as this command's flags
        raise fail(_about(file, exc)) from None
    config = config_from_dict(imported.config)  # validate before anything is written
    report = planform_report(config)
    text = _HEADER.format(source=file.name) + config_toml(imported.config)
    _write_atomic(out_path, text)
    if json_out:
        print_json(report)
    else:
        # the config it wrote gives the plate's moments, which this command has just computed
        # from the outline: "given" (the report's word for a config's own values) would mislead
        _print_report(
            {**report, "mass_source": "from the outline's plate"}, f"{file.name} → {out_path}"
        )
    wrote([out_path])


def _about(file: Path, exc) -> str:
    """An outline error as the command line says it: an option's by its flag, a file's after the
    file's name (instead of the kind, "SVG: …", which the API's messages start with)."""
    text = exc.render("cli")
    if exc.param is not None or file.name in text:  # named already ("outline file not found: …")
        return text
    return f"{file.name}: {re.sub(r'^(SVG|DXF|CSV):? ', '', text)}"


def _print_report(report: dict, title: str) -> None:
    """The planform as a maker reads it: one row per arm (numbered from 1, as errors and the
    drawing number them), lengths in mm, angles in degrees, every number rounded
    (:func:`boomsim._format.number`)."""
    from rich.table import Table

    from boomsim._format import number

    # a left-handed boomerang as held, like its drawing and its centre of mass: the file keeps
    # its right-handed twin, whose azimuths are the mirror's (a new user's trial: the table
    # listed 250° for the arm drawn at 110°)
    held = report.get("handedness") == "left"
    caption = "as held (left-handed): the mirror of the file's right-handed arms" if held else None
    table = Table(title=title, header_style="bold", caption=caption)
    columns = (
        "arm",
        "length\n[mm]",
        "azimuth\n[°]",
        "sweep\n[°]",
        "coning\n[°]",
        "chord [mm]\nroot → tip",
        "pitch [°]\nroot → tip",
    )
    for column in columns:
        table.add_column(column, justify="right")
    for i, arm in enumerate(report["arms"]):
        tip = arm.get("tip_chord_m", arm["root_chord_m"])
        pitch = arm.get("root_pitch_deg", 0.0)
        tip_pitch = arm.get("tip_pitch_deg", pitch)
        table.add_row(
            str(i + 1),
            number(arm["length_m"] * 1000),
            _azimuth_text((-arm["azimuth_deg"]) % 360.0 if held else arm["azimuth_deg"]),
            number(arm.get("sweep_deg", 0.0)),
            number(arm.get("coning_deg", 0.0)),
            f"{number(arm['root_chord_m'] * 1000)} → {number(tip * 1000)}",
            f"{number(pitch, 3)} → {number(tip_pitch, 3)}",
        )
    out.print(table)
    for line in _report_lines(report):
        out.print(line, soft_wrap=True)


def _azimuth_text(azimuth_deg: float) -> str:
    """An arm's azimuth as :func:`boomsim._format.number` rounds it, except that one just short
    of a full turn (359.999°, an arm drawn a thousandth of a degree clockwise of the reference)
    is shown as the small negative angle it is, not as "360"."""
    from boomsim._format import number

    text = number(azimuth_deg)
    return number(azimuth_deg - 360.0) if text == number(360.0) else text


def _report_lines(report: dict) -> list[str]:
    """The whole boomerang in three lines: size and mass, centre of mass, inertia."""
    from boomsim._format import number

    i = report["inertia_kgm2"]
    com = report["com_m"]
    span_mm = report["span_m"] * 1000
    n = len(report.get("masses") or ())
    added = f" (with {n} added, {number(report['added_mass_kg'] * 1000)} g)" if n else ""
    scale = max(abs(i[k][k]) for k in range(3))  # an off-diagonal of 1e-19 is rounding: 0
    inertia = ", ".join(
        f"{name} {number(i[a][b], 3, scale=scale)}"
        for name, a, b in (("I_xx", 0, 0), ("I_yy", 1, 1), ("I_zz", 2, 2), ("I_xy", 0, 1))
    )
    centre = ", ".join(number(c * 1000, 3, scale=span_mm) for c in com[:2])
    return [
        f"{report['handedness']}-handed · span {number(span_mm)} mm · "
        f"area {number(report['area_m2'] * 1e4)} cm² · mass {number(report['mass_kg'] * 1000)} g"
        f"{added}",
        f"centre of mass ({centre}) mm from the reference point",
        f"inertia [kg·m²]: {inertia} ({report['mass_source']})",
    ]


#: The files ``planform show --out`` draws (its help's PNG, SVG and PDF).
DRAWING_SUFFIXES = (".png", ".svg", ".pdf")


def show_command(
    config_path: ConfigArg = None,
    sets: BoomerangSetOpt = None,
    preset: PresetOpt = None,
    out_path: Annotated[
        str | None,
        typer.Option(
            "--out",
            help="Draw the planform into this PNG (SVG, PDF), or planform.png in a folder (a name "
            "ending in / or a new name without a suffix is made a folder).",
        ),
    ] = None,
    json_out: Annotated[
        bool, typer.Option("--json", help="Print mass, area, com, inertia, arms, span as JSON.")
    ] = False,
) -> None:
    """Look at a planform: drawing (--out) and mass properties (table or --json)."""
    from boomsim.geometry.elements import arm_layout_faults
    from boomsim.models.bet.model import planform_of
    from boomsim.models.bet.report import planform_report

    config = build_config(config_path, None, sets, preset)
    report = planform_report(config)
    for fault in arm_layout_faults(planform_of(config)):
        warn(fault)
    if out_path is not None:
        from boomsim.plotting.planform import save_planform_plot

        # a folder gets planform.png inside: an existing one, a name ending in a separator
        # (`--out run.v2/`: read from the text, since a Path drops the slash) or a new name
        # without a suffix; one this command makes is removed again if the drawing fails
        target = Path(out_path)
        folder = (
            out_path.endswith(("/", os.sep))
            or target.is_dir()
            or (not target.exists() and not target.suffix)
        )
        path = target / "planform.png" if folder else target
        if not folder and path.suffix.lower() not in DRAWING_SUFFIXES:
            # matplotlib would add ".png" to a name without one (`--out notes`, an existing file:
            # "wrote: notes" while notes.png was written) or refuse a .txt with its own list
            raise ValueError(
                f"--out {out_path}: the drawing is a {', '.join(DRAWING_SUFFIXES)} file (or name a "
                "folder for planform.png)"
            )
        made = folder and not target.exists()
        if folder:
            make_out_dir(target)
        else:
            make_parent(path)
        try:
            save_planform_plot(report, path)
        except BaseException:
            if made and not any(target.iterdir()):
                target.rmdir()
            raise
        wrote([path])
    if json_out:
        print_json(report)
        return
    _print_report(report, report["description"] or "planform")


def export_command(
    config_path: ConfigArg = None,
    out_path: Annotated[
        Path | None, typer.Option("--out", help="The file to write (.svg, .dxf, .pdf, .stl).")
    ] = None,
    fmt: Annotated[
        str | None,
        typer.Option("--format", help="svg | dxf | pdf | stl (default: the --out suffix)."),
    ] = None,
    left: Annotated[
        bool,
        typer.Option("--left", help="Mirror it for a left-hander (as a left-hander holds it)."),
    ] = False,
    sets: BoomerangSetOpt = None,
    preset: PresetOpt = None,
) -> None:
    """A 1:1 cutting template: SVG/PDF to print, DXF to cut, STL to print in 3D (nothing written
    on an error)."""
    from boomsim.models.bet.report import planform_report
    from boomsim.models.bet.template import cutting_template
    from boomsim.plotting.template import EXPORT_FORMATS, template_bytes

    if out_path is None:
        raise ValueError("--out: name the file to write (e.g. --out template.svg)")
    kind = (fmt if fmt is not None else out_path.suffix.lstrip(".")).lower()
    if kind not in EXPORT_FORMATS:
        given = f"--format = {fmt!r}" if fmt is not None else f"--out {out_path.name}"
        raise ValueError(f"{given}: unknown format (allowed: {', '.join(EXPORT_FORMATS)})")
    suffix = out_path.suffix.lstrip(".").lower()
    if fmt is not None and suffix in EXPORT_FORMATS and suffix != kind:
        raise ValueError(
            f"--out {out_path.name} with --format {fmt}: the file's name says {suffix}, "
            f"write it as {out_path.with_suffix('.' + kind).name} or drop --format"
        )
    changes = ["throw.handedness=left"] if left else []
    config = build_config(config_path, None, [*(sets or []), *changes], preset)
    template = cutting_template(planform_report(config), config.boomerang.thickness_m)
    data = template_bytes(template, kind)
    make_parent(out_path)
    with atomic_file(out_path) as tmp:
        tmp.write_bytes(data)
    wrote([out_path])


def register(app: typer.Typer) -> None:
    """Add ``planform from-outline``, ``show``, ``export`` and ``assess`` to the ``boomsim`` app."""
    planform_app.command("from-outline")(user_errors(from_outline_command))
    planform_app.command("show")(user_errors(show_command))
    planform_app.command("export")(user_errors(export_command))
    app.add_typer(planform_app, name="planform")
    from boomsim.cli.assess import assess_command

    app.command("assess")(user_errors(assess_command))
