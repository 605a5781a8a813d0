#!/usr/bin/env python3
"""The side-by-side table of two planners from a run folder's runs.csv (markdown on stdout).

    tools/reference/side-by-side.py results/reference-side-by-side/runs.csv \\
        [--planners segman,reference-segman]

Per task (in the file's order): for each planner its runs' statuses as the runner validated them
(solved/invalid/failed/crashed/timeout counts), the median wall time (`wall_s`: the run's process
from start to end, the one time both a built-in and an external planner have), the median PnP of
the plans it wrote (solved or invalid: an invalid plan's carries are counted too); then the ratio of the second planner's median wall time to the first's, and the
geometric mean of the ratios over the tasks. The ratio compares time to an answer, whatever the
answer: a task's row says which answers they were.
"""

import argparse
import csv
import math
import statistics
import sys


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs_csv")
    parser.add_argument("--planners", default="segman,reference-segman", help="FIRST,SECOND")
    args = parser.parse_args(argv)
    first, second = args.planners.split(",")
    rows = {}
    order = []
    with open(args.runs_csv, newline="") as f:
        for r in csv.DictReader(f):
            if r["planner"] not in (first, second):
                continue
            if r["task"] not in rows:
                order.append(r["task"])
                rows[r["task"]] = {"paper": r["paper_name"], first: [], second: []}
            rows[r["task"]][r["planner"]].append(r)

    def cell(runs):
        counts = {}
        for r in runs:
            counts[r["status"]] = counts.get(r["status"], 0) + 1
        status = ", ".join(f"{n} {s}" for s, n in sorted(counts.items(), key=lambda kv: -kv[1]))
        wall = statistics.median(float(r["wall_s"]) for r in runs) if runs else float("nan")
        pnp = [int(r["pnp"]) for r in runs if r["pnp"]]
        return status, wall, (f"{statistics.median(pnp):g}" if pnp else "—")

    print(f"| task | runs | {first} | {first} wall s | {first} PnP | {second} | {second} wall s | "
          f"{second} PnP | ratio |")
    print("|---|---:|---|---:|---:|---|---:|---:|---:|")
    logs = []
    for task in order:
        a, b = rows[task][first], rows[task][second]
        sa, wa, pa = cell(a)
        sb, wb, pb = cell(b)
        ratio = wb / wa if a and b and wa > 0 else float("nan")
        if not math.isnan(ratio):
            logs.append(math.log(ratio))
        print(f"| {rows[task]['paper']} | {len(a)}/{len(b)} | {sa} | {wa:.3f} | {pa} | {sb} | {wb:.1f} | {pb} | "
              f"{ratio:.0f}x |")
    if logs:
        print(f"\nGeometric mean of the ratio over {len(logs)} tasks: {math.exp(sum(logs) / len(logs)):.0f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
