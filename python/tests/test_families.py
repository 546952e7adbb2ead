"""The path families through Python: solve_flyable, the Dubins-airplane path, the flyability check."""

import math

import numpy as np
import pytest

import csc3d

START = csc3d.Configuration(position=(0, 0, 100), direction=(1, 0, 0))
GOAL = csc3d.Configuration(position=(600, 300, 250), direction=(0, 1, 0))


def test_each_family_closes_on_the_goal_and_the_shortest_is_the_shorter():
    paths = {f: csc3d.solve_flyable(START, GOAL, family=f) for f in csc3d.FAMILIES}
    assert paths["csc"].family == "csc" and paths["dubins-airplane"].family == "dubins-airplane"
    for f, p in paths.items():
        assert p.ok, f
        end = p.sample(p.length)
        np.testing.assert_allclose(end[:3], (600, 300, 250), atol=1e-6)
        np.testing.assert_allclose(end[3:], (0, 1, 0), atol=1e-6)
    assert paths["shortest-flyable"].length == min(paths["csc"].length, paths["dubins-airplane"].length)
    # the csc family is the CSC solver's shortest path here (it keeps the 60 degree bound)
    assert paths["csc"].length == pytest.approx(csc3d.solve_shortest(START, GOAL).length, rel=1e-12)


def test_the_dubins_airplane_path_and_its_pieces():
    p = csc3d.solve_flyable(START, GOAL, family="dubins-airplane").path
    assert isinstance(p, csc3d.DubinsAirplanePath) and p.ok and p.status == "solved"
    assert p.word in ("LSL", "RSR", "LSR", "RSL", "LRL", "RLR") or len(p.word) == 4
    assert sum(q.length for q in p.pieces) == pytest.approx(p.length)
    assert {q.kind for q in p.pieces} <= {"transition", "helix", "straight"}
    # level start, climbing path: a pull-up first, or a level turn and the pull-up on the straight
    kinds = [q.kind for q in p.pieces]
    if p.climb_on_straight:
        assert kinds[0] == "helix" and p.pieces[0].start_pitch == 0.0 and "transition" in kinds
    else:
        assert kinds[0] == "transition"
    assert abs(p.gamma) < math.pi / 3
    pts = p.samples(spacing=2.0)
    assert pts.shape[1] == 6 and len(pts) == math.ceil(p.length / 2.0) + 1
    steps = np.linalg.norm(np.diff(pts[:, :3], axis=0), axis=1)
    assert steps.max() <= 2.0 + 1e-9


def test_every_family_is_flyable_and_a_too_tight_path_is_not():
    for f in csc3d.FAMILIES:
        r = csc3d.check_flyability(csc3d.solve_flyable(START, GOAL, family=f))
        assert r.flyable and r.violation == "none", f
        assert r.max_abs_pitch <= math.pi / 3 + 1e-9
    tight = csc3d.solve_shortest(START, GOAL, csc3d.RadiusModel.fixed(csc3d.Vehicle().rh))
    r = csc3d.check_flyability(tight)
    assert not r.flyable and r.violation == "curvature" and r.measured < r.allowed


def test_the_world_checks_a_path_of_either_family():
    world = csc3d.World()
    world.add_cylinder("post", (300, 0), 30, 400)
    for f in csc3d.FAMILIES:
        p = csc3d.solve_flyable(START, GOAL, family=f)
        check = world.check_path(p)
        pts = p.samples(spacing=0.5)
        assert check.valid == bool(world.are_states_valid(pts).all()), f


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError, match="unknown path family 'owen'"):
        csc3d.solve_flyable(START, GOAL, family="owen")
    with pytest.raises(ValueError, match="spacing"):
        csc3d.solve_flyable(START, GOAL).samples(spacing=0.0)
    for family in csc3d.FAMILIES:
        with pytest.raises(ValueError, match=r"samples: spacing = .*PathBounds::maxSamples = 1000000"):
            csc3d.solve_flyable(START, GOAL, family=family).samples(spacing=1e-12)


def test_the_fast_mode_reaches_the_csc_solve():
    # close pairs, where the fast mode's root is sometimes not the shortest
    rng = np.random.default_rng(1717)
    longer = 0
    for _ in range(200):
        h1, h2 = rng.uniform(-math.pi, math.pi, 2)
        a = csc3d.Configuration(position=(0, 0, 300), direction=(math.cos(h1), math.sin(h1), 0))
        goal = (rng.uniform(-300, 300), rng.uniform(-300, 300), 300 + rng.uniform(-150, 150))
        b = csc3d.Configuration(position=goal, direction=(math.cos(h2), math.sin(h2), 0))
        f = csc3d.solve_flyable(a, b, exact_shortest=False)
        e = csc3d.solve_flyable(a, b)
        if f.ok:
            assert e.ok and e.length <= f.length * (1 + 1e-12)
            np.testing.assert_allclose(f.sample(f.length)[:3], goal, atol=1e-6)
            longer += f.length > e.length * (1 + 1e-9)
        s = csc3d.solve_flyable(a, b, family="shortest-flyable", exact_shortest=False)
        assert s.ok and s.length >= csc3d.solve_flyable(a, b, family="shortest-flyable").length * (1 - 1e-12)
    assert longer > 0
