"""Memory and scale: plan across an 8192 x 8192 map (67 M cells) and report memory per cell.

    .venv/bin/python bench/bench_memory.py [--size 8192] [--density 0.2]

Reports, per cell of the map: peak RSS growth of the process (ru_maxrss: numpy input, the Grid, and the
planner's C++ buffers, which tracemalloc cannot see), tracemalloc's peak of Python-side allocations,
and AStarPlanner.state_bytes (per-cell node state + open-list capacity). Writes the
"Memory" section of bench/RESULTS.md.
"""

from __future__ import annotations

import argparse
import resource
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import gridnav  # noqa: E402
from gridnav import _core  # noqa: E402

from _results import write_section  # noqa: E402

NODE_STATE_BYTES = 16  # sizeof(AStarPlanner::NodeState), asserted in tests/cpp/test_hardening.cpp
HEAP_ENTRY_BYTES = 24  # AStarPlanner::HeapEntry {double f, double g, uint32 index} + padding


def rss_bytes() -> int:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024  # Linux: kilobytes


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=8192)
    ap.add_argument("--density", type=float, default=0.2, help="fraction of blocked cells (random)")
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    n = args.size
    cells = n * n
    rss0 = rss_bytes()
    tracemalloc.start()
    rng = np.random.default_rng(3)
    occ = rng.random((n, n), dtype=np.float32) < args.density
    occ[0, 0] = occ[-1, -1] = False
    grid = gridnav.Grid(occ)
    del occ
    rss_grid = rss_bytes()
    rows = []
    for label, kw in [("8-neighbour A*, octile", {}), ("24-neighbour A*, Euclidean", {"neighborhood": 24})]:
        planner = _core.AStarPlanner(gridnav.AStar(**kw).params)
        t0 = time.perf_counter()
        r = planner.plan(grid, 0, 0, n - 1, n - 1)
        wall = time.perf_counter() - t0
        rows.append((label, r, wall, planner.state_bytes, rss_bytes()))
        print(f"{label}: {r.status.name}, cost {r.cost:.1f}, {r.expansions} expansions, {wall:.1f} s, "
              f"state {planner.state_bytes / cells:.2f} B/cell, peak RSS {rss_bytes() / 2**20:.0f} MiB")
        del planner
    _, tm_peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    padded = (n + 4) * (n + 4)
    body = [
        f"`.venv/bin/python bench/bench_memory.py --size {n} --density {args.density}`: one query from (0, 0) to",
        f"({n - 1}, {n - 1}) on a {n} x {n} map ({cells / 1e6:.1f} M cells, {args.density:.0%} random obstacles).",
        "Per cell of the map:",
        "",
        "| planner | status | expansions | time (s) | state_bytes / cell | peak RSS growth / cell |",
        "|---|---|---:|---:|---:|---:|",
    ]
    for label, r, wall, sb, rss in rows:
        body.append(f"| {label} | {r.status.name} | {r.expansions} | {wall:.1f} | {sb / cells:.2f} | "
                    f"{(rss - rss0) / cells:.2f} |")
    body += [
        "",
        f"- The Grid itself: peak RSS after building it {(rss_grid - rss0) / cells:.2f} B/cell (the float32 random draw, 4 B/cell, freed",
        "  afterwards; the 1 B/cell bool mask; the 1 B/cell Grid. Python allocations traced by tracemalloc peaked at",
        f"  {tm_peak / cells:.2f} B/cell).",
        f"- state_bytes = ({NODE_STATE_BYTES} B NodeState + 4 B heap position) x padded cells (radius-2 border:",
        f"  {padded / cells:.4f} x cells) + 16 B x open-list capacity (heap and stack) + a few rows of scratch. The",
        "  NodeState also holds the cell's legal-move mask; the heap position makes decrease-key possible (one",
        "  heap entry per open node); the open list is a few hundredths of a byte per cell here (docs/robustness.md).",
        "- Node state is allocated for every cell of the map at the first query (flat arrays, stamped, never",
        "  cleared), not only for the cells a query touches.",
    ]
    if not args.no_write:
        write_section("Memory", "\n".join(body))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
