"""`gridnav simulate MAP --start X,Y[,THETA] --goal X,Y[,YAW]`: a simulated robot navigates (gridnav.Navigator)."""

from __future__ import annotations

import dataclasses
import json
import math
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from .plan import _load

from .. import registry

METHODS = registry.method_names()


def _floats(text: str, flag: str, *counts: int):
    parts = [p.strip() for p in str(text).split(",")]
    if len(parts) not in counts:
        want = " or ".join(str(c) for c in counts)
        raise ValueError(f"{flag} must have {want} comma-separated numbers, got {text!r}")
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        raise ValueError(f"{flag} must be comma-separated numbers, got {text!r}") from None
    if not all(math.isfinite(v) for v in vals):
        raise ValueError(f"{flag} must be finite, got {text!r}")
    return vals


def _check_inside(grid, x: float, y: float, name: str) -> None:
    cx, cy = grid.world_to_cell(x, y)
    if not grid.in_bounds(cx, cy):
        raise ValueError(f"{name} ({x:g}, {y:g}) m = cell ({cx}, {cy}) is outside the {grid.width} x {grid.height} map")


def robot_config(args):
    """The DWAConfig of the command line: --preset (default: the paper's), then --config FILE.yaml, then
    --robot-radius."""
    from ..dwa import DWAConfig
    from ..robots import load_config

    cfg = DWAConfig.preset(args.preset) if args.preset else DWAConfig()
    if args.config:
        cfg = load_config(args.config, base=cfg)
    if args.robot_radius is not None:
        cfg = dataclasses.replace(cfg, robot_radius=args.robot_radius)
    return cfg


def _run(args) -> int:
    from ..animation import save_gif, save_still
    from ..robots import preset_names
    from ..navigator import NavigatorConfig
    from ..simulate import simulate

    grid = _load(SimpleNamespace(map=args.map, z_min=args.z_min, z_max=args.z_max, unknown=args.unknown,
                                 resolution=args.resolution))
    start = _floats(args.start, "--start", 2, 3)
    sx, sy = start[0], start[1]
    goal = _floats(args.goal, "--goal", 2, 3)
    gx, gy = goal[0], goal[1]
    _check_inside(grid, sx, sy, "start")
    _check_inside(grid, gx, gy, "goal")
    theta = start[2] if len(start) == 3 else math.atan2(gy - sy, gx - sx)
    cfg = robot_config(args)
    nav = NavigatorConfig(inflation_m=args.inflation, tolerance_m=args.tolerance)
    obstacles = args.moving if args.moving else None
    r = simulate(grid, (sx, sy, theta), tuple(goal), method=args.method, obstacles=obstacles, seed=args.seed,
                 max_time_s=args.max_time, config=cfg, nav_config=nav)
    written = {}
    if args.png:
        written["png"] = str(save_still(r, grid, Path(args.png)))
    if args.gif:
        written["gif"] = str(save_gif(r, grid, Path(args.gif)))
    if args.json:
        # stdout is pure JSON (the files written are in it; nothing else is printed there).
        print(json.dumps({"success": r.success, "collided": r.collided, "reason": r.reason, "message": r.message,
                          "time_s": r.time_s, "length_m": r.length_m, "turns": r.turns,
                          "turning_angle_deg": r.turning_angle_deg, "compute_time_s": r.compute_time_s,
                          "replans": r.replans, "recoveries": r.recoveries, "goal": list(r.goal),
                          "robot": {"preset": args.preset or "paper", "robot_radius": cfg.robot_radius,
                                    "inflation_m": args.inflation, "tolerance_m": args.tolerance},
                          "written": written, "trajectory": np.round(r.trajectory, 4).tolist()}))
    else:
        print(f"{args.method}: {r.reason} after {r.time_s:.1f} s simulated, driven {r.length_m:.2f} m, "
              f"{r.turns} turns, {r.turning_angle_deg:.0f} deg turned, compute {r.compute_time_s * 1e3:.0f} ms, "
              f"{r.replans} replans, {r.recoveries} recoveries")
        if r.message:
            print(f"  {r.message}")
        if r.reason in ("no_path", "start_in_inflation", "goal_in_inflation"):
            print(f"  the global path keeps robot radius {cfg.robot_radius:g} m + inflation {args.inflation:g} m from "
                  f"obstacles ({args.preset or 'the paper' + chr(39) + 's'} robot); for another robot use --preset "
                  f"{'|'.join(preset_names())} or --robot-radius M, for less margin --inflation M"
                  + ("" if args.tolerance else ", to move a start or goal out of the margin --tolerance M"))
        if r.goal and (abs(r.goal[0] - gx) > 1e-9 or abs(r.goal[1] - gy) > 1e-9):
            print(f"  goal snapped to ({r.goal[0]:.3f}, {r.goal[1]:.3f}) m (--tolerance {args.tolerance:g})")
        for path in written.values():
            print(f"wrote {path}")
    return 0 if r.success else 1


def metres(text: str) -> float:
    v = float(text)
    if not (math.isfinite(v) and v >= 0.0):
        raise ValueError(f"must be a finite number >= 0, got {text!r}")
    return v


def register(sub) -> None:
    from ..robots import preset_names

    p = sub.add_parser("simulate", help="drive a simulated robot: global path + DWA (optimized-dwa, dwa, hho)",
                       description="A simulated robot (gridnav.Navigator: global plan on the inflated map, DWA, "
                                   "replanning, progress checks, recoveries) drives from start to goal, in world "
                                   "metres. Exit code 0: goal reached, 1: not reached (collision, stuck, timeout, no "
                                   "path, start/goal in the inflated area), 2: bad input.")
    p.add_argument("map", metavar="MAP", help="map file: .map, .yaml/.yml, .png/.pgm/..., .npy, .bt/.ot")
    p.add_argument("--start", required=True, metavar="X,Y[,THETA]",
                   help="start pose, metres (and radians; default: facing the goal)")
    p.add_argument("--goal", required=True, metavar="X,Y[,YAW]",
                   help="goal position, metres (and a heading to reach, radians)")
    p.add_argument("--method", default="optimized-dwa", choices=METHODS)
    p.add_argument("--preset", default=None, choices=preset_names(),
                   help="robot preset (radius, speeds, accelerations, sampling; sources in gridnav.robots); "
                        "default: the paper's settings")
    p.add_argument("--config", metavar="FILE.yaml", default=None,
                   help="YAML file of DWAConfig fields (applied over --preset; unknown keys are refused)")
    p.add_argument("--robot-radius", type=metres, default=None, metavar="M",
                   help="robot radius, m (overrides the preset / config)")
    p.add_argument("--inflation", type=metres, default=0.2, metavar="M",
                   help="the global path keeps robot radius + M from obstacles (default 0.2, the paper's)")
    p.add_argument("--tolerance", type=metres, default=0.0, metavar="M",
                   help="move a start or goal inside the inflated area to the nearest free cell within M metres "
                        "(as nav2 planners' tolerance; default 0: report start_in_inflation / goal_in_inflation)")
    p.add_argument("--moving", type=int, default=0, metavar="M", help="M random moving discs (seeded)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-time", type=float, default=200.0, help="simulated time limit, s (default 200)")
    p.add_argument("--gif", metavar="OUT.gif", default=None, help="write an animated GIF of the run")
    p.add_argument("--png", metavar="OUT.png", default=None, help="write a still PNG of the run")
    p.add_argument("--json", action="store_true",
                   help="machine-readable output on stdout (includes the trajectory and the files written)")
    p.add_argument("--z-min", type=float, default=None, help="OctoMap height band, lower end (m)")
    p.add_argument("--z-max", type=float, default=None, help="OctoMap height band, upper end (m)")
    p.add_argument("--unknown", default="occupied", choices=("occupied", "free", "unknown"))
    p.add_argument("--resolution", type=float, default=None, help="cell size (m) for images and OctoMaps")
    p.set_defaults(func=_run)
