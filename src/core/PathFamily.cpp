#include "csc3d/core/PathFamily.h"

#include "csc3d/core/ArcGeometry.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/DubinsAirplaneSolver.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace csc3d
{
    const char *pathFamilyName(PathFamily family)
    {
        switch (family)
        {
            case PathFamily::CSC:
                return "csc";
            case PathFamily::DubinsAirplane:
                return "dubins-airplane";
            case PathFamily::ShortestFlyable:
                return "shortest-flyable";
        }
        return "unknown";
    }

    PathFamily pathFamilyFromName(const std::string &name)
    {
        std::string names;
        for (const PathFamily f : allPathFamilies)
        {
            if (name == pathFamilyName(f))
                return f;
            names += (names.empty() ? "" : ", ") + std::string(pathFamilyName(f));
        }
        throw std::invalid_argument("unknown path family '" + name + "' (one of " + names + ")");
    }

    bool FlyablePath::ok() const { return family == PathFamily::DubinsAirplane ? dubinsAirplane.ok() : csc.ok(); }

    double FlyablePath::length() const
    {
        if (!ok())
            return std::numeric_limits<double>::infinity();
        return family == PathFamily::DubinsAirplane ? dubinsAirplane.length() : csc.length();
    }

    PathPoint FlyablePath::sample(double s) const
    {
        return family == PathFamily::DubinsAirplane ? dubinsAirplane.sample(s) : csc.sample(s);
    }

    std::vector<PathPoint> FlyablePath::samplesAt(const std::vector<double> &s) const
    {
        if (family != PathFamily::DubinsAirplane)
            return csc.samplesAt(s);
        return samplesAtArcLengths([this](double si) { return dubinsAirplane.sample(si); }, s);
    }

    const Configuration &FlyablePath::start() const
    {
        return family == PathFamily::DubinsAirplane ? dubinsAirplane.start : csc.start;
    }

    const Configuration &FlyablePath::goal() const
    {
        return family == PathFamily::DubinsAirplane ? dubinsAirplane.goal : csc.goal;
    }

    double firstBoxExit(const FlyablePath &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        return path.family == PathFamily::DubinsAirplane ? firstBoxExit(path.dubinsAirplane, lo, hi)
                                                         : firstBoxExit(path.csc, lo, hi);
    }

    double maxAbsPitch(const FlyablePath &path)
    {
        return path.family == PathFamily::DubinsAirplane ? maxAbsPitch(path.dubinsAirplane) : maxAbsPitch(path.csc);
    }

    std::vector<double> pieceRadii(const FlyablePath &path)
    {
        if (!path.ok())
            return {};
        if (path.family != PathFamily::DubinsAirplane)
            return {path.csc.r1(), path.csc.r2()};
        std::vector<double> radii;
        for (const DubinsAirplanePiece &q : path.dubinsAirplane.pieces)
            if (q.kind != DubinsPieceKind::Straight)
                radii.push_back(q.radius);
        return radii;
    }

    bool withinPitch(const FlyablePath &path, double maxPitch)
    {
        if (path.family != PathFamily::DubinsAirplane)
            return withinPitch(path.csc, maxPitch);
        return !(maxPitch < halfPi) || maxAbsPitch(path.dubinsAirplane) <= maxPitch + 1e-12;
    }

    bool withinPitch(const FlyablePath &path, const PitchLimits &limits)
    {
        if (limits.symmetric())
            return withinPitch(path, limits.climb);
        if (path.family != PathFamily::DubinsAirplane)
            return withinPitch(path.csc, limits);
        const auto [lo, hi] = pitchRange(path.dubinsAirplane);
        return !(hi > limits.climb + 1e-12) && !(-lo > limits.descent + 1e-12);
    }

    const FlyablePath &shorterFlyable(const FlyablePath &csc, const FlyablePath &airplane)
    {
        return airplane.ok() && (!csc.ok() || airplane.length() < csc.length()) ? airplane : csc;
    }

    FlyablePath solveFlyable(const Vehicle &vehicle, const RadiusModel &model, const Configuration &start,
                             const Configuration &goal, PathFamily family, const FlyableOptions &options)
    {
        // the options' bound and the vehicle's own climb and descent limits
        const PitchLimits limits = vehicle.pitchLimits(options.maxPitch);
        auto cscWithin = [&](double bound) {
            FlyablePath csc;
            csc.csc = CSCSolver(model, options.solver).solveShortest(
                start, goal, [&limits](const CSCPath &p) { return withinPitch(p, limits); }, bound);
            return csc;
        };
        if (family == PathFamily::CSC)
            return cscWithin(std::numeric_limits<double>::infinity());
        FlyablePath airplane = solveDubinsAirplane(vehicle, start, goal, limits);
        if (family == PathFamily::DubinsAirplane)
            return airplane;
        // The CSC path is solved only as far as it can beat the Dubins-airplane path (or tie it,
        // which it wins): variants whose lower bound is beyond that length are not solved.
        const double bound = airplane.ok() && std::isfinite(airplane.length())
                                 ? std::nextafter(airplane.length(), std::numeric_limits<double>::infinity())
                                 : std::numeric_limits<double>::infinity();
        const FlyablePath csc = cscWithin(bound);
        return shorterFlyable(csc, airplane);
    }
}  // namespace csc3d
