"""What a sport tri-blader lacks to come back: a factorial of section properties on a grid of
thrower's throws (docs/validation.md, "Where the tri-bladers' missing return was looked for").

    python scripts/measure_triblader_factors.py [--preset triblader-98g] [--only NAME,...]

The base is the ``vassberg-2012`` section (Vassberg's URANS fit: Cl0 0.3484, Clα 5.7 /rad,
Cd 0.02 + 0.115·|α|, Cm −0.09 − 0.29·α, linear to ±10°, k0 = kα = +1). Each variant changes one
or more of its constants and is flown, as a polar table written to a temporary CSV, from the 243
throws of the grid :data:`GRID` (20/24/28 m/s × 8/10.5/13 rev/s × layover 10/20/30° × elevation
0/7.5/15° × disc incidence 0/5/10°), the default 6-DOF aerodynamics otherwise. The variants:

* a stall delay of 3° and 5°: the linear range to ±13° and ±15°. 3–5° is the rise of the critical
  incidence above the static one that the Sheng, Galbraith & Coton (2008) low-Mach dynamic-stall
  model allows at the pitch rates of a boomerang's blades (reduced pitch rate 0.01–0.07);
* the factorial of four changes (2^4 = 16 variants): Cl0 0.617 (the paper group's XFOIL table)
  instead of 0.3484; no stall (the linear range to ±25°, a diagnostic, not a physical section);
  no section moment; no drag rise with incidence;
* the reversed flow's zero-incidence lift k0 = +0.1 (what the viscous tools give the mirrored
  standard section) and +0.5.

``--dynamic-stall`` flies instead the standard and ``vassberg-2012`` sections without and with
dynamic stall's separation lag (``model.dynamic_stall``, A = 1.5 and 4; docs/bet.md).

``--rotational-augmentation`` flies instead the ``vassberg-2012`` table with Snel's (1994) stall
delay of rotating blades, ``Cl → Cl + F·(Cl_inv − Cl)`` with ``F = 3·(c/r)²`` and ``Cl_inv`` the
fit's linear lift, applied over |α| ≤ 25° in both flows with one ``F`` for the whole boomerang,
that of the 3/4 and of the 1/2 tip radius (a diagnostic of its size, not a model option: the
correction belongs to each element's own c/r).

It prints, per variant, how many throws turned back (the ``returned`` event), how many were
caught (returned within 2 m after at least 3 s), the longest and the median flight, and the nearest
miss (where a throw that did not turn back ended, or where one that did came nearest). About
two minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import sys
import tempfile
from pathlib import Path

import numpy as np

#: The throws: speed [m/s], spin [rev/s], layover [°], elevation [°], disc incidence [°].
GRID = {
    "speed_mps": (20.0, 24.0, 28.0),
    "spin_hz": (8.0, 10.5, 13.0),
    "layover_deg": (10.0, 20.0, 30.0),
    "elevation_deg": (0.0, 7.5, 15.0),
    "disc_aoa_deg": (0.0, 5.0, 10.0),
}

#: Caught: returned within this distance [m] after at least :data:`MIN_CATCH_S` [s].
CATCH_M = 2.0
MIN_CATCH_S = 3.0


def variants() -> dict[str, dict[str, float]]:
    """Name → changes to the ``vassberg-2012`` fit (a ``boomsim.airfoil.published.LinearFit``)."""
    out: dict[str, dict[str, float]] = {
        "vassberg-2012": {},
        "stall delayed 3 deg": {"window_deg": 13.0},
        "stall delayed 5 deg": {"window_deg": 15.0},
        "k0 = +0.5": {"k0": 0.5},
        "k0 = +0.1": {"k0": 0.1},
    }
    factors = {
        "Cl0 0.617": {"cl0": 0.617},
        "no stall": {"window_deg": 25.0},
        "no moment": {"cm0": 0.0, "cma_per_rad": 0.0},
        "no drag rise": {"cd_alpha_per_rad": 0.0},
    }
    for n in range(1, len(factors) + 1):
        for combo in itertools.combinations(factors, n):
            out[" + ".join(combo)] = {k: v for name in combo for k, v in factors[name].items()}
    return out


def table(changes: dict[str, float], path: Path) -> Path:
    """Write the 360° table of the ``vassberg-2012`` fit with ``changes`` to ``path``."""
    from boomsim.airfoil import published
    from boomsim.airfoil._make_published_tables import _drop_re_column
    from boomsim.airfoil.table import write_polar_csv

    fit = dataclasses.replace(published.VASSBERG_2012, **changes)
    preset = published._Preset(fit, path.name, "variant")
    saved = dict(published.POLAR_PRESETS)
    published.POLAR_PRESETS["variant"] = preset
    try:
        text = write_polar_csv(list(published.polar_preset_polars("variant")))
    finally:
        published.POLAR_PRESETS.clear()
        published.POLAR_PRESETS.update(saved)
    path.write_text(_drop_re_column(text))
    return path


def snel_table(factor: float, path: Path) -> Path:
    """The ``vassberg-2012`` table with ``Cl + factor·(Cl_inv − Cl)`` over |α| ≤ 25° (Snel's
    rotational augmentation with one ``factor = 3·(c/r)²``), written to ``path``."""
    import io

    import pandas as pd

    from boomsim.airfoil import published

    fit = published.VASSBERG_2012
    text = table({}, path).read_text().splitlines()
    head = [line for line in text if line.startswith("#")]
    df = pd.read_csv(io.StringIO("\n".join(line for line in text if not line.startswith("#"))))
    a = np.radians(df["alpha_deg"].to_numpy())
    forward = df["flow"].to_numpy() == "forward"
    inv = np.where(
        forward,
        fit.cl0 + fit.cla_per_rad * a,
        fit.k0 * fit.cl0 + fit.ka * fit.cla_per_rad * a,
    )
    on = np.abs(df["alpha_deg"].to_numpy()) <= 25.0
    cl = df["cl"].to_numpy()
    df["cl"] = np.where(on, cl + factor * (inv - cl), cl)
    path.write_text("\n".join(head) + "\n" + df.to_csv(index=False))
    return path


def rotational_augmentation(preset: str) -> int:
    """Snel's stall delay at two representative radii (docs/validation.md, "Rotational
    augmentation")."""
    from boomsim.presets import preset_boomerang

    boomerang = preset_boomerang(preset)
    radius, chord = boomerang["radius_m"], boomerang["chord_m"]
    print(f"{preset}: {len(throws())} throws per row")
    print("| F = 3·(c/r)² at | F | turned | caught | longest | median | nearest miss |")
    print("| --- | ---: | ---: | ---: | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory() as tmp:
        for name, fraction in (("none", None), ("3/4 tip radius", 0.75), ("1/2 tip radius", 0.5)):
            factor = 0.0 if fraction is None else 3.0 * (chord / (fraction * radius)) ** 2
            csv = snel_table(factor, Path(tmp) / f"snel-{factor:.3f}.csv")
            row = fly_grid(preset, {"section.name": "standard", "section.source": str(csv)})
            print(f"| {name} | {factor:.3f} | {_row(row)}", flush=True)
    return 0


def throws() -> list[dict[str, float]]:
    out = []
    for speed, spin, layover, elevation, aoa in itertools.product(*GRID.values()):
        out.append(
            {
                "throw.speed_mps": speed,
                "throw.spin_hz": spin,
                "throw.launch_angle_deg": 90.0 - layover,
                "throw.elevation_deg": elevation,
                "throw.disc_aoa_deg": aoa,
            }
        )
    return out


def measure(preset: str, changes: dict[str, float], folder: Path) -> dict[str, float]:
    """Fly the grid with the variant ``changes``; the counts and extremes."""
    csv = table(changes, folder / f"variant-{abs(hash(tuple(sorted(changes.items()))))}.csv")
    return fly_grid(preset, {"section.name": "standard", "section.source": str(csv)})


def fly_grid(preset: str, settings: dict[str, object]) -> dict[str, float]:
    """Fly the grid of throws of ``preset`` with the dotted-key ``settings``."""
    from boomsim.config import default_config, override
    from boomsim.studies._engine import case_rows

    base = override(default_config(), {"boomerang.preset": preset, "model.name": "bet", **settings})
    rows = case_rows(base, throws(), parallel=True)
    time = np.array([r["flight_time_s"] or 0.0 for r in rows])
    miss = np.array(
        [np.inf if r["miss_distance_m"] is None else r["miss_distance_m"] for r in rows]
    )
    turned = np.array([bool(r["returned"]) for r in rows])
    caught = turned & (miss <= CATCH_M) & (time >= MIN_CATCH_S)
    best = int(np.argmin(miss)) if np.isfinite(miss).any() else None
    return {
        "turned": int(turned.sum()),
        "caught": int(caught.sum()),
        "n": len(rows),
        "longest_s": float(time.max()),
        "median_s": float(np.median(time)),
        "best_miss_m": float(miss[best]) if best is not None else float("nan"),
        "best_time_s": float(time[best]) if best is not None else float("nan"),
    }


def _row(r: dict[str, float]) -> str:
    miss = (
        f"{r['best_miss_m']:.1f} m after {r['best_time_s']:.1f} s"
        if np.isfinite(r["best_miss_m"])
        else "—"
    )
    return (
        f"{r['turned']} / {r['n']} | {r['caught']} | {r['longest_s']:.1f} s "
        f"| {r['median_s']:.1f} s | {miss} |"
    )


def dynamic_stall(preset: str) -> int:
    """The sections static and with the separation lag (docs/validation.md, "Dynamic stall")."""
    print(f"{preset}: {len(throws())} throws per row")
    print("| section | dynamic stall | turned | caught | longest | median | nearest miss |")
    print("| --- | --- | ---: | ---: | ---: | ---: | ---: |")
    for section in ("standard", "vassberg-2012"):
        for lag in (None, 1.5, 4.0):
            settings: dict[str, object] = {"section.name": section}
            if lag is not None:
                settings.update(
                    {"model.dynamic_stall": "separation-lag", "model.separation_lag_chords": lag}
                )
            name = "none" if lag is None else f"A = {lag:g}"
            print(f"| {section} | {name} | {_row(fly_grid(preset, settings))}", flush=True)
    return 0


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="triblader-98g")
    parser.add_argument("--only", default="", help="comma-separated variant names")
    parser.add_argument(
        "--dynamic-stall",
        action="store_true",
        help="instead: the standard and vassberg-2012 sections, static and with the separation "
        "lag (model.dynamic_stall) at A = 1.5 and 4",
    )
    parser.add_argument(
        "--rotational-augmentation",
        action="store_true",
        help="instead: the vassberg-2012 table with Snel's stall delay at 3/4 and 1/2 tip radius",
    )
    args = parser.parse_args(argv)
    if args.dynamic_stall:
        return dynamic_stall(args.preset)
    if args.rotational_augmentation:
        return rotational_augmentation(args.preset)
    chosen = variants()
    if args.only:
        chosen = {k: v for k, v in chosen.items() if k in args.only.split(",")}
    print(f"{args.preset}: {len(throws())} throws per variant")
    print("| variant | turned | caught | longest | median | nearest miss |")
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    with tempfile.TemporaryDirectory() as tmp:
        for name, changes in chosen.items():
            print(f"| {name} | {_row(measure(args.preset, changes, Path(tmp)))}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
