"""Resumable study output: finished chunks as Parquet part files, keyed by case index.

Next to the output ``results.parquet`` (or ``.csv``) a folder ``results.parquet.parts/`` holds
``study.json`` (a fingerprint of the study: kind, base config, every case's changes) and one
``part-<first case>-<n>.parquet`` per finished chunk, each written to a temporary name and
renamed, so a killed run never leaves half a part. A rerun with the same output and the same study
reads the parts, skips their cases and computes only the rest. A different study on the same
output is refused rather than mixed in while the study there is unfinished (its parts are work
a rerun would resume); once that study has written its table (``study.json``'s ``finished``), or
where it left no part, a different study replaces its store, as it replaces the output file.
While a study runs it holds the store's lock (:mod:`boomsim.studies._lock`): a second run on
the same output, the same study or another, is refused at once.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import pandas as pd

from boomsim._io import read_bounded_text
from boomsim._version import __version__
from boomsim.studies._engine import normalize
from boomsim.studies._lock import StoreLock

SUFFIXES = (".parquet", ".csv")


def check_out(out: str | Path) -> Path:
    """The output path, checked to end in ``.parquet`` or ``.csv``."""
    out = Path(out)
    if out.suffix not in SUFFIXES:
        raise ValueError(f"--out {out}: the study table must end in .parquet or .csv")
    return out


def _columns() -> list[str]:
    """The summary's keys, which every stored row holds."""
    from boomsim.flight import SUMMARY_KEYS

    return list(SUMMARY_KEYS)


def fingerprint(kind: str, base_config: dict[str, Any], cases: Sequence[dict[str, Any]]) -> str:
    """A hash of what a study computes (not how: backend and chunking do not change results).

    The config leaves ``solver.rtol/atol`` as ``None`` (the model's default), so the defaults
    themselves are part of the hash: parts flown at other default tolerances are not resumed.
    So are the summary's keys: parts stored before a key was added (``max_height_m``) would
    resume with that column empty; and the hash of boomsim's sources, since the version alone
    stays the same while the models change between releases.
    """
    from boomsim.config import Solver
    from boomsim.numerics.jit import sources_hash

    head = json.dumps(
        {
            "kind": kind,
            "version": __version__,
            "config": base_config,
            "n_cases": len(cases),
            "default_tolerances": Solver.DEFAULT_TOLERANCES,
            "columns": _columns(),
            "sources": sources_hash(),
        },
        sort_keys=True,
        default=repr,
    )
    digest = hashlib.sha256(head.encode())
    for i in range(len(cases)):  # case by case: no text of the whole study in memory
        digest.update(json.dumps(cases[i], sort_keys=True, default=repr).encode())
    return digest.hexdigest()


class PartStore:
    """The part-file folder of one study output (see the module docstring)."""

    def __init__(self, out: str | Path, print_: str, kind: str, n_cases: int) -> None:
        self.out = check_out(out)
        self.folder = self.out.with_name(self.out.name + ".parts")
        self.fingerprint = print_
        self.kind = kind
        self.n_cases = n_cases
        self.lock = StoreLock(self.folder, self.out)

    def open(self) -> None:
        """Create the folder, or check that the one there belongs to this same study; hold its
        lock until :meth:`close` (another run writing there is refused)."""
        if self.out.is_dir():  # refused before any flight, not when the table is written
            raise ValueError(f"--out {self.out}: is a folder; the study table is a file")
        self.lock.holding(self._check)

    def close(self) -> None:
        """Release the store's lock (the study is over, finished or not)."""
        self.lock.release()

    def _check(self) -> None:
        meta_path = self.folder / "study.json"
        if meta_path.exists():
            text = read_bounded_text(meta_path, limit=1_000_000, what="study metadata file")
            try:
                meta = json.loads(text)
            except json.JSONDecodeError:
                meta = None
            if not isinstance(meta, dict):
                raise ValueError(
                    f"--out {self.out}: {meta_path} is not a study's metadata (damaged?); "
                    f"remove {self.folder} to start the study afresh"
                )
            if meta.get("fingerprint") == self.fingerprint:
                return
            if meta.get("finished") is not True and self.parts():
                raise ValueError(
                    f"--out {self.out}: {self.folder} holds the parts of a different, unfinished "
                    "study (other config, keys, values or seed); rerun that study to finish it, "
                    "remove the folder, or choose another --out"
                )
            for part in self.folder.glob("part-*.parquet*"):  # a finished study's store
                part.unlink()
        self.folder.mkdir(parents=True, exist_ok=True)
        _atomic_write_text(meta_path, json.dumps(self._meta(finished=False), indent=2))

    def _meta(self, finished: bool) -> dict[str, Any]:
        return {
            "kind": self.kind,
            "fingerprint": self.fingerprint,
            "n_cases": self.n_cases,
            "version": __version__,
            "finished": finished,
        }

    def parts(self) -> list[Path]:
        return sorted(self.folder.glob("part-*.parquet"))

    def read_done(self, keys: Sequence[str]) -> pd.DataFrame | None:
        """Every case already written, or None."""
        parts = self.parts()
        if not parts:
            return None
        frame = pd.concat([pd.read_parquet(p) for p in parts], ignore_index=True)
        frame = frame.drop_duplicates("case", keep="first")
        return normalize(frame, keys)

    def write(self, chunk: pd.DataFrame) -> Path:
        """Write one finished chunk (atomically)."""
        first = int(chunk["case"].min())
        path = self.folder / f"part-{first:09d}-{len(chunk)}.parquet"
        tmp = path.with_name(path.name + ".tmp")
        chunk.to_parquet(tmp, index=False)
        os.replace(tmp, path)
        return path

    def write_table(self, table: pd.DataFrame) -> Path:
        """Write the whole study table to the output (Parquet or CSV by its suffix)."""
        self.out.parent.mkdir(parents=True, exist_ok=True)
        tmp = self.out.with_name(self.out.name + ".tmp")
        if self.out.suffix == ".parquet":
            table.to_parquet(tmp, index=False)
        else:
            table.to_csv(tmp, index=False)
        os.replace(tmp, self.out)
        _atomic_write_text(self.folder / "study.json", json.dumps(self._meta(True), indent=2))
        return self.out


def _atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    os.replace(tmp, path)
