"""NeuralFoil polar source (optional extra ``boomsim[airfoil]``; imported lazily)."""

from __future__ import annotations

import warnings

import numpy as np

from boomsim.airfoil._errors import LowConfidenceWarning, NeuralFoilUnavailable
from boomsim.airfoil.polar import Polar
from boomsim.airfoil.section import Section

__all__ = ["LOW_CONFIDENCE", "neuralfoil_polar"]

#: NeuralFoil ``analysis_confidence`` below which a :class:`LowConfidenceWarning` is emitted.
LOW_CONFIDENCE = 0.5
MODEL_SIZES = ("xxsmall", "xsmall", "small", "medium", "large", "xlarge", "xxlarge", "xxxlarge")


def _import_neuralfoil():  # type: ignore[no-untyped-def]
    try:
        import neuralfoil as nf
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise NeuralFoilUnavailable(
            "NeuralFoil is not installed; install the optional extra: "
            "pip install 'boomsim[airfoil]'"
        ) from exc
    return nf


def neuralfoil_polar(
    geometry: Section,
    alpha_deg: np.ndarray,
    re: float,
    flow: str,
    model_size: str = "xlarge",
) -> Polar:
    """Evaluate NeuralFoil on the given (already mirrored, for reversed flow) geometry.

    Parameters
    ----------
    geometry : Section
        The shape the flow meets (see :func:`~boomsim.airfoil.section.reversed_section`).
    alpha_deg : ndarray
        Angles of attack [deg].
    re : float
        Chord Reynolds number [-].
    flow : {"forward", "reversed"}
        Recorded in the result.
    model_size : str
        NeuralFoil network size (``"xlarge"`` by default).
    """
    nf = _import_neuralfoil()
    out = nf.get_aero_from_coordinates(
        coordinates=np.asarray(geometry.coordinates),
        alpha=np.asarray(alpha_deg, dtype=float),
        Re=float(re),
        model_size=model_size,
    )
    a = np.asarray(alpha_deg, dtype=float)

    def arr(key: str) -> np.ndarray:
        return np.broadcast_to(np.asarray(out[key], dtype=float), a.shape).copy()

    return Polar(
        alpha_deg=a,
        cl=arr("CL"),
        cd=arr("CD"),
        cm=arr("CM"),
        source="neuralfoil",
        re=float(re),
        confidence=arr("analysis_confidence"),
        flow=flow,
        meta={"model_size": model_size},
    )


def warn_if_low_confidence(polar: Polar, label: str, stacklevel: int = 3) -> None:
    """Emit one :class:`LowConfidenceWarning` when any confidence is below the threshold."""
    conf = polar.confidence
    if conf is None:
        return
    low = conf < LOW_CONFIDENCE
    if not np.any(low):
        return
    i = int(np.argmin(conf))
    warnings.warn(
        f"NeuralFoil confidence below {LOW_CONFIDENCE} at {int(low.sum())} of {conf.size} angles "
        f"(lowest {conf[i]:.2f} at alpha = {polar.alpha_deg[i]:g} deg) for {label}, "
        f"{polar.flow} flow, Re = {polar.re:.3g}; treat these coefficients as rough",
        LowConfidenceWarning,
        stacklevel=stacklevel,
    )
