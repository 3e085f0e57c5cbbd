"""The :class:`Polar` result object shared by every polar source."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from boomsim.airfoil._errors import AirfoilInputError

__all__ = ["FLOWS", "Flow", "Polar"]

Flow = Literal["forward", "reversed"]
FLOWS: tuple[str, ...] = ("forward", "reversed")
FloatArray = NDArray[np.float64]


def _frozen(a: ArrayLike | None, name: str, n: int | None = None) -> FloatArray:
    arr = np.array(a, dtype=float).reshape(-1)
    if n is not None and arr.size != n:
        raise AirfoilInputError(f"{name}: has {arr.size} values, alpha_deg has {n}")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True, eq=False)
class Polar:
    """Section coefficients against angle of attack, for one flow direction and Reynolds number.

    Angles are in the section's own frame (docs/airfoil.md): ``alpha_deg`` is measured from the
    section's ``x`` axis, positive with air arriving from below; ``cl`` is the force
    perpendicular to the relative wind, positive toward the section's upper side (the disc
    normal ``+n``) — the up-positive convention of docs/conventions.md, for both flows; ``cd`` is
    along the wind; ``cm`` is the pitching moment about the quarter chord of the edge that meets
    the flow, positive nose up.

    Attributes
    ----------
    alpha_deg : ndarray
        Angles of attack [deg], strictly increasing.
    cl, cd, cm : ndarray
        Lift, drag and quarter-chord moment coefficients [-].
    source : str
        ``"thin"``, ``"neuralfoil"``, ``"xfoil"``, ``"table:<file>"``, with ``"+360"`` appended by
        :func:`~boomsim.airfoil.extend_360`.
    re : float or None
        Reynolds number based on chord [-]; ``None`` for inviscid thin-airfoil theory.
    confidence : ndarray or None
        The source's own confidence in [0, 1] per angle (NeuralFoil), else ``None``.
    flow : {"forward", "reversed"}
        ``"forward"``: air meets the leading edge; ``"reversed"``: the mirrored section, air
        meeting the old trailing edge.
    """

    alpha_deg: FloatArray
    cl: FloatArray
    cd: FloatArray
    cm: FloatArray
    source: str
    re: float | None
    confidence: FloatArray | None = None
    flow: str = "forward"
    meta: dict[str, Any] = field(default_factory=dict, repr=False)

    def __post_init__(self) -> None:
        a = _frozen(self.alpha_deg, "alpha_deg")
        if a.size == 0:
            raise AirfoilInputError("alpha_deg: empty")
        if np.any(np.diff(a) <= 0):
            raise AirfoilInputError("alpha_deg: must be strictly increasing")
        object.__setattr__(self, "alpha_deg", a)
        for name in ("cl", "cd", "cm"):
            object.__setattr__(self, name, _frozen(getattr(self, name), name, a.size))
        if self.confidence is not None:
            object.__setattr__(self, "confidence", _frozen(self.confidence, "confidence", a.size))
        if self.flow not in FLOWS:
            raise AirfoilInputError(f"flow: {self.flow!r}, allowed: {', '.join(FLOWS)}")

    @property
    def alpha_rad(self) -> FloatArray:
        """Angles of attack [rad]."""
        return np.deg2rad(self.alpha_deg)

    @property
    def lift_to_drag(self) -> FloatArray:
        """``cl/cd`` [-] (``nan`` where ``cd`` is zero)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(self.cd != 0.0, self.cl / self.cd, np.nan)

    def at(self, alpha_deg: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
        """Linear interpolation of ``(cl, cd, cm)`` at ``alpha_deg`` [deg] (inside the range).

        Raises
        ------
        AirfoilInputError
            When an angle lies outside ``[alpha_deg[0], alpha_deg[-1]]``.
        """
        q = np.asarray(alpha_deg, dtype=float)
        lo, hi = self.alpha_deg[0], self.alpha_deg[-1]
        if np.any(q < lo - 1e-9) or np.any(q > hi + 1e-9):
            raise AirfoilInputError(
                f"alpha_deg: {q.min():g}…{q.max():g} outside the polar's range [{lo:g}, {hi:g}]"
            )
        return (
            np.interp(q, self.alpha_deg, self.cl),
            np.interp(q, self.alpha_deg, self.cd),
            np.interp(q, self.alpha_deg, self.cm),
        )

    def to_dataframe(self) -> Any:
        """A tidy :class:`pandas.DataFrame` (flow, re, source, alpha_deg, cl, cd, cm, ...)."""
        import pandas as pd

        data: dict[str, Any] = {
            "flow": self.flow,
            "re": np.nan if self.re is None else self.re,
            "source": self.source,
            "alpha_deg": self.alpha_deg,
            "cl": self.cl,
            "cd": self.cd,
            "cm": self.cm,
        }
        if self.confidence is not None:
            data["confidence"] = self.confidence
        return pd.DataFrame(data)
