"""Jupyter's views of the studies' results (their ``_repr_html_``): compact, escaped tables.

Text only (:mod:`boomsim._html`): showing a result in a notebook imports no plotting library.
"""

from __future__ import annotations

import math
from typing import Any

from boomsim._format import counted, number
from boomsim._html import html_table, view

__all__ = ["assess_view", "fit_view", "montecarlo_view", "sweep_view", "tune_view"]

#: Summary keys a study's view gives percentiles or ranges of.
_KEYS = ("miss_distance_m", "flight_time_s", "max_range_m")


def _values(values: Any, limit: int = 8) -> str:
    items = list(values)
    shown = ", ".join(number(v) for v in items[:limit])
    return shown + (f", … ({len(items)} values)" if len(items) > limit else "")


def sweep_view(result) -> str:
    """A :class:`~boomsim.studies.SweepResult`: its grid, counts and the metrics' ranges."""
    table = result.table
    rows: list[tuple[Any, ...]] = [(k, _values(v)) for k, v in result.vary.items()]
    rows.append(("cases", len(table)))
    rows.append(("returned", int(table["returned"].fillna(False).astype(bool).sum())))
    rows.append(("failed", result.n_failed))
    for key in _KEYS:
        col = table[key].astype("float64")
        rows.append((f"{key} (min … max)", f"{number(col.min())} … {number(col.max())}"))
    title = f"SweepResult ({result.base.model.name} model): {len(table):,} cases"
    return view(title, html_table(rows, ("key", "value")))


def montecarlo_view(result) -> str:
    """A :class:`~boomsim.studies.MonteCarloResult`: counts, dispersion, a few percentiles."""
    rows: list[tuple[Any, ...]] = [(k, d.text()) for k, d in result.disperse.items()]
    rows += [("throws", result.n), ("seed", result.seed), ("returned", result.n_returned)]
    rows.append(("failed", result.n_failed))
    head = html_table(rows, ("key", "value"))
    pct = result.percentiles
    columns = [c for c in ("mean", "p5", "p50", "p95") if c in pct.columns]
    prows = [(key, *(pct.loc[key, c] for c in columns)) for key in _KEYS if key in pct.index]
    blocks = [head, html_table(prows, ("key", *columns), "percentiles")]
    e = result.ellipse
    note = None
    if e is not None:
        note = (
            f"catch ellipse ({e.coverage:.0%}): centre ({e.center_m[0]:.2f}, "
            f"{e.center_m[1]:.2f}) m, semi-axes {e.semi_axes_m[0]:.2f} × {e.semi_axes_m[1]:.2f} m"
        )
    title = f"MonteCarloResult ({result.base.model.name} model): {counted(result.n, 'throw')}"
    return view(title, *blocks, note=note)


def assess_view(result) -> str:
    """An :class:`~boomsim.studies.assess.AssessResult`: the throw found and the verdict."""
    data = result.to_dict()
    rows: list[tuple[Any, ...]] = list(data["throw"].items())
    keys: tuple[str, ...] = ("returned", "catch_radius_m", "catch_rate", "turned_back_rate")
    keys += ("miss_p50_m", "miss_p95_m", "max_range_m", "max_height_m", "flight_time_s")
    rows += [(k, data[k]) for k in (*keys, "n", "n_failed")]
    title = (
        f"AssessResult ({data['model']} model): {'returns' if data['returned'] else 'no return'}"
    )
    return view(title, html_table(rows, ("key", "value")), note=result.message)


def fit_view(result) -> str:
    """A :class:`~boomsim.studies.FitResult`: fitted values with error bars, the fit's numbers."""
    rows = [
        (k, result.start.get(k), v, None if math.isinf(result.stderr[k]) else result.stderr[k])
        for k, v in result.fitted.items()
    ]
    fitted = html_table(rows, ("key", "start", "fitted", "± 1σ"))
    numbers = html_table(
        [
            ("success", result.success),
            ("rms_m", result.rms_m),
            ("n_points", result.n_points),
            ("noise_ratio", result.noise_ratio),
            ("nfev", result.nfev),
        ],
        ("key", "value"),
    )
    title = f"FitResult ({result.config.model.name} model): {'fit' if result.success else 'no fit'}"
    return view(title, fitted, numbers, note=result.message)


def tune_view(result) -> str:
    """A :class:`~boomsim.studies.TuneResult`: each key's start, tuned value and bounds, and how
    the tuned throw flies."""
    rows = [
        (k, result.start.get(k), v, " … ".join(number(b) for b in result.bounds.get(k, ())))
        for k, v in result.values.items()
    ]
    values = html_table(rows, ("key", "start", "tuned", "bounds"))
    summary = result.flight.summary()
    keys = ("returned", "miss_distance_m", "flight_time_s", "max_range_m", "max_height_m")
    numbers = html_table(
        [(k, summary[k]) for k in keys] + [("nfev", result.nfev)], ("key", "value")
    )
    title = (
        f"TuneResult ({result.config.model.name} model): "
        f"{'success' if result.success else 'no success'}"
    )
    return view(title, values, numbers, note=result.message)
