"""Costmap building and cost-aware planning on the shipped ROS maps.

Building: gridnav's Grid.costmap (exact FH distance transform + nav2's cost formula, C++) against the same
costmap from scipy.ndimage.distance_transform_edt + numpy (the peer, the same numbers), side by side in one
process. Planning: 8-neighbour A* on the bare grid, on the costmap's lethal/inscribed mask (uniform costs) and on
the costmap (cost_penalty 2), between two far free cells. Medians of --repeat runs.

    .venv/bin/python bench/bench_costmap.py [--repeat 7] [--write]
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy import ndimage

import gridnav

ROOT = Path(__file__).resolve().parents[1]
MAPS = ["ros/turtlebot3_world/map.yaml", "ros/willow_garage/willow-2010-02-18-0.10.yaml", "ros/nav2_depot/depot.yaml"]
ROBOT, INFLATION, FACTOR = 0.105, 0.3, 10.0


def scipy_costmap(grid):
    cells = np.asarray(grid.cells)
    blocked = cells != gridnav.FREE
    d = ndimage.distance_transform_edt(~blocked)
    dm = d * grid.resolution
    cost = np.floor(252.0 * np.exp(-FACTOR * (dm - ROBOT)))
    cost[dm <= ROBOT] = 253
    cost[d > math.ceil(INFLATION / grid.resolution - 1e-9)] = 0
    cost[cells == gridnav.OCCUPIED] = 254
    cost[cells == gridnav.UNKNOWN] = 255
    return cost.astype(np.uint8)


def median_time(fn, repeat):
    ts = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t)
    return statistics.median(ts)


def far_pair(costmap):
    lab, _ = ndimage.label(np.asarray(costmap.costs) < 100)
    sizes = np.bincount(lab.ravel())
    sizes[0] = 0
    cells = np.argwhere(lab == sizes.argmax())
    s = cells[np.argmin(cells[:, 0] + cells[:, 1])]
    g = cells[np.argmax(cells[:, 0] + cells[:, 1])]
    return (int(s[1]), int(s[0])), (int(g[1]), int(g[0]))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--write", action="store_true", help="write the 'Costmap' section of bench/RESULTS.md")
    args = ap.parse_args(argv)
    rows = []
    for rel in MAPS:
        grid = gridnav.load_map(ROOT / "maps" / rel)
        c = grid.costmap(ROBOT, INFLATION, FACTOR)
        agree = float((np.asarray(c.costs) == scipy_costmap(grid)).mean())
        t_ours = median_time(lambda: grid.costmap(ROBOT, INFLATION, FACTOR), args.repeat)
        t_peer = median_time(lambda: scipy_costmap(grid), args.repeat)
        s, g = far_pair(c)
        planner = gridnav.AStar()
        plans = {}
        for name, target in (("grid", grid), ("mask", c.grid), ("costmap", c)):
            r = planner.plan(target, s, g)
            plans[name] = (r, median_time(lambda: planner.plan(target, s, g), args.repeat))
        rows.append((rel.split("/")[1], grid.width * grid.height, t_ours, t_peer, agree, plans))
    lines = [f"Command: `.venv/bin/python bench/bench_costmap.py --repeat {args.repeat} --write` (robot radius "
             f"{ROBOT} m, inflation {INFLATION} m, factor {FACTOR}; load average {os.getloadavg()[0]:.1f} on 2 cores "
             "when it ran). Medians; building: both in one process.", "",
             "| map | cells | Grid.costmap (ms) | scipy EDT + numpy (ms) | speed-up | same costs | A* grid: ms / exp | "
             "A* mask: ms / exp | A* costmap: ms / exp / length m |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for name, n, t_o, t_p, agree, plans in rows:
        cells = []
        for k in ("grid", "mask", "costmap"):
            r, t = plans[k]
            extra = f" / {r.length_m:.2f}" if k == "costmap" else ""
            cells.append(f"{t * 1e3:.2f} / {r.expansions}{extra}" if r.found else r.status.name)
        lines.append(f"| {name} | {n} | {t_o * 1e3:.2f} | {t_p * 1e3:.2f} | {t_p / t_o:.1f}x | {100 * agree:.3f} % | "
                     + " | ".join(cells) + " |")
    body = "\n".join(lines) + "\n"
    print(body)
    if args.write:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from _results import write_section

        write_section("Costmap", body)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
