"""Global + local navigation in a simple simulator: a global path on the inflated grid, the DWA following
it, static obstacles that appear after the global plan (discovered within a sensor range, with global
replanning when they block the path) and moving discs (constant velocity, bouncing off walls).

``simulate(grid, start, goal, method="optimized-dwa", ...)`` returns a ``SimulationResult``. See docs/dwa.md.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import numpy as np

from . import _core, registry
from ._validate import check_grid, check_int, check_point, check_real
from .dwa import DWA, DWAConfig, check_obstacles
from .planners import AStar


@dataclass
class SimulationResult:
    """Outcome of one simulated run (world units: metres, seconds, radians)."""

    success: bool                 #: reached the goal without any collision
    collided: bool                #: the robot's disc touched a static cell, the border or a moving disc
    reason: str                   #: "goal", "collision_static", "collision_moving", "timeout", "stuck", "no_path"
    trajectory: np.ndarray        #: (N, 5) states (x, y, theta, v, w), one per control step, start included
    time_s: float                 #: simulated time
    length_m: float               #: length of the driven trajectory
    turns: int                    #: turning episodes: maximal runs of steps with |w| > turn_rate_threshold
    turning_angle_deg: float      #: total absolute heading change, degrees
    compute_time_s: float         #: wall-clock time spent in global planning and DWA steps
    global_path: np.ndarray       #: (K, 2) world path of the initial global plan (empty when none)
    paths: list = field(default_factory=list)  #: every global path used (initial + replans), world (K, 2)
    replans: int = 0              #: global replans triggered by discovered obstacles
    obstacle_states: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, 5)))  #: (N, M, 5) discs per step
    new_obstacle_cells: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))  #: (K, 2)
    discovered_cells: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))  #: (K', 2)
    method: str = ""              #: the method simulated
    steps_infeasible: int = 0     #: control steps in which every DWA candidate was rejected
    global_expansions: int = 0    #: the initial global plan's expansions (fitness evaluations for HHO)


def _global_planner(method: str, seed: int = 0) -> Any:
    """The global planner of a registered method (gridnav.registry): improved A* for optimized-dwa (the
    optimised-DWA paper plans its global path with an improved A*), classic A* for dwa, the HHO baseline
    (seeded with ``seed``) for hho."""
    name = registry.method(method).planner
    return registry.make_planner(name, seed=seed) if name == "hho" else registry.make_planner(name)


def _parse_new_obstacles(new_obstacles: Any, grid: _core.Grid) -> np.ndarray:
    """(K, 2) int64 cells (x, y) from None, an (K, 2) integer array of cells or a bool mask [y, x]."""
    if new_obstacles is None:
        return np.zeros((0, 2), dtype=np.int64)
    arr = np.asarray(new_obstacles)
    if arr.dtype == bool:
        if arr.shape != (grid.height, grid.width):
            raise ValueError(f"new_obstacles mask must have the grid's shape {(grid.height, grid.width)}, got {arr.shape}")
        ys, xs = np.nonzero(arr)
        return np.stack([xs, ys], axis=1).astype(np.int64)
    if arr.dtype.kind not in "iu":
        raise TypeError(f"new_obstacles must be an (K, 2) integer array of cells or a bool mask, got dtype {arr.dtype}")
    if arr.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"new_obstacles must have shape (K, 2), got {arr.shape}")
    inside = (arr[:, 0] >= 0) & (arr[:, 1] >= 0) & (arr[:, 0] < grid.width) & (arr[:, 1] < grid.height)
    if not inside.all():
        raise ValueError(f"new_obstacles cell {tuple(arr[~inside][0])} is outside the {grid.width} x {grid.height} grid")
    return arr.astype(np.int64)


def random_obstacles(grid: _core.Grid, n: int, rng: np.random.Generator, keep_away: tuple = (),
                     speed: tuple = (0.1, 0.3), radius: float = 0.25, min_distance_m: float = 3.0) -> np.ndarray:
    """n moving discs (x, y, vx, vy, radius) at random free places at least min_distance_m from every point of
    keep_away, with random headings and speeds uniform in `speed` (m/s)."""
    n = check_int(n, "obstacles", minimum=0)
    free = np.argwhere(grid.free)  # (row, col)
    out = []
    for _ in range(200 * max(n, 1)):
        if len(out) == n or free.size == 0:
            break
        r, c = free[rng.integers(len(free))]
        x, y = grid.cell_to_world(float(c), float(r))
        if any(math.hypot(x - p[0], y - p[1]) < min_distance_m for p in keep_away):
            continue
        if _core.clearance_exact(grid, x, y, radius + grid.resolution) < radius:
            continue
        a, s = rng.uniform(-math.pi, math.pi), rng.uniform(*speed)
        out.append((x, y, s * math.cos(a), s * math.sin(a), radius))
    return np.array(out, dtype=np.float64).reshape(-1, 5)


def _blocked(grid: _core.Grid, x: float, y: float) -> bool:
    cx, cy = grid.world_to_cell(x, y)
    return not grid.is_free(cx, cy)


def move_discs(discs: np.ndarray, grid: _core.Grid, dt: float) -> None:
    """Advances discs (M, 5) in place by dt at constant velocity, reflecting a velocity component when the
    disc's leading edge along that axis would enter a blocked cell or leave the grid."""
    for d in discs:
        x, y, vx, vy, r = d
        nx = x + vx * dt
        if _blocked(grid, nx + math.copysign(r, vx), y):
            vx = -vx
            nx = x + vx * dt
            if _blocked(grid, nx + math.copysign(r, vx), y):
                nx = x
        ny = y + vy * dt
        if _blocked(grid, nx, ny + math.copysign(r, vy)):
            vy = -vy
            ny = y + vy * dt
            if _blocked(grid, nx, ny + math.copysign(r, vy)):
                ny = y
        d[0], d[1], d[2], d[3] = nx, ny, vx, vy


def _world_path(grid: _core.Grid, cells: np.ndarray, start_xy: tuple, goal_xy: tuple) -> np.ndarray:
    pts = np.array([grid.cell_to_world(float(c[0]), float(c[1])) for c in cells], dtype=np.float64).reshape(-1, 2)
    if len(pts):
        pts[0] = start_xy
        pts[-1] = goal_xy
    return pts


def _segment_clear(grid: _core.Grid, a: np.ndarray, b: np.ndarray, radius: float) -> bool:
    """True when every point of segment a-b (world) has exact clearance >= radius in grid."""
    n = max(1, int(math.ceil(math.hypot(*(b - a)) / (0.25 * grid.resolution))))
    for t in np.linspace(0.0, 1.0, n + 1):
        p = a + t * (b - a)
        if _core.clearance_exact(grid, float(p[0]), float(p[1]), radius + grid.resolution) < radius:
            return False
    return True


def _repair(cells: np.ndarray, inflated: _core.Grid, known: _core.Grid, radius: float) -> np.ndarray:
    """Replaces every move of the cell path whose straight segment passes closer than `radius` to a blocked
    cell (24-neighbour moves may graze corners and edges) by a classic 8-neighbour A* sub-path."""
    if len(cells) < 2:
        return cells
    fine = AStar()
    out = [cells[0]]
    for a, b in zip(cells[:-1], cells[1:]):
        wa = np.array(known.cell_to_world(float(a[0]), float(a[1])))
        wb = np.array(known.cell_to_world(float(b[0]), float(b[1])))
        if np.abs(b - a).max() > 1 and not _segment_clear(known, wa, wb, radius):
            sub = fine.plan(inflated, (int(a[0]), int(a[1])), (int(b[0]), int(b[1])))
            if sub.found:
                out.extend(np.asarray(sub.path, dtype=np.float64)[1:])
                continue
        out.append(b)
    return np.array(out, dtype=np.float64)


def _plan(planner: Any, known: _core.Grid, inflate_m: float, start_xy, goal_xy, robot_radius: float = 0.0):
    """Plans on the known grid inflated by inflate_m (the start and goal cells are kept free); long moves
    that graze obstacles closer than robot_radius are repaired (see _repair; simulate() passes the inflated
    radius inflate_m, the clearance the path is planned for, since 1 m cells are not inflated at all). Returns (world path or None,
    the planner's expansions, the inflated grid)."""
    inflated = known.inflate(inflate_m)
    s, g = known.world_to_cell(*start_xy), known.world_to_cell(*goal_xy)
    for c in (s, g):
        if inflated.in_bounds(*c) and known.is_free(*c) and not inflated.is_free(*c):
            inflated.set_cell(c[0], c[1], _core.FREE)
    res = planner.plan(inflated, s, g)
    if not res.found:
        return None, int(res.expansions), inflated
    cells = np.asarray(res.path, dtype=np.float64).reshape(-1, 2)  # cells (float waypoints for HHO)
    if robot_radius > 0.0 and np.allclose(cells, np.round(cells)):
        cells = _repair(cells, inflated, known, robot_radius)
    return _world_path(known, cells, start_xy, goal_xy), int(res.expansions), inflated


def _path_blocked(inflated: _core.Grid, path: np.ndarray, from_index: int) -> bool:
    """True when a blocked cell of `inflated` lies on the remaining path (segments sampled at res / 4)."""
    step = inflated.resolution / 4.0
    for i in range(max(from_index, 0), len(path) - 1):
        a, b = path[i], path[i + 1]
        n = max(1, int(math.ceil(math.hypot(*(b - a)) / step)))
        for t in np.linspace(0.0, 1.0, n + 1):
            p = a + t * (b - a)
            cx, cy = inflated.world_to_cell(float(p[0]), float(p[1]))
            if not inflated.is_free(cx, cy):
                return True
    return False


def _turns(w: np.ndarray, threshold: float) -> int:
    on = np.abs(w) > threshold
    return int(np.count_nonzero(on[1:] & ~on[:-1]) + (1 if on.size and on[0] else 0))


def simulate(grid: _core.Grid, start: Any, goal: Any, method: str = "optimized-dwa", obstacles: Any = None,
             new_obstacles: Any = None, max_time_s: float = 200.0, seed: int = 0,
             config: Optional[DWAConfig] = None, global_planner: Any = None, sensor_range_m: float = 3.0,
             inflation_m: float = 0.2, stuck_time_s: float = 30.0, turn_rate_threshold: float = 0.1,
             record_obstacles: bool = True, callback: Optional[Callable[[int, np.ndarray], None]] = None
             ) -> SimulationResult:
    """Simulates global + local navigation from `start` (x, y, theta) to `goal` (x, y), world units.

    Args:
        grid: the static map known before the run (never modified).
        method: "optimized-dwa" (improved A* global path, optimised DWA), "dwa" (classic A*, plain DWA) or
            "hho" (HHO global path, tracked by the plain DWA).
        obstacles: None, an (M, 5) array of moving discs (x, y, vx, vy, radius), or an int M: that many random
            discs (speeds 0.1-0.3 m/s, radius 0.25 m) drawn with `seed`, at least 3 m from start and goal.
        new_obstacles: static obstacles absent from `grid` at planning time: (K, 2) integer cells or a bool
            mask [y, x]. A cell becomes known when its centre is within sensor_range_m of the robot; the global
            path is replanned from the robot's cell when a known cell blocks the remaining inflated path.
        max_time_s: simulated time limit (s). seed: random seed (used for random obstacles).
        config: DWAConfig (default DWAConfig()).
        global_planner: object with plan(grid, start_cell, goal_cell) replacing the method's planner.
        sensor_range_m: range (m) at which new obstacles are discovered (no occlusion).
        inflation_m: the global path is planned on the grid inflated by robot_radius + inflation_m (paper: 0.2 m).
        stuck_time_s: end with reason "stuck" when the progress measure (distance to the current global path
            plus the path length left from the closest point) has not improved by 0.1 m for this long (s);
            a replan resets it.
        turn_rate_threshold: |w| (rad/s) above which a step counts as turning (for `turns`).
        record_obstacles: keep the disc states of every step (for animation).
        callback: called as callback(step, state) after every step.
    """
    check_grid(grid)
    spec = registry.method(method)
    sx, sy, sth = check_point(start, "start", 3)
    gx, gy = check_point(goal, "goal", 2)
    max_time_s = check_real(max_time_s, "max_time_s", minimum=0.0, strict=True)
    seed = check_int(seed, "seed", minimum=0)
    sensor_range_m = check_real(sensor_range_m, "sensor_range_m", minimum=0.0)
    inflation_m = check_real(inflation_m, "inflation_m", minimum=0.0)
    stuck_time_s = check_real(stuck_time_s, "stuck_time_s", minimum=0.0, strict=True)
    if config is None:
        config = DWAConfig()
    if not isinstance(config, DWAConfig):
        raise TypeError(f"config must be a gridnav.DWAConfig, got {type(config).__name__}")
    if global_planner is not None and not callable(getattr(global_planner, "plan", None)):
        raise TypeError(f"global_planner must have a plan(grid, start, goal) method, got {type(global_planner).__name__}")
    for name, (px, py) in (("start", (sx, sy)), ("goal", (gx, gy))):
        c = grid.world_to_cell(px, py)
        if not grid.in_bounds(*c):
            raise ValueError(f"{name} ({px!r}, {py!r}) is outside the grid")
    rng = np.random.default_rng(seed)
    if isinstance(obstacles, (int, np.integer)) and not isinstance(obstacles, (bool, np.bool_)):
        discs = random_obstacles(grid, int(obstacles), rng, keep_away=((sx, sy), (gx, gy)))
    else:
        discs = check_obstacles(obstacles)
        discs = np.zeros((0, 5)) if discs is None else discs.copy()
    new_cells = _parse_new_obstacles(new_obstacles, grid)

    truth = grid.copy()
    for cx, cy in new_cells:
        truth.set_cell(int(cx), int(cy), _core.OCCUPIED)
    known = grid.copy()
    undiscovered = np.ones(len(new_cells), dtype=bool)
    new_centres = np.array([grid.cell_to_world(float(c[0]), float(c[1])) for c in new_cells]).reshape(-1, 2)

    planner = global_planner if global_planner is not None else _global_planner(method, seed)
    inflate_m = config.robot_radius + inflation_m
    t0 = time.perf_counter()
    path, global_expansions, inflated = _plan(planner, known, inflate_m, (sx, sy), (gx, gy), inflate_m)
    compute = time.perf_counter() - t0
    empty = np.zeros((0, 2))
    dt = config.dt
    state = np.array([sx, sy, sth, 0.0, 0.0])
    traj = [state.copy()]
    disc_log = [discs.copy()] if record_obstacles else []
    if path is None:
        return SimulationResult(False, False, "no_path", np.array(traj), 0.0, 0.0, 0, 0.0, compute, empty,
                                [], 0, np.array(disc_log).reshape(len(disc_log), len(discs), 5), new_cells,
                                np.zeros((0, 2), dtype=np.int64), method, 0, global_expansions)
    paths = [path]
    dwa = DWA(config, optimized=spec.optimized_dwa)
    replans = 0
    infeasible = 0
    best_d, best_t = _remaining(path, sx, sy), 0.0
    reason, collided, success = "timeout", False, False
    n_steps = int(math.ceil(max_time_s / dt))
    r_robot = config.robot_radius
    t = 0.0
    for k in range(n_steps):
        # 1. Sense new obstacles; replan when a discovered one blocks the remaining inflated path.
        if undiscovered.any():
            d = np.hypot(new_centres[:, 0] - state[0], new_centres[:, 1] - state[1])
            seen = undiscovered & (d <= sensor_range_m)
            if seen.any():
                for cx, cy in new_cells[seen]:
                    known.set_cell(int(cx), int(cy), _core.OCCUPIED)
                undiscovered &= ~seen
                inflated = known.inflate(inflate_m)
                seg = _closest_segment(path, state[0], state[1])
                if _path_blocked(inflated, path, seg):
                    t1 = time.perf_counter()
                    new_path, _, inflated = _plan(planner, known, inflate_m, (state[0], state[1]), (gx, gy),
                                                   inflate_m)
                    compute += time.perf_counter() - t1
                    replans += 1
                    if new_path is not None:
                        path = new_path
                        paths.append(path)
                        best_d, best_t = _remaining(path, state[0], state[1]), t
        # 2. Local planning.
        t1 = time.perf_counter()
        cmd = dwa.step(state, (gx, gy), known, path, discs if len(discs) else None)
        compute += time.perf_counter() - t1
        if cmd.goal_reached:
            reason, success = "goal", True
            break
        if not cmd.feasible:
            infeasible += 1
        # 3. Motion: exact arc for one dt; discs move and bounce.
        pose = _core.rollout(state[0], state[1], state[2], cmd.v, cmd.w, dt, 1)[0]
        state = np.array([pose[0], pose[1], pose[2], cmd.v, cmd.w])
        if len(discs):
            move_discs(discs, truth, dt)
        t = (k + 1) * dt
        traj.append(state.copy())
        if record_obstacles:
            disc_log.append(discs.copy())
        if callback is not None:
            callback(k, state)
        # 4. Collision check against the true static map (exact) and every disc.
        if _core.clearance_exact(truth, float(state[0]), float(state[1]), r_robot + truth.resolution) < r_robot:
            reason, collided = "collision_static", True
            break
        if len(discs) and (np.hypot(discs[:, 0] - state[0], discs[:, 1] - state[1]) < discs[:, 4] + r_robot).any():
            reason, collided = "collision_moving", True
            break
        dg = _remaining(path, state[0], state[1])
        if dg < best_d - 0.1:
            best_d, best_t = dg, t
        elif t - best_t > stuck_time_s:
            reason = "stuck"
            break
    tr = np.array(traj)
    steps_xy = np.diff(tr[:, :2], axis=0)
    length = float(np.hypot(steps_xy[:, 0], steps_xy[:, 1]).sum()) if len(tr) > 1 else 0.0
    turning = float(np.degrees(np.abs(tr[1:, 4]).sum() * dt)) if len(tr) > 1 else 0.0
    disc_arr = np.array(disc_log).reshape(len(disc_log), len(discs), 5) if record_obstacles else np.zeros((0, 0, 5))
    return SimulationResult(success and not collided, collided, reason, tr, t, length, _turns(tr[1:, 4], turn_rate_threshold),
                            turning, compute, paths[0], paths, replans, disc_arr, new_cells,
                            new_cells[~undiscovered] if len(new_cells) else np.zeros((0, 2), dtype=np.int64),
                            method, infeasible, global_expansions)


def _remaining(path: np.ndarray, x: float, y: float) -> float:
    """Progress measure: distance to the path's closest point plus the path length left from there."""
    if len(path) < 2:
        return float(math.hypot(path[-1, 0] - x, path[-1, 1] - y)) if len(path) else 0.0
    i = _closest_segment(path, x, y)
    a, b = path[i], path[i + 1]
    e = b - a
    t = float(np.clip(((x - a[0]) * e[0] + (y - a[1]) * e[1]) / max(float(e @ e), 1e-300), 0.0, 1.0))
    p = a + t * e
    rest = float(np.hypot(*np.diff(path[i + 1:], axis=0).T).sum()) if len(path) > i + 2 else 0.0
    return float(math.hypot(p[0] - x, p[1] - y) + math.hypot(*(b - p)) + rest)


def _closest_segment(path: np.ndarray, x: float, y: float) -> int:
    if len(path) < 2:
        return 0
    a, b = path[:-1], path[1:]
    e = b - a
    l2 = np.maximum((e * e).sum(axis=1), 1e-300)
    tt = np.clip(((x - a[:, 0]) * e[:, 0] + (y - a[:, 1]) * e[:, 1]) / l2, 0.0, 1.0)
    px, py = a[:, 0] + tt * e[:, 0] - x, a[:, 1] + tt * e[:, 1] - y
    return int(np.argmin(px * px + py * py))
