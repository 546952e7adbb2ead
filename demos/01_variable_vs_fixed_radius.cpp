// 01: one pair of configurations, the four CSC variants, and what the plane-dependent radius
// saves over the conventional fixed radius rv (docs/method.md sections 3 and 8).
//
//   demo_01_variable_vs_fixed_radius [X,Y,Z,VX,VY,VZ X,Y,Z,VX,VY,VZ]
//
// Without arguments it solves the two worked cases of docs/method.md appendix A.
#include "csc3d/core/CSCSolver.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace
{
    bool parse(const char *text, csc3d::Configuration &out)
    {
        std::vector<double> v;
        std::stringstream ss(text);
        std::string item;
        while (std::getline(ss, item, ','))
        {
            char *end = nullptr;
            v.push_back(std::strtod(item.c_str(), &end));
            if (end == item.c_str() || *end != '\0')
                return false;
        }
        if (v.size() != 6)
            return false;
        try
        {
            out = csc3d::Configuration({v[0], v[1], v[2]}, {v[3], v[4], v[5]});
        }
        catch (const std::exception &)
        {
            return false;
        }
        return true;
    }

    void compare(const char *title, const csc3d::Configuration &a, const csc3d::Configuration &b)
    {
        const csc3d::Vehicle vehicle;  // the paper's Table 1 vehicle
        const csc3d::CSCSolver variable(csc3d::RadiusModel::planeDependent(vehicle));
        const csc3d::CSCSolver fixed(csc3d::RadiusModel::fixed(vehicle.rv()));
        const csc3d::CSCSolution v = variable.solve(a, b), f = fixed.solve(a, b);
        std::printf("%s\n  rh = %.3f m, rv = %.3f m\n", title, vehicle.rh(), vehicle.rv());
        std::printf("  %-12s %12s %8s %8s %14s %8s\n", "variant", "variable [m]", "r1", "r2", "fixed rv [m]", "saving");
        for (int i = 0; i < 4; ++i)
        {
            const csc3d::CSCPath &p = v.variants[i], &q = f.variants[i];
            if (p.ok() && q.ok())
                std::printf("  %-12s %12.4f %8.3f %8.3f %14.4f %7.2f%%\n", csc3d::variantName(p.variant), p.length(),
                            p.r1(), p.r2(), q.length(), 100.0 * (q.length() - p.length()) / q.length());
            else
                std::printf("  %-12s %12s %8s %8s %14s\n", csc3d::variantName(p.variant),
                            p.ok() ? "ok" : csc3d::statusName(p.status), "", "", q.ok() ? "ok" : csc3d::statusName(q.status));
        }
        if (v.ok() && f.ok())
            std::printf("  shortest: %.4f m (%s) against %.4f m (%s): %.2f%% shorter\n\n", v.shortest().length(),
                        csc3d::variantName(v.shortest().variant), f.shortest().length(),
                        csc3d::variantName(f.shortest().variant),
                        100.0 * (f.shortest().length() - v.shortest().length()) / f.shortest().length());
    }
}  // namespace

int main(int argc, char **argv)
{
    if (argc == 3)
    {
        csc3d::Configuration a, b;
        if (!parse(argv[1], a) || !parse(argv[2], b))
        {
            std::fprintf(stderr, "usage: %s [X,Y,Z,VX,VY,VZ X,Y,Z,VX,VY,VZ]\n", argv[0]);
            return 2;
        }
        compare("Your pair", a, b);
        return 0;
    }
    compare("Case A: (0,0,100) heading 0 -> (600,300,250) heading 90",
            csc3d::Configuration({0, 0, 100}, {1, 0, 0}), csc3d::Configuration({600, 300, 250}, {0, 1, 0}));
    compare("Case B: (100,-200,50) heading 45 pitch 10 -> (-400,500,300) heading 200 pitch -15",
            csc3d::Configuration({100, -200, 50}, {0.696364, 0.696364, 0.173648}),
            csc3d::Configuration({-400, 500, 300}, {-0.907673, -0.330366, -0.258819}));
    return 0;
}
