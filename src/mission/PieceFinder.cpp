// The collision-free CSC piece between two configurations, and the shortest chain of such pieces
// through a subsequence of states (the shortcut applied to a planner's solution).
#include "PieceFinder.h"

#include "csc3d/core/DubinsAirplaneSolver.h"
#include "csc3d/mission/MissionPlanner.h"

#include <algorithm>
#include <limits>

namespace csc3d
{
    namespace mission_detail
    {
        FlyablePath PieceFinder::findInWind(const Configuration &a, const Configuration &b) const
        {
            WindOptions o;
            o.directions = directions;
            o.flyable.maxPitch = maxPitch;
            FlyablePath best;
            for (const WindPath &w : windCandidates(*vehicle, solver->radiusModel(), a, b, family, wind, o))
                // a solved candidate keeps the pitch bound already (windCandidates())
                if (w.ok() && (!best.ok() || w.air.length() < best.length()) && world->checkPath(w).valid)
                    best = w.air;
            return best;
        }

        FlyablePath PieceFinder::find(const Configuration &a, const Configuration &b) const
        {
            if (!wind.isZero(0.0))
                return findInWind(a, b);
            FlyablePath csc, airplane;
            if (family != PathFamily::DubinsAirplane)
            {
                csc = solver->solveShortest(
                    a, b, [this](const CSCPath &p) {
                        return withinPitch(p, vehicle->pitchLimits(maxPitch)) && world->checkPath(p).valid;
                    });
                if (family == PathFamily::CSC)
                    return csc;
            }
            airplane = solveDubinsAirplane(*vehicle, a, b, vehicle->pitchLimits(maxPitch));
            const bool airplaneClears = airplane.ok() && world->checkPath(airplane).valid;
            if (!airplaneClears)
                airplane = FlyablePath();
            if (family == PathFamily::DubinsAirplane)
                return airplane;
            return shorterFlyable(csc, airplane);
        }

        std::vector<FlyablePath> shortestChain(const std::vector<Configuration> &states, const PieceFinder &finder,
                                               bool shortcut)
        {
            const std::size_t n = states.size();
            if (n < 2)
                return {};
            const double inf = std::numeric_limits<double>::infinity();
            // Shortest path over the DAG of forward edges i -> j (i < j); without shortcutting
            // only consecutive states are joined.
            std::vector<double> dist(n, inf);
            std::vector<std::size_t> prev(n, 0);
            std::vector<FlyablePath> via(n);
            dist[0] = 0.0;
            for (std::size_t j = 1; j < n; ++j)
            {
                const std::size_t first = shortcut ? 0 : j - 1;
                for (std::size_t i = first; i < j; ++i)
                {
                    if (!(dist[i] < inf))
                        continue;
                    // A piece is at least as long as the straight line: skip hopeless edges.
                    const double chord = (states[j].position - states[i].position).norm();
                    if (dist[i] + chord >= dist[j])
                        continue;
                    FlyablePath p = finder.find(states[i], states[j]);
                    if (!p.ok())
                        continue;
                    const double d = dist[i] + p.length();
                    if (d < dist[j])
                    {
                        dist[j] = d;
                        prev[j] = i;
                        via[j] = std::move(p);
                    }
                }
            }
            if (!(dist[n - 1] < inf))
                return {};
            std::vector<FlyablePath> chain;
            for (std::size_t j = n - 1; j > 0; j = prev[j])
                chain.push_back(via[j]);
            std::reverse(chain.begin(), chain.end());
            return chain;
        }

        std::vector<FlyablePath> refineChain(std::vector<FlyablePath> chain, const PieceFinder &finder, double step,
                                             int rounds)
        {
            if (chain.empty() || !(step > 0.0))
                return chain;
            auto total = [](const std::vector<FlyablePath> &c) {
                double l = 0.0;
                for (const FlyablePath &p : c)
                    l += p.length();
                return l;
            };
            const double inf = std::numeric_limits<double>::infinity();
            for (int round = 0; round < rounds; ++round)
            {
                // Nodes: each piece's start (an anchor, index of the piece), points along it,
                // and the goal of the last piece (the final anchor).
                struct Node
                {
                    Configuration c;
                    long piece;  // >= 0: the start of that piece; -1: an inner point
                };
                std::vector<Node> nodes;
                for (std::size_t k = 0; k < chain.size(); ++k)
                {
                    const FlyablePath &p = chain[k];
                    nodes.push_back({p.start(), static_cast<long>(k)});
                    const double L = p.length();
                    const int inner = static_cast<int>(std::floor(L / step - 0.25));
                    for (int m = 1; m <= inner; ++m)
                    {
                        const PathPoint q = p.sample(L * m / (inner + 1));
                        nodes.push_back({Configuration(q.position, q.tangent), -1});
                    }
                }
                nodes.push_back({chain.back().goal(), static_cast<long>(chain.size())});
                const std::size_t n = nodes.size();
                std::vector<double> dist(n, inf);
                std::vector<std::size_t> prev(n, 0);
                std::vector<FlyablePath> via(n);
                dist[0] = 0.0;
                // index of each anchor among the nodes
                std::vector<std::size_t> anchorNode(chain.size() + 1, 0);
                for (std::size_t i = 0; i < n; ++i)
                    if (nodes[i].piece >= 0)
                        anchorNode[static_cast<std::size_t>(nodes[i].piece)] = i;
                for (std::size_t j = 1; j < n; ++j)
                {
                    // The original piece ending at anchor j.
                    if (nodes[j].piece > 0)
                    {
                        const std::size_t k = static_cast<std::size_t>(nodes[j].piece) - 1;
                        const std::size_t i = anchorNode[k];
                        if (dist[i] < inf && dist[i] + chain[k].length() < dist[j])
                        {
                            dist[j] = dist[i] + chain[k].length();
                            prev[j] = i;
                            via[j] = chain[k];
                        }
                    }
                    for (std::size_t i = 0; i < j; ++i)
                    {
                        if (!(dist[i] < inf))
                            continue;
                        const double chord = (nodes[j].c.position - nodes[i].c.position).norm();
                        if (dist[i] + chord >= dist[j] - 1e-9)
                            continue;
                        FlyablePath p = finder.find(nodes[i].c, nodes[j].c);
                        if (!p.ok())
                            continue;
                        if (dist[i] + p.length() < dist[j] - 1e-9)
                        {
                            dist[j] = dist[i] + p.length();
                            prev[j] = i;
                            via[j] = std::move(p);
                        }
                    }
                }
                if (!(dist[n - 1] < inf))
                    return chain;  // not reached: the original pieces always join the anchors
                std::vector<FlyablePath> better;
                for (std::size_t j = n - 1; j > 0; j = prev[j])
                    better.push_back(via[j]);
                std::reverse(better.begin(), better.end());
                const double before = total(chain), after = total(better);
                if (!(after < before))
                    return chain;
                chain = std::move(better);
                if (after > before * (1.0 - 1e-3))
                    break;
            }
            return chain;
        }
    }  // namespace mission_detail
}  // namespace csc3d
