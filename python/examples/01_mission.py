#!/usr/bin/env python3
"""Plans a mission file with csc3d and draws it with matplotlib: a top view and a side view.

    python3 python/examples/01_mission.py [MISSION.yaml] [OUT.png]

Defaults: demos/missions/tour.yaml and mission_tour.png in the current directory. Prints the
per-segment table of `csc3d plan`; the path is coloured by the method that joined each segment.
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import csc3d  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
COLOURS = {"variant": "tab:blue", "wider-turn": "tab:orange", "planner": "tab:green"}


def main(argv):
    """Plans argv[1] (the tour by default) and draws it into argv[2]."""
    mission_file = argv[1] if len(argv) > 1 else os.path.join(HERE, "..", "..", "demos", "missions", "tour.yaml")
    png = argv[2] if len(argv) > 2 else "mission_tour.png"
    mission = csc3d.Mission.load(mission_file)
    report = csc3d.plan_mission(mission)
    print(report.table())

    dense = report.samples(spacing=2.0, full=True)  # s, x, y, z, tx, ty, tz, segment, piece
    fig, (top, side) = plt.subplots(1, 2, figsize=(13, 6))
    for obstacle in mission.world.obstacles:
        x, y = obstacle.centre
        top.add_patch(plt.Circle((x, y), obstacle.radius, color="0.6"))
        top.annotate(obstacle.name, (x, y), ha="center", va="center", fontsize=8)
        side.add_patch(plt.Rectangle((x - obstacle.radius, 0), 2 * obstacle.radius, obstacle.height,
                                     color="0.8"))
    for seg in report.segments:
        rows = dense[dense[:, 7] == seg.index + 1]
        if len(rows) == 0:
            continue
        label = seg.method if seg.method not in [s.method for s in report.segments[: seg.index]] else None
        top.plot(rows[:, 1], rows[:, 2], color=COLOURS[seg.method], label=label)
        side.plot(rows[:, 1], rows[:, 3], color=COLOURS[seg.method])
    for w in mission.waypoints:
        p, d = w.position, w.direction
        top.plot(*p[:2], "k^")
        top.annotate(w.name, p[:2], textcoords="offset points", xytext=(6, 6))
        top.arrow(p[0], p[1], 60 * d[0], 60 * d[1], width=4, color="k")
        side.plot(p[0], p[2], "k^")
    # Every drawn point was checked: the dense path stays clear of the world.
    clear = mission.world.are_states_valid(dense[:, 1:4])
    assert np.all(clear), "the dense path leaves the world's free space"

    top.set(title="top view", xlabel="x (m)", ylabel="y (m)", aspect="equal")
    side.set(title="side view", xlabel="x (m)", ylabel="z (m)")
    top.legend()
    fig.suptitle(f"{os.path.basename(mission_file)}: {report.total_length:.1f} m ({report.radius_model})")
    fig.tight_layout()
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")
    return 0 if report.ok else 3


if __name__ == "__main__":
    sys.exit(main(sys.argv))
