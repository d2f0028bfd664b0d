"""`gridnav simulate MAP --start X,Y,THETA --goal X,Y`: global + local navigation of a simulated robot."""

from __future__ import annotations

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


def _check_free(grid, x: float, y: float, name: str) -> None:
    cx, cy = grid.world_to_cell(x, y)
    if not grid.in_bounds(cx, cy):
        raise ValueError(f"{name} ({x:g}, {y:g}) m = cell ({cx}, {cy}) is outside the {grid.width} x {grid.height} map")
    if not grid.is_free(cx, cy):
        raise ValueError(f"{name} ({x:g}, {y:g}) m = cell ({cx}, {cy}) is not a free cell")


def _run(args) -> int:
    from ..simulate import simulate

    grid = _load(SimpleNamespace(map=args.map, z_min=args.z_min, z_max=args.z_max, unknown=args.unknown,
                                 resolution=args.resolution))
    start = _floats(args.start, "--start", 2, 3)
    sx, sy = start[0], start[1]
    gx, gy = _floats(args.goal, "--goal", 2)
    _check_free(grid, sx, sy, "start")
    _check_free(grid, gx, gy, "goal")
    theta = start[2] if len(start) == 3 else math.atan2(gy - sy, gx - sx)
    obstacles = args.moving if args.moving else None
    r = simulate(grid, (sx, sy, theta), (gx, gy), method=args.method, obstacles=obstacles, seed=args.seed,
                 max_time_s=args.max_time)
    if args.json:
        print(json.dumps({"success": r.success, "collided": r.collided, "reason": r.reason, "time_s": r.time_s,
                          "length_m": r.length_m, "turns": r.turns, "turning_angle_deg": r.turning_angle_deg,
                          "compute_time_s": r.compute_time_s, "replans": r.replans,
                          "trajectory": np.round(r.trajectory, 4).tolist()}))
    else:
        print(f"{args.method}: {r.reason} after {r.time_s:.1f} s simulated, driven {r.length_m:.2f} m, "
              f"{r.turns} turns, {r.turning_angle_deg:.0f} deg turned, compute {r.compute_time_s * 1e3:.0f} ms, "
              f"{r.replans} replans")
    from ..animation import save_gif, save_still

    if args.png:
        print(f"wrote {save_still(r, grid, Path(args.png))}")
    if args.gif:
        print(f"wrote {save_gif(r, grid, Path(args.gif))}")
    return 0 if r.success else 1


def register(sub) -> None:
    p = sub.add_parser("simulate", help="drive a simulated robot: global path + DWA (optimized-dwa, dwa, hho)",
                       description="Global planning + DWA local planning of a unicycle robot, in world metres. "
                                   "Exit code 0: goal reached, 1: not reached (collision, stuck, timeout, no "
                                   "path), 2: bad input.")
    p.add_argument("map", metavar="MAP", help="map file: .map, .yaml/.yml, .png/.pgm/..., .npy, .bt/.ot")
    p.add_argument("--start", required=True, metavar="X,Y[,THETA]",
                   help="start pose, metres (and radians; default: facing the goal)")
    p.add_argument("--goal", required=True, metavar="X,Y", help="goal position, metres")
    p.add_argument("--method", default="optimized-dwa", choices=METHODS)
    p.add_argument("--moving", type=int, default=0, metavar="M", help="M random moving discs (seeded)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-time", type=float, default=200.0, help="simulated time limit, s (default 200)")
    p.add_argument("--gif", metavar="OUT.gif", default=None, help="write an animated GIF of the run")
    p.add_argument("--png", metavar="OUT.png", default=None, help="write a still PNG of the run")
    p.add_argument("--json", action="store_true", help="machine-readable output (includes the trajectory)")
    p.add_argument("--z-min", type=float, default=None, help="OctoMap height band, lower end (m)")
    p.add_argument("--z-max", type=float, default=None, help="OctoMap height band, upper end (m)")
    p.add_argument("--unknown", default="occupied", choices=("occupied", "free", "unknown"))
    p.add_argument("--resolution", type=float, default=None, help="cell size (m) for images and OctoMaps")
    p.set_defaults(func=_run)
