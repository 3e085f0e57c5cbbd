"""``--report FILE.html`` and the notebook views (issue 23, items 2 and 3).

Oracles: the run's own outputs. A report's JSON block must hold exactly the numbers the same run
printed or saved (``flight.json``, ``--json`` on stdout, the result's ``to_dict()``), its TOML
must parse back (tomllib) to the config flown, and the page must reference nothing outside
itself: no ``<script src>``, no stylesheet or image by URL (plotly.js is inlined). That the page
fetches nothing when opened is checked in a real browser by tests/web/test_report_browser.py.
"""

from __future__ import annotations

import html
import json
import re
import tomllib
from html.parser import HTMLParser
from pathlib import Path

import pytest
from typer.testing import CliRunner

import boomsim
from boomsim._format import number
from boomsim.cli import app
from boomsim.config import config_from_dict
from boomsim.plotting.report import DATA_ID, Report, flight_report
from boomsim.studies import montecarlo

runner = CliRunner()
TRACK = Path(__file__).resolve().parent.parent / "examples" / "tracks" / "paper_ground.csv"
HOSTILE = '<script>alert("x")</script> & </pre><b>'


class _Page(HTMLParser):
    """The tags of a page that could fetch something (the inlined scripts' text is data)."""

    def __init__(self) -> None:
        super().__init__()
        self.fetches: list[str] = []
        self.scripts = 0
        self.styles: list[str] = []
        self._in_style = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "script":
            self.scripts += 1
        for name in ("src", "href", "data", "poster", "srcset"):
            if attrs.get(name) and tag not in ("a",):
                self.fetches.append(f"<{tag} {name}={attrs[name]!r}>")
        self._in_style = tag == "style"

    def handle_endtag(self, tag):
        self._in_style = False

    def handle_data(self, data):
        if self._in_style:
            self.styles.append(data)


def read_report(path: Path) -> tuple[str, dict, list[tuple[str, str]]]:
    """The page's text, its JSON block and its configs as ``(label, TOML)``."""
    text = path.read_text(encoding="utf-8")
    block = re.search(rf'<script type="application/json" id="{DATA_ID}">(.*?)</script>', text, re.S)
    assert block is not None
    configs = re.findall(
        r'<pre class="boomsim-config" id="[^"]*" data-label="([^"]*)">(.*?)</pre>', text, re.S
    )
    return (
        text,
        json.loads(block.group(1)),
        [(html.unescape(a), html.unescape(b)) for a, b in configs],
    )


def assert_self_contained(text: str) -> None:
    page = _Page()
    page.feed(text)
    assert page.fetches == []
    assert not any(re.search(r"url\(|@import", css) for css in page.styles)
    assert text.count("<script") == page.scripts
    # plotly.js exactly once, however many figures
    assert text.count("Plotly.newPlot") >= 1
    assert len(re.findall(r"\* plotly\.js v\d", text)) == 1


def assert_config(configs, label, config) -> None:
    tomls = dict(configs)
    assert config_from_dict(tomllib.loads(tomls[label])).to_dict() == config.to_dict()


def test_fly_report_holds_the_runs_summary_config_and_version(tmp_path):
    page = tmp_path / "out" / "flight.html"
    args = ["fly", "--no-plots", "--out", str(tmp_path / "out"), "--report", str(page)]
    result = runner.invoke(app, args)
    assert result.exit_code == 0, result.output
    text, data, configs = read_report(page)
    saved = json.loads((tmp_path / "out" / "flight.json").read_text())
    assert data["summaries"] == {"flight": saved["summary"]}
    assert data["version"] == boomsim.__version__ and f"boomsim {boomsim.__version__}" in text
    assert_config(configs, "flight", config_from_dict(saved["config"]))
    assert_self_contained(text)
    assert text.count('class="plotly-graph-div"') == 3  # 3D path, top view, layover
    assert "Layover 90" in text  # the layover figure (plotly writes ° as \\u00b0)
    assert str(page) in result.output
    # the summary table's layover beside each θ, as the terminal's (a thrower's trial)
    launch = number(90.0 - saved["summary"]["theta_launch_deg"])
    assert re.search(rf"layover at launch, 90° − θ \[°\]</td><td[^>]*>{re.escape(launch)}<", text)
    assert "layover at the end, 90° − θ [°]" in text


def test_report_escapes_user_text(tmp_path):
    config = boomsim.override(boomsim.default_config(), {"boomerang.description": HOSTILE})
    flight = boomsim.simulate(config)
    path = flight_report({HOSTILE: flight}, title=HOSTILE).write(tmp_path / "r.html")
    text, data, configs = read_report(path)
    assert HOSTILE not in text and html.escape(HOSTILE) in text
    assert data["title"] == HOSTILE and data["summaries"][HOSTILE] == flight.summary()
    assert_config(configs, HOSTILE, config)
    view = flight._repr_html_()
    assert HOSTILE not in view and "<svg" in view and 'data-key="miss_distance_m"' in view


def test_a_bad_report_name_is_refused_before_flying(tmp_path):
    result = runner.invoke(app, ["fly", "--report", str(tmp_path / "r.png")])
    assert result.exit_code == 2 and "ends in .html" in result.output
    assert not list(tmp_path.iterdir())


def test_compare_report_has_both_models(tmp_path):
    page = tmp_path / "compare.html"
    result = runner.invoke(
        app, ["compare", "--out", str(tmp_path), "--json", "--report", str(page)]
    )
    assert result.exit_code == 0, result.output
    text, data, configs = read_report(page)
    assert data["summaries"] == json.loads(result.stdout)
    assert [label for label, _ in configs] == ["paper", "bet"]
    assert_self_contained(text)


def test_sweep_report_lists_the_cases_and_flies_the_base(tmp_path):
    page = tmp_path / "sweep.html"
    args = ["sweep", "--vary", "throw.speed_mps=19,21", "--out", str(tmp_path / "s.csv")]
    result = runner.invoke(app, [*args, "--report", str(page), "--no-progress", "--json"])
    assert result.exit_code == 0, result.output
    text, data, configs = read_report(page)
    import pandas as pd

    assert data["study"]["n_cases"] == 2 and data["study"]["vary"] == {"throw.speed_mps": [19, 21]}
    table = pd.read_csv(tmp_path / "s.csv")
    assert [c["miss_distance_m"] for c in data["study"]["cases"]] == pytest.approx(
        table["miss_distance_m"].tolist(), rel=1e-12
    )
    base = boomsim.default_config()
    assert data["summaries"]["base config"] == boomsim.simulate(base).summary()
    assert_config(configs, "base config", base)
    assert_self_contained(text)


@pytest.fixture(scope="module")
def mc():
    return montecarlo(
        boomsim.default_config(),
        {"throw.speed_mps": "normal(20, 1)"},
        n=6,
        seed=2,
        backend="serial",
    )


def test_montecarlo_report_and_view(mc, tmp_path):
    text, data, _ = read_report(mc.report(tmp_path / "mc.html"))
    assert data["study"] == {"kind": "montecarlo", **json.loads(json.dumps(mc.to_dict()))}
    assert 'id="boomsim-percentiles"' in text
    assert_self_contained(text)
    view = mc._repr_html_()
    assert "MonteCarloResult" in view and "normal(20.0, 1.0)" in view and "p95" in view


def test_sweep_view():
    result = boomsim.studies.sweep(
        boomsim.default_config(), {"throw.spin_hz": [9.0, 10.0, 11.0]}, backend="serial"
    )
    view = result._repr_html_()
    assert "SweepResult" in view and "9, 10, 11" in view and 'data-key="cases"' in view


def test_fit_report_holds_the_fit(tmp_path):
    page = tmp_path / "fit.html"
    args = ["fit", str(TRACK), "--out", str(tmp_path), "--no-plots", "--json"]
    result = runner.invoke(app, [*args, "--report", str(page)])
    assert result.exit_code == 0, result.output
    text, data, configs = read_report(page)
    assert data["fit"] == json.loads(result.stdout)
    fitted = boomsim.load_config(tmp_path / "fitted.toml")
    assert_config(configs, "fitted", fitted)
    assert 'id="boomsim-fit"' in text
    assert_self_contained(text)


def test_assess_report_and_view(tmp_path):
    from boomsim.studies.assess import assess

    result = assess(boomsim.default_config(), n=4, max_flights=40, backend="serial")
    text, data, configs = read_report(result.report(tmp_path / "assess.html"))
    assert data["assess"] == json.loads(json.dumps(result.to_dict()))
    assert data["summaries"]["found throw"] == result.tuning.flight.summary()
    assert_config(configs, "found throw", result.tuning.config)
    assert_self_contained(text)
    view = result._repr_html_()
    assert "AssessResult" in view and html.escape(result.message) in view


def test_fit_view():
    from boomsim.studies.fit import fit
    from boomsim.studies.track import load_track

    result = fit(load_track(TRACK), boomsim.default_config(), ["throw.speed_mps"])
    view = result._repr_html_()
    assert "FitResult" in view and 'data-key="throw.speed_mps"' in view


def test_report_builder_parts():
    page = Report("t").heading("h").text("a < b").table([("k", 1.5)], ("key", "v")).html()
    assert "<p>a &lt; b</p>" in page and 'data-key="k"' in page and "1.5" in page


@pytest.mark.parametrize("name", ["r.txt", "r.json", "r"])
def test_a_report_is_written_only_to_an_html_name(tmp_path, name):
    """``flight.report("r.txt")`` wrote HTML into a text file (the researcher's trial of
    2026-12-25); the CLI's --report already refused it."""
    flight = boomsim.simulate(boomsim.default_config())
    with pytest.raises(ValueError, match=r"a report is an HTML file, its name ends in \.html"):
        flight.report(tmp_path / name)
    assert list(tmp_path.iterdir()) == []


def test_tune_view():
    """TuneResult had a summary but no notebook view (the researcher's trial)."""
    from boomsim.studies.tune import tune

    result = tune(boomsim.default_config(), ["throw.speed_mps"], max_flights=20)
    view = result._repr_html_()
    assert "TuneResult (paper model)" in view and 'data-key="throw.speed_mps"' in view
    assert html.escape(result.message) in view and 'data-key="max_height_m"' in view
    speed = result.values["throw.speed_mps"]
    assert number(speed) in view and "10 … 35" in view  # tuned value and Table 1's bounds
