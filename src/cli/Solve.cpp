#include "Solve.h"

#include "Json.h"
#include "Text.h"

#include "csc3d/CSCSolver.h"

namespace csc3d::cli
{
    int runSolve(const SolveArguments &arguments, std::ostream &out)
    {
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
        if (arguments.samples)
        {
            out << '\n';
            if (solution.ok())
                printSamplesCsv(out, samples);
            else
                out << "samples: none (no variant has a valid path)\n";
        }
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
