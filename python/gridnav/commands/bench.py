"""`gridnav bench movingai FILE.map.scen...`: run every scenario, check optimality, report speed."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Dict, List

import numpy as np

from .. import registry
from ..maps import load_map, load_scenarios, scenario_map_path

#: --planner choices: the registered planners that are optimal on the MovingAI 8-neighbour rule (no corner
#: cutting, diagonals sqrt(2)), so their cost can be checked against the scenario's optimal length.
PLANNERS = tuple(n for n in ("astar", "dijkstra", "jps", "jps+") if n in registry.PLANNERS)


def bench_movingai_file(scen_path: str, planner: str = "astar", limit: int | None = None,
                        repeat: int = 1) -> Dict:
    """Runs every scenario of one `.scen` file; returns counts, mismatches and timings.

    With `repeat` > 1 every scenario is planned `repeat` times in a row and its time is the median of
    its runs (optimality and expansions come from the first run; they do not change between runs).
    """
    if isinstance(repeat, bool) or not isinstance(repeat, int) or repeat < 1:
        raise ValueError(f"repeat must be an integer >= 1, got {repeat!r}")
    scens = load_scenarios(scen_path)
    if limit is not None:
        scens = scens[:limit]
    grid = load_map(scenario_map_path(scen_path, scens[0] if scens else None))
    if planner not in PLANNERS:
        raise ValueError(f"planner must be one of {', '.join(PLANNERS)}, got {planner!r}")
    p = registry.make_planner(planner)
    times: List[float] = []
    expansions = 0
    mismatches = []
    wall0 = time.perf_counter()
    for i, s in enumerate(scens):
        r = p.plan(grid, s.start, s.goal)
        runs = [r.time_s]
        for _ in range(repeat - 1):
            runs.append(p.plan(grid, s.start, s.goal).time_s)
        times.append(float(np.median(runs)))
        expansions += r.expansions
        ok = r.found and abs(r.cost - s.optimal_length) <= s.tolerance
        if not ok:
            mismatches.append({"index": i, "bucket": s.bucket, "start": s.start, "goal": s.goal,
                               "expected": s.optimal_length, "got": r.cost if r.found else None,
                               "status": r.status.name})
    wall = time.perf_counter() - wall0
    total = float(np.sum(times)) if times else 0.0
    return {
        "scenario_file": str(scen_path),
        "map": Path(scenario_map_path(scen_path, scens[0] if scens else None)).name,
        "planner": planner,
        "instances": len(scens),
        "mismatches": len(mismatches),
        "mismatch_examples": mismatches[:5],
        "total_search_s": total,
        "wall_s": wall,
        "median_query_ms": float(np.median(times)) * 1e3 if times else 0.0,
        "expansions": expansions,
        "expansions_per_s": expansions / total if total > 0 else 0.0,
        "repeat": repeat,
    }


def _run(args) -> int:
    if args.repeat < 1:
        print(f"gridnav bench: --repeat must be >= 1, got {args.repeat}", file=sys.stderr)
        return 2
    rows = [bench_movingai_file(f, args.planner, args.limit, args.repeat) for f in args.files]
    if args.json:
        json.dump(rows, sys.stdout, indent=2)
        print()
    else:
        hdr = f"{'map':<22} {'inst':>6} {'mism':>5} {'total s':>8} {'median ms':>10} {'Mexp/s':>7}"
        print(hdr)
        print("-" * len(hdr))
        for r in rows:
            print(f"{r['map']:<22} {r['instances']:>6} {r['mismatches']:>5} {r['total_search_s']:>8.3f} "
                  f"{r['median_query_ms']:>10.3f} {r['expansions_per_s'] / 1e6:>7.2f}")
    return 1 if any(r["mismatches"] for r in rows) else 0


def register(sub) -> None:
    p = sub.add_parser("bench", help="benchmarks (movingai: optimality and speed on MovingAI scenarios)")
    bsub = p.add_subparsers(dest="suite", metavar="SUITE", required=True)
    m = bsub.add_parser("movingai", help="run every scenario of MovingAI .scen files")
    m.add_argument("files", nargs="+", metavar="FILE.map.scen")
    m.add_argument("--planner", choices=PLANNERS, default="astar")
    m.add_argument("--limit", type=int, default=None, help="only the first N scenarios of each file")
    m.add_argument("--repeat", type=int, default=1,
                   help="plan each scenario N times; its time is the median of the N runs (default 1)")
    m.add_argument("--json", action="store_true", help="machine-readable output")
    m.set_defaults(func=_run)
