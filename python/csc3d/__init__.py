"""csc3d: flyable 3D paths for fixed-wing aircraft.

Variable-radius 3D CSC paths (arc, straight, arc), each arc in its own inclined plane with that
plane's minimum turn radius; the world of buildings with the exact path check; waypoint missions
planned with the fallbacks of ``csc3d plan``. Bindings of the C++ library (docs/python.md).
"""

from ._csc3d import (
    VARIANTS,
    Arc,
    Configuration,
    Mission,
    MissionError,
    MissionPlanner,
    MissionReport,
    Obstacle,
    Path,
    PathCheck,
    RadiusModel,
    SegmentReport,
    Solution,
    Solver,
    Vehicle,
    Waypoint,
    World,
    available_planners,
    comparison_table,
    has_planner_fallback,
    plan_mission,
    saving_percent,
    set_planner_seed,
    solve,
    solve_shortest,
)

__all__ = [
    "VARIANTS",
    "Arc",
    "Configuration",
    "Mission",
    "MissionError",
    "MissionPlanner",
    "MissionReport",
    "Obstacle",
    "Path",
    "PathCheck",
    "RadiusModel",
    "SegmentReport",
    "Solution",
    "Solver",
    "Vehicle",
    "Waypoint",
    "World",
    "available_planners",
    "comparison_table",
    "has_planner_fallback",
    "plan_mission",
    "saving_percent",
    "set_planner_seed",
    "solve",
    "solve_shortest",
]
