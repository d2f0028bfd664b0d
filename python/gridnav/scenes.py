"""Scenes the experiments use: the optimised-DWA paper's static map and seeded random maps that have a path."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import List, Tuple

import numpy as np

from . import _core
from ._validate import check_cell, check_int, check_real
from .data import map_path
from .maps import load_movingai_map
from .planners import AStar


@dataclass(frozen=True)
class DwaScene:
    """The optimised-DWA paper's 20 m x 20 m scene (``maps/dwa_static/static20.{map,json}``).

    ``start_world``/``goal_world`` are metres; ``start``/``goal`` the cells that contain them.
    ``new_obstacles`` are (x, y) cells placed on the initially planned route (dynamic experiment);
    ``moving_obstacles`` is an (M, 5) array of discs (x_m, y_m, vx_mps, vy_mps, radius_m).
    """

    grid: _core.Grid
    start_world: Tuple[float, float]
    goal_world: Tuple[float, float]
    start: Tuple[int, int]
    goal: Tuple[int, int]
    new_obstacles: Tuple[Tuple[int, int], ...]
    moving_obstacles: np.ndarray

    def grid_with_new_obstacles(self) -> _core.Grid:
        """A copy of the grid with the new obstacles set."""
        g = self.grid.copy()
        for x, y in self.new_obstacles:
            g.set_cell(x, y, _core.OCCUPIED)
        return g


def load_dwa_static() -> DwaScene:
    """Loads the shipped static scene and its sidecar."""
    meta = json.loads(map_path("dwa_static/static20.json").read_text())
    grid = load_movingai_map(map_path("dwa_static/" + meta["map"]))
    res = float(meta["resolution_m"])
    if res != grid.resolution or tuple(meta["origin_m"]) != tuple(grid.origin):
        raise ValueError("static20.json: resolution/origin differ from the MovingAI loader's (1 m, (0, 0))")
    mov = np.asarray(meta["moving_obstacles"]["rows"], dtype=np.float64).reshape(-1, 5)
    return DwaScene(grid=grid, start_world=tuple(meta["start_world_m"]), goal_world=tuple(meta["goal_world_m"]),
                    start=tuple(meta["start_cell"]), goal=tuple(meta["goal_cell"]),
                    new_obstacles=tuple(tuple(c) for c in meta["new_obstacles"]["cells"]), moving_obstacles=mov)


def random_map_with_path(width: int, height: int, density: float, start, goal, seed: int,
                         max_rounds: int = 50) -> _core.Grid:
    """A seeded random map with ``round(density * width * height)`` blocked cells and an 8-connected path.

    Cells are visited in a seeded random order and each is blocked unless that would disconnect start
    from goal (8-neighbour moves, no corner cutting); visiting repeats until the count is reached or no
    cell can be added (then the map is as dense as it can be, which happens only at very high densities).
    """
    w = check_int(width, "width", minimum=2)
    h = check_int(height, "height", minimum=2)
    p = check_real(density, "density", minimum=0.0, maximum=0.9)
    s, g = check_cell(start, "start"), check_cell(goal, "goal")
    rng = np.random.default_rng(check_int(seed, "seed", minimum=0))
    occ = np.zeros((h, w), dtype=bool)
    target = int(round(p * w * h))
    planner = AStar(neighborhood=8)
    count = 0
    for _ in range(max_rounds):
        added = False
        for idx in rng.permutation(w * h):
            if count >= target:
                break
            y, x = divmod(int(idx), w)
            if occ[y, x] or (x, y) == s or (x, y) == g:
                continue
            occ[y, x] = True
            if planner.plan(_core.Grid(occ), s, g).found:
                count += 1
                added = True
            else:
                occ[y, x] = False
        if count >= target or not added:
            break
    return _core.Grid(occ)


def iid_map_has_path(width: int, height: int, density: float, start, goal, seed: int) -> bool:
    """Whether an i.i.d. Bernoulli(density) map (start and goal kept free) has an 8-connected path."""
    rng = np.random.default_rng(seed)
    occ = rng.random((height, width)) < density
    occ[start[1], start[0]] = occ[goal[1], goal[0]] = False
    return AStar(neighborhood=8).plan(_core.Grid(occ), start, goal).found


def straight_line_m(a: Tuple[float, float], b: Tuple[float, float]) -> float:
    return float(np.hypot(b[0] - a[0], b[1] - a[1]))


__all__: List[str] = ["DwaScene", "load_dwa_static", "random_map_with_path", "iid_map_has_path"]
