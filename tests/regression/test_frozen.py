"""Frozen numbers: the summaries of a fixed set of flights, studies and figure tables.

This is a **regression pin**, not a physics oracle: the recorded values are what the code produced
before the restructure of issue 11 (one package per flight model). Every float is compared bit
for bit (stored as ``float.hex``), so a reorganisation of the code that changes any number, even
in the last bit, fails here. Refresh the record only for an intended change of the numbers:
``python tests/regression/test_frozen.py`` rewrites ``tests/data/frozen/frozen.json``.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import boomsim
from boomsim.presets import returning_throw

RECORD = Path(__file__).resolve().parents[1] / "data" / "frozen" / "frozen.json"

#: Single flights: name -> dotted-key changes of the default config.
FLIGHTS: dict[str, dict] = {
    "paper-default": {},
    "paper-untrimmed": {"model.trim": False},
    "paper-left-wind": {"throw.handedness": "left", "air.wind_mps": (1.5, -0.5, 0.0)},
    "paper-preset-v120": {"boomerang.preset": "paper-v120"},
    "paper-nodrag-my0": {"model.drag": False, "model.pitching_moment_scale": 0.0},
    "bet-v120-return": returning_throw("paper-v120"),
    "bet-azuma-return": returning_throw("azuma-120"),
    "bet-v120-left-wind": {
        **returning_throw("paper-v120"),
        "throw.handedness": "left",
        "air.wind_mps": (0.0, 1.0, 0.0),
        "solver.max_time_s": 3.0,
    },
    "bet-default-untrimmed": {"model.name": "bet", "model.trim": False, "solver.max_time_s": 2.0},
}

FIGURES = (13, 22)


def _encode(value):
    """JSON-safe, bit-exact form of a summary value."""
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value).hex() if math.isfinite(value) else repr(float(value))
    if isinstance(value, (list, tuple)):
        return [_encode(v) for v in value]
    return repr(value)


def _table(frame) -> dict:
    return {col: [_encode(v) for v in frame[col].tolist()] for col in frame.columns}


def _flights() -> dict:
    base = boomsim.default_config()
    record = {}
    for name, changes in FLIGHTS.items():
        flight = boomsim.simulate(boomsim.override(base, changes))
        summary = {k: _encode(v) for k, v in flight.summary().items()}
        series = hashlib.sha256(np.ascontiguousarray(flight.state, dtype=float).tobytes())
        record[name] = {
            "summary": summary,
            "status": flight.status,
            "message": flight.message,
            "state_sha256": series.hexdigest(),
        }
    return record


def _studies() -> dict:
    from boomsim.studies import montecarlo, sweep

    base = boomsim.default_config()
    swept = sweep(
        base,
        {"throw.speed_mps": [18.0, 22.0], "throw.spin_hz": [9.0, 11.0]},
        backend="serial",
    )
    mc = montecarlo(
        base,
        {"throw.speed_mps": "normal(20, 1)", "throw.launch_angle_deg": "uniform(70, 80)"},
        n=6,
        seed=3,
        backend="serial",
    )
    return {"sweep": _table(swept.to_pandas()), "montecarlo": _table(mc.to_pandas())}


def _figures(out_dir: Path) -> dict:
    from typer.testing import CliRunner

    from boomsim.cli import app

    only = ",".join(str(n) for n in FIGURES)
    result = CliRunner().invoke(app, ["figures", "--out", str(out_dir), "--only", only])
    assert result.exit_code == 0, result.output
    return {
        str(n): hashlib.sha256((out_dir / f"fig{n}.csv").read_bytes()).hexdigest() for n in FIGURES
    }


def compute(out_dir: Path) -> dict:
    """Everything the record holds, computed by the code as it is now."""
    return {"flights": _flights(), "studies": _studies(), "figures": _figures(out_dir)}


@pytest.fixture(scope="module")
def frozen(tmp_path_factory):
    return compute(tmp_path_factory.mktemp("frozen"))


@pytest.fixture(scope="module")
def record():
    return json.loads(RECORD.read_text())


@pytest.mark.parametrize("name", list(FLIGHTS))
def test_flight_summary_is_bit_identical(frozen, record, name):
    assert frozen["flights"][name] == record["flights"][name]


@pytest.mark.parametrize("study", ["sweep", "montecarlo"])
def test_study_table_is_bit_identical(frozen, record, study):
    assert frozen["studies"][study] == record["studies"][study]


@pytest.mark.parametrize("number", [str(n) for n in FIGURES])
def test_figure_csv_is_bit_identical(frozen, record, number):
    assert frozen["figures"][number] == record["figures"][number]


if __name__ == "__main__":  # rewrite the record (only for an intended change of the numbers)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        data = compute(Path(tmp))
    RECORD.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    print(f"wrote {RECORD}", file=sys.stderr)
