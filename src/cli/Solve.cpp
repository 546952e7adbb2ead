#include "Solve.h"

#include "Json.h"
#include "Text.h"

#include "csc3d/core/CSCSolver.h"
#include "csc3d/core/Flyability.h"
#include "csc3d/core/PathFamily.h"

namespace csc3d::cli
{
    namespace
    {
        /** After the table: the CSV of --samples, or why there are none. */
        void printSamplesAfterTable(std::ostream &out, const SolveArguments &arguments, bool ok,
                                    const std::vector<PathPoint> &samples, const char *none)
        {
            if (!arguments.samples)
                return;
            out << '\n';
            if (ok)
                printSamplesCsv(out, samples);
            else
                out << "samples: none (" << none << ")\n";
        }

        /** "csc3d solve --family NAME" for a family other than csc: the path solveFlyable()
            finds within the default pitch bound, and its flyability check. */
        int runFlyable(const SolveArguments &arguments, std::ostream &out)
        {
            const FlyableOptions options;
            const FlyablePath path = solveFlyable(arguments.vehicle, arguments.radiusModel(), arguments.start,
                                                  arguments.goal, arguments.family, options);
            FlyabilityOptions check;
            check.maxPitch = options.maxPitch;
            const FlyabilityReport flyability =
                path.ok() ? checkFlyability(arguments.vehicle, path, check) : FlyabilityReport{FlyabilityViolation::BadInput};
            std::vector<PathPoint> samples;
            if (arguments.samples && path.ok())
                samples = evenlySpacedSamples([&path](double s) { return path.sample(s); }, path.length(),
                                              *arguments.samples);
            if (arguments.json)
            {
                out << flyableSolveJson(arguments, options.maxPitch, path, flyability,
                                        arguments.samples ? &samples : nullptr)
                           .dump(2)
                    << '\n';
                return 0;
            }
            printFlyableReport(out, arguments, options.maxPitch, path, flyability);
            printSamplesAfterTable(out, arguments, path.ok(), samples, "no path");
            return 0;
        }
    }  // namespace

    int runSolve(const SolveArguments &arguments, std::ostream &out)
    {
        if (arguments.family != PathFamily::CSC)
            return runFlyable(arguments, out);
        const RadiusModel model = arguments.radiusModel();
        const CSCSolver solver(model);
        const CSCSolution solution = solver.solve(arguments.start, arguments.goal);

        std::vector<PathPoint> samples;
        if (arguments.samples && solution.ok())
            samples = solution.shortest().samples(*arguments.samples);

        if (arguments.json)
        {
            const nlohmann::json j = solveJson(arguments, model, solution, arguments.samples ? &samples : nullptr);
            out << j.dump(2) << '\n';
            return 0;
        }
        printSolveTable(out, arguments, model, solution);
        printSamplesAfterTable(out, arguments, solution.ok(), samples, "no variant has a valid path");
        return 0;
    }

    int solveCommand(const std::vector<std::string> &args, std::ostream &out)
    {
        const SolveArguments arguments = parseSolveArguments(args);
        if (arguments.help)
        {
            out << solveUsage();
            return 0;
        }
        return runSolve(arguments, out);
    }
}  // namespace csc3d::cli
