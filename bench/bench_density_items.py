"""What one work item of the density sweep (`gridnav reproduce`, experiment `dwa_density`) costs, per map family
and per row: drawing the map, each planner alone, each simulated method. In one process, one item after the
other (the same maps and seeds as the report: index 0..N-1), so the families' and the rows' costs are side by
side under the same load. Writes the "Density sweep work items" section of bench/RESULTS.md.

    .venv/bin/python bench/bench_density_items.py --maps 10 [--no-write]
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import sys
import time
from pathlib import Path
from typing import Dict, List

sys.path.insert(0, str(Path(__file__).resolve().parent))


def main() -> None:
    from gridnav.experiments import dwa_density as dd
    from gridnav.experiments.common import run_entry
    from gridnav.experiments.density_maps import DENSITIES, GOAL_CELL, RESOLUTION_M, START_CELL, density_map

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=int, default=10, help="maps per density and family (default 10)")
    ap.add_argument("--no-write", action="store_true", help="print only, leave bench/RESULTS.md alone")
    a = ap.parse_args()
    load = os.getloadavg()[0]
    cols = ["map"] + [e.key for e in dd.ENTRIES]
    ms: Dict[str, Dict[str, List[float]]] = {f: {c: [] for c in cols} for f in dd.FAMILY_NAMES}
    for fam in dd.FAMILY_NAMES:
        for d in DENSITIES:
            for j in range(a.maps):
                t0 = time.perf_counter()
                g = density_map(d, j, fam).grid
                ms[fam]["map"].append(1e3 * (time.perf_counter() - t0))
                for e in dd.ENTRIES:
                    t0 = time.perf_counter()
                    run_entry(e, g, START_CELL, GOAL_CELL, j, RESOLUTION_M, planner_kw=dd.hho_params(fam, e))
                    ms[fam][e.key].append(1e3 * (time.perf_counter() - t0))
    n_items = {f: dd.MAPS[f] * len(DENSITIES) for f in dd.FAMILY_NAMES}
    lines = [f"Machine: nproc {os.cpu_count()}, {platform.processor() or platform.machine()}, Python "
             f"{platform.python_version()}, load average at start {load:.2f} (shared: absolute times are noisy, the "
             f"ratios between rows and families less so).", "",
             f"Command: `.venv/bin/python bench/bench_density_items.py --maps {a.maps}`. Wall time (ms) of each part "
             f"of a work item, in one process, maps 0..{a.maps - 1} of each density (10 / 30 / 50 %) and family; "
             f"mean over the {a.maps * len(DENSITIES)} items. `map` = drawing the map (first draw with a path); "
             f"planners alone, methods simulated (200 s limit). The full sweep has "
             + ", ".join(f"{f} {dd.MAPS[f]}" for f in dd.FAMILY_NAMES)
             + " maps per density (`dwa_density.MAPS`), i.e. "
             + ", ".join(f"{n_items[f]}" for f in dd.FAMILY_NAMES)
             + " items; `sweep s` = that many items x the mean, CPU seconds (wall on 2 workers is about half).", "",
             "| family | " + " | ".join(cols) + " | item | sweep s |", "|---|" + "---:|" * (len(cols) + 2)]
    for fam in dd.FAMILY_NAMES:
        means = [statistics.mean(ms[fam][c]) for c in cols]
        lines.append(f"| {fam} | " + " | ".join(f"{m:.1f}" for m in means) +
                     f" | {sum(means):.1f} | {n_items[fam] * sum(means) / 1e3:.0f} |")
    hho = {f: statistics.mean(ms[f]["planner:hho"]) + statistics.mean(ms[f]["planner:hho-guided"])
           for f in dd.FAMILY_NAMES}
    lines += ["", "HHO rows (faithful + strengthened) per item: " +
              ", ".join(f"{f} {hho[f]:.1f} ms" for f in dd.FAMILY_NAMES) + "."]
    body = "\n".join(lines)
    print(body)
    if not a.no_write:
        from _results import write_section

        write_section("Density sweep work items", body)


if __name__ == "__main__":
    main()
