"""Missions through Python: the fallbacks and report of `csc3d plan`, and the dense path."""

import json
import os
import subprocess

import numpy as np
import pytest

import csc3d

ROOT = os.path.join(os.path.dirname(__file__), "..", "..")
TOUR = os.path.join(ROOT, "demos", "missions", "tour.yaml")


@pytest.fixture(scope="module")
def tour():
    mission = csc3d.Mission.load(TOUR)
    return mission, csc3d.plan_mission(mission)


def test_the_tour_plans_every_segment_with_every_fallback(tour):
    mission, report = tour
    assert report.ok and report.failures == 0 and len(report.segments) == 5
    methods = [s.method for s in report.segments]
    assert methods[1] == "variant" and "wider-turn" in methods
    if csc3d.has_planner_fallback():
        assert methods[3] == "planner" and report.segments[3].planner == "RRTConnect"
    assert report.count("variant") + report.count("wider-turn") + report.count("planner") == 5
    assert report.total_length == pytest.approx(sum(s.length for s in report.segments))
    assert report.segments[4].closer_than_4rv and "closer than 4 rv" in report.segments[4].flags
    assert report.segments[0].from_ == "W1" and report.segments[0].to == "W2"
    assert any("hits hall" in f for f in report.segments[0].flags)
    assert "5 of 5 segments planned" in report.table()


def test_every_piece_clears_the_world_and_joins_the_next(tour):
    mission, report = tour
    world = mission.world
    for seg in report.segments:
        assert seg.pieces[0].start.position.tolist() == seg.start.position.tolist()
        for a, b in zip(seg.pieces, seg.pieces[1:]):
            assert np.allclose(a.sample(a.length), b.sample(0), atol=1e-6)
        for piece in seg.pieces:
            assert piece.ok and world.check_path(piece).valid
        assert seg.sample(seg.length)[:3] == pytest.approx(seg.goal.position, abs=1e-6)


def test_the_dense_path_stays_clear_and_runs_through_the_waypoints(tour):
    mission, report = tour
    dense = report.samples(spacing=5.0)
    assert dense.shape[1] == 6 and len(dense) > report.total_length / 5.0
    assert mission.world.are_states_valid(dense).all()
    assert np.all(np.linalg.norm(np.diff(dense[:, :3], axis=0), axis=1) <= 5.0 + 1e-9)
    first, last = mission.waypoints[0].configuration, mission.waypoints[-1].configuration
    assert np.allclose(dense[0], np.r_[first.position, first.direction], atol=1e-9)
    assert np.allclose(dense[-1], np.r_[last.position, last.direction], atol=1e-6)
    full = report.samples(spacing=5.0, full=True)
    assert full.shape == (len(dense), 9) and np.allclose(full[:, 1:7], dense)
    assert full[-1, 0] == pytest.approx(report.total_length) and set(full[:, 7]) == {1, 2, 3, 4, 5}
    with pytest.raises(ValueError, match="spacing must be finite and positive"):
        report.samples(spacing=0.0)
    # a spacing that would give more points than the library's bound: a ValueError naming the
    # spacing and the bound, not a MemoryError
    for spacing in (1e-12, 1e-300, report.total_length / 1.01e6):
        with pytest.raises(ValueError, match=r"missionSamples: spacing = .*PathBounds::maxSamples = 1000000"):
            report.samples(spacing=spacing)


def test_the_report_is_the_one_of_csc3d_plan_json(tour):
    _, report = tour
    d = report.to_dict()
    assert d["ok"] and d["radius_model"] == "plane-dependent"
    assert [s["method"] for s in d["segments"]] == [s.method for s in report.segments]
    assert d["segments"][0]["flags"] == report.segments[0].flags
    cli = os.environ.get("CSC3D_CLI")
    if cli:
        out = json.loads(subprocess.run([cli, "plan", TOUR, "--json"], check=True, capture_output=True,
                                        text=True).stdout)
        assert [s["method"] for s in out["segments"]] == [s["method"] for s in d["segments"]]
        assert [s["variant"] for s in out["segments"]] == [s["variant"] for s in d["segments"]]
        for a, b in zip(out["segments"], d["segments"]):
            if a["method"] != "planner":  # the planner's path depends on its time, not only its seed
                assert a["length"] == pytest.approx(b["length"], rel=1e-9)


def test_fixed_radius_and_comparison(tour):
    mission, variable = tour
    fixed = csc3d.plan_mission(TOUR, fixed_radius=True)
    assert fixed.radius_model == "fixed" and fixed.ok
    rv = mission.vehicle.rv
    for seg in fixed.segments:
        assert seg.min_radius == pytest.approx(rv) and seg.max_radius == pytest.approx(rv)
    assert variable.total_length < fixed.total_length
    table = csc3d.comparison_table(variable, fixed)
    assert "total" in table and "%" in table
    assert csc3d.saving_percent(90, 100) == pytest.approx(10)


def test_a_mission_built_in_python():
    world = csc3d.World(bounds=((-400, -400, 0), (1400, 1400, 600)), min_altitude=10)
    world.add_building("block", centre=(500, 0), side=60, height=500)
    waypoints = [
        csc3d.Waypoint("A", csc3d.Configuration((0, 0, 100), (1, 0, 0))),
        csc3d.Waypoint("B", csc3d.Configuration((1000, 0, 100), (1, 0, 0))),
        csc3d.Waypoint("C", csc3d.Configuration((1000, 900, 150), (-1, 0, 0))),
    ]
    # Without the planner the block in the way of A -> B cannot be passed: the segment fails, says
    # why, and B -> C is planned all the same.
    planner = csc3d.MissionPlanner(csc3d.Vehicle(), world, try_planner=False)
    report = planner.plan(waypoints)
    first, second = report.segments
    assert not first.ok and first.method == "failed" and first.pieces == [] and first.variant is None
    assert first.failure.startswith("A -> B: ") and "block" in first.failure
    assert any("block" in a for a in first.attempts)
    assert second.ok and second.failure is None and not report.ok and report.failures == 1
    assert world.are_states_valid(report.samples(2.0)).all()
    if csc3d.has_planner_fallback():
        report = csc3d.MissionPlanner(csc3d.Vehicle(), world, planner_time_limit=5.0).plan(waypoints)
        assert report.ok and report.segments[0].method == "planner"
        assert world.are_states_valid(report.samples(2.0)).all()
    with pytest.raises(ValueError):
        csc3d.MissionPlanner(csc3d.Vehicle(), world, max_scale=0.5)
    with pytest.raises(ValueError, match="unknown radii"):
        csc3d.MissionPlanner(csc3d.Vehicle(), world, radii="given")
    with pytest.raises(ValueError):
        planner.plan(waypoints[:1])


@pytest.mark.parametrize("family", ["dubins-airplane", "shortest-flyable"])
def test_a_mission_of_another_family(family):
    mission = csc3d.Mission.load(TOUR)
    report = csc3d.plan_mission(mission, family=family, time_limit=1.0)
    assert report.family == family and report.max_pitch < np.pi / 2
    world = mission.world
    assert report.unflyable == 0
    for seg in report.segments:
        assert seg.family == family
        if not seg.ok:
            continue
        assert seg.flyability.flyable and seg.flyability.max_abs_pitch <= report.max_pitch + 1e-9
        assert seg.pieces[0].start.position.tolist() == seg.start.position.tolist()
        assert seg.pieces[-1].goal.position.tolist() == seg.goal.position.tolist()
        for a, b in zip(seg.flyable_pieces, seg.flyable_pieces[1:]):
            assert np.allclose(a.sample(a.length), b.sample(0), atol=1e-6)
        for piece, held in zip(seg.flyable_pieces, seg.pieces):
            if family == "dubins-airplane":
                assert piece.family == "dubins-airplane" and isinstance(held, csc3d.DubinsAirplanePath)
            assert world.check_path(piece).valid and world.check_path(held).valid
        assert seg.min_radius > 0 and seg.max_radius >= seg.min_radius
    d = report.to_dict()
    assert d["family"] == family and d["unflyable"] == 0
    for s, seg in zip(d["segments"], report.segments):
        assert s["family"] == family
        assert [p["family"] for p in s["pieces"]] == [p.family for p in seg.flyable_pieces]
        if seg.ok:
            assert s["flyability"]["flyable"]
    assert "flyability check" in report.table()
    with pytest.raises(ValueError, match="unknown path family"):
        csc3d.plan_mission(mission, family="dubins")
    with pytest.raises(ValueError, match="plane-dependent"):
        csc3d.MissionPlanner(mission.vehicle, world, family=family, radii="fixed")
