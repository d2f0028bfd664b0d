"""Animated GIF and still PNG of a simulated run (map in world coordinates, global path(s), trajectory,
moving obstacles, new obstacles). matplotlib with the Agg backend; the GIF uses matplotlib's Pillow writer."""

from __future__ import annotations

from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from . import _core
from ._validate import check_grid, check_int, check_real


def _extent(grid: _core.Grid) -> list:
    ox, oy = grid.origin
    return [ox, ox + grid.width * grid.resolution, oy, oy + grid.height * grid.resolution]


def _setup(grid: _core.Grid, result: Any, ax: Any) -> None:
    if abs(grid.origin_yaw) > 1e-12:
        raise ValueError(f"only axis-aligned grids can be drawn, got origin_yaw={grid.origin_yaw!r}")
    img = np.ones((grid.height, grid.width, 3))
    img[grid.occupied] = 0.0
    img[grid.unknown] = 0.6
    new = np.asarray(result.new_obstacle_cells).reshape(-1, 2)
    if len(new):
        img[new[:, 1], new[:, 0]] = (0.55, 0.55, 0.55)
    ax.imshow(img, origin="lower", extent=_extent(grid), interpolation="nearest")
    for i, p in enumerate(result.paths):
        p = np.asarray(p)
        if len(p):
            ax.plot(p[:, 0], p[:, 1], "--", color="tab:blue" if i == 0 else "tab:cyan", lw=1.2,
                    label="global path" if i == 0 else ("replanned path" if i == 1 else None))
    tr = np.asarray(result.trajectory)
    ax.plot(tr[0, 0], tr[0, 1], "o", color="tab:green", ms=7, label="start")
    if len(result.global_path):
        g = np.asarray(result.global_path)[-1]
        ax.plot(g[0], g[1], "*", color="tab:red", ms=11, label="goal")
    ax.set_xlim(*_extent(grid)[:2])
    ax.set_ylim(*_extent(grid)[2:])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def save_still(result: Any, grid: _core.Grid, path: Union[str, Path], dpi: int = 120,
               title: Optional[str] = None) -> Path:
    """Writes a PNG of the whole run: map, global path(s), trajectory, final obstacle positions."""
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle

    check_grid(grid)
    dpi = check_int(dpi, "dpi", minimum=10)
    fig, ax = plt.subplots(figsize=(6, 6))
    try:
        _setup(grid, result, ax)
        tr = np.asarray(result.trajectory)
        ax.plot(tr[:, 0], tr[:, 1], "-", color="tab:orange", lw=2, label="trajectory")
        obs = np.asarray(result.obstacle_states)
        if obs.ndim == 3 and obs.shape[0] and obs.shape[1]:
            for k in range(obs.shape[1]):
                ax.plot(obs[:, k, 0], obs[:, k, 1], ":", color="tab:purple", lw=0.8)
                ax.add_patch(Circle((obs[-1, k, 0], obs[-1, k, 1]), obs[-1, k, 4], color="tab:purple", alpha=0.6))
        ax.set_title(title or f"{result.method}: {result.reason}, {result.time_s:.1f} s, {result.length_m:.1f} m")
        ax.legend(loc="upper right", fontsize=7)
        out = Path(path)
        fig.savefig(out, dpi=dpi, bbox_inches="tight")
    finally:
        plt.close(fig)
    return out


def save_gif(result: Any, grid: _core.Grid, path: Union[str, Path], fps: int = 10, every: int = 5,
             dpi: int = 80, robot_radius: float = 0.2) -> Path:
    """Writes an animated GIF: one frame every `every` control steps, the robot as a disc of robot_radius (m),
    the moving obstacles at their positions at that step, the trajectory so far."""
    import matplotlib
    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.animation import FuncAnimation, PillowWriter
    from matplotlib.patches import Circle

    check_grid(grid)
    fps = check_int(fps, "fps", minimum=1)
    every = check_int(every, "every", minimum=1)
    dpi = check_int(dpi, "dpi", minimum=10)
    robot_radius = check_real(robot_radius, "robot_radius", minimum=0.0)
    tr = np.asarray(result.trajectory)
    obs = np.asarray(result.obstacle_states)
    n_obs = obs.shape[1] if obs.ndim == 3 and obs.shape[0] == len(tr) else 0
    frames = list(range(0, len(tr), every))
    if frames[-1] != len(tr) - 1:
        frames.append(len(tr) - 1)
    fig, ax = plt.subplots(figsize=(5, 5))
    _setup(grid, result, ax)
    line, = ax.plot([], [], "-", color="tab:orange", lw=2)
    robot = Circle((tr[0, 0], tr[0, 1]), max(robot_radius, 1e-3), color="tab:orange", alpha=0.8)
    ax.add_patch(robot)
    discs = [Circle((0, 0), obs[0, k, 4], color="tab:purple", alpha=0.7) for k in range(n_obs)]
    for d in discs:
        ax.add_patch(d)
    title = ax.set_title("")

    def draw(i: int):
        line.set_data(tr[: i + 1, 0], tr[: i + 1, 1])
        robot.center = (tr[i, 0], tr[i, 1])
        for k, d in enumerate(discs):
            d.center = (obs[i, k, 0], obs[i, k, 1])
        title.set_text(f"{result.method}  t = {i * (result.time_s / max(len(tr) - 1, 1)):.1f} s")
        return [line, robot, title, *discs]

    out = Path(path)
    try:
        anim = FuncAnimation(fig, draw, frames=frames, blit=False)
        anim.save(str(out), writer=PillowWriter(fps=fps), dpi=dpi)
    finally:
        plt.close(fig)
    return out
