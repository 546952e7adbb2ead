"""Flying a planned mission through Python, as `csc3d fly` does: figures, flown states, errors."""

import json
import os
import subprocess

import numpy as np
import pytest

import csc3d

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
MISSION = os.path.join(ROOT, "demos", "missions", "c_wider_turn.yaml")


@pytest.fixture(scope="module")
def flown():
    mission = csc3d.Mission.load(MISSION)
    report = csc3d.plan_mission(mission)
    return mission, report, csc3d.fly_mission(report, mission)


def test_the_flight_follows_its_plan_within_the_load_limit(flown):
    mission, report, flight = flown
    assert flight.ok and flight.end == "completed"
    assert flight.path_length == pytest.approx(report.total_length, rel=1e-9)
    assert len(flight.segments) == len(report.segments)
    eta = mission.vehicle.load_factor
    assert np.abs(flight.load_factor).max() <= eta * (1 + 1e-9)
    assert flight.total.max_load_factor <= eta * (1 + 1e-9)
    assert flight.total.max_cross_track < 1.0  # still air: flown within a metre of the plan
    assert flight.total.max_cross_track == pytest.approx(np.abs(flight.cross_track).max())


def test_the_flown_states_are_arrays_of_one_row_a_step(flown):
    mission, report, flight = flown
    n = len(flight.time)
    assert flight.position.shape == (n, 3) and n > 100
    dt = np.diff(flight.time)
    assert dt.min() > 0 and np.allclose(dt[:-1], 1.0 / 50.0)
    # Consecutive states are an airspeed step apart (still air, constant airspeed).
    steps = np.linalg.norm(np.diff(flight.position, axis=0), axis=1)
    assert steps[:-1] == pytest.approx(mission.vehicle.airspeed / 50.0, rel=1e-3)
    # The flight starts on the plan's first waypoint and ends near its last.
    np.testing.assert_allclose(flight.position[0], mission.waypoints[0].position, atol=1e-9)
    assert np.linalg.norm(flight.position[-1] - mission.waypoints[-1].position) < 2.0
    assert flight.segment.min() == 0 and flight.segment.max() == len(report.segments) - 1
    assert np.all(np.diff(flight.segment) >= 0)
    assert flight.saturated.dtype == bool and len(flight.saturated) == n
    assert np.all(np.abs(flight.pitch) < np.pi / 2)


def test_the_dict_and_table_are_those_of_the_command_line(flown):
    mission, report, flight = flown
    d = flight.to_dict()
    assert d["ok"] and d["end"] == "completed" and len(d["segments"]) == len(report.segments)
    assert d["total"]["max_cross_track"] == pytest.approx(flight.total.max_cross_track)
    assert "max" in flight.table().lower()
    cli = os.environ.get("CSC3D_CLI")
    if cli:
        out = subprocess.run([cli, "fly", MISSION, "--json", "--clearance", "0", "--load-margin", "0"], capture_output=True, text=True, check=True).stdout
        assert json.loads(out)["flight"] == d


def test_wind_pushes_the_flight_off_its_path(flown):
    mission, report, still = flown
    windy = csc3d.fly_mission(report, mission, wind=(4.0, 0.0, 0.0))
    assert windy.total.max_cross_track > still.total.max_cross_track


def test_bad_input_raises_value_error_with_the_message_of_the_library(flown):
    mission, report, flight = flown
    with pytest.raises(ValueError, match="rate"):
        csc3d.fly_mission(report, mission, rate=0.0)
    with pytest.raises(ValueError, match="wind"):
        csc3d.fly_mission(report, mission, wind=(100.0, 0.0, 0.0))
    with pytest.raises(TypeError):
        csc3d.fly_mission(report, mission, 50.0)  # rate is keyword-only


def test_a_dubins_airplane_mission_is_refused_naming_the_segment():
    mission = csc3d.Mission.load(MISSION)
    report = csc3d.plan_mission(mission, family="dubins-airplane", no_planner=True)
    assert report.ok
    with pytest.raises(ValueError, match=r"segment 1 \(W1 -> W2\).*CSC pieces only"):
        csc3d.fly_mission(report, mission)


def test_the_six_degree_of_freedom_model():
    mission = csc3d.Mission.load(os.path.join(ROOT, "demos", "missions", "downtown.yaml"))
    report = csc3d.plan_mission(mission)
    with pytest.raises(ValueError, match="the models are 'point-mass' and 'jsbsim'"):
        csc3d.fly_mission(report, mission, model="six-dof")
    with pytest.raises(ValueError, match="jsbsim_vehicle"):
        csc3d.fly_mission(report, mission, model="jsbsim")  # planned for 15 m/s
    own = csc3d.jsbsim_vehicle()
    assert own.airspeed == 25.0 and own.load_factor == 1.5
    planner = csc3d.MissionPlanner(own, mission.world, tracking_clearance=1.0, load_margin=0.03)
    plan = planner.plan(mission.waypoints)
    try:
        flight = csc3d.fly_mission(plan, mission, model="jsbsim")
    except RuntimeError as e:
        if "no executable" in str(e):
            pytest.skip("no JSBSim executable (scripts/install-deps.sh installs it)")
        raise
    assert flight.ok and flight.end == "completed"
    assert flight.total.max_cross_track < 5.0
