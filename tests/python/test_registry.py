"""The one registry of planner and method names (gridnav.registry)."""

import numpy as np
import pytest

import gridnav
from gridnav import registry


def test_every_planner_plans_and_every_method_names_a_planner():
    grid = gridnav.Grid(np.zeros((12, 12), bool))
    for name in registry.planner_names():
        r = registry.make_planner(name).plan(grid, (0, 0), (11, 11))
        assert r.found, name
    for name in registry.method_names():
        assert registry.method(name).planner in registry.PLANNERS


def test_kwargs_reach_the_class_and_unknown_names_are_refused():
    assert registry.make_planner("astar", heuristic="euclidean").params.heuristic == gridnav._core.HeuristicKind.EUCLIDEAN
    assert registry.make_planner("astar24").params.neighborhood == 24
    assert registry.make_planner("hho", seed=7).params.seed == 7
    with pytest.raises(ValueError, match="planner must be one of astar"):
        registry.make_planner("improved")
    with pytest.raises(ValueError, match="method must be one of optimized-dwa"):
        registry.method("optimised-dwa")
    with pytest.raises(TypeError):
        registry.PLANNERS["x"] = None  # read-only
