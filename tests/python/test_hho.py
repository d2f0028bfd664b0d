import math

import numpy as np
import pytest

import gridnav
from gridnav import _core
from gridnav.hho import escaping_energy, levy_sigma, levy_step


def walls_grid():
    occ = np.zeros((20, 20), dtype=bool)
    occ[2:17, 6] = True
    occ[3:18, 13] = True
    return gridnav.Grid(occ)


def segments_free(grid, path):
    return all(_core.segment_blocked_cells(grid, *path[i - 1], *path[i]) == 0 for i in range(1, len(path)))


def dense_check(grid, path, n=4000):
    """Independent check: sample each segment densely and look up the cell of each sample."""
    occ = grid.occupied
    for i in range(1, len(path)):
        (x0, y0), (x1, y1) = path[i - 1], path[i]
        t = np.linspace(0.0, 1.0, n)
        cx = np.floor(x0 + (x1 - x0) * t + 0.5).astype(int)
        cy = np.floor(y0 + (y1 - y0) * t + 0.5).astype(int)
        if occ[cy, cx].any():
            return False
    return True


def test_open_map_path_and_types():
    g = gridnav.Grid(np.zeros((15, 15), dtype=bool))
    h = gridnav.HHO(hawks=20, iterations=60, waypoints=3, seed=1)
    r = h.plan(g, (0, 0), (14, 14))
    assert r.found and r.status == gridnav.Status.SUCCESS
    assert r.path.dtype == np.float64 and r.path.shape == (5, 2)
    assert tuple(r.path[0]) == (0.0, 0.0) and tuple(r.path[-1]) == (14.0, 14.0)
    assert math.hypot(14, 14) - 1e-9 <= r.length < 1.05 * math.hypot(14, 14)
    assert r.expansions >= 20 * 60
    assert r.nodes == 5


def test_walls_collision_free_and_improves():
    g = walls_grid()
    h = gridnav.HHO(seed=3)
    r = h.plan(g, (1, 1), (18, 18))
    assert r.found, r.message
    assert segments_free(g, r.path) and dense_check(g, r.path)
    hist = h.history
    assert hist.shape == (200,)
    assert np.all(np.diff(hist) <= 0)
    assert hist[-1] < hist[0]
    assert hist[-1] == pytest.approx(r.length)
    assert h.fitness(g, r.path) == pytest.approx(r.length)


def test_static_scene_found():
    from gridnav.scenes import load_dwa_static

    sc = load_dwa_static()
    r = gridnav.HHO(seed=0).plan(sc.grid, sc.start, sc.goal)
    assert r.found and dense_check(sc.grid, r.path)


def test_seed_reproducible():
    g = walls_grid()
    a = gridnav.HHO(seed=7, iterations=80).plan(g, (1, 1), (18, 18))
    b = gridnav.HHO(seed=7, iterations=80).plan(g, (1, 1), (18, 18))
    c = gridnav.HHO(seed=8, iterations=80).plan(g, (1, 1), (18, 18))
    assert np.array_equal(a.path, b.path) and a.expansions == b.expansions
    assert not np.array_equal(a.path, c.path)


def test_collision_reported_not_faked():
    occ = np.zeros((6, 10), dtype=bool)
    occ[2:5, 6:9] = True
    occ[3, 7] = False  # goal cell enclosed
    g = gridnav.Grid(occ)
    h = gridnav.HHO(hawks=10, iterations=20, seed=0)
    r = h.plan(g, (0, 0), (7, 3))
    assert not r.found and r.status == gridnav.Status.NO_PATH
    assert r.path.shape[0] == 0 and "blocked" in r.message
    assert h.best_polyline.shape == (8, 2)


def test_formulas():
    sigma = (math.gamma(2.5) * math.sin(math.pi * 0.75) / (math.gamma(1.25) * 1.5 * 2 ** 0.25)) ** (1 / 1.5)
    assert levy_sigma(1.5) == pytest.approx(sigma, rel=1e-12)
    rng = _core.Xoshiro256(5)
    u, v = rng.normal(), rng.normal()
    assert levy_step(u, v) == pytest.approx(0.01 * u * sigma / abs(v) ** (1 / 1.5), rel=1e-12)
    rng = _core.Xoshiro256(9)
    for t in (0, 50, 199):
        e0 = 2 * rng.uniform() - 1
        assert escaping_energy(e0, t, 200) == pytest.approx(2 * e0 * (1 - t / 200))
    assert _core.jump_strength(0.25) == pytest.approx(1.5)


def test_bad_endpoints_give_status():
    g = walls_grid()
    h = gridnav.HHO(hawks=5, iterations=3)
    assert h.plan(g, (-1, 0), (5, 5)).status == gridnav.Status.INVALID_START
    assert h.plan(g, (0, 0), (6, 5)).status == gridnav.Status.INVALID_GOAL


@pytest.mark.parametrize("kw,exc", [
    ({"hawks": 1}, ValueError), ({"iterations": 0}, ValueError), ({"waypoints": 0}, ValueError),
    ({"seed": -1}, ValueError), ({"hawks": 2.5}, TypeError), ({"segment_penalty": float("nan")}, ValueError),
    ({"levy_beta": 0.0}, ValueError), ({"levy_beta": 3.0}, ValueError), ({"cell_penalty": -1}, ValueError),
    ({"sort_waypoints": 1}, TypeError),
])
def test_bad_params(kw, exc):
    with pytest.raises(exc, match=next(iter(kw))):
        gridnav.HHO(**kw)


def test_bad_plan_args():
    h = gridnav.HHO(hawks=5, iterations=3)
    with pytest.raises(TypeError, match="grid"):
        h.plan(np.zeros((3, 3)), (0, 0), (1, 1))
    with pytest.raises(TypeError, match="start"):
        h.plan(walls_grid(), (0.5, 0), (1, 1))
