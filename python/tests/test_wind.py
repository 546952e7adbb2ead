"""Paths in wind through Python: solve_in_wind, the ground image, a mission planned and flown in wind."""

import math
import os

import numpy as np
import pytest

import csc3d

HERE = os.path.dirname(os.path.abspath(__file__))
MISSION = os.path.join(HERE, "..", "..", "demos", "missions", "tour.yaml")
START = csc3d.Configuration(position=(0, 0, 100), direction=(1, 0, 0))
GOAL = csc3d.Configuration(position=(1000, 0, 100), direction=(1, 0, 0))


def test_a_crosswind_on_a_line_has_the_closed_form_time():
    for family in csc3d.FAMILIES:
        w = csc3d.solve_in_wind(START, GOAL, (0, 9, 0), family=family)
        assert w.ok and w.status == "solved"
        assert w.time == pytest.approx(1000 / 12, rel=1e-9)
        assert w.air_length == pytest.approx(15 * w.time, rel=1e-12)
        assert w.ground_length == pytest.approx(1000, abs=1e-6)
        end = w.sample(w.air_length)
        np.testing.assert_allclose(end[:3], (1000, 0, 100), atol=1e-6)
        np.testing.assert_allclose(end[3:], (1, 0, 0), atol=1e-9)
        d = w.to_dict()
        assert d["status"] == "solved" and abs(d["crab_angle_deg"][0]) == pytest.approx(math.degrees(math.asin(0.6)))


def test_the_ground_samples_end_on_the_ground_goal_and_calm_air_is_still_air():
    goal = csc3d.Configuration(position=(300, 400, 150), direction=(0, 1, 0))
    w = csc3d.solve_in_wind(START, goal, (-4, 3, 0))
    pts = w.samples(spacing=5.0)
    np.testing.assert_allclose(pts[-1, :3], (300, 400, 150), atol=1e-5)
    calm = csc3d.solve_in_wind(START, goal, (0, 0, 0))
    assert calm.air_length == csc3d.solve_flyable(START, goal).length
    h = csc3d.air_heading_for_course((1, 0, 0), (0, 5, 0), 15.0)
    assert csc3d.crab_angle(h, (1, 0, 0)) == pytest.approx(-math.asin(5 / 15))


def test_a_wind_at_the_airspeed_is_refused():
    with pytest.raises(ValueError, match="not below the airspeed"):
        csc3d.solve_in_wind(START, GOAL, (15, 0, 0))
    with pytest.raises(ValueError, match="samples: spacing"):
        csc3d.solve_in_wind(START, GOAL, (3, 0, 0)).samples(spacing=1e-12)


def test_a_mission_planned_for_its_wind_is_flown_on_its_plan():
    mission = csc3d.Mission.load(MISSION)
    planner = csc3d.MissionPlanner(mission.vehicle, mission.world, wind=(0, 6, 0), tracking_clearance=1.0)
    report = planner.plan(mission.waypoints)
    assert report.ok and tuple(report.wind) == (0, 6, 0) and report.tracking_clearance == 1.0
    flight = csc3d.fly_mission(report, mission, wind=(0, 6, 0))
    assert flight.ok and flight.total.max_cross_track < 1.0
    still = csc3d.MissionPlanner(mission.vehicle, mission.world).plan(mission.waypoints)
    assert csc3d.fly_mission(still, mission, wind=(0, 6, 0)).total.max_cross_track > 5.0
