"""Running boomsim on a hostile input without letting it hurt the test run (issue 19, part 2).

The command runs in a child process with a wall-clock timeout and an address-space cap
(``RLIMIT_AS``), so that a regression — an input that makes boomsim read forever or grow to
gigabytes — fails the test in seconds instead of taking the machine with it.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

#: Address space a hostile run may reach [bytes]: boomsim with numpy, shapely and numba loaded
#: needs well under 1.5 GB of it.
MEMORY_CAP_BYTES = 3 * 1024**3
#: A generous guard against a hang, not a timing assertion [s].
TIMEOUT_S = 120.0

_BOOMSIM = Path(sys.executable).with_name("boomsim")


def _cap_memory() -> None:  # runs in the child, before boomsim starts
    import resource

    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_CAP_BYTES, MEMORY_CAP_BYTES))


def run_cli(*args: str, cwd: Path, timeout_s: float = TIMEOUT_S) -> subprocess.CompletedProcess:
    """``boomsim ARGS`` in ``cwd``, bounded in time and memory; a hang fails the test."""
    env = {**os.environ, "NO_COLOR": "1", "COLUMNS": "200", "OPENBLAS_NUM_THREADS": "1"}
    try:
        return subprocess.run(
            [str(_BOOMSIM), *args],
            cwd=cwd,
            env=env,
            capture_output=True,
            text=True,
            timeout=timeout_s,
            preexec_fn=_cap_memory,
            check=False,
        )
    except subprocess.TimeoutExpired:
        raise AssertionError(
            f"boomsim {' '.join(args)}: still running after {timeout_s:g} s"
        ) from None
