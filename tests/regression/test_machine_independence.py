"""A 6-DOF flight is the same to the last bit whichever BLAS kernel, numpy SIMD path or numba
target the machine gives it (an invariant, not a pin).

Oracle: the host's own flight. Each variant flies the known return of the V120 in a fresh
process under an environment that makes this host compute as another machine would:
``OPENBLAS_CORETYPE`` picks the kernels OpenBLAS would pick on another CPU (before the inertia
inverse and the release attitude stopped calling BLAS, the Skylake-X kernels moved the V120's
catch by centimetres and its catch angle by 1.9°: the failure of ``make test`` on AMD Zen 5),
``NPY_DISABLE_CPU_FEATURES`` switches numpy's AVX2 paths off, and ``NUMBA_CPU_NAME=generic``
compiles the kernels for baseline x86-64 (no FMA, no AVX; ``fastmath`` is off, so LLVM never
contracts or reorders a float operation and the target changes no result). docs/testing.md,
"Reproducibility across machines".
"""

from __future__ import annotations

import hashlib
import os
import platform
import subprocess
import sys

import numpy as np
import pytest

import boomsim
from boomsim.presets import returning_throw

CHILD = """
import hashlib, sys
import numpy as np
import boomsim
from boomsim.presets import returning_throw
flight = boomsim.simulate(boomsim.override(boomsim.default_config(), returning_throw("paper-v120")))
print(hashlib.sha256(np.ascontiguousarray(flight.state, dtype=float).tobytes()).hexdigest())
"""


def _cpu_flags() -> set[str]:
    try:
        with open("/proc/cpuinfo") as fh:
            for line in fh:
                if line.startswith("flags"):
                    return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


def _variants() -> dict[str, dict[str, str]]:
    """Environments this host can run (a kernel needs its instructions)."""
    if platform.machine() not in ("x86_64", "AMD64"):
        return {}
    flags = _cpu_flags()
    out = {"OPENBLAS_CORETYPE=Prescott": {"OPENBLAS_CORETYPE": "Prescott"}}
    if {"avx2", "fma"} <= flags:
        out["OPENBLAS_CORETYPE=Haswell"] = {"OPENBLAS_CORETYPE": "Haswell"}
        out["OPENBLAS_CORETYPE=Zen"] = {"OPENBLAS_CORETYPE": "Zen"}
    if {"avx512f", "avx512dq", "avx512bw", "avx512vl"} <= flags:
        out["OPENBLAS_CORETYPE=SkylakeX"] = {"OPENBLAS_CORETYPE": "SkylakeX"}
    from numpy._core._multiarray_umath import __cpu_dispatch__

    if "X86_V3" in __cpu_dispatch__:
        out["NPY_DISABLE_CPU_FEATURES=X86_V3"] = {"NPY_DISABLE_CPU_FEATURES": "X86_V3"}
    out["NUMBA_CPU_NAME=generic"] = {"NUMBA_CPU_NAME": "generic"}
    return out


VARIANTS = _variants()


@pytest.fixture(scope="module")
def host_digest() -> str:
    flight = boomsim.simulate(
        boomsim.override(boomsim.default_config(), returning_throw("paper-v120"))
    )
    return hashlib.sha256(np.ascontiguousarray(flight.state, dtype=float).tobytes()).hexdigest()


@pytest.mark.slow
@pytest.mark.skipif(not VARIANTS, reason="the emulated machines are x86-64 environments")
@pytest.mark.parametrize("label", list(VARIANTS))
def test_flight_is_bit_identical_under_another_machines_kernels(host_digest, label):
    env = {**os.environ, **VARIANTS[label]}
    done = subprocess.run(
        [sys.executable, "-c", CHILD], env=env, capture_output=True, text=True, timeout=600
    )
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.split()[-1] == host_digest, label
