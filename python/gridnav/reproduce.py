"""`gridnav reproduce`: run the papers' experiments in parallel and write REPORT.md, CSVs and figures.

Design: an experiment is an :class:`Experiment` with three plain functions:

- ``make_items(quick) -> list``: independent, picklable work items (tuples/dicts; Grids pickle too);
- ``run_item(item) -> dict``: a module-level function run in a worker process;
- ``reduce(items, results, out_dir, quick) -> Section``: tables (ours beside the paper's), CSVs,
  figures and one paragraph per table saying which of the paper's claims hold on our runs.

:func:`registry` lists the registered experiments; :func:`run` executes every work item of every
experiment over a process pool (``jobs=1`` runs in-process) with a progress bar, then reduces and
writes the report.
"""

from __future__ import annotations

import csv
import math
import os
import platform
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .hho import TUNED_PARAMS
from .runner import run_items

# ---------------------------------------------------------------------------------------------------
# Framework
# ---------------------------------------------------------------------------------------------------


@dataclass
class Table:
    """One report table: our rows and the paper's rows over the same columns."""

    name: str                      # CSV file stem
    title: str
    columns: List[str]
    rows: List[Dict[str, Any]]     # ours
    paper_rows: List[Dict[str, Any]] = field(default_factory=list)
    paragraph: str = ""            # which claims hold on our runs


@dataclass
class Figure:
    file: str      # PNG file name inside the output folder
    caption: str


@dataclass
class Section:
    title: str
    tables: List[Table]
    figures: List[Figure] = field(default_factory=list)
    parameters: str = ""           # markdown: parameters and seeds


@dataclass(frozen=True)
class Experiment:
    name: str
    title: str
    make_items: Callable[[bool], List[Any]]
    run_item: Callable[[Any], Dict[str, Any]]
    reduce: Callable[[List[Any], List[Dict[str, Any]], Path, bool], Section]


def _fmt(v: Any) -> str:
    if v is None:
        return "n/a"
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        f = float(v)
        if math.isnan(f):
            return "n/a"
        if f != 0 and abs(f) < 0.01:
            return f"{f:.2e}"
        return f"{f:.2f}"
    return str(v)


def _markdown_table(t: Table) -> str:
    cols = ["source"] + t.columns
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for src, rows in (("ours", t.rows), ("paper", t.paper_rows)):
        for r in rows:
            lines.append("| " + " | ".join([src] + [_fmt(r.get(c)) for c in t.columns]) + " |")
    return "\n".join(lines)


def _write_csv(t: Table, out: Path) -> Path:
    path = out / f"{t.name}.csv"
    with path.open("w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["source"] + t.columns)
        w.writeheader()
        for src, rows in (("ours", t.rows), ("paper", t.paper_rows)):
            for r in rows:
                w.writerow({"source": src, **{c: ("" if r.get(c) is None else r.get(c)) for c in t.columns}})
    return path


def write_report(sections: Sequence[Section], out: Path, header: str) -> Path:
    parts = [header]
    for s in sections:
        parts.append(f"## {s.title}\n")
        if s.parameters:
            parts.append(s.parameters.strip() + "\n")
        for t in s.tables:
            _write_csv(t, out)
            parts.append(f"### {t.title}\n")
            parts.append(_markdown_table(t) + "\n")
            parts.append(f"CSV: [`{t.name}.csv`]({t.name}.csv). Rows labelled `paper` are the paper's numbers.\n")
            if t.paragraph:
                parts.append(t.paragraph.strip() + "\n")
        for fig in s.figures:
            parts.append(f"![{fig.caption}]({fig.file})\n\n*{fig.caption}*\n")
    path = out / "REPORT.md"
    path.write_text("\n".join(parts))
    return path


def run(out: os.PathLike | str, quick: bool = False, jobs: Optional[int] = None,
        only: Optional[Sequence[str]] = None, progress: Optional[bool] = None, scheduler: Any = None) -> Path:
    """Runs the registered experiments (or those named in ``only``) and writes ``out/REPORT.md``. The work
    items run on ``jobs`` local processes, or on Dask when ``scheduler`` is given (gridnav.runner.run_items)."""
    from . import __version__

    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    jobs = (os.cpu_count() or 1) if jobs is None else int(jobs)
    if jobs < 1:
        raise ValueError(f"jobs must be >= 1, got {jobs!r}")
    exps = registry()
    if only:
        known = {e.name for e in exps}
        bad = [n for n in only if n not in known]
        if bad:
            raise ValueError(f"unknown experiment(s) {bad}; known: {sorted(known)}")
        exps = [e for e in exps if e.name in only]
    t0 = time.perf_counter()
    items = [(e, e.make_items(quick)) for e in exps]
    work = [(e.run_item, it) for e, its in items for it in its]
    results = run_items(work, jobs, progress, label="reproduce", scheduler=scheduler)
    sections, k = [], 0
    for e, its in items:
        sections.append(e.reduce(its, results[k:k + len(its)], out_dir, quick))
        k += len(its)
    wall = time.perf_counter() - t0
    header = (f"# gridnav reproduction report\n\n"
              f"Written by `gridnav reproduce --out {out_dir}{' --quick' if quick else ''} --jobs {jobs}` "
              f"(gridnav {__version__}, Python {platform.python_version()}, {platform.machine()}, "
              f"{os.cpu_count()} cores; {'quick' if quick else 'full'} run, {len(work)} work items, "
              f"{wall:.1f} s wall).\n\n"
              "Every table shows our measurements (`ours`) beside the numbers printed in the paper (`paper`). "
              "Times are wall-clock planning times on this machine and are not comparable with the paper's "
              "hardware. Experiments: " + ", ".join(f"`{e.name}`" for e, _ in items) + ".\n")
    return write_report(sections, out_dir, header)


def registry() -> List[Experiment]:
    """The registered experiments, in report order. See the slots at the end of this module."""
    return [
        Experiment("improved_astar", "Improved-A* paper: 35 x 35 grids at 10 % and 20 % obstacles", _ia_items,
                   _ia_run, _ia_reduce),
        Experiment("dwa_static", "Optimised-DWA paper: static 20 m x 20 m map", _static_items, _static_run,
                   _static_reduce),
        Experiment("dwa_dynamic", "Optimised-DWA paper: dynamic scenes", _dynamic_items, _dynamic_run,
                   _dynamic_reduce),
        Experiment("dwa_density", "Optimised-DWA paper: obstacle-density sweep (10/30/50 %)", _density_items,
                   _density_run, _density_reduce),
    ]


# ---------------------------------------------------------------------------------------------------
# Planners used by the experiments
# ---------------------------------------------------------------------------------------------------

HHO_PARAMS: Dict[str, Any] = dict(TUNED_PARAMS)
"""The paper's HHO set-up (50 hawks, 200 iterations; beta1 = beta2 = 2 are the HHO defaults we use); the encoding
(K = 10 offsets from the start-goal line, initialised within +-3 cells of it, plus a penalty of 20 per cell of
segment inside obstacles) was chosen by the tuning sweep of docs/hho.md on maps disjoint from the report's."""

START_CELL, GOAL_CELL = (1, 19), (19, 1)


IMPROVED_ASTAR_LABEL = "Improved A* (alone)"

# Methods of the static and density tables. After issue 4 is merged, add "optimized-dwa" and "dwa"
# (they go through _simulate_row, which calls gridnav.simulate).
STATIC_METHODS: Tuple[str, ...] = ("hho", "optimized-dwa", "dwa", "improved-astar")
DENSITY_METHODS: Tuple[str, ...] = ("hho", "optimized-dwa", "dwa", "improved-astar")
#: Methods whose runs depend on the seed on the static map (DWA without moving obstacles is deterministic).
SEEDED_STATIC = ("hho",)


def _plan_row(method: str, grid, start, goal, seed: int, resolution: float) -> Dict[str, Any]:
    """One global-planner run as a row: search nodes, length (m), turns, path nodes, time (s). `method` is a
    navigation method of gridnav.registry ("optimized-dwa", "dwa": simulated) or a planner ("hho",
    "improved-astar": the global planner alone)."""
    from . import registry

    if method in ("optimized-dwa", "dwa"):
        return _simulate_row(method, grid, start, goal, seed, resolution)
    kwargs = {"seed": seed, **HHO_PARAMS} if method == "hho" else {}
    r = registry.make_planner(method, **kwargs).plan(grid, start, goal)
    return {"method": method, "seed": seed, "success": bool(r.found), "search_nodes": int(r.expansions),
            "length_m": r.length * resolution if r.found else float("nan"),
            "turns": int(r.turns) if r.found else float("nan"),
            "path_nodes": int(r.nodes) if r.found else float("nan"), "time_s": float(r.time_s),
            "path": np.asarray(r.path, dtype=float).tolist() if r.found else []}


def _simulate_row(method: str, grid, start, goal, seed: int, resolution: float,
                  obstacles=None, new_obstacles=None) -> Dict[str, Any]:
    """One global + local run through gridnav.simulate, as a row. search_nodes = the initial global plan's
    expansions; path_nodes = vertices of that global path; turns = turning episodes of the driven trajectory
    (|w| > 0.1 rad/s); length = driven length; time = wall-clock compute (global planning + every DWA step)."""
    import gridnav

    sx, sy = (start[0] + 0.5) * resolution, (start[1] + 0.5) * resolution
    gx, gy = (goal[0] + 0.5) * resolution, (goal[1] + 0.5) * resolution
    theta = math.atan2(gy - sy, gx - sx)
    r = gridnav.simulate(grid, start=(sx, sy, theta), goal=(gx, gy), method=method, obstacles=obstacles,
                         new_obstacles=new_obstacles, seed=seed)
    return {"method": method, "seed": seed, "success": bool(r.success), "collided": bool(r.collided),
            "reason": r.reason, "search_nodes": int(r.global_expansions), "length_m": float(r.length_m),
            "turns": int(r.turns), "path_nodes": len(r.global_path), "time_s": float(r.compute_time_s),
            "replans": int(r.replans), "sim_time_s": float(r.time_s),
            "path": (np.asarray(r.trajectory)[::5, :2] / resolution - 0.5).tolist()}


METHOD_LABELS = {"hho": f"HHO (ours, K = {HHO_PARAMS['waypoints']} waypoints)", "improved-astar": IMPROVED_ASTAR_LABEL,
                 "optimized-dwa": "Optimised DWA", "dwa": "DWA"}


def _nanmean(xs: Sequence[float]) -> float:
    a = np.asarray([x for x in xs if x is not None], dtype=float)
    a = a[~np.isnan(a)]
    return float(a.mean()) if a.size else float("nan")


# ---------------------------------------------------------------------------------------------------
# (a) static map
# ---------------------------------------------------------------------------------------------------

STATIC_PAPER = [
    {"algorithm": "Traditional HHO", "runs": None, "success_pct": None, "search_nodes": 57, "length_m": 36.3,
     "turns": 17, "path_nodes": 32, "time_s": 3.25},
    {"algorithm": "Optimized DWA", "runs": None, "success_pct": None, "search_nodes": 39, "length_m": 28.1,
     "turns": 7, "path_nodes": 21, "time_s": 1.92},
]


def _static_items(quick: bool) -> List[Any]:
    seeds = range(5 if quick else 30)
    items = []
    for m in STATIC_METHODS:
        for s in (seeds if m in SEEDED_STATIC else [0]):
            items.append({"method": m, "seed": int(s)})
    return items


def _static_run(item: Dict[str, Any]) -> Dict[str, Any]:
    from .scenes import load_dwa_static

    sc = load_dwa_static()
    return _plan_row(item["method"], sc.grid, sc.start, sc.goal, item["seed"], sc.grid.resolution)


def _static_reduce(items, results, out: Path, quick: bool) -> Section:
    from .scenes import load_dwa_static

    sc = load_dwa_static()
    rows = []
    by_method: Dict[str, List[Dict[str, Any]]] = {}
    for r in results:
        by_method.setdefault(r["method"], []).append(r)
    for m, rs in by_method.items():
        ok = [r for r in rs if r["success"]]
        rows.append({"algorithm": METHOD_LABELS.get(m, m), "runs": len(rs),
                     "success_pct": 100.0 * len(ok) / len(rs),
                     "search_nodes": _nanmean([r["search_nodes"] for r in rs]),
                     "length_m": _nanmean([r["length_m"] for r in ok]), "turns": _nanmean([r["turns"] for r in ok]),
                     "path_nodes": _nanmean([r["path_nodes"] for r in ok]),
                     "time_s": _nanmean([r["time_s"] for r in rs])})
    cols = ["algorithm", "runs", "success_pct", "search_nodes", "length_m", "turns", "path_nodes", "time_s"]
    hho = next((r for r in rows if r["algorithm"] == METHOD_LABELS["hho"]), None)
    ast = next((r for r in rows if r["algorithm"] == IMPROVED_ASTAR_LABEL), None)
    odwa = next((r for r in rows if r["algorithm"] == METHOD_LABELS["optimized-dwa"]), None)
    pdwa = next((r for r in rows if r["algorithm"] == METHOD_LABELS["dwa"]), None)
    straight = math.hypot(GOAL_CELL[0] - START_CELL[0], GOAL_CELL[1] - START_CELL[1])
    para = []
    if hho and odwa:
        def cmp(key: str, better: str = "lower") -> str:
            a, b = odwa[key], hho[key]
            if not (np.isfinite(a) and np.isfinite(b)):
                return "n/a"
            holds = a < b if better == "lower" else a > b
            return f"{_fmt(a)} vs {_fmt(b)}: {'holds' if holds else 'does not hold'}"
        para.append(
            f"The paper's claims for optimised DWA against HHO on the static map: shorter path "
            f"({cmp('length_m')}; paper 28.1 vs 36.3 m), fewer turns ({cmp('turns')}; paper 7 vs 17), fewer search "
            f"nodes ({cmp('search_nodes')}; paper 39 vs 57), fewer path nodes ({cmp('path_nodes')}; paper 21 vs 32), "
            f"less time ({cmp('time_s')}; paper 1.92 vs 3.25 s). Optimised DWA reached the goal "
            f"{'without' if odwa['success_pct'] == 100 else 'NOT without'} collision; plain DWA "
            f"{_fmt(pdwa['length_m']) if pdwa else 'n/a'} m with {_fmt(pdwa['turns']) if pdwa else 'n/a'} turns. "
            f"Definitions differ by method and are not the paper's (it does not define them): for the DWA rows "
            f"search nodes are the global planner's expansions (improved A* for optimised DWA, classic A* for DWA), "
            f"path nodes the vertices of that global path, turns the turning episodes of the driven trajectory "
            f"(|w| > 0.1 rad/s), length the driven length and time the wall-clock compute of global planning plus "
            f"every DWA step of the run; for HHO search nodes are fitness "
            f"evaluations (at least hawks x iterations = {HHO_PARAMS['hawks'] * HHO_PARAMS['iterations']}), path nodes "
            f"the polyline's vertices (K + 2 = {HHO_PARAMS['waypoints'] + 2}) and turns its vertices where the heading "
            f"changes (at most K + 1 segments). The paper's 57 search nodes cannot be an evaluation count of a "
            f"50-hawk, 200-iteration HHO and its 17 turns / 32 path nodes imply an encoding finer than it describes.")
    if hho and ast:
        para.append(
            f"HHO found a collision-free path in {hho['success_pct']:.0f} % of {hho['runs']} seeded runs, "
            f"{_fmt(hho['length_m'])} m on average (paper's HHO: 36.3 m); improved A* alone gives "
            f"{_fmt(ast['length_m'])} m (straight line {straight:.1f} m) in {ast['time_s'] * 1e3:.2f} ms.")
    table = Table("dwa_static", "Static map: search nodes, path length, turns, path nodes, time", cols, rows,
                  STATIC_PAPER, " ".join(para))
    fig = _static_figure(sc, results, out)
    params = (f"Map `maps/dwa_static/static20.map` (20 x 20 cells of 1 m, origin (0, 0)), start cell "
              f"{sc.start} (world {sc.start_world} m), goal cell {sc.goal} (world {sc.goal_world} m). "
              f"HHO: {HHO_PARAMS} plus the defaults of `gridnav.HHO` (segment penalty 100, cell penalty 10, "
              f"E = 2 E0 (1 - t/T), J = 2 (1 - r5), Levy beta 1.5, scale 0.01); seeds "
              f"0..{sum(1 for i in items if i['method'] == 'hho') - 1}. Improved A*: `gridnav.ImprovedAStar()` (24 "
              f"neighbours, beta 0.5, sigma 10). Optimised DWA / DWA: `gridnav.simulate(method='optimized-dwa' / 'dwa')`, "
              f"default `DWAConfig` (paper's a_v 0.2 m/s^2, a_w 20 rad/s^2, k1..k4 0.05/0.2/0.2/0.1, dt 0.1 s, "
              f"inflation 0.2 m; see docs/dwa.md), deterministic without moving obstacles (one run each). "
              f"Means over runs; length, turns and path nodes over the successful runs only.")
    return Section("Optimised-DWA paper: static map", [table], [fig], params)


_COLORS = {"hho": "tab:orange", "improved-astar": "tab:blue", "optimized-dwa": "tab:green", "dwa": "tab:red"}


def _scene_axes(sc):
    """(pyplot, figure, axes) with the 20 m x 20 m scene drawn: obstacles black, new obstacles gray."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ax.imshow(sc.grid.occupied, cmap="gray_r", origin="lower", extent=(0, 20, 0, 20), interpolation="nearest")
    for x, y in sc.new_obstacles:
        ax.add_patch(plt.Rectangle((x, y), 1, 1, color="0.6", zorder=2))
    return plt, fig, ax


def _finish_scene(plt, fig, ax, sc, out: Path, name: str, title: str, ncol: int) -> str:
    """Draws start, goal and the moving discs (arrows: 4 s of motion), labels the axes, saves `name`."""
    ax.plot(*sc.start_world, "go", ms=8, label="start")
    ax.plot(*sc.goal_world, "r*", ms=12, label="goal")
    for x, y, vx, vy, rad in sc.moving_obstacles:
        ax.add_patch(plt.Circle((x, y), rad, color="tab:purple", alpha=0.6, zorder=4))
        ax.arrow(x, y, 4 * vx, 4 * vy, width=0.05, color="tab:purple", zorder=4)
    ax.set_xlim(0, 20)
    ax.set_ylim(0, 20)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=ncol, fontsize=7)
    ax.set_title(title, fontsize=8)
    fig.savefig(out / name, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return name


def _static_figure(sc, results, out: Path) -> Figure:
    plt, fig, ax = _scene_axes(sc)
    shown = set()
    for r in results:
        if r["success"] and r["method"] not in shown and r["path"]:
            p = np.asarray(r["path"]) + 0.5  # cell coordinates -> metres (1 m cells, origin 0)
            ax.plot(p[:, 0], p[:, 1], "-o", ms=2.5, color=_COLORS.get(r["method"], "k"),
                    label=f"{METHOD_LABELS.get(r['method'], r['method'])} (seed {r['seed']})", zorder=3)
            shown.add(r["method"])
    name = _finish_scene(plt, fig, ax, sc, out, "dwa_static.png",
                         "static map: planned paths (gray: new obstacles, purple: moving)", ncol=2)
    return Figure(name, "Static map with the first successful path of each method; gray cells are the "
                        "dynamic experiment's new obstacles, purple discs the moving obstacles (arrows: 4 s).")


# ---------------------------------------------------------------------------------------------------
# (b) density sweep
# ---------------------------------------------------------------------------------------------------

DENSITIES = (0.1, 0.3, 0.5)
DENSITY_PAPER = [
    {"density_pct": 10, "algorithm": "Optimized DWA", "length_m": 24.5, "turns": 5, "success_pct": 100},
    {"density_pct": 10, "algorithm": "Traditional HHO", "length_m": 31.2, "turns": 12, "success_pct": 100},
    {"density_pct": 30, "algorithm": "Optimized DWA", "length_m": 27.8, "turns": 8, "success_pct": 98},
    {"density_pct": 30, "algorithm": "Traditional HHO", "length_m": 35.6, "turns": 16, "success_pct": 95},
    {"density_pct": 50, "algorithm": "Optimized DWA", "length_m": 32.1, "turns": 11, "success_pct": 92},
    {"density_pct": 50, "algorithm": "Traditional HHO", "length_m": 40.3, "turns": 19, "success_pct": 85},
]
_SEED_STRIDE = 1_000_000  # map j of a density draws seeds j * stride, j * stride + 1, ... until it has a path


def density_map(density: float, index: int, width: int = 20, height: int = 20):
    """Map number ``index`` of the sweep: the first i.i.d. Bernoulli(density) map (start and goal cells kept
    free) in the seed block [index * 10^6, ...) that has an 8-connected path. Returns (grid, seed, draws)."""
    from . import _core
    from .planners import AStar

    planner = AStar(neighborhood=8)
    base = int(round(density * 100)) * 10**9 + index * _SEED_STRIDE
    for k in range(_SEED_STRIDE):
        rng = np.random.default_rng(base + k)
        occ = rng.random((height, width)) < density
        occ[START_CELL[1], START_CELL[0]] = occ[GOAL_CELL[1], GOAL_CELL[0]] = False
        g = _core.Grid(occ)
        if planner.plan(g, START_CELL, GOAL_CELL).found:
            return g, base + k, k + 1
    raise RuntimeError(f"no map with a path at density {density} in {_SEED_STRIDE} draws")


def _density_items(quick: bool) -> List[Any]:
    n = 12 if quick else 100
    return [{"density": d, "index": i} for d in DENSITIES for i in range(n)]


def _density_run(item: Dict[str, Any]) -> Dict[str, Any]:
    g, seed, draws = density_map(item["density"], item["index"])
    rows = [_plan_row(m, g, START_CELL, GOAL_CELL, item["index"], 1.0) for m in DENSITY_METHODS]
    for r in rows:
        r.pop("path", None)
    return {"density": item["density"], "index": item["index"], "map_seed": seed, "draws": draws, "rows": rows,
            "blocked": int(g.count(1))}


def _density_reduce(items, results, out: Path, quick: bool) -> Section:
    rows = []
    acc: Dict[float, float] = {}
    for d in DENSITIES:
        rs = [r for r in results if r["density"] == d]
        acc[d] = len(rs) / sum(r["draws"] for r in rs)
        for m in DENSITY_METHODS:
            runs = [row for r in rs for row in r["rows"] if row["method"] == m]
            ok = [x for x in runs if x["success"]]
            rows.append({"density_pct": int(round(d * 100)), "algorithm": METHOD_LABELS.get(m, m), "maps": len(runs),
                         "length_m": _nanmean([x["length_m"] for x in ok]),
                         "turns": _nanmean([x["turns"] for x in ok]),
                         "success_pct": 100.0 * len(ok) / len(runs) if runs else float("nan"),
                         "time_s": _nanmean([x["time_s"] for x in runs])})
    cols = ["density_pct", "algorithm", "maps", "length_m", "turns", "success_pct", "time_s"]
    hho = {r["density_pct"]: r for r in rows if r["algorithm"] == METHOD_LABELS["hho"]}
    ast = {r["density_pct"]: r for r in rows if r["algorithm"] == IMPROVED_ASTAR_LABEL}
    succ = [hho[p]["success_pct"] for p in (10, 30, 50)]
    straight = math.hypot(GOAL_CELL[0] - START_CELL[0], GOAL_CELL[1] - START_CELL[1])
    para = (
        f"HHO's success rate is {succ[0]:.0f} / {succ[1]:.0f} / {succ[2]:.0f} % at 10 / 30 / 50 % obstacles "
        f"(paper: 100 / 95 / 85 %). The paper's trend (success falls with density) "
        f"{'holds' if succ[0] >= succ[1] >= succ[2] else 'does not hold'}, but the levels are far lower than the paper's "
        f"at 30 % and 50 %: on i.i.d. random maps that still connect the corners, the free space is a narrow, winding "
        f"corridor that a {HHO_PARAMS['waypoints'] + 1}-segment polyline rarely threads (maps with a path are rare: "
        f"{100 * acc[0.3]:.0f} % of 30 % maps and {100 * acc[0.5]:.2f} % of 50 % maps have one). "
        f"Where HHO succeeds its paths average {_fmt(hho[10]['length_m'])} / {_fmt(hho[30]['length_m'])} / "
        f"{_fmt(hho[50]['length_m'])} m (paper: 31.2 / 35.6 / 40.3 m) with {_fmt(hho[10]['turns'])} / "
        f"{_fmt(hho[30]['turns'])} / {_fmt(hho[50]['turns'])} turns (paper: 12 / 16 / 19; ours is bounded by K). "
        f"The {IMPROVED_ASTAR_LABEL} always succeeds (a path exists by construction) with "
        f"{_fmt(ast[10]['length_m'])} / {_fmt(ast[30]['length_m'])} / {_fmt(ast[50]['length_m'])} m. "
        f"Note that the paper's optimised-DWA 24.5 m at 10 % is shorter than the straight line between the static "
        f"map's start and goal ({straight:.1f} m), so the paper's density maps cannot share those endpoints; we keep "
        f"them.")
    od = {r["density_pct"]: r for r in rows if r["algorithm"] == METHOD_LABELS["optimized-dwa"]}
    pd_ = {r["density_pct"]: r for r in rows if r["algorithm"] == METHOD_LABELS["dwa"]}
    if od and pd_:
        def trip(d: Dict[int, Dict[str, Any]], key: str) -> str:
            return " / ".join(_fmt(d[p][key]) for p in (10, 30, 50))

        def diff(key: str, spec: str) -> str:
            return " / ".join(format(od[p][key] - pd_[p][key], spec) for p in (10, 30, 50))
        shorter = all(np.isfinite(od[p]["length_m"]) and np.isfinite(hho[p]["length_m"])
                      and od[p]["length_m"] < hho[p]["length_m"] for p in (10, 30, 50))
        higher = all(od[p]["success_pct"] >= hho[p]["success_pct"] for p in (10, 30, 50))
        para += (
            f" Optimised DWA (improved A* global path + optimised DWA, simulated) succeeds in {trip(od, 'success_pct')} % "
            f"(paper: 100 / 98 / 92 %), plain DWA (classic A* + DWA) in {trip(pd_, 'success_pct')} %; optimised DWA "
            f"drives {trip(od, 'length_m')} m (paper: 24.5 / 27.8 / 32.1 m) with {trip(od, 'turns')} turning episodes "
            f"(paper: 5 / 8 / 11), plain DWA {trip(pd_, 'length_m')} m with {trip(pd_, 'turns')}. The claim that "
            f"optimised DWA succeeds at least as often as HHO {'holds' if higher else 'does not hold'} at every density; "
            f"that its paths are shorter than HHO's {'holds' if shorter else 'does not hold (or HHO has no successful run)'} "
            f"at every density. The paper has no plain-DWA row here; ours: optimised minus plain DWA success "
            f"{diff('success_pct', '+.0f')} points, driven length {diff('length_m', '+.2f')} m "
            f"(with {od[10]['maps']} maps per density one map is 1 point). Success of a DWA run = goal reached without "
            f"a collision within the time limit; HHO's = a collision-free global path.")
    table = Table("dwa_density", "Density sweep: average path length, turns and success rate", cols, rows,
                  DENSITY_PAPER, para)
    n = len(items) // len(DENSITIES)
    params = (f"{n} maps per density (20 x 20 cells of 1 m), start cell {START_CELL}, goal cell {GOAL_CELL}. Map j at "
              f"density d is the first i.i.d. Bernoulli(d) map (start and goal cells forced free) with an 8-connected "
              f"path among numpy `default_rng(d% * 10^9 + j * 10^6 + k)`, k = 0, 1, ...; the fraction of draws with a "
              f"path was {100 * acc[0.1]:.1f} / {100 * acc[0.3]:.1f} / {100 * acc[0.5]:.2f} %. HHO: {HHO_PARAMS}, "
              f"seed j on map j. Length and turns are averaged over the successful runs.")
    return Section("Optimised-DWA paper: obstacle-density sweep", [table], [], params)


# ---------------------------------------------------------------------------------------------------
# (c) the improved-A* paper's experiment (python/gridnav/experiments/improved_astar.py)
# ---------------------------------------------------------------------------------------------------

IA_COLUMNS = ["maps_set", "algorithm", "obstacles_pct", "maps", "path_length", "path_length_sd", "searched_nodes",
              "searched_nodes_sd", "time_ms", "search_ms", "detect_ms", "prep_ms", "turning_angle_deg", "turns",
              "opt_length_pct", "opt_nodes_pct", "opt_time_pct", "opt_search_time_pct", "opt_angle_pct"]


def _more_less(pct: float, pos: str, neg: str) -> str:
    """'3.1 % longer' / '2.0 % shorter' from a signed percentage ('4.2x slower' beyond 100 %)."""
    if pct >= 100.0:
        return f"{1.0 + pct / 100.0:.1f}x {pos}"
    return f"{abs(pct):.1f} % {pos if pct >= 0 else neg}"


def _ia_items(quick: bool) -> List[Any]:
    from .experiments import improved_astar as ia

    seeds = range(10 if quick else 100)
    return [("fixed", d, -1) for d in ia.DENSITIES] + [("random", d, s) for d in ia.DENSITIES for s in seeds]


def _ia_run(item: Tuple[str, int, int]) -> Dict[str, Any]:
    from .experiments import improved_astar as ia

    source, density, seed = item
    rows = ia.fixed_rows(density) if source == "fixed" else ia.random_rows(seed, density)
    return {"rows": rows}


def _ia_reduce(items, results, out: Path, quick: bool) -> Section:
    from .experiments import improved_astar as ia

    rows = [r for res in results for r in res["rows"]]
    n_seeds = len({i[2] for i in items if i[0] == "random"})
    result = ia.assemble(rows, n_seeds, ia.DENSITIES)
    import matplotlib

    matplotlib.use("Agg")
    paths_png, mask_png = ia.plot_paths(out, ia.DENSITIES), ia.plot_concave_mask(out, ia.DENSITIES)
    ours = []
    for s in result["summary"]:
        ours.append({"maps_set": "random maps" if s["source"] == "random" else "fixed map",
                     "algorithm": ia.LABELS[s["algorithm"]], "obstacles_pct": s["density"], "maps": s["maps"],
                     "path_length": s["length"], "path_length_sd": s["length_sd"], "searched_nodes": s["expansions"],
                     "searched_nodes_sd": s["expansions_sd"], "time_ms": s["time_ms"], "search_ms": s["search_ms"],
                     "detect_ms": s["detect_ms"], "prep_ms": s["prep_ms"], "turning_angle_deg": s["turning_angle_deg"], "turns": s["turns"],
                     "opt_length_pct": s["opt_length"], "opt_nodes_pct": s["opt_expansions"],
                     "opt_time_pct": s["opt_time"], "opt_search_time_pct": s["opt_search_time"],
                     "opt_angle_pct": s["opt_angle"]})
    paper = [{"maps_set": "paper's maps", "algorithm": ia.LABELS[p["algorithm"]], "obstacles_pct": p["density"],
              "path_length": p["length"], "searched_nodes": p["expansions"], "time_ms": p["time_s"] * 1e3,
              "turning_angle_deg": p["turning_angle_deg"], "opt_length_pct": p.get("opt_length"),
              "opt_nodes_pct": p.get("opt_expansions"), "opt_time_pct": p.get("opt_time"),
              "opt_angle_pct": p.get("opt_angle")} for p in result["paper"]]
    para = []
    for c in result["criteria"]:
        imp = next(s for s in result["summary"] if s["source"] == "random" and s["density"] == c["density"]
                   and s["algorithm"] == "improved")
        pap = next(p for p in result["paper"] if p["density"] == c["density"] and p["algorithm"] == "improved")
        para.append(
            f"At {c['density']} % on {imp['maps']} random maps, improved A* expands {100 * c['expansions_ratio']:.1f} % "
            f"of classic A*'s nodes (a {imp['opt_expansions']:.1f} % reduction; paper: {pap['opt_expansions']:.1f} %), "
            f"so the claim of far fewer searched nodes {'holds' if c['expansions_ok'] else 'does not hold'}; its path "
            f"is {_more_less(100 * (c['length_ratio'] - 1), 'longer', 'shorter')} than classic A*'s (paper: "
            f"{_more_less(-pap['opt_length'], 'longer', 'shorter')}), "
            f"its total turning angle is {100 * c['angle_ratio']:.0f} % of classic A*'s (paper: "
            f"{100 - pap['opt_angle']:.0f} %, claim {'holds' if c['angle_ok'] else 'does not hold'} at our 70 % bar), "
            f"and its search alone is {_more_less(-imp['opt_search_time'], 'slower', 'faster')} but "
            f"{_more_less(-imp['opt_time'], 'slower', 'faster')} once the "
            f"concave detector ({imp['detect_ms']:.2f} ms per query on a fresh map) is charged to every query "
            f"(paper: {pap['opt_time']:.1f} % faster).")
    para.append("The paper's 24-neighbour row being longer than classic A* (44.0 vs 42.8 at 20 %) cannot happen "
                "with Euclidean move costs: a 24-neighbour optimum is never longer than an 8-neighbour one. "
                "The ablation rows show where the gain comes from: L(d) alone gives almost all the node "
                "reduction on random maps; the concave penalty matters only on the fixed maps with built traps.")
    table = Table("improved_astar_table", "Classic A* vs 24-neighbour A* vs improved A* (35 x 35)", IA_COLUMNS,
                  ours, paper, " ".join(para))
    figs = [Figure(paths_png.name, "Paths of the three planners over the fixed maps"),
            Figure(mask_png.name, "Concave (trap) mask found by the 7 x 7 detector on the fixed maps")]
    st = result["settings"]
    params = (f"{st['size']} x {st['size']} grids, start {st['start']}, goal {st['goal']} (cells), fixed maps "
              f"`maps/seed001/astar35_{{10,20}}.map`, random maps seeds 0..{n_seeds - 1} per density "
              f"(`gridnav.experiments.improved_astar.random_map`). Improved A*: 24 neighbours, beta = "
              f"{st['beta']}, sigma = {st['sigma']}, 7 x 7 window, default shape library; classic A*: 8 neighbours, "
              f"Euclidean h as in the paper. Times: search_ms = fastest of 3 queries once the planner has prepared the "
              f"map (its legal-move masks: prep_ms, paid once per map); detect_ms = the concave detector on the map "
              f"(improved A* only); time_ms = search + detector, the paper's per-query time. Means ± population sd.")
    return Section("Improved-A* paper: 35 x 35 grids", [table], figs, params)


# ---------------------------------------------------------------------------------------------------
# (d) dynamic scenes: new obstacles on the planned route, moving obstacles
# ---------------------------------------------------------------------------------------------------

DYNAMIC_METHODS: Tuple[str, ...] = ("optimized-dwa", "dwa", "hho")
DYNAMIC_SCENARIOS = {
    "new": "3 new obstacles on the planned route (appear after planning, seen within 3 m)",
    "moving": "the scene's 3 moving discs",
    "new+moving": "new obstacles and the scene's moving discs",
    "new+random-moving": "new obstacles and 3 random moving discs (drawn from the seed)",
}


def _dynamic_items(quick: bool) -> List[Any]:
    items = []
    for sc in DYNAMIC_SCENARIOS:
        for m in DYNAMIC_METHODS:
            # DWA runs on the fixed scenes are deterministic; HHO and the random discs depend on the seed.
            n = (3 if quick else 10) if (sc == "new+random-moving" or m == "hho") else 1
            items += [{"scenario": sc, "method": m, "seed": s} for s in range(n)]
    return items


def _dynamic_run(item: Dict[str, Any]) -> Dict[str, Any]:
    from .scenes import load_dwa_static

    sc = load_dwa_static()
    scen = item["scenario"]
    new = np.asarray(sc.new_obstacles, dtype=np.int64) if scen.startswith("new") else None
    if scen in ("moving", "new+moving"):
        obstacles: Any = np.asarray(sc.moving_obstacles, dtype=float)
    elif scen == "new+random-moving":
        obstacles = 3
    else:
        obstacles = None
    row = _simulate_row(item["method"], sc.grid, sc.start, sc.goal, item["seed"], sc.grid.resolution,
                        obstacles=obstacles, new_obstacles=new)
    row["scenario"] = scen
    return row


def _dynamic_reduce(items, results, out: Path, quick: bool) -> Section:
    from .scenes import load_dwa_static

    rows = []
    for scen in DYNAMIC_SCENARIOS:
        for m in DYNAMIC_METHODS:
            rs = [r for r in results if r["scenario"] == scen and r["method"] == m]
            if not rs:
                continue
            ok = [r for r in rs if r["success"]]
            rows.append({"scenario": scen, "algorithm": METHOD_LABELS.get(m, m), "runs": len(rs),
                         "success_pct": 100.0 * len(ok) / len(rs),
                         "collisions": sum(1 for r in rs if r["collided"]),
                         "length_m": _nanmean([r["length_m"] for r in ok]),
                         "turns": _nanmean([r["turns"] for r in ok]),
                         "replans": _nanmean([r["replans"] for r in rs]),
                         "time_s": _nanmean([r["time_s"] for r in rs])})
    cols = ["scenario", "algorithm", "runs", "success_pct", "collisions", "length_m", "turns", "replans", "time_s"]

    def rate(m: str) -> float:
        rs = [r for r in results if r["method"] == m]
        return 100.0 * sum(r["success"] for r in rs) / max(1, len(rs))

    def colls(m: str) -> int:
        return sum(1 for r in results if r["method"] == m and r["collided"])

    reasons = {m: sorted({r["reason"] for r in results if r["method"] == m and not r["success"]})
               for m in DYNAMIC_METHODS}
    od, hh = rate("optimized-dwa"), rate("hho")
    para = (f"Over all dynamic runs, optimised DWA succeeds in {od:.0f} % ({colls('optimized-dwa')} collisions), plain "
            f"DWA in {rate('dwa'):.0f} % ({colls('dwa')} collisions) and HHO (its global path tracked by the plain DWA, "
            f"replanned with HHO when a discovered obstacle blocks it) in {hh:.0f} % ({colls('hho')} collisions). "
            f"The paper's claim that optimised DWA avoids the new obstacles while HHO fails to "
            + ("holds" if od == 100 and hh < 100 else
               "holds only for its first half: optimised DWA avoids them, but so does HHO once its path is tracked "
               "and replanned like the others (the paper does not say how its HHO reacted to new obstacles)"
               if od == 100 else
               "holds in direction (optimised DWA succeeds more often)" if od > hh else "does not hold")
            + " on our runs. Failure reasons: " + "; ".join(f"{METHOD_LABELS.get(m, m)}: {', '.join(v) or 'none'}"
                                                    for m, v in reasons.items()) +
            ". The paper gives no table for this experiment (only a figure and the statement above), so there is no "
            "paper row; a run succeeds when the robot reaches the goal without touching a static cell or a disc.")
    table = Table("dwa_dynamic", "Dynamic scenes: success, collisions, path length, turns", cols, rows, [], para)
    sc = load_dwa_static()
    fig = _dynamic_figure(sc, results, out)
    params = ("Scene `maps/dwa_static/static20.{map,json}`: " + "; ".join(f"`{k}`: {v}" for k, v in
                                                                        DYNAMIC_SCENARIOS.items()) +
              f". Robot radius 0.2 m, global path on the map inflated by 0.2 + 0.2 m, sensor range 3 m, control "
              f"period 0.1 s, time limit 200 s, a run is 'stuck' after 30 s without progress. HHO: {HHO_PARAMS}.")
    return Section("Optimised-DWA paper: dynamic scenes", [table], [fig], params)


def _dynamic_figure(sc, results, out: Path) -> Figure:
    plt, fig, ax = _scene_axes(sc)
    for r in results:
        if r["scenario"] == "new+moving" and r["seed"] == 0 and r["path"]:
            p = np.asarray(r["path"]) + 0.5
            ax.plot(p[:, 0], p[:, 1], "-", lw=1.6, color=_COLORS.get(r["method"], "k"),
                    label=f"{METHOD_LABELS.get(r['method'], r['method'])}: "
                          f"{'goal' if r['success'] else r['reason']}", zorder=3)
    name = _finish_scene(plt, fig, ax, sc, out, "dwa_dynamic.png",
                         "new obstacles (gray) + moving discs (purple, start positions): driven trajectories", ncol=1)
    return Figure(name, "Driven trajectories in the scene with new obstacles (gray) and moving discs (purple, "
                        "at their start positions; arrows: 4 s of motion).")
