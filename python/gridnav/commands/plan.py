"""`gridnav plan MAP --start X,Y --goal X,Y`: load any supported map, plan, print / plot the result."""

from __future__ import annotations

import json
import os
import sys
from pathlib import Path
from typing import Any, Dict, Tuple

import numpy as np

from .. import _core, registry
from ..maps import load_map

_OCTOMAP_EXTS = (".bt", ".ot")


def _parse_xy(text: str, flag: str, world: bool) -> Tuple[float, float]:
    parts = [p.strip() for p in str(text).split(",")]
    if len(parts) != 2:
        raise ValueError(f"{flag} must be X,Y, got {text!r}")
    try:
        if world:
            x, y = float(parts[0]), float(parts[1])
            if not (np.isfinite(x) and np.isfinite(y)):
                raise ValueError
            return x, y
        return int(parts[0]), int(parts[1])
    except ValueError:
        kind = "two numbers (metres)" if world else "two integers (cells; add --world for metres)"
        raise ValueError(f"{flag} must be {kind} X,Y, got {text!r}") from None


def _load(args) -> _core.Grid:
    path = Path(args.map)
    if not path.exists():
        raise FileNotFoundError(f"map file not found: {args.map!r}")
    kwargs: Dict[str, Any] = {}
    is_octo = path.suffix.lower() in _OCTOMAP_EXTS
    if is_octo:
        if args.z_min is None or args.z_max is None:
            raise ValueError(f"{args.map}: an OctoMap needs a height band: pass --z-min and --z-max (metres)")
        kwargs.update(z_min=args.z_min, z_max=args.z_max, unknown=args.unknown)
        if args.resolution is not None:
            kwargs["resolution"] = args.resolution
    else:
        if args.z_min is not None or args.z_max is not None:
            raise ValueError("--z-min / --z-max apply to OctoMap files (.bt, .ot) only")
        if args.resolution is not None:
            if path.suffix.lower() in (".yaml", ".yml", ".map"):
                raise ValueError("--resolution applies to images and OctoMaps only (ROS and MovingAI maps carry their own)")
            kwargs["resolution"] = args.resolution
    try:
        return load_map(path, **kwargs)
    except RuntimeError as exc:  # e.g. a build without OctoMap
        raise ValueError(str(exc)) from None


def _endpoint(grid: _core.Grid, xy: Tuple[float, float], world: bool, name: str) -> Tuple[int, int]:
    if world:
        cx, cy = grid.world_to_cell(float(xy[0]), float(xy[1]))
        where = f"world point ({xy[0]:g}, {xy[1]:g}) m = cell ({cx}, {cy})"
    else:
        cx, cy = int(xy[0]), int(xy[1])
        where = f"cell ({cx}, {cy})"
    if not grid.in_bounds(cx, cy):
        raise ValueError(f"{name} {where} is outside the {grid.width} x {grid.height} map")
    if not grid.is_free(cx, cy):
        state = "unknown" if grid.unknown[cy, cx] else "an obstacle"
        raise ValueError(f"{name} {where} is in {state}, not a free cell")
    return cx, cy


def _run(args) -> int:
    world = bool(args.world)
    start_xy = _parse_xy(args.start, "--start", world)
    goal_xy = _parse_xy(args.goal, "--goal", world)
    planner = registry.make_planner(args.planner)
    grid = _load(args)
    start = _endpoint(grid, start_xy, world, "start")
    goal = _endpoint(grid, goal_xy, world, "goal")
    result = planner.plan(grid, start, goal)
    path = np.asarray(result.path).reshape(-1, 2)
    from ..plot import cells_to_world

    pts = cells_to_world(grid, path) if len(path) else np.zeros((0, 2))
    res = grid.resolution
    out = {
        "map": os.fspath(args.map),
        "width": grid.width,
        "height": grid.height,
        "resolution": res,
        "origin": list(grid.origin),
        "origin_yaw": grid.origin_yaw,
        "planner": args.planner,
        "start": list(start),
        "goal": list(goal),
        "status": result.status.name,
        "found": bool(result.found),
        "cost_cells": float(result.cost),
        "length_m": float(result.length * res) if result.found else None,
        "nodes": int(result.nodes) if result.found else 0,
        "turns": int(result.turns) if result.found else 0,
        "expansions": int(result.expansions),
        "time_s": float(result.time_s),
        "path": path.tolist(),
        "path_world": pts.tolist(),
    }
    short = None
    if args.shortcut and result.found:
        from ..planners import path_metrics, shortcut_path

        if not (args.clearance >= 0.0 and np.isfinite(args.clearance)):
            raise ValueError(f"--clearance must be a finite number >= 0 (metres), got {args.clearance!r}")
        short = shortcut_path(grid, path, clearance=args.clearance / res)
        sm = path_metrics(short)
        out["shortcut"] = {
            "clearance_m": float(args.clearance),
            "length_m": float(sm.length * res),
            "nodes": int(sm.nodes),
            "turns": int(sm.turns),
            "path": short.tolist(),
            "path_world": cells_to_world(grid, short).tolist(),
        }
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        from ..plot import plot_plan

        fig, ax = plt.subplots(figsize=(args.fig_size, args.fig_size))
        title = (f"{Path(args.map).name}, {args.planner}: "
                 + (f"{out['length_m']:.2f} m, {result.expansions} expansions" if result.found else result.status.name))
        plot_plan(grid, result, ax, start=start, goal=goal, title=title, crop=True)
        if short is not None:
            sw = np.asarray(out["shortcut"]["path_world"])
            ax.plot(sw[:, 0], sw[:, 1], "-o", color="tab:orange", lw=1.5, ms=3, label="shortcut")
            ax.legend(loc="best", fontsize=8)
        fig.savefig(args.plot, dpi=args.dpi, bbox_inches="tight")
        plt.close(fig)
        out["plot"] = os.fspath(args.plot)
    if args.json:
        json.dump(out, sys.stdout)
        print()
    else:
        print(f"map {args.map}: {grid.width} x {grid.height} cells, {res:g} m/cell, origin "
              f"({grid.origin[0]:g}, {grid.origin[1]:g}) m, yaw {grid.origin_yaw:g} rad")
        print(f"{args.planner}: start cell {start} -> goal cell {goal}")
        if result.found:
            print(f"  SUCCESS: length {out['length_m']:.3f} m ({result.length:.3f} cells), {result.nodes} nodes, "
                  f"{result.turns} turns, {result.expansions} expansions, {result.time_s * 1e3:.2f} ms")
        else:
            print(f"  {result.status.name}: {result.message}")
        if short is not None:
            sc = out["shortcut"]
            print(f"  shortcut (clearance {sc['clearance_m']:g} m): length {sc['length_m']:.3f} m, {sc['nodes']} nodes, "
                  f"{sc['turns']} turns")
        if args.plot:
            print(f"wrote {args.plot}")
    return 0 if result.found else 1


def register(sub) -> None:
    p = sub.add_parser("plan", help="plan a path on a map file (MovingAI, ROS YAML, image, .npy, OctoMap)",
                       description="Plan a path on any map gridnav reads. Exit code 0: path found, 1: no path, "
                                   "2: bad input (map, endpoints, options).")
    p.add_argument("map", metavar="MAP", help="map file: .map, .yaml/.yml, .png/.pgm/..., .npy, .bt/.ot")
    p.add_argument("--start", required=True, metavar="X,Y", help="start cell (or world metres with --world)")
    p.add_argument("--goal", required=True, metavar="X,Y", help="goal cell (or world metres with --world)")
    p.add_argument("--world", action="store_true", help="--start/--goal are world coordinates in metres")
    p.add_argument("--planner", default="astar", choices=registry.planner_names(),
                   help="a registered planner (gridnav.registry); default: astar (8-neighbour)")
    p.add_argument("--plot", metavar="OUT.png", default=None, help="write a figure of the plan")
    p.add_argument("--json", action="store_true", help="machine-readable output (includes the path)")
    p.add_argument("--z-min", type=float, default=None, help="OctoMap height band, lower end (m)")
    p.add_argument("--z-max", type=float, default=None, help="OctoMap height band, upper end (m)")
    p.add_argument("--unknown", default="occupied", choices=("occupied", "free", "unknown"),
                   help="OctoMap: state of cells with no known voxel in the band (default occupied)")
    p.add_argument("--resolution", type=float, default=None,
                   help="cell size (m) for images (default 1) and OctoMaps (default: the tree's)")
    p.add_argument("--shortcut", action="store_true",
                   help="also shorten the path by line-of-sight shortcuts (gridnav.shortcut_path)")
    p.add_argument("--clearance", type=float, default=0.0, metavar="M",
                   help="with --shortcut: distance (m) a shortcut keeps from obstacles (default 0)")
    p.add_argument("--dpi", type=int, default=110, help="figure resolution (default 110)")
    p.add_argument("--fig-size", type=float, default=6.0, help="figure size in inches (default 6)")
    p.set_defaults(func=_run)
