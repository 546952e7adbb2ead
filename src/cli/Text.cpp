#include "Text.h"

#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"
#include "csc3d/report/MissionOutput.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace csc3d::cli
{
    namespace
    {
        std::string padLeft(const std::string &s, std::size_t width)
        {
            return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
        }

        std::string padRight(const std::string &s, std::size_t width)
        {
            return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
        }

        std::string modelText(const RadiusModel &model)
        {
            switch (model.kind())
            {
                case RadiusModel::Kind::Fixed:
                    return model.name() + " (R = " + exactText(model.maxRadius()) + " m in every plane)";
                case RadiusModel::Kind::Given:
                    return model.name() + " (R1 = " + exactText(model.radius(0, 0.0, nullptr)) +
                           " m, R2 = " + exactText(model.radius(1, 0.0, nullptr)) + " m)";
                case RadiusModel::Kind::PlaneDependent:
                    break;
            }
            std::string text = model.name() + " (r(psi) of the vehicle in each arc's plane";
            if (model.scale() != 1.0)
                text += ", scaled by " + exactText(model.scale());
            return text + ")";
        }

        void printVehicle(std::ostream &out, const Vehicle &vehicle)
        {
            out << "vehicle: airspeed " << exactText(vehicle.airspeed()) << " m/s, load factor "
                << exactText(vehicle.loadFactor()) << ", gravity " << exactText(vehicle.gravity())
                << " m/s^2; rh " << fixedText(vehicle.rh(), 3) << " m, rv " << fixedText(vehicle.rv(), 3) << " m\n";
        }

        void printEnds(std::ostream &out, const SolveArguments &arguments)
        {
            out << "start: position " << vectorText(arguments.start.position) << ", direction "
                << vectorText(arguments.start.direction) << "\n";
            out << "goal:  position " << vectorText(arguments.goal.position) << ", direction "
                << vectorText(arguments.goal.direction) << "\n";
        }
    }  // namespace

    void printFlyableReport(std::ostream &out, const SolveArguments &arguments, double maxPitch,
                            const FlyablePath &path, const FlyabilityReport &flyability)
    {
        printVehicle(out, arguments.vehicle);
        out << "family: " << pathFamilyName(arguments.family) << " (pitch bound " << fixedText(radToDeg(maxPitch), 1)
            << " deg)\n";
        printEnds(out, arguments);
        out << "separation: " << fixedText((arguments.goal.position - arguments.start.position).norm(), 3) << " m\n\n";
        const bool airplane = path.family == PathFamily::DubinsAirplane;
        if (!path.ok())
        {
            out << "no path: "
                << (airplane ? dubinsStatusName(path.dubinsAirplane.status) : statusName(path.csc.status)) << "\n";
            return;
        }
        out << "path: " << pathFamilyName(path.family) << " "
            << (airplane ? path.dubinsAirplane.wordName() : std::string(variantName(path.csc.variant))) << ", "
            << fixedText(path.length(), 4) << " m, largest |pitch| " << fixedText(radToDeg(maxAbsPitch(path)), 3) << " deg\n";
        const std::size_t widths[] = {10, 12, 12, 12, 12};
        const char *headers[] = {"piece", "length [m]", "radius [m]", "pitch0 [deg]", "pitch1 [deg]"};
        std::string header = "  " + padRight(headers[0], widths[0]);
        for (int c = 1; c < 5; ++c)
            header += " " + padLeft(headers[c], widths[c]);
        out << header << "\n";
        auto row = [&](const std::string &kind, double length, double radius, double pitch0, double pitch1) {
            std::string line = "  " + padRight(kind, widths[0]);
            const std::string cells[] = {fixedText(length, 3), fixedText(radius, 3), fixedText(radToDeg(pitch0), 3),
                                         fixedText(radToDeg(pitch1), 3)};
            for (int c = 1; c < 5; ++c)
                line += " " + padLeft(cells[c - 1], widths[c]);
            out << line << "\n";
        };
        const double none = std::numeric_limits<double>::quiet_NaN();
        if (airplane)
            for (const DubinsAirplanePiece &q : path.dubinsAirplane.pieces)
                row(dubinsPieceKindName(q.kind), q.length, q.kind == DubinsPieceKind::Straight ? none : q.radius,
                    q.startPitch, q.endPitch);
        else
        {
            const CSCPath &p = path.csc;
            const auto b = p.pieceBoundaries();
            const auto pitchAt = [&p](double s) { return std::asin(std::clamp(p.sample(s).tangent.z(), -1.0, 1.0)); };
            row("arc", b[1] - b[0], p.r1(), pitchAt(b[0]), pitchAt(b[1]));
            row("straight", b[2] - b[1], none, pitchAt(b[1]), pitchAt(b[2]));
            row("arc", b[3] - b[2], p.r2(), pitchAt(b[2]), pitchAt(b[3]));
        }
        out << "\nflyability check: " << flyabilityText(flyability) << "\n";
    }

    void printWindReport(std::ostream &out, const SolveArguments &arguments, const WindPath &path)
    {
        const double va = arguments.vehicle.airspeed();
        out << "\nin wind " << vectorText(path.wind) << " m/s (" << fixedText(100.0 * path.wind.norm() / va, 1)
            << " % of the airspeed), directions taken as "
            << (arguments.directions == DirectionKind::AirHeading ? "air headings" : "ground courses")
            << "; the path above is flown relative to the air\n";
        if (!path.ok())
        {
            out << "no path in this wind: " << windStatusName(path.status) << "\n";
            return;
        }
        out << "flight time: " << fixedText(path.time(), 3) << " s (" << path.iterations << " evaluations)\n";
        out << "air length: " << fixedText(path.airLength(), 3) << " m; ground length: " << fixedText(path.groundLength(), 3)
            << " m\n";
        const Configuration ends[] = {path.groundStart(), path.groundGoal()};
        const Eigen::Vector3d headings[] = {path.air.start().direction, path.air.goal().direction};
        const char *names[] = {"start", "goal "};
        for (int i = 0; i < 2; ++i)
            out << names[i] << ": course " << fixedText(radToDeg(std::atan2(ends[i].direction.y(), ends[i].direction.x())), 3)
                << " deg, air heading " << fixedText(radToDeg(std::atan2(headings[i].y(), headings[i].x())), 3)
                << " deg, crab angle " << fixedText(radToDeg(crabAngle(headings[i], ends[i].direction)), 3) << " deg\n";
    }

    void printSolveTable(std::ostream &out, const SolveArguments &arguments, const RadiusModel &model,
                         const CSCSolution &solution)
    {
        printVehicle(out, arguments.vehicle);
        out << "radius model: " << modelText(model) << "\n";
        printEnds(out, arguments);
        const double separation = (arguments.goal.position - arguments.start.position).norm();
        const double bound = 4.0 * model.maxRadius();
        out << "separation: " << fixedText(separation, 3) << " m; 4 x largest radius = " << fixedText(bound, 3) << " m";
        if (!pathExistenceAssured(model, arguments.start, arguments.goal))
            out << " (closer than that: a path is not assured)\n";
        else if (solution.shortestIndex >= 0)
            out << " (a path of some variant is assured)\n";
        else
            out << " (a path of some variant is assured, yet the solver found none)\n";
        out << "\n";

        const std::size_t widths[] = {13, 12, 10, 10, 12, 12, 12};
        const char *headers[] = {"variant", "length [m]", "r1 [m]", "r2 [m]", "theta1 [deg]", "theta2 [deg]",
                                 "straight [m]"};
        std::string header = "  " + padRight(headers[0], widths[0]);
        for (int c = 1; c < 7; ++c)
            header += " " + padLeft(headers[c], widths[c]);
        out << header << "  status\n";
        for (std::size_t i = 0; i < solution.variants.size(); ++i)
        {
            const CSCPath &p = solution.variants[i];
            const bool shortest = static_cast<int>(i) == solution.shortestIndex;
            std::string line = shortest ? "* " : "  ";
            line += padRight(variantName(p.variant), widths[0]);
            // A variant that is not ok has no path: its numbers mean nothing, print none.
            const double nothing = std::numeric_limits<double>::quiet_NaN();
            const bool ok = p.ok();
            const std::string cells[] = {fixedText(ok ? p.length() : nothing, 4),
                                         fixedText(ok ? p.r1() : nothing, 3),
                                         fixedText(ok ? p.r2() : nothing, 3),
                                         fixedText(ok ? radToDeg(p.theta1) : nothing, 3),
                                         fixedText(ok ? radToDeg(p.theta2) : nothing, 3),
                                         fixedText(ok ? p.straight : nothing, 3)};
            for (int c = 1; c < 7; ++c)
                line += " " + padLeft(cells[c - 1], widths[c]);
            out << line << "  " << statusName(p.status) << "\n";
        }
        if (solution.ok())
            out << "\n* shortest: " << variantName(solution.shortest().variant) << ", "
                << fixedText(solution.shortest().length(), 4) << " m\n";
        else
            out << "\nno variant has a valid path\n";
    }

    void printSamplesCsv(std::ostream &out, const std::vector<PathPoint> &samples)
    {
        out << "x,y,z,tx,ty,tz\n";
        for (const PathPoint &p : samples)
            out << exactText(p.position.x()) << ',' << exactText(p.position.y()) << ','
                << exactText(p.position.z()) << ',' << exactText(p.tangent.x()) << ','
                << exactText(p.tangent.y()) << ',' << exactText(p.tangent.z()) << '\n';
    }
}  // namespace csc3d::cli
