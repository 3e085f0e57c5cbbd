"""Selig-format ``.dat`` section files: reading (with line-numbered errors) and writing."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from boomsim._io import read_bounded_text
from boomsim.airfoil._errors import AirfoilInputError, SectionFileError
from boomsim.airfoil.section import Section

__all__ = ["MAX_DAT_BYTES", "format_dat", "load_dat", "parse_dat"]

#: Largest section file read [bytes] (a Selig file of a few hundred points is ~10 kB).
MAX_DAT_BYTES = 1_000_000


def load_dat(path: str | Path) -> Section:
    """Read a Selig-format section file.

    The first line is the name; every further non-blank line holds ``x y`` (whitespace or comma
    separated), from the upper trailing edge over the leading edge to the lower trailing edge.
    Coordinates not already spanning ``0 ≤ x ≤ 1`` are scaled to unit chord with the leading edge
    (smallest ``x``) at ``x = 0``; ``y`` is not shifted and the section is not rotated.

    Parameters
    ----------
    path : str or Path
        File to read.

    Raises
    ------
    SectionFileError
        The file is missing, empty, in Lednicer format, or a line is not two finite numbers; the
        message names the file and the line number (1-based).
    """
    p = Path(path)
    text = read_bounded_text(
        p, limit=MAX_DAT_BYTES, what="section file", error=SectionFileError, errors="replace"
    )
    return parse_dat(text, source=str(p))


def parse_dat(text: str, source: str = "<string>") -> Section:
    """Parse the text of a Selig ``.dat`` file; see :func:`load_dat`."""
    lines = text.splitlines()
    if not lines or not lines[0].strip():
        raise SectionFileError(f"{source}, line 1: expected the section name, found a blank line")
    name = lines[0].strip()
    pts: list[tuple[float, float]] = []
    line_of: list[int] = []
    for i, raw in enumerate(lines[1:], start=2):
        s = raw.strip()
        if not s:
            continue
        parts = s.replace(",", " ").split()
        if len(parts) != 2:
            raise SectionFileError(
                f"{source}, line {i}: expected two numbers 'x y', found {raw.strip()!r}"
            )
        try:
            x, y = float(parts[0]), float(parts[1])
        except ValueError:
            raise SectionFileError(
                f"{source}, line {i}: {raw.strip()!r} is not a pair of numbers"
            ) from None
        if not (np.isfinite(x) and np.isfinite(y)):
            raise SectionFileError(f"{source}, line {i}: coordinates must be finite, got {s!r}")
        pts.append((x, y))
        line_of.append(i)
    if len(pts) < 7:
        raise SectionFileError(f"{source}: only {len(pts)} coordinate lines, need at least 7")
    xy = np.array(pts)
    if xy[0, 0] > 1.5 and float(xy[0, 0]).is_integer() and float(xy[0, 1]).is_integer():
        raise SectionFileError(
            f"{source}, line {line_of[0]}: looks like a Lednicer point count "
            f"({pts[0][0]:g} {pts[0][1]:g}); convert the file to Selig order"
        )
    x0, x1 = xy[:, 0].min(), xy[:, 0].max()
    chord = x1 - x0
    if chord <= 0.0:
        raise SectionFileError(f"{source}: all points have the same x; no chord")
    i_le = int(np.argmin(xy[:, 0]))
    if abs(x0) > 1e-9 or abs(x1 - 1.0) > 1e-9:  # not yet in chord units
        xy = (xy - [x0, 0.0]) / chord
    # Selig order: x decreases to the leading edge, then increases.
    dx = np.diff(xy[:, 0])
    for j in range(len(dx)):
        wrong = dx[j] > 0.0 if j < i_le else dx[j] < 0.0
        if wrong:
            raise SectionFileError(
                f"{source}, line {line_of[j + 1]}: x goes "
                f"{'forward' if j < i_le else 'backward'} on the "
                f"{'upper' if j < i_le else 'lower'} surface; expected Selig order "
                "(upper TE → LE → lower TE)"
            )
    try:
        return Section(name, xy)
    except AirfoilInputError as exc:
        raise SectionFileError(f"{source}: {exc}") from None


def format_dat(section: Section) -> str:
    """The section as Selig ``.dat`` text (name line, then ``x y`` per line)."""
    body = "\n".join(f"{x: .8f} {y: .8f}" for x, y in section.coordinates)
    return f"{section.name}\n{body}\n"
