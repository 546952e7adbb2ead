"""The world through Python: built by hand or from a mission file, and the exact path check."""

import os

import numpy as np
import pytest

import csc3d

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
TOUR = os.path.join(ROOT, "demos", "missions", "tour.yaml")


def test_a_world_built_in_python_checks_paths_exactly():
    world = csc3d.World(bounds=((-500, -500, 0), (1500, 1500, 800)), min_altitude=20)
    assert world.bounds[0].tolist() == [-500, -500, 0] and world.floor == 20
    i = world.add_building("tower", centre=(300, 0), side=40, height=400, margin=5)
    world.add_cylinder("mast", centre=(900, 900), radius=10, height=300)
    assert i == 0 and len(world) == 2 and world.obstacles[0].kind == "building"
    assert world.obstacles[0].radius == pytest.approx(40 / 2**0.5 + 5)
    assert world.find_obstacle("mast").radius == 10 and world.find_obstacle("nothing") is None

    start = csc3d.Configuration((0, 0, 100), (1, 0, 0))
    goal = csc3d.Configuration((700, 0, 100), (1, 0, 0))
    path = csc3d.solve_shortest(start, goal)
    check = world.check_path(path)
    assert not check.valid and check.hit == "obstacle" and world.hit_name(check) == "tower"
    # The first invalid point is on the cylinder's surface (grown by the tolerance).
    p = path.sample(check.first_invalid_length)[:3]
    assert np.hypot(p[0] - 300, p[1]) == pytest.approx(world.obstacles[0].radius, abs=1e-6)
    assert world.colliding_with((300, 0, 50)) == "tower" and world.colliding_with((0, 0, 100)) is None
    assert world.colliding_with((0, 0, 10)) == "min_altitude"

    # Above the tower the same path clears.
    high = csc3d.solve_shortest(csc3d.Configuration((0, 0, 450), (1, 0, 0)),
                                csc3d.Configuration((700, 0, 450), (1, 0, 0)))
    assert world.check_path(high).valid and bool(world.check_path(high))
    assert world.are_states_valid(high.samples(50)).all()


def test_bad_world_input_raises_value_error():
    world = csc3d.World()
    with pytest.raises(ValueError, match="hut"):
        world.add_building("hut", centre=(0, 0), side=-1, height=10)
    with pytest.raises(ValueError):
        world.set_bounds((0, 0, 0), (0, 1, 1))
    with pytest.raises(ValueError):
        world.min_altitude = -5


def test_the_tour_mission_loads():
    mission = csc3d.Mission.load(TOUR)
    assert [w.name for w in mission.waypoints] == ["W1", "W2", "W3", "W4", "W5", "W6"]
    assert mission.vehicle.load_factor == 1.2002 and mission.safety_margin == 5
    assert [o.name for o in mission.world.obstacles] == ["hall", "kiosk", "depot", "tower"]
    assert mission.world.min_altitude == 20
    assert mission.waypoints[1].position.tolist() == [900, 300, 200]
    assert np.allclose(mission.waypoints[1].direction, (0, 1, 0), atol=1e-12)


def test_a_bad_mission_raises_mission_error_a_value_error():
    text = "vehicle: {airspeed: 15, load_factor: 0.5}\nwaypoints: []\n"
    with pytest.raises(ValueError) as e:
        csc3d.Mission.parse(text, source_name="bad.yaml")
    assert isinstance(e.value, csc3d.MissionError)
    assert str(e.value).startswith("bad.yaml:")
    assert e.value.file == "bad.yaml" and e.value.line >= 1
    assert str(e.value) == f"{e.value.file}:{e.value.line}:{e.value.column}: {e.value.message}"
    with pytest.raises(csc3d.MissionError):
        csc3d.Mission.load(os.path.join(ROOT, "no-such-mission.yaml"))
