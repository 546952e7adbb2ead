#ifndef CSC3D_SRC_CLI_PLAN_H
#define CSC3D_SRC_CLI_PLAN_H

#include "Arguments.h"
#include "Export.h"

#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionPlanner.h"

#include "csc3d/report/Json.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief The parsed and validated arguments of "csc3d plan". */
    struct PlanArguments
    {
        /** \brief --help was given: print planUsage() and nothing else (the other fields are
            then defaults). */
        bool help{false};
        /** \brief The mission file. */
        std::string mission;
        /** \brief --fixed-radius: plan with rv in every plane. */
        bool fixedRadius{false};
        /** \brief --compare: plan with both radius models and compare the lengths. */
        bool compare{false};
        /** \brief --json: print one JSON object instead of the tables. */
        bool json{false};
        /** \brief --csv FILE: write points along the path to FILE. */
        std::optional<std::string> csv;
        /** \brief --spacing M: spacing of the CSV points in metres (default 1). */
        double spacing{1.0};
        /** \brief --plot FILE.png: draw the picture with gnuplot. */
        std::optional<std::string> plot;
        /** \brief --planner NAME. */
        std::string planner{MissionPlannerOptions().planner};
        /** \brief --time-limit S: seconds per planner run. */
        double timeLimit{MissionPlannerOptions().plannerTimeLimit};
        /** \brief --max-scale K: largest turn-radius scale tried. */
        double maxScale{MissionPlannerOptions().maxScale};
        /** \brief --no-planner: stop after the wider turn. */
        bool noPlanner{false};
        /** \brief --family NAME: the family of every path (csc, the default; dubins-airplane;
            shortest-flyable). */
        PathFamily family{PathFamily::CSC};
        /** \brief --seed N: seed of the planner's random numbers (default 1, so that runs
            repeat). */
        unsigned long seed{defaultPlannerSeed};
        /** \brief --wind WX,WY,WZ: the steady wind to plan for, m/s, in place of the mission's
            own (docs/wind.md). */
        std::optional<Eigen::Vector3d> wind;
        /** \brief --clearance M: the tracking clearance kept beyond the safety margins, metres
            (MissionPlannerOptions::trackingClearance; "csc3d plan" 0, "csc3d fly"
            FlightPlanMargins::clearance by default). */
        std::optional<double> clearance;
        /** \brief --load-margin D: plan with the load factor eta - D ("csc3d plan" 0, "csc3d
            fly" FlightPlanMargins::loadMargin by default). */
        std::optional<double> loadMargin;
        /** \brief --qgc, --wpl, --setpoints and how finely they cut the path. */
        ExportArguments exports;
        /** \brief The pitch bound to plan within, radians, when not the planner's default
            ("csc3d fly": the flight-path angle the point-mass model can hold). */
        std::optional<double> maxPitch;

        /** \brief The planner options these arguments ask for (the radius mode of the main
            report: fixed with --fixed-radius, plane-dependent otherwise). */
        MissionPlannerOptions plannerOptions() const;
    };

    /** \brief --clearance and --load-margin of "csc3d plan" and "csc3d fly" into \e result.
        \throws ArgumentError for a value out of its bounds. */
    void readMarginOptions(const OptionWords &words, PlanArguments &result);

    /** \brief Parses the words after "plan". Options take their value as the next word or
        after '='.
        \throws ArgumentError naming the argument at fault: no mission file or more than one,
        unknown option, missing value, repeated option, --fixed-radius with --compare, a bad
        number, a --time-limit above maxTimeLimit, a --max-scale above maxMaxScale, an unknown
        planner, an unknown --family (the message lists the names), a --family other than csc
        with --fixed-radius or --compare. */
    PlanArguments parsePlanArguments(const std::vector<std::string> &args);

    /** \brief Checks that the CSV points of --spacing \e spacing over \e length metres of
        planned path are at most maxSamples (length / spacing).
        \throws ArgumentError naming "--spacing" and its value, with the number of points, the
        bound and the least spacing that keeps within it. */
    void checkSpacing(double spacing, double length);

    /** \brief Loads the mission file \e file, and says on standard error which footprints it
        left out ('invalid: skip'). \throws ArgumentError for a MissionError, at its place. */
    Mission loadMission(const std::string &file);

    /** \brief The usage text of "csc3d plan". */
    std::string planUsage();

                /** \brief A mission planned as "csc3d plan" plans it. */
    struct PlannedMission
    {
        /** \brief The report of the radius model asked for. */
        MissionReport report;
        /** \brief With --compare, the fixed-radius (rv) report; empty otherwise. */
        MissionReport fixedReport;
    };

    /** \brief Plans \e mission as \e arguments ask (the planner seeded with --seed, progress
        lines on stderr), and with --compare also with the fixed radius rv. */
    PlannedMission planMission(const PlanArguments &arguments, const Mission &mission);

    /** \brief Checks, before any work, that the output file \e file of option \e option can be
        made: its folder exists and it is not a folder.
        \throws ArgumentError naming \e option otherwise. */
    void checkOutputFile(const std::string &file, const char *option);

    /** \brief Runs "csc3d plan" with validated \e arguments on the loaded \e mission.
        \returns 0 when every segment was planned, 3 when some segment was not (the report is
        written all the same), 1 when the picture could not be drawn. */
    int runPlan(const PlanArguments &arguments, const Mission &mission, std::ostream &out);

    /** \brief Parses \e args (the words after "plan"), loads the mission and runs it.
        \throws ArgumentError on a bad command line or mission file ("file:line:column" and
        the message), other std::exception on an internal error. */
    int planCommand(const std::vector<std::string> &args, std::ostream &out);
}  // namespace csc3d::cli

#endif
