"""Measured tracks: read, validate and hold the positions that :func:`boomsim.fit` compares with.

A track is a table with the columns ``t_s, x_m, y_m`` and optionally ``z_m`` (without it, a
*ground track*), plus optional per-sample uncertainties: ``sigma_m`` (the same for every
coordinate) or ``sigma_x_m, sigma_y_m[, sigma_z_m]``. Other columns are ignored. Samples may come
at any times (irregular, with gaps) as long as time increases strictly; the track may start after
the release and end before the catch. Its frame is the tracker's, not boomsim's: see
``docs/fitting.md``.

Every problem is one :class:`TrackError` (a ``ValueError``) naming the column, the row and the
value, never a NaN passed on.
"""

from __future__ import annotations

import io
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from boomsim._io import read_bounded_bytes

__all__ = [
    "MAX_DURATION_S",
    "MAX_FIELDS",
    "MAX_POINTS",
    "MAX_SPAN_M",
    "MIN_POINTS",
    "MIN_SIGMA_M",
    "Track",
    "TrackError",
    "as_track",
    "check_fields",
    "load_track",
    "sample_lines",
    "track_from_frame",
]

#: Fewest samples a fit can use.
MIN_POINTS = 5
#: Most samples a track may hold (a 1 kHz tracker over 200 s).
MAX_POINTS = 200_000
#: Most fields on one line of a CSV track: t, x, y, z and their σ take 8, named extras a few
#: more. Checked before pandas parses the text, whose cost grows with the fields of the widest
#: line (one line of 150,000 empty fields in a 300 kB upload took 17 s).
MAX_FIELDS = 64
#: Largest track file read [bytes].
MAX_TRACK_BYTES = 64_000_000
#: Largest extent of a track along any axis [m]: the longest boomerang throws reach ~240 m, so a
#: span of kilometres means positions in millimetres or centimetres.
MAX_SPAN_M = 500.0
#: The least a track must move from its first sample [m]: a stuck tracker's points are no flight.
MIN_MOVE_M = 1.0
#: Smallest uncertainty of a coordinate [m], a micrometre: a fit weights by 1/σ², which a σ of
#: 1e-300 overflows (found by a hostile-input trial: an HTTP 500).
MIN_SIGMA_M = 1e-6
#: Longest track [s] (the longest flight ``solver.max_time_s`` allows).
MAX_DURATION_S = 600.0

POSITION_COLUMNS = ("x_m", "y_m", "z_m")
SIGMA_COLUMNS = ("sigma_x_m", "sigma_y_m", "sigma_z_m")


class TrackError(ValueError):
    """A track that cannot be fitted; the message names the column, the row and the value."""


@dataclass(frozen=True)
class Track:
    """A measured flight, validated.

    Attributes
    ----------
    t_s : ndarray (n,)
        Sample times [s], strictly increasing (any clock; see ``frame.t0_s`` of the fit).
    positions_m : ndarray (n, d)
        Positions [m] in the tracker's frame: ``x, y`` (d = 2, a ground track) or ``x, y, z``
        (d = 3, z up from the ground).
    sigma_m : ndarray (n, d) or None
        One-sigma uncertainty of each coordinate [m], or None when the track gives none.
    source : str
        Where it came from (a file name or ``"table"``).
    """

    t_s: np.ndarray
    positions_m: np.ndarray
    sigma_m: np.ndarray | None = None
    source: str = "table"

    def __post_init__(self) -> None:
        for name in ("t_s", "positions_m", "sigma_m"):
            value = getattr(self, name)
            if value is not None:
                value = np.array(value, dtype=float)
                value.setflags(write=False)
                object.__setattr__(self, name, value)

    @property
    def n_points(self) -> int:
        return int(self.t_s.size)

    @property
    def has_z(self) -> bool:
        """True for a 3-D track, False for a ground track."""
        return self.positions_m.shape[1] == 3

    def to_dataframe(self) -> pd.DataFrame:
        """The track as a table with the input's column names."""
        d = self.positions_m.shape[1]
        data = {"t_s": self.t_s}
        data.update({POSITION_COLUMNS[i]: self.positions_m[:, i] for i in range(d)})
        if self.sigma_m is not None:
            data.update({SIGMA_COLUMNS[i]: self.sigma_m[:, i] for i in range(d)})
        return pd.DataFrame(data)


def _shown(raw: object) -> str:
    """A track value that is not a finite number, as a reader of the file wrote it: pandas reads
    an empty field and ``nan`` alike, and its numbers are numpy's (``np.float64(inf)``)."""
    if raw is None:
        return "empty"
    if isinstance(raw, float | np.floating | int | np.integer) and not isinstance(raw, bool):
        return "empty or nan" if math.isnan(raw) else str(float(raw))
    return repr(raw)


def _numeric(table: pd.DataFrame, column: str, where: str) -> np.ndarray:
    values = pd.to_numeric(table[column], errors="coerce").to_numpy(dtype=float)
    raw = table[column].to_numpy()
    for i, (v, r) in enumerate(zip(values, raw, strict=True)):
        if not math.isfinite(v):
            shown = _shown(r)
            shown = shown if len(shown) <= 40 else shown[:37] + "..."
            raise TrackError(
                f"{where}: {column} in row {i + 1} is not a finite number ({shown}); "
                "every sample needs finite values (leave a missing sample out, a gap is fine)"
            )
    return values


def _check_times(t: np.ndarray, where: str) -> None:
    steps = np.diff(t)
    bad = np.flatnonzero(steps <= 0.0)
    if bad.size:
        i = int(bad[0])
        raise TrackError(
            f"{where}: t_s must increase strictly, but row {i + 2} (t_s = {t[i + 1]:g}) does not "
            f"come after row {i + 1} (t_s = {t[i]:g}); sort the samples and drop duplicates"
        )
    duration = float(t[-1] - t[0])
    if duration > MAX_DURATION_S:
        raise TrackError(
            f"{where}: t_s spans {duration:,.6g} s, more than a flight lasts (at most "
            f"{MAX_DURATION_S:g} s): give the times in seconds, not milliseconds"
        )


def _check_span(positions: np.ndarray, where: str) -> None:
    moved = float(np.max(np.linalg.norm(positions - positions[0], axis=1)))
    if not moved >= MIN_MOVE_M:  # a fit "converged" on a stuck tracker (a thrower's trial)
        raise TrackError(
            f"{where}: the track does not move: every sample lies within {moved:.2g} m of the "
            f"first (a boomerang's track moves metres; at least {MIN_MOVE_M:g} m): a tracker "
            "held on one point, or positions not in metres?"
        )
    for i in range(positions.shape[1]):
        span = float(np.ptp(positions[:, i]))
        if span > MAX_SPAN_M:
            raise TrackError(
                f"{where}: {POSITION_COLUMNS[i]} spans {span:,.6g} m, more than a boomerang "
                f"flies (at most {MAX_SPAN_M:g} m): give the positions in metres, not "
                "millimetres or centimetres"
            )


def _sigmas(table: pd.DataFrame, d: int, where: str) -> np.ndarray | None:
    columns = set(table.columns)
    per_axis = [c for c in SIGMA_COLUMNS[:d] if c in columns]
    if "sigma_m" in columns and per_axis:
        raise TrackError(
            f"{where}: give either sigma_m or {', '.join(SIGMA_COLUMNS[:d])}, not both"
        )
    if "sigma_m" in columns:
        sigma = np.repeat(_numeric(table, "sigma_m", where)[:, None], d, axis=1)
        names = ["sigma_m"] * d
    elif per_axis:
        if len(per_axis) != d:
            missing = [c for c in SIGMA_COLUMNS[:d] if c not in columns]
            raise TrackError(f"{where}: per-axis uncertainties need {', '.join(missing)} too")
        sigma = np.column_stack([_numeric(table, c, where) for c in per_axis])
        names = per_axis
    else:
        return None
    bad = np.argwhere(~(sigma >= MIN_SIGMA_M) | (sigma > MAX_SPAN_M))
    if bad.size:
        row, col = (int(v) for v in bad[0])
        raise TrackError(
            f"{where}: {names[col]} in row {row + 1} = {sigma[row, col]:g}: an uncertainty must "
            f"be in [{MIN_SIGMA_M:g}, {MAX_SPAN_M:g}] m"
        )
    return sigma


def track_from_frame(table: pd.DataFrame, source: str = "table") -> Track:
    """Validate a table (columns as in the module docstring) into a :class:`Track`.

    Parameters
    ----------
    table : pandas.DataFrame
        ``t_s [s], x_m, y_m [m]``, optionally ``z_m [m]`` and ``sigma_m`` or
        ``sigma_x_m, sigma_y_m[, sigma_z_m]`` [m].
    source : str
        Name used in error messages (a file name).

    Returns
    -------
    Track

    Raises
    ------
    TrackError
        Missing columns, fewer than :data:`MIN_POINTS` rows, a value that is not a finite number,
        time not strictly increasing, or a span of kilometres (units).
    """
    where = f"track {source}"
    columns = [str(c).strip() for c in table.columns]
    table = table.set_axis(columns, axis=1)
    needed = ("t_s", "x_m", "y_m")
    missing = [c for c in needed if c not in columns]
    if missing:
        # a column name is the file's text: a line break or a control character is shown escaped
        names = [str(c) if str(c).isprintable() else repr(str(c)) for c in columns[:12]]
        found = ", ".join(names) + (" ..." if len(columns) > 12 else "") or "none"
        raise TrackError(
            f"{where}: missing column {', '.join(missing)} (needs t_s, x_m, y_m; optional z_m, "
            f"sigma_m or sigma_x_m/sigma_y_m/sigma_z_m; found {found})"
        )
    n = len(table)
    if n < MIN_POINTS:
        raise TrackError(f"{where}: {n} samples, a fit needs at least {MIN_POINTS}")
    _check_count(n, where)
    t = _numeric(table, "t_s", where)
    d = 3 if "z_m" in columns else 2
    positions = np.column_stack([_numeric(table, c, where) for c in POSITION_COLUMNS[:d]])
    _check_times(t, where)
    _check_span(positions, where)
    sigma = _sigmas(table, d, where)
    return Track(t_s=t, positions_m=positions, sigma_m=sigma, source=source)


#: The columns a track is read from (:func:`track_from_frame`); a Parquet file's others are not
#: read at all.
TRACK_COLUMNS = ("t_s", *POSITION_COLUMNS, "sigma_m", *SIGMA_COLUMNS)


def _read_parquet(data: io.BytesIO, name: str) -> pd.DataFrame:
    """The track's columns of a Parquet file, refused from its metadata alone when they could
    grow large once decoded.

    A Parquet file's metadata sizes its pages as encoded: a few bytes of run-length or dictionary
    encoding stand for gigabytes (a 2.5 MB file of 2,000 zero columns of 190,000 rows decoded to
    3 GB, a hostile-input trial). So the file may hold at most :data:`MAX_FIELDS` columns and
    :data:`MAX_POINTS` rows, only :data:`TRACK_COLUMNS` are read, and each must hold numbers (a
    text column's values have no bound)."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    file = pq.ParquetFile(data)
    meta, schema = file.metadata, file.schema_arrow
    _check_count(meta.num_rows, f"track {name}")
    if len(schema.names) > MAX_FIELDS:
        raise TrackError(
            f"track {name}: {len(schema.names):,} columns, at most {MAX_FIELDS} (a track's "
            "columns are t_s, x_m, y_m[, z_m] and their sigma_*)"
        )
    wanted = [n for n in schema.names if str(n).strip() in TRACK_COLUMNS]
    for column in wanted:
        kind = schema.field(column).type
        if not (pa.types.is_integer(kind) or pa.types.is_floating(kind)):
            raise TrackError(
                f"track {name}: column {column} holds {kind}, not numbers (a track's times and "
                "positions are numbers)"
            )
    if not {"t_s", "x_m", "y_m"} <= {str(n).strip() for n in wanted}:
        return pd.DataFrame(columns=schema.names)  # named as missing by track_from_frame
    data.seek(0)
    # without the pandas metadata: pandas reads the index it names as well, whatever its
    # type (a text index of 200,000 rows grew the process by a gigabyte: a review)
    return pq.read_table(data, columns=wanted, use_pandas_metadata=False).to_pandas()


def _check_count(n: int, where: str) -> None:
    if n > MAX_POINTS:
        raise TrackError(f"{where}: {n:,} samples, at most {MAX_POINTS:,} (thin the track)")


def _table_lines(text: str | bytes) -> Iterator[str | bytes]:
    """The lines of a CSV text that pandas reads here: neither blank nor a ``#`` comment, the
    header first (stripped)."""
    hash_: Any = b"#" if isinstance(text, bytes) else "#"  # the text's own type
    lines = (line.strip() for line in text.splitlines())
    return (line for line in lines if line and not line.startswith(hash_))


def sample_lines(text: str | bytes) -> int:
    """Samples of a CSV text as pandas reads it here, the header not counted (before parsing,
    so that the work of refusing a long track is bounded: pandas had grown to 951 MB on a 60 MB
    file of ten million samples)."""
    return max(sum(1 for _ in _table_lines(text)) - 1, 0)


def check_fields(text: str | bytes, where: str) -> None:
    """Refuse a CSV text with a line of more than :data:`MAX_FIELDS` comma-separated fields,
    before it is parsed (a quoted comma counts too: an upper bound, which is what matters)."""
    comma: Any = b"," if isinstance(text, bytes) else ","  # the text's own type
    widest = max((line.count(comma) for line in text.splitlines()), default=0) + 1
    if widest > MAX_FIELDS:
        raise TrackError(
            f"{where}: a line has {widest:,} fields, at most {MAX_FIELDS} (a track's columns are "
            "t_s, x_m, y_m[, z_m] and their sigma_*)"
        )
    _check_header(text, where)


def _check_header(text: str | bytes, where: str) -> None:
    """Refuse a header that names a column twice: pandas renames the second ``x_m`` to
    ``x_m.1``, and the track was read from the first without a word (a hostile-input trial);
    and one separated by semicolons or tabs (a European spreadsheet's CSV), which had read as
    one missing column (a thrower's trial)."""
    # its first lines, not the whole text again (check_fields split it once already)
    header = next(_table_lines(text[: 1 << 16]), None)
    if header is None:  # 64 kB of comments before it
        header = next(_table_lines(text), "")
    if isinstance(header, bytes):  # only the header decoded
        header = header.decode("utf-8", "replace")
    if "," not in header:
        for sep, said in ((";", "semicolons"), ("\t", "tabs")):
            if sep in header:
                raise TrackError(
                    f"{where}: its header {header[:80]!r} is separated by {said}; a track's "
                    "columns are separated by commas (save it as CSV with a comma as the "
                    "separator)"
                )
    names = [name.strip().strip('"').strip() for name in header.lstrip("\ufeff").split(",")]
    seen: set[str] = set()
    for name in names:
        if name in TRACK_COLUMNS and name in seen:
            raise TrackError(f"{where}: column {name} is given twice (each column once)")
        seen.add(name)


def _check_text(raw: bytes, where: str) -> None:
    """A CSV track file is UTF-8 (or ASCII) text: said so where a spreadsheet saved it
    otherwise (a thrower's trial: UTF-16 read as "'utf-8' codec can't decode byte 0xff")."""
    if raw[:2] in (b"\xff\xfe", b"\xfe\xff") or b"\x00" in raw[:4096]:
        raise TrackError(f"{where}: UTF-16 text; save the track as CSV in UTF-8")
    try:
        raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise TrackError(
            f"{where}: not UTF-8 text (byte {exc.start:,}); save the track as CSV in UTF-8"
        ) from None


def load_track(path: str | Path) -> Track:
    """Read a track from a CSV (``.csv``, ``.txt``) or Parquet (``.parquet``) file.

    Parameters
    ----------
    path : str or Path
        The file; its columns as in :func:`track_from_frame`.

    Returns
    -------
    Track
    """
    path = Path(path)
    name = path.name
    suffix = path.suffix.lower()
    if suffix not in (".parquet", ".csv", ".txt", ""):
        raise TrackError(f"track {name}: unknown file type {path.suffix!r} (.csv or .parquet)")
    data = io.BytesIO(
        read_bounded_bytes(path, limit=MAX_TRACK_BYTES, what="track file", error=TrackError)
    )
    try:
        if suffix == ".parquet":
            table = _read_parquet(data, name)
        else:
            _check_text(data.getvalue(), f"track {name}")
            check_fields(data.getvalue(), f"track {name}")
            _check_count(sample_lines(data.getvalue()), f"track {name}")  # before pandas
            # whole, not in chunks: a column of text in one chunk and numbers in another would be
            # a DtypeWarning (the size is bounded by MAX_TRACK_BYTES)
            table = pd.read_csv(data, comment="#", skipinitialspace=True, low_memory=False)
    except TrackError:
        raise
    except Exception as exc:  # pandas/pyarrow raise many kinds; each is one clear line here
        text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
        raise TrackError(f"track {name}: cannot be read as a table ({text})") from None
    return track_from_frame(table, source=name)


def as_track(track: Any) -> Track:
    """A :class:`Track` from a Track, a path, a DataFrame or a dict of columns."""
    if isinstance(track, Track):
        return track
    if isinstance(track, str | Path):
        return load_track(track)
    if isinstance(track, pd.DataFrame):
        return track_from_frame(track)
    if isinstance(track, dict):
        try:
            table = pd.DataFrame({k: np.atleast_1d(v) for k, v in track.items()})
        except ValueError as exc:
            raise TrackError(f"track: columns of different lengths ({exc})") from None
        return track_from_frame(table)
    raise TrackError(
        f"track: expected a Track, a file path, a DataFrame or a dict, got {type(track).__name__}"
    )
