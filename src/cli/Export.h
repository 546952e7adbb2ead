#ifndef CSC3D_SRC_CLI_EXPORT_H
#define CSC3D_SRC_CLI_EXPORT_H

// The exports of "csc3d plan" a ground station and an autopilot take (docs/autopilot.md):
// --qgc FILE.plan, --wpl FILE, --setpoints FILE.csv, cut by --export-spacing or
// --export-tolerance.

#include "Arguments.h"
#include "csc3d/mission/Mission.h"
#include "csc3d/mission/MissionReport.h"
#include "csc3d/report/AutopilotOutput.h"

#include <optional>
#include <set>
#include <string>

namespace csc3d::cli
{
    /** \brief The export options of "csc3d plan". */
    struct ExportArguments
    {
        /** \brief --qgc FILE.plan: a QGroundControl plan file. */
        std::optional<std::string> qgc;
        /** \brief --wpl FILE: the MAVLink waypoint text format (QGC WPL 110). */
        std::optional<std::string> wpl;
        /** \brief --setpoints FILE.csv: the path setpoint table. */
        std::optional<std::string> setpoints;
        /** \brief --export-spacing M, --export-tolerance M. */
        ExportOptions options;

        /** \brief True when any export is asked for. */
        bool any() const { return qgc || wpl || setpoints; }
    };

    /** \brief The valued options of the exports, for splitOptions(). */
    const std::set<std::string> &exportOptionNames();

    /** \brief The export options of \e words.
        \throws ArgumentError for an empty file name, a spacing or tolerance that is not a
        positive number, both of them, or either without an export. */
    ExportArguments readExportArguments(const OptionWords &words);

    /** \brief Fails before planning when an export file cannot be written (checkOutputFile()). */
    void checkExportFiles(const ExportArguments &exports);

    /** \brief Writes the exports of \e report (of \e mission, whose origin, if any, makes them
        geographic). The points are made, and their bound checked, before any file is opened.
        \throws ArgumentError naming the option at fault: a report with a failed segment or a
        piece that is not a CSC path, too many points (with the least setting that fits), a
        file that cannot be written. */
    void writeExports(const ExportArguments &exports, const MissionReport &report, const Mission &mission);

    /** \brief The usage lines of the export options. */
    std::string exportUsage();
}  // namespace csc3d::cli

#endif
