// Fuzz target: the mission file parser, csc3d::Mission::parse() on the bytes as YAML text.
//
// Checked, with abort() on a violation (an escaping exception other than MissionError is
// reported by libFuzzer as a crash too):
//  - the only exception is csc3d::MissionError, whose what() is one line starting with the
//    source name, and whose message is not empty;
//  - an accepted mission has at least two waypoints with finite positions and unit directions,
//    each clear of the world (Mission.h: a waypoint inside an obstacle, below the floor or
//    outside the bounds is rejected), finite obstacles, and a valid vehicle;
//  - the CSC solver, run on the first few legs with the mission's vehicle, gives no NaN.
#include "FuzzCommon.h"
#include "PathProperties.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/mission/Mission.h"

#include <string>

namespace
{
    const char *const kSource = "fuzz.yaml";

    bool unit(const Eigen::Vector3d &v) { return v.allFinite() && std::abs(v.norm() - 1.0) < 1e-12; }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string yaml(reinterpret_cast<const char *>(data), size);
    csc3d::Mission m;
    try
    {
        m = csc3d::Mission::parse(yaml, kSource);
    }
    catch (const csc3d::MissionError &e)
    {
        const std::string what = e.what();
        FUZZ_CHECK(what.compare(0, std::string(kSource).size(), kSource) == 0,
                   "MissionError does not start with the source name: %s", what.c_str());
        // known bug "multiline-mission-error" (tests/fuzz/regressions/mission/): user text and
        // yaml-cpp messages are quoted as they are, line breaks included
        FUZZ_CHECK((what.find('\n') == std::string::npos && what.find('\r') == std::string::npos) ||
                       csc3d_fuzz::tolerated("multiline-mission-error"),
                   "MissionError is not one line: %s", what.c_str());
        FUZZ_CHECK(!e.message().empty(), "MissionError with an empty message: %s", what.c_str());
        FUZZ_CHECK(e.line() >= 0 && e.column() >= 0, "MissionError at line %d column %d", e.line(), e.column());
        return 0;
    }

    FUZZ_CHECK(m.file == kSource, "the mission's file is '%s'", m.file.c_str());
    FUZZ_CHECK(m.waypoints.size() >= 2, "accepted a mission with %zu waypoints", m.waypoints.size());
    FUZZ_CHECK(std::isfinite(m.vehicle.rh()) && std::isfinite(m.vehicle.rv()) && m.vehicle.rh() > 0,
               "accepted a vehicle with rh %g, rv %g", m.vehicle.rh(), m.vehicle.rv());
    FUZZ_CHECK(std::isfinite(m.safetyMargin) && m.safetyMargin >= 0.0, "accepted a safety margin %g", m.safetyMargin);
    // known bug "obstacle-radius-overflow" (tests/fuzz/regressions/mission/): a building whose
    // side / sqrt(2) + safety_margin overflows is accepted with an infinite radius
    for (const csc3d::Obstacle &o : m.world.obstacles())
        FUZZ_CHECK(o.centre.allFinite() && (std::isfinite(o.radius) || csc3d_fuzz::tolerated("obstacle-radius-overflow")) &&
                       o.radius > 0 && std::isfinite(o.height) && o.height > 0,
                   "accepted obstacle '%s' with radius %g, height %g", o.name.c_str(), o.radius, o.height);
    for (const csc3d::Waypoint &w : m.waypoints)
    {
        FUZZ_CHECK(!w.name.empty(), "accepted a waypoint without a name");
        FUZZ_CHECK(w.configuration.position.allFinite(), "waypoint '%s' has a non-finite position", w.name.c_str());
        FUZZ_CHECK(unit(w.configuration.direction), "waypoint '%s' has a direction of norm %.17g", w.name.c_str(),
                   w.configuration.direction.norm());
        FUZZ_CHECK(m.world.isStateValid(w.configuration.position), "waypoint '%s' was accepted inside '%s'",
                   w.name.c_str(), m.world.hitName(m.world.collidingWith(w.configuration.position)).c_str());
        FUZZ_CHECK(m.findWaypoint(w.name) != nullptr, "findWaypoint('%s') fails", w.name.c_str());
    }
    FUZZ_CHECK(m.configurations().size() == m.waypoints.size(), "configurations() has the wrong size");

    const csc3d::RadiusModel model = csc3d::RadiusModel::planeDependent(m.vehicle);
    const csc3d::CSCSolver solver(model);
    for (std::size_t i = 0; i + 1 < m.waypoints.size() && i < 3; ++i)
    {
        const csc3d::CSCSolution s = solver.solve(m.waypoints[i].configuration, m.waypoints[i + 1].configuration);
        for (const csc3d::CSCPath &p : s.variants)
            FUZZ_CHECK(csc3d_test::noNaN(p), "leg %zu, %s: a field is NaN", i + 1, csc3d::variantName(p.variant));
    }
    return 0;
}
