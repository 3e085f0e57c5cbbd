"""On-disk cache of computed polars (NeuralFoil, XFOIL).

Polars live in ``$XDG_CACHE_HOME/boomsim/polars/`` (``~/.cache/boomsim/polars/`` when the variable
is unset), one ``.npz`` file each, named by a SHA-256 of everything that determines the answer:
the section coordinates, flow, Reynolds number, source and its options, the angle grid and the
boomsim version. A cache that cannot be written (read-only home) is skipped silently; a corrupt
entry is recomputed.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from pathlib import Path
from typing import Any

import numpy as np

from boomsim._version import __version__
from boomsim.airfoil.polar import Polar

__all__ = ["cache_dir", "cache_key", "load_cached", "store_cached"]


def cache_dir() -> Path:
    """The polar cache folder (honours ``XDG_CACHE_HOME``); not created here."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "boomsim" / "polars"


def cache_key(
    coordinates: np.ndarray,
    flow: str,
    re: float | None,
    source: str,
    alpha_deg: np.ndarray,
    options: dict[str, Any],
) -> str:
    """Hex digest identifying one polar computation."""
    h = hashlib.sha256()
    h.update(np.round(np.asarray(coordinates, dtype=float), 12).tobytes())
    h.update(np.round(np.asarray(alpha_deg, dtype=float), 9).tobytes())
    meta = {"flow": flow, "re": re, "source": source, "options": options, "version": __version__}
    h.update(json.dumps(meta, sort_keys=True, default=str).encode())
    return h.hexdigest()[:32]


def load_cached(key: str) -> Polar | None:
    """The cached polar for ``key``, or ``None``."""
    path = cache_dir() / f"{key}.npz"
    if not path.is_file():
        return None
    try:
        with np.load(path, allow_pickle=False) as z:
            conf = z["confidence"] if "confidence" in z.files else None
            re = float(z["re"]) if np.isfinite(z["re"]) else None
            return Polar(
                alpha_deg=z["alpha_deg"],
                cl=z["cl"],
                cd=z["cd"],
                cm=z["cm"],
                source=str(z["source"]),
                re=re,
                confidence=conf,
                flow=str(z["flow"]),
            )
    except (OSError, ValueError, KeyError):
        return None


def store_cached(key: str, polar: Polar) -> None:
    """Write ``polar`` under ``key`` atomically; errors are ignored (the cache is optional)."""
    folder = cache_dir()
    arrays: dict[str, Any] = {
        "alpha_deg": polar.alpha_deg,
        "cl": polar.cl,
        "cd": polar.cd,
        "cm": polar.cm,
        "source": np.array(polar.source),
        "flow": np.array(polar.flow),
        "re": np.array(np.nan if polar.re is None else polar.re),
    }
    if polar.confidence is not None:
        arrays["confidence"] = polar.confidence
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **arrays)
        os.replace(tmp, folder / f"{key}.npz")
    except OSError:
        return
