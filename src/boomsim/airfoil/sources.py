"""One interface to every polar source: :func:`compute_polar`, and :func:`section_polar_360`."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from boomsim.airfoil._cache import cache_key, load_cached, store_cached
from boomsim.airfoil._errors import AirfoilInputError
from boomsim.airfoil._reversed import reversed_from_forward
from boomsim.airfoil.extend import DEFAULT_CD_MAX, extend_360
from boomsim.airfoil.lookup import get_section
from boomsim.airfoil.polar import FLOWS, Polar
from boomsim.airfoil.published import POLAR_PRESETS, polar_preset_360
from boomsim.airfoil.section import DEFAULT_BASE_FRACTION, Section, reversed_section
from boomsim.airfoil.table import load_standard_polar, read_polar_csv, select_polar
from boomsim.airfoil.thin import thin_polar

__all__ = ["RE_RANGE", "SOURCES", "compute_polar", "section_polar_360"]

SOURCES = ("thin", "neuralfoil", "xfoil")
#: Allowed chord Reynolds numbers [-] for the viscous sources.
RE_RANGE = (1.0e3, 1.0e8)


def _check_re(re: float | None, source: str) -> float | None:
    if re is None:
        if source in ("neuralfoil", "xfoil"):
            raise AirfoilInputError(f"re: required for source {source!r} (allowed 1e3 to 1e8)")
        return None
    if not (np.isfinite(re) and RE_RANGE[0] <= re <= RE_RANGE[1]):
        raise AirfoilInputError(f"re: {re!r} is outside [{RE_RANGE[0]:g}, {RE_RANGE[1]:g}]")
    return float(re)


def _alpha(alpha_deg: ArrayLike) -> np.ndarray:
    a = np.atleast_1d(np.asarray(alpha_deg, dtype=float))
    if a.ndim != 1 or a.size == 0 or not np.all(np.isfinite(a)):
        raise AirfoilInputError("alpha_deg: must be a non-empty 1-D array of finite angles")
    if np.any(np.abs(a) > 180.0):
        raise AirfoilInputError(f"alpha_deg: {a[np.argmax(np.abs(a))]:g} is outside [-180, 180]")
    if np.any(np.diff(a) <= 0.0):
        raise AirfoilInputError("alpha_deg: must be strictly increasing")
    return a


def compute_polar(
    section: Section | str | Path,
    source: str | Path = "thin",
    re: float | None = None,
    alpha_deg: ArrayLike = (-10.0, -5.0, 0.0, 5.0, 10.0),
    flow: str = "forward",
    *,
    cache: bool = True,
    base_fraction: float | None = DEFAULT_BASE_FRACTION,
    **options: Any,
) -> Polar:
    """Polar of a section from one of the sources, for forward or reversed flow.

    Parameters
    ----------
    section : Section, str or Path
        A section, a preset name (``standard``, ``flat-plate``, ``naca0012``, ``nacaMPTT``) or a
        Selig ``.dat`` file. A CSV source uses it only for the reversed flow of a table without
        reversed-flow rows (:mod:`boomsim.airfoil._reversed`).
    source : str or Path
        ``"thin"`` (thin-airfoil theory, always available), ``"neuralfoil"`` (optional extra),
        ``"xfoil"`` (``xfoil`` on PATH), or a polar CSV file (see :mod:`boomsim.airfoil.table`).
    re : float, optional
        Chord Reynolds number [-], in [1e3, 1e8]; required for NeuralFoil and XFOIL, unused by
        thin theory, and for a CSV the table of nearest Re is taken.
    alpha_deg : array_like
        Angles of attack [deg], strictly increasing, in the frame of the section as the flow
        meets it (mirrored for reversed flow).
    flow : {"forward", "reversed"}
        Which edge meets the flow. Reversed flow analyses
        :func:`~boomsim.airfoil.section.reversed_section` (mirrored, round end cut).
    cache : bool
        Read and write the on-disk polar cache (NeuralFoil, XFOIL).
    base_fraction : float or None
        Blunt base of the reversed section, as a fraction of the maximum thickness.
    **options
        Source options: ``model_size`` (NeuralFoil); ``viscous`` (bool, default True),
        ``timeout_s``, ``n_crit`` (XFOIL).

    Returns
    -------
    Polar

    Warns
    -----
    LowConfidenceWarning
        NeuralFoil's confidence is below 0.5 somewhere in the requested range.

    Raises
    ------
    AirfoilInputError
        A bad argument (the message names it and the allowed range).
    NeuralFoilUnavailable, XfoilUnavailable
        The source is not installed.
    XfoilError
        XFOIL crashed, timed out or converged nowhere.
    """
    if flow not in FLOWS:
        raise AirfoilInputError(f"flow: {flow!r}, allowed: {', '.join(FLOWS)}")
    a = _alpha(alpha_deg)
    src = str(source)
    if src.lower().endswith(".csv"):
        re_ok = None if re is None else _check_re(re, "table")
        polars = read_polar_csv(src)
        if flow == "reversed" and all(p.flow == "forward" for p in polars):
            sec = section if isinstance(section, Section) else get_section(section)
            fwd = select_polar(polars, "forward", re_ok, src)
            return reversed_from_forward(fwd, sec, a, Path(src).name)
        table = select_polar(polars, flow, re_ok, src)
        cl, cd, cm = table.at(a)
        conf = None
        if table.confidence is not None:
            conf = np.interp(a, table.alpha_deg, table.confidence)
        return Polar(a, cl, cd, cm, table.source, table.re, conf, flow)
    if src not in SOURCES:
        raise AirfoilInputError(
            f"source: {src!r}, allowed: {', '.join(SOURCES)} or a polar .csv file"
        )
    sec = section if isinstance(section, Section) else get_section(section)
    if src == "thin":
        _check_re(re, src)  # unused by the theory, but a bad value is still a bad input
        return thin_polar(sec, a, flow, base_fraction=base_fraction)
    re_ok = _check_re(re, src)
    assert re_ok is not None  # _check_re demands it for the viscous sources
    geom = sec if flow == "forward" else reversed_section(sec, base_fraction)
    if src == "neuralfoil":
        from boomsim.airfoil._neuralfoil import neuralfoil_polar, warn_if_low_confidence

        opts = {"model_size": options.pop("model_size", "xlarge")}
        _no_extra(options)
        polar = _cached(
            geom,
            flow,
            re_ok,
            src,
            a,
            opts,
            cache,
            lambda: neuralfoil_polar(
                geom,
                a,
                re_ok,
                flow,
                **opts,
            ),
        )
        warn_if_low_confidence(polar, sec.name)
        return polar
    from boomsim.airfoil._xfoil import xfoil_polar

    viscous = bool(options.pop("viscous", True))
    xopts = {k: options.pop(k) for k in ("timeout_s", "n_crit", "n_iter") if k in options}
    _no_extra(options)
    re_x = re_ok if viscous else None
    return _cached(
        geom,
        flow,
        re_x,
        src,
        a,
        {"viscous": viscous, **xopts},
        cache,
        lambda: xfoil_polar(geom, a, re_x, flow, **xopts),
    )


def _no_extra(options: dict[str, Any]) -> None:
    if options:
        raise AirfoilInputError(f"options: unknown {', '.join(sorted(options))}")


def _cached(geom, flow, re, source, a, opts, use_cache, compute):  # type: ignore[no-untyped-def]
    key = cache_key(geom.coordinates, flow, re, source, a, opts)
    if use_cache:
        hit = load_cached(key)
        if hit is not None:
            return hit
    polar = compute()
    if use_cache:
        store_cached(key, polar)
    return polar


def section_polar_360(
    name: str = "standard",
    re: float = 5e4,
    *,
    source: str | None = None,
    cd_max: float = DEFAULT_CD_MAX,
) -> tuple[Polar, Polar]:
    """Forward and reversed 360° polars of a section, for the blade-element model.

    For ``name="standard"`` (and no ``source``) this reads the table shipped in
    ``boomsim/data/standard_polar.csv`` (NeuralFoil at Re = 3e4, 5e4, 1e5, extended with
    :func:`~boomsim.airfoil.extend_360`); the table of nearest Re (log scale) is returned and its
    ``re`` attribute says which. NeuralFoil is not needed. A polar preset
    (:data:`~boomsim.airfoil.published.POLAR_PRESETS`, e.g. ``"vassberg-2012"``) returns its
    shipped table, whatever ``re``. Other sections are computed with
    ``source`` (default ``"thin"``, over ±8°) and extended.

    Parameters
    ----------
    name : str
        Preset section name or ``.dat`` path.
    re : float
        Chord Reynolds number [-].
    source : str, optional
        Force a source (``"thin"``, ``"neuralfoil"``, ``"xfoil"``) instead of the shipped table.
    cd_max : float
        Flat-plate drag at 90° for computed tables.

    Returns
    -------
    (Polar, Polar)
        ``(forward, reversed)``, each over α = −180…180° in its own frame (forward: the section;
        reversed: the mirrored section), up-positive lift, ``cm`` about the frame's quarter
        chord. The two are the same physics seen from either edge:
        ``forward(180° − a) = reversed(a)`` for the lift and drag, up to the windows' data.
    """
    _check_re(re, "table")
    if name in POLAR_PRESETS and source is None:  # a published section known by its polars
        return polar_preset_360(name)
    if name == "standard" and source is None:
        tables = load_standard_polar()
        return select_polar(tables, "forward", re), select_polar(tables, "reversed", re)
    if source is not None and str(source).lower().endswith(".csv"):
        tables = read_polar_csv(source)
        fwd = select_polar(tables, "forward", re, str(source))
        if all(p.flow == "forward" for p in tables):
            rev = _derived_reversed(fwd, name, str(source))
        else:
            rev = select_polar(tables, "reversed", re, str(source))
        return _data_then_extension(fwd, rev, cd_max), _data_then_extension(rev, fwd, cd_max)
    src = source or "thin"
    span = 8.0 if src == "thin" else 12.0
    a = np.arange(-span, span + 0.5, 1.0)
    sec = get_section(name)
    fwd = compute_polar(sec, src, re, a, "forward")
    rev = compute_polar(sec, src, re, a, "reversed")
    return extend_360(fwd, cd_max, back=rev), extend_360(rev, cd_max, back=fwd)


def _derived_reversed(forward: Polar, name: str, source: str) -> Polar:
    """The reversed flow of a forward-only table over the incidences of its forward data
    (:func:`~boomsim.airfoil._reversed.reversed_from_forward`, with its warning): the table's
    own data at ``180° − α`` where it reaches there, else thin-airfoil theory on the section
    ``name``. A table that is its own section (an arm's ``section = "x.csv"``) has no section
    to fall back on: it must reach ``180° − α`` or hold both flows."""
    try:
        section = get_section(name)
    except (ValueError, OSError):
        section = None
    return reversed_from_forward(forward, section, forward.alpha_deg, Path(source).name)


def _window(polar: Polar) -> Polar:
    """The table's own points inside (−60°, 60°): what :func:`extend_360` extends from."""
    keep = (polar.alpha_deg > -60.0) & (polar.alpha_deg < 60.0)
    return Polar(
        polar.alpha_deg[keep],
        polar.cl[keep],
        polar.cd[keep],
        polar.cm[keep],
        polar.source,
        polar.re,
        None,
        polar.flow,
    )


def _data_then_extension(polar: Polar, back: Polar, cd_max: float) -> Polar:
    """A tabulated polar over 360°: its own data over the whole range it covers, extended only
    outside it (Viterna–Corrigan from the data inside ±60°, ``back`` beyond ±90°).

    A table that covers −180…180° is used as it is. The result's ``source`` says over which
    range the data were used (``meta["data_range_deg"]``).
    """
    lo, hi = float(polar.alpha_deg[0]), float(polar.alpha_deg[-1])
    if lo <= -180.0 and hi >= 180.0:
        meta = {"data_range_deg": (lo, hi)}
        return Polar(
            polar.alpha_deg,
            polar.cl,
            polar.cd,
            polar.cm,
            polar.source,
            polar.re,
            None,
            polar.flow,
            meta,
        )
    ext = extend_360(_window(polar), cd_max, back=_window(back))
    grid = np.union1d(ext.alpha_deg, polar.alpha_deg)
    inside = (grid >= lo) & (grid <= hi)
    out = [np.interp(grid, ext.alpha_deg, v) for v in (ext.cl, ext.cd, ext.cm)]
    for values, data in zip(out, (polar.cl, polar.cd, polar.cm), strict=True):
        values[inside] = np.interp(grid[inside], polar.alpha_deg, data)
    return Polar(
        grid,
        out[0],
        out[1],
        out[2],
        f"{polar.source} (data {lo:g}…{hi:g}°, extended outside)",
        polar.re,
        None,
        polar.flow,
        {"cd_max": cd_max, "data_range_deg": (lo, hi)},
    )
