"""Distributions of Monte Carlo inputs, and their one-line text form (``normal(20, 1)``).

Each distribution is a small frozen dataclass with ``sample(rng, n)``; values keep the unit of
the config key they disperse (``throw.speed_mps=normal(20, 1)`` is metres per second).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

__all__ = [
    "Distribution",
    "Normal",
    "Triangular",
    "Uniform",
    "parse_distribution",
]


class Distribution:
    """Base class: ``sample(rng, n) -> ndarray`` of ``n`` draws."""

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError

    def text(self) -> str:  # pragma: no cover
        raise NotImplementedError


def _finite(name: str, **values: float) -> None:
    for key, value in values.items():
        if not math.isfinite(value):
            raise ValueError(f"{name}: {key} = {value!r} must be finite")


def _finite_width(dist: Distribution, low: float, high: float) -> None:
    """A ValueError where ``high − low`` overflows: numpy's draws fail or are all infinite."""
    if not math.isfinite(high - low):
        raise ValueError(
            f"{dist.text()}: its width high − low must be a finite number (at most about 1.8e308)"
        )


@dataclass(frozen=True)
class Normal(Distribution):
    """Gaussian with ``mean`` and standard deviation ``sd`` (≥ 0), in the key's unit."""

    mean: float
    sd: float

    def __post_init__(self) -> None:
        _finite("normal", mean=self.mean, sd=self.sd)
        if self.sd < 0:
            raise ValueError(f"normal({self.mean:g}, {self.sd:g}): sd must be ≥ 0")

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.normal(self.mean, self.sd, n)

    def text(self) -> str:
        return f"normal({self.mean!r}, {self.sd!r})"


@dataclass(frozen=True)
class Uniform(Distribution):
    """Uniform on ``[low, high]`` (``low ≤ high``), in the key's unit."""

    low: float
    high: float

    def __post_init__(self) -> None:
        _finite("uniform", low=self.low, high=self.high)
        if self.low > self.high:
            raise ValueError(f"uniform({self.low:g}, {self.high:g}): needs low ≤ high")
        _finite_width(self, self.low, self.high)

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.low, self.high, n)

    def text(self) -> str:
        return f"uniform({self.low!r}, {self.high!r})"


@dataclass(frozen=True)
class Triangular(Distribution):
    """Triangular on ``[low, high]`` with its peak at ``mode``, in the key's unit."""

    low: float
    mode: float
    high: float

    def __post_init__(self) -> None:
        _finite("triangular", low=self.low, mode=self.mode, high=self.high)
        _finite_width(self, self.low, self.high)
        if not self.low <= self.mode <= self.high or self.low == self.high:
            raise ValueError(
                f"triangular({self.low:g}, {self.mode:g}, {self.high:g}): "
                "needs low ≤ mode ≤ high and low < high"
            )

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.triangular(self.low, self.mode, self.high, n)

    def text(self) -> str:
        return f"triangular({self.low!r}, {self.mode!r}, {self.high!r})"


_KINDS: dict[str, tuple[type[Distribution], int]] = {
    "normal": (Normal, 2),
    "uniform": (Uniform, 2),
    "triangular": (Triangular, 3),
}
_PATTERN = re.compile(r"^\s*([a-z]+)\s*\((.*)\)\s*$")


def parse_distribution(text: str) -> Distribution:
    """``"normal(20, 1)"``, ``"uniform(9, 11)"`` or ``"triangular(60, 75, 85)"``.

    Raises
    ------
    ValueError
        Naming the text and what is wrong with it.
    """
    match = _PATTERN.match(text)
    allowed = "normal(mean, sd), uniform(low, high), triangular(low, mode, high)"
    if not match or match.group(1) not in _KINDS:
        raise ValueError(f"distribution {text!r}: expected one of {allowed}")
    kind, args = match.group(1), match.group(2)
    cls, n_args = _KINDS[kind]
    try:
        values = [float(a) for a in args.split(",")] if args.strip() else []
    except ValueError:
        raise ValueError(f"distribution {text!r}: arguments must be numbers") from None
    if len(values) != n_args:
        raise ValueError(f"distribution {text!r}: {kind} takes {n_args} numbers ({allowed})")
    return cls(*values)
