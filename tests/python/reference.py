"""Independent reference implementations used by the tests (not by the library)."""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra


def segment_touches_cell(ax, ay, bx, by, cx, cy, closed=True, eps=1e-9):
    """Does the segment between the centres of cells (ax, ay), (bx, by) touch cell (cx, cy)?

    Independent of the library: samples the closed square with a separating-axis test.
    """
    x0, y0, x1, y1 = ax + 0.5, ay + 0.5, bx + 0.5, by + 0.5
    lo_x, hi_x, lo_y, hi_y = cx, cx + 1, cy, cy + 1
    if closed:
        lo_x, lo_y, hi_x, hi_y = lo_x - eps, lo_y - eps, hi_x + eps, hi_y + eps
    else:
        lo_x, lo_y, hi_x, hi_y = lo_x + eps, lo_y + eps, hi_x - eps, hi_y - eps
    if max(x0, x1) < lo_x or min(x0, x1) > hi_x or max(y0, y1) < lo_y or min(y0, y1) > hi_y:
        return False
    # the line's signed distance to the four corners must not all have the same strict sign
    dx, dy = x1 - x0, y1 - y0
    signs = [dx * (py - y0) - dy * (px - x0) for px, py in ((lo_x, lo_y), (hi_x, lo_y), (lo_x, hi_y), (hi_x, hi_y))]
    return not (all(s > 0 for s in signs) or all(s < 0 for s in signs))


def move_is_legal(occ, a, b, closed=True):
    """Legal iff no blocked cell is touched by the centre-to-centre segment (bounding box scan)."""
    h, w = occ.shape
    (ax, ay), (bx, by) = a, b
    for cy in range(min(ay, by) - 1, max(ay, by) + 2):
        for cx in range(min(ax, bx) - 1, max(ax, bx) + 2):
            if (cx, cy) == (ax, ay):
                continue
            if segment_touches_cell(ax, ay, bx, by, cx, cy, closed):
                if not (0 <= cx < w and 0 <= cy < h) or occ[cy, cx]:
                    return False
    return True


def moves_for(neighborhood):
    r = 1 if neighborhood <= 8 else 2
    out = []
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            if (dx, dy) == (0, 0):
                continue
            if neighborhood == 4 and abs(dx) + abs(dy) != 1:
                continue
            if neighborhood == 16 and not (max(abs(dx), abs(dy)) == 1 or abs(dx) + abs(dy) == 3):
                continue
            out.append((dx, dy))
    return out


def dijkstra_cost(occ, start, goal, neighborhood=8, closed=True):
    """Shortest path cost with scipy's Dijkstra on the move graph (inf when unreachable)."""
    h, w = occ.shape
    rows, cols, vals = [], [], []
    moves = moves_for(neighborhood)
    for y in range(h):
        for x in range(w):
            if occ[y, x]:
                continue
            for dx, dy in moves:
                nx, ny = x + dx, y + dy
                if 0 <= nx < w and 0 <= ny < h and not occ[ny, nx] and move_is_legal(occ, (x, y), (nx, ny), closed):
                    rows.append(y * w + x)
                    cols.append(ny * w + nx)
                    vals.append(math.hypot(dx, dy))
    m = csr_matrix((vals, (rows, cols)), shape=(h * w, h * w))
    d = dijkstra(m, indices=start[1] * w + start[0])
    return float(d[goal[1] * w + goal[0]])


def assert_path_legal(occ, path, neighborhood=8, closed=True):
    moves = set(moves_for(neighborhood))
    h, w = occ.shape
    for (ax, ay), (bx, by) in zip(path[:-1], path[1:]):
        assert (int(bx - ax), int(by - ay)) in moves, f"illegal move {(ax, ay)} -> {(bx, by)}"
        assert 0 <= bx < w and 0 <= by < h and not occ[by, bx]
        assert move_is_legal(occ, (int(ax), int(ay)), (int(bx), int(by)), closed), f"move {(ax, ay)}->{(bx, by)} sweeps a blocked cell"


def path_cost(path):
    d = np.diff(np.asarray(path, dtype=float), axis=0)
    return float(np.hypot(d[:, 0], d[:, 1]).sum())
