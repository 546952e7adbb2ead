// The OMPL part of the soak: CSCStateSpace on each pair, NearestNeighborsCSC against a brute
// force, BoundedRRTstar against its exhaustive search.
#include "SoakOmpl.h"

#include "BoundedPlannerRun.h"
#include "PathProperties.h"
#include "SoakChecks.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/Units.h"
#include "csc3d/ompl/CSCMotionValidator.h"
#include "csc3d/ompl/NearestNeighborsCSC.h"

#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace csc3d_soak
{
    namespace ob = ::ompl::base;
    using csc3d::CSCPath;
    using csc3d::CSCSolution;
    using csc3d::CSCSolver;
    using csc3d::Configuration;
    using csc3d::PathFamily;
    using csc3d::RadiusModel;
    using csc3d::Vehicle;
    using csc3d::ompl::CSCConnection;
    using csc3d::ompl::CSCStateSpace;
    using Eigen::Vector3d;

    namespace
    {
        /** What an ok path must be, for a connection path (which may also be a single arc, with no
            straight segment): no NaN, closes on the goal, starts at the start, radii of its planes. */
        std::string verifyConnectionPath(const CSCPath &p, const RadiusModel &model, const Configuration &a,
                                         const Configuration &b)
        {
            std::ostringstream why;
            if (!csc3d_test::noNaN(p))
                return "a field is NaN";
            if (!p.ok())
                return "the path is not ok";
            const double L = p.length();
            const double scale = std::max({1.0, (b.position - a.position).norm(), a.position.cwiseAbs().maxCoeff(),
                                           b.position.cwiseAbs().maxCoeff()});
            if (!std::isfinite(L) || L < 0.0)
                why << "length " << L << "; ";
            const csc3d::PathPoint s = p.sample(0.0), e = p.sample(L);
            if ((s.position - a.position).norm() > 1e-6 * scale || (s.tangent - a.direction).norm() > 1e-6)
                why << "does not start at the start state; ";
            if ((e.position - b.position).norm() > 1e-6 * scale)
                why << "ends " << (e.position - b.position).norm() << " m from the goal state; ";
            if ((e.tangent - b.direction).norm() > 1e-6)
                why << "ends with direction error " << (e.tangent - b.direction).norm() << "; ";
            const csc3d::CircularArc *arcs[2] = {&p.arc1, &p.arc2};
            for (int i = 0; i < 2; ++i)
            {
                if (arcs[i]->angle == 0.0)
                    continue;  // an absent arc (a single-arc connection)
                const double expected = csc3d_test::expectedRadius(model, i, arcs[i]->normal());
                if (std::abs(arcs[i]->radius - expected) > 1e-7 * expected)
                    why << "arc " << i + 1 << " (turning " << arcs[i]->angle << " rad): radius " << arcs[i]->radius
                        << " but its plane needs " << expected << "; ";
            }
            return why.str();
        }

        /** The length scale of the tolerances of the pair (\e ca, \e cb). */
        double pairScale(const Configuration &ca, const Configuration &cb)
        {
            return std::max({1.0, (cb.position - ca.position).norm(), ca.position.cwiseAbs().maxCoeff()});
        }

        /** One pair in one space: its states, their configurations, and how a failure names it. */
        struct SpacePair
        {
            const CSCStateSpace &space;
            const ob::State *sa, *sb;
            const Configuration &ca, &cb;
            const std::string &where;
        };

        /** The connection \e c of \e pair at distance \e d, against the shortest variant of the
            solver that the space may take. */
        void checkConnection(const SpacePair &pair, const CSCConnection &c, double d, Report &report)
        {
            const CSCStateSpace &space = pair.space;
            const Configuration &ca = pair.ca, &cb = pair.cb;
            const std::string &where = pair.where;
            // the solver's own variants, for what the space must find (the exact mode's space)
            const bool fast = !space.solver().options().exactShortest;
            const CSCSolver &solver = space.solver();
            const CSCSolution sol = solver.solve(ca, cb);
            const double limit = std::sin(space.getMaxPitch()) + 1e-9;
            double bestFeasible = std::numeric_limits<double>::infinity();
            for (const CSCPath &p : sol.variants)
                if (p.ok() && (!space.getPitchLimitedPaths() || CSCStateSpace::maxAbsSinPitch(p) <= limit - 2e-9))
                    bestFeasible = std::min(bestFeasible, p.length());
            const double scale = pairScale(ca, cb);

            switch (c.kind)
            {
                case CSCConnection::Kind::Identical:
                    ++report.omplIdentical;
                    if (d != 0.0)
                        report.fail("ompl: identical states at a distance",
                                    where + "\n  distance " + std::to_string(d));
                    break;
                case CSCConnection::Kind::Path:
                {
                    ++report.omplPath;
                    // the space of the soak joins pairs by CSC paths (PathFamily::CSC)
                    if (c.path.family != PathFamily::CSC)
                    {
                        report.fail("ompl: a connection of the CSC space is not a CSC path", where);
                        break;
                    }
                    const CSCPath &path = c.path.csc;
                    const std::string why = verifyConnectionPath(path, space.radiusModel(), ca, cb);
                    if (!why.empty())
                    {
                        const bool noise = onlyArcPlaneNoise(path, why);
                        report.fail(std::string("ompl: connection path fails its checks") +
                                        (noise ? arcPlaneNoiseShape(path) : ""),
                                    where + "\n  " + why, noise ? "arc-plane-noise" : "");
                    }
                    if (d != path.length())
                        report.fail("ompl: distance is not the path's length", where);
                    if (space.getPitchLimitedPaths() && CSCStateSpace::maxAbsSinPitch(path) > limit)
                        report.fail("ompl: path steeper than the pitch bound", where);
                    // (in the fast mode a distance is any accepted root's: the exact mode, whose
                    // search gives up runs that cannot beat its cutoff, may even miss it)
                    if (!fast && d > bestFeasible + 1e-9 * scale)
                        report.fail("ompl: distance longer than the solver's shortest feasible variant",
                                    where + "\n  distance " + std::to_string(d) + ", solver " +
                                        std::to_string(bestFeasible));
                    break;
                }
                case CSCConnection::Kind::NoPath:
                    ++report.omplNoPath;
                    if (d != space.noPathDistance())
                        report.fail("ompl: no path but distance is not noPathDistance()", where);
                    if (!fast && std::isfinite(bestFeasible))
                        report.fail("ompl: no path although the solver has a feasible variant",
                                    where + "\n  solver length " + std::to_string(bestFeasible));
                    break;
            }
        }

        /** interpolate() between the states of \e pair into \e out: the ends exactly, the points of
            the connection \e c in between, and the same into \e alias holding the start state. */
        void checkInterpolation(const SpacePair &pair, const CSCConnection &c, ob::State *out, ob::State *alias,
                                Report &report)
        {
            const CSCStateSpace &space = pair.space;
            const ob::State *sa = pair.sa, *sb = pair.sb;
            const std::string &where = pair.where;
            const double scale = pairScale(pair.ca, pair.cb);
            // interpolation: the ends exactly, the points of the path in between
            for (double t : {0.0, 0.3, 0.7, 1.0})
            {
                ++report.omplInterpolations;
                space.interpolate(sa, sb, t, out);
                const Configuration q = out->as<CSCStateSpace::StateType>()->configuration();
                if (!q.position.allFinite() || !q.direction.allFinite())
                {
                    report.fail("ompl: interpolate gives a non-finite state", where + "\n  t " + std::to_string(t));
                    continue;
                }
                if (t == 0.0 && !space.equalStates(out, sa))
                    report.fail("ompl: interpolate(t = 0) is not the start state", where);
                if (t == 1.0 && !space.equalStates(out, sb))
                    report.fail("ompl: interpolate(t = 1) is not the goal state", where);
                if (t > 0.0 && t < 1.0)
                {
                    // no path: the goal state itself (CSCStateSpace.h); identical: the start
                    Configuration expect = c.kind == CSCConnection::Kind::NoPath ? pair.cb : pair.ca;
                    if (c.kind == CSCConnection::Kind::Path)
                    {
                        const csc3d::PathPoint pp = c.path.sample(t * c.path.length());
                        expect.position = pp.position;
                        expect.direction = pp.tangent;
                    }
                    if ((q.position - expect.position).norm() > 1e-6 * scale ||
                        (q.direction - expect.direction).norm() > 1e-6)
                        report.fail("ompl: interpolated state is not on the path",
                                    where + "\n  t " + std::to_string(t) + ": " + vec(q.position) + " expected " +
                                        vec(expect.position));
                    // the output may be the start state itself
                    space.copyState(alias, sa);
                    space.interpolate(alias, sb, t, alias);
                    if (!space.equalStates(alias, out))
                        report.fail("ompl: interpolate into the start state differs", where);
                }
            }
        }
    }  // namespace

    OmplSoak::OmplSoak(bool fast)
    {
        ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
        const Vehicle paper;
        // the paper's space (pitch-limited paths, |pitch| <= 60 degrees) and the conventional
        // fixed-radius one without the pitch limit
        spaces_[0] = std::make_shared<CSCStateSpace>(RadiusModel::planeDependent(paper));
        spaces_[1] = std::make_shared<CSCStateSpace>(RadiusModel::fixed(paper.rv()));
        spaces_[1]->setMaxPitch(csc3d::halfPi);
        spaces_[1]->setPitchLimitedPaths(false);
        csc3d::SolverOptions options;
        options.exactShortest = !fast;
        for (auto &s : spaces_)
        {
            s->setSolverOptions(options);
            s->setBounds(Vector3d::Constant(-2e7), Vector3d::Constant(2e7));
            s->setup();
        }
    }

    OmplSoak::~OmplSoak()
    {
        for (ob::State *st : pool_)
            spaces_[0]->freeState(st);
    }

    void OmplSoak::run(std::uint64_t index, PairKind kind, const Configuration &a, const Configuration &b,
                       Report &report)
    {
        CSCStateSpace &space = *spaces_[index % 2];
        const std::string spaceName = index % 2 ? "fixed rv, no pitch limit" : "plane-dependent, pitch <= 60 deg";
        ob::ScopedState<CSCStateSpace> sa(spaces_[index % 2]), sb(spaces_[index % 2]), out(spaces_[index % 2]),
            alias(spaces_[index % 2]);
        sa->setConfiguration(a);
        sb->setConfiguration(b);
        const Configuration ca = sa->configuration(), cb = sb->configuration();
        const std::string where = describePair(index, kind, ca, cb, "OMPL space: " + spaceName);
        ++report.omplPairs;

        // the bounded distance first (before the pair is in the space's cache), with a bound
        // from the lower bound the nearest neighbours prune with
        const double lower = space.distanceLowerBound(sa.get(), sb.get());
        const double bound = (index % 3 == 0 ? 1.0 : (index % 3 == 1 ? 1.2 : 2.0)) * lower + 1.0;
        const double within = space.distanceWithin(sa.get(), sb.get(), bound);
        ++report.omplBounded;

        const CSCConnection c = space.connect(sa.get(), sb.get());
        const double d = space.distance(sa.get(), sb.get());
        if (lower > d)
            report.fail("ompl: distanceLowerBound above the distance", where);
        if (d < bound ? within != d : within < bound)
            report.fail("ompl: distanceWithin disagrees with distance",
                        where + "\n  distance " + std::to_string(d) + ", bound " + std::to_string(bound) +
                            ", distanceWithin " + std::to_string(within));
        if (!std::isfinite(d) || d < 0.0)
        {
            report.fail("ompl: distance not finite and >= 0", where + "\n  distance " + std::to_string(d));
            return;
        }
        const SpacePair pair{space, sa.get(), sb.get(), ca, cb, where};
        checkConnection(pair, c, d, report);
        checkInterpolation(pair, c, out.get(), alias.get(), report);
    }

    void OmplSoak::remember(std::uint64_t index, const Configuration &a, const Configuration &b, Report &report)
    {
        for (const Configuration *c : {&a, &b})
        {
            ob::State *st = pool_.size() < kPool ? spaces_[0]->allocState() : pool_[next_ % kPool];
            st->as<CSCStateSpace::StateType>()->setConfiguration(*c);
            if (pool_.size() < kPool)
                pool_.push_back(st);
            ++next_;
        }
        if (index % 1000 == 999 && pool_.size() == kPool)
            checkNearestNeighbors(index, report);
        if (index % kPlannerEvery == 1999)  // also in the suite's short soak (soak.short)
            checkPlanner(index, report);
    }

    void OmplSoak::checkPlanner(std::uint64_t index, Report &report)
    {
        ++report.plannerRuns;
        std::mt19937_64 rng(index);
        std::uniform_real_distribution<double> xy(0.0, 2000.0), z(50.0, 950.0), heading(-csc3d::pi, csc3d::pi);
        const Configuration start = Configuration::fromHeadingPitch({xy(rng), xy(rng), z(rng)}, heading(rng), 0.0);
        const Configuration goal = Configuration::fromHeadingPitch({xy(rng), xy(rng), z(rng)}, heading(rng), 0.0);
        const std::string where = "pair " + std::to_string(index) + ": BoundedRRTstar from " + vec(start.position) +
                                  " to " + vec(goal.position);
        const auto seed = static_cast<std::uint32_t>(index % 4000000000u + 1);
        const auto boxSpace = [] {
            auto space = std::make_shared<CSCStateSpace>(RadiusModel::planeDependent(Vehicle()));
            space->setBounds(Vector3d::Zero(), Vector3d(2000.0, 2000.0, 1000.0));
            return space;
        };
        const auto everywhere = [](const ob::State *) { return true; };
        std::vector<csc3d_test::TreeEdge> trees[2];
        for (const bool useBounds : {true, false})
        {
            csc3d_test::BoundedPlannerRun run(boxSpace(), everywhere, start, goal, seed, useBounds);
            run.runTo(80);
            trees[useBounds ? 0 : 1] = run.edges();
        }
        const std::vector<csc3d_test::TreeEdge> &bounded = trees[0];
        if (!csc3d_test::sameTree(bounded, trees[1]))
            report.fail("ompl: BoundedRRTstar's tree differs from its exhaustive search's", where);

        const auto space = boxSpace();
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setMotionValidator(std::make_shared<csc3d::ompl::CSCMotionValidator>(si));
        si->setup();
        ob::ScopedState<CSCStateSpace> a(space), b(space);
        for (const csc3d_test::TreeEdge &e : bounded)
        {
            space->copyFromReals(a.get(), e.from);
            space->copyFromReals(b.get(), e.to);
            const double d = space->distance(a.get(), b.get());
            if (!si->checkMotion(a.get(), b.get()) || !(std::abs(d - e.length) <= 1e-9 * std::max(1.0, d)))
            {
                report.fail("ompl: a BoundedRRTstar tree edge is not a valid motion of its recorded length",
                            where + "\n  recorded " + std::to_string(e.length) + ", distance " + std::to_string(d));
                break;
            }
        }
    }

    void OmplSoak::checkNearestNeighbors(std::uint64_t index, Report &report)
    {
        const CSCStateSpace *sp = spaces_[0].get();
        const auto dist = [sp](ob::State *const &e, ob::State *const &q) { return sp->distance(e, q); };
        // the first 250 are the elements, the other 6 the queries (a query may equal an element)
        std::vector<ob::State *> elements(pool_.begin(), pool_.begin() + 250);
        csc3d::ompl::NearestNeighborsCSC<ob::State *> nn;
        nn.setDistanceFunction(dist);
        nn.add(elements);
        const std::string where = "pair " + std::to_string(index) + ": nearest neighbours over the last " +
                                  std::to_string(kPool) + " states";
        for (std::size_t qi = 250; qi < kPool; ++qi)
        {
            ob::State *q = pool_[qi];
            std::vector<double> brute;
            for (ob::State *e : elements)
                brute.push_back(dist(e, q));
            std::sort(brute.begin(), brute.end());
            ++report.nnQueries;
            if (dist(nn.nearest(q), q) != brute[0])
                report.fail("ompl: NearestNeighborsCSC::nearest is not the nearest", where);
            std::vector<ob::State *> found;
            nn.nearestK(q, 5, found);
            bool same = found.size() == 5;
            for (std::size_t k = 0; same && k < found.size(); ++k)
                same = dist(found[k], q) == brute[k];
            if (!same)
                report.fail("ompl: NearestNeighborsCSC::nearestK differs from a brute force", where);
            const double radius = brute[3];
            nn.nearestR(q, radius, found);
            const auto within = static_cast<std::size_t>(
                std::count_if(brute.begin(), brute.end(), [radius](double d) { return d <= radius; }));
            bool inRadius = found.size() == within;
            for (ob::State *f : found)
                inRadius = inRadius && dist(f, q) <= radius;
            if (!inRadius)
                report.fail("ompl: NearestNeighborsCSC::nearestR differs from a brute force", where);
        }
    }
}  // namespace csc3d_soak
