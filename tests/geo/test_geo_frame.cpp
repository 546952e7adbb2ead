// GeoFrame against GeographicLib's own converter, CartConvert, run as a separate program: local
// positions up to 20 km from origins all over the globe convert to the latitude, longitude and
// height CartConvert gives, to 1 mm, and back to themselves; bad points are refused by name.
#include "CartConvert.h"
#include "csc3d/geo/GeoFrame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace
{
    using csc3d::GeoFrame;
    using csc3d::GeoPoint;

    /** Metres between two geographic points, near each other (the local frame of the first). */
    double metresApart(const GeoPoint &a, const GeoPoint &b)
    {
        return GeoFrame(a).toLocal(b).norm();
    }
}  // namespace

TEST(GeoFrame, AgreesWithCartConvertAndRoundTrips)
{
    if (!csc3d_test::haveCartConvert(CSC3D_CARTCONVERT))
        GTEST_SKIP() << "CartConvert (Debian's geographiclib-tools) is not installed: scripts/install-deps.sh installs it";
    std::mt19937_64 rng(1984);
    std::uniform_real_distribution<double> lat(-85.0, 85.0), lon(-180.0, 180.0), alt(-100.0, 3000.0),
        xy(-20000.0, 20000.0), z(-200.0, 2000.0);
    for (int k = 0; k < 8; ++k)
    {
        const GeoPoint origin{lat(rng), lon(rng), alt(rng)};
        const GeoFrame frame(origin);
        std::vector<Eigen::Vector3d> local;
        for (int i = 0; i < 50; ++i)
            local.emplace_back(xy(rng), xy(rng), z(rng));
        const auto reference =
            csc3d_test::cartConvertToGeographic(CSC3D_CARTCONVERT, origin.latitude, origin.longitude, origin.altitude, local);
        for (std::size_t i = 0; i < local.size(); ++i)
        {
            SCOPED_TRACE("origin " + std::to_string(k) + ", point " + std::to_string(i));
            const GeoPoint mine = frame.toGeographic(local[i]);
            const GeoPoint theirs{reference[i][0], reference[i][1], reference[i][2]};
            EXPECT_LT(metresApart(theirs, mine), 1e-3);
            EXPECT_LT((frame.toLocal(mine) - local[i]).norm(), 1e-6);
        }
    }
}

TEST(GeoFrame, TheOriginIsZeroAndUpIsUp)
{
    const GeoFrame frame({47.3769, 8.5417, 408.0});
    EXPECT_LT(frame.toLocal(frame.origin()).norm(), 1e-9);
    const Eigen::Vector3d up = frame.toLocal({47.3769, 8.5417, 508.0});
    EXPECT_NEAR(up.z(), 100.0, 1e-6);
    EXPECT_NEAR(up.head<2>().norm(), 0.0, 1e-6);
    // a degree of latitude north is about 111 km north
    const Eigen::Vector3d north = frame.toLocal({47.3769 + 0.01, 8.5417, 408.0});
    EXPECT_NEAR(north.y(), 1112.0, 2.0);
    EXPECT_NEAR(north.x(), 0.0, 1e-6);
}

TEST(GeoFrame, PointsThatAreNotPlacesAreRefused)
{
    EXPECT_THROW(GeoFrame({91.0, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(GeoFrame({0.0, 181.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(GeoFrame({0.0, 0.0, std::nan("")}), std::invalid_argument);
    EXPECT_THROW(GeoFrame({0.0, 0.0, 2e5}), std::invalid_argument);
    const GeoFrame frame({10.0, 20.0, 0.0});
    EXPECT_THROW(frame.toLocal({-90.5, 0.0, 0.0}), std::invalid_argument);
    EXPECT_THROW(frame.toGeographic(Eigen::Vector3d(0.0, std::nan(""), 0.0)), std::invalid_argument);
    try
    {
        csc3d::checkGeoPoint({95.0, 0.0, 0.0}, "waypoint 'W1'");
        FAIL() << "no error";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_NE(std::string(e.what()).find("waypoint 'W1': latitude 95 is beyond +-90 degrees"), std::string::npos)
            << e.what();
    }
}
