#ifndef CSC3D_REPORT_MISSION_OUTPUT_H
#define CSC3D_REPORT_MISSION_OUTPUT_H

/** \file
    \brief Reports of a planned mission for people: the per-segment table, the comparison of the
    variable- and fixed-radius paths, points along the path as CSV, and a gnuplot picture.
    Part of csc3d::report, which the command line and the demos use; the planner does not. */

#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/world/World.h"

#include <cstddef>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace csc3d
{
    /** \brief Saving of \e variable over \e fixed in percent, 100 (fixed - variable) / fixed
        (NaN when fixed is not positive). */
    double savingPercent(double variable, double fixed);

    /** \brief The text of the flyability check \e report: "flyable", or "not flyable: "
        and the violation, where and its measured and allowed values ("not flyable: curvature
        at s = 12.5 m (radius 80.1 m, at least 95.3 m)"). */
    std::string flyabilityText(const FlyabilityReport &report);

    /** \brief The text of \e problem: "no path (<status>)", "climbs or dives at 61.2 degrees,
        beyond the bound" or "hits tower-a at s = 412.3 m", naming what is hit as
        World::hitName() of \e world does (by its kind alone when \e world is null). */
    std::string problemText(const PathProblem &problem, const World *world);

    /** \brief The text of one remark of \e segment: "closer than 4 rv", "shortest
        short-short hits tower-a at s = 412.3 m", "no CSC variant at k = 1", "3 pieces". */
    std::string flagText(const SegmentFlag &flag, const SegmentReport &segment);

    /** \brief The text of one thing \e segment tried: "short-short (812.4 m): hits tower-a
        at s = 412.3 m", "no wider turn with k up to 3 clears (at k = 3 the shortest variant
        ...)", "planner RRTConnect found no path within the time limit (5 s)". */
    std::string attemptText(const Attempt &attempt, const SegmentReport &segment);

    /** \brief flagText() of every flag of \e segment, in order. */
    std::vector<std::string> flagTexts(const SegmentReport &segment);

    /** \brief attemptText() of every attempt of \e segment, in order. */
    std::vector<std::string> attemptTexts(const SegmentReport &segment);

    /** \brief Why \e segment failed, as one line: "W3 -> W4: " and the reason (a waypoint
        that is not a valid position, or what every stage found); empty unless it failed. */
    std::string failureText(const SegmentReport &segment);

    /** \brief Prints the per-segment table of \e report (like the paper's Table 3): #, from, to,
        method, variant (or the number of pieces of a planner segment; the word of a
        Dubins-airplane path), k, radii (r1 / r2 of a single CSC piece; the smallest .. largest
        of a planner chain or a Dubins-airplane path, pieceRadii()), length, compute time and
        notes (flagTexts(), and flyabilityText() of a path that fails the check); then the
        totals, and one line per failed segment with its failureText(). With a family other
        than PathFamily::CSC, a column "family" after "method" (csc, dubins-airplane or mixed)
        and a line with the family, the pitch bound and how many planned segments pass the
        flyability check (that line also for the CSC family when one fails it). */
    void printMissionTable(std::ostream &out, const MissionReport &report);

    /** \brief Prints the lengths of \e variable and \e fixed (two reports of the same
        waypoints) side by side per segment, each with its method, and the saving of variable
        over fixed in percent; totals over the segments planned in both. */
    void printComparisonTable(std::ostream &out, const MissionReport &variable, const MissionReport &fixed);

    /** \brief One point along a planned mission (missionSamples()). */
    struct MissionSample
    {
        /** \brief Arc length from the start of the mission, counting planned segments only. */
        double s{0.0};
        /** \brief Position and unit tangent. */
        PathPoint point;
        /** \brief 0-based index of the segment (SegmentReport::index). */
        std::size_t segment{0};
        /** \brief 0-based index of the piece within the segment. */
        std::size_t piece{0};
    };

    /** \brief Points along the planned segments of \e report: the start of the mission, the arc
        lengths spacing, 2 spacing, ... of the whole mission, and the end of every segment (and
        the start of a segment that follows a failed one). Failed segments have no points.
        \throws std::invalid_argument before allocating or writing, unless spacing is finite
        and positive and the planned length over it is at most PathBounds::maxSamples
        (csc3d/core/Bounds.h). */
    std::vector<MissionSample> missionSamples(const MissionReport &report, double spacing);

    /** \brief Writes missionSamples() as CSV: a header "s,x,y,z,tx,ty,tz,segment,piece", then
        one line per point; segment and piece are 1-based (segment as in the table).
        \throws std::invalid_argument before allocating or writing, unless spacing is finite
        and positive and the planned length over it is at most PathBounds::maxSamples
        (csc3d/core/Bounds.h). */
    void writeSamplesCsv(std::ostream &out, const MissionReport &report, double spacing);

    /** \brief Failure to draw a picture: gnuplot missing or failing. what() says what to do
        (how to install gnuplot, or gnuplot's own error). */
    class PlotError : public std::runtime_error
    {
    public:
        /** \brief An error with the message \e message. */
        explicit PlotError(const std::string &message) : std::runtime_error(message) {}
    };

    /** \brief What the picture of a mission shows. */
    struct PlotOptions
    {
        /** \brief Title above the picture (empty: none). */
        std::string title;
        /** \brief Size in pixels. */
        int width{1400};
        /** \brief Size in pixels. */
        int height{780};
        /** \brief A second report of the same waypoints (the fixed-radius one) drawn beside
            the first as a dashed grey line; null for none. */
        const MissionReport *compare{nullptr};
        /** \brief Label of the compared path in the key. */
        std::string compareLabel{"fixed radius rv"};
    };

    /** \brief The gnuplot script that draws \e report flying through \e waypoints in \e world
        into the PNG file \e png: a 3D view beside a top view and a side view (x-z), the
        waypoints as points with direction arrows and names, obstacles as cylinders, the path
        coloured by method (variant, wider-turn, planner; a failed segment as a red dashed
        line) and, with PlotOptions::compare, the other path dashed beside it. Uses the
        pngcairo terminal when gnuplot has it, png otherwise. The data are inline. */
    std::string missionPlotScript(const World &world, const std::vector<Waypoint> &waypoints,
                                  const MissionReport &report, const std::string &png,
                                  const PlotOptions &options = PlotOptions());

    /** \brief The gnuplot program: $CSC3D_GNUPLOT when set, else "gnuplot" found on PATH;
        empty when there is none. */
    std::string findGnuplot();

    /** \brief How to install gnuplot (one line). */
    std::string gnuplotInstallHint();

    /** \brief Runs gnuplot on \e script (written to a temporary file).
        \throws PlotError when gnuplot is not installed (with gnuplotInstallHint()) or fails
        (with its error output). */
    void runGnuplot(const std::string &script);

    /** \brief Draws the picture of missionPlotScript() into \e png.
        \throws PlotError as runGnuplot(). */
    void plotMission(const World &world, const std::vector<Waypoint> &waypoints, const MissionReport &report,
                     const std::string &png, const PlotOptions &options = PlotOptions());
}  // namespace csc3d

#endif
