"""Tabulated polars in CSV: validated reading, writing, and the shipped standard-section table.

A polar table has a header row and the columns ``alpha_deg, cl, cd`` and optionally ``cm``,
``flow`` (``forward``/``reversed``), ``re``, ``source`` and ``confidence``. Rows with the same
``(flow, re)`` form one polar; within it ``alpha_deg`` must increase strictly (in file order).
Without a ``flow`` column every row is forward flow; the reversed flow of such a table is derived
by :mod:`boomsim.airfoil._reversed` when asked for (see docs/airfoil.md).
Lines starting with ``#`` are comments. Every error names the file line.
"""

from __future__ import annotations

import csv
import functools
import io
from importlib import resources
from pathlib import Path

import numpy as np

from boomsim._io import read_bounded_text
from boomsim.airfoil._errors import PolarTableError
from boomsim.airfoil.polar import FLOWS, Polar

__all__ = [
    "STANDARD_POLAR_FILE",
    "load_standard_polar",
    "parse_polar_csv",
    "read_polar_csv",
    "select_polar",
    "write_polar_csv",
]

STANDARD_POLAR_FILE = "standard_polar.csv"
#: Largest polar table read [bytes].
MAX_POLAR_BYTES = 16_000_000
_REQUIRED = ("alpha_deg", "cl", "cd")
_OPTIONAL = ("cm", "flow", "re", "source", "confidence")
_NUMERIC = ("alpha_deg", "cl", "cd", "cm", "re", "confidence")


def read_polar_csv(path: str | Path) -> list[Polar]:
    """Read and validate a polar CSV file; one :class:`Polar` per ``(flow, re)`` group.

    Raises
    ------
    PolarTableError
        Missing columns, non-numbers, non-finite values, ``|alpha_deg| > 180``, an angle column
        that looks like radians, negative drag, or angles not strictly increasing; the message
        names the file and line.
    """
    p = Path(path)
    text = read_bounded_text(p, limit=MAX_POLAR_BYTES, what="polar table", error=PolarTableError)
    return parse_polar_csv(text, source=str(p))


def parse_polar_csv(text: str, source: str = "<string>") -> list[Polar]:
    """Parse polar-table text; see :func:`read_polar_csv`."""
    numbered = [
        (i, line) for i, line in enumerate(text.splitlines(), start=1) if not line.startswith("#")
    ]
    numbered = [(i, line) for i, line in numbered if line.strip()]
    if not numbered:
        raise PolarTableError(f"{source}: empty polar table")
    reader = csv.reader(io.StringIO("\n".join(line for _, line in numbered)))
    rows = list(reader)
    header = [h.strip().lower() for h in rows[0]]
    hline = numbered[0][0]
    missing = [c for c in _REQUIRED if c not in header]
    if missing:
        raise PolarTableError(
            f"{source}, line {hline}: missing column(s) {', '.join(missing)}; header is "
            f"{', '.join(header)} (required: {', '.join(_REQUIRED)}; optional: "
            f"{', '.join(_OPTIONAL)})"
        )
    col = {name: header.index(name) for name in (*_REQUIRED, *_OPTIONAL) if name in header}
    groups: dict[tuple[str, float], dict[str, list]] = {}
    for (line_no, _), row in zip(numbered[1:], rows[1:], strict=True):
        if len(row) < len(header):
            raise PolarTableError(
                f"{source}, line {line_no}: {len(row)} fields, header has {len(header)}"
            )
        vals: dict[str, float] = {}
        for name in _NUMERIC:
            if name not in col:
                continue
            raw = row[col[name]].strip()
            try:
                v = float(raw)
            except ValueError:
                raise PolarTableError(
                    f"{source}, line {line_no}: {name} = {raw!r} is not a number"
                ) from None
            if not np.isfinite(v):
                raise PolarTableError(f"{source}, line {line_no}: {name} = {raw} is not finite")
            vals[name] = v
        if abs(vals["alpha_deg"]) > 180.0:
            raise PolarTableError(
                f"{source}, line {line_no}: alpha_deg = {vals['alpha_deg']:g} outside "
                "[-180, 180] (degrees)"
            )
        if vals["cd"] < 0.0:
            raise PolarTableError(f"{source}, line {line_no}: cd = {vals['cd']:g} is negative")
        flow = row[col["flow"]].strip().lower() if "flow" in col else "forward"
        if flow not in FLOWS:
            raise PolarTableError(
                f"{source}, line {line_no}: flow = {flow!r}, allowed: {', '.join(FLOWS)}"
            )
        re = vals.get("re", np.nan)
        g = groups.setdefault((flow, re), {"lines": [], "vals": [], "src": []})
        if g["vals"] and vals["alpha_deg"] <= g["vals"][-1]["alpha_deg"]:
            raise PolarTableError(
                f"{source}, line {line_no}: alpha_deg = {vals['alpha_deg']:g} does not increase "
                f"(previous row of this polar, line {g['lines'][-1]}, has "
                f"{g['vals'][-1]['alpha_deg']:g}); sort the table by alpha_deg"
            )
        g["lines"].append(line_no)
        g["vals"].append(vals)
        g["src"].append(row[col["source"]].strip() if "source" in col else "")
    if not groups:
        raise PolarTableError(f"{source}: header only, no data rows")
    polars = []
    for (flow, re), g in groups.items():
        a = np.array([v["alpha_deg"] for v in g["vals"]])
        cl = np.array([v["cl"] for v in g["vals"]])
        _check_degrees(a, cl, source, g["lines"])
        src = g["src"][0] or f"table:{Path(source).name}"
        polars.append(
            Polar(
                alpha_deg=a,
                cl=cl,
                cd=np.array([v["cd"] for v in g["vals"]]),
                cm=np.array([v.get("cm", 0.0) for v in g["vals"]]),
                source=src,
                re=None if np.isnan(re) else float(re),
                confidence=(
                    np.array([v["confidence"] for v in g["vals"]]) if "confidence" in col else None
                ),
                flow=flow,
            )
        )
    return polars


def _check_degrees(a: np.ndarray, cl: np.ndarray, source: str, lines: list[int]) -> None:
    """Reject an angle column in radians: |α| ≤ π with a lift slope far above 0.11 per degree."""
    if a.size < 3 or np.max(np.abs(a)) > np.pi + 1e-9:
        return
    attached = np.abs(a) <= 0.3
    if attached.sum() < 3:
        return
    slope = np.polyfit(a[attached], cl[attached], 1)[0]
    if slope > 1.0:
        raise PolarTableError(
            f"{source}, lines {lines[0]}-{lines[-1]}: alpha_deg looks like radians (lift slope "
            f"{slope:.2f} per unit, a section gives about 0.11 per degree); convert with "
            "alpha_deg = alpha_rad * 180 / pi"
        )


def select_polar(polars: list[Polar], flow: str, re: float | None, source: str = "") -> Polar:
    """The polar of ``flow`` whose Reynolds number is nearest to ``re`` (log scale).

    Raises
    ------
    PolarTableError
        When the table has no rows for ``flow``.
    """
    cands = [p for p in polars if p.flow == flow]
    if not cands:
        have = sorted({p.flow for p in polars})
        raise PolarTableError(
            f"{source or 'polar table'}: no rows with flow = {flow!r} (it has {', '.join(have)});"
            " add a 'flow' column with forward/reversed rows"
        )
    if re is None or all(p.re is None for p in cands):
        return cands[0]
    with_re = [p for p in cands if p.re is not None]
    return min(with_re, key=lambda p: abs(np.log(p.re / re)))  # type: ignore[operator]


def write_polar_csv(polars: list[Polar], path: str | Path | None = None) -> str:
    """Write polars as one tidy CSV (flow, re, alpha_deg, cl, cd, cm); returns the text."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(["flow", "re", "alpha_deg", "cl", "cd", "cm"])
    for p in polars:
        re = "" if p.re is None else f"{p.re:.6g}"
        for a, cl, cd, cm in zip(p.alpha_deg, p.cl, p.cd, p.cm, strict=True):
            w.writerow([p.flow, re, f"{a:.6g}", f"{cl:.6f}", f"{cd:.6f}", f"{cm:.6f}"])
    text = buf.getvalue()
    if path is not None:
        Path(path).write_text(text)
    return text


def load_standard_polar() -> list[Polar]:
    """The shipped 360° NeuralFoil polars of the ``standard`` section (no NeuralFoil needed).

    The file is parsed once per process (the polars are frozen).

    Returns
    -------
    list of Polar
        One per ``(flow, re)`` in ``boomsim/data/standard_polar.csv``; angles −180…180° in the
        section's own frame, up-positive lift (docs/airfoil.md).
    """
    return list(_standard_polars())


@functools.lru_cache(maxsize=1)
def _standard_polars() -> tuple[Polar, ...]:
    ref = resources.files("boomsim").joinpath("data", STANDARD_POLAR_FILE)
    text = ref.read_text(encoding="utf-8")
    polars = parse_polar_csv(text, source=STANDARD_POLAR_FILE)
    return tuple(
        Polar(p.alpha_deg, p.cl, p.cd, p.cm, "neuralfoil+360", p.re, None, p.flow) for p in polars
    )
