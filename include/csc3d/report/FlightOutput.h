#ifndef CSC3D_REPORT_FLIGHT_OUTPUT_H
#define CSC3D_REPORT_FLIGHT_OUTPUT_H

/** \file
    \brief Reports of a flown mission for people (docs/fly.md section 4): the per-segment table
    of the flight, its states as CSV, and a gnuplot picture of the planned against the flown
    path with the load factor along it. Part of csc3d::report. */

#include "csc3d/flight/Flight.h"
#include "csc3d/mission/MissionPlanner.h"
#include "csc3d/report/MissionOutput.h"
#include "csc3d/world/World.h"

#include <ostream>
#include <string>

namespace csc3d
{
    /** \brief Prints the table of \e flight of the planned mission \e plan (its segments name
        the rows) in \e world: per segment and in total the time flown, the largest and RMS
        cross-track error, the largest load factor flown and asked for against eta, the time
        saturated, the least clearance and whether the flight stayed clear (what it hit first
        when not); then how it ended and the bound on the chords checked. */
    void printFlightTable(std::ostream &out, const FlightReport &flight, const MissionReport &plan,
                          const World &world);

    /** \brief Writes every state of \e flight as CSV: a header
        "t,x,y,z,heading_deg,pitch_deg,load_factor,bank_deg,demanded_load_factor,saturated,s,cross_track,segment",
        then one line per sample (at most FlightBounds::maxSteps + 1); segment is 1-based and
        saturated 0 or 1. */
    void writeFlightCsv(std::ostream &out, const FlightReport &flight);

    /** \brief The gnuplot script of the picture of \e flight of \e plan in \e world into the
        PNG \e png: the planned path and the flown one in 3D and from above (obstacles as
        cylinders and discs), the load factor flown and asked for along the path against
        +-eta, and the cross-track error along the path. With \e pointMass, \e flight is a
        six-degree-of-freedom one: the point mass's flight of the same plan is drawn beside it,
        and the load factor flown is the airframe's (AirframeState::loadFactor). */
    std::string flightPlotScript(const World &world, const MissionReport &plan, const FlightReport &flight,
                                 const std::string &png, const PlotOptions &options = PlotOptions(),
                                 const FlightReport *pointMass = nullptr);

    /** \brief Draws the picture of flightPlotScript() into \e png.
        \throws PlotError as runGnuplot(). */
    void plotFlight(const World &world, const MissionReport &plan, const FlightReport &flight, const std::string &png,
                    const PlotOptions &options = PlotOptions(), const FlightReport *pointMass = nullptr);
}  // namespace csc3d

#endif
