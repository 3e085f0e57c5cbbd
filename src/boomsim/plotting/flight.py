"""Plots of one or more flights. Every function takes ``ax=None`` and returns the axes."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

from boomsim._format import layover_deg
from boomsim.flight import Flight

__all__ = [
    "plot_chi",
    "plot_ground_track",
    "plot_speed_spin",
    "plot_theta",
    "plot_trajectory_3d",
    "save_flight_plots",
]


def _axes(ax):
    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 5.0))
    return ax


def _label(flight: Flight, label: str | None) -> str:
    return label if label is not None else flight.config.model.name


def plot_ground_track(
    flights: Flight | Sequence[Flight], labels: Sequence[str] | None = None, ax=None
):
    """Top view in the throw frame (x along the initial heading, y left), thrower marked."""
    ax = _axes(ax)
    flights = [flights] if isinstance(flights, Flight) else list(flights)
    for i, flight in enumerate(flights):
        s = flight.series
        label = _label(flight, labels[i] if labels else None)
        (line,) = ax.plot(s["y_m"], s["x_m"], lw=1.8, label=label)
        ax.plot(s["y_m"][-1], s["x_m"][-1], "o", color=line.get_color(), ms=5)
    ax.plot(0.0, 0.0, marker="*", color="k", ms=14, ls="none", label="thrower")
    ax.set_xlabel("y: to the thrower's left [m]")
    ax.set_ylabel("x: along the throw [m]")
    ax.invert_xaxis()  # seen from above, facing the throw: left is left
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Ground track (seen from above, thrower facing up the page)", fontsize=9)
    return ax


def plot_theta(flights: Flight | Sequence[Flight], labels: Sequence[str] | None = None, ax=None):
    """Disc angle θ (spin axis from vertical) vs time, with the thrower's layover ``90° − θ`` on
    the right-hand axis (docs/conventions.md)."""
    ax = _axes(ax)
    flights = [flights] if isinstance(flights, Flight) else list(flights)
    for i, flight in enumerate(flights):
        s = flight.series
        ax.plot(
            s["t_s"], s["theta_deg"], lw=1.8, label=_label(flight, labels[i] if labels else None)
        )
    ax.set_xlabel("time [s]")
    ax.set_ylabel("θ: spin axis from vertical [deg]")
    right = ax.secondary_yaxis("right", functions=(layover_deg, layover_deg))  # its own inverse
    right.set_ylabel("layover 90° − θ: disc from vertical [deg]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Disc angle θ (nutation) and layover 90° − θ", fontsize=9)
    return ax


def plot_speed_spin(flight: Flight, ax=None):
    """Speed [m/s] and spin [rev/s] vs time, on two y axes."""
    ax = _axes(ax)
    s = flight.series
    ax.plot(s["t_s"], s["speed_mps"], color="tab:blue", lw=1.8, label="speed")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("speed [m/s]", color="tab:blue")
    twin = ax.twinx()
    twin.plot(s["t_s"], s["spin_hz"], color="tab:red", lw=1.8, label="spin")
    twin.set_ylabel("spin [rev/s]", color="tab:red")
    ax.grid(alpha=0.3)
    ax.set_title("Speed and spin", fontsize=9)
    return ax


def plot_chi(flight: Flight, ax=None):
    """Spin ratio χ = Rω/V vs time, with χ = 1 marked."""
    ax = _axes(ax)
    s = flight.series
    ax.plot(s["t_s"], s["chi"], lw=1.8)
    ax.axhline(1.0, color="0.5", ls=":", lw=1)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("χ = Rω/V")
    ax.grid(alpha=0.3)
    ax.set_title("Spin ratio", fontsize=9)
    return ax


def plot_trajectory_3d(flights: Flight | Sequence[Flight], labels=None, ax=None):
    """3D path in the throw frame."""
    if ax is None:
        fig = plt.figure(figsize=(6.0, 5.0))
        ax = fig.add_subplot(projection="3d")
    flights = [flights] if isinstance(flights, Flight) else list(flights)
    for i, flight in enumerate(flights):
        s = flight.series
        ax.plot(
            s["x_m"],
            s["y_m"],
            s["z_m"],
            lw=1.6,
            label=_label(flight, labels[i] if labels else None),
        )
    ax.scatter([0], [0], [0], marker="*", color="k", s=80)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    ax.legend(fontsize=8)
    return ax


def save_flight_plots(flight: Flight, out_dir: str | Path) -> list[Path]:
    """The main job's plots: ground track, θ(t), speed and spin, χ(t) (+ 3D for 6-DOF)."""
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    jobs = [
        ("ground_track.png", lambda ax: plot_ground_track(flight, ax=ax)),
        ("theta.png", lambda ax: plot_theta(flight, ax=ax)),
        ("speed_spin.png", lambda ax: plot_speed_spin(flight, ax=ax)),
        ("chi.png", lambda ax: plot_chi(flight, ax=ax)),
    ]
    for name, draw in jobs:
        fig, ax = plt.subplots(figsize=(6.0, 5.0))
        draw(ax)
        fig.tight_layout()
        fig.savefig(out_dir / name, dpi=110)
        plt.close(fig)
        written.append(out_dir / name)
    if np.ptp(flight.series["z_m"]) > 0:
        fig = plt.figure(figsize=(6.0, 5.0))
        ax = fig.add_subplot(projection="3d")
        plot_trajectory_3d(flight, ax=ax)
        fig.tight_layout()
        fig.savefig(out_dir / "trajectory_3d.png", dpi=110)
        plt.close(fig)
        written.append(out_dir / "trajectory_3d.png")
    return written
