"""`gridnav demo`: plan on a shipped MovingAI map, print the result and write a PNG."""

from __future__ import annotations

from pathlib import Path

from ..data import maps_dir
from ..maps import load_map, load_scenarios, scenario_map_path
from ..planners import AStar


def _run(args) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scen_path = maps_dir() / "movingai" / "dao" / "den312d.map.scen"
    scen = load_scenarios(scen_path)[-1]
    grid = load_map(scenario_map_path(scen_path, scen))
    result = AStar().plan(grid, scen.start, scen.goal)
    print(f"map {scen.map}: {grid.width}x{grid.height}, start {scen.start}, goal {scen.goal}")
    print(f"  {result.status.name}: cost {result.cost:.6f} (file's optimum {scen.optimal_length}), "
          f"{result.expansions} expansions, {result.time_s * 1e3:.2f} ms, {result.turns} turns")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.imshow(grid.occupied, cmap="gray_r", origin="upper", interpolation="nearest")
    if result.found:
        ax.plot(result.path[:, 0], result.path[:, 1], "r-", lw=1.5, label="A* (8-neighbour)")
    ax.plot(*scen.start, "go", label="start")
    ax.plot(*scen.goal, "b*", ms=10, label="goal")
    ax.legend(loc="lower right", fontsize=8)
    ax.set_title(f"{scen.map}: cost {result.cost:.2f}")
    fig.savefig(out / "demo_movingai.png", dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {out / 'demo_movingai.png'}")
    return 0 if result.found else 1


def register(sub) -> None:
    p = sub.add_parser("demo", help="plan on a shipped map and write a figure")
    p.add_argument("--out", default="results", help="output folder (default: results)")
    p.set_defaults(func=_run)
