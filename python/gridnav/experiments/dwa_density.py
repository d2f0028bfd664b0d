"""The optimised-DWA issue's "Done when": seeded random 20 m x 20 m maps (1 m cells) at 10% and 30% obstacle
density with three moving obstacles; success rate of the optimised DWA and plain DWA over the maps where a
global path exists.

    python -m gridnav.experiments.dwa_density --maps 50
"""

from __future__ import annotations

import argparse
import json
from typing import Optional, Sequence

import numpy as np

from .. import _core
from ..dwa import DWAConfig
from ..planners import AStar
from ..simulate import simulate

START = (1.5, 18.5, 0.0)  # cell (1, 18): the paper's start (1, 19) read as the cell below the top row's corner
GOAL = (18.5, 1.5)        # cell (18, 1)


def random_map(seed: int, density: float, size: int = 20) -> _core.Grid:
    """size x size map of 1 m cells, each blocked with probability `density`; start and goal cells free."""
    rng = np.random.default_rng(seed)
    occ = rng.random((size, size)) < density
    occ[18, 1] = occ[1, 18] = False
    return _core.Grid(occ, resolution=1.0)


def run(n_maps: int = 50, densities: Sequence[float] = (0.1, 0.3), n_obstacles: int = 3, seed: int = 0,
        methods: Sequence[str] = ("optimized-dwa", "dwa"), config: Optional[DWAConfig] = None,
        max_time_s: float = 300.0) -> dict:
    """Returns {density: {"maps": maps with a global path, method: {"success": k, "rate": k / maps,
    "collided": c, "reasons": {...}, "mean_length_m": ..., "mean_time_s": ...}}}."""
    out: dict = {}
    for dens in densities:
        res: dict = {"maps": 0}
        for m in methods:
            res[m] = {"success": 0, "collided": 0, "reasons": {}, "lengths": [], "times": []}
        for i in range(n_maps):
            map_seed = seed * 100003 + i
            g = random_map(map_seed, dens)
            if not AStar().plan(g, (1, 18), (18, 1)).found:
                continue
            res["maps"] += 1
            for m in methods:
                r = simulate(g, START, GOAL, method=m, obstacles=n_obstacles, seed=map_seed, config=config,
                             max_time_s=max_time_s, record_obstacles=False)
                e = res[m]
                e["success"] += int(r.success)
                e["collided"] += int(r.collided)
                e["reasons"][r.reason] = e["reasons"].get(r.reason, 0) + 1
                if r.success:
                    e["lengths"].append(r.length_m)
                    e["times"].append(r.time_s)
        for m in methods:
            e = res[m]
            e["rate"] = e["success"] / res["maps"] if res["maps"] else float("nan")
            e["mean_length_m"] = float(np.mean(e["lengths"])) if e["lengths"] else float("nan")
            e["mean_time_s"] = float(np.mean(e["times"])) if e["times"] else float("nan")
            del e["lengths"], e["times"]
        out[dens] = res
    return out


def main(argv: Optional[Sequence[str]] = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=int, default=50)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--obstacles", type=int, default=3)
    ap.add_argument("--k2-max", type=float, default=None, help="override DWAConfig.k2_max")
    a = ap.parse_args(argv)
    cfg = DWAConfig() if a.k2_max is None else DWAConfig(k2_max=a.k2_max)
    print(json.dumps(run(a.maps, n_obstacles=a.obstacles, seed=a.seed, config=cfg), indent=1))


if __name__ == "__main__":
    main()
