"""The standard section held against published boomerang sections (docs/airfoil.md, "Held
against published boomerang sections"): prints the tables of that section, or ``--json``.

    python scripts/compare_sections.py [--json]

Needs NeuralFoil (``boomsim[airfoil]``); XFOIL is used where it runs (``$BOOMSIM_XFOIL`` or
``xfoil`` on PATH) and reported absent otherwise. Every number is a least-squares line through
α = −2…2° (the fit of ``boomsim.airfoil.section_constants``) at zero pitch, in the frame of the
section as the flow meets it (reversed: the mirrored, trimmed section), disk-normal convention.
"""

from __future__ import annotations

import json
import math
import sys
import warnings

import numpy as np

import boomsim.airfoil as af
from boomsim.airfoil._make_standard_table import TABLE_RE, window_confidence
from boomsim.airfoil.published import PAPER_GROUP_XFOIL, VASSBERG_2012

CHORD_M, SPEED_MPS, SPIN_HZ, RADIUS_M = 0.04, 20.0, 10.0, 0.15  # the paper's typical throw
DENSITY_KGPM3, VISCOSITY_PAS = 1.225, 1.81e-5  # boomsim's default air
COMPARE_RE = (5.0e3, 1.0e4, 3.0e4, 5.0e4, 8.0e4)
FIT_DEG = np.arange(-2.0, 2.5, 1.0)


def reynolds(speed_mps: float) -> float:
    return DENSITY_KGPM3 * abs(speed_mps) * CHORD_M / VISCOSITY_PAS


def re_range() -> dict:
    """Chordwise speed ``ω r + V sin ψ`` of a blade element (disc in the flight direction):
    its Re at hub, mid-span and tip, advancing (ψ = 90°) and retreating (ψ = 270°), and the
    share of the disc (uniform in r and ψ) and of its dynamic pressure below 1e4 and 3e4."""
    omega = 2.0 * math.pi * SPIN_HZ
    rows = {}
    for label, r in (("hub", 0.0), ("mid", 0.5 * RADIUS_M), ("tip", RADIUS_M)):
        rows[label] = {
            "advancing": reynolds(omega * r + SPEED_MPS),
            "retreating": reynolds(omega * r - SPEED_MPS),
            "retreating_reversed": omega * r < SPEED_MPS,
        }
    r, psi = np.meshgrid(np.linspace(0, RADIUS_M, 301), np.linspace(0, 2 * np.pi, 721))
    u = omega * r + SPEED_MPS * np.sin(psi)
    re = reynolds(1.0) * np.abs(u)
    share = {
        f"below_{lim:.0e}": {
            "disc": float(np.mean(re < lim)),
            "q": float(np.sum(u**2 * (re < lim)) / np.sum(u**2)),
        }
        for lim in (1e4, 3e4)
    }
    share["reversed"] = {
        "disc": float(np.mean(u < 0)),
        "q": float(np.sum(u**2 * (u < 0)) / np.sum(u**2)),
    }
    return {"rows": rows, "share": share, "omega_r_tip_mps": omega * RADIUS_M}


def _line(polar: af.Polar) -> dict:
    """Intercept and slope [1/rad] of cl and cm through the fit window, drag at 0°, confidence."""
    a = np.deg2rad(polar.alpha_deg)
    cla, cl0 = np.polyfit(a, polar.cl, 1)
    cma, cm0 = np.polyfit(a, polar.cm, 1)
    conf = None if polar.confidence is None else float(np.min(polar.confidence))
    return {
        "cl0": float(cl0),
        "cla": float(cla),
        "cd0": float(np.interp(0.0, polar.alpha_deg, polar.cd)),
        "cm0": float(cm0),
        "cma": float(cma),
        "confidence_min": conf,
    }


def standard_rows() -> list[dict]:
    sec = af.standard_section()
    rows = []
    for flow in ("forward", "reversed"):
        rows.append(
            {
                "source": "thin",
                "re": None,
                "flow": flow,
                **_line(af.compute_polar(sec, "thin", None, FIT_DEG, flow)),
            }
        )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", af.LowConfidenceWarning)
        for re in COMPARE_RE:
            for flow in ("forward", "reversed"):
                pol = af.compute_polar(sec, "neuralfoil", re, FIT_DEG, flow, cache=False)
                rows.append({"source": "neuralfoil", "re": re, "flow": flow, **_line(pol)})
    for re in COMPARE_RE:
        for flow in ("forward", "reversed"):
            try:
                pol = af.compute_polar(sec, "xfoil", re, FIT_DEG, flow, cache=False)
            except (af.XfoilUnavailable, af.XfoilError) as exc:
                rows.append(
                    {"source": "xfoil", "re": re, "flow": flow, "error": str(exc).split(";")[0]}
                )
                continue
            if pol.alpha_deg.size < 3:
                rows.append({"source": "xfoil", "re": re, "flow": flow, "error": "not converged"})
            else:
                rows.append({"source": "xfoil", "re": re, "flow": flow, **_line(pol)})
    return rows


def published_rows() -> list[dict]:
    out = []
    for label, fit in (
        ("Vassberg 2012 (URANS fit)", VASSBERG_2012),
        ("paper group (XFOIL table)", PAPER_GROUP_XFOIL),
    ):
        out.append(
            {
                "source": label,
                "cl0": fit.cl0,
                "cla": fit.cla_per_rad,
                "cd0": fit.cd0,
                "cm0": fit.cm0,
                "cma": fit.cma_per_rad,
            }
        )
    return out


def camber_rows() -> list[dict]:
    """Cl0 of the standard family against thickness and undercut (flat bottom: camber = t/2)."""
    out = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", af.LowConfidenceWarning)
        for t, d in ((0.05, 0.0), (0.05, 0.01), (0.08, 0.0), (0.10, 0.0), (0.08, 0.02)):
            sec = af.standard_section(thickness=t, undercut=d)
            thin = _line(af.compute_polar(sec, "thin", None, FIT_DEG))
            nf = _line(af.compute_polar(sec, "neuralfoil", 5e4, FIT_DEG, cache=False))
            camber = float(np.max(sec.camber(np.linspace(0.0, 1.0, 401))))
            try:
                xf = _line(af.compute_polar(sec, "xfoil", 5e4, FIT_DEG, cache=False))["cl0"]
            except (af.XfoilUnavailable, af.XfoilError, ValueError):
                xf = None
            out.append(
                {
                    "thickness": t,
                    "undercut": d,
                    "max_camber": camber,
                    "thin_cl0": thin["cl0"],
                    "nf_cl0": nf["cl0"],
                    "nf_confidence_min": nf["confidence_min"],
                    "xfoil_cl0": xf,
                }
            )
    return out


def collect() -> dict:
    return {
        "re_range": re_range(),
        "standard": standard_rows(),
        "published": published_rows(),
        "camber": camber_rows(),
        "low_re_confidence": {f"{re:g}": window_confidence(re) for re in TABLE_RE},
    }


def _f(v, fmt=".3f") -> str:
    return "—" if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def _row(*cells: str) -> str:
    return "| " + " | ".join(cells) + " |"


def _coefficients(r: dict) -> tuple[str, ...]:
    return (
        _f(r["cl0"]),
        _f(r["cla"], ".2f"),
        _f(r["cd0"], ".4f"),
        _f(r["cm0"]),
        _f(r["cma"], ".2f"),
    )


def markdown(d: dict) -> str:
    lines = ["| element | advancing Re | retreating Re |", "|---|---|---|"]
    for label, row in d["re_range"]["rows"].items():
        rev = " (reversed)" if row["retreating_reversed"] else ""
        lines.append(f"| {label} | {row['advancing']:.3g} | {row['retreating']:.3g}{rev} |")
    for key, s in d["re_range"]["share"].items():
        lines.append(
            f"\n{key}: {100 * s['disc']:.0f} % of the disc, "
            f"{100 * s['q']:.1f} % of its dynamic pressure"
        )
    lines += [
        "",
        "| source | Re | flow | Cl0 | Clα [1/rad] | Cd0 | Cm0 | Cmα [1/rad] | confidence (min) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in d["published"]:
        lines.append(_row(r["source"], "—", "forward", *_coefficients(r), "—"))
    for r in d["standard"]:
        re = "any" if r["re"] is None else f"{r['re']:.0e}"
        if "error" in r:
            lines.append(f"| {r['source']} | {re} | {r['flow']} | {r['error']} | | | | | |")
            continue
        lines.append(
            _row(
                f"standard, {r['source']}",
                re,
                r["flow"],
                *_coefficients(r),
                _f(r["confidence_min"], ".2f"),
            )
        )
    lines += [
        "",
        "| thickness t | undercut d | max camber | thin Cl0 | NeuralFoil Cl0 (5e4) "
        "| confidence (min) | XFOIL Cl0 (5e4) |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in d["camber"]:
        lines.append(
            _row(
                _f(r["thickness"], ".2f"),
                _f(r["undercut"], ".2f"),
                _f(r["max_camber"]),
                _f(r["thin_cl0"]),
                _f(r["nf_cl0"]),
                _f(r["nf_confidence_min"], ".2f"),
                _f(r["xfoil_cl0"]),
            )
        )
    lines += [
        "",
        "| Re | forward min | forward median | reversed min | reversed median |",
        "|---|---|---|---|---|",
    ]
    for re, c in d["low_re_confidence"].items():
        lines.append(f"| {float(re):.0e} | {c[0]:.2f} | {c[1]:.2f} | {c[2]:.2f} | {c[3]:.2f} |")
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    d = collect()
    print(json.dumps(d, indent=1) if "--json" in argv else markdown(d))
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
