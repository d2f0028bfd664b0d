"""Grid planners: classic A* (4/8-neighbour) and the shared search loop's other neighbourhoods."""

from __future__ import annotations

from typing import Any, Optional

import numpy as np

from . import _core
from ._validate import check_bool, check_cell, check_choice, check_grid, check_int, check_real, raise_if_invalid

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


class GridPlanner:
    """Base of the Python planners: validates the query and calls the compiled planner ``self._planner``
    (which releases the GIL). A planner object keeps its buffers between queries; use one per thread."""

    _planner: Any

    def plan(self, grid: _core.Grid, start: Any, goal: Any) -> _core.PlanResult:
        """Plans from `start` to `goal`, both (x, y) cells. Bad endpoints give a status, not an exception."""
        check_grid(grid)
        sx, sy = check_cell(start, "start")
        gx, gy = check_cell(goal, "goal")
        return self._planner.plan(grid, sx, sy, gx, gy)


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

    A planner object keeps its search buffers between queries; use one object per thread (planning
    releases the GIL; a Grid may be shared read-only, see docs/threading.md).

    When a budget stops the search the result has status BUDGET_EXCEEDED, `expansions` and `time_s`
    of the work done and a message; no partial path (empty `path`, `cost` 0). The time limit is checked
    every 1024 expansions.
    """

    def __init__(self, neighborhood: int = 8, corner_cutting: bool = False, heuristic: str = "auto",
                 weight: float = 1.0, max_expansions: Optional[int] = None, time_limit_s: Optional[float] = None,
                 unknown_is_free: bool = False):
        given = dict(locals())
        p = _core.SearchParams()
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


def shortcut_path(grid: Any, path: Any, clearance: float = 0.0, unknown_is_free: bool = False) -> np.ndarray:
    """Line-of-sight shortcutting of a cell path (string pulling), in cell units.

    From the first vertex, the straight segment (between cell centres) is extended to later vertices of
    `path` while it keeps enough clearance from blocked cells: at least the smaller of `clearance` (cells)
    and the clearance of the path's own moves that it replaces, and it may not touch a blocked cell (not
    even at a corner) unless one of those moves did. So a shortcut never brings the path closer to an
    obstacle than the planner's path was there, and keeps `clearance` wherever the path had it. The test is
    exact; outside the grid counts as blocked, unknown cells too unless `unknown_is_free`. Returns an
    (K, 2) int64 array, a subsequence of `path` with its first and last cell; its length never grows.
    Example::

        r = gridnav.AStar().plan(grid, (0, 0), (40, 25))
        smooth = gridnav.shortcut_path(grid, r.path, clearance=3.0)
    """
    check_grid(grid)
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
    inside = (arr[:, 0] >= 0) & (arr[:, 0] < grid.width) & (arr[:, 1] >= 0) & (arr[:, 1] < grid.height)
    if not inside.all():
        i = int(np.argmin(inside))
        raise ValueError(f"path cell {i} ({int(arr[i, 0])}, {int(arr[i, 1])}) is outside the "
                         f"{grid.width} x {grid.height} grid")
    c = check_real(clearance, "clearance", minimum=0.0)
    u = check_bool(unknown_is_free, "unknown_is_free")
    return _core.shortcut_path(grid, np.ascontiguousarray(arr, dtype=np.int64), c, u)
