"""From a plan outline to arms: the medial axis, the hub, each arm's reference line and chord.

The outline is a shapely Polygon in metres, seen from the top (``+z`` toward the viewer), of the
**right-handed** boomerang (a left-handed one is given as its mirror image, ``y → −y``).

Holes are filled first: they count in the plate's mass properties (``from_outline``), not in
the arms.

1. **Medial axis.** The outside boundary is sampled every ``span/400``; the Voronoi edges of the
   samples that lie inside the shape approximate its medial axis (shapely's
   ``voronoi_diagram``). The short side branches that run into convex corners are pruned: a
   leaf branch shorter than ``2.5×`` the inscribed radius where it joins the rest is removed,
   round after round, while each junction keeps one branch.
2. **Hub.** The leaves of the pruned axis are the arm tips. Three or more: the hub is the
   junction with the largest inscribed circle. Two (a two-blader): the hub is the elbow, the
   point of the axis path farthest from the tip-to-tip line, or the path's middle when the path
   bends by less than 10 % of its length (a straight stick).
3. **Arms.** Each arm is a straight reference line from the hub toward its tip, the leaf of the
   medial axis extended along its last direction to the outline. The chord is the width of the
   shape across that line (a cut perpendicular to it, the piece through the line), measured at
   20 stations beyond twice the hub's inscribed radius, cuts wider than 1.5× the median
   (those that run into a neighbouring arm near the hub) left out, and fitted linear from root
   to tip (the ``Arm`` taper). The line is shifted sideways to the mean mid-chord point of the cuts.
4. **Leading edges.** A right-handed boomerang spins counter-clockwise seen from the top, so each
   arm's leading edge is on its left, the side ``z × d`` the spin drives into.
"""

from __future__ import annotations

import heapq
import itertools
import math
from dataclasses import dataclass

import numpy as np

__all__ = ["ArmFit", "OutlineArms", "find_arms", "span_of"]

_PRUNE = 2.5
_STATIONS = 20
#: Vertices past which the outline is simplified (to 10⁻⁵ of its span) for the medial axis.
_SKELETON_VERTICES = 2000
#: Hull vertices up to which the span is the largest of all pairwise distances (else calipers).
_SPAN_ALL_PAIRS = 2000


@dataclass(frozen=True)
class ArmFit:
    """One arm found in an outline (in the outline's coordinates, body axes).

    Attributes
    ----------
    length_m : float
        Root (hub) to tip along the reference line [m].
    azimuth_deg : float
        Direction of the reference line, counter-clockwise from ``+x`` [deg].
    root_chord_m, tip_chord_m : float
        Linear fit of the width across the line [m].
    root_offset_m : tuple of float
        Root of the reference line (x, y) [m].
    axis_m : ndarray (k, 2)
        The medial-axis path from the hub to the tip [m] (for drawings).
    """

    length_m: float
    azimuth_deg: float
    root_chord_m: float
    tip_chord_m: float
    root_offset_m: tuple[float, float]
    axis_m: np.ndarray


@dataclass(frozen=True)
class OutlineArms:
    """The arms of an outline and the hub they start from.

    Attributes
    ----------
    hub_m : tuple of float
        The hub in the outline's coordinates [m]; the arms' coordinates are relative to it.
    hub_radius_m : float
        Inscribed radius at the hub [m].
    arms : tuple of ArmFit
    """

    hub_m: tuple[float, float]
    hub_radius_m: float
    arms: tuple[ArmFit, ...]


def span_of(polygon) -> float:
    """Largest distance between two points of the shape (tip to tip) [m]."""
    from shapely.geometry.polygon import orient

    hull = polygon.convex_hull
    if hull.geom_type != "Polygon":  # a degenerate shape: its hull is a line or a point
        xy = np.asarray(hull.coords)[:, :2]
        return float(np.hypot(*np.ptp(xy, axis=0))) if len(xy) > 1 else 0.0
    xy = np.asarray(orient(hull, 1.0).exterior.coords)[:-1, :2]
    if len(xy) <= _SPAN_ALL_PAIRS:
        d = xy[:, None, :] - xy[None, :, :]
        return float(np.sqrt(np.max(np.einsum("ijk,ijk->ij", d, d))))
    return _calipers(xy)


def _calipers(xy: np.ndarray) -> float:
    """Diameter of a convex polygon (counter-clockwise vertices) by rotating calipers, O(n)."""
    n = len(xy)

    def reach(a: np.ndarray, edge: np.ndarray, k: int) -> float:  # twice the triangle's area
        return abs(edge[0] * (xy[k % n][1] - a[1]) - edge[1] * (xy[k % n][0] - a[0]))

    best, j = 0.0, 1
    for i in range(n):
        a, b = xy[i], xy[(i + 1) % n]
        edge = b - a
        steps = 0
        while reach(a, edge, j + 1) > reach(a, edge, j) and steps < n:
            j, steps = (j + 1) % n, steps + 1
        for p in (a, b):
            best = max(best, float(np.hypot(*(xy[j] - p))))
    return best


def _skeleton(polygon, span: float) -> tuple[np.ndarray, dict[int, dict[int, float]]]:
    """Medial-axis graph: node coordinates and adjacency ``{node: {neighbour: length}}``."""
    import shapely
    from shapely.geometry import MultiPoint

    if shapely.get_num_coordinates(polygon) > _SKELETON_VERTICES:
        # A densely drawn outline: GEOS's Voronoi diagram slows to minutes on thousands of
        # (nearly) cocircular vertices, and the medial axis needs no more than the samples.
        polygon = polygon.simplify(span * 1e-5, preserve_topology=True)
    dense = shapely.segmentize(polygon, span / 400.0)
    samples = shapely.get_coordinates(dense.boundary)
    edges = shapely.get_parts(shapely.voronoi_polygons(MultiPoint(samples), only_edges=True))
    shapely.prepare(polygon)
    edges = edges[shapely.contains(polygon, edges)]
    ends = np.array([shapely.get_coordinates(e)[[0, -1]] for e in edges]).reshape(-1, 2)
    keys = np.round(ends / (span * 1e-9)).astype(np.int64)
    _, index, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    nodes = ends[index]
    adjacency: dict[int, dict[int, float]] = {}
    for k in range(len(edges)):
        a, b = int(inverse[2 * k]), int(inverse[2 * k + 1])
        if a == b:
            continue
        length = float(np.hypot(*(nodes[a] - nodes[b])))
        adjacency.setdefault(a, {})[b] = length
        adjacency.setdefault(b, {})[a] = length
    return nodes, adjacency


def _branch(adjacency, leaf: int) -> tuple[list[int], float]:
    """Walk from a leaf to the first node whose degree is not 2: its nodes and length."""
    path, length, previous, node = [leaf], 0.0, -1, leaf
    while True:
        nxt = [n for n in adjacency[node] if n != previous]
        if not nxt:
            return path, length
        length += adjacency[node][nxt[0]]
        previous, node = node, nxt[0]
        path.append(node)
        if len(adjacency[node]) != 2:
            return path, length


def _prune(adjacency, radius: np.ndarray) -> None:
    """Remove short leaf branches (corner spurs) in place, each junction keeping one branch."""
    while True:
        leaves = [n for n, nb in adjacency.items() if len(nb) == 1]
        spurs: dict[int, list[tuple[float, list[int]]]] = {}
        for leaf in leaves:
            path, length = _branch(adjacency, leaf)
            junction = path[-1]
            if len(adjacency[junction]) >= 3 and length < _PRUNE * radius[junction]:
                spurs.setdefault(junction, []).append((length, path))
        removed = False
        for junction, found in spurs.items():
            found.sort(key=lambda item: item[0])
            for _length, path in found[: len(adjacency[junction]) - 1]:
                for a, b in itertools.pairwise(path):
                    adjacency[a].pop(b, None)
                    adjacency[b].pop(a, None)
                for n in path[:-1]:
                    if not adjacency.get(n):
                        adjacency.pop(n, None)
                removed = True
        if not removed:
            return


def _shortest_path(adjacency, start: int, goal: int) -> list[int]:
    dist = {start: 0.0}
    back: dict[int, int] = {}
    queue = [(0.0, start)]
    while queue:
        d, node = heapq.heappop(queue)
        if node == goal:
            break
        if d > dist.get(node, math.inf):
            continue
        for nb, length in adjacency[node].items():
            if d + length < dist.get(nb, math.inf):
                dist[nb] = d + length
                back[nb] = node
                heapq.heappush(queue, (d + length, nb))
    if goal != start and goal not in back:
        raise ValueError(
            "the outline's centreline falls apart in pieces (the shape is too thin somewhere to "
            "follow); draw it with smoother edges or fewer narrow notches"
        )
    path = [goal]
    while path[-1] != start:
        path.append(back[path[-1]])
    return path[::-1]


def _line_fit(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Point and unit direction of the least-squares line through ``points``."""
    centre = points.mean(axis=0)
    _, _, vt = np.linalg.svd(points - centre)
    return centre, vt[0]


def _elbow(points: np.ndarray, polygon) -> np.ndarray:
    """The hub of a two-blader's axis path (module docstring, step 2).

    The bend is the point of the path farthest from the tip-to-tip line; where the straight lines
    fitted to the outer 70 % of each side meet inside the outline, that point is the hub instead
    (the elbow of two straight arms, whatever the medial axis does in the corner).
    """
    from shapely.geometry import Point

    a, b = points[0], points[-1]
    chord = b - a
    cross = np.abs(chord[0] * (points[:, 1] - a[1]) - chord[1] * (points[:, 0] - a[0]))
    distance = cross / max(float(np.hypot(*chord)), 1e-300)
    steps = np.hypot(*np.diff(points, axis=0).T)
    s = np.concatenate([[0.0], np.cumsum(steps)])
    length = float(s[-1])
    if distance.max() < 0.1 * length:
        return np.array(
            [np.interp(length / 2, s, points[:, 0]), np.interp(length / 2, s, points[:, 1])]
        )
    k = int(np.argmax(distance))
    left, right = points[: k + 1], points[k:]
    p1, d1 = _line_fit(left[: max(int(0.7 * len(left)), 2)])
    p2, d2 = _line_fit(right[len(right) - max(int(0.7 * len(right)), 2) :])
    det = d1[0] * (-d2[1]) - d1[1] * (-d2[0])
    if abs(det) > 1e-6:
        t = ((p2 - p1)[0] * (-d2[1]) - (p2 - p1)[1] * (-d2[0])) / det
        meet = p1 + t * d1
        if polygon.contains(Point(meet)):
            return meet
    return points[k]


def _tip(polygon, axis: np.ndarray, span: float) -> np.ndarray:
    """Where the axis path, extended along its last direction, leaves the outline."""
    from shapely.geometry import LineString, Point

    end = axis[-1]
    back = axis[max(0, int(0.85 * (len(axis) - 1)))]
    direction = end - back
    if np.hypot(*direction) == 0:
        return end
    direction = direction / np.hypot(*direction)
    ray = LineString([end, end + 2.0 * span * direction])
    hit = ray.intersection(polygon.exterior)
    if hit.is_empty:
        return end
    points = np.array([[g.x, g.y] for g in getattr(hit, "geoms", [hit]) if isinstance(g, Point)])
    if len(points) == 0:
        return end
    return points[np.argmin(np.hypot(*(points - end).T))]


def _chords(polygon, root: np.ndarray, d: np.ndarray, length: float, s0: float, span: float):
    """Width across the line and mid-chord offset at stations beyond ``s0`` (ndarrays)."""
    from shapely.geometry import LineString, Point

    n = np.array([-d[1], d[0]])
    s_all = s0 + (np.arange(_STATIONS) + 0.5) / _STATIONS * (length - s0)
    s_used, widths, offsets = [], [], []
    for s in s_all:
        p = root + s * d
        cut = LineString([p - span * n, p + span * n]).intersection(polygon)
        pieces = [g for g in getattr(cut, "geoms", [cut]) if isinstance(g, LineString)]
        pieces = [g for g in pieces if g.length > 0]
        if not pieces:
            continue
        piece = min(pieces, key=lambda g: g.distance(Point(p)))
        ends = np.asarray(piece.coords)[[0, -1]]
        along = (ends - p) @ n
        s_used.append(s)
        widths.append(float(abs(along[1] - along[0])))
        offsets.append(float(0.5 * (along[0] + along[1])))
    return np.array(s_used), np.array(widths), np.array(offsets)


def _fit_arm(polygon, hub, axis, hub_radius, span) -> ArmFit | None:
    tip = _tip(polygon, axis, span)
    length = float(np.hypot(*(tip - hub)))
    if length <= 0:
        return None
    d = (tip - hub) / length
    s0 = min(2.0 * hub_radius, 0.5 * length)
    s, widths, offsets = _chords(polygon, hub, d, length, s0, span)
    keep = widths <= 1.5 * np.median(widths) if len(widths) else widths > 0
    s, widths, offsets = s[keep], widths[keep], offsets[keep]  # cuts into a neighbouring arm
    if len(s) < 3:
        return None
    slope, intercept = np.polyfit(s / length, widths, 1)
    mean_width = float(np.mean(widths))
    root_chord = max(float(intercept), 0.2 * mean_width)
    tip_chord = max(float(intercept + slope), 0.2 * mean_width)
    shift = float(np.mean(offsets)) * np.array([-d[1], d[0]])
    root = hub + shift
    return ArmFit(
        length_m=length,
        azimuth_deg=round(math.degrees(math.atan2(d[1], d[0])), 9) % 360.0,
        root_chord_m=root_chord,
        tip_chord_m=tip_chord,
        root_offset_m=(float(root[0]), float(root[1])),
        axis_m=np.vstack([axis, tip]),
    )


def find_arms(polygon) -> OutlineArms:
    """The arms of a right-handed outline seen from the top (module docstring).

    Parameters
    ----------
    polygon : shapely Polygon
        The outline [m].

    Returns
    -------
    OutlineArms
        Hub and arms, the arms' coordinates relative to the outline's origin (not the hub).
        Raises ``ValueError`` when the shape has fewer than two arms (an arm must be at least
        twice as long as it is wide).
    """
    import shapely

    # the arms are the outside's: a hole (a lightening hole at the hub) counts in the plate's
    # mass properties, not in the centreline, which it had bent (a hub 28 mm off on a
    # tri-blader with an 8 mm centre hole, a new user's trial), nor in the chords
    polygon = shapely.Polygon(polygon.exterior)
    span = span_of(polygon)
    nodes, adjacency = _skeleton(polygon, span)
    radius = shapely.distance(polygon.boundary, shapely.points(nodes))
    _prune(adjacency, radius)
    leaves = [n for n, nb in adjacency.items() if len(nb) == 1]
    if len(leaves) < 2:
        raise ValueError("the outline has no arms (its centreline has fewer than two ends)")
    if len(leaves) == 2:
        path = _shortest_path(adjacency, leaves[0], leaves[1])
        hub = _elbow(nodes[path], polygon)
        hub_node = path[int(np.argmin(np.hypot(*(nodes[path] - hub).T)))]
    else:
        junctions = [n for n, nb in adjacency.items() if len(nb) >= 3]
        hub_node = max(junctions, key=lambda n: radius[n])
        hub = nodes[hub_node]
    hub_radius = float(shapely.distance(polygon.boundary, shapely.Point(hub)))
    arms = []
    for leaf in leaves:
        axis = nodes[_shortest_path(adjacency, hub_node, leaf)]
        axis = np.vstack([hub, axis[1:]]) if len(axis) > 1 else axis
        arm = _fit_arm(polygon, hub, axis, hub_radius, span)
        if arm is not None and arm.length_m >= 2.0 * 0.5 * (arm.root_chord_m + arm.tip_chord_m):
            arms.append(arm)
    if len(arms) < 2:
        raise ValueError(
            f"the outline has no arms: {len(arms)} part(s) at least twice as long as wide "
            "(a boomerang needs two or more)"
        )
    arms.sort(key=lambda a: a.azimuth_deg % 360.0)
    return OutlineArms(
        hub_m=(float(hub[0]), float(hub[1])), hub_radius_m=hub_radius, arms=tuple(arms)
    )
