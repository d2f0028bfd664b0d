"""gridnav: robot path planning on occupancy grids.

Global planners (classic A*, 24-neighbour A*, the improved A* of the seed paper), the optimised
Dynamic Window Approach local planner and its baselines, map loaders (MovingAI, ROS map_server,
OctoMap), and the drivers that reproduce both papers' experiments.
"""

from ._core import (COST_FREE, COST_INSCRIBED, COST_LETHAL, COST_UNKNOWN, FREE, OCCUPIED, UNKNOWN, Costmap, Grid,
                    PathMetrics, PlanResult, Status)
from .maps import Scenario, load_map, load_scenarios
from .planners import AStar, path_metrics, shortcut_path, snap_goal
from .jps import JPS
from .improved import DEFAULT_CONCAVE_SHAPES, ConcaveShapes, ImprovedAStar, detect_concave
from .hho import HHO
from .ros_map import RosMap, load_image_map, load_ros_map, read_ros_map, save_map
from .octomap import load_octomap
from .dwa import DWA, DWAConfig
from .navigator import Navigator, NavigatorConfig
from .simulate import SimulationResult, simulate
from . import robots
from . import registry

__version__ = "0.1.0"

__all__ = [
    "COST_FREE",
    "COST_INSCRIBED",
    "COST_LETHAL",
    "COST_UNKNOWN",
    "Costmap",
    "FREE",
    "OCCUPIED",
    "UNKNOWN",
    "AStar",
    "ConcaveShapes",
    "DEFAULT_CONCAVE_SHAPES",
    "ImprovedAStar",
    "JPS",
    "detect_concave",
    "DWA",
    "DWAConfig",
    "Grid",
    "Navigator",
    "NavigatorConfig",
    "HHO",
    "PathMetrics",
    "PlanResult",
    "Scenario",
    "SimulationResult",
    "Status",
    "load_image_map",
    "load_map",
    "load_octomap",
    "load_ros_map",
    "read_ros_map",
    "RosMap",
    "save_map",
    "load_scenarios",
    "path_metrics",
    "shortcut_path",
    "snap_goal",
    "simulate",
    "registry",
    "robots",
]
