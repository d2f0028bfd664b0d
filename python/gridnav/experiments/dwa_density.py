"""The optimised-DWA paper's obstacle-density sweep (10 / 30 / 50 %), registered in ``gridnav reproduce`` as
``dwa_density``, and the optimised-DWA issue's "Done when" run on the same maps (three moving discs, 10 % and
30 %; success rate of the optimised and the plain DWA):

    python -m gridnav.experiments.dwa_density --maps 100 [--jobs 2]

Both use ONE definition of maps, endpoints, seeds and success: :mod:`gridnav.experiments.density_maps`.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .._validate import check_int
from ..dwa import DWAConfig
from ..reproduce import Experiment, Section, Table, fmt
from ..runner import run_items
from .common import HHO_PARAMS, TIME_LIMIT_S, Entry, by_entry, label, nanmean, run_entry, success_pct
from .density_maps import DENSITIES, GOAL_CELL, RESOLUTION_M, START_CELL, density_map

#: Rows per density: HHO alone, the two simulated methods, improved A* alone.
ENTRIES = (Entry("planner", "hho"), Entry("method", "optimized-dwa"), Entry("method", "dwa"),
           Entry("planner", "improved-astar"))
PAPER = [
    {"density_pct": 10, "algorithm": "Optimized DWA", "length_m": 24.5, "turns": 5, "success_pct": 100},
    {"density_pct": 10, "algorithm": "Traditional HHO", "length_m": 31.2, "turns": 12, "success_pct": 100},
    {"density_pct": 30, "algorithm": "Optimized DWA", "length_m": 27.8, "turns": 8, "success_pct": 98},
    {"density_pct": 30, "algorithm": "Traditional HHO", "length_m": 35.6, "turns": 16, "success_pct": 95},
    {"density_pct": 50, "algorithm": "Optimized DWA", "length_m": 32.1, "turns": 11, "success_pct": 92},
    {"density_pct": 50, "algorithm": "Traditional HHO", "length_m": 40.3, "turns": 19, "success_pct": 85},
]
COLUMNS = ["density_pct", "algorithm", "registry", "maps", "length_m", "turns", "success_pct", "time_s"]
PCTS = tuple(int(round(d * 100)) for d in DENSITIES)


def make_items(quick: bool) -> List[Dict[str, Any]]:
    """One item per (density, map index): 100 maps per density (quick: 12)."""
    n = 12 if quick else 100
    return [{"density": d, "index": i} for d in DENSITIES for i in range(n)]


def run_item(item: Dict[str, Any]) -> Dict[str, Any]:
    """The entries on map ``index`` of ``family`` at ``density`` (run seed = the index), without the paths.

    Optional keys: ``family`` ("iid"), ``entries`` (registry keys, default :data:`ENTRIES`), ``discs`` (random
    moving discs per simulated run, default 0), ``config`` (DWAConfig), ``max_time_s`` (TIME_LIMIT_S).
    """
    g, seed, draws = density_map(item["density"], item["index"], item.get("family", "iid"))
    entries = [Entry.parse(k) for k in item["entries"]] if "entries" in item else ENTRIES
    sim = {"obstacles": item.get("discs") or None, "config": item.get("config"),
           "max_time_s": item.get("max_time_s", TIME_LIMIT_S)}
    rows = [run_entry(e, g, START_CELL, GOAL_CELL, item["index"], RESOLUTION_M, **(sim if e.kind == "method" else {}))
            for e in entries]
    for r in rows:
        r.pop("path", None)
    return {"density": item["density"], "index": item["index"], "map_seed": seed, "draws": draws, "rows": rows,
            "blocked": int(g.count(1))}


def _summary(entry: Entry, density: float, runs: List[Dict[str, Any]]) -> Dict[str, Any]:
    ok = [x for x in runs if x["success"]]
    return {"density_pct": int(round(density * 100)), "algorithm": label(entry), "registry": entry.key, "maps": len(runs),
            "length_m": nanmean([x["length_m"] for x in ok]), "turns": nanmean([x["turns"] for x in ok]),
            "success_pct": success_pct(runs), "time_s": nanmean([x["time_s"] for x in runs])}


def _trip(d: Dict[int, Dict[str, Any]], key: str) -> str:
    """'a / b / c': one value per density."""
    return " / ".join(fmt(d[p][key]) for p in PCTS)


def _hho_paragraph(hho: Dict[int, Dict[str, Any]], ast: Dict[int, Dict[str, Any]], acc: Dict[float, float]) -> str:
    """HHO's success per density against the paper's, and why its levels are low on these maps."""
    succ = [hho[p]["success_pct"] for p in PCTS]
    straight = math.hypot(GOAL_CELL[0] - START_CELL[0], GOAL_CELL[1] - START_CELL[1])
    return (
        f"HHO's success rate is {succ[0]:.0f} / {succ[1]:.0f} / {succ[2]:.0f} % at 10 / 30 / 50 % obstacles "
        f"(paper: 100 / 95 / 85 %). The paper's trend (success falls with density) "
        f"{'holds' if succ[0] >= succ[1] >= succ[2] else 'does not hold'}, but the levels are far lower than the "
        f"paper's at 30 % and 50 %: on i.i.d. random maps that still connect the corners, the free space is a "
        f"narrow, winding corridor that a {HHO_PARAMS['waypoints'] + 1}-segment polyline rarely threads (maps with a "
        f"path are rare: {100 * acc[0.3]:.0f} % of 30 % maps and {100 * acc[0.5]:.2f} % of 50 % maps have one). "
        f"Where HHO succeeds its paths average {_trip(hho, 'length_m')} m (paper: 31.2 / 35.6 / 40.3 m) with "
        f"{_trip(hho, 'turns')} turns (paper: 12 / 16 / 19; ours is bounded by K). "
        f"The {label(Entry('planner', 'improved-astar'))} always succeeds (a path exists by construction) with "
        f"{_trip(ast, 'length_m')} m. "
        f"Note that the paper's optimised-DWA 24.5 m at 10 % is shorter than the straight line between the static "
        f"map's start and goal ({straight:.1f} m), so the paper's density maps cannot share those endpoints; we keep "
        f"them.")


def _per_density(a: Dict[int, Dict[str, Any]], b: Dict[int, Dict[str, Any]], key: str, holds) -> str:
    """Whether a claim about ``key`` holds at each density, with both values: 'holds at every density (...)',
    or 'holds at 10 % (26.6 vs 27.0), does not hold at 30 % (...), cannot be checked at 50 % (...)'."""
    parts, verdicts = [], set()
    for p in PCTS:
        x, y = a[p][key], b[p][key]
        v = "cannot be checked" if not (np.isfinite(x) and np.isfinite(y)) else \
            ("holds" if holds(x, y) else "does not hold")
        verdicts.add(v)
        parts.append((p, v, f"{fmt(x)} vs {fmt(y)}"))
    if verdicts == {"holds"}:
        return "holds at every density (" + "; ".join(f"{p} %: {t}" for p, _, t in parts) + ")"
    return ", ".join(f"{v} at {p} % ({t})" for p, v, t in parts)


def _points(maps: int) -> str:
    """What one map is worth in a success rate: '1 point', '8.3 points'."""
    pts = 100.0 / max(1, maps)
    return "1 point" if pts == 1 else f"{pts:.1f} points"


def _dwa_paragraph(od: Dict[int, Dict[str, Any]], pd_: Dict[int, Dict[str, Any]],
                   hho: Dict[int, Dict[str, Any]]) -> str:
    """Optimised and plain DWA per density, and the paper's two claims against HHO, density by density."""
    def diff(key: str, spec: str) -> str:
        return " / ".join(format(od[p][key] - pd_[p][key], spec) for p in PCTS)

    higher = _per_density(od, hho, "success_pct", lambda x, y: x >= y)
    shorter = _per_density(od, hho, "length_m", lambda x, y: x < y)
    return (
        f" Optimised DWA (improved A* global path + optimised DWA, simulated) succeeds in {_trip(od, 'success_pct')} % "
        f"(paper: 100 / 98 / 92 %), plain DWA (classic A* + DWA) in {_trip(pd_, 'success_pct')} %; optimised DWA "
        f"drives {_trip(od, 'length_m')} m (paper: 24.5 / 27.8 / 32.1 m) with {_trip(od, 'turns')} turning episodes "
        f"(paper: 5 / 8 / 11), plain DWA {_trip(pd_, 'length_m')} m with {_trip(pd_, 'turns')}. The claim that "
        f"optimised DWA succeeds at least as often as HHO {higher} (success %, optimised DWA vs HHO alone); the claim "
        f"that its paths are shorter than HHO's {shorter} (m, over the successful runs; it cannot be checked where "
        f"HHO has no successful run). The paper has no plain-DWA row here; ours: optimised minus plain DWA success "
        f"{diff('success_pct', '+.0f')} points, driven length {diff('length_m', '+.2f')} m "
        f"(with {od[PCTS[0]]['maps']} maps per density one map is {_points(od[PCTS[0]]['maps'])}). "
        f"Success of a DWA run = goal reached without a collision within the time limit; HHO's = a collision-free "
        f"global path.")


def _parameters(n: int, acc: Dict[float, float]) -> str:
    return (f"{n} maps per density (20 x 20 cells of 1 m), start cell {START_CELL}, goal cell {GOAL_CELL} (the robot "
            f"starts at the cell centre, heading to the goal). Map j at density d is the first i.i.d. Bernoulli(d) "
            f"map (start and goal cells forced free) with an 8-connected path among numpy "
            f"`default_rng(d% * 10^9 + j * 10^6 + k)`, k = 0, 1, ... (`gridnav.experiments.density_maps`, shared "
            f"with the DWA done-when script); the fraction of draws with a path was {100 * acc[0.1]:.1f} / "
            f"{100 * acc[0.3]:.1f} / {100 * acc[0.5]:.2f} %. No moving discs (the paper's density maps are static). "
            f"HHO: {HHO_PARAMS}, seed j on map j. Length and turns are averaged over the successful runs.")


def reduce(items: List[Any], results: List[Dict[str, Any]], out: Path, quick: bool) -> Section:
    """The density table (ours beside the paper's) and its paragraph."""
    rows: List[Dict[str, Any]] = []
    per: Dict[Entry, Dict[int, Dict[str, Any]]] = {e: {} for e in ENTRIES}
    acc: Dict[float, float] = {}
    for d in DENSITIES:
        rs = [r for r in results if r["density"] == d]
        acc[d] = len(rs) / sum(r["draws"] for r in rs)
        for e in ENTRIES:
            s = _summary(e, d, by_entry([row for r in rs for row in r["rows"]], e))
            per[e][s["density_pct"]] = s
            rows.append(s)
    hho, ast = per[Entry("planner", "hho")], per[Entry("planner", "improved-astar")]
    od, pd_ = per[Entry("method", "optimized-dwa")], per[Entry("method", "dwa")]
    para = _hho_paragraph(hho, ast, acc) + _dwa_paragraph(od, pd_, hho)
    table = Table("dwa_density", "Density sweep: average path length, turns and success rate", COLUMNS, rows,
                  PAPER, para)
    return Section("Optimised-DWA paper: obstacle-density sweep", [table], [],
                   _parameters(len(items) // len(DENSITIES), acc))


EXPERIMENT = Experiment("dwa_density", "Optimised-DWA paper: obstacle-density sweep (10/30/50 %)", make_items,
                        run_item, reduce)


# ---------------------------------------------------------------------------------------------------
# The optimised-DWA issue's done-when run: the same maps, seeds and success, with moving discs
# ---------------------------------------------------------------------------------------------------


def run(n_maps: int = 50, densities: Sequence[float] = (0.1, 0.3), n_obstacles: int = 3, first_map: int = 0,
        methods: Sequence[str] = ("optimized-dwa", "dwa"), config: Optional[DWAConfig] = None,
        max_time_s: float = TIME_LIMIT_S, jobs: int = 1, family: str = "iid") -> dict:
    """The sweep's maps ``first_map .. first_map + n_maps - 1`` at each density (density_maps.density_map: every
    map has a global path), each method simulated with ``n_obstacles`` random moving discs (run seed = map index).

    Returns {density: {"maps": n_maps, "draws": candidate maps drawn, method: {"success": k, "rate": k / maps,
    "collided": c, "reasons": {...}, "mean_length_m": ..., "mean_time_s": ...}}} (means over successful runs).
    """
    n_maps = check_int(n_maps, "n_maps", minimum=1)
    first_map = check_int(first_map, "first_map", minimum=0)
    n_obstacles = check_int(n_obstacles, "n_obstacles", minimum=0)
    entries = [Entry("method", m).key for m in methods]
    items = [{"density": d, "index": first_map + i, "family": family, "entries": entries, "discs": n_obstacles,
              "config": config, "max_time_s": max_time_s} for d in densities for i in range(n_maps)]
    results = run_items([(run_item, it) for it in items], check_int(jobs, "jobs", minimum=1), None,
                        label="dwa-density")
    return {d: _done_when_summary([r for r in results if r["density"] == d], methods) for d in densities}


def _done_when_summary(results: List[Dict[str, Any]], methods: Sequence[str]) -> Dict[str, Any]:
    """One density of :func:`run`'s result."""
    out: Dict[str, Any] = {"maps": len(results), "draws": sum(r["draws"] for r in results)}
    for m in methods:
        rs = by_entry([row for r in results for row in r["rows"]], Entry("method", m))
        ok = [r for r in rs if r["success"]]
        reasons: Dict[str, int] = {}
        for r in rs:
            reasons[r["reason"]] = reasons.get(r["reason"], 0) + 1
        out[m] = {"success": len(ok), "collided": sum(1 for r in rs if r["collided"]), "reasons": reasons,
                  "rate": len(ok) / len(rs) if rs else float("nan"),
                  "mean_length_m": float(np.mean([r["length_m"] for r in ok])) if ok else float("nan"),
                  "mean_time_s": float(np.mean([r["sim_time_s"] for r in ok])) if ok else float("nan")}
    return out


def main(argv: Optional[Sequence[str]] = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=int, default=50, help="maps per density (default 50)")
    ap.add_argument("--first-map", type=int, default=0,
                    help="index of the first map (default 0; the report uses 0..99, the HHO tuning 1000..)")
    ap.add_argument("--density", type=float, nargs="+", default=[0.1, 0.3], help="densities (default 0.1 0.3)")
    ap.add_argument("--obstacles", type=int, default=3, help="random moving discs per run (default 3)")
    ap.add_argument("--max-time", type=float, default=TIME_LIMIT_S,
                    help=f"simulated time limit per run, s (default {TIME_LIMIT_S:.0f})")
    ap.add_argument("--k2-max", type=float, default=None, help="override DWAConfig.k2_max")
    ap.add_argument("--jobs", type=int, default=1, help="worker processes (default 1)")
    a = ap.parse_args(argv)
    cfg = DWAConfig() if a.k2_max is None else DWAConfig(k2_max=a.k2_max)
    print(json.dumps(run(a.maps, a.density, n_obstacles=a.obstacles, first_map=a.first_map, config=cfg,
                         max_time_s=a.max_time, jobs=a.jobs), indent=1))


if __name__ == "__main__":
    main()
