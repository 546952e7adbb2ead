#ifndef CSC3D_SRC_CLI_TEXT_H
#define CSC3D_SRC_CLI_TEXT_H

#include "Solve.h"

#include "csc3d/core/CSCPath.h"
#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"
#include "csc3d/core/RadiusModel.h"

#include <ostream>
#include <string>
#include <vector>

namespace csc3d::cli
{
    /** \brief Prints the readable report of "csc3d solve": the vehicle (with rh and rv), the
        radius model, the two configurations, their separation against the 4 r_max bound of
        docs/method.md section 7, and a table of the four variants (length, r1, r2, theta1 and theta2 in
        degrees, straight segment, status) with the shortest valid one marked '*'; the numbers
        of a variant that is not ok are printed as '-'. */
    void printSolveTable(std::ostream &out, const SolveArguments &arguments, const RadiusModel &model,
                         const CSCSolution &solution);

    /** \brief Prints the readable report of "csc3d solve --family NAME" for a family other than
        csc: the vehicle, the family and its pitch bound, the two configurations and their
        separation, then \e path (solveFlyable()): its family, word or variant, length and
        one line per piece (kind, length, radius, pitch at its ends), and \e flyability (the
        check of the path; the reason when it is not ok). */
    void printFlyableReport(std::ostream &out, const SolveArguments &arguments, double maxPitch,
                            const FlyablePath &path, const FlyabilityReport &flyability);

    /** \brief Prints points as CSV: a header line "x,y,z,tx,ty,tz", then one line per point,
        numbers at full round-trip precision. */
    /** \brief After printFlyableReport() of a path in wind's air path: the wind, the flight
        time, the air and ground lengths, and at each end the course, the air heading and the
        crab angle. */
    void printWindReport(std::ostream &out, const SolveArguments &arguments, const WindPath &path);

    void printSamplesCsv(std::ostream &out, const std::vector<PathPoint> &samples);
}  // namespace csc3d::cli

#endif
