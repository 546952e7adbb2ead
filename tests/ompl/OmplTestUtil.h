// Helpers shared by the OMPL plugin tests.
#ifndef CSC3D_TESTS_OMPL_TEST_UTIL_H
#define CSC3D_TESTS_OMPL_TEST_UTIL_H

#include "ReferenceSolver.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/core/Vehicle.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/CSCStateSpace.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <vector>

namespace csc3d_ompl_test
{
    namespace ob = ::ompl::base;
    using csc3d::ompl::CSCStateSpace;

    /** \e n random states of \e space, drawn by its own sampler (repeatable under the test
        seed), freed with the holder. */
    struct SampledStates
    {
        SampledStates(const std::shared_ptr<CSCStateSpace> &space, unsigned int n) : space_(space)
        {
            auto sampler = space->allocDefaultStateSampler();
            for (unsigned int i = 0; i < n; ++i)
            {
                states.push_back(space->allocState());
                sampler->sampleUniform(states.back());
            }
        }
        ~SampledStates()
        {
            for (auto *s : states)
                space_->freeState(s);
        }
        SampledStates(const SampledStates &) = delete;
        SampledStates &operator=(const SampledStates &) = delete;
        std::shared_ptr<CSCStateSpace> space_;
        std::vector<ob::State *> states;
    };

    /** Sets OMPL's log level to warnings for the whole test binary, so that its informational
        messages do not drown the test output. */
    class QuietOmpl : public ::testing::Environment
    {
    public:
        void SetUp() override { ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN); }
    };
    /** The QuietOmpl environment, registered once per test binary. */
    inline const ::testing::Environment *const kQuietOmpl = ::testing::AddGlobalTestEnvironment(new QuietOmpl);

    /** The 2 km box every test plans in. */
    inline std::shared_ptr<CSCStateSpace> makeSpace(const csc3d::RadiusModel &model)
    {
        auto space = std::make_shared<CSCStateSpace>(model);
        space->setBounds(Eigen::Vector3d(0.0, 0.0, 0.0), Eigen::Vector3d(2000.0, 2000.0, 2000.0));
        return space;
    }

    inline std::shared_ptr<CSCStateSpace> variableSpace()
    {
        return makeSpace(csc3d::RadiusModel::planeDependent(csc3d::Vehicle()));
    }

    /** The variable-radius space of the 2 km box with path family \e family, set up. */
    inline std::shared_ptr<CSCStateSpace> familySpace(csc3d::PathFamily family)
    {
        auto space = variableSpace();
        space->setPathFamily(family);
        space->setup();
        return space;
    }

    inline std::shared_ptr<CSCStateSpace> fixedSpace()
    {
        return makeSpace(csc3d::RadiusModel::fixed(csc3d::Vehicle().rv()));
    }

    inline void setState(ob::State *s, double x, double y, double z, double headingDeg, double pitchDeg)
    {
        auto *st = s->as<CSCStateSpace::StateType>();
        st->setXYZ(x, y, z);
        st->setHeading(csc3d::degToRad(headingDeg));
        st->setPitch(csc3d::degToRad(pitchDeg));
    }

    /** Largest |tangent z| over n + 1 evenly spaced points of the path (a dense, independent
        check of the flight-path angle). */
    inline double sampledMaxAbsSinPitch(const csc3d::CSCPath &p, int n = 4000)
    {
        double m = 0.0;
        const double L = p.length();
        for (int i = 0; i <= n; ++i)
            m = std::max(m, std::fabs(p.sample(L * i / n).tangent.z()));
        return m;
    }

    /** The reference choice of path, computed from the core alone: the shortest ok variant (or
        single arc, see referenceSingleArc) whose densely sampled flight-path angle stays within
        the bound. ambiguous is set when some candidate is within 1e-6 of the bound (the dense
        and exact checks may then disagree). For a single arc, only length is set. */
    struct ReferencePath
    {
        bool found{false};
        bool ambiguous{false};
        bool singleArc{false};
        double length{0.0};
        csc3d::CSCPath path;
    };

    /** Length of the single circular arc at the model's radius from a to b, or -1 (computed from
        the centre of the circle, not the chord as the space does). *maxAbsSinPitch gets the
        densely sampled largest |tangent z| on it. */
    inline double referenceSingleArc(const csc3d::RadiusModel &model, const csc3d::Configuration &a,
                                     const csc3d::Configuration &b, double *maxAbsSinPitch)
    {
        const Eigen::Vector3d n = a.direction.cross(b.position - a.position);
        if (!(n.norm() > 1e-9 * std::max(1.0, (b.position - a.position).norm())))
            return -1.0;
        const Eigen::Vector3d un = n.normalized();
        for (int arc : {1, 0})
        {
            const double r = model.radius(arc, un);
            const Eigen::Vector3d centre = a.position + r * un.cross(a.direction);
            const Eigen::Vector3d ra = a.position - centre, rb = b.position - centre;
            if (std::fabs(rb.norm() - r) > 1e-6 * r || std::fabs(rb.dot(un)) > 1e-6 * r)
                continue;
            const Eigen::Vector3d tb = un.cross(rb).normalized();
            if ((tb - b.direction).norm() > 1e-7)
                continue;
            double angle = std::atan2(un.dot(ra.cross(rb)), ra.dot(rb));
            if (angle < 0.0)
                angle += 2.0 * csc3d::pi;
            double m = 0.0;
            for (int k = 0; k <= 4000; ++k)
            {
                const double phi = angle * k / 4000.0;
                m = std::max(m, std::fabs((std::cos(phi) * a.direction + std::sin(phi) * un.cross(a.direction)).z()));
            }
            *maxAbsSinPitch = m;
            return r * angle;
        }
        return -1.0;
    }

    inline ReferencePath referencePath(const CSCStateSpace &space, const csc3d::Configuration &a,
                                       const csc3d::Configuration &b)
    {
        ReferencePath r;
        const csc3d::CSCSolver solver(space.radiusModel(), space.solver().options());
        const csc3d::CSCSolution sol = solver.solve(a, b);
        const double limit = std::sin(space.getMaxPitch());
        double best = std::numeric_limits<double>::infinity();
        // every variant's shortest root, and (where the pitch bound may refuse it) every root the
        // independent many-start search finds: a longer root may be within the bound
        std::vector<csc3d::CSCPath> candidates(sol.variants.begin(), sol.variants.end());
        if (space.getPitchLimitedPaths())
            for (csc3d::CSCVariant v : csc3d::allVariants)
                for (const auto &root : csc3d_test::referenceRootsWithDirections(space.radiusModel(), a, b, v, 48))
                    candidates.push_back(solver.pathForDirection(a, b, v, root.x));
        for (const auto &p : candidates)
        {
            if (!p.ok())
                continue;
            bool feasible = true;
            if (space.getPitchLimitedPaths())
            {
                const double m = sampledMaxAbsSinPitch(p);
                if (std::fabs(m - limit) < 1e-6)
                    r.ambiguous = true;
                feasible = m <= limit + 1e-9;
            }
            if (feasible && p.length() < best)
            {
                best = p.length();
                r.path = p;
                r.found = true;
                r.length = best;
            }
        }
        double m = 0.0;
        const double arc = referenceSingleArc(space.radiusModel(), a, b, &m);
        if (arc >= 0.0)
        {
            if (space.getPitchLimitedPaths() && std::fabs(m - limit) < 1e-6)
                r.ambiguous = true;
            if ((!space.getPitchLimitedPaths() || m <= limit + 1e-9) && arc < best)
            {
                r.found = true;
                r.singleArc = true;
                r.length = arc;
            }
        }
        return r;
    }

    /** Key of an ordered pair of states (their ten values). */
    using PairKey = std::array<double, 10>;

    inline PairKey pairKey(const ob::State *a, const ob::State *b)
    {
        const auto *sa = a->as<CSCStateSpace::StateType>();
        const auto *sb = b->as<CSCStateSpace::StateType>();
        return {sa->getX(), sa->getY(), sa->getZ(), sa->getHeading(), sa->getPitch(),
                sb->getX(), sb->getY(), sb->getZ(), sb->getHeading(), sb->getPitch()};
    }

    /** A CSCMotionValidator that records every ordered pair (from, to) it accepted, including the
        prefix s1 -> lastValid it certifies when a motion is only partly valid. */
    class RecordingMotionValidator : public csc3d::ompl::CSCMotionValidator
    {
    public:
        using csc3d::ompl::CSCMotionValidator::CSCMotionValidator;

        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const bool ok = csc3d::ompl::CSCMotionValidator::checkMotion(s1, s2);
            if (ok)
                record(s1, s2);
            return ok;
        }

        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            const bool ok = csc3d::ompl::CSCMotionValidator::checkMotion(s1, s2, lastValid);
            if (ok)
                record(s1, s2);
            else if (lastValid.first != nullptr && lastValid.second > 0.0)
                record(s1, lastValid.first);
            return ok;
        }

        /** True when the ordered pair (a, b) was accepted at some point. */
        bool accepted(const ob::State *a, const ob::State *b) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return accepted_.count(pairKey(a, b)) > 0;
        }

        std::size_t acceptedCount() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return accepted_.size();
        }

    private:
        void record(const ob::State *a, const ob::State *b) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            accepted_.insert(pairKey(a, b));
        }

        mutable std::mutex mutex_;
        mutable std::set<PairKey> accepted_;
    };
}  // namespace csc3d_ompl_test

#endif
