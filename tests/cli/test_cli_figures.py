"""`boomsim figures`: files written where asked, bad input rejected with one clear line."""

import numpy as np
import pandas as pd
from typer.testing import CliRunner

from boomsim.cli import app

runner = CliRunner()


def test_figures_writes_png_and_csv(tmp_path):
    result = runner.invoke(app, ["figures", "--out", str(tmp_path), "--only", "13,17"])
    assert result.exit_code == 0, result.output
    for number in (13, 17):
        assert (tmp_path / f"fig{number}.png").stat().st_size > 10_000
    table = pd.read_csv(tmp_path / "fig13.csv")
    assert set(table.columns) == {"chi", "k", "form", "cl0"}
    assert table.chi.max() >= 3.0  # the χ > 1 branch shows
    fig17 = pd.read_csv(tmp_path / "fig17.csv")
    assert "mean_abs_pct" in fig17.columns
    # no inf in the table (a researcher's trial): where k = +1 gives 0 (the rolling moment at
    # χ = 0, Vassberg's C_MX0 = χ/3) the share is undefined, an empty cell
    values = fig17.drop(columns="chi").to_numpy()
    assert not np.isinf(values).any()
    at_rest = fig17[fig17.chi == 0.0].iloc[0]
    assert np.isnan(at_rest.cmx0_pct) and at_rest.cl0_pct == -100.0
    # the files are named on stderr, as by every command (README: stdout is for results)
    assert result.stdout == ""
    assert f"wrote: {tmp_path / 'fig13.png'}, {tmp_path / 'fig13.csv'}" in result.stderr


def test_unknown_figure_is_one_clear_error(tmp_path):
    result = runner.invoke(app, ["figures", "--out", str(tmp_path), "--only", "99"])
    assert result.exit_code == 2
    assert "no figure 99" in result.output
    assert isinstance(result.exception, SystemExit)  # a clean exit, not an escaped exception
