"""The sections' polar tables stacked for the 6-DOF kernel (docs/bet.md, "Kernel parameters").

Several tabulated sections (one per arm) share one (K, 4, m) stack on one incidence grid, the
union of theirs, onto which each table is resampled without changing its interpolant; used by
:func:`boomsim.models.bet.params.pack_params`.
"""

from __future__ import annotations

import numpy as np


def union_grid(grids) -> np.ndarray:
    """The ascending union of incidence grids [rad]; equal grids give the first as it is."""
    grids = [np.asarray(g, dtype=float) for g in grids]
    first = grids[0]
    if all(g.shape == first.shape and np.all(g == first) for g in grids[1:]):
        return first
    return np.unique(np.concatenate(grids))


def resample(table: np.ndarray, grid: np.ndarray) -> np.ndarray:
    """A (k, 4, m) table stack on the incidence ``grid`` [rad], a superset of its own.

    Linear interpolation between a table's breakpoints, evaluated at a superset of them, leaves
    the interpolant unchanged (each new point lies on the segment it splits), and beyond the
    table's ends the kernel holds the end values as :func:`numpy.interp` does: the stack on
    ``grid`` interpolates to the same coefficients at every incidence, to rounding. A table
    already on ``grid`` is returned as it is.
    """
    if table.shape[2] == grid.size and np.all(table[0, 0] == grid):
        return table
    out = np.empty((table.shape[0], 4, grid.size))
    out[:, 0] = grid
    for j in range(table.shape[0]):
        for row in (1, 2, 3):
            out[j, row] = np.interp(grid, table[j, 0], table[j, row])
    return out


def stack_sections(sections) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The kernel tables of several tabulated sections in one stack.

    Each section holds ``2k`` consecutive tables of the stack: its ``k`` forward tables by
    ascending Reynolds number, then its ``k`` reversed ones, all on one incidence grid (the union
    of the sections' grids of both flows, :func:`resample`). Returns ``(polars, log_re,
    ranges)``: the (K, 4, m) stack, the (K,) log Reynolds numbers, and (len(sections), 2) the
    first table and the number of Reynolds numbers ``k`` of each section. A section whose two
    flows share a grid with the others keeps its tables' values as they are.
    """
    tables = [section.tables() for section in sections]
    grid = union_grid(t[flow][0, 0] for t in tables for flow in (0, 1))
    blocks, logs, first = [], [], []
    start = 0
    for fwd, rev, log_re in tables:
        first.append(start)
        for table in (fwd, rev):
            blocks.append(resample(table, grid))
            logs.append(log_re)
            start += table.shape[0]
    counts = [t[2].size for t in tables]
    ranges = np.column_stack([first, counts]).astype(float)
    return np.ascontiguousarray(np.concatenate(blocks)), np.concatenate(logs), ranges
