"""Body of the ``boomsim airfoil`` command: section constants Cl0±, Clα±, k0, kα of a section.

Registered in :mod:`boomsim.cli` by :func:`register`. Parsing and I/O
only: the physics is :func:`boomsim.airfoil.section_constants`. Results go to stdout (a rich table,
or with ``--json`` one flat JSON object); warnings and progress go to stderr; a bad input exits
with status 2 and one line on stderr naming the field, the value and the allowed range.
"""

from __future__ import annotations

import json
import math
import warnings
from pathlib import Path
from typing import Annotated

import typer
from rich.table import Table

from boomsim.airfoil import (
    AirfoilInputError,
    PolarSourceUnavailable,
    SectionConstants,
    XfoilError,
    reynolds_number,
    section_constants,
)
from boomsim.cli._common import fail, note, out, warn

__all__ = ["JSON_KEYS", "airfoil_command"]

#: The keys of ``--json`` output, in order.
JSON_KEYS = (
    "cl0_plus",
    "cl0_minus",
    "cla_plus_per_rad",
    "cla_minus_per_rad",
    "cd0_plus",
    "cd0_minus",
    "k0",
    "k_alpha",
    "re",
    "source",
)

_UNITS = {"cla_plus_per_rad": "1/rad", "cla_minus_per_rad": "1/rad"}
_LABELS = {
    "cl0_plus": "Cl0+  (LE flow, Cl_f(p))",
    "cl0_minus": "Cl0−  (TE flow, Cl_m(−p))",
    "cla_plus_per_rad": "Clα+  (Cl_f′(p))",
    "cla_minus_per_rad": "Clα−  (Cl_m′(−p))",
    "cd0_plus": "Cd0+",
    "cd0_minus": "Cd0−",
    "k0": "k0 = Cl0−/Cl0+",
    "k_alpha": "kα = Clα−/Clα+",
    "re": "Re (chord)",
    "source": "source",
}


def _table(c: SectionConstants, section: str, pitch_deg: float) -> Table:
    from boomsim._format import number

    t = Table(
        title=f"Section constants: {section}, pitch {pitch_deg:g}°",
        caption="disk-normal, up-positive convention (docs/conventions.md)",
    )
    t.add_column("quantity")
    t.add_column("value", justify="right")
    t.add_column("unit")
    values = c.to_dict()
    coefficients = [abs(v) for k, v in values.items() if k.startswith("c") and isinstance(v, float)]
    scale = max(coefficients, default=None)  # a Cl0− of 1e-19 beside Clα = 6.3 is rounding: 0
    for key, value in values.items():
        if value is None:
            shown = "— (Cl0+ = 0)"
        elif isinstance(value, float):
            shown = number(value, scale=scale if key.startswith("c") else None)
        else:
            shown = str(value)
        t.add_row(_LABELS[key], shown, _UNITS.get(key, "-"))
    return t


def airfoil_command(
    section: Annotated[
        str,
        typer.Option(
            "--section",
            help="Preset (standard, flat-plate, naca0012, nacaMPTT), a polar preset "
            "(vassberg-2012: its published table) or a Selig .dat file.",
        ),
    ] = "standard",
    source: Annotated[
        str,
        typer.Option(
            "--source",
            help="Polar source: thin, neuralfoil, xfoil, or a polar .csv (columns alpha_deg, "
            "cl, cd; optional cm, flow, re). Without reversed-flow rows the reversed flow is "
            "derived (180 deg - alpha of a 360-degree table, else thin theory on --section).",
        ),
    ] = "thin",
    re: Annotated[
        float | None,
        typer.Option(
            "--re",
            help="Chord Reynolds number; default from the paper's typical blade "
            "(C = 0.04 m, 20 m/s, ν = 1.5e-5 m²/s: 5.3e4).",
        ),
    ] = None,
    pitch_deg: Annotated[
        float, typer.Option("--pitch-deg", help="Blade pitch p [deg], leading edge up, -15..15.")
    ] = 5.0,
    json_out: Annotated[
        bool, typer.Option("--json", help="Print one flat JSON object instead of a table.")
    ] = False,
) -> None:
    """Cl0±, Clα±, Cd0±, k0 and kα of an airfoil section at a blade pitch."""
    if re is not None and not math.isfinite(re):
        raise fail(f"re: {re!r} is outside [1000, 1e+08]", 2)
    re_used = reynolds_number() if re is None else re
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            table = source.lower().endswith(".csv") and Path(source).is_file()
            known = source in ("neuralfoil", "xfoil") or table
            if known and not json_out:  # a misspelt source is refused below, without a note
                note(f"computing {source} polars at Re = {re_used:.3g} …")
            c = section_constants(section, source, re=re_used, pitch_deg=pitch_deg)
        except AirfoilInputError as exc:
            raise fail(str(exc), 2) from None
        except PolarSourceUnavailable as exc:  # not installed: a set-up to change, exit 2
            raise fail(str(exc), 2) from None
        except XfoilError as exc:  # it ran and gave no answer: a failed result, exit 1
            raise fail(str(exc), 1) from None
    for w in caught:
        warn(str(w.message))
    if json_out:
        d = c.to_dict()
        typer.echo(json.dumps({k: d[k] for k in JSON_KEYS}))
        return
    out.print(_table(c, section, pitch_deg))


def register(app: typer.Typer) -> None:
    """Add ``airfoil`` to ``app``."""
    from boomsim.cli._common import user_errors

    app.command("airfoil")(user_errors(airfoil_command))
