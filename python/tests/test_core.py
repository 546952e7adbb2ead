"""The core through Python: the vehicle and radius models, solve and solve_shortest, samples."""

import math

import numpy as np
import pytest

import csc3d

START = csc3d.Configuration(position=(0, 0, 100), direction=(1, 0, 0))
GOAL = csc3d.Configuration(position=(600, 300, 250), direction=(0, 1, 0))
# A close pair (below 4 rv) and a far one, both with a climb, for the property tests.
PAIRS = [
    (START, GOAL),
    (csc3d.Configuration((0, 0, 0), (0, 1, 0.3)), csc3d.Configuration((120, -40, 60), (-1, 0.2, 0))),
    (csc3d.Configuration.from_heading_pitch((10, 20, 30), 0.7, 0.2),
     csc3d.Configuration.from_heading_pitch((900, -700, 400), -2.0, -0.1)),
]


def test_vehicle_radii_follow_the_formula():
    v = csc3d.Vehicle(airspeed=15, load_factor=1.2002, gravity=9.81)
    assert v.rh == pytest.approx(34.558, abs=1e-3)
    assert v.rv == pytest.approx(114.564, abs=1e-3)
    for psi in np.linspace(0.05, math.pi / 2, 7):
        expected = 15.0**2 / (9.81 * (-math.sin(psi) + math.sqrt(1.2002**2 + math.sin(psi) ** 2 - 1)))
        assert v.turn_radius(psi) == pytest.approx(expected, rel=1e-12)
    assert "load_factor=1.2002" in repr(v)


def test_bad_load_factor_raises_value_error_with_the_cpp_message():
    with pytest.raises(ValueError) as e:
        csc3d.Vehicle(load_factor=0.9)
    assert str(e.value) == (
        "load factor = 0.90000000000000002 is not a vehicle: it must be finite and > 1 "
        "(at or below 1 the vehicle cannot turn)")


def test_bad_inputs_raise_value_error():
    with pytest.raises(ValueError, match="direction is zero"):
        csc3d.Configuration((0, 0, 0), (0, 0, 0))
    with pytest.raises(ValueError):
        csc3d.RadiusModel.fixed(-1.0)
    with pytest.raises(ValueError):
        csc3d.RadiusModel.plane_dependent(csc3d.Vehicle(), scale=0.5)
    with pytest.raises(ValueError, match="unknown variant 'short'"):
        csc3d.Solver().solve_variant(START, GOAL, "short")


def test_sizes_and_ranges_beyond_the_bounds_raise_value_error():
    path = csc3d.Solver().solve(START, GOAL).shortest
    with pytest.raises(ValueError, match=r"samples: n = 1000001 .*PathBounds::maxSamples = 1000000"):
        path.samples(n=1000001)
    far = csc3d.Configuration(position=(1e300, 0, 100), direction=(0, 1, 0))
    beyond = csc3d.Configuration(position=(500001, 0, 100), direction=(0, 1, 0))
    for goal, bound in ((far, "PathBounds::maxCoordinate"), (beyond, "PathBounds::maxSeparation = 500000 m")):
        with pytest.raises(ValueError, match=bound):
            csc3d.Solver().solve(START, goal)
        with pytest.raises(ValueError, match=bound):
            csc3d.solve_flyable(START, goal, family="dubins-airplane")


def test_radius_models():
    v = csc3d.Vehicle()
    m = csc3d.RadiusModel.plane_dependent(v, scale=2.0)
    assert m.kind == "plane-dependent" and m.scale == 2.0
    assert m.radius(0, (0, 0, 1)) == pytest.approx(2 * v.rh)
    assert m.radius(1, (1, 0, 0)) == pytest.approx(2 * v.rv)
    assert csc3d.RadiusModel.fixed(50).radius(0, (0, 1, 1)) == 50
    g = csc3d.RadiusModel.given(40, 60)
    assert (g.radius(0, (0, 0, 1)), g.radius(1, (0, 0, 1))) == (40, 60)
    assert g.kind == "given" and repr(g) == "RadiusModel.given(40, 60)"


def test_reference_case_a_matches_the_readme():
    sol = csc3d.solve(START, GOAL)
    assert sol.ok and sol.shortest_index == 0 and len(sol) == 4
    lengths = [p.length for p in sol.variants]
    assert lengths == pytest.approx([700.1798, 992.2717, 1127.3366, 1374.7440], abs=1e-4)
    ss = sol["short-short"]
    assert (ss.r1, ss.r2) == pytest.approx((68.387, 49.885), abs=1e-3)
    assert [p.variant for p in sol] == list(csc3d.VARIANTS)
    assert sol[1].variant == "short-long" and sol[-1].variant == "long-long"
    with pytest.raises(IndexError):
        sol[4]


@pytest.mark.parametrize("start,goal", PAIRS)
def test_every_ok_variant_closes_on_the_goal_and_flies_its_planes_radius(start, goal):
    v = csc3d.Vehicle()
    model = csc3d.RadiusModel.plane_dependent(v)
    sol = csc3d.Solver(model).solve(start, goal)
    assert sol.ok
    for p in sol.variants:
        if not p.ok:
            assert p.status in ("did not converge", "straight segment reversed", "degenerate")
            continue
        assert p.status == "ok" and p.straight > 0
        end = p.sample(p.length)
        assert np.linalg.norm(end[:3] - goal.position) < 1e-6
        assert np.linalg.norm(end[3:] - goal.direction) < 1e-6
        # Each arc's radius is r(psi) of its own plane's normal.
        assert p.r1 == pytest.approx(v.turn_radius_for_normal(p.arc1.normal), rel=1e-12)
        assert p.r2 == pytest.approx(v.turn_radius_for_normal(p.arc2.normal), rel=1e-12)
        assert p.r1 == pytest.approx(model.radius(0, p.arc1.normal), rel=1e-12)
        # The tangent points, centres and angles agree with the arcs and the straight segment.
        tp, c = p.tangent_points, p.centres
        assert tp.shape == (2, 3) and c.shape == (2, 3)
        assert np.linalg.norm(tp[0] - c[0]) == pytest.approx(p.r1, rel=1e-9)
        assert np.linalg.norm(tp[1] - c[1]) == pytest.approx(p.r2, rel=1e-9)
        assert np.allclose(tp[1] - tp[0], p.straight * p.direction, atol=1e-6)
        a1, a2 = p.angles
        assert p.length == pytest.approx(p.r1 * a1 + p.straight + p.r2 * a2, rel=1e-12)
        assert math.cos(p.theta1) == pytest.approx(float(np.dot(start.direction, p.direction)), abs=1e-9)


@pytest.mark.parametrize("start,goal", PAIRS)
def test_samples_start_at_the_start_and_end_at_the_goal(start, goal):
    p = csc3d.solve_shortest(start, goal)
    s = p.samples(57)
    assert s.shape == (57, 6)
    assert np.allclose(s[0], np.r_[start.position, start.direction], atol=1e-9)
    assert np.allclose(s[-1], np.r_[goal.position, goal.direction], atol=1e-6)
    assert np.allclose(np.linalg.norm(s[:, 3:], axis=1), 1.0, atol=1e-12)
    steps = np.linalg.norm(np.diff(s[:, :3], axis=0), axis=1)
    assert np.all(steps <= p.length / 56 + 1e-9), "consecutive samples are at most one spacing apart"


@pytest.mark.parametrize("start,goal", PAIRS)
def test_solve_shortest_is_the_shortest_ok_variant(start, goal):
    for model in (csc3d.RadiusModel.plane_dependent(), csc3d.RadiusModel.fixed(csc3d.Vehicle().rv)):
        solver = csc3d.Solver(model)
        best = min(p.length for p in solver.solve(start, goal).variants if p.ok)
        shortest = solver.solve_shortest(start, goal)
        assert shortest.ok and shortest.length == pytest.approx(best, rel=1e-9)
        assert solver.length_lower_bound(start, goal) <= best + 1e-9


def test_solve_shortest_with_a_filter_and_a_bound():
    solver = csc3d.Solver()
    sol = solver.solve(START, GOAL)
    asked = []

    def not_short_short(path):
        asked.append(path.variant)
        return path.variant != "short-short"

    p = solver.solve_shortest(START, GOAL, accept=not_short_short)
    assert p.ok and p.variant != "short-short" and "short-short" in asked
    assert p.length == pytest.approx(min(q.length for q in sol.variants if q.variant != "short-short"), rel=1e-9)
    assert solver.solve_shortest(START, GOAL, accept=lambda path: False).status == "refused"
    assert solver.solve_shortest(START, GOAL, bound=100.0).status == "beyond bound"
    assert not solver.solve_shortest(START, GOAL, bound=100.0)
