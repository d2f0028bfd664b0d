"""Seeded tuning sweep of the HHO baseline's encoding/fitness options (docs/hho.md, "Tuning").

Runs gridnav.HHO on TUNING maps gridnav.experiments.density_maps.density_map(d, index) with index >= 1000 (the report's
dwa_density experiment uses index 0..99, so the two sets are disjoint), seed = index - first, at
10 / 30 / 50 % obstacles, and prints a markdown table: success rate per density, mean length of the
successful runs (cells = m), median planning time.

    .venv/bin/python bench/hho_tuning.py --maps 30 --jobs 2 [--hawks 50 --iterations 200] [--only NAME ...]
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import statistics
from typing import Any, Dict, List, Tuple

_OL3: Dict[str, Any] = {"encoding": "offsets", "waypoints": 10, "init": "line", "init_spread": 3.0}
CONFIGS: Dict[str, Dict[str, Any]] = {
    "points K6 (old default)": {"waypoints": 6},
    "points K10": {"waypoints": 10},
    "points K16": {"waypoints": 16},
    "points K10 unsorted": {"waypoints": 10, "sort_waypoints": False},
    "points K10 line s3": {"waypoints": 10, "init": "line", "init_spread": 3.0},
    "points K10 +len20": {"waypoints": 10, "length_penalty": 20.0},
    "points K10 len20 only": {"waypoints": 10, "segment_penalty": 0.0, "cell_penalty": 0.0, "length_penalty": 20.0,
                              "keep_feasible": True},
    "offsets K10": {"encoding": "offsets", "waypoints": 10},
    "offsets K16": {"encoding": "offsets", "waypoints": 16},
    "offsets K16 +len20": {"encoding": "offsets", "waypoints": 16, "length_penalty": 20.0},
    "offsets K16 line s3 +len20": {"encoding": "offsets", "waypoints": 16, "init": "line", "init_spread": 3.0,
                                   "length_penalty": 20.0},
    "offsets K10 line s3 +len20": {"encoding": "offsets", "waypoints": 10, "init": "line", "init_spread": 3.0,
                                   "length_penalty": 20.0},
    "points K10 line s3 +len20": {"waypoints": 10, "init": "line", "init_spread": 3.0, "length_penalty": 20.0},
    "offsets K10 line s5 +len20": {"encoding": "offsets", "waypoints": 10, "init": "line", "init_spread": 5.0,
                                   "length_penalty": 20.0},
    "offsets K10 line s3": {"encoding": "offsets", "waypoints": 10, "init": "line", "init_spread": 3.0},
    "offsets K10 line s3 +len5": {**_OL3, "length_penalty": 5.0},
    "offsets K10 line s3 +len50": {**_OL3, "length_penalty": 50.0},
    "offsets K10 line s3 len20 only": {**_OL3, "length_penalty": 20.0, "segment_penalty": 0.0, "cell_penalty": 0.0,
                                       "keep_feasible": True},
    "offsets K10 line s3 +len20 seg10": {**_OL3, "length_penalty": 20.0, "segment_penalty": 10.0},
    "offsets K14 line s3 +len20": {"encoding": "offsets", "waypoints": 14, "init": "line", "init_spread": 3.0,
                                   "length_penalty": 20.0},
    "offsets K24 +len20": {"encoding": "offsets", "waypoints": 24, "length_penalty": 20.0},
}
DENSITIES = (0.1, 0.3, 0.5)
FIRST = 1000


def _run(job: Tuple[str, Dict[str, Any], float, int, int, int]) -> Tuple[str, float, bool, float, float]:
    import gridnav
    from gridnav.experiments.density_maps import GOAL_CELL, START_CELL, density_map

    name, kw, d, index, hawks, iterations = job
    g, _, _ = density_map(d, index)
    r = gridnav.HHO(hawks=hawks, iterations=iterations, seed=index - FIRST, **kw).plan(g, START_CELL, GOAL_CELL)
    return name, d, bool(r.found), float(r.length) if r.found else float("nan"), float(r.time_s)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--maps", type=int, default=30)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--hawks", type=int, default=50)
    ap.add_argument("--iterations", type=int, default=200)
    ap.add_argument("--only", nargs="*", default=None)
    a = ap.parse_args()
    names = a.only or list(CONFIGS)
    jobs = [(n, CONFIGS[n], d, FIRST + i, a.hawks, a.iterations) for n in names for d in DENSITIES
            for i in range(a.maps)]
    with mp.Pool(a.jobs) as pool:
        res = pool.map(_run, jobs, chunksize=4)
    print(f"{a.maps} tuning maps per density (index {FIRST}..{FIRST + a.maps - 1}), "
          f"{a.hawks} hawks, {a.iterations} iterations")
    print("| setting | success 10 / 30 / 50 % | mean length 10 / 30 / 50 % (m) | median time (ms) |")
    print("|---|---|---|---|")
    for n in names:
        succ, lens = [], []
        times: List[float] = []
        for d in DENSITIES:
            rs = [r for r in res if r[0] == n and r[1] == d]
            ok = [r[3] for r in rs if r[2]]
            succ.append(f"{100 * len(ok) / len(rs):.0f}")
            lens.append(f"{statistics.mean(ok):.1f}" if ok else "-")
            times += [r[4] for r in rs]
        print(f"| {n} | {' / '.join(succ)} | {' / '.join(lens)} | {1e3 * statistics.median(times):.0f} |")


if __name__ == "__main__":
    main()
