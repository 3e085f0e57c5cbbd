"""Designs side by side: fly each config with one model and tabulate what a maker compares.

:func:`compare_designs` flies every config with the same model — the 6-DOF ``bet`` model when
any config has a planform (``boomerang.arms`` or a preset) or names ``bet``, else the paper model
— each with its own throw, and gives one row per design: its mass, span, inertia, section and
bends, throw, whether it came back, its miss distance, flight time, greatest height and loop
size.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from boomsim._format import layover_deg
from boomsim.config import Config, ConfigError, override
from boomsim.flight import Flight

__all__ = ["DESIGN_COLUMNS", "DesignComparison", "compare_designs"]

#: Columns of :attr:`DesignComparison.table` after ``design``, with their units in their names.
DESIGN_COLUMNS = (
    "model",
    "blades",
    "mass_g",
    "span_mm",
    "inertia_z_kgm2",
    "inertia_x_kgm2",
    "section",
    "coning_deg",
    "root_pitch_deg",
    "tip_pitch_deg",
    "speed_mps",
    "spin_hz",
    "launch_angle_deg",
    "layover_deg",
    "elevation_deg",
    "disc_aoa_deg",
    "returned",
    "miss_distance_m",
    "flight_time_s",
    "max_height_m",
    "loop_size_m",
    "end_reason",
)


@dataclass(frozen=True)
class DesignComparison:
    """The outcome of :func:`compare_designs`.

    Attributes
    ----------
    table : DataFrame
        One row per design, in the given order: ``design`` (its name) and
        :data:`DESIGN_COLUMNS` — ``mass_g`` the mass that flies [g], ``span_mm`` the largest
        tip-to-tip extent of the planform [mm], ``inertia_z_kgm2``/``inertia_x_kgm2`` the
        spin-averaged moments about the centre of mass (3 significant figures) [kg m²],
        ``section`` the section flown (``constants`` for the paper model's linear constants),
        ``coning_deg``, ``root_pitch_deg`` and ``tip_pitch_deg`` the bends, the arms' mean (a
        tip pitch left out is the root's; radial blades: no coning, the blades' pitch), the
        throw, ``loop_size_m`` the farthest distance out [m], ``max_height_m`` [m].
    flights : list of Flight
    model : str
        The model every design was flown with.
    warnings : list of str
        Distinct warnings the flights gave.
    """

    table: pd.DataFrame
    flights: list[Flight]
    model: str
    warnings: list[str] = field(default_factory=list)

    @property
    def names(self) -> list[str]:
        return [str(n) for n in self.table["design"]]

    def plot(self, axes=None):
        """The tracks overlaid: top view and side view; returns the two axes."""
        import matplotlib.pyplot as plt

        from boomsim.plotting.flight import plot_ground_track

        if axes is None:
            _, axes = plt.subplots(1, 2, figsize=(11, 5))
        top, side = axes
        plot_ground_track(self.flights, labels=self.names, ax=top)
        for flight, name in zip(self.flights, self.names, strict=True):
            s = flight.series
            side.plot(s["x_m"], s["z_m"], lw=1.8, label=name)
        side.plot(0.0, 0.0, marker="*", color="k", ms=14, ls="none", label="thrower")
        side.set_xlabel("x: along the throw [m]")
        side.set_ylabel("z: height [m]")
        side.grid(alpha=0.3)
        side.legend(fontsize=8)
        side.set_title(f"Side view ({self.model} model)", fontsize=9)
        return top, side


def _has_planform(config: Config) -> bool:
    return config.boomerang.arms is not None or config.boomerang.preset is not None


def pick_model(configs: Sequence[Config]) -> str:
    """``"bet"`` when any config has a planform or names the 6-DOF model, else ``"paper"``."""
    if any(_has_planform(c) or c.model.name == "bet" for c in configs):
        return "bet"
    return "paper"


def _span_m(config: Config) -> float:
    """The largest tip-to-tip extent of the planform [m] (``planform show``'s span)."""
    from boomsim.models.bet.report import planform_report

    return float(planform_report(config)["span_m"])


def _bends(config: Config) -> tuple[float, float, float]:
    """``(coning, root pitch, tip pitch)`` [deg]: the arms' mean, or the radial blades'."""
    from boomsim._config_boomerang import Arm
    from boomsim.studies._keys import expanded_boomerang

    arms = [Arm.model_validate(a) for a in expanded_boomerang(config).get("arms") or []]
    if not arms:
        pitch = float(config.boomerang.pitch_deg)
        return 0.0, pitch, pitch
    columns = [
        [a.value(k) for a in arms] for k in ("coning_deg", "root_pitch_deg", "tip_pitch_deg")
    ]
    coning, root, tip = (round(sum(c) / len(c), 3) for c in columns)
    return coning, root, tip


def _section(config: Config) -> str:
    """The section a design flies: its name (and polar source), each arm's in turn where they
    differ ("standard / vassberg-2012"), or the paper model's constants."""
    if config.model.name == "paper" or config.section.mode == "constants":
        return "constants"
    flown = list(dict.fromkeys(config.arm_sections() or [config.section.of_arm(None)]))
    return " / ".join(name if source is None else f"{name} ({source})" for name, source in flown)


def _row(name: str, config: Config, flight: Flight) -> dict[str, Any]:
    s = flight.summary()
    b, t = config.boomerang, config.throw
    coning, root_pitch, tip_pitch = _bends(config)
    return {
        "design": name,
        "model": config.model.name,
        "blades": int(b.blades),
        "mass_g": round(b.total_mass_kg * 1000.0, 1),
        "span_mm": round(_span_m(config) * 1000.0),
        "inertia_z_kgm2": float(f"{b.iz_kgm2:.3g}"),
        "inertia_x_kgm2": float(f"{b.ix_kgm2:.3g}"),
        "section": _section(config),
        "coning_deg": coning,
        "root_pitch_deg": root_pitch,
        "tip_pitch_deg": tip_pitch,
        "speed_mps": t.speed_mps,
        "spin_hz": t.spin_hz,
        "launch_angle_deg": t.launch_angle_deg,
        "layover_deg": layover_deg(t.launch_angle_deg),  # how a thrower says it: 90° − θ
        "elevation_deg": t.elevation_deg,
        "disc_aoa_deg": t.disc_aoa_deg,
        "returned": bool(s["returned"]),
        "miss_distance_m": s["miss_distance_m"],
        "flight_time_s": s["flight_time_s"],
        "max_height_m": s["max_height_m"],
        "loop_size_m": s["max_range_m"],
        "end_reason": s["end_reason"],
    }


def compare_designs(
    configs: Sequence[Config], names: Sequence[str] | None = None, *, model: str | None = None
) -> DesignComparison:
    """Fly each design with one model (module docstring); one row per design.

    Parameters
    ----------
    configs : sequence of Config
        The designs, each with its own throw (at least one).
    names : sequence of str, optional
        A name per design (default ``design 1``, ``design 2``, …).
    model : {"paper", "bet"}, optional
        The model for all (default :func:`pick_model`).

    Returns
    -------
    DesignComparison
    """
    from boomsim.simulate import simulate

    configs = list(configs)
    if not configs or not all(isinstance(c, Config) for c in configs):
        raise TypeError("compare_designs expects one or more boomsim Configs")
    names = [f"design {i + 1}" for i in range(len(configs))] if names is None else list(names)
    if len(names) != len(configs):
        raise ValueError(f"names: {len(names)} names for {len(configs)} designs")
    model = pick_model(configs) if model is None else model
    if model not in ("paper", "bet"):
        raise ConfigError(f"--model {model!r}: allowed paper, bet")
    rows, flights, seen = [], [], []
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        for name, config in zip(names, configs, strict=True):
            flown = override(config, {"model.name": model})
            flight = simulate(flown)
            flights.append(flight)
            rows.append(_row(name, flown, flight))
    for w in caught:
        if str(w.message) not in seen:
            seen.append(str(w.message))
    table = pd.DataFrame(rows, columns=["design", *DESIGN_COLUMNS])
    return DesignComparison(table=table, flights=flights, model=model, warnings=seen)


def write_designs(result: DesignComparison, out_dir: str | Path) -> list[Path]:
    """Write ``compare.csv`` and ``compare.png`` (the overlaid tracks) into ``out_dir``: both or
    neither (staged, then moved in together: a full disk had left the table without its plot)."""
    import matplotlib.pyplot as plt

    from boomsim._io import StagedOutputs

    out_dir = Path(out_dir)
    with StagedOutputs(out_dir) as staged:
        result.table.to_csv(staged.folder / "compare.csv", index=False)
        top, _ = result.plot()
        fig = top.figure
        try:
            fig.tight_layout()
            fig.savefig(staged.folder / "compare.png", dpi=110)
        finally:
            plt.close(fig)
    return [out_dir / "compare.png", out_dir / "compare.csv"]
