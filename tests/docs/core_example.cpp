// README's "Using the core from C++", line for line (tests/docs/check_readme.py checks that every
// line of README's block is here, in order), then checks of what its comments say.
#include <csc3d/core/CSCSolver.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
    int failures = 0;

    void check(bool ok, const char *what)
    {
        if (!ok)
        {
            std::printf("README core example: %s does not hold\n", what);
            ++failures;
        }
    }
}  // namespace

int main()
{
    csc3d::Vehicle vehicle(15.0, 1.2002, 9.81);            // airspeed, load factor, gravity
    csc3d::CSCSolver solver(csc3d::RadiusModel::planeDependent(vehicle));
    csc3d::Configuration start({0, 0, 100}, {1, 0, 0});   // position, direction (normalised)
    csc3d::Configuration goal({600, 300, 250}, {0, 1, 0});

    csc3d::CSCSolution all = solver.solve(start, goal);    // the four variants
    if (all.ok())
    {
        const csc3d::CSCPath &p = all.shortest();          // a small value type
        double L = p.length();                             // a1 + S + a2
        csc3d::PathPoint mid = p.sample(0.5 * L);          // position and unit tangent
        std::vector<csc3d::PathPoint> pts = p.samples(100);
        auto pieces = p.pieceBoundaries();                 // {0, a1, a1 + S, L}

        check(std::abs(L - (p.arc1.length() + p.straight + p.arc2.length())) < 1e-9, "L = a1 + S + a2");
        check(std::abs(mid.tangent.norm() - 1.0) < 1e-12, "the unit tangent");
        check(pts.size() == 100 && (pts.back().position - goal.position).norm() < 1e-9, "100 samples ending at the goal");
        check(pieces.front() == 0.0 && std::abs(pieces.back() - L) < 1e-12, "the piece boundaries {0, .., L}");
        check(std::abs(pieces[1] - p.arc1.length()) < 1e-12, "the first boundary at a1");
    }
    check(all.ok(), "the example's pair has a path");
    if (failures == 0)
        std::printf("README core example: ok\n");
    return failures == 0 ? 0 : 1;
}
