"""How far the pinned flights move between machines: the evidence for the pins' tolerances.

The last bits of a flight can differ from one machine to another, and a 6-DOF flight's adaptive
integrator amplifies them: a step accepted on one machine is rejected on another and the step
sequences part. This script measures that spread two ways, for every pinned flight of
``tests/_pins.py`` and every summary key:

* **emulated machines**: the same flights in fresh processes under other OpenBLAS kernels
  (``OPENBLAS_CORETYPE``), numpy without its AVX2 paths (``NPY_DISABLE_CPU_FEATURES=X86_V3``) and
  numba's baseline target (``NUMBA_CPU_NAME=generic``: no FMA, no AVX). After the BLAS-free
  inertia inverse and release attitude (docs/testing.md) the flights are bit-identical under all
  of them; what is left is a few ulp of post-processing;
* **last-bit perturbations**: the launch speed moved by k units in the last place (k = ±1, ±2,
  ±4, ±8), which stands for any machine whose rounding differs somewhere in the flight (another
  libm, another compiler).

``--write`` stores MARGIN × the largest deviation as ``tests/data/pin_tolerances.json``, which
the regression pins read (docs/testing.md gives the table). Run it after a physics change that
re-records the pins::

    .venv/bin/python scripts/measure_pin_sensitivity.py --write      # ~5 min on 2 cores
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))

import _pins

#: Emulated machines: label -> environment.
MACHINES = {
    "OPENBLAS_CORETYPE=SkylakeX": {"OPENBLAS_CORETYPE": "SkylakeX"},
    "OPENBLAS_CORETYPE=Haswell": {"OPENBLAS_CORETYPE": "Haswell"},
    "OPENBLAS_CORETYPE=Zen": {"OPENBLAS_CORETYPE": "Zen"},
    "OPENBLAS_CORETYPE=Prescott": {"OPENBLAS_CORETYPE": "Prescott"},
    "NPY_DISABLE_CPU_FEATURES=X86_V3": {"NPY_DISABLE_CPU_FEATURES": "X86_V3"},
    "NUMBA_CPU_NAME=generic": {"NUMBA_CPU_NAME": "generic"},
}
ULPS = (-8, -4, -2, -1, 1, 2, 4, 8)


def _fly_all(ulp: int = 0) -> dict[str, dict]:
    import warnings

    import boomsim

    base = boomsim.default_config()
    out = {}
    for name, changes in _pins.all_flights().items():
        config = boomsim.override(base, changes)
        if ulp:
            speed = config.throw.speed_mps
            config = boomsim.override(config, {"throw.speed_mps": speed + ulp * math.ulp(speed)})
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # the paper model ignoring the wind, etc.
            out[name] = boomsim.simulate(config).summary()
    return out


def _in_process(env_changes: dict[str, str]) -> dict[str, dict]:
    env = {**os.environ, **env_changes}
    done = subprocess.run(
        [sys.executable, __file__, "--child"], env=env, capture_output=True, text=True, check=True
    )
    return json.loads(done.stdout)


def _deviations(base: dict, other: dict, spread: dict) -> None:
    for case, summary in base.items():
        row = spread.setdefault(case, {})
        for key, value in summary.items():
            theirs = other[case][key]
            if isinstance(value, bool) or not isinstance(value, float):
                if value != theirs:
                    row[key] = "DIFFERS"
                continue
            if not (math.isfinite(value) and math.isfinite(theirs)):
                continue
            prev = row.get(key, 0.0)
            if prev != "DIFFERS":
                row[key] = max(prev, abs(theirs - value))


def _print(by_source: dict) -> None:
    for source, spread in by_source.items():
        print(f"\n## {source}: largest |deviation| from the host flight")
        for case, row in spread.items():
            cells = ", ".join(
                f"{k} {v}" if isinstance(v, str) else f"{k} {v:.2g}"
                for k, v in sorted(row.items())
                if v == "DIFFERS" or v > 0.0
            )
            print(f"{case}: {cells or 'bit-identical'}")


def _tolerances(by_source: dict) -> dict[str, dict[str, float]]:
    out: dict[str, dict[str, float]] = {}
    for spread in by_source.values():
        for case, row in spread.items():
            for key, value in row.items():
                if value == "DIFFERS":
                    raise SystemExit(f"{case}: {key} changes under a last-bit change: no pin")
                tol = out.setdefault(case, {})
                tol[key] = max(tol.get(key, 0.0), _pins.MARGIN * value)
    return {
        case: {k: float(f"{v:.3g}") for k, v in row.items() if v > 0} for case, row in out.items()
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--write", action="store_true", help="write tests/data/pin_tolerances.json")
    parser.add_argument("--json", help="also write the raw spreads to this file")
    args = parser.parse_args()
    if args.child:
        json.dump(_fly_all(), sys.stdout)
        return
    host = _in_process({})
    by_source: dict[str, dict] = {}
    for label, env in MACHINES.items():
        print(f"flying under {label} ...", file=sys.stderr)
        _deviations(host, _in_process(env), by_source.setdefault(label, {}))
    print("flying last-bit perturbations of the launch speed ...", file=sys.stderr)
    for ulp in ULPS:
        _deviations(host, _fly_all(ulp), by_source.setdefault("ulp perturbations", {}))
    _print(by_source)
    if args.json:
        Path(args.json).write_text(json.dumps(by_source, indent=1) + "\n")
    if args.write:
        record = {
            "about": "absolute tolerance per pinned flight and summary key: "
            f"{_pins.MARGIN:g} x the largest deviation measured by "
            "scripts/measure_pin_sensitivity.py (docs/testing.md)",
            "measured_on": _pins.fingerprint(),
            "tolerances": _tolerances(by_source),
        }
        _pins.TOLERANCES.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n")
        print(f"wrote {_pins.TOLERANCES}", file=sys.stderr)


if __name__ == "__main__":
    main()
