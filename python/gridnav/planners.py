"""Grid planners: classic A* (4/8-neighbour) and the shared search loop's other neighbourhoods."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from . import _core
from ._validate import (check_bool, check_cell, check_choice, check_grid, check_int, check_point, check_real,
                        raise_if_invalid)

_HEURISTICS = {
    "auto": _core.HeuristicKind.AUTO,
    "zero": _core.HeuristicKind.ZERO,
    "dijkstra": _core.HeuristicKind.ZERO,
    "manhattan": _core.HeuristicKind.MANHATTAN,
    "octile": _core.HeuristicKind.OCTILE,
    "euclidean": _core.HeuristicKind.EUCLIDEAN,
    "chebyshev": _core.HeuristicKind.CHEBYSHEV,
}


def _budget_params(p: "_core.SearchParams", max_expansions: Optional[int], time_limit_s: Optional[float]) -> None:
    if max_expansions is not None:
        p.max_expansions = check_int(max_expansions, "max_expansions", minimum=1, maximum=2**64 - 1)
    if time_limit_s is not None:
        p.time_limit_s = check_real(time_limit_s, "time_limit_s", minimum=0.0, strict=True)


def check_map(grid: Any, name: str = "grid") -> Any:
    """A gridnav.Grid or gridnav.Costmap (TypeError otherwise)."""
    if isinstance(grid, (_core.Grid, _core.Costmap)):
        return grid
    raise TypeError(f"{name} must be a gridnav.Grid or gridnav.Costmap, got {type(grid).__name__}")


def _endpoint(grid: Any, value: Any, name: str, world: bool) -> tuple:
    if not world:
        return check_cell(value, name)
    x, y = check_point(value, name)
    c = grid.world_to_cells([(x, y)])[0]
    return int(c[0]), int(c[1])


class GridPlanner:
    """Base of the Python planners: validates the query and calls the compiled planner ``self._planner``
    (which releases the GIL). A planner object keeps its buffers between queries; use one per thread."""

    _planner: Any
    #: True when the compiled planner searches a Costmap's costs; otherwise it plans on costmap.grid, the
    #: lethal/inscribed mask (uniform-cost planners such as HHO or JPS).
    _cost_aware: bool = False

    def plan(self, grid: Any, start: Any, goal: Any, world: bool = False) -> _core.PlanResult:
        """Plans from `start` to `goal` on a Grid or a Costmap (``grid.costmap(...)``).

        Args:
            start, goal: (x, y) cells, or world points in metres when `world` (converted with the grid's origin,
                resolution and yaw; a point lies in the cell that contains it).
            world: start and goal are metres. The result has both units: ``path`` / ``length`` in cells,
                ``path_world`` / ``length_m`` in metres.

        Bad endpoints give a status, not an exception (on a Costmap, an endpoint in inscribed space gives
        START_IN_INSCRIBED / GOAL_IN_INSCRIBED).
        """
        check_map(grid)
        w = check_bool(world, "world")
        sx, sy = _endpoint(grid, start, "start", w)
        gx, gy = _endpoint(grid, goal, "goal", w)
        target = grid
        if isinstance(grid, _core.Costmap) and not self._cost_aware:
            target = grid.grid
        return self._planner.plan(target, sx, sy, gx, gy)  # the core records the grid's geometry in the result


class AStar(GridPlanner):
    """Grid A* with 4, 8, 16 or 24 neighbours.

    Args:
        neighborhood: 4, 8 (classic), 16 or 24 (the 5x5 block). Long moves are legal only when the
            segment between the two cell centres touches no blocked cell.
        corner_cutting: let a move graze a blocked cell at a corner (never for the MovingAI rule).
        heuristic: "auto" (Manhattan for 4, octile for 8, Euclidean for 16/24: the tightest
            admissible one), "octile", "euclidean", "manhattan", "chebyshev" or "zero" (Dijkstra).
        weight: constant heuristic weight w in f = g + w * h (1 = optimal).
        max_expansions: stop with BUDGET_EXCEEDED after this many expansions (None = no limit).
        time_limit_s: stop with BUDGET_EXCEEDED after this much wall-clock time (None = no limit).
        unknown_is_free: plan through unknown cells.
        cost_penalty: on a Costmap, a move of length l costs l * (1 + cost_penalty * c / 252), c the highest
            nav2 cost of the cells it crosses (nav2 Smac 2D's traversal cost; its default 2.0). Ignored on a Grid.

    A planner object keeps its search buffers between queries; use one object per thread (planning
    releases the GIL; a Grid may be shared read-only, see docs/threading.md).

    When a budget stops the search the result has status BUDGET_EXCEEDED, `expansions` and `time_s`
    of the work done and a message; no partial path (empty `path`, `cost` 0). The time limit is checked
    every 1024 expansions.
    """

    _cost_aware = True

    def __init__(self, neighborhood: int = 8, corner_cutting: bool = False, heuristic: str = "auto",
                 weight: float = 1.0, max_expansions: Optional[int] = None, time_limit_s: Optional[float] = None,
                 unknown_is_free: bool = False, cost_penalty: float = 2.0):
        given = dict(locals())
        p = _core.SearchParams()
        p.cost_penalty = check_real(cost_penalty, "cost_penalty")
        p.neighborhood = check_int(neighborhood, "neighborhood", minimum=-(2**31), maximum=2**31 - 1)
        p.corner_cutting = check_bool(corner_cutting, "corner_cutting")
        if not isinstance(heuristic, str):
            raise TypeError(f"heuristic must be a str, got {heuristic!r}")
        p.heuristic = _HEURISTICS[check_choice(heuristic.lower(), "heuristic", set(_HEURISTICS))]
        p.weight = check_real(weight, "weight")
        p.unknown_is_free = check_bool(unknown_is_free, "unknown_is_free")
        _budget_params(p, max_expansions, time_limit_s)
        raise_if_invalid(p.validate(), given)  # ranges: once, in the core (SearchParams::validate())
        self._params = p
        self._planner = _core.AStarPlanner(p)

    @property
    def params(self) -> "_core.SearchParams":
        return self._planner.params

    def __repr__(self) -> str:
        p = self._params
        return (f"AStar(neighborhood={p.neighborhood}, corner_cutting={p.corner_cutting}, "
                f"heuristic={p.heuristic.name.lower()!r}, weight={p.weight})")


def path_metrics(path: Any, angle_tol_deg: float = 1e-7) -> _core.PathMetrics:
    """Length, nodes, turns and total turning angle (degrees) of an (N, 2) path (cells or metres)."""
    try:
        arr = np.asarray(path)
    except ValueError as exc:  # ragged nested sequences
        raise ValueError(f"path must be a numeric (N, 2) array, got {path!r:.80} ({exc})") from None
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"path must be a numeric (N, 2) array, got dtype {arr.dtype}")
    if arr.ndim != 2 or (arr.shape[0] > 0 and arr.shape[1] != 2):
        raise ValueError(f"path must have shape (N, 2), got {arr.shape}")
    if arr.size and not np.isfinite(arr).all():
        raise ValueError("path contains NaN or inf")
    tol = check_real(angle_tol_deg, "angle_tol_deg", minimum=0.0)
    return _core.path_metrics(np.ascontiguousarray(arr, dtype=np.float64).reshape(-1, 2), np.deg2rad(tol))


def shortcut_path(grid: Any, path: Any, clearance_m: float = 0.0, unknown_is_free: bool = False,
                  **legacy: Any) -> np.ndarray:
    """Line-of-sight shortcutting of a cell path (string pulling); the clearance is in metres.

    From the first vertex, the straight segment (between cell centres) is extended to later vertices of
    `path` while it keeps enough clearance from blocked cells' squares: at least the smaller of `clearance_m`
    and the clearance of the path's own moves that it replaces, and it may not touch a blocked cell (not even
    at a corner) unless one of those moves did. So a shortcut never brings the path closer to an obstacle than
    the planner's path was there, and keeps `clearance_m` wherever the path had it. The test is exact;
    outside the grid counts as blocked, unknown cells too unless `unknown_is_free`.

    `grid` may be a Costmap (``grid.costmap(...)``) of the grid the path was planned on: the clearance is then
    measured from its obstacle cells (lethal, and unknown unless the costmap's unknown_is_free) and, besides, no
    shortcut touches an inscribed cell, so the robot's centre never enters inscribed space.

    Returns an (K, 2) int64 array, a subsequence of `path` with its first and last cell; its length never
    grows. Example::

        r = gridnav.AStar().plan(grid, (0, 0), (40, 25))
        smooth = gridnav.shortcut_path(grid, r.path, clearance_m=0.2)
    """
    if legacy:
        if "clearance" in legacy:
            raise TypeError("shortcut_path(clearance=...) (cells) is now clearance_m=... (metres): pass "
                            "clearance_m=clearance * grid.resolution")
        raise TypeError(f"shortcut_path() got unexpected keyword arguments {sorted(legacy)}")
    check_map(grid)
    keep_out = None
    if isinstance(grid, _core.Costmap):
        keep_out = grid.grid
        costs = np.asarray(grid.costs)
        cells = np.where(costs == _core.COST_LETHAL, _core.OCCUPIED,
                         np.where(costs == _core.COST_UNKNOWN, _core.UNKNOWN, _core.FREE)).astype(np.uint8)
        if not grid.unknown_is_free:
            cells[costs == _core.COST_UNKNOWN] = _core.OCCUPIED
        ox, oy = grid.origin
        base = _core._grid_from_cells(cells, grid.resolution, ox, oy, grid.origin_yaw)
    else:
        base = grid
    try:
        arr = np.asarray(path)
    except ValueError as exc:  # ragged nested sequences
        raise ValueError(f"path must be an (N, 2) integer array, got {path!r:.80} ({exc})") from None
    if arr.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if arr.dtype.kind not in "iu":
        raise TypeError(f"path must be an (N, 2) integer array of cells, got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"path must have shape (N, 2), got {arr.shape}")
    inside = (arr[:, 0] >= 0) & (arr[:, 0] < base.width) & (arr[:, 1] >= 0) & (arr[:, 1] < base.height)
    if not inside.all():
        i = int(np.argmin(inside))
        raise ValueError(f"path cell {i} ({int(arr[i, 0])}, {int(arr[i, 1])}) is outside the "
                         f"{base.width} x {base.height} grid")
    c = check_real(clearance_m, "clearance_m", minimum=0.0)
    u = check_bool(unknown_is_free, "unknown_is_free")
    return _core.shortcut_path(base, np.ascontiguousarray(arr, dtype=np.int64), c / base.resolution, u, keep_out)


def snap_goal(grid: Any, start: Any, goal: Any, tolerance_m: float, unknown_is_free: bool = False,
              corner_cutting: bool = False) -> Optional[tuple]:
    """nav2's goal tolerance: the free cell nearest to `goal` within `tolerance_m` metres that is reachable from
    `start` (cells), on a Grid or a Costmap (whose inscribed cells are not free). The goal itself when it
    qualifies; None when no cell does. ValueError when start is not a free cell."""
    check_map(grid)
    g = grid.grid if isinstance(grid, _core.Costmap) else grid
    sx, sy = check_cell(start, "start")
    gx, gy = check_cell(goal, "goal")
    tol = check_real(tolerance_m, "tolerance_m", minimum=0.0)
    status, cell = _core.snap_goal(g, sx, sy, gx, gy, tol / g.resolution, check_bool(unknown_is_free, "unknown_is_free"),
                                   check_bool(corner_cutting, "corner_cutting"))
    if status == _core.Status.INVALID_START:
        raise ValueError(f"start ({sx}, {sy}) is not a free cell of the map")
    return None if status != _core.Status.SUCCESS else (int(cell[0]), int(cell[1]))
