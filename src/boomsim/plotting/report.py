"""One self-contained HTML report: figures, tables, the config as TOML, the version.

The page opens from a file, offline: plotly.js is inlined once in its ``<head>`` and every figure
is a ``<div>`` drawn by an inline script; nothing is fetched (no ``<script src>``, no
stylesheet, no font). User text (titles, labels, config descriptions, messages) is escaped.

The numbers behind the page are in one JSON block, ``<script type="application/json"
id="boomsim-data">``, for a program to read back (``version``, ``title`` and what each report
adds, e.g. ``summaries``: ``{label: Flight.summary()}``); each config is a ``<pre
class="boomsim-config" data-label="...">`` holding its TOML (:func:`boomsim.dump_toml`).

Used by ``--report FILE.html`` of ``boomsim fly``, ``compare``, ``assess``, ``fit``, ``sweep``
and ``montecarlo``, and by :meth:`boomsim.Flight.report`.
"""

from __future__ import annotations

import html
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import plotly.graph_objects as go
import plotly.io as pio
from plotly.offline import get_plotlyjs

from boomsim._format import THETA_LAYOVERS, layover_deg
from boomsim._html import HTML_SUFFIXES, html_table
from boomsim._io import atomic_file
from boomsim._version import __version__
from boomsim.config import Config, dump_toml
from boomsim.flight import SUMMARY_LABELS, Flight

__all__ = ["DATA_ID", "Report", "flight_figures", "flight_report"]

#: ``id`` of the report's JSON block.
DATA_ID = "boomsim-data"

_STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.4em; } h2 { font-size: 1.1em; margin-top: 1.6em; }
pre { background: #f6f6f6; padding: 0.8em; overflow-x: auto; font-size: 12px; }
footer { margin-top: 2em; font-size: 12px; color: #666; }
.boomsim-figure { margin: 0.5em 0; }
"""

#: plotly's options of every figure: no logo.
_PLOTLY_CONFIG = {"displaylogo": False, "responsive": True}


def _json_block(data: Mapping[str, Any]) -> str:
    """``data`` as JSON safe inside a ``<script>``: ``<``, ``>`` and ``&`` as \\u escapes."""
    text = json.dumps(data, indent=1, allow_nan=False, default=str)
    text = text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")
    return f'<script type="application/json" id="{DATA_ID}">{text}</script>'


class Report:
    """A report being built: add blocks in reading order, then :meth:`write` (or :meth:`html`).

    Parameters
    ----------
    title : str
        The page's title and heading (escaped).
    """

    def __init__(self, title: str) -> None:
        self.title = str(title)
        self.blocks: list[str] = []
        self.data: dict[str, Any] = {"version": __version__, "title": self.title}
        self._figures = 0
        self._configs = 0

    def heading(self, text: str) -> Report:
        """A section heading (escaped)."""
        self.blocks.append(f"<h2>{html.escape(str(text))}</h2>")
        return self

    def text(self, text: str) -> Report:
        """A paragraph of plain text (escaped)."""
        self.blocks.append(f"<p>{html.escape(str(text))}</p>")
        return self

    def figure(self, fig: go.Figure) -> Report:
        """A plotly figure, drawn by an inline script (plotly.js is in the page's head)."""
        self._figures += 1
        div = pio.to_html(
            fig,
            include_plotlyjs=False,
            full_html=False,
            config=_PLOTLY_CONFIG,
            div_id=f"boomsim-figure-{self._figures}",
        )
        self.blocks.append(f'<div class="boomsim-figure">{div}</div>')
        return self

    def table(
        self,
        rows: Sequence[Sequence[Any]],
        header: Sequence[str] | None = None,
        caption: str | None = None,
        table_id: str | None = None,
    ) -> Report:
        """A table (:func:`boomsim._html.html_table`: every cell escaped)."""
        self.blocks.append(html_table(rows, header, caption, table_id=table_id))
        return self

    def config(self, config: Config, label: str = "config") -> Report:
        """The config as TOML in a ``<pre class="boomsim-config">`` (escaped)."""
        self._configs += 1
        self.blocks.append(
            f'<pre class="boomsim-config" id="boomsim-config-{self._configs}" '
            f'data-label="{html.escape(str(label))}">{html.escape(dump_toml(config))}</pre>'
        )
        return self

    def flights(self, flights: Mapping[str, Flight], *, configs: bool = True) -> Report:
        """The flights' figures (:func:`flight_figures`), summary table and configs.

        Adds ``summaries`` (``{label: Flight.summary()}``) to :attr:`data`.
        """
        summaries = {label: f.summary() for label, f in flights.items()}
        self.data.setdefault("summaries", {}).update(summaries)
        for fig in flight_figures(flights):
            self.figure(fig)
        labels = list(summaries)
        keys = next(iter(summaries.values())).keys() if summaries else ()
        rows = []
        for key in keys:
            values = [summaries[label][key] for label in labels]
            rows.append((key, SUMMARY_LABELS.get(key, key), *values))
            if key in THETA_LAYOVERS:  # beside each θ, as the terminal's table (a thrower's trial)
                layovers = [layover_deg(v) if isinstance(v, float) else v for v in values]
                rows.append(("", f"{THETA_LAYOVERS[key]}, 90° − θ [°]", *layovers))
        header = ("key", "quantity", *labels)
        self.heading("Summary").table(rows, header, table_id="boomsim-summary")
        for label, flight in flights.items():
            self.text(f"{label}: {flight.message}")
        if configs:
            self.heading("Config (TOML)")
            for label, flight in flights.items():
                self.config(flight.config, label)
        return self

    def html(self) -> str:
        """The whole page: one HTML document, plotly.js inlined once."""
        title = html.escape(self.title)
        return "".join(
            [
                '<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">',
                f"<title>{title}</title><style>{_STYLE}</style>",
                f'<script type="text/javascript">{get_plotlyjs()}</script>',
                f"</head><body><h1>{title}</h1>",
                *self.blocks,
                _json_block(self.data),
                f"<footer>boomsim {html.escape(__version__)}</footer>",
                "</body></html>\n",
            ]
        )

    def write(self, path: str | Path) -> Path:
        """Write the page to ``path`` whole or not at all (:func:`boomsim._io.atomic_file`); its
        name must end in one of :data:`~boomsim._html.HTML_SUFFIXES`."""
        path = Path(path)
        if path.suffix.lower() not in HTML_SUFFIXES:
            raise ValueError(f"{path}: a report is an HTML file, its name ends in .html")
        text = self.html()
        with atomic_file(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
        return path


def _traces_layout(title: str, height: int = 480, **axes: Any) -> go.Layout:
    return go.Layout(
        title={"text": title, "font": {"size": 14}},
        height=height,
        margin={"l": 50, "r": 20, "t": 50, "b": 50},
        legend={"orientation": "h"},
        **axes,
    )


def flight_figures(flights: Mapping[str, Flight]) -> list[go.Figure]:
    """The 3D path, the top view and the layover (90° − θ) over time of each flight.

    Parameters
    ----------
    flights : mapping of str to Flight
        Label → flight; every figure draws one trace per flight (throw frame [m]).
    """
    path = go.Figure(
        layout=_traces_layout(
            "3D path (throw frame: x along the throw, y to the left, z up)",
            scene={
                "aspectmode": "data",
                "xaxis": {"title": {"text": "x [m]"}},
                "yaxis": {"title": {"text": "y [m]"}},
                "zaxis": {"title": {"text": "z [m]"}},
            },
            height=560,
        )
    )
    top = go.Figure(
        layout=_traces_layout(
            "Top view (thrower facing up the page)",
            xaxis={"title": {"text": "y: to the thrower's left [m]"}, "autorange": "reversed"},
            yaxis={"title": {"text": "x: along the throw [m]"}, "scaleanchor": "x"},
        )
    )
    layover = go.Figure(
        layout=_traces_layout(
            "Layover 90° − θ (disc from horizontal)",
            xaxis={"title": {"text": "time [s]"}},
            yaxis={"title": {"text": "layover 90° − θ [deg]"}},
        )
    )
    for label, flight in flights.items():
        s = flight.series
        name = str(label)
        path.add_trace(go.Scatter3d(x=s["x_m"], y=s["y_m"], z=s["z_m"], mode="lines", name=name))
        top.add_trace(go.Scatter(x=s["y_m"], y=s["x_m"], mode="lines", name=name))
        layover.add_trace(go.Scatter(x=s["t_s"], y=90.0 - s["theta_deg"], mode="lines", name=name))
    path.add_trace(
        go.Scatter3d(x=[0], y=[0], z=[0], mode="markers", name="thrower", marker={"size": 4})
    )
    top.add_trace(
        go.Scatter(x=[0], y=[0], mode="markers", name="thrower", marker={"symbol": "star"})
    )
    return [path, top, layover]


def flight_report(flights: Mapping[str, Flight], *, title: str = "boomsim flight") -> Report:
    """The report of one or more flights: figures, summary table, configs, version.

    Parameters
    ----------
    flights : mapping of str to Flight
        Label → flight (``{"paper": f1, "bet": f2}`` for a comparison).
    title : str
        The page's title (escaped).

    Returns
    -------
    Report
        Call :meth:`Report.write` to write it.
    """
    return Report(title).flights(flights)
