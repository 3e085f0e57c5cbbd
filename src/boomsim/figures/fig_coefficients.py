"""Figs 13–17, 19, 20: the averaged coefficients vs χ, exact (Eqs 6–9, 13, 14) and simplified
(Eqs 15–20), for k0 = kα = k ∈ {+1, 0, −1}; Fig. 17 the percentage difference k = −1 vs +1."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from boomsim import plotting  # noqa: F401  (selects the Agg backend)
from boomsim.aero.averaged import averaged_coefficients
from boomsim.figures._save import save_figure

CHI = np.linspace(0.0, 3.0, 301)
KS = (1.0, 0.0, -1.0)
_COLORS = {1.0: "tab:blue", 0.0: "tab:green", -1.0: "tab:red"}

_TITLES = {
    13: ("cl0", r"$\overline{C_{L0}}$", "Basic lift coefficient (Eq. 6; simplified Eq. 15)"),
    14: ("cla", r"$\overline{C_{L\alpha}}$", "AOA lift coefficient (Eq. 7; simplified Eq. 16)"),
    15: ("cmx0", r"$\overline{C_{MX0}}$", "Basic rolling moment (Eq. 8; simplified Eq. 17)"),
    16: ("cmxa", r"$\overline{C_{MX\alpha}}$", "AOA rolling moment (Eq. 9; simplified Eq. 18)"),
    19: ("cmy0", r"$\overline{C_{MY0}}$", "Basic pitching moment (Eq. 13; simplified Eq. 19)"),
    20: ("cmya", r"$\overline{C_{MY\alpha}}$", "AOA pitching moment (Eq. 14; simplified Eq. 20)"),
}

#: Normalisation of Fig. 17, printed on the figure.
FIG17_NORMALISATION = "100·(C(k=−1) − C(k=+1)) / |C(k=+1)|"


def coefficient_table(name: str) -> pd.DataFrame:
    """Tidy table of one coefficient: chi, k, form, value."""
    rows = []
    for k in KS:
        for form in ("exact", "simplified"):
            values = getattr(averaged_coefficients(CHI, k, k, form=form), name)
            rows.append(pd.DataFrame({"chi": CHI, "k": k, "form": form, name: values}))
    return pd.concat(rows, ignore_index=True)


def _coefficient_figure(number: int, out_dir: Path) -> Path:
    name, symbol, title = _TITLES[number]
    table = coefficient_table(name)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for k in KS:
        for form, style in (("exact", "-"), ("simplified", "--")):
            sel = table[(table.k == k) & (table.form == form)]
            label = f"k = {k:+g}, {form}"
            ax.plot(sel.chi, sel[name], style, color=_COLORS[k], label=label, lw=1.6)
    ax.axvline(1.0, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel(r"spin ratio $\chi = R\omega/V$")
    ax.set_ylabel(symbol)
    ax.set_title(f"Fig. {number}: {title}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2)
    return save_figure(fig, table, out_dir, number)


def fig17_table() -> pd.DataFrame:
    """Percentage difference of each coefficient between k = −1 and k = +1 (exact forms); NaN
    (an empty CSV cell) where the k = +1 value is 0 and the share is undefined (C_MX0 and C_MXα
    at χ = 0: the CSV had held ``inf``, a researcher's trial), the mean over the rest."""
    plus = averaged_coefficients(CHI, 1.0, 1.0).as_dict()
    minus = averaged_coefficients(CHI, -1.0, -1.0).as_dict()
    data = {"chi": CHI}
    with np.errstate(divide="ignore", invalid="ignore"):
        for name in plus:
            share = 100.0 * (minus[name] - plus[name]) / np.abs(plus[name])
            data[f"{name}_pct"] = np.where(plus[name] == 0.0, np.nan, share)
    table = pd.DataFrame(data)
    pct = table.drop(columns="chi")
    table["mean_abs_pct"] = pct.abs().mean(axis=1)  # pandas skips the NaN
    return table


def _fig17(out_dir: Path) -> Path:
    table = fig17_table()
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    sel = table.chi >= 0.2
    for name, symbol, _ in _TITLES.values():
        ax.plot(table.chi[sel], table[f"{name}_pct"][sel], label=symbol, lw=1.4)
    ax.plot(table.chi[sel], table.mean_abs_pct[sel], "k--", label="mean of |%|", lw=1.8)
    ax.axhline(0.0, color="0.5", lw=0.8)
    ax.set_ylim(-100, 200)
    ax.set_xlabel(r"spin ratio $\chi = R\omega/V$")
    ax.set_ylabel("difference [%]")
    ax.set_title("Fig. 17: effect of reversal, k = −1 vs k = +1", fontsize=10)
    ax.text(
        0.98, 0.97, FIG17_NORMALISATION, transform=ax.transAxes, ha="right", va="top", fontsize=8
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, ncol=2, loc="center right")
    return save_figure(fig, table, out_dir, 17)


def _maker(number: int):
    def make(out_dir: Path) -> Path:
        return _coefficient_figure(number, Path(out_dir))

    make.__doc__ = f"Write fig{number:02d}.png and fig{number:02d}.csv into ``out_dir``."
    return make


FIGURES = {number: _maker(number) for number in _TITLES}
FIGURES[17] = lambda out_dir: _fig17(Path(out_dir))
