// The table of a flown mission and its states as CSV (FlightOutput.h).
#include "csc3d/report/FlightOutput.h"

#include "TextTable.h"
#include "csc3d/core/Format.h"
#include "csc3d/core/Units.h"

#include <cmath>
#include <iomanip>
#include <string>

namespace csc3d
{
    using report_detail::Table;

    void printFlightTable(std::ostream &out, const FlightReport &flight, const MissionReport &plan,
                          const World &world)
    {
        Table t({{"#", true},
                 {"from", false},
                 {"to", false},
                 {"time (s)", true},
                 {"max xtrack (m)", true},
                 {"rms xtrack (m)", true},
                 {"max n", true},
                 {"asked n", true},
                 {"saturated (s)", true},
                 {"clearance (m)", true},
                 {"clear", false}});
        auto clearance = [](double c) { return std::isfinite(c) ? fixedText(c, 3) : std::string("-"); };
        auto clear = [&](const FlightFigures &f) {
            if (f.clear)
                return std::string("yes");
            return "no: " + world.hitName(f.hit) + " at t = " + fixedText(f.hitTime, 1) + " s";
        };
        for (const FlightFigures &f : flight.segments)
        {
            const SegmentReport *s = f.index < plan.segments.size() ? &plan.segments[f.index] : nullptr;
            t.row({std::to_string(f.index + 1), s ? s->from : "", s ? s->to : "", fixedText(f.time, 1),
                   fixedText(f.maxCrossTrack, 3), fixedText(f.rmsCrossTrack, 3), fixedText(f.maxLoadFactor, 4),
                   fixedText(f.maxDemandedLoadFactor, 4), fixedText(f.saturatedTime, 2), clearance(f.minClearance), clear(f)});
        }
        t.rule();
        const FlightFigures &a = flight.total;
        t.row({"", "total", "", fixedText(a.time, 1), fixedText(a.maxCrossTrack, 3), fixedText(a.rmsCrossTrack, 3),
               fixedText(a.maxLoadFactor, 4), fixedText(a.maxDemandedLoadFactor, 4), fixedText(a.saturatedTime, 2),
               clearance(a.minClearance), clear(a)});
        t.print(out);
        const PitchLimits pitch = flight.vehicle.pitchLimits(flight.limits.maxPitch);
        out << "load factor limit eta " << fixedText(flight.limits.maxLoadFactor, 4) << ", bank limit "
            << fixedText(radToDeg(flight.limits.maxBank), 1) << " deg, flight-path-angle limit "
            << (pitch.symmetric() ? fixedText(radToDeg(pitch.climb), 1) + " deg"
                                  : fixedText(radToDeg(pitch.climb), 1) + " deg climbing, " +
                                        fixedText(radToDeg(pitch.descent), 1) + " deg descending")
            << ", roll-rate limit "
            << (std::isfinite(flight.limits.maxRollRate) ? fixedText(radToDeg(flight.limits.maxRollRate), 1) + " deg/s"
                                                         : std::string("none"))
            << "\n";
        out << "flight " << flightEndName(flight.end) << " after " << fixedText(a.time, 1) << " s of "
            << fixedText(flight.pathLength, 1) << " m planned; flown chords checked exactly, within "
            << std::setprecision(2) << std::scientific << flight.chordDeviation << std::defaultfloat
            << " m of the flown curve\n";
    }

    void writeFlightCsv(std::ostream &out, const FlightReport &flight)
    {
        out << "t,x,y,z,heading_deg,pitch_deg,load_factor,bank_deg,demanded_load_factor,saturated,s,cross_track,"
               "segment\n";
        out << std::setprecision(10);
        for (const FlightSample &s : flight.samples)
            out << s.time << ',' << s.state.position.x() << ',' << s.state.position.y() << ','
                << s.state.position.z() << ',' << radToDeg(s.state.heading) << ',' << radToDeg(s.state.pitch) << ','
                << s.control.loadFactor << ',' << radToDeg(s.control.bank) << ',' << s.demandedLoadFactor << ','
                << (s.saturated ? 1 : 0) << ',' << s.s << ',' << s.crossTrack << ',' << s.segment + 1 << '\n';
    }
}  // namespace csc3d
