"""README's Python example, line for line (tests/docs/check_readme.py checks that every line of
README's block is here, in order), with checks of what it prints."""

import os

import numpy as np
import pytest

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")


def test_the_readme_example_runs_and_its_comments_are_true(monkeypatch):
    monkeypatch.chdir(ROOT)  # README's paths are relative to the repository
    import csc3d

    start = csc3d.Configuration(position=(0, 0, 100), direction=(1, 0, 0))
    goal = csc3d.Configuration(position=(600, 300, 250), direction=(0, 1, 0))
    model = csc3d.RadiusModel.plane_dependent(csc3d.Vehicle(airspeed=15, load_factor=1.2002))
    path = csc3d.solve_shortest(start, goal, model)       # also solve(): all four variants
    print(path.variant, path.length, path.r1, path.r2)    # short-short 700.18 68.39 49.88
    xyz_t = path.samples(100)                             # 100 x 6 numpy array: x, y, z, tx, ty, tz

    mission = csc3d.Mission.load("demos/missions/tour.yaml")
    report = csc3d.plan_mission(mission)                  # the fallbacks and report of `csc3d plan`
    print(report.table())
    dense = report.samples(spacing=1.0)                   # the dense path, N x 6
    assert mission.world.are_states_valid(dense).all()
    flight = csc3d.fly_mission(report, mission)          # flown as `csc3d fly` flies it
    print(flight.total.max_cross_track, flight.position.shape)  # metres off the plan; N x 3

    # What the comments say.
    assert str(path.variant) == "short-short"
    assert (round(path.length, 2), round(path.r1, 2), round(path.r2, 2)) == (700.18, 68.39, 49.88)
    assert xyz_t.shape == (100, 6)
    np.testing.assert_allclose(xyz_t[-1, :3], (600, 300, 250), atol=1e-6)
    np.testing.assert_allclose(xyz_t[-1, 3:], (0, 1, 0), atol=1e-6)
    assert "5 of 5 segments planned" in report.table()
    assert dense.shape[1] == 6
    assert np.linalg.norm(np.diff(dense[:, :3], axis=0), axis=1).max() <= 1.0 + 1e-6
    assert flight.end == "completed" and flight.total.max_cross_track < 1.0
    assert flight.position.shape == (len(flight.time), 3)
