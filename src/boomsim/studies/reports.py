"""The ``--report`` pages of the studies: sweep, Monte Carlo, assessment and fit.

Each builds a :class:`boomsim.plotting.report.Report` from a study's result (the page itself —
plotly.js inlined, escaping, the JSON block, the atomic write — is the plotting module's). A sweep
or a Monte Carlo study keeps only summaries, so its page also flies the base config once to show
a path; the assessment and the fit show the flight they found.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd
import plotly.graph_objects as go

from boomsim._format import counted, key_label, layover_deg
from boomsim.plotting.report import Report

__all__ = ["assess_report", "fit_report", "montecarlo_report", "records", "sweep_report"]

#: Most cases listed in a study page's table and JSON block (a big study keeps its own table).
MAX_LISTED = 500


def _plain(value: Any) -> Any:
    """A table value as JSON: numpy scalars as Python ones, NaN and NA as None."""
    if isinstance(value, np.generic):
        value = value.item()
    if value is None or value is pd.NA:
        return None
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def records(table: pd.DataFrame, limit: int = MAX_LISTED) -> list[dict[str, Any]]:
    """The first ``limit`` rows of a study table as JSON-ready dicts (exact floats)."""
    head = table.head(limit)
    return [{k: _plain(v) for k, v in row.items()} for row in head.to_dict(orient="records")]


def _nominal(report: Report, config, label: str) -> None:
    """Fly ``config`` once and add its path, summary and config to ``report``."""
    import warnings

    from boomsim.simulate import simulate

    with warnings.catch_warnings():  # the study's own warnings were shown; not this flight's
        warnings.simplefilter("ignore")
        flight = simulate(config)
    report.flights({label: flight})


def _layout(title: str, x: str, y: str, **extra: Any) -> go.Layout:
    return go.Layout(
        title={"text": title, "font": {"size": 14}},
        height=480,
        margin={"l": 50, "r": 20, "t": 50, "b": 50},
        xaxis={"title": {"text": x}, **extra.pop("xaxis", {})},
        yaxis={"title": {"text": y}, **extra.pop("yaxis", {})},
        **extra,
    )


def _catch_figure(table: pd.DataFrame, ellipse, title: str) -> go.Figure:
    """Catch points of the returned throws (top view) with the dispersion ellipse."""
    ok = table["returned"].fillna(False).astype(bool) & table["error"].isna()
    fig = go.Figure(
        layout=_layout(
            title,
            "y: to the thrower's left [m]",
            "x: along the throw [m]",
            xaxis={"autorange": "reversed"},
            yaxis={"scaleanchor": "x"},
        )
    )
    fig.add_trace(
        go.Scatter(
            x=table.loc[ok, "y_return_m"],
            y=table.loc[ok, "x_return_m"],
            mode="markers",
            name="catch points",
            marker={"size": 5, "opacity": 0.6},
        )
    )
    if ellipse is not None:
        a, b = ellipse.semi_axes_m
        angle = math.radians(ellipse.angle_deg)
        s = np.linspace(0.0, 2 * math.pi, 121)
        ex = ellipse.center_m[0] + a * np.cos(s) * math.cos(angle) - b * np.sin(s) * math.sin(angle)
        ey = ellipse.center_m[1] + a * np.cos(s) * math.sin(angle) + b * np.sin(s) * math.cos(angle)
        name = f"{ellipse.coverage:.0%} ellipse"
        fig.add_trace(go.Scatter(x=ey, y=ex, mode="lines", name=name))
    fig.add_trace(go.Scatter(x=[0], y=[0], mode="markers", name="thrower", marker={"size": 10}))
    return fig


def _cases_table(report: Report, table: pd.DataFrame, keys: list[str]) -> None:
    columns = ["case", *keys, "returned", "miss_distance_m", "flight_time_s", "error"]
    shown = table.head(MAX_LISTED)
    rows = [[_plain(v) for v in row] for row in shown[columns].itertuples(index=False)]
    more = f" (the first {MAX_LISTED} of {len(table):,})" if len(table) > MAX_LISTED else ""
    report.table(rows, columns, f"Cases{more}", table_id="boomsim-cases")


def sweep_report(result, *, metric: str = "miss_distance_m") -> Report:
    """The page of a :class:`~boomsim.studies.SweepResult`: ``metric`` over the grid, the
    cases, the base flight. Its JSON block has ``study``: kind, vary, cases (rows)."""
    table, keys = result.table, list(result.vary)
    report = Report(f"boomsim sweep: {len(table):,} cases over {', '.join(keys)}")
    fig = go.Figure(layout=_layout(f"{metric} over the sweep", keys[0], metric))
    if len(keys) == 1:
        fig.add_trace(go.Scatter(x=table[keys[0]], y=table[metric], mode="lines+markers"))
    else:
        for value, group in table.groupby(keys[1], sort=True):
            name = f"{keys[1]} = {value:g}" if isinstance(value, float) else f"{keys[1]} = {value}"
            fig.add_trace(
                go.Scatter(x=group[keys[0]], y=group[metric], mode="lines+markers", name=name)
            )
    report.heading("Sweep").figure(fig)
    _cases_table(report, table, keys)
    report.data["study"] = {
        "kind": "sweep",
        "vary": {k: list(v) for k, v in result.vary.items()},
        "n_cases": len(table),
        "cases": records(table),
    }
    report.heading("Base config flown")
    _nominal(report, result.base, "base config")
    return report


def montecarlo_report(result) -> Report:
    """The page of a :class:`~boomsim.studies.MonteCarloResult`: catch points and ellipse,
    percentiles, the nominal flight. Its JSON block has ``study``: ``result.to_dict()``."""
    report = Report(f"boomsim montecarlo: {counted(result.n, 'throw')}, seed {result.seed}")
    report.heading("Catch points").figure(
        _catch_figure(result.table, result.ellipse, "Where the returned throws came back")
    )
    pct = result.percentiles
    rows = [(key, *row) for key, row in zip(pct.index, pct.to_numpy().tolist(), strict=True)]
    report.table(rows, ("key", *pct.columns), "Percentiles", table_id="boomsim-percentiles")
    report.text(
        f"{result.n_returned:,} of {counted(result.n, 'throw')} returned, "
        f"{result.n_failed:,} failed; "
        "dispersed: " + ", ".join(f"{k} = {d.text()}" for k, d in result.disperse.items())
    )
    report.data["study"] = {"kind": "montecarlo", **result.to_dict()}
    report.heading("Nominal throw")
    _nominal(report, result.base, "nominal")
    return report


def assess_report(result) -> Report:
    """The page of an :class:`~boomsim.studies.assess.AssessResult`: the verdict, the throw
    found and its flight, the dispersed catch points. JSON block: ``assess``."""
    data = result.to_dict()
    report = Report(f"boomsim assess ({data['model']} model)")
    report.heading("Verdict").text(result.message)
    rows: list[tuple[Any, ...]] = []
    for key, value in data["throw"].items():
        rows.append((key, key_label(key), value))
        if key == "throw.launch_angle_deg":
            rows.append(("layover_deg", "layover, 90° − θ [°]", layover_deg(value)))
    keys: tuple[str, ...] = ("returned", "catch_radius_m", "catch_rate", "turned_back_rate")
    keys += ("miss_p50_m", "miss_p95_m", "max_range_m", "max_height_m", "flight_time_s", "n")
    keys += ("n_failed",)
    rows += [(k, key_label(k), data[k]) for k in keys]
    report.table(rows, ("key", "quantity", "value"), table_id="boomsim-assess")
    report.figure(
        _catch_figure(
            result.dispersion.table, result.dispersion.ellipse, "Catch points of the scatter"
        )
    )
    report.data["assess"] = data
    report.heading("The throw found")
    report.flights({"found throw": result.tuning.flight})
    return report


def fit_report(result) -> Report:
    """The page of a :class:`~boomsim.studies.FitResult`: measured and fitted tracks, the
    fitted values with error bars, the fitted flight and config. JSON block: ``fit``."""
    report = Report(f"boomsim fit ({result.config.model.name} model)")
    report.heading("Fit").text(result.message)
    rows = [
        (k, result.start.get(k), v, None if math.isinf(result.stderr[k]) else result.stderr[k])
        for k, v in result.fitted.items()
    ]
    report.table(rows, ("key", "start", "fitted", "± 1σ"), table_id="boomsim-fit")
    measured, path = result.track.positions_m, result.path_m
    fig = go.Figure(
        layout=_layout(
            "Measured and fitted (track frame, top view)",
            "x [m]",
            "y [m]",
            yaxis={"scaleanchor": "x"},
        )
    )
    fig.add_trace(go.Scatter(x=measured[:, 0], y=measured[:, 1], mode="markers", name="measured"))
    fig.add_trace(go.Scatter(x=path[:, 0], y=path[:, 1], mode="lines", name="fitted"))
    report.figure(fig)
    report.data["fit"] = result.to_dict()
    report.heading("The fitted flight (throw frame)")
    report.flights({"fitted": result.flight})
    return report
