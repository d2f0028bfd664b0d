"""The robot's navigation loop, one ``step()`` per control cycle (C++ ``gridnav::Navigator``).

``Navigator(grid, method="optimized-dwa")`` plans a global path on the map inflated by the robot radius +
``inflation_m``, follows it with the DWA, marks sensed obstacle cells in its known map and replans when they
block the path ahead (exact test), checks progress (nav2's progress checker) and oscillation, runs recovery
behaviours (spin, wait, back up, as nav2_behaviors) before giving up, and stops at the goal (xy tolerance,
optional yaw). Failures are reasons (``out.failure``: "start_in_obstacle", "goal_in_inflation", "no_path",
"stuck", ...), never exceptions. See docs/navigation.md.

    nav = gridnav.Navigator(grid, method="optimized-dwa", config=gridnav.DWAConfig.preset("turtlebot3_burger"))
    nav.set_goal((2.0, 0.5))
    out = nav.step((x, y, theta, v, w), sensed_cells=None, obstacles=discs)   # -> NavOutput
    out.v, out.w, out.state, out.events, out.failure, out.recovery, out.dwa
"""

from __future__ import annotations

import dataclasses
import numbers
from dataclasses import dataclass
from typing import Any, Optional, Tuple

import numpy as np

from . import _core, registry
from ._validate import check_bool, check_grid, check_int, check_point, raise_if_invalid
from .dwa import DWAConfig, check_obstacles

#: Recovery behaviour names (nav2_behaviors Spin, Wait, BackUp).
RECOVERIES = ("spin", "wait", "back_up")


@dataclass(frozen=True)
class NavigatorConfig:
    """Navigation parameters beyond the DWA's (units in the names; nav2's defaults where nav2 has the concept).

    Attributes:
        inflation_m: the global path keeps robot_radius + inflation_m from obstacles (paper: 0.2 m).
        tolerance_m: a start or goal within that inflated area (a goal also inside an obstacle) is moved to the
            nearest free cell within this distance (nav2 planners' ``tolerance``); 0 = fail with
            "start_in_inflation" / "goal_in_inflation" / "goal_in_obstacle".
        repair_long_moves: replace 16/24-neighbour moves that pass closer than the inflated radius to an obstacle
            by 8-neighbour sub-paths (exact segment test).
        replan_period_s: also replan every this many seconds (nav2's default tree: 1 Hz); 0 = only when newly
            sensed cells block the path ahead.
        disc_margin_m: moving discs are given to the DWA this much larger (inflation of dynamic obstacles).
        predict_bounces: also give the DWA each disc's mirror image after its first wall bounce within the rollout
            horizon on the known map (method of images), so the prediction covers the reflected path.
        required_movement_radius_m, movement_time_allowance_s: nav2 SimpleProgressChecker (0.5 m within 10 s);
            a time of 0 disables it.
        path_progress_m, path_progress_time_s: the distance to the path plus the path length left must shrink by
            path_progress_m within path_progress_time_s (30 s; catches wide circles); 0 s disables it.
        oscillation: detect oscillation (the yaw rate's sign flips oscillation_max_flips times while the robot
            stays within oscillation_reset_distance_m; |w| < oscillation_min_yaw_rate has no sign).
        recoveries: round-robin order of recovery behaviours ("spin", "wait", "back_up"; nav2's tree order).
        max_recoveries: recoveries before giving up with "stuck" (nav2: number_of_retries 6).
        spin_angle_rad, wait_s, backup_distance_m, backup_speed_mps: nav2's tree values (1.57 rad, 5 s, 0.3 m,
            0.15 m/s); simulate_ahead_s (2 s) is BackUp's collision look-ahead, min_rotational_vel (0.4 rad/s)
            the slowest Spin yaw rate (nav2 behavior_server).
        yaw_tolerance_rad: goal heading tolerance (nav2 0.25 rad) for goals given as (x, y, yaw).
        stateful_goal: once within the xy tolerance, only the yaw is checked (nav2's stateful goal checker).
    """

    inflation_m: float = 0.2
    tolerance_m: float = 0.0
    repair_long_moves: bool = True
    replan_period_s: float = 0.0
    disc_margin_m: float = 0.0
    predict_bounces: bool = True
    required_movement_radius_m: float = 0.5
    movement_time_allowance_s: float = 10.0
    path_progress_m: float = 0.1
    path_progress_time_s: float = 30.0
    oscillation: bool = True
    oscillation_max_flips: int = 6
    oscillation_reset_distance_m: float = 0.3
    oscillation_min_yaw_rate: float = 0.1
    recoveries: Tuple[str, ...] = RECOVERIES
    max_recoveries: int = 6
    spin_angle_rad: float = 1.57
    wait_s: float = 5.0
    backup_distance_m: float = 0.30
    backup_speed_mps: float = 0.15
    simulate_ahead_s: float = 2.0
    min_rotational_vel: float = 0.4
    yaw_tolerance_rad: float = 0.25
    stateful_goal: bool = True

    def __post_init__(self) -> None:
        # Types here; every range once, in the core (NavigatorConfig::validate()).
        for f in dataclasses.fields(self):
            val = getattr(self, f.name)
            if f.name in ("repair_long_moves", "oscillation", "stateful_goal", "predict_bounces"):
                check_bool(val, f.name)
            elif f.name in ("oscillation_max_flips", "max_recoveries"):
                check_int(val, f.name, minimum=-(2**31), maximum=2**31 - 1)
            elif f.name == "recoveries":
                if isinstance(val, str) or not isinstance(val, (tuple, list)):
                    raise TypeError(f"recoveries must be a tuple of names from {RECOVERIES}, got {val!r}")
                for r in val:
                    if r not in RECOVERIES:
                        raise ValueError(f"recoveries must contain only {', '.join(RECOVERIES)}, got {r!r}")
                if len(val) > 4:
                    raise ValueError(f"recoveries must have at most 4 entries, got {len(val)}")
                object.__setattr__(self, "recoveries", tuple(val))
            elif isinstance(val, (bool, np.bool_)) or not isinstance(val, numbers.Real):
                raise TypeError(f"{f.name} must be a number, got {val!r}")
        core = self.to_core(DWAConfig())
        raise_if_invalid(core.validate(), dataclasses.asdict(self), _CORE_NAMES)

    def to_core(self, dwa: DWAConfig, optimized: bool = True) -> "_core.NavigatorConfig":
        """The C++ NavigatorConfig with `dwa` as its local planner."""
        c = _core.NavigatorConfig()
        c.dwa = dwa.to_core()
        c.optimized = bool(optimized)
        c.inflation_m, c.tolerance_m = float(self.inflation_m), float(self.tolerance_m)
        c.repair_long_moves, c.replan_period_s = bool(self.repair_long_moves), float(self.replan_period_s)
        c.disc_margin_m, c.predict_bounces = float(self.disc_margin_m), bool(self.predict_bounces)
        p = _core.ProgressCheckerParams()
        p.required_movement_radius_m = float(self.required_movement_radius_m)
        p.movement_time_allowance_s = float(self.movement_time_allowance_s)
        p.path_progress_m, p.path_progress_time_s = float(self.path_progress_m), float(self.path_progress_time_s)
        c.progress = p
        o = _core.OscillationParams()
        o.enabled, o.max_flips = bool(self.oscillation), int(self.oscillation_max_flips)
        o.reset_distance_m, o.min_yaw_rate = float(self.oscillation_reset_distance_m), float(self.oscillation_min_yaw_rate)
        c.oscillation = o
        r = _core.RecoveryParams()
        r.sequence = list(self.recoveries)
        r.max_recoveries = int(self.max_recoveries)
        r.spin_angle_rad, r.wait_s = float(self.spin_angle_rad), float(self.wait_s)
        r.backup_distance_m, r.backup_speed_mps = float(self.backup_distance_m), float(self.backup_speed_mps)
        r.simulate_ahead_s, r.min_rotational_vel = float(self.simulate_ahead_s), float(self.min_rotational_vel)
        c.recovery = r
        g = _core.GoalCheckerParams()
        g.yaw_tolerance_rad, g.stateful = float(self.yaw_tolerance_rad), bool(self.stateful_goal)
        c.goal = g
        return c


#: C++ NavigatorConfig member paths -> NavigatorConfig field names (where the last component differs).
_CORE_NAMES = {"oscillation.max_flips": "oscillation_max_flips", "oscillation.reset_distance_m":
               "oscillation_reset_distance_m", "oscillation.min_yaw_rate": "oscillation_min_yaw_rate",
               "recovery.sequence": "recoveries", "goal.stateful": "stateful_goal"}


def core_planner(planner: Any) -> Any:
    """What the C++ navigator should hold for a global planner: the compiled planner inside a gridnav planner
    object (run without the GIL), or the object itself (its plan(grid, start, goal) is called with the GIL)."""
    from .planners import GridPlanner

    inner = getattr(planner, "_planner", None)
    if isinstance(planner, GridPlanner) and type(planner).plan is GridPlanner.plan and _core.is_native_planner(inner):
        return inner
    return planner


def method_planner(method: str, seed: int = 0) -> Tuple[Any, str]:
    """(planner object, registry name) of a navigation method's global planner (gridnav.registry): improved A*
    for optimized-dwa, classic A* for dwa, the HHO baseline seeded with `seed` for hho."""
    name = registry.method(method).planner
    return (registry.make_planner(name, seed=seed) if name == "hho" else registry.make_planner(name)), name


def _check_planner(global_planner: Any) -> None:
    if not callable(getattr(global_planner, "plan", None)):
        raise TypeError(f"global_planner must have a plan(grid, start, goal) method, got {type(global_planner).__name__}")


def _check_cells(cells: Any, width: int, height: int, name: str = "sensed_cells") -> Optional[np.ndarray]:
    if cells is None:
        return None
    arr = np.asarray(cells)
    if arr.size == 0:
        return None
    if arr.dtype.kind not in "iu":
        raise TypeError(f"{name} must be a (K, 2) integer array of cells (x, y), got dtype {arr.dtype}")
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"{name} must have shape (K, 2), got {arr.shape}")
    inside = (arr[:, 0] >= 0) & (arr[:, 1] >= 0) & (arr[:, 0] < width) & (arr[:, 1] < height)
    if not inside.all():
        raise ValueError(f"{name} cell {tuple(int(v) for v in arr[~inside][0])} is outside the "
                         f"{width} x {height} grid")
    return np.ascontiguousarray(arr, dtype=np.int64)


class Navigator:
    """Global planning + DWA + replanning + progress checks + recoveries + goal checking, one step per cycle.

    Args:
        grid: the map known at the start (copied; never modified).
        method: a navigation method of gridnav.registry ("optimized-dwa", "dwa", "hho"): its global planner and
            local controller (optimised or plain DWA).
        config: DWAConfig (robot radius, limits, sampling, weights; ``DWAConfig.preset(name)`` for real robots).
        nav_config: NavigatorConfig (inflation, tolerance, progress checker, recoveries, goal yaw tolerance).
        global_planner: replaces the method's planner: a gridnav planner (runs in C++ without the GIL) or any
            object with plan(grid, start_cell, goal_cell) returning a PlanResult (called with the GIL held).
        seed: seed of the method's planner when it is seeded (HHO).

    One Navigator per robot and per thread; ``step()`` releases the GIL (unless the planner is Python code).
    """

    def __init__(self, grid: _core.Grid, method: str = "optimized-dwa", config: Optional[DWAConfig] = None,
                 nav_config: Optional[NavigatorConfig] = None, global_planner: Any = None, seed: int = 0):
        check_grid(grid)
        spec = registry.method(method)
        config = DWAConfig() if config is None else config
        if not isinstance(config, DWAConfig):
            raise TypeError(f"config must be a gridnav.DWAConfig, got {type(config).__name__}")
        nav_config = NavigatorConfig() if nav_config is None else nav_config
        if not isinstance(nav_config, NavigatorConfig):
            raise TypeError(f"nav_config must be a gridnav.NavigatorConfig, got {type(nav_config).__name__}")
        seed = check_int(seed, "seed", minimum=0)
        if global_planner is None:
            planner, name = method_planner(method, seed)
        else:
            _check_planner(global_planner)
            planner, name = global_planner, type(global_planner).__name__
        self.method, self.config, self.nav_config = method, config, nav_config
        self.planner = planner
        self._width, self._height = grid.width, grid.height
        self._core = _core.NavigatorCore(nav_config.to_core(config, spec.optimized_dwa), core_planner(planner), name)
        self._core.set_map(grid)

    def set_goal(self, goal: Any) -> None:
        """A new goal (x, y) or (x, y, yaw) in metres / radians; the next step() plans from the robot's state."""
        if hasattr(goal, "__len__") and len(goal) == 3:
            gx, gy, yaw = check_point(goal, "goal", 3)
            self._core.set_goal(gx, gy, yaw)
        else:
            gx, gy = check_point(goal, "goal", 2)
            self._core.set_goal(gx, gy, None)

    def cancel(self) -> None:
        """Drops the goal (state "idle")."""
        self._core.cancel()

    def reserve(self, max_path_points: int, max_discs: int = 0) -> None:
        """Pre-sizes the path and DWA buffers so that later steps do not allocate (embedded-style use)."""
        self._core.reserve(check_int(max_path_points, "max_path_points", minimum=0, maximum=2**31 - 3),
                           check_int(max_discs, "max_discs", minimum=0, maximum=2**31 - 1))

    def step(self, state: Any, sensed_cells: Any = None, obstacles: Any = None) -> "_core.NavOutput":
        """One control cycle (call every config.dt seconds).

        Args:
            state: (x, y, theta, v, w) of the robot (metres, radians, m/s, rad/s).
            sensed_cells: (K, 2) integer cells now known to be occupied (already known ones are ignored).
            obstacles: (M, 5) moving discs (x, y, vx, vy, radius) as currently seen.

        Returns:
            NavOutput: v, w (the command), state ("navigating", "recovering", "succeeded", "failed", "idle"),
            events (list of names), failure (reason), recovery (behaviour name), dwa (DwaCommand or None), message.
        """
        x, y, th, v, w = check_point(state, "state", 5)
        cells = _check_cells(sensed_cells, self._width, self._height)
        return self._core.step(x, y, th, v, w, cells, check_obstacles(obstacles))

    @property
    def path(self) -> np.ndarray:
        """(K, 2) current global path, world metres (empty before the first plan)."""
        return self._core.path

    @property
    def path_version(self) -> int:
        """Increases with every new global path (0 before the first)."""
        return self._core.path_version

    @property
    def known_map(self) -> _core.Grid:
        """A copy of the known map (sensed cells included)."""
        return self._core.known_map

    @property
    def planning_map(self) -> _core.Grid:
        """A copy of the inflated map the global planner plans on."""
        return self._core.planning_map

    @property
    def goal(self) -> tuple:
        """The current goal (after a tolerance snap)."""
        return self._core.goal

    @property
    def state(self) -> str:
        """"idle", "navigating", "recovering", "succeeded" or "failed"."""
        return self._core.state

    @property
    def failure(self) -> str:
        """Why navigation failed ("" unless state is "failed")."""
        return self._core.failure

    @property
    def message(self) -> str:
        """A readable explanation of the failure."""
        return self._core.message

    @property
    def replans(self) -> int:
        """Replan attempts since set_goal (the initial plan excluded)."""
        return self._core.replans

    @property
    def recoveries(self) -> int:
        """Recovery behaviours started since set_goal."""
        return self._core.recoveries

    @property
    def initial_expansions(self) -> int:
        """Expansions (fitness evaluations for HHO) of the initial global plan."""
        return self._core.initial_expansions

    def __repr__(self) -> str:
        return f"Navigator(method={self.method!r}, state={self.state!r}, planner={self._core.planner_name!r})"

