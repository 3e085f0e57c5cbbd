"""Pinned flights, and how far a pin may move on another machine (shared by the regression pins).

A record stored in the repository was made on one machine; on another, the last bits of a flight
may differ (another libm, another numpy SIMD path in the post-processing), and a 6-DOF flight's
adaptive steps amplify a last-bit change into millimetres and, for the angle at the catch,
degrees. So a stored record is compared here with a tolerance per flight and per key, measured by
``scripts/measure_pin_sensitivity.py``: the largest change that last-bit perturbations of the
launch speed and the emulated machines (other OpenBLAS kernels, numpy without AVX2, numba's
generic target) produce, times :data:`MARGIN`. docs/testing.md, "Reproducibility across
machines", gives the table and the argument.

Bit-for-bit comparison is for one machine (a refactor): ``tests/regression/test_frozen.py``
compares with a local snapshot whose :func:`fingerprint` matches the host.
"""

from __future__ import annotations

import json
import math
import platform
from pathlib import Path

DATA = Path(__file__).resolve().parent / "data"
TOLERANCES = DATA / "pin_tolerances.json"

#: Tolerance = MARGIN × the largest measured deviation (docs/testing.md).
MARGIN = 4.0
#: Floor of every float tolerance, relative to the value: the post-processing's own rounding
#: (numpy's SIMD paths differ by a few ulp), far below anything physical.
REL_FLOOR = 1e-12

#: Summary keys that are not floats: equal or the pin fails.
EXACT_KEYS = ("returned", "end_reason", "model")


def frozen_flights() -> dict[str, dict]:
    """The single flights of ``tests/data/frozen/frozen.json`` (name -> config changes)."""
    from boomsim.presets import returning_throw

    return {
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
        "bet-default-untrimmed": {
            "model.name": "bet",
            "model.trim": False,
            "solver.max_time_s": 2.0,
        },
    }


def preset_flights() -> dict[str, dict]:
    """The flights of ``tests/data/preset_summaries_before.json`` (key -> config changes)."""
    from boomsim.presets import RETURNING_THROWS, presets, returning_throw

    cases = {}
    for name in presets():
        for model in ("paper", "bet"):
            cases[f"{name}|cli-preset|{model}"] = {"boomerang.preset": name, "model.name": model}
    for name in RETURNING_THROWS:
        cases[f"{name}|returning_throw|bet"] = returning_throw(name)
    return cases


def all_flights() -> dict[str, dict]:
    """Every pinned flight of the repository's records."""
    return {**frozen_flights(), **preset_flights()}


def load_tolerances() -> dict[str, dict[str, float]]:
    """Case -> summary key -> absolute tolerance (``tests/data/pin_tolerances.json``)."""
    return json.loads(TOLERANCES.read_text())["tolerances"]


def summary_mismatches(
    actual: dict, pinned: dict, tolerances: dict[str, float] | None
) -> list[str]:
    """Keys where ``actual`` is farther from ``pinned`` than the case's tolerance allows.

    Parameters
    ----------
    actual, pinned : dict
        Flight summaries (``Flight.summary()``), floats or the record's decoded floats.
    tolerances : dict or None
        Key -> absolute tolerance for this case; None compares every float to the relative
        floor only.

    Returns
    -------
    list of str
        One line per failing key: the key, both values, the difference and the tolerance.
    """
    tolerances = tolerances or {}
    lines = []
    if set(actual) != set(pinned):
        lines.append(f"keys differ: {sorted(set(actual) ^ set(pinned))}")
    for key in sorted(set(actual) & set(pinned)):
        mine, theirs = actual[key], pinned[key]
        floats = isinstance(mine, float) and isinstance(theirs, float)
        if key in EXACT_KEYS or not floats:
            if mine != theirs:
                lines.append(f"{key}: {mine!r} != pinned {theirs!r}")
            continue
        if math.isnan(mine) and math.isnan(theirs):
            continue
        if not (math.isfinite(mine) and math.isfinite(theirs)):
            if mine != theirs:
                lines.append(f"{key}: {mine!r} != pinned {theirs!r}")
            continue
        tol = max(tolerances.get(key, 0.0), REL_FLOOR * max(1.0, abs(theirs)))
        if abs(mine - theirs) > tol:
            lines.append(
                f"{key}: {mine!r} vs pinned {theirs!r} (|Δ| = {abs(mine - theirs):.3g} > {tol:.3g})"
            )
    return lines


def fingerprint() -> dict[str, str]:
    """What decides a flight's last bits on this machine: bit-for-bit only where all are equal."""
    import llvmlite.binding as llvm
    import numba
    import numpy as np
    import scipy

    from boomsim._version import __version__

    try:
        features = llvm.get_host_cpu_features().flatten()
    except RuntimeError:  # some hosts do not report features
        features = ""
    import os

    blas = np.show_config(mode="dicts").get("Build Dependencies", {}).get("blas", {})
    # what the environment can change (the emulated machines of docs/testing.md)
    chosen = {
        name: os.environ.get(name, "")
        for name in ("NUMBA_CPU_NAME", "NUMBA_CPU_FEATURES", "OPENBLAS_CORETYPE")
    }
    chosen["NPY_DISABLE_CPU_FEATURES"] = os.environ.get("NPY_DISABLE_CPU_FEATURES", "")
    return {
        **chosen,
        "boomsim": __version__,
        "python": platform.python_version(),
        "libc": " ".join(platform.libc_ver()),
        "machine": platform.machine(),
        "cpu": llvm.get_host_cpu_name(),
        "cpu_features": features,
        "numpy": np.__version__,
        "numba": numba.__version__,
        "llvm": repr(llvm.llvm_version_info),
        "scipy": scipy.__version__,
        "blas": f"{blas.get('name', '?')} {blas.get('version', '?')}",
    }
