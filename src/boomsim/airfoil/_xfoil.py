"""XFOIL polar source: the ``xfoil`` program driven as a subprocess, its polar file parsed.

The executable is ``$BOOMSIM_XFOIL`` or ``xfoil`` on ``PATH``. Debian's ``xfoil`` package is built
with floating-point traps on and dies with SIGFPE on every operating point (viscous and
inviscid alike). A two-line shared library that disables the trap works around it:

    printf 'void _gfortran_set_fpe(int x){(void)x;}\\n' > nofpe.c
    gcc -shared -fPIC -o libnofpe.so nofpe.c
    export BOOMSIM_XFOIL_PRELOAD=$PWD/libnofpe.so

boomsim then runs XFOIL with ``LD_PRELOAD`` set to that file. Without it a SIGFPE is reported as
:class:`~boomsim.airfoil.XfoilError` with these instructions.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from boomsim.airfoil._dat import format_dat
from boomsim.airfoil._errors import XfoilError, XfoilUnavailable
from boomsim.airfoil.polar import Polar
from boomsim.airfoil.section import Section

__all__ = ["find_xfoil", "parse_xfoil_polar", "xfoil_polar"]

_SIGFPE_HELP = (
    "xfoil died with SIGFPE (floating-point trap). Debian's xfoil binary is built with traps on; "
    "build the shim `printf 'void _gfortran_set_fpe(int x){(void)x;}\\n' > nofpe.c && "
    "gcc -shared -fPIC -o libnofpe.so nofpe.c` and set BOOMSIM_XFOIL_PRELOAD=/path/to/libnofpe.so"
)


def find_xfoil() -> str:
    """Path of the XFOIL executable; raises :class:`XfoilUnavailable` when there is none."""
    exe = os.environ.get("BOOMSIM_XFOIL") or shutil.which("xfoil")
    if not exe or not (Path(exe).is_file() and os.access(exe, os.X_OK)):
        raise XfoilUnavailable(
            "xfoil executable not found on PATH (or BOOMSIM_XFOIL); install XFOIL "
            "(e.g. apt-get install xfoil, see docs/airfoil.md for Debian's SIGFPE workaround) "
            "or use --source thin|neuralfoil"
        )
    return exe


def _sweeps(alpha_deg: np.ndarray) -> tuple[list[float], list[float]]:
    """Angles to run, up from 0° and down from 0°, with 1° warm-up steps from 0° so that the
    viscous solution is continued from attached flow rather than started cold."""
    pos = sorted(float(a) for a in alpha_deg if a >= 0.0)
    neg = sorted((float(a) for a in alpha_deg if a < 0.0), reverse=True)
    if pos and pos[0] > 1.0:
        pos = [float(a) for a in np.arange(0.0, pos[0], 1.0)] + pos
    if neg and neg[0] < -1.0:
        start = -1.0 if pos else 0.0
        neg = [float(a) for a in np.arange(start, neg[0], -1.0)] + neg
    return pos, neg


def _commands(alpha_deg: np.ndarray, re: float | None, n_iter: int, n_crit: float) -> str:
    pos, neg = _sweeps(alpha_deg)
    lines = ["PLOP", "G F", "", "LOAD foil.dat", "PANE", "OPER"]
    if re is not None:
        lines += [f"VISC {re:.6g}", "VPAR", f"N {n_crit:g}", "", f"ITER {n_iter}"]
    lines += ["PACC", "polar.txt", ""]
    lines += [f"ALFA {a:.4f}" for a in pos]
    if neg:
        lines += ["INIT"] if (re is not None and pos) else []
        lines += [f"ALFA {a:.4f}" for a in neg]
    lines += ["PACC", "", "QUIT", ""]
    return "\n".join(lines)


def parse_xfoil_polar(text: str) -> np.ndarray:
    """Rows ``(alpha_deg, cl, cd, cm)`` of an XFOIL polar file (after its ``-----`` rule)."""
    rows: list[list[float]] = []
    started = False
    for line in text.splitlines():
        if line.strip().startswith("------"):
            started = True
            continue
        if started and line.strip():
            parts = line.split()
            try:
                a, cl, cd, _cdp, cm = (float(v) for v in parts[:5])
            except ValueError:
                continue
            rows.append([a, cl, cd, cm])
    return np.array(rows, dtype=float).reshape(-1, 4)


def xfoil_polar(
    geometry: Section,
    alpha_deg: np.ndarray,
    re: float | None,
    flow: str,
    *,
    timeout_s: float = 30.0,
    n_iter: int = 200,
    n_crit: float = 9.0,
) -> Polar:
    """Run XFOIL on ``geometry`` (viscous at ``re``, inviscid when ``re`` is None).

    Angles that do not converge are left out of the result (``meta["requested_alpha_deg"]``
    keeps the request); if XFOIL hangs past ``timeout_s`` the points it had converged are
    returned (``meta["timed_out"]``). If none converge an :class:`XfoilError` is raised.
    """
    exe = find_xfoil()
    env = dict(os.environ)
    preload = os.environ.get("BOOMSIM_XFOIL_PRELOAD")
    if preload:
        env["LD_PRELOAD"] = preload
    a = np.asarray(alpha_deg, dtype=float)
    timed_out = False
    with tempfile.TemporaryDirectory(prefix="boomsim-xfoil-") as tmp:
        (Path(tmp) / "foil.dat").write_text(format_dat(geometry.with_name("boomsim")))
        try:
            proc = subprocess.run(
                [exe],
                input=_commands(a, re, n_iter, n_crit),
                capture_output=True,
                text=True,
                cwd=tmp,
                env=env,
                timeout=timeout_s,
                check=False,
            )
            returncode, out = proc.returncode, proc.stdout + proc.stderr
        except subprocess.TimeoutExpired:
            # XFOIL appends each converged point to the polar file: keep what it had.
            timed_out, returncode, out = True, 0, ""
        polar_file = Path(tmp) / "polar.txt"
        text = polar_file.read_text() if polar_file.is_file() else ""
    if timed_out and parse_xfoil_polar(text).size == 0:
        raise XfoilError(f"xfoil did not finish within {timeout_s:g} s and converged nowhere")
    proc_rc = returncode
    if proc_rc in (-8, 136) or "SIGFPE" in out:
        raise XfoilError(_SIGFPE_HELP)
    rows = parse_xfoil_polar(text)
    if proc_rc != 0 and rows.size == 0:
        raise XfoilError(f"xfoil exited with status {proc_rc} and wrote no polar")
    if rows.size == 0:
        raise XfoilError("xfoil converged at none of the requested angles")
    wanted = np.min(np.abs(rows[:, 0][:, None] - a[None, :]), axis=1) < 2e-3
    rows = rows[wanted]  # drop the warm-up angles
    if rows.size == 0:
        raise XfoilError("xfoil converged at none of the requested angles")
    rows = rows[np.argsort(rows[:, 0])]
    keep = np.concatenate([[True], np.diff(rows[:, 0]) > 1e-6])
    rows = rows[keep]
    return Polar(
        alpha_deg=rows[:, 0],
        cl=rows[:, 1],
        cd=rows[:, 2],
        cm=rows[:, 3],
        source="xfoil" if re is not None else "xfoil-inviscid",
        re=None if re is None else float(re),
        confidence=None,
        flow=flow,
        meta={"requested_alpha_deg": a.tolist(), "n_crit": n_crit, "timed_out": timed_out},
    )
