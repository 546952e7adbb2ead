"""Geographic missions and the exports an autopilot reads (docs/autopilot.md), from Python: the
district of demos/geo, its origin and conversions, the points of its path, and the plan file,
WPL and setpoint table as `csc3d plan` writes them."""

import json
import os

import numpy as np
import pytest

import csc3d

DISTRICT = os.path.join(os.path.dirname(__file__), "..", "..", "demos", "geo", "district.yaml")


@pytest.fixture(scope="module")
def planned():
    mission = csc3d.Mission.load(DISTRICT)
    return mission, csc3d.plan_mission(mission)


def test_the_origin_and_its_conversions(planned):
    mission, _ = planned
    assert mission.origin == pytest.approx((47.3769, 8.5417, 408.0))
    assert mission.skipped_footprints == []
    w1 = mission.waypoints[0]
    lat, lon, alt = mission.to_geographic(w1.position)
    assert (lat, lon) == pytest.approx((47.3769, 8.5417), abs=1e-9)
    np.testing.assert_allclose(mission.to_local(lat, lon, alt), w1.position, atol=1e-6)
    with pytest.raises(ValueError, match="latitude 91"):
        mission.to_local(91.0, 8.5, 400.0)


def test_export_points_lie_on_the_path_with_unit_tangents(planned):
    _, report = planned
    p = csc3d.export_points(report, chord_tolerance=0.2)
    n = len(p["time"])
    assert p["position"].shape == (n, 3) and n > 20
    np.testing.assert_allclose(np.linalg.norm(p["tangent"], axis=1), 1.0, atol=1e-12)
    assert np.all(np.diff(p["distance"]) > 0) and np.all(np.diff(p["time"]) > 0)
    # every point is the report's own ground point at its arc length
    va = 15.0
    s_before = np.concatenate([[0.0], np.cumsum([s.length for s in report.segments])])
    for i in range(n):
        seg = report.segments[p["segment"][i]]
        local = p["time"][i] * va - s_before[p["segment"][i]]
        np.testing.assert_allclose(seg.sample(min(local, seg.length))[:3], p["position"][i], atol=1e-6)


def test_the_files_are_those_of_the_command_line(planned, tmp_path):
    mission, report = planned
    plan, wpl, table = tmp_path / "d.plan", tmp_path / "d.txt", tmp_path / "d.csv"
    csc3d.write_qgc_plan(str(plan), report, mission)
    csc3d.write_waypoint_list(str(wpl), report, mission)
    csc3d.write_setpoints(str(table), report, mission)
    d = json.loads(plan.read_text())
    assert d["fileType"] == "Plan" and d["mission"]["plannedHomePosition"] == [47.3769, 8.5417, 408.0]
    items = d["mission"]["items"]
    assert all(it["command"] == 16 and it["frame"] == 3 for it in items)
    lines = wpl.read_text().splitlines()
    assert lines[0] == "QGC WPL 110" and len(lines) == len(items) + 2
    assert all(len(line.split("\t")) == 12 for line in lines[1:])
    assert len(table.read_text().splitlines()) == len(items) + 1
    cli = os.environ.get("CSC3D_CLI")
    if cli:
        import subprocess

        other = tmp_path / "cli.plan"
        subprocess.run([cli, "plan", DISTRICT, "--qgc", str(other)], check=True, capture_output=True)
        assert json.loads(other.read_text()) == d


def test_an_export_without_bound_is_refused_before_the_file(planned, tmp_path):
    mission, report = planned
    path = tmp_path / "never.plan"
    with pytest.raises(ValueError, match="more than 100000"):
        csc3d.write_qgc_plan(str(path), report, mission, spacing=1e-3)
    assert not path.exists()


def test_climb_and_descent_limits_bound_the_paths():
    """A vehicle climbing at most 10 degrees and descending at most 30: the shortest-flyable path
    of a steep descent keeps both, by the flyability check's samples."""
    import math

    plain = csc3d.Vehicle()
    v = plain.with_pitch_limits(math.radians(10), math.radians(30))
    assert v.max_climb == pytest.approx(math.radians(10)) and plain.max_descent == pytest.approx(math.pi / 2)
    a = csc3d.Configuration([0, 0, 400], [1, 0, 0])
    b = csc3d.Configuration([900, 200, 150], [1, 0, 0])
    p = csc3d.solve_flyable(a, b, family="shortest-flyable", vehicle=v)
    assert p.ok
    pitch = np.arcsin(np.clip(p.samples(0.5)[:, 5], -1, 1))
    assert pitch.max() <= math.radians(10) + 1e-9 and pitch.min() >= -math.radians(30) - 1e-9
    assert pitch.min() < -math.radians(10)  # the descent limit is used
    with pytest.raises(ValueError):
        plain.with_pitch_limits(0.0, 0.5)
