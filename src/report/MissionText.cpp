// The per-segment table, the comparison table and the CSV samples of a mission report.
#include "csc3d/report/MissionOutput.h"

#include "TextTable.h"
#include "csc3d/core/Bounds.h"
#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace csc3d
{
    using report_detail::Table;

    namespace
    {
        /** A compute time in milliseconds: 3 significant digits at least, 2 decimals at most. */
        std::string milliseconds(double ms)
        {
            if (ms < 1.0)
                return fixedText(ms, 3);
            if (ms < 10.0)
                return fixedText(ms, 2);
            if (ms < 100.0)
                return fixedText(ms, 1);
            return fixedText(ms, 0);
        }

        /** A length in metres with one decimal. */
        std::string metres(double v) { return fixedText(v, 1) + " m"; }

        /** A duration in seconds, 2 or 3 significant digits. */
        std::string seconds(double s)
        {
            std::ostringstream o;
            o.precision(s < 10 ? 2 : 3);
            o << s << " s";
            return o.str();
        }

        std::string pieceCount(std::size_t n) { return std::to_string(n) + (n == 1 ? " piece" : " pieces"); }

        /** The name of a candidate path: its CSC variant, or "Dubins-airplane" and its word. */
        std::string candidateName(PathFamily family, CSCVariant variant, const DubinsFlownWord &airplane)
        {
            if (family == PathFamily::DubinsAirplane)
                return "Dubins-airplane " + airplane.name();
            return variantName(variant);
        }

        /** What a family's paths are called in a sentence ("CSC variant", "Dubins-airplane
            path", "CSC variant or Dubins-airplane path") or, with \e pieces, its pieces ("CSC
            pieces", "Dubins-airplane pieces", "pieces"). */
        std::string familyNoun(PathFamily family, bool pieces = false)
        {
            switch (family)
            {
                case PathFamily::DubinsAirplane:
                    return pieces ? "Dubins-airplane pieces" : "Dubins-airplane path";
                case PathFamily::ShortestFlyable:
                    return pieces ? "pieces" : "CSC variant or Dubins-airplane path";
                case PathFamily::CSC:
                    break;
            }
            return pieces ? "CSC pieces" : "CSC variant";
        }

        /** The family of the pieces of \e s: one name, or "mixed" with the counts. */
        std::string familyCell(const SegmentReport &s)
        {
            if (!s.ok())
                return "-";
            std::size_t airplane = 0;
            for (const FlyablePath &p : s.pieces)
                airplane += p.family == PathFamily::DubinsAirplane ? 1 : 0;
            if (airplane == 0)
                return pathFamilyName(PathFamily::CSC);
            if (airplane == s.pieces.size())
                return pathFamilyName(PathFamily::DubinsAirplane);
            return "mixed (" + std::to_string(s.pieces.size() - airplane) + " csc, " + std::to_string(airplane) +
                   " dubins-airplane)";
        }

        /** Why the planner found no path, without the word "planner". */
        std::string plannerFailureText(const Attempt &a, const std::string &planner)
        {
            switch (a.plannerFailure)
            {
                case PlannerFailure::UnknownPlanner:
                    return "unknown planner '" + planner + "'";
                case PlannerFailure::OutsideSearchBox:
                    return "a waypoint lies outside the planner's search box";
                case PlannerFailure::PiecesDoNotClear:
                    return planner + " found " + std::to_string(a.rejected) + " solution(s) whose rebuilt " +
                           familyNoun(a.family, true) + " did not clear the world";
                case PlannerFailure::TimeLimit:
                    return planner + " found no path within the time limit (" + seconds(a.seconds) + ")";
                case PlannerFailure::GaveUp:
                    return planner + " gave up without a path after " + seconds(a.seconds);
                case PlannerFailure::NotBuilt:
                    return "the planner fallback is not available (built without OMPL)";
                case PlannerFailure::NotInWind:
                    return "the planner fallback plans in still air and is not run in wind";
                case PlannerFailure::None:
                    break;
            }
            return "found a path";
        }

        /** Why a waypoint is not a valid position. */
        std::string invalidPositionText(const Hit &hit, const World *world)
        {
            switch (hit.kind)
            {
                case HitKind::Obstacle:
                    return "inside " + (world ? world->hitName(hit) : std::string(hitKindName(hit.kind)));
                case HitKind::Ground:
                    return "below the ground";
                case HitKind::MinAltitude:
                    return "below the minimum altitude";
                default:
                    break;
            }
            return "outside the bounds";
        }

        std::string radii(const SegmentReport &s)
        {
            if (!s.ok())
                return "-";
            if (s.pieces.size() == 1 && s.pieces[0].family == PathFamily::CSC)
                return fixedText(s.pieces[0].csc.r1(), 1) + " / " + fixedText(s.pieces[0].csc.r2(), 1);
            return fixedText(s.minRadius(), 1) + " .. " + fixedText(s.maxRadius(), 1);
        }

        std::string variantCell(const SegmentReport &s)
        {
            if (!s.ok())
                return "-";
            if (s.method == SegmentMethod::Planner)
                return pieceCount(s.pieces.size());
            const FlyablePath &p = s.pieces.front();
            return candidateName(p.family, p.csc.variant, p.dubinsAirplane.flownWord());
        }

        std::string notes(const SegmentReport &s)
        {
            std::string n;
            for (const SegmentFlag &f : s.flags)
            {
                // the number of pieces is in the variant column already
                if (s.method == SegmentMethod::Planner && f.kind == SegmentFlag::Kind::Pieces)
                    continue;
                n += (n.empty() ? "" : "; ") + flagText(f, s);
            }
            if (s.ok() && !s.flyability.flyable())
                n += std::string(n.empty() ? "" : "; ") + flyabilityText(s.flyability);
            if (!s.ok())
                n += std::string(n.empty() ? "" : "; ") + "no path (see below)";
            return n;
        }
    }  // namespace

    std::string flyabilityText(const FlyabilityReport &report)
    {
        if (report.flyable())
            return "flyable";
        std::string t = std::string("not flyable: ") + flyabilityViolationName(report.violation) + " at s = " +
                        metres(report.s);
        switch (report.violation)
        {
            case FlyabilityViolation::Curvature:
                t += " (radius " + metres(report.measured) + ", at least " + metres(report.allowed) + ")";
                break;
            case FlyabilityViolation::PitchBound:
            case FlyabilityViolation::PitchJump:
                t += " (" + significantText(radToDeg(report.measured), 3) + " deg, at most " +
                     significantText(radToDeg(report.allowed), 3) + " deg)";
                break;
            case FlyabilityViolation::PositionGap:
                t += " (" + metres(report.measured) + ")";
                break;
            default:
                break;
        }
        return t;
    }

    std::string problemText(const PathProblem &problem, const World *world)
    {
        switch (problem.kind)
        {
            case PathProblem::Kind::Unsolved:
                return std::string("no path (") + statusName(problem.status) + ")";
            case PathProblem::Kind::AirplaneUnsolved:
                return std::string("no path (") + dubinsStatusName(problem.airplaneStatus) + ")";
            case PathProblem::Kind::NoTimeInWind:
                return "no flight time meets the goal in the wind";
            case PathProblem::Kind::TooSteep:
                return "climbs or dives at " + significantText(radToDeg(problem.pitch), 3) + " degrees, beyond the bound";
            case PathProblem::Kind::Hits:
                // The world's limits are a kind of hit, not a name: an obstacle may be called
                // "ground", so only obstacles are "hit".
                switch (problem.hit)
                {
                    case HitKind::Ground:
                        return "goes below the ground at s = " + metres(problem.at);
                    case HitKind::MinAltitude:
                        return "goes below the minimum altitude at s = " + metres(problem.at);
                    case HitKind::Bounds:
                        return "leaves the world bounds at s = " + metres(problem.at);
                    case HitKind::Obstacle:
                        return "hits " + (world ? world->hitName(problem.hit, problem.obstacle)
                                                : std::string(hitKindName(problem.hit))) +
                               " at s = " + metres(problem.at);
                    default:
                        break;
                }
                return std::string(hitKindName(problem.hit)) + " at s = " + metres(problem.at);
            case PathProblem::Kind::None:
                break;
        }
        return std::string();
    }

    std::string flagText(const SegmentFlag &flag, const SegmentReport &segment)
    {
        switch (flag.kind)
        {
            case SegmentFlag::Kind::CloserThan4rv:
                return "closer than 4 rv";
            case SegmentFlag::Kind::ShortestRejected:
                return "shortest " + candidateName(flag.family, flag.variant, flag.airplaneWord) + " " +
                       problemText(flag.problem, segment.world.get());
            case SegmentFlag::Kind::NoVariantAtUnitScale:
                if (flag.family == PathFamily::DubinsAirplane)
                    return "no Dubins-airplane path at k = 1: " + problemText(flag.problem, segment.world.get());
                return "no " + familyNoun(flag.family) + " at k = 1";
            case SegmentFlag::Kind::Pieces:
                break;
        }
        return pieceCount(flag.pieces);
    }

    std::string attemptText(const Attempt &attempt, const SegmentReport &segment)
    {
        const World *world = segment.world.get();
        switch (attempt.stage)
        {
            case FallbackStage::Variant:
            {
                const std::string name = candidateName(attempt.family, attempt.variant, attempt.airplaneWord);
                if (attempt.problem.kind == PathProblem::Kind::Unsolved ||
                    attempt.problem.kind == PathProblem::Kind::AirplaneUnsolved)
                    return name + ": " + problemText(attempt.problem, world);
                return name + " (" + metres(attempt.length) + "): " + problemText(attempt.problem, world);
            }
            case FallbackStage::WiderTurn:
            {
                const std::string what = segment.family == PathFamily::CSC
                                             ? std::string("the shortest variant")
                                             : attempt.family == PathFamily::DubinsAirplane
                                                   ? std::string("the Dubins-airplane path")
                                                   : std::string("the shortest CSC variant");
                return "no wider turn with k up to " + significantText(attempt.scale, 4) + " clears (at k = " +
                       significantText(attempt.scale, 4) + " " + what + " " + problemText(attempt.problem, world) + ")";
            }
            case FallbackStage::Planner:
                break;
        }
        const std::string why = plannerFailureText(attempt, segment.planner);
        return attempt.plannerFailure == PlannerFailure::NotBuilt || attempt.plannerFailure == PlannerFailure::NotInWind
                   ? why
                   : "planner " + why;
    }

    std::vector<std::string> flagTexts(const SegmentReport &segment)
    {
        std::vector<std::string> out;
        for (const SegmentFlag &f : segment.flags)
            out.push_back(flagText(f, segment));
        return out;
    }

    std::vector<std::string> attemptTexts(const SegmentReport &segment)
    {
        std::vector<std::string> out;
        for (const Attempt &a : segment.attempts)
            out.push_back(attemptText(a, segment));
        return out;
    }

    std::string failureText(const SegmentReport &segment)
    {
        const std::string label = segment.from + " -> " + segment.to + ": ";
        const World *world = segment.world.get();
        if (segment.failure.kind == SegmentFailure::Kind::InvalidWaypoint)
            return label + "waypoint " + (segment.failure.goal ? segment.to : segment.from) +
                   " is not a valid position (" + invalidPositionText(segment.failure.hit, world) + ")";
        if (segment.failure.kind != SegmentFailure::Kind::NoPath)
            return std::string();
        std::string summary = "no " + familyNoun(segment.family) + " exists between them";
        for (const SegmentFlag &f : segment.flags)
        {
            if (f.kind == SegmentFlag::Kind::ShortestRejected)
                summary = "no " + familyNoun(segment.family) + " clears (the shortest, " +
                          candidateName(f.family, f.variant, f.airplaneWord) + ", " + problemText(f.problem, world) +
                          ")";
            else if (f.kind == SegmentFlag::Kind::NoVariantAtUnitScale && f.family == PathFamily::DubinsAirplane)
                summary += " (" + problemText(f.problem, world) + ")";
        }
        for (const Attempt &a : segment.attempts)
        {
            if (a.stage == FallbackStage::WiderTurn)
                summary += "; " + attemptText(a, segment);
            else if (a.stage == FallbackStage::Planner)
                summary += "; " + plannerFailureText(a, segment.planner);
        }
        return label + "no collision-free path: " + summary;
    }

    double savingPercent(double variable, double fixedLength)
    {
        if (!(fixedLength > 0.0))
            return std::numeric_limits<double>::quiet_NaN();
        return 100.0 * (fixedLength - variable) / fixedLength;
    }

    void printMissionTable(std::ostream &out, const MissionReport &report)
    {
        // The CSC table is the paper's; the other families add a column with each segment's.
        const bool families = report.family != PathFamily::CSC;
        std::vector<std::pair<std::string, bool>> columns{{"#", true},        {"from", false},      {"to", false},
                                                          {"method", false},  {"variant", false},   {"k", true},
                                                          {"radii (m)", true}, {"length (m)", true}, {"time (ms)", true},
                                                          {"notes", false}};
        if (families)
            columns.insert(columns.begin() + 4, {"family", false});
        Table t(columns);
        for (const SegmentReport &s : report.segments)
        {
            std::vector<std::string> cells{std::to_string(s.index + 1),
                                           s.from,
                                           s.to,
                                           methodName(s.method),
                                           variantCell(s),
                                           s.ok() ? fixedText(s.scale, s.method == SegmentMethod::WiderTurn ? 3 : 0) : "-",
                                           radii(s),
                                           s.ok() ? fixedText(s.length, 1) : "-",
                                           milliseconds(s.timeMs),
                                           notes(s)};
            if (families)
                cells.insert(cells.begin() + 4, familyCell(s));
            t.row(cells);
        }
        t.rule();
        const std::size_t planned = report.segments.size() - report.failures();
        std::vector<std::string> total{"",
                                       "total",
                                       "",
                                       "",
                                       "",
                                       "",
                                       "",
                                       fixedText(report.totalLength, 1),
                                       milliseconds(report.totalTimeMs),
                                       std::to_string(planned) + " of " + std::to_string(report.segments.size()) +
                                           " segments planned"};
        if (families)
            total.insert(total.begin() + 4, "");
        t.row(total);
        t.print(out);
        out << "methods: " << report.count(SegmentMethod::Variant) << " variant, "
            << report.count(SegmentMethod::WiderTurn) << " wider-turn, " << report.count(SegmentMethod::Planner)
            << " planner, " << report.failures() << " failed\n";
        // Said for the CSC family only when a path fails it (the paper's table is unchanged).
        if (families || report.unflyable() > 0)
            out << "family " << pathFamilyName(report.family) << ", pitch bound "
                << (report.maxPitch < halfPi ? fixedText(radToDeg(report.maxPitch), 1) + " deg" : std::string("none"))
                << "; flyability check: " << planned - report.unflyable() << " of " << planned
                << " planned segments flyable\n";
        // Said only when the plan is not the still-air one at the vehicle's limits.
        const bool windy = !report.wind.isZero(0.0);
        if (windy || report.trackingClearance > 0.0 || report.planningLoadFactor != report.vehicle.loadFactor())
        {
            out << "planned for wind " << vectorText(report.wind) << " m/s ("
                << (report.directions == DirectionKind::AirHeading ? "directions are air headings"
                                                                   : "directions are ground courses")
                << "), tracking clearance " << fixedText(report.trackingClearance, 2) << " m, load factor "
                << significantText(report.planningLoadFactor, 5) << " of " << significantText(report.vehicle.loadFactor(), 5)
                << "; flight time " << fixedText(report.flightTime(), 1) << " s" << (windy ? " (lengths are air-relative)" : "") << '\n';
        }
        for (const SegmentReport &s : report.segments)
            if (!s.ok())
                out << "failed: " << failureText(s) << '\n';
    }

    void printComparisonTable(std::ostream &out, const MissionReport &variable, const MissionReport &fixedReport)
    {
        Table t({{"#", true},
                 {"from", false},
                 {"to", false},
                 {"variable (m)", true},
                 {"method", false},
                 {"fixed rv (m)", true},
                 {"method", false},
                 {"saving", true}});
        double sumV = 0.0, sumF = 0.0;
        std::size_t both = 0;
        const std::size_t n = std::min(variable.segments.size(), fixedReport.segments.size());
        for (std::size_t i = 0; i < n; ++i)
        {
            const SegmentReport &v = variable.segments[i], &f = fixedReport.segments[i];
            std::string saving = "-";
            if (v.ok() && f.ok())
            {
                saving = fixedText(savingPercent(v.length, f.length), 1) + " %";
                sumV += v.length;
                sumF += f.length;
                ++both;
            }
            t.row({std::to_string(i + 1), v.from, v.to, v.ok() ? fixedText(v.length, 1) : "-", methodName(v.method),
                   f.ok() ? fixedText(f.length, 1) : "-", methodName(f.method), saving});
        }
        t.rule();
        t.row({"", "total", "", fixedText(sumV, 1), "", fixedText(sumF, 1), "",
               both > 0 ? fixedText(savingPercent(sumV, sumF), 1) + " %" : "-"});
        t.print(out);
        if (both < n)
            out << "totals over the " << both << " of " << n << " segments planned with both radius models\n";
    }

    std::vector<MissionSample> missionSamples(const MissionReport &report, double spacing)
    {
        double planned = 0.0;
        std::size_t ends = 0;
        for (const SegmentReport &seg : report.segments)
            if (seg.ok())
            {
                planned += seg.length;
                ends += 2;
            }
        checkSpacing(spacing, planned, "missionSamples: spacing");
        std::vector<MissionSample> samples;
        samples.reserve(static_cast<std::size_t>(std::ceil(planned / spacing)) + ends);
        auto add = [&](double s, const PathPoint &p, std::size_t segment, std::size_t piece) {
            samples.push_back(MissionSample{s, p, segment, piece});
        };
        double offset = 0.0;
        bool previousPlanned = false;
        for (const SegmentReport &seg : report.segments)
        {
            if (!seg.ok())
            {
                previousPlanned = false;
                continue;
            }
            // The start, unless it is the end of the segment just added.
            std::size_t piece = 0;
            if (!previousPlanned)
                add(offset, seg.sample(0.0, &piece), seg.index, piece);
            // The multiples of the spacing strictly inside the segment, then its end.
            for (double m = std::floor(offset / spacing + 1e-9) + 1.0;; m += 1.0)
            {
                const double s = m * spacing;
                if (s >= offset + seg.length - 1e-9)
                    break;
                const PathPoint p = seg.sample(s - offset, &piece);
                add(s, p, seg.index, piece);
            }
            add(offset + seg.length, seg.sample(seg.length, &piece), seg.index, piece);
            offset += seg.length;
            previousPlanned = true;
        }
        return samples;
    }

    void writeSamplesCsv(std::ostream &out, const MissionReport &report, double spacing)
    {
        const std::vector<MissionSample> samples = missionSamples(report, spacing);
        out << "s,x,y,z,tx,ty,tz,segment,piece\n";
        std::ostringstream line;
        line.precision(std::numeric_limits<double>::max_digits10);
        for (const MissionSample &m : samples)
        {
            const PathPoint &p = m.point;
            line.str(std::string());
            line << m.s << ',' << p.position.x() << ',' << p.position.y() << ',' << p.position.z() << ','
                 << p.tangent.x() << ',' << p.tangent.y() << ',' << p.tangent.z() << ',' << m.segment + 1 << ','
                 << m.piece + 1 << '\n';
            out << line.str();
        }
    }
}  // namespace csc3d
