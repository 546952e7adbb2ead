#include "csc3d/ompl/CSCMotionValidator.h"

#include "csc3d/ompl/CSCPathValidityChecker.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>

namespace ob = ompl::base;

namespace csc3d
{
    namespace ompl
    {
        namespace
        {
            const CSCStateSpace *cscSpaceOf(const ob::SpaceInformation *si)
            {
                const auto *space = dynamic_cast<const CSCStateSpace *>(si->getStateSpace().get());
                if (space == nullptr)
                    throw ::ompl::Exception("CSCMotionValidator: the state space must be a csc3d::ompl::CSCStateSpace");
                return space;
            }

            // A state allocated from the space information and freed on scope exit.
            class ScratchState
            {
            public:
                explicit ScratchState(const ob::SpaceInformation *si) : si_(si), state_(si->allocState()) {}
                ~ScratchState() { si_->freeState(state_); }
                ScratchState(const ScratchState &) = delete;
                ScratchState &operator=(const ScratchState &) = delete;
                ob::State *get() const { return state_; }

            private:
                const ob::SpaceInformation *si_;
                ob::State *state_;
            };
        }  // namespace

        CSCMotionValidator::CSCMotionValidator(ob::SpaceInformation *si, MotionDirections directions)
          : ob::MotionValidator(si), space_(cscSpaceOf(si)), directions_(directions)
        {
        }

        CSCMotionValidator::CSCMotionValidator(const ob::SpaceInformationPtr &si, MotionDirections directions)
          : ob::MotionValidator(si), space_(cscSpaceOf(si.get())), directions_(directions)
        {
        }

        namespace
        {
            // Number of sample intervals along a path of length L.
            unsigned int sampleIntervals(const CSCStateSpace *space, double L)
            {
                const double seg = space->getLongestValidSegmentLength();
                double n = (seg > 0.0) ? std::ceil(L / seg) : 1.0;
                n = std::min(std::max(n, 1.0), 1e6);
                return space->getValidSegmentCountFactor() * static_cast<unsigned int>(n);
            }

            // The checker's exact check of the path of \e c: of the ground path in wind, else of
            // the path of its family; empty where the checker has none (or a check in wind
            // refuses the work it would take, which then counts as invalid from the start).
            std::optional<PathCheckResult> exactCheck(const CSCPathValidityChecker &checker, const CSCConnection &c)
            {
                if (c.inWind())
                {
                    try
                    {
                        return checker.checkPath(c.windPath());
                    }
                    catch (const std::invalid_argument &)
                    {
                        PathCheckResult r;
                        r.valid = false;
                        r.firstInvalidLength = 0.0;
                        r.piece = 0;
                        return r;
                    }
                }
                if (c.path.family == PathFamily::DubinsAirplane)
                    return checker.checkPath(c.path.dubinsAirplane);
                return checker.checkPath(c.path.csc);
            }
        }  // namespace

        bool CSCMotionValidator::checkDirected(const ob::State *s1, const ob::State *s2, bool wantFirstBad,
                                               double *firstBad, CSCConnection *connection) const
        {
            const CSCConnection c = space_->connect(s1, s2);
            if (connection != nullptr)
                *connection = c;
            const ob::StateValidityCheckerPtr &svc = si_->getStateValidityChecker();
            auto valid = [&svc](const ob::State *s) { return !svc || svc->isValid(s); };

            if (c.kind == CSCConnection::Kind::NoPath)
            {
                if (firstBad)
                    *firstBad = 0.0;
                return false;
            }
            if (c.kind == CSCConnection::Kind::Identical)
            {
                if (valid(s2))
                    return true;
                if (firstBad)
                    *firstBad = 0.0;
                return false;
            }

            const FlyablePath &path = c.path;
            const double L = path.length();
            double bad = space_->firstBoundsExit(c);
            if (!wantFirstBad && std::isfinite(bad))
                return false;

            // the checker's exact check of the whole path, where it has one for its family
            std::optional<PathCheckResult> exact;
            if (const auto *checker = dynamic_cast<const CSCPathValidityChecker *>(svc.get()))
                exact = exactCheck(*checker, c);
            if (exact)
            {
                if (!exact->valid)
                {
                    double at = exact->firstInvalidLength;
                    if (!(at >= 0.0))
                        at = 0.0;  // also NaN
                    bad = std::min(bad, std::min(at, L));
                }
            }
            else
            {
                const unsigned int n = sampleIntervals(space_, L);
                const double h = L / static_cast<double>(n);
                ScratchState test(si_);
                if (!wantFirstBad)
                {
                    if (!valid(s2))
                        return false;
                    // Interior samples 1 .. n-1, midpoints first (as OMPL's DiscreteMotionValidator).
                    std::deque<std::pair<unsigned int, unsigned int>> q;
                    if (n >= 2)
                        q.emplace_back(1u, n - 1);
                    while (!q.empty())
                    {
                        const auto [lo, hi] = q.front();
                        q.pop_front();
                        const unsigned int mid = lo + (hi - lo) / 2;
                        space_->setStateFromConnection(test.get(), c, h * mid);
                        if (!valid(test.get()))
                            return false;
                        if (lo < mid)
                            q.emplace_back(lo, mid - 1);
                        if (mid < hi)
                            q.emplace_back(mid + 1, hi);
                    }
                }
                else
                {
                    for (unsigned int j = 1; j <= n; ++j)
                    {
                        const double s = (j == n) ? L : h * j;
                        if (s >= bad)
                            break;
                        const ob::State *st = s2;
                        if (j < n)
                        {
                            space_->setStateFromConnection(test.get(), c, s);
                            st = test.get();
                        }
                        if (!valid(st))
                        {
                            bad = s;
                            break;
                        }
                    }
                }
            }

            if (std::isfinite(bad))
            {
                if (firstBad)
                    *firstBad = bad;
                return false;
            }
            return true;
        }

        void CSCMotionValidator::findLastValid(const ob::State *s1, const CSCConnection &connection, double firstBad,
                                               std::pair<ob::State *, double> &lastValid) const
        {
            const double L = connection.path.length();
            const unsigned int n = sampleIntervals(space_, L);
            const double h = L / static_cast<double>(n);
            // The last sample point strictly before the first invalid point.
            double k = std::ceil(firstBad / h) - 1.0;
            while (k > 0.0 && k * h >= firstBad)
                k -= 1.0;

            ScratchState candidate(si_);
            for (int attempt = 0; attempt < 2 && k > 0.0; ++attempt, k -= 1.0)
            {
                const double s = k * h;
                space_->setStateFromConnection(candidate.get(), connection, s);
                // Planners take s1 -> candidate as valid: make sure its own path is this prefix.
                const CSCConnection c = space_->connect(s1, candidate.get());
                if (c.kind != CSCConnection::Kind::Path)
                    continue;
                const double Lc = c.path.length();
                const double tol = 1e-6 * std::max(1.0, s);
                if (std::fabs(Lc - s) > tol)
                    continue;
                const double mid = (c.sample(0.5 * Lc).position - connection.sample(0.5 * s).position).norm();
                if (mid > tol)
                    continue;
                // Checking both directions: the partial motion must be valid backwards too.
                if (directions_ == MotionDirections::Both &&
                    !checkDirected(candidate.get(), s1, false, nullptr, nullptr))
                    continue;
                if (lastValid.first != nullptr)
                    si_->copyState(lastValid.first, candidate.get());
                lastValid.second = s / L;
                return;
            }
            if (lastValid.first != nullptr)
                si_->copyState(lastValid.first, s1);
            lastValid.second = 0.0;
        }

        void CSCMotionValidator::count(bool valid) const
        {
            std::lock_guard<std::mutex> lock(countMutex_);
            if (valid)
                valid_++;
            else
                invalid_++;
        }

        bool CSCMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
        {
            bool ok = checkDirected(s1, s2, false, nullptr, nullptr);
            if (ok && directions_ == MotionDirections::Both)
            {
                const ob::StateValidityCheckerPtr &svc = si_->getStateValidityChecker();
                ok = (!svc || svc->isValid(s1)) && checkDirected(s2, s1, false, nullptr, nullptr);
            }
            count(ok);
            return ok;
        }

        bool CSCMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                             std::pair<ob::State *, double> &lastValid) const
        {
            double bad = 0.0;
            CSCConnection c;
            bool ok = checkDirected(s1, s2, true, &bad, &c);
            if (!ok)
            {
                if (c.kind == CSCConnection::Kind::Path)
                    findLastValid(s1, c, bad, lastValid);
                else
                {
                    if (lastValid.first != nullptr)
                        si_->copyState(lastValid.first, s1);
                    lastValid.second = 0.0;
                }
            }
            else if (directions_ == MotionDirections::Both)
            {
                const ob::StateValidityCheckerPtr &svc = si_->getStateValidityChecker();
                ok = (!svc || svc->isValid(s1)) && checkDirected(s2, s1, false, nullptr, nullptr);
                if (!ok)
                {
                    if (lastValid.first != nullptr)
                        si_->copyState(lastValid.first, s1);
                    lastValid.second = 0.0;
                }
            }
            count(ok);
            return ok;
        }

        double CSCMotionValidator::firstInvalidLength(const ob::State *s1, const ob::State *s2) const
        {
            double bad = 0.0;
            if (checkDirected(s1, s2, true, &bad, nullptr))
                return std::numeric_limits<double>::infinity();
            return bad;
        }
    }  // namespace ompl
}  // namespace csc3d
