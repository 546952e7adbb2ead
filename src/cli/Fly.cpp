// "csc3d fly": plans a mission as "csc3d plan" does, flies it with the point-mass model and the
// guidance law, and reports how closely and how safely it was flown.
#include "Fly.h"

#include "Arguments.h"
#include "Json.h"
#include "Limits.h"
#include "Plan.h"

#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"
#include "csc3d/flight_jsbsim/JSBSimAircraft.h"
#include "csc3d/report/FlightOutput.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace csc3d::cli
{
    Eigen::Vector3d FlyArguments::plannedWind(const Mission &mission) const
    {
        return stillAirPlan ? Eigen::Vector3d::Zero() : wind.value_or(mission.wind);
    }

    Eigen::Vector3d FlyArguments::flownWind(const Mission &mission) const
    {
        return wind.value_or(mission.wind) + windError;
    }

    FlightOptions FlyArguments::flightOptions(const Mission &mission) const
    {
        FlightOptions o;
        o.rate = rate;
        o.wind = flownWind(mission);
        o.planWind = plannedWind(mission);
        if (sixDof)
            o.guidance.lookahead = JSBSimAircraftOptions().lookahead;
        return o;
    }

    FlyArguments parseFlyArguments(const std::vector<std::string> &args)
    {
        FlyArguments result;
        if (helpRequested(args))
        {
            result.help = true;
            return result;
        }
        const OptionWords words = splitOptions(args, {"--fixed-radius", "--compare", "--json", "--still-air-plan"},
                                               {"--wind", "--wind-error", "--rate", "--csv", "--plot", "--clearance",
                                                "--load-margin", "--model"},
                                               true);
        if (words.positional.empty())
            throw ArgumentError("fly", "missing the mission file (csc3d fly MISSION.yaml)");
        if (words.positional.size() > 1)
            throw ArgumentError(words.positional[1], "unexpected argument (one mission file only)");
        result.plan.mission = words.positional[0];
        result.plan.fixedRadius = words.flags.count("--fixed-radius") != 0;
        result.plan.compare = words.flags.count("--compare") != 0;
        if (result.plan.fixedRadius && result.plan.compare)
            throw ArgumentError("--fixed-radius", "cannot be combined with --compare (which flies both)");
        result.json = words.flags.count("--json") != 0;
        if (auto it = words.values.find("--model"); it != words.values.end())
        {
            if (it->second != "point-mass" && it->second != "jsbsim")
                throw ArgumentError("--model", "'" + it->second + "': the models are point-mass and jsbsim");
            result.sixDof = it->second == "jsbsim";
        }
        if (auto it = words.values.find("--wind"); it != words.values.end())
        {
            const std::vector<double> w = parseNumberList(it->second, 3, "--wind", "WX,WY,WZ");
            result.wind = Eigen::Vector3d(w[0], w[1], w[2]);
        }
        if (auto it = words.values.find("--wind-error"); it != words.values.end())
        {
            const std::vector<double> w = parseNumberList(it->second, 3, "--wind-error", "WX,WY,WZ");
            result.windError = Eigen::Vector3d(w[0], w[1], w[2]);
        }
        result.stillAirPlan = words.flags.count("--still-air-plan") != 0;
        readMarginOptions(words, result.plan);
        result.plan.wind = result.wind;
        if (auto it = words.values.find("--rate"); it != words.values.end())
        {
            result.rate = parseNumber(it->second, "--rate");
            if (!(result.rate >= FlightBounds::minRate && result.rate <= FlightBounds::maxRate))
            {
                std::ostringstream o;
                o << "must be from " << FlightBounds::minRate << " to " << FlightBounds::maxRate << " Hz";
                throw ArgumentError("--rate", o.str());
            }
        }
        for (const char *name : {"--csv", "--plot"})
            if (auto it = words.values.find(name); it != words.values.end())
            {
                if (it->second.empty())
                    throw ArgumentError(name, "value is empty; expected a file name");
                (std::string(name) == "--csv" ? result.csv : result.plot) = it->second;
            }
        return result;
    }

    std::string flyUsage()
    {
        std::ostringstream o;
        o << "Usage: csc3d fly MISSION.yaml [options]\n"
             "\n"
             "Plans the mission as 'csc3d plan' does, then flies it with a point-mass model of\n"
             "the aircraft (constant airspeed, load factor |n| <= eta, bank and flight-path-angle\n"
             "limits) and a path-following guidance law (curvature feed-forward plus nonlinear\n"
             "L1 guidance feedback), and reports per segment and in total the largest and RMS\n"
             "cross-track error, the largest load factor flown and asked for against eta, the\n"
             "time saturated, the least clearance and whether the flight stayed clear of every\n"
             "obstacle (docs/fly.md).\n"
             "\n"
             "Options:\n"
             "  --wind WX,WY,WZ   the steady wind in m/s the mission is planned for and flown\n"
             "                    in (default: the mission's wind:, else calm); slower than\n"
             "                    the airspeed (docs/wind.md)\n"
             "  --wind-error WX,WY,WZ  wind the plan does not know, added to the wind flown in\n"
             "                    (an estimate's error or a gust); the wind flown in at most "
          << FlightBounds::maxWindFraction
          << "\n"
             "                    times the airspeed\n"
             "  --still-air-plan  plan for still air and fly that plan in the wind, to compare\n"
             "  --clearance M     plan keeping M metres beyond every safety margin for the\n"
             "                    tracking error (default "
          << FlightPlanMargins::clearance
          << "; 'csc3d plan' keeps 0)\n"
             "  --load-margin D   plan with the load factor eta - D (default "
          << FlightPlanMargins::loadMargin
          << ", authority for the\n"
             "                    guidance; 'csc3d plan' keeps 0)\n"
             "  --rate HZ         integration and guidance rate, "
          << FlightBounds::minRate << " to " << FlightBounds::maxRate << " Hz (default " << FlightOptions().rate
          << ");\n"
             "                    a flight may take at most "
          << FlightBounds::maxSteps
          << " steps\n"
             "  --model M         point-mass (default), or jsbsim: the Aerosonde flown in six\n"
             "                    degrees of freedom by JSBSim under csc3d's inner loops, with\n"
             "                    its own vehicle (25 m/s, load factor 1.5) in place of the\n"
             "                    mission's (docs/fly6dof.md)\n"
             "  --fixed-radius    plan with the fixed radius rv in every plane\n"
             "  --compare         plan and fly with both radius models\n"
             "  --json            print one JSON object instead of the tables\n"
             "  --csv FILE        write every state of the flight to FILE (one line a step)\n"
             "  --plot FILE.png   draw planned against flown path and the load factor (gnuplot)\n"
             "  -h, --help        show this help and exit\n"
             "\n"
             "Exit status: 0 when every flight completed clear of the world, 3 when a segment\n"
             "could not be planned or a flight did not complete or touched the world, 2 on a bad\n"
             "command line or mission file, 1 when the picture could not be drawn or JSBSim\n"
             "could not be run.\n";
        return o.str();
    }

    namespace
    {
        /** Flies \e plan; the arguments were checked against the mission's vehicle. */
        FlightReport fly(const FlyArguments &arguments, const MissionReport &plan, const Mission &mission)
        {
            if (!arguments.sixDof)
                return flyMission(plan, mission.world, arguments.flightOptions(mission));
            JSBSimAircraft aircraft(mission.vehicle);
            return flyMission(plan, mission.world, arguments.flightOptions(mission), aircraft);
        }

        /** What the six-degree-of-freedom airframe flew, beyond the point mass's figures. */
        void printAirframe(std::ostream &out, const FlightReport &flight)
        {
            const FlightFigures &f = flight.total;
            out << "airframe (JSBSim, 6-DOF): load factor flown " << fixedText(f.maxAirframeLoadFactor, 3) << " (asked "
                << fixedText(f.maxDemandedLoadFactor, 3) << "), roll rate " << fixedText(radToDeg(f.maxRollRate), 1)
                << " deg/s, angle of attack up to " << fixedText(radToDeg(f.maxAngleOfAttack), 1) << " deg, airspeed "
                << fixedText(f.minAirspeed, 2) << " to " << fixedText(f.maxAirspeed, 2) << " m/s\n";
        }

        void printFlight(std::ostream &out, const FlightReport &flight, const MissionReport &plan,
                         const World &world)
        {
            out << "\nradius model: " << plan.radiusModelName()
                << (plan.radii == RadiusModel::Kind::Fixed ? " (rv in every plane)" : " (r(psi) of each arc's plane)")
                << '\n';
            printFlightTable(out, flight, plan, world);
        }

        /** Everything that can be checked before planning: the outputs, the winds, the rate
            (the flight's steps bounded by the shortest path it can be: the waypoints'
            separations, flown at most at va + |W| over the ground). The flight options. */
        FlightOptions checkedBeforePlanning(const FlyArguments &arguments, const Mission &mission)
        {
            if (arguments.plot && findGnuplot().empty())
                throw ArgumentError("--plot", gnuplotInstallHint());
            if (arguments.csv)
                checkOutputFile(*arguments.csv, "--csv");
            const FlightOptions options = arguments.flightOptions(mission);
            // the flight's steps are bounded before planning by the shortest path it can be: the
            // waypoints' separations, flown at most at va + |W| over the ground
            double shortest = 0.0;
            for (std::size_t i = 0; i + 1 < mission.waypoints.size(); ++i)
                shortest += (mission.waypoints[i + 1].configuration.position - mission.waypoints[i].configuration.position).norm();
            const double va = mission.vehicle.airspeed();
            shortest *= va / (va + options.planWind.norm());
            try
            {
                options.validate(0.0, mission.vehicle);  // the two winds among the rest
            }
            catch (const std::invalid_argument &e)
            {
                const char *name = !arguments.windError.isZero(0.0) ? "--wind-error" : "--wind";
                throw ArgumentError(options.wind.norm() > 0.0 || options.planWind.norm() > 0.0 ? name : "--rate", e.what());
            }
            try
            {
                options.validate(shortest, mission.vehicle);
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError("--rate", e.what());
            }
            return options;
        }

        /** The plan the flight flies: for the wind planned for, with fly's margins by default,
            within the flight-path angle the aircraft can hold (in a headwind an air path climbs
            more steeply than its ground track). */
        PlannedMission planForFlight(const FlyArguments &arguments, const Mission &mission, const FlightOptions &options)
        {
            PlanArguments plan = arguments.plan;
            plan.wind = arguments.plannedWind(mission);
            if (!plan.clearance)
                plan.clearance = FlightPlanMargins::clearance;
            if (!plan.loadMargin)
                plan.loadMargin = FlightPlanMargins::loadMargin;
            plan.maxPitch = std::min(options.limitsFor(mission.vehicle).maxPitch, MissionPlannerOptions().maxPitch);
            return planMission(plan, mission);
        }
    }  // namespace

    int runFly(const FlyArguments &arguments, const Mission &mission, std::ostream &out)
    {
        const FlightOptions options = checkedBeforePlanning(arguments, mission);

        const PlannedMission planned = planForFlight(arguments, mission, options);
        std::vector<const MissionReport *> plans{&planned.report};
        if (arguments.plan.compare)
            plans.push_back(&planned.fixedReport);
        for (const MissionReport *p : plans)
            if (!p->ok())
            {
                std::ostringstream o;
                o << "csc3d: the mission (" << p->radiusModelName() << ") could not be planned, nothing is flown:\n";
                printMissionTable(o, *p);
                out << o.str();
                return 3;
            }
        // The number of steps, now that the lengths are known (before any file is written).
        for (const MissionReport *p : plans)
        {
            try
            {
                options.validate(p->totalLength, mission.vehicle);
            }
            catch (const std::invalid_argument &e)
            {
                throw ArgumentError("--rate", e.what());
            }
        }
        std::vector<FlightReport> flights;
        for (const MissionReport *p : plans)
            flights.push_back(fly(arguments, *p, mission));

        std::ofstream csv;
        if (arguments.csv)
        {
            csv.open(*arguments.csv);
            if (!csv)
                throw ArgumentError("--csv", "cannot write '" + *arguments.csv + "'");
        }
        if (arguments.json)
        {
            nlohmann::json j;
            j["mission"] = arguments.plan.mission;
            j["vehicle"] = vehicleJson(mission.vehicle);
            j["wind"] = jsonVector(options.wind);
            j["planned_wind"] = jsonVector(options.planWind);
            j["rate"] = jsonNumber(arguments.rate);
            j["model"] = arguments.sixDof ? "jsbsim" : "point-mass";
            j["flight"] = flightJson(flights[0], *plans[0], mission.world);
            if (arguments.plan.compare)
                j["compare"] = flightJson(flights[1], *plans[1], mission.world);
            out << j.dump(2) << '\n';
        }
        else
        {
            out << "mission: " << arguments.plan.mission << '\n';
            out << "vehicle: airspeed " << mission.vehicle.airspeed() << " m/s, load factor "
                << mission.vehicle.loadFactor() << "; wind (" << options.wind.x() << ", " << options.wind.y() << ", "
                << options.wind.z() << ") m/s, planned for (" << options.planWind.x() << ", " << options.planWind.y()
                << ", " << options.planWind.z() << ") m/s; rate " << arguments.rate << " Hz\n";
            for (std::size_t i = 0; i < flights.size(); ++i)
            {
                printFlight(out, flights[i], *plans[i], mission.world);
                if (arguments.sixDof)
                    printAirframe(out, flights[i]);
            }
        }
        if (arguments.csv)
        {
            writeFlightCsv(csv, flights[0]);
            csv.close();
            if (!csv)
                throw ArgumentError("--csv", "error writing '" + *arguments.csv + "'");
        }

        int status = 0;
        for (const FlightReport &f : flights)
            if (!f.ok())
                status = 3;
        if (arguments.plot)
        {
            PlotOptions p;
            std::ostringstream title;
            title << mission.file << " flown (" << plans[0]->radiusModelName() << "): max cross-track "
                  << std::fixed << std::setprecision(2) << flights[0].total.maxCrossTrack << " m, max n "
                  << std::setprecision(4)
                  << (arguments.sixDof ? flights[0].total.maxAirframeLoadFactor : flights[0].total.maxLoadFactor)
                  << (arguments.sixDof ? " flown in 6-DOF" : "") << " of eta "
                  << mission.vehicle.loadFactor();
            p.title = title.str();
            try
            {
                if (arguments.sixDof)
                {
                    FlightOptions pointMass = arguments.flightOptions(mission);
                    pointMass.guidance = GuidanceOptions();
                    const FlightReport beside = flyMission(*plans[0], mission.world, pointMass);
                    plotFlight(mission.world, *plans[0], flights[0], *arguments.plot, p, &beside);
                }
                else
                    plotFlight(mission.world, *plans[0], flights[0], *arguments.plot, p);
            }
            catch (const PlotError &e)
            {
                std::cerr << "csc3d: --plot: " << e.what() << std::endl;
                status = 1;
            }
        }
        return status;
    }

    int flyCommand(const std::vector<std::string> &args, std::ostream &out)
    {
        const FlyArguments arguments = parseFlyArguments(args);
        if (arguments.help)
        {
            out << flyUsage();
            return 0;
        }
        Mission mission = loadMission(arguments.plan.mission);
        if (arguments.sixDof)
        {
            const Vehicle own = JSBSimAircraftOptions().vehicle;
            out << "model: JSBSim's Aerosonde (6-DOF), with its own vehicle: airspeed " << own.airspeed()
                << " m/s, load factor " << own.loadFactor() << ", in place of the mission's (" << mission.vehicle.airspeed()
                << " m/s, " << mission.vehicle.loadFactor() << ")\n";
            mission.vehicle = own;
        }
        try
        {
            return runFly(arguments, mission, out);
        }
        catch (const JSBSimError &e)
        {
            std::cerr << "csc3d: " << e.what() << std::endl;
            return 1;
        }
    }
}  // namespace csc3d::cli
