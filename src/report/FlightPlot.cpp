// The picture of a flown mission over its plan, with its load factor (FlightOutput.h).
#include "csc3d/report/FlightOutput.h"

#include "Gnuplot.h"
#include "csc3d/core/Units.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>

namespace csc3d
{
    using report_detail::datablock;
    using report_detail::quoted;
    using report_detail::writeTerminal;

    namespace
    {
        /** A flown path is drawn with at most about this many of its samples. */
        constexpr std::size_t kMaxPlotSamples = 4000;

        /** Every how many samples of \e flight one is drawn. */
        std::size_t thinning(const FlightReport &flight)
        {
            return std::max<std::size_t>(1, flight.samples.size() / kMaxPlotSamples);
        }

        /** The positions of \e flight, thinned (thinning()), one a line; \e lo and \e hi grown to
            hold them. */
        std::string flownPoints(const FlightReport &flight, Eigen::Vector3d &lo, Eigen::Vector3d &hi)
        {
            std::ostringstream out;
            out << std::setprecision(8);
            const std::size_t every = thinning(flight);
            for (std::size_t i = 0; i < flight.samples.size(); i += every)
            {
                const Eigen::Vector3d &p = flight.samples[i].state.position;
                out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
            return out.str();
        }
    }  // namespace

    std::string flightPlotScript(const World &world, const MissionReport &plan, const FlightReport &flight,
                                 const std::string &png, const PlotOptions &options, const FlightReport *pointMass)
    {
        // Planned path (sampled) and flown path (thinned).
        std::ostringstream planned, load;
        planned << std::setprecision(8);
        load << std::setprecision(8);
        Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (const SegmentReport &s : plan.segments)
        {
            if (!s.ok())
                continue;
            const int n = std::max(2, static_cast<int>(std::ceil(s.length / 2.0)) + 1);
            for (int i = 0; i < n; ++i)
            {
                const Eigen::Vector3d p = s.sample(s.length * i / (n - 1)).position;
                planned << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
        }
        const std::string flown = flownPoints(flight, lo, hi);
        const std::string other = pointMass ? flownPoints(*pointMass, lo, hi) : std::string();
        const std::size_t every = thinning(flight);
        for (std::size_t i = 0; i < flight.samples.size(); i += every)
        {
            const FlightSample &s = flight.samples[i];
            const double n = pointMass ? s.airframe.loadFactor : s.control.loadFactor;
            load << s.s << ' ' << n << ' ' << s.demandedLoadFactor << ' ' << s.crossTrack << '\n';
        }
        if (!(lo.x() <= hi.x()))
        {
            lo.setZero();
            hi.setConstant(1.0);
        }
        const double pad = 0.05 * std::max(1.0, (hi - lo).head<2>().norm());
        lo.head<2>() -= Eigen::Vector2d::Constant(pad);
        hi.head<2>() += Eigen::Vector2d::Constant(pad);
        std::ostringstream discs;
        discs << std::setprecision(7);
        for (const Obstacle &ob : world.obstacles())
            if (ob.centre.x() + ob.radius > lo.x() && ob.centre.x() - ob.radius < hi.x() &&
                ob.centre.y() + ob.radius > lo.y() && ob.centre.y() - ob.radius < hi.y())
                discs << ob.centre.x() << ' ' << ob.centre.y() << ' ' << ob.radius << '\n';
        const double eta = flight.limits.maxLoadFactor;

        std::ostringstream o;
        o << std::setprecision(8);
        o << "# csc3d: picture of a flown mission (gnuplot 5)\n";
        writeTerminal(o, options, png);
        datablock(o, "$PLANNED", planned.str());
        datablock(o, "$FLOWN", flown);
        if (pointMass)
            datablock(o, "$POINTMASS", other);
        const std::string flownTitle = pointMass ? "flown (6-DOF)" : "flown";
        // the point-mass curve, in the 3D view (x, y, z) and the top view (x, y)
        auto pointMassLine = [pointMass](const char *columns) {
            return pointMass ? std::string(", $POINTMASS using ") + columns +
                                   " with lines dt 3 lw 1 lc rgb \"#9467bd\" title \"point mass\""
                             : std::string();
        };
        datablock(o, "$LOAD", load.str());
        datablock(o, "$DISCS", discs.str().empty() ? std::string("NaN NaN NaN\n") : discs.str());
        o << "set multiplot layout 2,2 title " << quoted(options.title) << "\n";
        o << "set grid\nset style fill transparent solid 0.35 noborder\n";
        // 3D view.
        o << "set title \"planned and flown path\"\nset view 58, 32\nset xlabel \"x (m)\"\nset ylabel \"y (m)\"\n"
          << "set zlabel \"z (m)\" rotate parallel\nset ticslevel 0\nset key top left\n";
        o << "splot $PLANNED using 1:2:3 with lines lw 2 lc rgb \"#1f77b4\" title \"planned\", "
          << "$FLOWN using 1:2:3 with lines dt 2 lw 1.5 lc rgb \"#d62728\" title " << quoted(flownTitle)
          << pointMassLine("1:2:3") << "\n";
        o << "unset zlabel\n";
        // Top view.
        o << "set title \"top view\"\nset size ratio -1\nset xrange [" << lo.x() << ":" << hi.x() << "]\n"
          << "set yrange [" << lo.y() << ":" << hi.y() << "]\n";
        o << "plot $DISCS using 1:2:3 with circles lc rgb \"#8c8c8c\" title \"obstacles\", "
          << "$PLANNED using 1:2 with lines lw 2 lc rgb \"#1f77b4\" title \"planned\", "
          << "$FLOWN using 1:2 with lines dt 2 lw 1.5 lc rgb \"#d62728\" title " << quoted(flownTitle)
          << pointMassLine("1:2") << "\n";
        o << "set size noratio\nset autoscale x\nset autoscale y\n";
        // Load factor along the path.
        o << "set title \"load factor along the path\"\nset xlabel \"s (m)\"\nset ylabel \"n\"\n";
        o << "plot $LOAD using 1:3 with lines lw 1 lc rgb \"#aaaaaa\" title \"asked\", "
          << "$LOAD using 1:2 with lines lw 1.5 lc rgb \"#2ca02c\" title \"flown\", "
          << eta << " with lines dt 2 lw 1.5 lc rgb \"black\" title \"eta\"\n";
        // Cross-track error along the path.
        o << "set title \"cross-track error along the path\"\nset ylabel \"error (m)\"\n";
        o << "plot $LOAD using 1:4 with lines lw 1.5 lc rgb \"#d62728\" title \"cross-track error\"\n";
        o << "unset multiplot\nset output\n";
        return o.str();
    }

    void plotFlight(const World &world, const MissionReport &plan, const FlightReport &flight, const std::string &png,
                    const PlotOptions &options, const FlightReport *pointMass)
    {
        runGnuplot(flightPlotScript(world, plan, flight, png, options, pointMass));
    }
}  // namespace csc3d
