#ifndef CSC3D_SRC_CLI_FLY_H
#define CSC3D_SRC_CLI_FLY_H

#include "Plan.h"

#include "csc3d/flight/Flight.h"

#include "csc3d/report/Json.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief The parsed and validated arguments of "csc3d fly". */
    struct FlyArguments
    {
        /** \brief --help was given: print flyUsage() and nothing else. */
        bool help{false};
        /** \brief How the mission is planned: the mission file, --fixed-radius and --compare
            (the other planner settings are those of "csc3d plan" by default). */
        PlanArguments plan;
        /** \brief --wind WX,WY,WZ in m/s: the wind planned for and flown in (default: the
            mission's own, wind:, or calm). */
        std::optional<Eigen::Vector3d> wind;
        /** \brief --wind-error WX,WY,WZ in m/s: wind the plan does not know, added to the wind
            flown in (an estimate's error or a gust; zero by default). */
        Eigen::Vector3d windError{Eigen::Vector3d::Zero()};
        /** \brief --still-air-plan: plan for still air, and fly that plan in the wind. */
        bool stillAirPlan{false};
        /** \brief --rate HZ: the integration and guidance rate (default FlightOptions().rate). */
        double rate{FlightOptions().rate};
        /** \brief --json: print one JSON object instead of the tables. */
        bool json{false};
        /** \brief --csv FILE: write every state of the flight to FILE. */
        std::optional<std::string> csv;
        /** \brief --plot FILE.png: draw planned against flown path and the load factor. */
        std::optional<std::string> plot;
        /** \brief --model jsbsim: fly the six-degree-of-freedom aircraft of csc3d::flight_jsbsim
            (the Aerosonde, with its own vehicle) instead of the point mass. */
        bool sixDof{false};

        /** \brief The wind planned for: none with --still-air-plan, else --wind or the
            mission's. */
        Eigen::Vector3d plannedWind(const Mission &mission) const;
        /** \brief The wind flown in: --wind (or the mission's) plus --wind-error. */
        Eigen::Vector3d flownWind(const Mission &mission) const;
        /** \brief The flight options these arguments ask for, for \e mission (with --model
            jsbsim, the guidance's lookahead that airframe takes). */
        FlightOptions flightOptions(const Mission &mission) const;
    };

    /** \brief Parses the words after "fly". Options take their value as the next word or after
        '='.
        \throws ArgumentError naming the argument at fault: no mission file or more than one,
        unknown option, missing value, repeated option, --fixed-radius with --compare, a bad
        --wind list, a --rate outside [FlightBounds::minRate, FlightBounds::maxRate]. */
    FlyArguments parseFlyArguments(const std::vector<std::string> &args);

    /** \brief The usage text of "csc3d fly". */
    std::string flyUsage();

        /** \brief Runs "csc3d fly" with validated \e arguments on the loaded \e mission.
        \returns 0 when every flight completed clear of the world, 3 when a segment could not
        be planned (nothing is flown) or a flight did not complete or was not clear (the
        report is written all the same), 1 when the picture could not be drawn.
        \throws ArgumentError when the wind is too strong for the vehicle or the rate gives
        more than FlightBounds::maxSteps steps, before any file is written. */
    int runFly(const FlyArguments &arguments, const Mission &mission, std::ostream &out);

    /** \brief Parses \e args (the words after "fly"), loads the mission and runs it.
        \throws ArgumentError on a bad command line or mission file. */
    int flyCommand(const std::vector<std::string> &args, std::ostream &out);
}  // namespace csc3d::cli

#endif
