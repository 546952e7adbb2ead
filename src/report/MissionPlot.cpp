// The gnuplot picture of a mission: a 3D view, a top view and a side view.
#include "csc3d/report/MissionOutput.h"

#include "Gnuplot.h"
#include "csc3d/core/Units.h"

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
        /** Colours and key labels of the methods (a failed segment is drawn as a straight
            dashed line between its waypoints). */
        struct MethodStyle
        {
            SegmentMethod method;
            const char *block;
            const char *colour;
            const char *label;
        };
        const MethodStyle kStyles[] = {
            {SegmentMethod::Variant, "$PATH_VARIANT", "#1f77b4", "CSC variant"},
            {SegmentMethod::WiderTurn, "$PATH_WIDER", "#ff7f0e", "wider turn"},
            {SegmentMethod::Planner, "$PATH_PLANNER", "#2ca02c", "planner"},
            {SegmentMethod::Failed, "$PATH_FAILED", "#d62728", "failed (no path)"},
        };

        /** Points along the segments of \e report joined by \e method, one block per segment
            (separated by blank lines): x y z. */
        std::string pathBlock(const MissionReport &report, SegmentMethod method, double step)
        {
            std::ostringstream o;
            o << std::setprecision(8);
            for (const SegmentReport &s : report.segments)
            {
                if (s.method != method)
                    continue;
                if (!s.ok())
                {
                    o << s.start.position.x() << ' ' << s.start.position.y() << ' ' << s.start.position.z() << '\n'
                      << s.goal.position.x() << ' ' << s.goal.position.y() << ' ' << s.goal.position.z() << "\n\n";
                    continue;
                }
                const int n = std::max(2, static_cast<int>(std::ceil(s.length / step)) + 1);
                for (int i = 0; i < n; ++i)
                {
                    const Eigen::Vector3d p = s.sample(s.length * i / (n - 1)).position;
                    o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
                }
                o << '\n';
            }
            return o.str();
        }

        /** In wind, the air-relative path of each planned segment of \e report, one block per
            segment: the ground point at (air) arc length s less the wind's drift W s / va since
            the segment's start, the path the aircraft flies through the air from its start
            waypoint. Empty in calm air. */
        std::string airPathBlock(const MissionReport &report, double step)
        {
            std::ostringstream o;
            o << std::setprecision(8);
            for (const SegmentReport &s : report.segments)
            {
                if (!s.ok() || s.wind.isZero(0.0) || !(s.airspeed > 0.0))
                    continue;
                const int n = std::max(2, static_cast<int>(std::ceil(s.length / step)) + 1);
                for (int i = 0; i < n; ++i)
                {
                    const double at = s.length * i / (n - 1);
                    const Eigen::Vector3d p = s.sample(at).position - s.wind * (at / s.airspeed);
                    o << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
                }
                o << '\n';
            }
            return o.str();
        }

        std::string allPathsBlock(const MissionReport &report, double step)
        {
            std::string all;
            for (const MethodStyle &m : kStyles)
                if (m.method != SegmentMethod::Failed)
                    all += pathBlock(report, m.method, step);
            return all;
        }

        /** A tic spacing of 1, 2 or 5 times a power of ten giving at most \e count intervals
            over \e range. */
        double ticStep(double range, int count)
        {
            const double raw = std::max(range, 1e-9) / count;
            const double p = std::pow(10.0, std::floor(std::log10(raw)));
            for (double m : {1.0, 2.0, 5.0, 10.0})
                if (m * p >= raw)
                    return m * p;
            return 10.0 * p;
        }

        /** What a picture shows: the extent of the scene (waypoints, paths, and the obstacles
            that reach into it, drawn whole), the sample spacing of the drawn paths and the
            length of the direction arrows. */
        struct Scene
        {
            Eigen::Vector3d lo, hi;
            double zlo = 0.0, zhi = 1.0;
            double step = 0.5, arrow = 1.0;
            std::vector<const Obstacle *> shown;
        };

        /** The box of the waypoints and of every path of \e reports (arcs and helices alike,
            sampled); a unit box when there is nothing. */
        void pathBox(const std::vector<Waypoint> &waypoints, const std::vector<const MissionReport *> &reports,
                     Eigen::Vector3d &lo, Eigen::Vector3d &hi)
        {
            lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
            hi = -lo;
            auto grow = [&](const Eigen::Vector3d &p) {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            };
            for (const Waypoint &w : waypoints)
                grow(w.configuration.position);
            for (const MissionReport *r : reports)
                for (const SegmentReport &s : r->segments)
                    for (const FlyablePath &p : s.pieces)
                        for (const PathPoint &q :
                             evenlySpacedSamples([&p](double t) { return p.sample(t); }, p.length(), 64))
                            grow(q.position);
            if (!(lo.x() <= hi.x()))
            {
                lo.setZero();
                hi.setConstant(1.0);
            }
        }

        Scene sceneOf(const World &world, const std::vector<Waypoint> &waypoints, const MissionReport &report,
                      const PlotOptions &options)
        {
            Scene sc;
            std::vector<const MissionReport *> reports{&report};
            if (options.compare)
                reports.push_back(options.compare);
            pathBox(waypoints, reports, sc.lo, sc.hi);
            const double extent = std::max(1.0, (sc.hi - sc.lo).head<2>().norm());
            sc.step = std::max(0.5, extent / 1500.0);
            sc.arrow = 0.05 * extent;
            for (const Waypoint &w : waypoints)
            {
                sc.lo = sc.lo.cwiseMin(w.configuration.position + sc.arrow * w.configuration.direction);
                sc.hi = sc.hi.cwiseMax(w.configuration.position + sc.arrow * w.configuration.direction);
            }
            const double pad = 0.04 * extent;
            sc.lo.head<2>() -= Eigen::Vector2d::Constant(pad);
            sc.hi.head<2>() += Eigen::Vector2d::Constant(pad);
            double top = sc.hi.z();
            const Eigen::Vector2d sceneLo = sc.lo.head<2>(), sceneHi = sc.hi.head<2>();
            for (const Obstacle &o : world.obstacles())
                if (o.centre.x() + o.radius > sceneLo.x() && o.centre.x() - o.radius < sceneHi.x() &&
                    o.centre.y() + o.radius > sceneLo.y() && o.centre.y() - o.radius < sceneHi.y())
                {
                    sc.shown.push_back(&o);
                    top = std::max(top, o.height);
                    sc.lo.head<2>() = sc.lo.head<2>().cwiseMin(o.centre - Eigen::Vector2d::Constant(o.radius));
                    sc.hi.head<2>() = sc.hi.head<2>().cwiseMax(o.centre + Eigen::Vector2d::Constant(o.radius));
                }
            if (world.hasBounds())
                top = std::min(top, world.boundsMax().z());
            sc.zlo = 0.0;
            sc.zhi = top + 0.05 * std::max(1.0, top);
            return sc;
        }

        /** The obstacles of the scene: walls (3D), discs (top view), rectangles (side view). */
        void writeObstacles(std::ostream &o, const Scene &sc)
        {
            std::ostringstream walls, discs, sides;
            walls << std::setprecision(7);
            discs << std::setprecision(7);
            sides << std::setprecision(7);
            for (const Obstacle *shownObstacle : sc.shown)
            {
                const Obstacle &ob = *shownObstacle;
                const double h = std::min(ob.height, sc.zhi);
                const int n = 24;
                for (double z : {0.0, h})
                {
                    for (int i = 0; i <= n; ++i)
                    {
                        const double a = 2.0 * csc3d::pi * i / n;
                        walls << ob.centre.x() + ob.radius * std::cos(a) << ' '
                              << ob.centre.y() + ob.radius * std::sin(a) << ' ' << z << '\n';
                    }
                    walls << '\n';
                }
                for (int i = 0; i < 8; ++i)
                {
                    const double a = 2.0 * csc3d::pi * i / 8 + csc3d::pi / 8;
                    const double x = ob.centre.x() + ob.radius * std::cos(a), y = ob.centre.y() + ob.radius * std::sin(a);
                    walls << x << ' ' << y << " 0\n" << x << ' ' << y << ' ' << h << "\n\n";
                }
                discs << ob.centre.x() << ' ' << ob.centre.y() << ' ' << ob.radius << '\n';
                sides << ob.centre.x() << ' ' << 0.5 * h << ' ' << ob.radius << ' ' << 0.5 * h << '\n';
            }
            datablock(o, "$WALLS", walls.str());
            datablock(o, "$DISCS", discs.str());
            datablock(o, "$SIDES", sides.str());
        }

        /** The waypoints: position, direction and name (spaces made underscores). */
        void writeWaypoints(std::ostream &o, const std::vector<Waypoint> &waypoints)
        {
            std::ostringstream wp;
            wp << std::setprecision(8);
            for (const Waypoint &w : waypoints)
            {
                const Configuration &c = w.configuration;
                std::string name = w.name;
                std::replace(name.begin(), name.end(), ' ', '_');
                wp << c.position.x() << ' ' << c.position.y() << ' ' << c.position.z() << ' ' << c.direction.x()
                   << ' ' << c.direction.y() << ' ' << c.direction.z() << ' ' << quoted(name) << '\n';
            }
            datablock(o, "$WAYPOINTS", wp.str());
        }

        /** The paths drawn, one block per method, and the compared paths: the layers each view
            draws over its obstacles. */
        struct PathLayers
        {
            std::vector<const MethodStyle *> drawn;
            bool compare = false;
            std::string compareLabel;
            /** In wind: the air-relative paths are drawn too ($AIR_PATH). */
            bool air = false;

            /** The plot clauses of the layers with \e columns ("1:2:3" 3D, "1:2" top, "1:3"
                side), titled when \e key. */
            std::string clauses(const std::string &columns, bool key) const
            {
                std::ostringstream l;
                if (air)
                    l << ", $AIR_PATH using " << columns << " with lines dt 3 lw 1.2 lc rgb \"#5b8fd6\" "
                      << (key ? std::string("title \"air-relative path (from each segment's start)\"")
                              : std::string("notitle"));
                if (compare)
                    l << ", $PATH_COMPARE using " << columns << " with lines dt 2 lw 1.5 lc rgb \"#7f7f7f\" "
                      << (key ? "title " + quoted(compareLabel) : std::string("notitle"));
                for (const MethodStyle *m : drawn)
                    l << ", " << m->block << " using " << columns << " with lines lw 2.2 lc rgb \"" << m->colour << "\""
                      << (m->method == SegmentMethod::Failed ? " dt 3" : "") << ' '
                      << (key ? "title " + quoted(m->label) : std::string("notitle"));
                return l.str();
            }
        };

        PathLayers writePaths(std::ostream &o, const MissionReport &report, const PlotOptions &options, double step)
        {
            PathLayers layers;
            for (const MethodStyle &m : kStyles)
            {
                const std::string data = pathBlock(report, m.method, step);
                if (data.empty())
                    continue;
                datablock(o, m.block, data);
                layers.drawn.push_back(&m);
            }
            const std::string air = airPathBlock(report, step);
            layers.air = !air.empty();
            if (layers.air)
                datablock(o, "$AIR_PATH", air);
            layers.compare = options.compare && !allPathsBlock(*options.compare, step).empty();
            layers.compareLabel = options.compareLabel;
            if (layers.compare)
                datablock(o, "$PATH_COMPARE", allPathsBlock(*options.compare, step));
            return layers;
        }

        /** The 3D view (left): true proportions unless the scene is flat (a city kilometres wide
            and a few hundred metres tall), where heights are stretched to a third of the width. */
        void write3DView(std::ostream &o, const Scene &sc, const PathLayers &layers)
        {
            const Eigen::Vector3d &lo = sc.lo, &hi = sc.hi;
            o << "set origin 0, 0\nset size 0.58, 0.97\n";
            const bool flat = sc.zhi - sc.zlo < 0.2 * std::max(hi.x() - lo.x(), hi.y() - lo.y());
            o << "set view 58, 32, 1.35" << (flat ? ", 0.6" : "") << "\nset view equal " << (flat ? "xy" : "xyz")
              << "\nset xyplane at 0\n";
            o << "set xrange [" << lo.x() << ":" << hi.x() << "]\nset yrange [" << lo.y() << ":" << hi.y() << "]\n";
            o << "set zrange [" << sc.zlo << ":" << sc.zhi << "]\n";
            o << "set xlabel \"x (m)\"\nset ylabel \"y (m)\"\nset zlabel \"z (m)\" rotate parallel\n";
            o << "set xtics offset 0,-0.5\nset ytics offset 0.5,0\nset ticslevel 0\n";
            o << "set key at screen 0.02, 0.96 left top box opaque\n";
            o << "splot $WALLS using 1:2:3 with lines lw 0.8 lc rgb \"#8c8c8c\" title \"obstacles\""
              << layers.clauses("1:2:3", true) << ", $WAYPOINTS using 1:2:3:($4*" << sc.arrow << "):($5*" << sc.arrow
              << "):($6*" << sc.arrow
              << ") with vectors head filled size screen 0.012,20 lw 1.5 lc rgb \"black\" title \"waypoints\""
              << ", $WAYPOINTS using 1:2:3:7 with labels offset 1.2,1.2 font \",9\" notitle\n";
            o << "unset view\nunset zlabel\nunset key\n";
        }

        /** The top view (upper right). */
        void writeTopView(std::ostream &o, const Scene &sc, const PathLayers &layers)
        {
            const Eigen::Vector3d &lo = sc.lo, &hi = sc.hi;
            o << "set origin 0.58, 0.49\nset size 0.42, 0.48\nset size ratio -1\n";
            o << "set title \"top view\"\nset xlabel \"x (m)\"\nset ylabel \"y (m)\"\n";
            o << "set xtics " << ticStep(hi.x() - lo.x(), 5) << " offset 0,0\nset ytics " << ticStep(hi.y() - lo.y(), 6)
              << " offset 0,0\n";
            o << "set xrange [" << lo.x() << ":" << hi.x() << "]\nset yrange [" << lo.y() << ":" << hi.y() << "]\n";
            o << "plot $DISCS using 1:2:3 with circles lc rgb \"#8c8c8c\" notitle" << layers.clauses("1:2", false)
              << ", $WAYPOINTS using 1:2:($4*" << sc.arrow << "):($5*" << sc.arrow
              << ") with vectors head filled size screen 0.01,20 lw 1.5 lc rgb \"black\" notitle"
              << ", $WAYPOINTS using 1:2:7 with labels offset 1,1 font \",8\" notitle\n";
        }

        /** The side view (lower right), looking along +y. */
        void writeSideView(std::ostream &o, const Scene &sc, const PathLayers &layers)
        {
            const Eigen::Vector3d &lo = sc.lo, &hi = sc.hi;
            o << "set origin 0.58, 0.0\nset size 0.42, 0.48\nset size noratio\n";
            o << "set title \"side view (x-z)\"\nset xlabel \"x (m)\"\nset ylabel \"z (m)\"\n";
            o << "set xtics " << ticStep(hi.x() - lo.x(), 8) << "\nset ytics " << ticStep(sc.zhi - sc.zlo, 6) << "\n";
            o << "set xrange [" << lo.x() << ":" << hi.x() << "]\nset yrange [" << sc.zlo << ":" << sc.zhi << "]\n";
            o << "plot $SIDES using 1:2:3:4 with boxxyerror lc rgb \"#8c8c8c\" notitle" << layers.clauses("1:3", false)
              << ", $WAYPOINTS using 1:3:($4*" << sc.arrow << "):($6*" << sc.arrow
              << ") with vectors head filled size screen 0.01,20 lw 1.5 lc rgb \"black\" notitle"
              << ", $WAYPOINTS using 1:3:7 with labels offset 1,1 font \",8\" notitle\n";
        }
    }  // namespace

    std::string missionPlotScript(const World &world, const std::vector<Waypoint> &waypoints,
                                  const MissionReport &report, const std::string &png, const PlotOptions &options)
    {
        const Scene sc = sceneOf(world, waypoints, report, options);
        std::ostringstream o;
        o << std::setprecision(8);
        o << "# csc3d: picture of a mission (gnuplot 5)\n";
        writeTerminal(o, options, png);
        writeObstacles(o, sc);
        writeWaypoints(o, waypoints);
        const PathLayers layers = writePaths(o, report, options, sc.step);
        // the layers of every view, in drawing order: obstacles, compared path, path, waypoints
        o << "set multiplot title " << quoted(options.title) << "\n";
        o << "set style fill transparent solid 0.35 noborder\n";
        o << "set grid\n";
        write3DView(o, sc, layers);
        writeTopView(o, sc, layers);
        writeSideView(o, sc, layers);
        o << "unset multiplot\nset output\n";
        return o.str();
    }

    void plotMission(const World &world, const std::vector<Waypoint> &waypoints, const MissionReport &report,
                     const std::string &png, const PlotOptions &options)
    {
        runGnuplot(missionPlotScript(world, waypoints, report, png, options));
    }
}  // namespace csc3d
