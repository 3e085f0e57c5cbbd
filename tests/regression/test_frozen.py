"""Frozen numbers: the summaries of a fixed set of flights, studies and figure tables.

This is a **regression pin**, not a physics oracle: the record holds what the code produced when
it was last re-recorded on purpose (every float as ``float.hex``). Two comparisons:

* **the record in the repository** (``tests/data/frozen/frozen.json`` and the figure tables
  ``fig13.csv``, ``fig22.csv`` beside it), on any machine, with the
  tolerances of ``tests/_pins.py``: per flight and key, 4 × the largest change that last-bit
  perturbations and emulated machines produce (``scripts/measure_pin_sensitivity.py``;
  docs/testing.md, "Reproducibility across machines"). Status, end reason and ``returned`` are
  compared exactly;
* **a local snapshot** (``tests/data/frozen/local.json``, not in git), bit for bit, flight time
  series included, when its machine fingerprint is this host's: the check for a refactor that
  must not change a single bit. Write it before the refactor::

      .venv/bin/python tests/regression/test_frozen.py --local

Refresh the repository's record only for an intended change of the numbers (it also writes the
local snapshot): ``.venv/bin/python tests/regression/test_frozen.py``.
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

if __name__ == "__main__":  # run as a script: the shared helpers live one folder up
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import _pins
import boomsim

RECORD = _pins.DATA / "frozen" / "frozen.json"
LOCAL = _pins.DATA / "frozen" / "local.json"

#: Single flights: name -> dotted-key changes of the default config.
FLIGHTS = _pins.frozen_flights()

FIGURES = (13, 22)

#: The studies' rows are paper-model flights near the default throw: they are held to the
#: default paper flight's tolerances (``paper-default`` in ``tests/data/pin_tolerances.json``).
#: Measured for these rows (the four sweep rows' launch speeds moved by ±1 to ±8 units in the last
#: place, a test review of 2026-12-25): the worst key uses a third of its allowance
#: (``max_misalignment_deg`` 4.5e-12 of 1.32e-11), the keys without an entry a sixth of the 1e-12
#: relative floor (``miss_distance_m``, ``y_return_m``).
STUDY_CASE = "paper-default"

#: Figure tables are quadratures of the averaged coefficients (no integration in time): the
#: emulated machines leave them bit-identical; the floor covers a libm's last bits.
FIGURE_RTOL = 1e-12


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


def _decode(value):
    """Inverse of :func:`_encode` for floats (hex or ``'nan'``/``'inf'`` reprs)."""
    if isinstance(value, str):
        if value in ("nan", "inf", "-inf"):
            return float(value)
        try:
            return float.fromhex(value)
        except ValueError:
            return value
    if isinstance(value, list):
        return [_decode(v) for v in value]
    return value


def _table(frame) -> dict:
    return {col: [_encode(v) for v in frame[col].tolist()] for col in frame.columns}


def _flights(*, local: bool) -> dict:
    base = boomsim.default_config()
    record = {}
    for name, changes in FLIGHTS.items():
        flight = boomsim.simulate(boomsim.override(base, changes))
        entry = {"summary": {k: _encode(v) for k, v in flight.summary().items()}}
        entry["status"] = flight.status
        if local:  # the message prints rounded numbers; the series is every bit
            entry["message"] = flight.message
            series = np.ascontiguousarray(flight.state, dtype=float).tobytes()
            entry["state_sha256"] = hashlib.sha256(series).hexdigest()
        record[name] = entry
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


def _csv_rows(text: str) -> list[list]:
    """The cells of a figure table, numbers as floats."""

    def cell(value: str):
        try:
            return float(value)
        except ValueError:
            return value

    return [[cell(c) for c in row] for row in csv.reader(text.splitlines())]


def _figures(out_dir: Path) -> dict:
    """Figure number -> the text of its CSV (pandas writes floats with ``repr``: exact)."""
    from typer.testing import CliRunner

    from boomsim.cli import app

    only = ",".join(str(n) for n in FIGURES)
    result = CliRunner().invoke(app, ["figures", "--out", str(out_dir), "--only", only])
    assert result.exit_code == 0, result.output
    return {str(n): (out_dir / f"fig{n}.csv").read_text() for n in FIGURES}


def compute(out_dir: Path, *, local: bool = False) -> dict:
    """Everything the record holds, computed by the code as it is now."""
    data = {"flights": _flights(local=local), "studies": _studies()}
    figures = _figures(out_dir)
    if local:
        data["fingerprint"] = _pins.fingerprint()
        data["figures"] = {n: hashlib.sha256(t.encode()).hexdigest() for n, t in figures.items()}
    else:
        data["figures"] = figures
    return data


@pytest.fixture(scope="module")
def frozen(tmp_path_factory):
    out_dir = tmp_path_factory.mktemp("frozen")
    data = compute(out_dir, local=True)
    data["figure_tables"] = {str(n): (out_dir / f"fig{n}.csv").read_text() for n in FIGURES}
    return data


@pytest.fixture(scope="module")
def record():
    return json.loads(RECORD.read_text())


@pytest.fixture(scope="module")
def tolerances():
    return _pins.load_tolerances()


def _summary(entry: dict) -> dict:
    return {k: _decode(v) for k, v in entry["summary"].items()}


@pytest.mark.parametrize("name", list(FLIGHTS))
def test_flight_summary_matches_record(frozen, record, tolerances, name):
    mine, pinned = frozen["flights"][name], record["flights"][name]
    assert mine["status"] == pinned["status"]
    bad = _pins.summary_mismatches(_summary(mine), _summary(pinned), tolerances.get(name))
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("study", ["sweep", "montecarlo"])
def test_study_table_matches_record(frozen, record, tolerances, study):
    mine, pinned = frozen["studies"][study], record["studies"][study]
    assert sorted(mine) == sorted(pinned)
    tol = tolerances.get(STUDY_CASE, {})
    rows = len(pinned["case"])
    bad = []
    for row in range(rows):
        a = {k: _decode(v[row]) for k, v in mine.items()}
        b = {k: _decode(v[row]) for k, v in pinned.items()}
        bad += [f"row {row}: {line}" for line in _pins.summary_mismatches(a, b, tol)]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("number", [str(n) for n in FIGURES])
def test_figure_table_matches_record(frozen, number):
    mine = _csv_rows(frozen["figure_tables"][number])
    pinned = _csv_rows((RECORD.parent / f"fig{number}.csv").read_text())
    assert len(mine) == len(pinned) and mine[0] == pinned[0]  # the header
    bad = []
    for row, (a_row, b_row) in enumerate(zip(mine[1:], pinned[1:], strict=True), start=2):
        for col, a, b in zip(mine[0], a_row, b_row, strict=True):
            floats = isinstance(a, float) and isinstance(b, float)
            if floats and (a == b or math.isclose(a, b, rel_tol=FIGURE_RTOL)):
                continue
            if not floats and a == b:
                continue
            if floats and math.isnan(a) and math.isnan(b):
                continue
            bad.append(f"line {row}, {col}: {a!r} vs pinned {b!r}")
    assert not bad, "\n".join(bad[:20])


def test_bit_identical_to_the_local_snapshot(frozen):
    """On the machine that wrote ``local.json``: every bit, flight series included."""
    if not LOCAL.exists():
        pytest.skip("no local snapshot: python tests/regression/test_frozen.py --local")
    snapshot = json.loads(LOCAL.read_text())
    if snapshot.get("fingerprint") != frozen["fingerprint"]:
        pytest.skip("the local snapshot was written on another machine or software stack")
    assert {k: v for k, v in frozen.items() if k != "figure_tables"} == snapshot


if __name__ == "__main__":  # rewrite the record (only for an intended change of the numbers)
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        data = compute(Path(tmp), local=True)
        tables = {str(n): (Path(tmp) / f"fig{n}.csv").read_text() for n in FIGURES}
    LOCAL.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
    print(f"wrote {LOCAL}", file=sys.stderr)
    if "--local" not in sys.argv[1:]:
        del data["fingerprint"], data["figures"]
        for entry in data["flights"].values():
            del entry["message"], entry["state_sha256"]
        RECORD.write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")
        for number, text in tables.items():
            (RECORD.parent / f"fig{number}.csv").write_text(text)
        print(f"wrote {RECORD} and the figure tables beside it", file=sys.stderr)
