#!/usr/bin/env python3
"""Summary of an OMPL benchmark database (made by ompl_benchmark_statistics from the .log files
of bench_ompl_planners): one line per problem, planner and space with the share of runs that
found an exact solution, the median planning time (over all runs; a run that did not finish
counts at the time limit) and the median solution length (over the solved runs), before and
after OMPL's simplification; then, per problem and planner, the median length in the
variable-radius space relative to the fixed-radius one.

    ompl_benchmark_summary.py results.db [--markdown]
"""
import sqlite3
import statistics
import sys


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def fmt(value, spec):
    return "-" if value is None else format(value, spec)


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    markdown = "--markdown" in argv[2:]
    db = sqlite3.connect(argv[1])
    experiments = db.execute("SELECT id, name, timelimit, runcount FROM experiments ORDER BY id").fetchall()
    rows = []
    for exp_id, exp_name, time_limit, run_count in experiments:
        problem, _, space = exp_name.rpartition(":")  # "empty-box:variable-radius"
        space = space.replace("-radius", "")
        planners = db.execute(
            "SELECT DISTINCT plannerConfigs.id, plannerConfigs.name FROM runs "
            "JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id "
            "WHERE runs.experimentid = ? ORDER BY plannerConfigs.id", (exp_id,)).fetchall()
        for planner_id, planner_name in planners:
            runs = db.execute(
                "SELECT solved, approximate_solution, time, solution_length, simplified_solution_length "
                "FROM runs WHERE experimentid = ? AND plannerid = ?", (exp_id, planner_id)).fetchall()
            exact = [r for r in runs if r[0] and not r[1]]
            rows.append({
                "problem": problem,
                "planner": planner_name.replace("geometric_", ""),
                "space": space,
                "runs": len(runs),
                "solved": 100.0 * len(exact) / len(runs) if runs else 0.0,
                "time": median([r[2] for r in runs]),
                "length": median([r[3] for r in exact]),
                "simplified": median([r[4] for r in exact]),
                "limit": time_limit,
            })

    problems = []
    for r in rows:
        if r["problem"] not in problems:
            problems.append(r["problem"])
    planner_order = []
    for r in rows:
        if r["planner"] not in planner_order:
            planner_order.append(r["planner"])
    rows.sort(key=lambda r: (problems.index(r["problem"]), planner_order.index(r["planner"]),
                             0 if r["space"] == "variable" else 1, r["space"]))

    head = ("problem", "planner", "space", "runs", "solved %", "median time s", "median length m",
            "simplified m")
    lines = []
    for r in rows:
        lines.append((r["problem"], r["planner"], r["space"], str(r["runs"]), fmt(r["solved"], ".0f"),
                      fmt(r["time"], ".3f"), fmt(r["length"], ".1f"), fmt(r["simplified"], ".1f")))
    if markdown:
        print("| " + " | ".join(head) + " |")
        print("|" + "|".join("---" if i < 3 else "---:" for i in range(len(head))) + "|")
        for line in lines:
            print("| " + " | ".join(line) + " |")
    else:
        widths = [max(len(head[i]), *(len(line[i]) for line in lines)) if lines else len(head[i])
                  for i in range(len(head))]
        print("  ".join(h.ljust(w) if i < 3 else h.rjust(w) for i, (h, w) in enumerate(zip(head, widths))))
        for line in lines:
            print("  ".join(c.ljust(w) if i < 3 else c.rjust(w) for i, (c, w) in enumerate(zip(line, widths))))

    # Variable against fixed radius, per problem and planner.
    by_key = {(r["problem"], r["planner"], r["space"]): r for r in rows}
    pairs = []
    for (problem, planner, space), r in by_key.items():
        other = by_key.get((problem, planner, "fixed"))
        if space == "variable" and other and r["length"] and other["length"]:
            pairs.append((problem, planner, r["length"] / other["length"],
                          (r["simplified"] / other["simplified"]) if r["simplified"] and other["simplified"] else None))
    if pairs:
        print()
        print("median solution length, variable radius / fixed radius (below 1: the variable-radius path is shorter):")
        width = max(12, max(len(planner) for _, planner, _, _ in pairs))
        for problem, planner, ratio, simplified in pairs:
            print("  %-12s %-*s %6.3f   simplified %s" % (problem, width, planner, ratio, fmt(simplified, "6.3f")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
