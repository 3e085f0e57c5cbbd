"""The immutable result of one flight, shared by both flight models."""

from __future__ import annotations

import importlib
import io
import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np

from boomsim._io import atomic_file, read_bounded_bytes, read_bounded_text
from boomsim._version import __version__
from boomsim.config import Config, config_from_dict

if TYPE_CHECKING:  # pandas costs half a second to import: only where a table is made
    import pandas as pd

__all__ = ["SUMMARY_KEYS", "SUMMARY_LABELS", "Flight", "SavedFlight", "load_flight", "make_summary"]


class SavedFlight(NamedTuple):
    """The files :meth:`Flight.save` wrote."""

    table: Path
    """The series, CSV or Parquet."""
    metadata: Path
    """``<name>.json``: summary, events, status, config, version."""


#: Largest saved flight table (and its metadata file) read back [bytes].
MAX_FLIGHT_BYTES = 256_000_000

#: The keys of ``Flight.summary()`` (and of ``boomsim fly --json``), in order.
SUMMARY_KEYS = (
    "returned",
    "flight_time_s",
    "end_reason",
    "miss_distance_m",
    "theta_return_deg",
    "speed_return_mps",
    "spin_return_hz",
    "theta_launch_deg",
    "max_range_m",
    "x_max_m",
    "x_min_m",
    "y_max_m",
    "y_min_m",
    "max_height_m",
    "cl0_plus_used",
    "max_misalignment_deg",
    "model",
)

#: Each key of :data:`SUMMARY_KEYS` as a designer's table labels it, with its unit. The values are
#: where the boomerang came back (closest to the thrower after its turn), or where it ended.
SUMMARY_LABELS = {
    "returned": "turned back (180° turn, then closest approach)",
    "flight_time_s": "flight time [s]",
    "end_reason": "how it ended",
    "miss_distance_m": "miss distance from the thrower [m]",
    "theta_return_deg": "disc angle θ at the end [°]",
    "speed_return_mps": "speed at the end [m/s]",
    "spin_return_hz": "spin at the end [rev/s]",
    "theta_launch_deg": "launch angle θ [°]",
    "max_range_m": "farthest from the thrower [m]",
    "x_max_m": "farthest ahead, x max [m]",
    "x_min_m": "farthest behind, x min [m]",
    "y_max_m": "farthest left, y max [m]",
    "y_min_m": "farthest right, y min [m]",
    "max_height_m": "highest above the ground [m]",
    "cl0_plus_used": "Cl0+ used (section, leading-edge flow)",
    "max_misalignment_deg": "largest misalignment, heading − φ [°]",
    "model": "model",
}

#: Series of ``Flight.series`` (and columns of ``to_dataframe()``), with units in their names.
SERIES_KEYS = (
    "t_s",
    "x_m",
    "y_m",
    "z_m",
    "speed_mps",
    "spin_hz",
    "chi",
    "theta_deg",
    "phi_deg",
    "heading_deg",
    "misalignment_deg",
)


def make_summary(values: Mapping[str, Any]) -> dict[str, Any]:
    """The one definition of a flight summary, for every path that makes one.

    :meth:`Flight.summary`, the compiled batch of the studies and the study rows all build their
    summaries here: the keys of :data:`SUMMARY_KEYS` in that order, every float a Python float
    and a non-finite one ``None`` (JSON has no NaN).

    Parameters
    ----------
    values : mapping
        A value for every key of :data:`SUMMARY_KEYS` (others are ignored).
    """
    out: dict[str, Any] = {}
    for key in SUMMARY_KEYS:
        value = values[key]
        if isinstance(value, float):
            value = float(value) if math.isfinite(value) else None
        out[key] = value
    return out


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


class _Series(dict):
    """A flight's series: a dict that cannot be changed (its arrays are read-only too), so that
    a flight's summary always describes its series. Pickles and copies as a dict does."""

    def _refuse(self, *args: Any, **kwargs: Any) -> None:
        raise TypeError("Flight.series is read-only: copy it first (dict(flight.series))")

    __setitem__ = __delitem__ = __ior__ = _refuse  # type: ignore[assignment]
    clear = pop = popitem = setdefault = update = _refuse  # type: ignore[assignment]

    def __reduce__(self):
        return (_Series, (dict(self),))


@dataclass(frozen=True, eq=False, repr=False)
class Flight:
    """One simulated flight.

    Attributes
    ----------
    series : dict of ndarray
        Time series (read-only arrays) keyed by :data:`SERIES_KEYS`, positions in the *throw
        frame*: x along the initial heading, y to the thrower's left, z up, origin on the ground
        below the release point.
    state : ndarray (n, m)
        The model's raw state vector at each time (layout in the model's kernel module).
    status : str
        ``"returned"`` or the reason the flight ended (``end_reason``).
    message : str
        A readable sentence about how the flight ended.
    events : tuple of (str, float)
        Named events with their times [s].
    config : Config
        The validated input, as simulated.
    cl0_plus_used : float
        Cl0+ used (the trimmed value when ``model.trim``).
    returned_index : int or None
        Index of the closest approach when the flight returned.
    nfev : int
        Right-hand-side evaluations.
    warnings : tuple of str
        Model warnings raised during the flight (also emitted with ``warnings.warn``).
    version : str
        boomsim version that made it.
    """

    series: dict[str, np.ndarray]
    state: np.ndarray
    status: str
    message: str
    events: tuple[tuple[str, float], ...]
    config: Config
    cl0_plus_used: float
    returned_index: int | None = None
    nfev: int = 0
    warnings: tuple[str, ...] = ()
    version: str = __version__
    extra: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "series", _Series((k, _frozen(v)) for k, v in self.series.items()))
        object.__setattr__(self, "state", _frozen(self.state))

    def __eq__(self, other: object) -> bool:
        """The same flight: the same config, outcome and every sample of every series and of the
        state, bit for bit (arrays compared whole, not element-wise)."""
        if not isinstance(other, Flight):
            return NotImplemented
        scalars = ("status", "message", "events", "config", "returned_index", "warnings")
        if any(getattr(self, k) != getattr(other, k) for k in scalars):
            return False
        if self.series.keys() != other.series.keys():
            return False
        same = np.array_equal(self.state, other.state, equal_nan=True)
        return same and all(
            np.array_equal(v, other.series[k], equal_nan=True) for k, v in self.series.items()
        )

    __hash__ = None  # type: ignore[assignment]  # its arrays are not hashable

    def __reduce__(self):
        """Pickled and copied through ``__init__``, so that the copy's arrays are read-only too
        (a restored ``__dict__`` would hold numpy's writable unpickled arrays)."""
        return (type(self), tuple(getattr(self, f.name) for f in fields(self)))

    def __repr__(self) -> str:
        """One line: the model, how it ended, its length (``print`` of the arrays filled a
        screen: ``series`` and ``state`` hold them)."""
        t = self.series.get("t_s")
        duration = float(t[-1]) if t is not None and t.size else 0.0
        samples = 0 if t is None else t.size
        return (
            f"Flight(model={self.config.model.name!r}, status={self.status!r}, "
            f"{duration:.2f} s, {samples} samples)"
        )

    # -- convenience accessors
    @property
    def t(self) -> np.ndarray:
        """Time [s]."""
        return self.series["t_s"]

    @property
    def returned(self) -> bool:
        return self.returned_index is not None

    def summary(self) -> dict[str, Any]:
        """The flight in numbers: the keys of :data:`SUMMARY_KEYS` (JSON-serialisable)."""
        s = self.series
        i = self.returned_index if self.returned_index is not None else len(s["t_s"]) - 1
        dist = np.hypot(s["x_m"], s["y_m"])
        values: dict[str, Any] = {
            "returned": self.returned,
            "flight_time_s": float(s["t_s"][i]),
            "end_reason": self.status,
            "miss_distance_m": float(dist[i]),
            "theta_return_deg": float(s["theta_deg"][i]),
            "speed_return_mps": float(s["speed_mps"][i]),
            "spin_return_hz": float(s["spin_hz"][i]),
            "theta_launch_deg": float(s["theta_deg"][0]),
            "max_range_m": float(dist.max()),
            "x_max_m": float(s["x_m"].max()),
            "x_min_m": float(s["x_m"].min()),
            "y_max_m": float(s["y_m"].max()),
            "y_min_m": float(s["y_m"].min()),
            "max_height_m": float(s["z_m"].max()),
            "cl0_plus_used": float(self.cl0_plus_used),
            "max_misalignment_deg": float(np.nanmax(np.abs(s["misalignment_deg"])))
            if np.any(np.isfinite(s["misalignment_deg"]))
            else None,
            "model": self.config.model.name,
        }
        return make_summary(values)

    def _repr_html_(self) -> str:
        """Jupyter's view: the summary table beside a small top view (escaped, inline SVG)."""
        from boomsim._html import html_table, top_view_svg, view

        s = self.series
        rows = [(k, SUMMARY_LABELS.get(k, k), v) for k, v in self.summary().items()]
        table = html_table(rows, ("key", "quantity", "value"))
        title = f"Flight ({self.config.model.name} model): {self.status}"
        return view(title, table, top_view_svg(s["x_m"], s["y_m"]), note=self.message)

    def report(self, path: str | Path, *, title: str = "boomsim flight") -> Path:
        """Write a self-contained HTML report of the flight (only delegates).

        :func:`boomsim.plotting.report.flight_report`: the 3D path, top view, layover, the
        summary, the config as TOML and the version, every script inlined (opens offline).

        Parameters
        ----------
        path : str or Path
            The ``.html`` file; its folder must exist. Written whole or not at all.
        title : str
            The page's title (escaped).

        Returns
        -------
        Path
            ``path``.
        """
        # Found by name when called, like animate: the result layer does not depend on plotting.
        report = importlib.import_module("boomsim.plotting.report")
        return report.flight_report({self.config.model.name: self}, title=title).write(path)

    def to_dataframe(self) -> pd.DataFrame:
        """The time series as a table, one row per output time."""
        import pandas as pd

        return pd.DataFrame({k: np.asarray(v) for k, v in self.series.items()})

    def to_pandas(self) -> pd.DataFrame:
        """:meth:`to_dataframe` under the name the study results use (``SweepResult.to_pandas``)."""
        return self.to_dataframe()

    def metadata(self) -> dict[str, Any]:
        """Everything but the series: summary, events, status, config, version."""
        return {
            "summary": self.summary(),
            "status": self.status,
            "message": self.message,
            "events": [list(e) for e in self.events],
            "warnings": list(self.warnings),
            "returned_index": self.returned_index,
            "cl0_plus_used": self.cl0_plus_used,
            "nfev": self.nfev,
            "version": self.version,
            "config": self.config.to_dict(),
            "state_columns": self.extra.get("state_columns", []),
        }

    def animate(
        self, path: str | Path, *, fps: int = 20, max_frames: int = 150, dpi: int = 100
    ) -> Path:
        """Write an animation of the flight, ``.gif`` or ``.mp4`` (only delegates).

        The 3D path with the disc at each instant, a fading trail, the thrower, a clock and the
        layover angle 90° − θ: :func:`boomsim.plotting.animation.animate_flight`, whose
        parameters these are. An MP4 needs ``pip install 'boomsim[video]'``.

        Parameters
        ----------
        path : str or Path
            The file, ending in ``.gif`` or ``.mp4``; its folder must exist.
        fps : int
            Frames per second [1/s].
        max_frames : int
            Most frames [-]: the flight is resampled to at most this many, however long.
        dpi : int
            Pixels per inch of the 6.4 × 4.8 inch frame [1/in].

        Returns
        -------
        Path
            ``path``.
        """
        # Found by name when called: the result layer does not depend on plotting (nor import
        # matplotlib), so this forwarder adds no edge to the layers or to the import graph.
        animation = importlib.import_module("boomsim.plotting.animation")
        return animation.animate_flight(self, path, fps=fps, max_frames=max_frames, dpi=dpi)

    def save(self, path: str | Path) -> SavedFlight:
        """Write the series as CSV (``.csv``) or Parquet (``.parquet``) plus ``<name>.json``.

        Both files are written under temporary names and renamed when both are complete, so a
        failure leaves neither half-written.

        Parameters
        ----------
        path : str or Path
            The table's file, ending in ``.csv`` or ``.parquet``; the metadata goes beside it
            with the suffix ``.json``. A ``.csv`` and a ``.parquet`` of one name share it: a
            second flight saved under the other suffix replaces it, and :func:`load_flight`
            then refuses the first table.

        Returns
        -------
        SavedFlight
            ``(table, metadata)``: the two paths written.
        """
        path = Path(path)
        if path.suffix not in (".csv", ".parquet"):
            raise ValueError(f"save: path must end in .csv or .parquet, got {path.name!r}")
        meta_path = path.with_suffix(".json")
        table = self.to_dataframe()
        metadata = json.dumps(self.metadata(), indent=2)
        with atomic_file(path) as tmp_table, atomic_file(meta_path) as tmp_meta:
            if path.suffix == ".parquet":
                table.to_parquet(tmp_table, index=False)
            else:
                table.to_csv(tmp_table, index=False)
            tmp_meta.write_text(metadata, encoding="utf-8")
        return SavedFlight(path, meta_path)


def load_flight(path: str | Path) -> Flight:
    """Read a flight written by :meth:`Flight.save` (the raw state is not stored: empty)."""
    import pandas as pd

    path = Path(path)
    data = io.BytesIO(read_bounded_bytes(path, limit=MAX_FLIGHT_BYTES, what="flight table"))
    table = (
        pd.read_parquet(data) if path.suffix == ".parquet" else pd.read_csv(data, low_memory=False)
    )
    meta_text = read_bounded_text(
        path.with_suffix(".json"), limit=MAX_FLIGHT_BYTES, what="flight metadata file"
    )
    meta = json.loads(meta_text)
    flight = Flight(
        series={k: table[k].to_numpy() for k in table.columns},
        state=np.empty((len(table), 0)),
        status=meta["status"],
        message=meta["message"],
        events=tuple((str(n), float(t)) for n, t in meta["events"]),
        config=config_from_dict(meta["config"]),
        cl0_plus_used=meta["cl0_plus_used"],
        returned_index=meta["returned_index"],
        nfev=meta["nfev"],
        warnings=tuple(meta["warnings"]),
        version=meta["version"],
        extra={"state_columns": meta.get("state_columns", [])},
    )
    if not _describes(flight, meta.get("summary")):
        raise ValueError(
            f"{path.with_suffix('.json').name} does not describe {path.name}: its summary is "
            "another flight's (a .csv and a .parquet of one name share the .json, so saving a "
            "second flight under the other suffix replaced it)"
        )
    return flight


def _describes(flight: Flight, stored: Mapping[str, Any] | None) -> bool:
    """Whether a saved summary is the loaded table's own (the keys both have; the table's floats
    read back within 1e-9: a CSV's parser may round the last bit)."""
    if stored is None:
        return True
    try:
        summary = flight.summary()
    except (IndexError, ValueError):  # a return index past the table's end
        return False
    for key in summary.keys() & stored.keys():
        mine, theirs = summary[key], stored[key]
        if isinstance(mine, float) and isinstance(theirs, float):
            if not math.isclose(mine, theirs, rel_tol=1e-9, abs_tol=1e-12):
                return False
        elif mine != theirs:
            return False
    return True
