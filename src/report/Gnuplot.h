// Internal to csc3d::report: what every gnuplot script of the reports shares.
#ifndef CSC3D_SRC_REPORT_GNUPLOT_H
#define CSC3D_SRC_REPORT_GNUPLOT_H

#include "csc3d/report/MissionOutput.h"

#include <ostream>
#include <string>

namespace csc3d
{
    namespace report_detail
    {
        /** Escapes \e text for a gnuplot string in double quotes. */
        std::string quoted(const std::string &text);

        /** The PNG terminal of \e options (pngcairo where gnuplot has it) and the output \e png:
            the opening of every picture script. */
        void writeTerminal(std::ostream &o, const PlotOptions &options, const std::string &png);

        /** The inline data block \e name holding \e data. */
        void datablock(std::ostream &o, const std::string &name, const std::string &data);
    }  // namespace report_detail
}  // namespace csc3d

#endif
