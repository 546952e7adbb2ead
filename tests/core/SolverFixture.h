// The fixture of the solver tests: the paper's vehicle, its plane-dependent radius model and a
// solver of it, and a solve whose every variant is checked for NaN and, when ok, as a path.
#ifndef CSC3D_TESTS_CORE_SOLVER_FIXTURE_H
#define CSC3D_TESTS_CORE_SOLVER_FIXTURE_H

#include "PathProperties.h"
#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Configuration.h"
#include "csc3d/core/RadiusModel.h"
#include "csc3d/core/Vehicle.h"

#include <gtest/gtest.h>

namespace csc3d_test
{
    struct Fixture : ::testing::Test
    {
        csc3d::Vehicle vehicle;
        csc3d::RadiusModel model = csc3d::RadiusModel::planeDependent(vehicle);
        csc3d::CSCSolver solver{model};

        csc3d::CSCSolution solveChecked(const csc3d::Configuration &a, const csc3d::Configuration &b)
        {
            const csc3d::CSCSolution sol = solver.solve(a, b);
            for (const csc3d::CSCPath &p : sol.variants)
            {
                EXPECT_TRUE(csc3d_test::noNaN(p)) << csc3d::variantName(p.variant);
                if (p.ok())
                {
                    EXPECT_EQ(csc3d_test::checkPath(p, model), "") << csc3d::variantName(p.variant);
                }
            }
            return sol;
        }
    };
}  // namespace csc3d_test

#endif
